/* sweep_layout.c — which axes of a sweep result a figure draws, and how;
 * see plot.h.
 *
 * The axes, their order and values are the record's (sweep_grid.c); the
 * CSV's parameter columns must be the record's axes and then its coupled
 * columns, and every row's axis values its point's in the grid (row-major,
 * the last axis varying fastest).  A coupled column named for an axis of
 * the figure stands for the one axis it is a strictly monotone function
 * of: the figure keeps that axis's structure, drawn at the coupled values. */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "base/suggest.h"
#include "solver/results.h"
#include "plot/plot.h"

int lsa_parameter_value(const lsa_table *t, size_t row, size_t col, double *v)
{
    if (lsa_table_number(t, row, col, v) == 1) return 0;
    const char *s = lsa_table_cell(t, row, col);
    while (*s == ' ') s++;
    int negative = *s == '-';
    if (*s == '-' || *s == '+') s++;
    if (lsa_equal_nocase(s, "inf") || lsa_equal_nocase(s, "infinity")) {
        *v = negative ? -INFINITY : INFINITY;
        return 0;
    }
    return -1;
}

static int by_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* Log-spaced: positive, at least 3 values, and the ratios of neighbours
 * vary less (in log) than their differences. */
static int log_spaced(const double *v, size_t n)
{
    if (n < 3 || v[0] <= 0) return 0;
    double dmin = INFINITY, dmax = 0, qmin = INFINITY, qmax = 0;
    for (size_t i = 1; i < n; i++) {
        double d = v[i] - v[i - 1], q = log(v[i] / v[i - 1]);
        dmin = fmin(dmin, d);
        dmax = fmax(dmax, d);
        qmin = fmin(qmin, q);
        qmax = fmax(qmax, q);
    }
    return qmax / qmin < (dmax / dmin) * (1 - 1e-9);
}

/* Positive and spanning at least two decades (sorted ascending). */
static int spans_decades(const double *v, size_t n)
{
    return n >= 2 && v[0] > 0 && v[n - 1] >= 100.0 * v[0];
}

static int check_header(const lsa_table *t, long *first_status, lsa_text *err)
{
    if (strcmp(t->header[0], "point") != 0) {
        lsa_text_addf(err, "%s: not a lamsa sweep result (the header must start with 'point'%s)",
                      t->path,
                      strcmp(t->header[0], lsa_sample_columns[LSA_COL_T].header) == 0
                          ? "; a time series: plot the directory of `lamsa run -o DIR`"
                          : "; see docs/cli.md");
        return LSA_PLOT_BAD_INPUT;
    }
    *first_status = -1;
    for (size_t c = 1; c < t->ncols && *first_status < 0; c++) {
        size_t n = strlen(t->header[c]);
        if (n > 7 && strcmp(t->header[c] + n - 7, ".status") == 0) *first_status = (long)c;
    }
    if (*first_status < 0 || lsa_table_column(t, "lamsa.status") < 0) {
        lsa_text_addf(err, "%s: not a lamsa sweep result (no 'lamsa.status' column)", t->path);
        return LSA_PLOT_BAD_INPUT;
    }
    if (t->nrows == 0) {
        lsa_text_addf(err, "%s: no points (only a header)", t->path);
        return LSA_PLOT_BAD_INPUT;
    }
    return LSA_PLOT_OK;
}

/* The parameter columns are the record's axes, then its coupled columns. */
static int check_columns(const lsa_table *t, const lsa_sweep_grid *g, long first_status,
                         lsa_text *err)
{
    size_t n = (size_t)first_status - 1;
    for (size_t c = 0; c < n || c < g->naxes + g->ncoupled; c++) {
        const char *want = c < g->naxes                 ? g->axes[c].column
                           : c < g->naxes + g->ncoupled ? g->coupled[c - g->naxes].column
                                                        : NULL;
        const char *got = c < n ? t->header[c + 1] : NULL;
        if (want && got && strcmp(want, got) == 0) continue;
        lsa_text_addf(err,
                      "%s: its parameter columns do not match its record (%s.provenance.json): "
                      "column %zu is %s%s%s, the record names %s%s%s (was one of them replaced?)",
                      t->path, t->path, c + 2, got ? "'" : "", got ? got : "a status",
                      got ? "'" : "", want ? "'" : "", want ? want : "no more", want ? "'" : "");
        return LSA_PLOT_BAD_INPUT;
    }
    return LSA_PLOT_OK;
}

