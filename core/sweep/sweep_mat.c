/* sweep_mat.c — `lamsa sweep -o FILE.mat` (docs/sweeps.md, "A .mat
 * file"): every point's cells kept in memory, column by column, and
 * written whole at the end (mat_file.h) as the variables model, sweep (a
 * struct of column vectors named as lamsa_sweep's fields; statuses as
 * cellstr), units (the same fields: each column's SI unit) and
 * provenance (the record's content, its grid included). */
#define _DEFAULT_SOURCE
#include "sweep/sweep_mat.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "output/output.h"

/* On the point's worker thread: its cells at its index (points do not
 * share cells), nothing to hand on. */
static int keep_cells(void *ctx, const lsa_model *m, const lsa_point_result *r, char *buf,
                      size_t capacity, size_t *len)
{
    lsa_sweep_mat *s = ctx;
    (void)buf;
    (void)capacity;
    for (size_t k = 0; k < s->columns; k++) {
        double v;
        const char *word = lsa_sweep_cell(lsa_sweep_column_at(m, k), r, &v);
        s->numbers[k * s->points + r->index] = v;
        s->words[k * s->points + r->index] = word;
    }
    *len = 0;
    return 0;
}

static int kept_row(void *ctx, size_t point, const char *row, size_t len, int failed)
{
    (void)ctx;
    (void)point;
    (void)row;
    (void)len;
    (void)failed;
    return 0;
}

static int kept(void *ctx)
{
    (void)ctx;
    return 0;
}

lsa_sweep_sink lsa_sweep_mat_sink(lsa_sweep_mat *s)
{
    return (lsa_sweep_sink){keep_cells, kept_row, kept, s};
}

int lsa_sweep_mat_open(lsa_sweep_mat *s, const char *path, const lsa_model *m, int replace,
                       lsa_diag *d)
{
    memset(s, 0, sizeof *s);
    struct stat st;
    if (!replace && lstat(path, &st) == 0) {
        lsa_diag_error(d, (lsa_pos){path, 0, 0}, "exists: --force overwrites it");
        return -1;
    }
    s->model = m;
    s->points = m->sweep.points;
    s->columns = lsa_sweep_column_count(m);
    s->numbers = calloc(s->columns * s->points + 1, sizeof *s->numbers);
    s->words = calloc(s->columns * s->points + 1, sizeof *s->words);
    if (!s->numbers || !s->words) {
        lsa_diag_error(d, (lsa_pos){path, 0, 0}, "out of memory for %zu points", s->points);
        lsa_sweep_mat_abort(s);
        return -1;
    }
    if (lsa_atomic_open(&s->file, NULL, path, d) != 0) {
        lsa_sweep_mat_abort(s);
        return -1;
    }
    return 0;
}

/* The struct of every column (sweep) or of their units (units). */
static lsa_mat *columns(const lsa_sweep_mat *s, int units)
{
    lsa_mat *out = lsa_mat_struct();
    for (size_t k = 0; out && k < s->columns; k++) {
        char name[160];
        const char *unit, *const *words = s->words + k * s->points;
        lsa_sweep_column c = lsa_sweep_column_at(s->model, k);
        lsa_sweep_column_name(s->model, c, name, sizeof name, &unit);
        lsa_mat *v = units ? lsa_mat_string(unit ? unit : "")
                     : c.kind == LSA_COLUMN_STATUS || c.kind == LSA_COLUMN_LOADING_LIMIT
                         ? lsa_mat_strings(words, s->points)
                         : lsa_mat_column(s->numbers + k * s->points, s->points);
        if (lsa_mat_put(out, name, v) != 0) {
            lsa_mat_free(out);
            return NULL;
        }
    }
    return out;
}

/* {name, column ("name [unit]"), unit} of element i of a struct array. */
static int describe_column(lsa_mat *array, size_t i, const char *name, const char *unit)
{
    size_t n = strlen(name) + strlen(unit) + 4;
    char *column = malloc(n);
    if (column) snprintf(column, n, "%s [%s]", name, unit);
    int rc = column && lsa_mat_set(array, i, "name", lsa_mat_string(name)) == 0 &&
                     lsa_mat_set(array, i, "column", lsa_mat_string(column)) == 0 &&
                     lsa_mat_set(array, i, "unit", lsa_mat_string(unit)) == 0
                 ? 0
                 : -1;
    free(column);
    return rc;
}

