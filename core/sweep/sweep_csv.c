/* sweep_csv.c — the sweep CSV (docs/sweeps.md): a header, then one row per
 * point: its index, axis coordinates, coupled parameters, both statuses,
 * what limited LaMSA's loading, every metric of both systems and the LaMSA/direct ratios. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "sweep/sweep_run.h"

/* Metrics compared with direct actuation (lsa_metric_ratio). */
static const lsa_metric compared[] = {LSA_T_TO,  LSA_V_TO,   LSA_V_MAX,
                                      LSA_A_MAX, LSA_KE_MAX, LSA_P_MAX};
#define NCOMPARED (sizeof compared / sizeof *compared)

char *lsa_sweep_header(const lsa_model *m)
{
    char *text = NULL;
    size_t len = 0;
    FILE *f = open_memstream(&text, &len);
    if (!f) return NULL;
    fputs("point", f);
    for (size_t k = 0; k < m->sweep.naxes; k++) {
        const lsa_sweep_axis *a = &m->sweep.axes[k];
        fprintf(f, ",%s [%s]", a->name, lsa_sweep_unit(m, a->role, a->param));
    }
    for (size_t k = 0; k < m->sweep.nexpressions; k++) {
        const lsa_expression *e = &m->sweep.expressions[k];
        char name[128];
        lsa_sweep_coupled_name(m, e, name, sizeof name);
        fprintf(f, ",%s [%s]", name, lsa_sweep_unit(m, e->role, e->param));
    }
    fputs(",lamsa.status,direct.status,lamsa.loading_limit", f);
    for (int i = 0; i < LSA_METRIC_COUNT; i++)
        fprintf(f, ",lamsa.%s [%s]", lsa_metric_table[i].name, lsa_metric_table[i].unit);
    for (size_t i = 0; i < NCOMPARED; i++)
        fprintf(f, ",direct.%s [%s]", lsa_metric_table[compared[i]].name,
                lsa_metric_table[compared[i]].unit);
    for (size_t i = 0; i < NCOMPARED; i++)
        fprintf(f, ",ratio.%s", lsa_metric_table[compared[i]].name);
    fputc('\n', f);
    if (fclose(f) != 0) {
        free(text);
        return NULL;
    }
    return text;
}

/* A number; "inf" for ∞ (a parameter may be), empty when absent or NaN. */
static void cell(FILE *f, double v, int present)
{
    if (present && isfinite(v))
        fprintf(f, ",%.17g", v);
    else if (present && isinf(v))
        fputs(v > 0 ? ",inf" : ",-inf", f);
    else
        fputc(',', f);
}

static void metric_cell(FILE *f, const lsa_result *r, lsa_metric m, int valid)
{
    cell(f, r->value[m], valid && lsa_result_has(r, m));
}

static void ratio_cell(FILE *f, const lsa_point_result *r, lsa_metric m)
{
    double ratio = 0;
    cell(f, ratio, r->valid && lsa_metric_ratio(&r->lamsa, &r->direct, m, &ratio) == 0);
}

static void coordinates(FILE *f, const lsa_model *m, const lsa_point_result *r)
{
    for (size_t k = 0; k < m->sweep.naxes; k++) cell(f, r->coord[k], 1);
    for (size_t k = 0; k < m->sweep.nexpressions; k++) cell(f, r->coupled[k], r->valid);
}

int lsa_sweep_write_row(FILE *f, const lsa_model *m, const lsa_point_result *r)
{
    fprintf(f, "%zu", r->index);
    coordinates(f, m, r);
    if (r->valid)
        fprintf(f, ",%s,%s", lsa_status_name(r->lamsa.status), lsa_status_name(r->direct.status));
    else
        fputs(",bad_parameter,bad_parameter", f);
    const char *limit = r->valid ? lsa_loading_limit_name(r->lamsa.loading_limit) : NULL;
    fprintf(f, ",%s", limit ? limit : "");
    for (int i = 0; i < LSA_METRIC_COUNT; i++) metric_cell(f, &r->lamsa, (lsa_metric)i, r->valid);
    for (size_t i = 0; i < NCOMPARED; i++) metric_cell(f, &r->direct, compared[i], r->valid);
    for (size_t i = 0; i < NCOMPARED; i++) ratio_cell(f, r, compared[i]);
    return fputc('\n', f) == EOF ? -1 : 0;
}