/* Each row's index along each axis (index[row * naxes + k]), from its
 * point number; its axis cells must be those values. */
static int grid_indices(const lsa_table *t, const lsa_sweep_grid *g, size_t *index, lsa_text *err)
{
    for (size_t r = 0; r < t->nrows; r++) {
        const char *cell = lsa_table_cell(t, r, 0);
        char *end;
        unsigned long long point = strtoull(cell, &end, 10);
        if (end == cell || *end || *cell == '-' || point >= g->points) {
            lsa_text_addf(err, "%s:%d: point '%s' is not a point of the sweep's %zu", t->path,
                          t->lines[r], cell, g->points);
            return LSA_PLOT_BAD_INPUT;
        }
        size_t rest = (size_t)point;
        for (size_t k = g->naxes; k-- > 0;) {
            const lsa_grid_axis *a = &g->axes[k];
            size_t i = rest % a->count;
            rest /= a->count;
            index[r * g->naxes + k] = i;
            double v;
            if (lsa_parameter_value(t, r, k + 1, &v) != 0 || v != a->values[i]) {
                lsa_text_addf(err,
                              "%s:%d: column '%s': '%s' is not point %llu's value in the "
                              "record (%s.provenance.json)",
                              t->path, t->lines[r], a->column, lsa_table_cell(t, r, k + 1), point,
                              t->path);
                return LSA_PLOT_BAD_INPUT;
            }
        }
    }
    return LSA_PLOT_OK;
}

/* An axis as --x, --y or --by name it: a grid axis, drawn at its own
 * values or at those of a coupled column standing for it. */
typedef struct pick {
    long axis;    /* in the grid, -1 for none                */
    long col;     /* the column drawn                        */
    long coupled; /* among the coupled columns, -1 for none  */
} pick;

static const pick no_pick = {-1, -1, -1};

/* A coupled column's value in each row, NaN where it is empty (a
 * bad_parameter point); a cell that is not a number is bad input. */
static int coupled_values(const lsa_table *t, size_t col, double *v, lsa_text *err)
{
    for (size_t r = 0; r < t->nrows; r++) {
        if (lsa_parameter_value(t, r, col, &v[r]) == 0 || lsa_table_number(t, r, col, &v[r]) == 0)
            continue;
        lsa_text_addf(err, "%s:%d: column '%s': '%s' is not a number", t->path, t->lines[r],
                      t->header[col], lsa_table_cell(t, r, col));
        return LSA_PLOT_BAD_INPUT;
    }
    return LSA_PLOT_OK;
}

enum { NOT_A_FUNCTION = -1, NO_VALUE, ONE_VALUE, VARIES };

/* The values v (of the rows) at each index along axis k, f[i] (NaN where
 * no row has one): NOT_A_FUNCTION if two rows at the same index differ,
 * else how many values f takes. */
static int along_axis(const lsa_sweep_grid *g, const size_t *index, size_t nrows, const double *v,
                      size_t k, double *f)
{
    for (size_t i = 0; i < g->axes[k].count; i++) f[i] = NAN;
    int seen = NO_VALUE;
    double first = NAN;
    for (size_t r = 0; r < nrows; r++) {
        if (isnan(v[r])) continue;
        double *at = &f[index[r * g->naxes + k]];
        if (!isnan(*at) && *at != v[r]) return NOT_A_FUNCTION;
        *at = v[r];
        if (seen == NO_VALUE) first = v[r];
        seen = seen == VARIES || v[r] != first ? VARIES : ONE_VALUE;
    }
    return seen;
}

typedef struct value_at {
    double at, value; /* an axis value, the coupled value there */
} value_at;

static int by_axis_value(const void *a, const void *b)
{
    return by_double(&((const value_at *)a)->at, &((const value_at *)b)->at);
}

/* Whether f (the coupled value at each index of axis a, NaN where no row
 * has one) rises or falls strictly with the axis's value; else a message
 * (after `what`) with the values where it does not. */
