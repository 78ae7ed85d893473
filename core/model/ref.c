/* ref.c — "role.param": the name of a component parameter in the sweep
 * section and in expressions, resolved against the model's components,
 * with a suggestion when it names none. */
#include <stdlib.h>
#include <string.h>

#include "loader.h"

#define SECTION_MAX 64

void lsa_text_ref(lsa_text *t, const lsa_model *m, int role, int param)
{
    const lamsa_component *c = m->component[role].desc;
    lsa_text_addf(t, "%s.%s", lsa_role_name((lsa_role)role),
                  lsa_param_at(c, (uint32_t)param)->name);
}

/* The candidates: every "role.param" of the model and `extra`. */
static void pool_init(lsa_param_names *p, const lsa_model *m, const lsa_names *extra)
{
    const lamsa_component *component[LSA_ROLE_COUNT];
    for (int r = 0; r < LSA_ROLE_COUNT; r++) component[r] = m->component[r].desc;
    lsa_param_names_init(p, component);
    for (size_t i = 0; extra && i < extra->count; i++) lsa_names_add(&p->names, extra->items[i]);
}

/* "; did you mean 'load.mass'?" for a near miss of the whole name. */
static int suggest_whole(const lsa_loader *ld, const char *name, const lsa_names *extra,
                         lsa_text *hint)
{
    lsa_param_names pool;
    pool_init(&pool, ld->model, extra);
    const char *near = lsa_suggest(name, &pool.names);
    if (near) lsa_text_addf(hint, "; did you mean '%s'?", near);
    lsa_param_names_free(&pool);
    return near != NULL;
}

static void unknown_section(const char *section, lsa_text *hint)
{
    lsa_names names;
    lsa_names_init(&names);
    for (int r = 0; r < LSA_ROLE_COUNT; r++) lsa_names_add(&names, lsa_role_name((lsa_role)r));
    lsa_text_addf(hint, "; there is no section ");
    lsa_text_quote(hint, section, strlen(section));
    lsa_text_suggestion(hint, section, &names, "sections");
    lsa_names_free(&names);
}

static void list_params(const lsa_loader *ld, int role, lsa_text *hint)
{
    const lamsa_component *c = ld->model->component[role].desc;
    lsa_text_addf(hint, "; valid parameters of ");
    lsa_role_where(hint, ld, (lsa_role)role);
    lsa_text_addf(hint, ": ");
    for (uint32_t i = 0; i < c->param_count; i++)
        lsa_text_addf(hint, "%s%s", i ? ", " : "", lsa_param_at(c, i)->name);
}

static lsa_ref_status unknown(const lsa_loader *ld, const char *name, const char *section, int role,
                              const lsa_names *extra, lsa_text *hint)
{
    if (strcmp(section, "solver") == 0) {
        lsa_text_addf(hint, "; solver settings cannot be swept or computed, "
                            "only component parameters");
        return LSA_REF_UNKNOWN;
    }
    if (suggest_whole(ld, name, extra, hint)) return LSA_REF_UNKNOWN;
    if (role < 0)
        unknown_section(section, hint);
    else
        list_params(ld, role, hint);
    return LSA_REF_UNKNOWN;
}

lsa_ref_status lsa_ref_find(const lsa_loader *ld, const char *name, const lsa_names *extra,
                            int *role, int *param, lsa_text *hint)
{
    const char *dot = strchr(name, '.');
    size_t n = dot ? (size_t)(dot - name) : strlen(name);
    char section[SECTION_MAX];
    if (n >= SECTION_MAX) n = SECTION_MAX - 1; /* too long for any section: unknown anyway */
    memcpy(section, name, n);
    section[n] = '\0';
    int r = lsa_role_of_name(section);
    if (r < 0 || !dot) return unknown(ld, name, section, r, extra, hint);
    const lsa_model_component *mc = &ld->model->component[r];
    if (!mc->desc || !mc->values) return LSA_REF_SKIP;
    if (strcmp(dot + 1, "plugin") == 0) {
        lsa_text_addf(hint, "; a component's plugin cannot be swept or "
                            "computed");
        return LSA_REF_UNKNOWN;
    }
    int p = lsa_param_index(mc->desc, dot + 1);
    if (p < 0) return unknown(ld, name, section, r, extra, hint);
    *role = r;
    *param = p;
    return LSA_REF_FOUND;
}
