/* sweep_csv.c — the sweep CSV (docs/sweeps.md): a header, then one row per
 * point, its cells in the columns of sweep_columns.c, each row formatted
 * by the thread that simulated its point. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdarg.h>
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

/* A row being formatted into a caller's buffer (a worker's slot). */
typedef struct row_text {
    char *at, *end;
    int truncated;
} row_text;

/* Appends n bytes of s. */
static void add(row_text *t, const char *s, size_t n)
{
    if ((size_t)(t->end - t->at) <= n) {
        t->truncated = 1;
        return;
    }
    memcpy(t->at, s, n);
    t->at += n;
    *t->at = '\0';
}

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

/* A number; "inf" for ∞ (a parameter may be), empty when absent (NaN). */
static void cell(row_text *t, double v)
{
    if (isfinite(v))
        addf(t, "%.17g", v);
    else if (isinf(v))
        add(t, v > 0 ? "inf" : "-inf", v > 0 ? 3 : 4);
}

/* Widest cells: a %.17g number ("-1.2345678901234567e-308", 24 bytes and
 * its comma), a status or limit name, the point number (20 digits). */
#define CELL_BYTES 32

size_t lsa_sweep_row_capacity(const lsa_model *m)
{
    return (lsa_sweep_column_count(m) + 1) * CELL_BYTES + 2;
}

size_t lsa_sweep_format_row(char *buf, size_t capacity, const lsa_model *m,
                            const lsa_point_result *r)
{
    row_text t = {buf, buf + capacity, 0};
    for (size_t k = 0; k < lsa_sweep_column_count(m); k++) {
        double v;
        const char *word = lsa_sweep_cell(lsa_sweep_column_at(m, k), r, &v);
        if (k) add(&t, ",", 1);
        if (word)
            add(&t, word, strlen(word));
        else
            cell(&t, v);
    }
    add(&t, "\n", 1);
    return t.truncated ? 0 : (size_t)(t.at - buf);
}

static int csv_format(void *out, const lsa_model *m, const lsa_point_result *r, char *buf,
                      size_t capacity, size_t *len)
{
    (void)out;
    *len = lsa_sweep_format_row(buf, capacity, m, r);
    return *len ? 0 : -1;
}

static int csv_row(void *out, size_t point, const char *row, size_t len, int failed)
{
    (void)point;
    (void)failed;
    return fwrite(row, 1, len, out) == len ? 0 : -1;
}

static int csv_flush(void *out) { return fflush(out) == 0 ? 0 : -1; }

lsa_sweep_sink lsa_sweep_csv_sink(FILE *out)
{
    return (lsa_sweep_sink){csv_format, csv_row, csv_flush, out};
}
