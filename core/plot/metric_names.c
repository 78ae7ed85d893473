/* metric_names.c — the metric names of a sweep result (model.md §7, from the
 * solver's lsa_metric_table); see plot.h. */
#include <string.h>

#include "base/suggest.h"
#include "plot/plot.h"
#include "solver/simulate.h"

const char *lsa_plot_metric_doc(const char *metric, int *has_ratio)
{
    for (int m = 0; m < LSA_METRIC_COUNT; m++)
        if (strcmp(metric, lsa_metric_table[m].name) == 0) {
            if (has_ratio) *has_ratio = lsa_metric_table[m].direct;
            return lsa_metric_table[m].doc;
        }
    if (has_ratio) *has_ratio = 0;
    return NULL;
}

void lsa_plot_unknown_metric(lsa_text *err, const char *metric, int ratios_only)
{
    lsa_names names;
    lsa_names_init(&names);
    for (int m = 0; m < LSA_METRIC_COUNT; m++)
        if (!ratios_only || lsa_metric_table[m].direct)
            lsa_names_add(&names, lsa_metric_table[m].name);
    if (ratios_only && lsa_plot_metric_doc(metric, NULL)) {
        lsa_text_addf(err,
                      "metric '%s' has no LaMSA/direct ratio (direct actuation has no %s); "
                      "ratio metrics: ",
                      metric, metric);
        lsa_text_names(err, &names);
    } else {
        lsa_text_addf(err, "unknown metric '%s'", metric);
        lsa_text_suggestion(err, metric, &names, ratios_only ? "ratio metrics" : "metrics");
    }
    lsa_names_free(&names);
}

char *lsa_plot_column_unit(const char *column)
{
    const char *open = strrchr(column, '[');
    size_t n = strlen(column);
    if (!open || n == 0 || column[n - 1] != ']') return lsa_copy_string("");
    return lsa_copy_string(open);
}

long lsa_plot_metric_column(const lsa_table *t, const char *system, const char *metric)
{
    size_t ns = strlen(system), nm = strlen(metric);
    for (size_t c = 0; c < t->ncols; c++) {
        const char *h = t->header[c];
        if (strncmp(h, system, ns) == 0 && h[ns] == '.' && strncmp(h + ns + 1, metric, nm) == 0 &&
            (h[ns + 1 + nm] == '\0' || h[ns + 1 + nm] == ' '))
            return (long)c;
    }
    return -1;
}
