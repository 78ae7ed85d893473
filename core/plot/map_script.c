/* map_script.c — a metric over a 2-D sweep as a heatmap (one cell per
 * point, log axes where the values are log-spaced, a colour bar with the
 * unit), or with --zone the LaMSA-zone map: the LaMSA/direct ratio on a
 * diverging log colour scale centred at 1 with the ratio = 1 contour.
 * See plot.h. */
#define _DEFAULT_SOURCE
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "plot/plot.h"

#define MISSING_COLOUR "gray70"

/* Whether consecutive values step uniformly (in log when log_axis). */
static int uniform(const double *v, size_t n, int log_axis, double *step)
{
    double lo = INFINITY, hi = -INFINITY;
    for (size_t i = 1; i < n; i++) {
        double d = log_axis ? log(v[i] / v[i - 1]) : v[i] - v[i - 1];
        lo = fmin(lo, d);
        hi = fmax(hi, d);
    }
    *step = (lo + hi) / 2;
    return hi - lo <= 1e-6 * fabs(*step);
}

/* Defines NAMElo(v), NAMEhi(v): the edges of the cell around an axis
 * value (halfway to its neighbours, geometrically on a log axis), and
 * returns the outer edges in *first, *last. */
static void write_edges(FILE *f, const char *name, const lsa_axis *a, double *first, double *last)
{
    const double *v = a->values;
    size_t n = a->count;
    double step;
    if (n < 2) { /* not an axis (the layout needs two values): a unit cell */
        fprintf(f, "%slo(v) = v - 0.5; %shi(v) = v + 0.5\n", name, name);
        *first = n ? v[0] - 0.5 : 0;
        *last = n ? v[0] + 0.5 : 1;
        return;
    }
    if (uniform(v, n, a->log, &step)) {
        if (a->log) {
            double s = exp(step / 2);
            fprintf(f, "%slo(v) = v / %.17g; %shi(v) = v * %.17g\n", name, s, name, s);
            *first = v[0] / s;
            *last = v[n - 1] * s;
        } else {
            fprintf(f, "%slo(v) = v - %.17g; %shi(v) = v + %.17g\n", name, step / 2, name,
                    step / 2);
            *first = v[0] - step / 2;
            *last = v[n - 1] + step / 2;
        }
        return;
    }
    double *mid = malloc(n * sizeof *mid);
    if (!mid) return;
    for (size_t k = 1; k < n; k++) mid[k] = a->log ? sqrt(v[k - 1] * v[k]) : (v[k - 1] + v[k]) / 2;
    *first = a->log ? v[0] * v[0] / mid[1] : 2 * v[0] - mid[1];
    *last = a->log ? v[n - 1] * v[n - 1] / mid[n - 1] : 2 * v[n - 1] - mid[n - 1];
    fprintf(f, "# the axis is not uniformly spaced: edges halfway between the values\n%slo(v) = ",
            name);
    for (size_t k = 1; k < n; k++)
        fprintf(f, "v < %.17g ? %.17g : ", mid[k], k == 1 ? *first : mid[k - 1]);
    fprintf(f, "%.17g\n%shi(v) = ", mid[n - 1], name);
    for (size_t k = 1; k < n; k++) fprintf(f, "v < %.17g ? %.17g : ", mid[k], mid[k]);
    fprintf(f, "%.17g\n", *last);
    free(mid);
}

typedef struct grid {
    double *z; /* nx * ny, NaN where no point has a value */
    int missing;
    double zmin, zmax; /* over finite values */
    int positive;      /* every finite value > 0 */
} grid;

