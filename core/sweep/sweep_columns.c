/* sweep_columns.c — the columns of a sweep's result (docs/sweeps.md, "The
 * CSV"), one list for every format (sweep_csv.c, sweep_mat.c): point, the
 * axes, the coupled parameters, both statuses, what limited LaMSA's
 * loading (docs/model.md §7 loading_limit), every LaMSA metric, direct
 * actuation's compared ones and the LaMSA/direct ratios. */
#include <math.h>
#include <stdio.h>

#include "sweep/sweep_run.h"

/* Metrics compared with direct actuation (lsa_metric_ratio). */
static const lsa_metric compared[] = {LSA_T_TO,  LSA_V_TO,   LSA_V_MAX,
                                      LSA_A_MAX, LSA_KE_MAX, LSA_P_MAX};
#define NCOMPARED (sizeof compared / sizeof *compared)

size_t lsa_sweep_column_count(const lsa_model *m)
{
    return 1 + m->sweep.naxes + m->sweep.nexpressions + 3 + LSA_METRIC_COUNT + 2 * NCOMPARED;
}

lsa_sweep_column lsa_sweep_column_at(const lsa_model *m, size_t k)
{
    const size_t sizes[] = {
        1, m->sweep.naxes, m->sweep.nexpressions, 2, 1, LSA_METRIC_COUNT, NCOMPARED, NCOMPARED};
    int kind = 0;
    while (k >= sizes[kind]) k -= sizes[kind++];
    return (lsa_sweep_column){(lsa_sweep_column_kind)kind, k};
}

static lsa_metric metric_of(lsa_sweep_column c)
{
    return c.kind == LSA_COLUMN_LAMSA ? (lsa_metric)c.index : compared[c.index];
}

void lsa_sweep_column_name(const lsa_model *m, lsa_sweep_column c, char *name, size_t size,
                           const char **unit)
{
    static const char *const prefix[] = {
        [LSA_COLUMN_LAMSA] = "lamsa", [LSA_COLUMN_DIRECT] = "direct", [LSA_COLUMN_RATIO] = "ratio"};
    *unit = NULL;
    if (c.kind == LSA_COLUMN_POINT) {
        snprintf(name, size, "point");
    } else if (c.kind == LSA_COLUMN_AXIS) {
        const lsa_sweep_axis *a = &m->sweep.axes[c.index];
        snprintf(name, size, "%s", a->name);
        *unit = lsa_sweep_unit(m, a->role, a->param);
    } else if (c.kind == LSA_COLUMN_COUPLED) {
        const lsa_expression *e = &m->sweep.expressions[c.index];
        lsa_sweep_coupled_name(m, e, name, size);
        *unit = lsa_sweep_unit(m, e->role, e->param);
    } else if (c.kind == LSA_COLUMN_STATUS) {
        snprintf(name, size, "%s.status", c.index == 0 ? "lamsa" : "direct");
    } else if (c.kind == LSA_COLUMN_LOADING_LIMIT) {
        snprintf(name, size, "lamsa.loading_limit");
    } else {
        snprintf(name, size, "%s.%s", prefix[c.kind], lsa_metric_table[metric_of(c)].name);
        if (c.kind != LSA_COLUMN_RATIO) *unit = lsa_metric_table[metric_of(c)].unit;
    }
}

const char *lsa_sweep_cell(lsa_sweep_column c, const lsa_point_result *r, double *v)
{
    const lsa_result *system = c.kind == LSA_COLUMN_LAMSA ? &r->lamsa : &r->direct;
    *v = NAN;
    switch (c.kind) {
    case LSA_COLUMN_POINT: *v = (double)r->index; break;
    case LSA_COLUMN_AXIS: *v = r->coord[c.index]; break;
    case LSA_COLUMN_COUPLED:
        if (r->valid) *v = r->coupled[c.index];
        break;
    case LSA_COLUMN_STATUS:
        return r->valid ? lsa_status_name(c.index == 0 ? r->lamsa.status : r->direct.status)
                        : "bad_parameter";
    case LSA_COLUMN_LOADING_LIMIT: {
        const char *limit = r->valid ? lsa_loading_limit_name(r->lamsa.loading_limit) : NULL;
        return limit ? limit : "";
    }
    case LSA_COLUMN_LAMSA:
    case LSA_COLUMN_DIRECT:
        if (r->valid && lsa_result_has(system, metric_of(c))) *v = system->value[metric_of(c)];
        break;
    case LSA_COLUMN_RATIO: {
        double ratio;
        if (r->valid && lsa_metric_ratio(&r->lamsa, &r->direct, metric_of(c), &ratio) == 0)
            *v = ratio;
        break;
    }
    }
    return NULL;
}