static int check_monotone(const lsa_grid_axis *a, const double *f, value_at *q, const char *what,
                          lsa_text *err)
{
    size_t n = 0;
    for (size_t i = 0; i < a->count; i++)
        if (!isnan(f[i])) q[n++] = (value_at){a->values[i], f[i]};
    qsort(q, n, sizeof *q, by_axis_value);
    int direction = 0;
    for (size_t i = 1; i < n; i++) {
        int d = (q[i].value > q[i - 1].value) - (q[i].value < q[i - 1].value);
        if (q[i].at == q[i - 1].at ? d == 0 : d != 0 && d != -direction) {
            if (q[i].at != q[i - 1].at) direction = d;
            continue;
        }
        lsa_text_addf(err, "%s is not strictly monotone in the axis '%s' it depends on:", what,
                      a->name);
        size_t from = i >= 2 && d != 0 && q[i].at != q[i - 1].at ? i - 2 : i - 1; /* a turn */
        for (size_t j = from; j <= i; j++)
            lsa_text_addf(err, "%s %.6g at %s = %.6g", j == from ? "" : ",", q[j].value, a->name,
                          q[j].at);
        return LSA_PLOT_BAD_INPUT;
    }
    return LSA_PLOT_OK;
}

/* Why a coupled column stands for no axis: it is a function of none of
 * them alone, or (on the rows present) of several. */
static void no_axis(const lsa_sweep_grid *g, const int *follows, size_t nfollow, const char *what,
                    lsa_text *err)
{
    lsa_names names;
    lsa_names_init(&names);
    for (size_t k = 0; k < g->naxes; k++)
        if (!nfollow || follows[k] == VARIES) lsa_names_add(&names, g->axes[k].name);
    if (nfollow)
        lsa_text_addf(err,
                      "%s stands for no one axis: on the rows present it is a function of "
                      "each of ",
                      what);
    else
        lsa_text_addf(err, "%s depends on several axes: it is a function of none of ", what);
    lsa_text_names(err, &names);
    lsa_text_addf(err, "%s",
                  nfollow ? " (more rows of the sweep tell them apart)"
                          : " alone, so it stands for no axis of the plot");
    lsa_names_free(&names);
}

/* The axis coupled column p->coupled stands for: the one axis its value
 * is a function of (the same at every point with the same value of that
 * axis, on the rows present), strictly monotone in it. */
static int coupled_axis(const lsa_table *t, const lsa_sweep_grid *g, const size_t *index,
                        const char *option, pick *p, lsa_text *err)
{
    size_t most = 0;
    for (size_t k = 0; k < g->naxes; k++) most = g->axes[k].count > most ? g->axes[k].count : most;
    double *v = malloc((t->nrows + 1) * sizeof *v), *f = malloc((most + 1) * sizeof *f);
    int *follows = malloc((g->naxes + 1) * sizeof *follows);
    value_at *q = malloc((most + 1) * sizeof *q);
    if (!v || !f || !follows || !q) {
        free(v), free(f), free(follows), free(q);
        lsa_text_addf(err, "out of memory");
        return LSA_PLOT_INTERNAL;
    }
    char what[512];
    snprintf(what, sizeof what, "%s: %s '%s', a coupled column (= %s),", t->path, option,
             t->header[p->col], g->coupled[p->coupled].expression);
    int rc = coupled_values(t, (size_t)p->col, v, err), values = NO_VALUE;
    size_t nfollow = 0;
    for (size_t k = 0; rc == LSA_PLOT_OK && k < g->naxes; k++) {
        follows[k] = along_axis(g, index, t->nrows, v, k, f);
        if (follows[k] == VARIES && nfollow++ == 0) p->axis = (long)k;
        if (follows[k] != NO_VALUE) values = follows[k] == ONE_VALUE ? ONE_VALUE : VARIES;
    }
    if (rc == LSA_PLOT_OK && nfollow == 1) {
        along_axis(g, index, t->nrows, v, (size_t)p->axis, f);
        rc = check_monotone(&g->axes[p->axis], f, q, what, err);
    } else if (rc == LSA_PLOT_OK && values != VARIES) {
        lsa_text_addf(err, "%s has %s value on the rows present: it stands for no axis", what,
                      values == NO_VALUE ? "no" : "one");
        rc = LSA_PLOT_BAD_INPUT;
    } else if (rc == LSA_PLOT_OK) {
        no_axis(g, follows, nfollow, what, err);
        rc = LSA_PLOT_BAD_INPUT;
    }
    free(v), free(f), free(follows), free(q);
    return rc;
}

