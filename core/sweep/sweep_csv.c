/* sweep_csv.c — the sweep CSV (docs/sweeps.md): a header, then one row per
 * point: its index, axis coordinates, coupled parameters, both statuses,
 * what limited LaMSA's loading, every metric of both systems and the LaMSA/direct ratios. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

#include "base/diag.h"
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

/* A row being formatted into a caller's buffer (a worker's slot). */
typedef struct row_text {
    char *at, *end;
    int truncated;
} row_text;

static void addf(row_text *t, const char *format, ...) LAMSA_PRINTF(2, 3);
static void addf(row_text *t, const char *format, ...)
{
    va_list ap;
    va_start(ap, format);
    size_t room = (size_t)(t->end - t->at);
    int n = vsnprintf(t->at, room, format, ap);
    va_end(ap);
    if (n < 0 || (size_t)n >= room)
        t->truncated = 1;
    else
        t->at += n;
}

/* A number; "inf" for ∞ (a parameter may be), empty when absent or NaN. */
static void cell(row_text *t, double v, int present)
{
    if (present && isfinite(v))
        addf(t, ",%.17g", v);
    else if (present && isinf(v))
        addf(t, "%s", v > 0 ? ",inf" : ",-inf");
    else
        addf(t, ",");
}

static void metric_cell(row_text *t, const lsa_result *r, lsa_metric m, int valid)
{
    cell(t, r->value[m], valid && lsa_result_has(r, m));
}

static void ratio_cell(row_text *t, const lsa_point_result *r, lsa_metric m)
{
    double ratio = 0;
    cell(t, ratio, r->valid && lsa_metric_ratio(&r->lamsa, &r->direct, m, &ratio) == 0);
}

static void coordinates(row_text *t, const lsa_model *m, const lsa_point_result *r)
{
    for (size_t k = 0; k < m->sweep.naxes; k++) cell(t, r->coord[k], 1);
    for (size_t k = 0; k < m->sweep.nexpressions; k++) cell(t, r->coupled[k], r->valid);
}

/* Widest cells: a %.17g number ("-1.2345678901234567e-308", 24 bytes and
 * its comma), a status or limit name; the point number (20 digits). */
#define CELL_BYTES 32

size_t lsa_sweep_row_capacity(const lsa_model *m)
{
    size_t cells = m->sweep.naxes + m->sweep.nexpressions + 3 + LSA_METRIC_COUNT + 2 * NCOMPARED;
    return (cells + 1) * CELL_BYTES + 2;
}

size_t lsa_sweep_format_row(char *buf, size_t capacity, const lsa_model *m,
                            const lsa_point_result *r)
{
    row_text t = {buf, buf + capacity, 0};
    addf(&t, "%zu", r->index);
    coordinates(&t, m, r);
    if (r->valid)
        addf(&t, ",%s,%s", lsa_status_name(r->lamsa.status), lsa_status_name(r->direct.status));
    else
        addf(&t, ",bad_parameter,bad_parameter");
    const char *limit = r->valid ? lsa_loading_limit_name(r->lamsa.loading_limit) : NULL;
    addf(&t, ",%s", limit ? limit : "");
    for (int i = 0; i < LSA_METRIC_COUNT; i++) metric_cell(&t, &r->lamsa, (lsa_metric)i, r->valid);
    for (size_t i = 0; i < NCOMPARED; i++) metric_cell(&t, &r->direct, compared[i], r->valid);
    for (size_t i = 0; i < NCOMPARED; i++) ratio_cell(&t, r, compared[i]);
    addf(&t, "\n");
    return t.truncated ? 0 : (size_t)(t.at - buf);
}
