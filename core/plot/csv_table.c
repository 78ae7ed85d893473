/* csv_table.c — reading a CSV file into text cells; see plot.h. */
#define _DEFAULT_SOURCE
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "plot/plot.h"

/* A growing array of cell strings. */
typedef struct cell_list {
    char **items;
    size_t count, capacity;
} cell_list;

static int cell_push(cell_list *l, char *s)
{
    if (l->count == l->capacity) {
        size_t cap = l->capacity ? 2 * l->capacity : 64;
        char **grown = realloc(l->items, cap * sizeof *grown);
        if (!grown) return -1;
        l->items = grown;
        l->capacity = cap;
    }
    l->items[l->count++] = s;
    return 0;
}

static void cells_free(cell_list *l)
{
    for (size_t i = 0; i < l->count; i++) free(l->items[i]);
    free(l->items);
    memset(l, 0, sizeof *l);
}

/* Splits one record (without its line end) into cells appended to `out`;
 * returns the number of cells, or -1 (unterminated quote: *bad = 1; no
 * memory: *bad = 0). */
static long split_record(const char *s, cell_list *out, int *bad)
{
    long n = 0;
    *bad = 0;
    for (;;) {
        size_t len = strlen(s);
        char *cell = malloc(len + 1), *w = cell;
        if (!cell) return -1;
        if (*s == '"') {
            s++;
            for (;;) {
                if (*s == '\0') {
                    free(cell);
                    *bad = 1;
                    return -1;
                }
                if (*s == '"' && s[1] == '"') {
                    *w++ = '"';
                    s += 2;
                } else if (*s == '"') {
                    s++;
                    break;
                } else
                    *w++ = *s++;
            }
            while (*s && *s != ',') *w++ = *s++; /* tolerate text after the quote */
        } else
            while (*s && *s != ',') *w++ = *s++;
        *w = '\0';
        if (cell_push(out, cell) != 0) {
            free(cell);
            return -1;
        }
        n++;
        if (*s != ',') return n;
        s++;
    }
}

static void chomp(char *line)
{
    size_t n = strlen(line);
    while (n > 0 && (line[n - 1] == '\n' || line[n - 1] == '\r')) line[--n] = '\0';
}

int lsa_table_read(lsa_table *t, const char *path, lsa_text *err)
{
    memset(t, 0, sizeof *t);
    FILE *f = fopen(path, "r");
    if (!f) {
        lsa_text_addf(err, "cannot read '%s': %s", path, strerror(errno));
        return LSA_PLOT_BAD_INPUT;
    }
    cell_list cells = {0};
    size_t nlines = 0, lines_cap = 0;
    int *lines = NULL;
    char *line = NULL;
    size_t cap = 0;
    int rc = LSA_PLOT_OK, lineno = 0;
    long ncols = -1;
    for (ssize_t got; rc == LSA_PLOT_OK && (got = getline(&line, &cap, f)) != -1;) {
        lineno++;
        if (memchr(line, '\0', (size_t)got)) {
            lsa_text_addf(err, "%s:%d: not a text file (a NUL byte)", path, lineno);
            rc = LSA_PLOT_BAD_INPUT;
            break;
        }
        chomp(line);
        if (line[0] == '\0') continue;
        int bad;
        long n = split_record(line, &cells, &bad);
        if (n < 0) {
            if (bad)
                lsa_text_addf(err, "%s:%d: unterminated quoted cell", path, lineno);
            else
                lsa_text_addf(err, "out of memory reading '%s'", path);
            rc = bad ? LSA_PLOT_BAD_INPUT : LSA_PLOT_INTERNAL;
            break;
        }
        if (ncols < 0) {
            ncols = n;
            continue;
        }
        if (n != ncols) {
            lsa_text_addf(err, "%s:%d: %ld cells, but the header has %ld columns", path, lineno, n,
                          ncols);
            rc = LSA_PLOT_BAD_INPUT;
            break;
        }
        if (nlines == lines_cap) {
            lines_cap = lines_cap ? 2 * lines_cap : 64;
            int *grown = realloc(lines, lines_cap * sizeof *grown);
            if (!grown) {
                lsa_text_addf(err, "out of memory reading '%s'", path);
                rc = LSA_PLOT_INTERNAL;
                break;
            }
            lines = grown;
        }
        lines[nlines++] = lineno;
    }
    if (rc == LSA_PLOT_OK && ferror(f)) {
        lsa_text_addf(err, "cannot read '%s': %s", path, strerror(errno));
        rc = LSA_PLOT_BAD_INPUT;
    }
    if (rc == LSA_PLOT_OK && ncols < 0) {
        lsa_text_addf(err, "'%s' is empty (no CSV header)", path);
        rc = LSA_PLOT_BAD_INPUT;
    }
    free(line);
    fclose(f);
    t->path = rc == LSA_PLOT_OK ? lsa_copy_string(path) : NULL;
    if (rc == LSA_PLOT_OK && !t->path) {
        lsa_text_addf(err, "out of memory reading '%s'", path);
        rc = LSA_PLOT_INTERNAL;
    }
    if (rc != LSA_PLOT_OK) {
        cells_free(&cells);
        free(lines);
        free(t->path);
        memset(t, 0, sizeof *t);
        return rc;
    }
    t->ncols = (size_t)ncols;
    t->nrows = nlines;
    t->header = cells.items;
    t->cells = cells.items + ncols;
    t->lines = lines;
    return LSA_PLOT_OK;
}

void lsa_table_free(lsa_table *t)
{
    if (t->header)
        for (size_t i = 0; i < t->ncols * (t->nrows + 1); i++) free(t->header[i]);
    free(t->header);
    free(t->lines);
    free(t->path);
    memset(t, 0, sizeof *t);
}

long lsa_table_column(const lsa_table *t, const char *name)
{
    for (size_t i = 0; i < t->ncols; i++)
        if (strcmp(t->header[i], name) == 0) return (long)i;
    return -1;
}

const char *lsa_table_cell(const lsa_table *t, size_t row, size_t col)
{
    return t->cells[row * t->ncols + col];
}

int lsa_table_number(const lsa_table *t, size_t row, size_t col, double *v)
{
    const char *s = lsa_table_cell(t, row, col);
    *v = NAN;
    while (*s == ' ') s++;
    if (*s == '\0') return 0;
    char *end;
    double d = strtod(s, &end);
    while (*end == ' ') end++;
    if (end == s || *end != '\0' || !isfinite(d)) return -1;
    *v = d;
    return 1;
}

int lsa_table_numbers(const lsa_table *t, size_t col, double **out, size_t *finite, lsa_text *err)
{
    double *v = *out = malloc((t->nrows + 1) * sizeof *v);
    *finite = 0;
    if (!v) {
        lsa_text_addf(err, "out of memory");
        return LSA_PLOT_INTERNAL;
    }
    for (size_t r = 0; r < t->nrows; r++) {
        int k = lsa_table_number(t, r, col, &v[r]);
        if (k < 0) {
            lsa_text_addf(err, "%s:%d: column '%s': '%s' is not a number", t->path, t->lines[r],
                          t->header[col], lsa_table_cell(t, r, col));
            free(v);
            *out = NULL;
            return LSA_PLOT_BAD_INPUT;
        }
        *finite += (size_t)k;
    }
    return LSA_PLOT_OK;
}