/* `name` (the name or the column of an axis or a coupled column) as an
 * axis, or a message. */
static int pick_axis(const lsa_table *t, const lsa_sweep_grid *g, const size_t *index,
                     const char *name, const char *option, pick *p, lsa_text *err)
{
    for (size_t k = 0; k < g->naxes; k++)
        if (strcmp(g->axes[k].name, name) == 0 || strcmp(g->axes[k].column, name) == 0) {
            *p = (pick){(long)k, (long)k + 1, -1};
            return LSA_PLOT_OK;
        }
    for (size_t k = 0; k < g->ncoupled; k++)
        if (strcmp(g->coupled[k].name, name) == 0 || strcmp(g->coupled[k].column, name) == 0) {
            *p = (pick){-1, (long)(1 + g->naxes + k), (long)k};
            return coupled_axis(t, g, index, option, p, err);
        }
    lsa_names names;
    lsa_names_init(&names);
    for (size_t k = 0; k < g->naxes; k++) lsa_names_add(&names, g->axes[k].name);
    for (size_t k = 0; k < g->naxes; k++) lsa_names_add(&names, g->axes[k].column);
    for (size_t k = 0; k < g->ncoupled; k++) lsa_names_add(&names, g->coupled[k].name);
    for (size_t k = 0; k < g->ncoupled; k++) lsa_names_add(&names, g->coupled[k].column);
    lsa_text_addf(err, "%s: %s '%s' is not an axis of the sweep", t->path, option, name);
    lsa_text_suggestion(err, name, &names, "axes and coupled columns");
    lsa_names_free(&names);
    return LSA_PLOT_BAD_INPUT;
}

/* The distinct finite values the pick draws, ascending: its axis's in the
 * record, or the coupled column's in the rows. */
static int set_axis(lsa_axis *a, const lsa_table *t, const lsa_sweep_grid *g, const pick *p)
{
    const lsa_grid_axis *axis = &g->axes[p->axis];
    size_t n = p->coupled < 0 ? axis->count : t->nrows;
    a->col = p->col;
    a->count = 0;
    a->values = malloc((n + 1) * sizeof *a->values);
    if (!a->values) return -1;
    for (size_t i = 0; i < n; i++) {
        double v = p->coupled < 0 ? axis->values[i] : NAN;
        if (p->coupled >= 0) lsa_parameter_value(t, i, (size_t)p->col, &v);
        if (isfinite(v)) a->values[a->count++] = v;
    }
    qsort(a->values, a->count, sizeof *a->values, by_double);
    size_t m = 0;
    for (size_t i = 0; i < a->count; i++)
        if (m == 0 || a->values[i] != a->values[m - 1]) a->values[m++] = a->values[i];
    a->count = m;
    return 0;
}

static int too_few(const lsa_table *t, const lsa_axis *a, const char *option, lsa_text *err)
{
    if (a->count >= 2) return 0;
    lsa_text_addf(err, "%s: axis '%s' has %s finite value%s: not a plot axis (choose one with %s)",
                  t->path, t->header[a->col], a->count ? "one" : "no", a->count ? "" : "s", option);
    return 1;
}

typedef struct keyed_row {
    uint64_t key;
    size_t row;
} keyed_row;

static int by_key_then_row(const void *a, const void *b)
{
    const keyed_row *x = a, *y = b;
    if (x->key != y->key) return (x->key > y->key) - (x->key < y->key);
    return (x->row > y->row) - (x->row < y->row);
}

/* Each row's combination of the family's indices along their axes,
 * numbered in order of first appearance. */