static int fill_grid(grid *g, const lsa_sweep_plot *p, const double *values, lsa_text *err)
{
    const lsa_table *t = p->table;
    const lsa_sweep_layout *l = p->layout;
    size_t nx = l->x.count, ny = l->y.count;
    g->z = malloc(nx * ny * sizeof *g->z);
    if (!g->z) {
        lsa_text_addf(err, "out of memory");
        return LSA_PLOT_INTERNAL;
    }
    for (size_t k = 0; k < nx * ny; k++) g->z[k] = NAN;
    for (size_t r = 0; r < t->nrows; r++) {
        double xv, yv;
        lsa_table_number(t, r, (size_t)l->x.col, &xv);
        lsa_table_number(t, r, (size_t)l->y.col, &yv);
        long i = lsa_axis_index(&l->x, xv), j = lsa_axis_index(&l->y, yv);
        if (i >= 0 && j >= 0) g->z[(size_t)i * ny + (size_t)j] = values[r];
    }
    g->zmin = INFINITY;
    g->zmax = -INFINITY;
    g->positive = 1;
    g->missing = 0;
    for (size_t k = 0; k < nx * ny; k++) {
        if (!isfinite(g->z[k])) {
            g->missing = 1;
            continue;
        }
        g->zmin = fmin(g->zmin, g->z[k]);
        g->zmax = fmax(g->zmax, g->z[k]);
        if (g->z[k] <= 0) g->positive = 0;
    }
    return LSA_PLOT_OK;
}

/* The ratio = 1 contour as a datablock; returns the number of segments. */
static size_t write_contour(FILE *f, const lsa_sweep_layout *l, const grid *g)
{
    size_t n = l->x.count * l->y.count;
    double *lz = malloc(n * sizeof *lz);
    char *text = NULL;
    size_t len = 0, segments = 0;
    FILE *mem = lz ? open_memstream(&text, &len) : NULL;
    if (mem) {
        for (size_t k = 0; k < n; k++) lz[k] = g->z[k] > 0 ? log(g->z[k]) : NAN;
        segments = lsa_contour_zero(mem, l->x.values, l->x.count, l->x.log, l->y.values, l->y.count,
                                    l->y.log, lz);
        fclose(mem);
    }
    if (segments > 0)
        fprintf(f,
                "# the ratio = 1 contour, computed by `lamsa plot --zone` from the grid\n"
                "# (marching squares on log(ratio)); rerun it after changing the CSV\n"
                "$ratio_one << EOD\nx,y\n%sEOD\n",
                text);
    else
        fputs("# the ratio is on one side of 1 everywhere: no ratio = 1 contour\n", f);
    free(text);
    free(lz);
    return segments;
}

static void write_zone_colours(FILE *f, const grid *g)
{
    double m = 0;
    if (isfinite(g->zmin) && g->zmin > 0) m = fmax(fabs(log(g->zmin)), fabs(log(g->zmax)));
    double r = m > 0 ? exp(m * 1.02) : 2.0;
    fprintf(f,
            "# a diverging palette centred at ratio = 1 on a log scale symmetric around 1:\n"
            "# red where direct actuation does better, blue where LaMSA does\n"
            "r = %.6g\n"
            "set logscale cb\n"
            "set cbrange [1/r:r]\n"
            "set palette defined (0 '#b2182b', 0.25 '#ef8a62', 0.5 '#f7f7f7', "
            "0.75 '#67a9cf', 1 '#2166ac')\n",
            r);
    if (r < 10) fputs("set cbtics (1/r, 1/sqrt(r), 1, sqrt(r), r)\nset format cb '%.3g'\n", f);
}

