/* table.c — the readable result table of `lamsa run`. */
#include <math.h>

#include "output/output.h"

static void write_cell(FILE *f, const lsa_result *r, lsa_metric m)
{
    if (lsa_result_has(r, m) && isfinite(r->value[m]))
        fprintf(f, "  %16.9g", r->value[m]);
    else
        fprintf(f, "  %16s", "-");
}

void lsa_write_table(FILE *f, const char *model, const lsa_result *lamsa, const lsa_result *direct)
{
    fprintf(f, "model: %s\n\n", model);
    fprintf(f, "%-10s %-6s  %16s  %16s\n", "metric", "unit", "LaMSA", "direct");
    fprintf(f, "%-10s %-6s  %16s  %16s\n", "status", "", lsa_status_name(lamsa->status),
            lsa_status_name(direct->status));
    for (int m = 0; m < LSA_METRIC_COUNT; m++) {
        fprintf(f, "%-10s %-6s", lsa_metric_table[m].name, lsa_metric_table[m].unit);
        write_cell(f, lamsa, (lsa_metric)m);
        write_cell(f, direct, (lsa_metric)m);
        fputc('\n', f);
    }
    fprintf(f, "%-10s %-6s  %16ld  %16ld\n", "evals", "", lamsa->rhs_evals, direct->rhs_evals);
    if (lamsa->status != LAMSA_STATUS_OK) fprintf(f, "\nLaMSA: %s\n", lamsa->reason);
    if (direct->status != LAMSA_STATUS_OK) fprintf(f, "direct: %s\n", direct->reason);
}