static int number_curves(lsa_sweep_layout *l, const lsa_sweep_grid *g, const pick *family,
                         const size_t *index, size_t nrows)
{
    keyed_row *kr = malloc((nrows + 1) * sizeof *kr);
    size_t *first = malloc((nrows + 1) * sizeof *first); /* the first row of each row's curve */
    l->curve = malloc((nrows + 1) * sizeof *l->curve);
    if (!kr || !first || !l->curve) {
        free(kr);
        free(first);
        return -1;
    }
    for (size_t r = 0; r < nrows; r++) {
        kr[r] = (keyed_row){0, r};
        for (size_t k = 0; k < l->nfamily; k++) {
            size_t axis = (size_t)family[k].axis;
            kr[r].key = kr[r].key * g->axes[axis].count + index[r * g->naxes + axis];
        }
    }
    qsort(kr, nrows, sizeof *kr, by_key_then_row);
    for (size_t i = 0; i < nrows; i++)
        first[kr[i].row] = i > 0 && kr[i].key == kr[i - 1].key ? first[kr[i - 1].row] : kr[i].row;
    l->ncurves = 0;
    for (size_t r = 0; r < nrows; r++)
        l->curve[r] = first[r] == r ? l->ncurves++ : l->curve[first[r]];
    free(kr);
    free(first);
    return 0;
}

typedef struct choice {
    pick x, second;
    pick others[LSA_PLOT_MAX_FAMILY + 1];
    size_t nothers; /* besides x: second first        */
} choice;

/* "; --y 'spring.mass [kg]' (= load.mass / 500) stands for 'load.mass'"
 * when the pick is a coupled column. */
static void stands_for(lsa_text *err, const lsa_table *t, const lsa_sweep_grid *g, const pick *p,
                       const char *option)
{
    if (p->coupled >= 0)
        lsa_text_addf(err, "; %s '%s' (= %s) stands for '%s'", option, t->header[p->col],
                      g->coupled[p->coupled].expression, g->axes[p->axis].column);
}

static int one_axis_twice(const lsa_table *t, const lsa_sweep_grid *g, const choice *c,
                          const char *option, lsa_text *err)
{
    if (c->x.axis < 0)
        lsa_text_addf(err, "%s: the sweep has one axis: no other for --x", t->path);
    else
        lsa_text_addf(err, "%s: the same axis for --x and %s ('%s')", t->path, option,
                      g->axes[c->x.axis].column);
    stands_for(err, t, g, &c->x, "--x");
    stands_for(err, t, g, &c->second, option);
    return LSA_PLOT_BAD_INPUT;
}

static int choose(const lsa_table *t, const lsa_sweep_grid *g, const lsa_layout_request *req,
                  const size_t *index, choice *c, lsa_text *err)
{
    const char *second_name = req->y ? req->y : req->by, *option = req->y ? "--y" : "--by";
    c->x = c->second = no_pick;
    int rc = req->x ? pick_axis(t, g, index, req->x, "--x", &c->x, err) : LSA_PLOT_OK;
    if (rc == LSA_PLOT_OK && second_name)
        rc = pick_axis(t, g, index, second_name, option, &c->second, err);
    if (rc != LSA_PLOT_OK) return rc;
    for (size_t k = 0; !req->x && k < g->naxes; k++) /* the axis of the most values */
        if ((long)k != c->second.axis &&
            (c->x.axis < 0 || g->axes[k].count > g->axes[c->x.axis].count))
            c->x = (pick){(long)k, (long)k + 1, -1};
    if (c->x.axis < 0 || c->second.axis == c->x.axis) return one_axis_twice(t, g, c, option, err);
    c->nothers = 0;
    if (c->second.axis >= 0) c->others[c->nothers++] = c->second;
    for (size_t k = 0; k < g->naxes; k++) {
        if ((long)k == c->x.axis || (long)k == c->second.axis || g->axes[k].count < 2) continue;
        if (c->nothers == LSA_PLOT_MAX_FAMILY) {
            lsa_text_addf(err,
                          "%s: the sweep has more than %d axes besides '%s': lamsa plot "
                          "draws at most %d",
                          t->path, LSA_PLOT_MAX_FAMILY, t->header[c->x.col],
                          LSA_PLOT_MAX_FAMILY + 1);
            return LSA_PLOT_BAD_INPUT;
        }
        c->others[c->nothers++] = (pick){(long)k, (long)k + 1, -1};
    }
    if (req->y && c->nothers > 1) {
        lsa_text_addf(err,
                      "%s: besides '%s' and '%s' the sweep has the axis '%s': a heatmap "
                      "has two axes (draw curves with --by instead)",
                      t->path, t->header[c->x.col], t->header[c->others[0].col],
                      t->header[c->others[1].col]);
        return LSA_PLOT_BAD_INPUT;
    }
    return LSA_PLOT_OK;
}

