/* solver_section.c — the optional "solver:" section: integrator settings,
 * checked like plugin parameters against the solver's table of them
 * (solver/settings.c); a setting whose value is a name against its names. */
#include "loader.h"
#include "solver/settings.h"

/* A setting whose value is a name (method: dopri5 | arkode). */
static void assign_name(lsa_loader *ld, int index, const lsa_value_src *src)
{
    if (!src->text || lsa_solver_setting_store_name(&ld->model->solver, index, src->text) != 0)
        lsa_solver_setting_bad_name(ld->diag, src->pos, index, src->text, src->kind);
}

void lsa_solver_assign(lsa_loader *ld, const char *name, lsa_pos name_pos, const lsa_value_src *src)
{
    int index = lsa_solver_setting_find(name);
    if (index < 0) {
        lsa_solver_setting_unknown(ld->diag, name_pos, name);
        return;
    }
    if (lsa_solver_setting_is_name(index)) {
        assign_name(ld, index, src);
        return;
    }
    double v;
    if (lsa_value_read(ld->diag, src, "solver", lsa_solver_setting_rule(index), &v) == 0)
        lsa_solver_setting_store(&ld->model->solver, index, v);
}

static void read_setting(void *context, const char *name, yaml_node_t *key, yaml_node_t *value)
{
    lsa_loader *ld = context;
    lsa_value_src src = lsa_ydoc_value(ld->ydoc, value);
    lsa_solver_assign(ld, name, lsa_ydoc_pos(ld->ydoc, key), &src);
}

void lsa_solver_section_read(lsa_loader *ld, int unused, yaml_node_t *key, yaml_node_t *value)
{
    (void)unused;
    (void)key;
    if (value->type == YAML_MAPPING_NODE) {
        lsa_ydoc_each_pair(ld->ydoc, value, "solver", ld->diag, read_setting, ld);
        return;
    }
    if (lsa_ydoc_is_null(value)) return; /* "solver:" with nothing in it: all defaults */
    lsa_diag_error(ld->diag, lsa_ydoc_pos(ld->ydoc, value),
                   "section 'solver' must be a mapping ({rtol: value, ...}), "
                   "got %s",
                   lsa_ydoc_kind(value));
}
