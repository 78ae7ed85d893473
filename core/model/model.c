/* model.c — lsa_model_load and the rest of model.h's public API. */
#include "model.h"

#include <stdlib.h>
#include <string.h>

#include "loader.h"
#include "source.h"

int lsa_param_index(const lamsa_component *c, const char *name)
{
    for (uint32_t i = 0; i < c->param_count; i++)
        if (strcmp(lsa_param_at(c, i)->name, name) == 0)
            return (int)i;
    return -1;
}

void lsa_model_free(lsa_model *model)
{
    free(model->name);
    free(model->file);
    for (int r = 0; r < LSA_ROLE_COUNT; r++) {
        free(model->component[r].values);
        free(model->component[r].value_pos);
    }
    for (size_t i = 0; i < model->set_label_count; i++)
        free(model->set_labels[i]);
    free(model->set_labels);
    memset(model, 0, sizeof *model);
}

/* The file's name without directories and a .yaml / .yml extension. */
static char *base_name(const char *file)
{
    const char *slash = strrchr(file, '/');
    const char *base = slash ? slash + 1 : file;
    size_t n = strlen(base);
    static const char *const extensions[] = {".yaml", ".yml"};
    for (size_t i = 0; i < 2; i++) {
        size_t e = strlen(extensions[i]);
        if (n > e && strcmp(base + n - e, extensions[i]) == 0) {
            n -= e;
            break;
        }
    }
    char *name = malloc(n + 1);
    if (name) {
        memcpy(name, base, n);
        name[n] = '\0';
    }
    return name;
}

static void finish(lsa_loader *ld)
{
    lsa_model *m = ld->model;
    if (!m->name) {
        m->name = base_name(m->file);
        if (!m->name)
            lsa_diag_error(ld->diag, (lsa_pos){m->file, 0, 0},
                           "out of memory");
    }
    for (int r = 0; r < LSA_ROLE_COUNT; r++)
        lsa_role_finish(ld, (lsa_role)r);
}

static void load_document(lsa_loader *ld, const char *text, size_t len,
                          const char *const *sets, size_t nsets)
{
    lsa_ydoc ydoc;
    if (lsa_ydoc_parse(&ydoc, ld->model->file, text, len, ld->diag) != 0)
        return;
    ld->ydoc = &ydoc;
    lsa_toplevel_read(ld);
    lsa_ydoc_free(&ydoc);
    ld->ydoc = NULL;
    lsa_sets_apply(ld, sets, nsets);
    finish(ld);
}

int lsa_model_load_text(const char *file, const char *text, size_t len,
                        const lsa_registry *registry, const char *const *sets,
                        size_t nsets, lsa_model *model, lsa_diag *diag)
{
    size_t errors = diag->errors;
    memset(model, 0, sizeof *model);
    lsa_solver_settings_default(&model->solver);
    model->file = lsa_copy_string(file);
    if (!model->file)
        lsa_diag_error(diag, (lsa_pos){file, 0, 0}, "out of memory");
    else
        load_document(&(lsa_loader){diag, registry, NULL, model}, text, len,
                      sets, nsets);
    if (diag->errors == errors)
        return 0;
    lsa_model_free(model);
    return -1;
}

int lsa_model_load(const char *path, const lsa_registry *registry,
                   const char *const *sets, size_t nsets, lsa_model *model,
                   lsa_diag *diag)
{
    memset(model, 0, sizeof *model);
    char *text;
    size_t len;
    if (lsa_source_read(path, &text, &len, diag) != 0)
        return -1;
    int status = lsa_model_load_text(path, text, len, registry, sets, nsets,
                                     model, diag);
    free(text);
    return status;
}