/* Log axes where the values drawn are log-spaced (an axis given as
 * logspace, or values found so), and for curves where they span two
 * decades. */
static void choose_scales(lsa_sweep_layout *l, const lsa_sweep_grid *g, const choice *c)
{
    int map = l->kind == LSA_LAYOUT_MAP;
    const pick *x = &c->x, *y = &c->others[0];
    l->x.log = (x->coupled < 0 && g->axes[x->axis].logspace) ||
               log_spaced(l->x.values, l->x.count) ||
               (!map && spans_decades(l->x.values, l->x.count));
    if (map)
        l->y.log =
            (y->coupled < 0 && g->axes[y->axis].logspace) || log_spaced(l->y.values, l->y.count);
}

static int lay_out(lsa_sweep_layout *l, const lsa_table *t, const lsa_sweep_grid *g,
                   const lsa_layout_request *req, const size_t *index, lsa_text *err)
{
    choice c;
    int rc = choose(t, g, req, index, &c, err);
    if (rc != LSA_PLOT_OK) return rc;
    int map = c.nothers == 1 && !req->by &&
              (req->y || g->axes[c.others[0].axis].count > LSA_PLOT_MAX_CURVES);
    l->kind = map ? LSA_LAYOUT_MAP : LSA_LAYOUT_LINES;
    if (set_axis(&l->x, t, g, &c.x) != 0 || (map && set_axis(&l->y, t, g, &c.others[0]) != 0)) {
        lsa_text_addf(err, "out of memory");
        return LSA_PLOT_INTERNAL;
    }
    if (too_few(t, &l->x, "--x", err) || (map && too_few(t, &l->y, "--y", err)))
        return LSA_PLOT_BAD_INPUT;
    if (!map) {
        l->nfamily = c.nothers;
        for (size_t k = 0; k < c.nothers; k++) l->family[k] = c.others[k].col;
        if (number_curves(l, g, c.others, index, t->nrows) != 0) {
            lsa_text_addf(err, "out of memory");
            return LSA_PLOT_INTERNAL;
        }
    }
    if (!req->linear) choose_scales(l, g, &c);
    return LSA_PLOT_OK;
}

static int lay_out_grid(lsa_sweep_layout *l, const lsa_table *t, const lsa_sweep_grid *g,
                        const lsa_layout_request *req, lsa_text *err)
{
    int rc = check_columns(t, g, l->first_status, err);
    if (rc != LSA_PLOT_OK) return rc;
    size_t *index = malloc((t->nrows * g->naxes + 1) * sizeof *index);
    if (!index) {
        lsa_text_addf(err, "out of memory");
        return LSA_PLOT_INTERNAL;
    }
    rc = grid_indices(t, g, index, err);
    if (rc == LSA_PLOT_OK) rc = lay_out(l, t, g, req, index, err);
    free(index);
    return rc;
}

int lsa_sweep_layout_make(lsa_sweep_layout *l, const lsa_table *t, const lsa_layout_request *req,
                          lsa_text *err)
{
    memset(l, 0, sizeof *l);
    l->x.col = l->y.col = -1;
    int rc = check_header(t, &l->first_status, err);
    if (rc != LSA_PLOT_OK) return rc;
    lsa_sweep_grid g;
    rc = lsa_sweep_grid_read(&g, t->path, err);
    if (rc != LSA_PLOT_OK) return rc;
    rc = lay_out_grid(l, t, &g, req, err);
    lsa_sweep_grid_free(&g);
    if (rc != LSA_PLOT_OK) lsa_sweep_layout_free(l);
    return rc;
}

void lsa_sweep_layout_free(lsa_sweep_layout *l)
{
    free(l->x.values);
    free(l->y.values);
    free(l->curve);
    l->x.values = l->y.values = NULL;
    l->curve = NULL;
}

long lsa_axis_index(const lsa_axis *a, double v)
{
    size_t lo = 0, hi = a->count;
    while (lo < hi) {
        size_t mid = lo + (hi - lo) / 2;
        if (a->values[mid] < v)
            lo = mid + 1;
        else
            hi = mid;
    }
    return lo < a->count && a->values[lo] == v ? (long)lo : -1;
}
