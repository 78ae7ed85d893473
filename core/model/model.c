/* model.c — lsa_model_load and the rest of model.h's public API. */
#include "model.h"

#include <stdlib.h>
#include <string.h>

#include "loader.h"
#include "source.h"

static void free_strings(char **strings, size_t n)
{
    for (size_t i = 0; strings && i < n; i++) free(strings[i]);
    free(strings);
}

static void sweep_free(lsa_sweep *s)
{
    for (size_t k = 0; k < s->naxes; k++) {
        free(s->axes[k].name);
        free(s->axes[k].values);
    }
    free(s->axes);
    for (size_t i = 0; i < s->nexpressions; i++) {
        lsa_expression *e = &s->expressions[i];
        free(e->text);
        free_strings(e->names, e->nnames);
        free(e->inputs);
    }
    free(s->expressions);
}

void lsa_model_free(lsa_model *model)
{
    free(model->name);
    free(model->file);
    for (int r = 0; r < LSA_ROLE_COUNT; r++) {
        free(model->component[r].values);
        free(model->component[r].value_pos);
    }
    for (size_t i = 0; i < model->set_label_count; i++) free(model->set_labels[i]);
    free(model->set_labels);
    sweep_free(&model->sweep);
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
        if (!m->name) lsa_diag_error(ld->diag, (lsa_pos){m->file, 0, 0}, "out of memory");
    }
    lsa_sweep_resolve(ld);
    for (int r = 0; r < LSA_ROLE_COUNT; r++) lsa_role_finish(ld, (lsa_role)r);
    lsa_sweep_values_read(ld);
    lsa_expressions_prepare(ld);
    lsa_expressions_order(ld);
    lsa_expressions_evaluate(ld);
    if (m->sweep.points == 0) m->sweep.points = 1;
}

int lsa_loader_clean(const lsa_loader *ld) { return ld->diag->errors == ld->errors_before; }

static void load_document(lsa_loader *ld, const char *text, size_t len, const char *const *sets,
                          size_t nsets)
{
    lsa_ydoc ydoc;
    if (lsa_ydoc_parse(&ydoc, ld->model->file, text, len, ld->diag) != 0) return;
    ld->ydoc = &ydoc; /* the sweep's values are read from it in finish */
    lsa_toplevel_read(ld);
    lsa_sets_apply(ld, sets, nsets);
    finish(ld);
    lsa_ydoc_free(&ydoc);
    ld->ydoc = NULL;
}

int lsa_model_load_text(const char *file, const char *text, size_t len,
                        const lsa_registry *registry, const char *const *sets, size_t nsets,
                        lsa_model *model, lsa_diag *diag)
{
    size_t errors = diag->errors;
    memset(model, 0, sizeof *model);
    lsa_solver_settings_default(&model->solver);
    model->file = lsa_copy_string(file);
    if (!model->file) {
        lsa_diag_error(diag, (lsa_pos){file, 0, 0}, "out of memory");
    } else {
        lsa_loader ld = {diag, registry, NULL, model, errors, 0, NULL, 0, 0};
        load_document(&ld, text, len, sets, nsets);
        free(ld.axis_lists);
    }
    if (diag->errors == errors) return 0;
    lsa_model_free(model);
    return -1;
}

int lsa_model_load(const char *path, const lsa_registry *registry, const char *const *sets,
                   size_t nsets, lsa_model *model, lsa_diag *diag)
{
    memset(model, 0, sizeof *model);
    char *text;
    size_t len;
    if (lsa_source_read(path, &text, &len, diag) != 0) return -1;
    int status = lsa_model_load_text(path, text, len, registry, sets, nsets, model, diag);
    free(text);
    return status;
}