/* provenance.sweep.axes: a struct array, the axes in order (docs/sweeps.md, "The record"). */
static lsa_mat *axes(const lsa_model *m)
{
    static const char *const fields[] = {"name", "column", "unit", "kind", "values", NULL};
    lsa_mat *a = lsa_mat_struct_array(m->sweep.naxes, fields);
    for (size_t k = 0; a && k < m->sweep.naxes; k++) {
        const lsa_sweep_axis *x = &m->sweep.axes[k];
        if (describe_column(a, k, x->name, lsa_sweep_unit(m, x->role, x->param)) != 0 ||
            lsa_mat_set(a, k, "kind", lsa_mat_string(lsa_sweep_axis_kind(x->spacing))) != 0 ||
            lsa_mat_set(a, k, "values", lsa_mat_column(x->values, x->count)) != 0) {
            lsa_mat_free(a);
            return NULL;
        }
    }
    return a;
}

/* provenance.sweep.coupled: a struct array of the expression parameters. */
static lsa_mat *coupled(const lsa_model *m)
{
    static const char *const fields[] = {"name", "column", "unit", "expression", NULL};
    lsa_mat *a = lsa_mat_struct_array(m->sweep.nexpressions, fields);
    for (size_t k = 0; a && k < m->sweep.nexpressions; k++) {
        const lsa_expression *e = &m->sweep.expressions[k];
        char name[128];
        lsa_sweep_coupled_name(m, e, name, sizeof name);
        if (describe_column(a, k, name, lsa_sweep_unit(m, e->role, e->param)) != 0 ||
            lsa_mat_set(a, k, "expression", lsa_mat_string(e->text)) != 0) {
            lsa_mat_free(a);
            return NULL;
        }
    }
    return a;
}

static lsa_mat *grid(const lsa_model *m)
{
    lsa_mat *g = lsa_mat_struct();
    int bad = !g || lsa_mat_put(g, "grid", lsa_mat_string("product")) != 0 ||
              lsa_mat_put(g, "order", lsa_mat_string("row-major")) != 0 ||
              lsa_mat_put(g, "points", lsa_mat_number((double)m->sweep.points)) != 0 ||
              lsa_mat_put(g, "axes", axes(m)) != 0 || lsa_mat_put(g, "coupled", coupled(m)) != 0;
    if (bad) lsa_mat_free(g);
    return bad ? NULL : g;
}

static lsa_mat *variables(const lsa_sweep_mat *s)
{
    lsa_mat *vars = lsa_mat_struct(), *prov = lsa_mat_provenance(s->model, lsa_json_sweep);
    int bad = !vars || !prov || lsa_mat_put(prov, "sweep", grid(s->model)) != 0;
    bad = bad || lsa_mat_put(vars, "model", lsa_mat_string(s->model->name)) != 0 ||
          lsa_mat_put(vars, "sweep", columns(s, 0)) != 0 ||
          lsa_mat_put(vars, "units", columns(s, 1)) != 0;
    if (!bad) {
        bad = lsa_mat_put(vars, "provenance", prov) != 0;
        prov = NULL;
    }
    lsa_mat_free(prov);
    if (bad) lsa_mat_free(vars);
    return bad ? NULL : vars;
}

int lsa_sweep_mat_close(lsa_sweep_mat *s, int replace, lsa_diag *d)
{
    lsa_mat *vars = variables(s);
    int rc = -1;
    if (!vars)
        lsa_diag_error(d, (lsa_pos){s->file.path, 0, 0}, "cannot be written: out of memory");
    else if (lsa_mat_write(&s->file, vars, d) == 0 && lsa_atomic_publish(&s->file, replace, d) == 0)
        rc = 0;
    else if (!replace && errno == EEXIST)
        lsa_diag_error(d, (lsa_pos){s->file.path, 0, 0},
                       "exists (made while the sweep ran): --force overwrites it");
    lsa_mat_free(vars);
    lsa_sweep_mat_abort(s);
    return rc;
}

void lsa_sweep_mat_abort(lsa_sweep_mat *s)
{
    lsa_atomic_abort(&s->file);
    free(s->numbers);
    free(s->words);
    s->numbers = NULL;
    s->words = NULL;
}