int lsa_plot_map_script(FILE *f, const lsa_sweep_plot *p, lsa_text *err)
{
    const lsa_table *t = p->table;
    const lsa_sweep_layout *l = p->layout;
    const char *system = p->zone ? "ratio" : p->lamsa ? "lamsa" : "direct";
    long col = lsa_plot_metric_column(t, system, p->metric);
    if (col < 0) {
        lsa_text_addf(err, "%s: no column '%s.%s'", t->path, system, p->metric);
        return LSA_PLOT_BAD_INPUT;
    }
    double *values;
    size_t finite;
    int rc = lsa_table_numbers(t, (size_t)col, &values, &finite, err);
    if (rc != LSA_PLOT_OK) return rc;
    if (finite == 0) {
        lsa_text_addf(err, "%s: no point has a value of %s (see the status columns)", t->path,
                      t->header[col]);
        free(values);
        return LSA_PLOT_BAD_INPUT;
    }
    grid g = {0};
    rc = fill_grid(&g, p, values, err);
    free(values);
    if (rc != LSA_PLOT_OK) return rc;

    const char *ratio_label = strcmp(p->metric, "t_to") == 0 ? "direct / LaMSA" : "LaMSA / direct";
    const char *doc = lsa_plot_metric_doc(p->metric, NULL);
    char what[512], title[512], cblabel[256];
    snprintf(what, sizeof what, "%s%s over %s and %s, from the sweep result %s",
             p->zone ? "the LaMSA zone: the LaMSA/direct ratio of " : "", p->metric,
             t->header[l->x.col], t->header[l->y.col], p->csv_name);
    if (p->zone) {
        snprintf(title, sizeof title, "LaMSA zone: %s, %s (blue: LaMSA does better)", p->metric,
                 ratio_label);
        snprintf(cblabel, sizeof cblabel, "%s %s", p->metric, ratio_label);
    } else {
        char *unit = lsa_plot_column_unit(t->header[col]);
        snprintf(title, sizeof title, "%s (%s)%s%s", p->metric,
                 p->lamsa ? "LaMSA" : "direct actuation", doc ? ": " : "", doc ? doc : "");
        snprintf(cblabel, sizeof cblabel, "%s %s", p->metric, unit ? unit : "");
        free(unit);
    }

    lsa_gp_preamble(f, p->stem, what, 900, 700);
    fputs("file = dir . ", f);
    lsa_gp_quote(f, p->csv_name);
    fputc('\n', f);
    lsa_gp_string_var(f, "X", t->header[l->x.col], "the horizontal axis");
    lsa_gp_string_var(f, "Y", t->header[l->y.col], "the vertical axis");
    lsa_gp_string_var(f, "Z", t->header[col], "the colour");
    fputs("# cell edges around each point's axis values\n", f);
    double x0 = 0, x1 = 1, y0 = 0, y1 = 1;
    write_edges(f, "x", &l->x, &x0, &x1);
    write_edges(f, "y", &l->y, &y0, &y1);
    fputc('\n', f);
    if (l->x.log) fputs("set logscale x; set format x '%g'\n", f);
    if (l->y.log) fputs("set logscale y; set format y '%g'\n", f);
    fprintf(f, "set xrange [%.17g:%.17g]\nset yrange [%.17g:%.17g]\n", x0, x1, y0, y1);
    fputs("set xlabel X\nset ylabel Y\nset cblabel ", f);
    lsa_gp_quote(f, cblabel);
    fputs("\nset title ", f);
    lsa_gp_quote(f, title);
    fputs("\nset tics out\n"
          "set bmargin at screen 0.15; set rmargin at screen 0.82\n"
          "set key at screen 0.45, screen 0.01 center bottom horizontal\n",
          f);
    size_t segments = 0;
    if (p->zone) {
        write_zone_colours(f, &g);
        segments = write_contour(f, l, &g);
    } else {
        if (!p->linear && g.positive && g.zmax >= 30 * g.zmin)
            fputs("set logscale cb; set format cb '%g'  # the values span 1.5 decades or more\n",
                  f);
        fputs("set palette defined (0 '#440154', 0.25 '#3b528b', 0.5 '#21918c', "
              "0.75 '#5ec962', 1 '#fde725')  # viridis\n",
              f);
    }
    fputs("# grey behind the cells shows where a point has no value (its status)\n"
          "set object 1 rectangle from graph 0, graph 0 to graph 1, graph 1 behind "
          "fc rgb '" MISSING_COLOUR "' fs solid 1.0 noborder\n",
          f);
    if (!g.missing && segments == 0) fputs("unset key\n", f);
    fputs("\nplot file using (column(X)):(has(Z) ? column(Y) : NaN):(xlo(column(X))):"
          "(xhi(column(X))):(ylo(column(Y))):(yhi(column(Y))):(num(Z)) \\\n"
          "     with boxxyerror fs solid 1.0 noborder lc palette notitle",
          f);
    if (g.missing)
        fputs(", \\\n     keyentry with boxes fs solid 1.0 fc rgb '" MISSING_COLOUR
              "' title 'no value'",
              f);
    if (segments > 0)
        fputs(", \\\n     $ratio_one with lines lw 2 lc rgb 'black' title 'ratio = 1'", f);
    fputs("\nunset output\n", f);
    free(g.z);
    return LSA_PLOT_OK;
}
