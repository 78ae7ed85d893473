/* sweep_csv.c — the sweep CSV (docs/sweeps.md): a header, then one row per
 * point, its cells in the columns of sweep_columns.c. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "sweep/sweep_run.h"

char *lsa_sweep_header(const lsa_model *m)
{
    char *text = NULL;
    size_t len = 0;
    FILE *f = open_memstream(&text, &len);
    if (!f) return NULL;
    for (size_t k = 0; k < lsa_sweep_column_count(m); k++) {
        char name[160];
        const char *unit;
        lsa_sweep_column_name(m, lsa_sweep_column_at(m, k), name, sizeof name, &unit);
        fprintf(f, "%s%s", k ? "," : "", name);
        if (unit) fprintf(f, " [%s]", unit);
    }
    fputc('\n', f);
    if (fclose(f) != 0) {
        free(text);
        return NULL;
    }
    return text;
}

/* A number; "inf" for ∞ (a parameter may be), empty when absent (NaN). */
static void cell(FILE *f, double v)
{
    if (isfinite(v))
        fprintf(f, "%.17g", v);
    else if (isinf(v))
        fputs(v > 0 ? "inf" : "-inf", f);
}

int lsa_sweep_write_row(FILE *f, const lsa_model *m, const lsa_point_result *r)
{
    for (size_t k = 0; k < lsa_sweep_column_count(m); k++) {
        double v;
        const char *word = lsa_sweep_cell(lsa_sweep_column_at(m, k), r, &v);
        if (k) fputc(',', f);
        if (word)
            fputs(word, f);
        else
            cell(f, v);
    }
    return fputc('\n', f) == EOF ? -1 : 0;
}

static int csv_row(void *out, const lsa_model *m, const lsa_point_result *r)
{
    return lsa_sweep_write_row(out, m, r);
}

static int csv_flush(void *out) { return fflush(out) == 0 ? 0 : -1; }

lsa_sweep_sink lsa_sweep_csv_sink(FILE *out) { return (lsa_sweep_sink){csv_row, csv_flush, out}; }
