/* sweep_resolve.c — the sweep's axes against the model's components: the
 * parameter each "role.param" axis names, and every value of every axis
 * read like a value in the file (an explicit list's at its own position,
 * linspace / logspace's ends at theirs, the values between generated). */
#include <math.h>
#include <string.h>

#include "loader.h"
#include "units.h"

int lsa_sweep_free_variable(const lsa_sweep *s, const char *name)
{
    for (size_t k = 0; k < s->naxes; k++)
        if (!strchr(s->axes[k].name, '.') && strcmp(s->axes[k].name, name) == 0) return (int)k;
    return -1;
}

static void resolve_axis(lsa_loader *ld, lsa_sweep_axis *a)
{
    lsa_text hint;
    lsa_text_init(&hint);
    int role = -1, param = -1;
    lsa_ref_status status = lsa_ref_find(ld, a->name, NULL, &role, &param, &hint);
    if (status == LSA_REF_FOUND) {
        a->role = role;
        a->param = param;
        lsa_pos *given = &ld->model->component[role].value_pos[param];
        if (given->file && given->line == 0) /* by a --set */
            lsa_diag_warning(ld->diag, *given,
                             "%s is swept (the sweep axis at line %d, column "
                             "%d gives its values); this --set is not used",
                             a->name, a->pos.line, a->pos.column);
        *given = a->pos;
        return;
    }
    if (status == LSA_REF_UNKNOWN) {
        lsa_text t;
        lsa_text_init(&t);
        lsa_text_addf(&t, "unknown parameter ");
        lsa_text_quote(&t, a->name, strlen(a->name));
        lsa_text_addf(&t, " in sweep%s", lsa_text_str(&hint));
        lsa_diag_error(ld->diag, a->pos, "%s", lsa_text_str(&t));
    }
}

void lsa_sweep_resolve(lsa_loader *ld)
{
    lsa_sweep *s = &ld->model->sweep;
    for (size_t k = 0; k < s->naxes; k++)
        if (strchr(s->axes[k].name, '.')) resolve_axis(ld, &s->axes[k]);
}

/* ---- values ---- */

typedef struct axis_rule {
    lsa_param_rule rule;
    lamsa_param free; /* the rule of a free variable: any number, +.inf,
                         with any unit (converted to SI)                  */
    lsa_text where;   /* "the sweep of load (point_mass)", "the sweep" */
} axis_rule;

static void rule_of(const lsa_loader *ld, const lsa_sweep_axis *a, axis_rule *r)
{
    lsa_text_init(&r->where);
    lsa_text_addf(&r->where, "the sweep");
    if (a->role < 0) {
        r->free =
            (lamsa_param){a->name, lsa_unit_any, 0.0, -INFINITY, INFINITY, LAMSA_PARAM_INF_OK, ""};
        r->rule = (lsa_param_rule){&r->free, 0};
        return;
    }
    const lamsa_component *c = ld->model->component[a->role].desc;
    r->rule = (lsa_param_rule){lsa_param_at(c, (uint32_t)a->param), 0};
    lsa_text_addf(&r->where, " of ");
    lsa_role_where(&r->where, ld, (lsa_role)a->role);
}

static yaml_node_t *list_item(const lsa_loader *ld, yaml_node_t *list, size_t i)
{
    return yaml_document_get_node(&ld->ydoc->doc, list->data.sequence.items.start[i]);
}

static void read_list(lsa_loader *ld, lsa_sweep_axis *a, yaml_node_t *list, const axis_rule *r)
{
    for (size_t i = 0; i < a->count; i++) {
        yaml_node_t *node = list_item(ld, list, i);
        lsa_value_src src = lsa_ydoc_value(ld->ydoc, node);
        lsa_value_read(ld->diag, &src, lsa_text_str(&r->where), r->rule, &a->values[i]);
    }
}

/* A generated value between the ends that does not fit (a boolean
 * parameter's linspace, say): reported once, at the [a, b, n]. */
static void check_between(lsa_loader *ld, const lsa_sweep_axis *a, yaml_node_t *list,
                          const axis_rule *r)
{
    for (size_t k = 1; k + 1 < a->count; k++) {
        lsa_diag why;
        lsa_diag_init(&why);
        if (lsa_value_check(a->values[k], r->rule, &why) == 0) continue;
        lsa_text t;
        lsa_text_init(&t);
        lsa_text_addf(&t, "%s in %s: value %zu of the %s, ", r->rule.param->name,
                      lsa_text_str(&r->where), k + 1,
                      a->spacing == LSA_AXIS_LOGSPACE ? "logspace" : "linspace");
        lsa_text_number(&t, a->values[k]);
        lsa_text_addf(&t, ", %s", lsa_diag_last_error(&why));
        lsa_diag_free(&why);
        lsa_diag_error(ld->diag, lsa_ydoc_pos(ld->ydoc, list), "%s", lsa_text_str(&t));
        return;
    }
}

/* A logspace's ends, once converted, are > 0 (bare ones were checked with
 * the section). */
static int check_log_ends(lsa_loader *ld, const lsa_sweep_axis *a, yaml_node_t *list,
                          const double *end)
{
    int status = 0;
    for (int i = 0; i < 2; i++)
        if (a->spacing == LSA_AXIS_LOGSPACE && !(end[i] > 0))
            status = lsa_sweep_spaced_error(ld, a->name, 1, list_item(ld, list, (size_t)i), i,
                                            "a number > 0");
    return status;
}

/* The ends are read as the parameter's values (converted to its unit if
 * written with one), then the values between them generated. */
static void read_spaced(lsa_loader *ld, lsa_sweep_axis *a, yaml_node_t *list, const axis_rule *r)
{
    size_t errors = ld->diag->errors;
    double end[2];
    for (size_t i = 0; i < 2; i++) {
        lsa_value_src src = lsa_ydoc_value(ld->ydoc, list_item(ld, list, i));
        lsa_value_read(ld->diag, &src, lsa_text_str(&r->where), r->rule, &end[i]);
    }
    if (ld->diag->errors != errors || check_log_ends(ld, a, list, end) != 0) return;
    lsa_sweep_spaced_fill(a, end[0], end[1]);
    check_between(ld, a, list, r);
}

static void read_axis_values(lsa_loader *ld, size_t k)
{
    lsa_sweep_axis *a = &ld->model->sweep.axes[k];
    yaml_node_t *list = ld->axis_lists[k];
    if (strchr(a->name, '.') && a->role < 0) return; /* its name has been reported */
    axis_rule r;
    rule_of(ld, a, &r);
    if (a->spacing == LSA_AXIS_LIST)
        read_list(ld, a, list, &r);
    else
        read_spaced(ld, a, list, &r);
    if (a->role >= 0) ld->model->component[a->role].values[a->param] = a->values[0];
}

void lsa_sweep_values_read(lsa_loader *ld)
{
    for (size_t k = 0; k < ld->model->sweep.naxes; k++) read_axis_values(ld, k);
}
