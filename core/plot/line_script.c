/* line_script.c — a metric against one sweep axis, after Fig. 3 of Cook et
 * al. 2022: LaMSA and direct actuation in one plot, log-log by default, one
 * curve per value of a second axis (with few values) if there is one; with
 * --zone the LaMSA/direct ratio against the axis.  See plot.h. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "plot/plot.h"

#define LAMSA_COLOUR "#1f78b4"
#define DIRECT_COLOUR "#e31a1c"
#define RATIO_COLOUR "#333333"

typedef struct line_series {
    long col;
    const char *var;   /* the script variable naming its column */
    const char *label; /* "LaMSA" */
    const char *colour;
} line_series;

/* Whether every finite value is positive (and there is one). */
static int all_positive(const double *v, size_t n)
{
    size_t finite = 0;
    for (size_t i = 0; i < n; i++)
        if (isfinite(v[i])) {
            if (v[i] <= 0) return 0;
            finite++;
        }
    return finite > 0;
}

/* The largest |ln v| over finite positive values, as a symmetric range
 * [1/r, r] around 1 (a little wider than the data). */
static double ratio_range(const double *v, size_t n)
{
    double m = 0;
    for (size_t i = 0; i < n; i++)
        if (isfinite(v[i]) && v[i] > 0) m = fmax(m, fabs(log(v[i])));
    return m > 0 ? exp(m * 1.05) : 2.0;
}

/* The rows of curve c: row-major sweeps make them an arithmetic
 * progression (every s-th row from r0 to r1); 0 if they are not. */
static int progression(const lsa_sweep_layout *l, size_t nrows, size_t c, size_t *s, size_t *r0,
                       size_t *r1)
{
    size_t n = 0, prev = 0;
    *s = 1;
    for (size_t r = 0; r < nrows; r++) {
        if (l->curve[r] != c) continue;
        if (n == 0)
            *r0 = r;
        else if (n == 1)
            *s = r - prev;
        else if (r - prev != *s)
            return 0;
        prev = r;
        n++;
    }
    *r1 = prev;
    return n > 0;
}

/* Whether every family cell of the row holds a value (a coupled column's
 * is empty at a bad_parameter point). */
static int family_values(const lsa_table *t, const lsa_sweep_layout *l, size_t row)
{
    double v;
    for (size_t k = 0; k < l->nfamily; k++)
        if (lsa_parameter_value(t, row, (size_t)l->family[k], &v) != 0) return 0;
    return 1;
}

/* The row labelling curve c: its first with values in the family
 * columns, else its first. */
static size_t first_row(const lsa_table *t, const lsa_sweep_layout *l, size_t c)
{
    size_t first = t->nrows;
    for (size_t r = 0; r < t->nrows; r++) {
        if (l->curve[r] != c) continue;
        if (family_values(t, l, r)) return r;
        if (first == t->nrows) first = r;
    }
    return first;
}

/* The name of a family column in labels: the parameter without its role
 * ("v_max" of "loading_motor.v_max [m/s]") when no other family column
 * has the same, else the column name without its unit. */
static void short_name(const lsa_table *t, const lsa_sweep_layout *l, size_t k, const char **s,
                       int *len)
{
    const char *full = t->header[l->family[k]];
    const char *unit = strstr(full, " [");
    int full_len = unit ? (int)(unit - full) : (int)strlen(full);
    const char *dot = memchr(full, '.', (size_t)full_len);
    *s = full;
    *len = full_len;
    if (!dot) return;
    const char *tail = dot + 1;
    int tail_len = full_len - (int)(tail - full);
    for (size_t j = 0; j < l->nfamily; j++) {
        if (j == k) continue;
        const char *o;
        int olen;
        const char *other = t->header[l->family[j]], *ou = strstr(other, " [");
        int other_len = ou ? (int)(ou - other) : (int)strlen(other);
        const char *od = memchr(other, '.', (size_t)other_len);
        o = od ? od + 1 : other;
        olen = other_len - (int)(o - other);
        if (olen == tail_len && strncmp(o, tail, (size_t)tail_len) == 0) return;
    }
    *s = tail;
    *len = tail_len;
}

/* "LaMSA: F1 = v1, F2 = v2" for a curve's label. */
static void curve_label(char *buf, size_t n, const lsa_table *t, const lsa_sweep_layout *l,
                        size_t row, const char *system)
{
    size_t len = (size_t)snprintf(buf, n, "%s", system);
    for (size_t k = 0; k < l->nfamily && len < n; k++) {
        const char *name;
        int name_len;
        short_name(t, l, k, &name, &name_len);
        double v;
        lsa_parameter_value(t, row, (size_t)l->family[k], &v);
        char value[64];
        if (isfinite(v))
            snprintf(value, sizeof value, "%g", v);
        else
            snprintf(value, sizeof value, "%s", v < 0 ? "-inf" : "inf");
        len += (size_t)snprintf(buf + len, n - len, "%s %.*s = %s", k ? "," : ":", name_len, name,
                                value);
    }
}

/* The filter picking a curve's rows when they are no progression. */
static void write_filter(FILE *f, const lsa_table *t, const lsa_sweep_layout *l, size_t row)
{
    for (size_t k = 0; k < l->nfamily; k++) {
        double v;
        lsa_parameter_value(t, row, (size_t)l->family[k], &v);
        if (isfinite(v))
            fprintf(f, "%sis(F%zu, %.17g)", k ? " && " : "", k + 1, v);
        else {
            fprintf(f, "%sstrcol(F%zu) eq ", k ? " && " : "", k + 1);
            lsa_gp_quote(f, lsa_table_cell(t, row, (size_t)l->family[k]));
        }
    }
}

static void write_curves(FILE *f, const lsa_sweep_plot *p, const line_series *s, size_t ns)
{
    const lsa_table *t = p->table;
    const lsa_sweep_layout *l = p->layout;
    const char *sep = "plot ";
    int filtered = 0;
    for (size_t c = 0; c < l->ncurves && l->nfamily; c++) {
        size_t st, r0, r1;
        filtered |= !progression(l, t->nrows, c, &st, &r0, &r1);
    }
    if (l->nfamily)
        fputs("# one curve per combination of the F columns' values: the rows from\n"
              "# `every STEP::FIRST::LAST` (rows counted from 0 after the header)\n",
              f);
    if (filtered)
        fputs("# or picked by a filter (NaN elsewhere, skipped as missing)\n"
              "set datafile missing NaN\n",
              f);
    for (size_t c = 0; c < l->ncurves; c++)
        for (size_t i = 0; i < ns; i++) {
            size_t st, r0, r1, row = first_row(t, l, c);
            int every = l->nfamily && progression(l, t->nrows, c, &st, &r0, &r1);
            fprintf(f, "%sfile", sep);
            if (every) fprintf(f, " every %zu::%zu::%zu", st, r0, r1);
            fputs(" using (column(X)):(", f);
            if (l->nfamily && !every) {
                write_filter(f, t, l, row);
                fprintf(f, " ? num(%s) : NaN", s[i].var);
            } else
                fprintf(f, "num(%s)", s[i].var);
            fprintf(f, ") with linespoints lw 2 dt %zu pt %d ps 0.6 lc rgb '%s' title ", c % 5 + 1,
                    (int[]){7, 5, 9, 11, 13}[c % 5], s[i].colour);
            char label[512];
            curve_label(label, sizeof label, t, l, row, s[i].label);
            lsa_gp_quote(f, label);
            sep = ", \\\n     ";
        }
    fputc('\n', f);
}

int lsa_plot_lines_script(FILE *f, const lsa_sweep_plot *p, lsa_text *err)
{
    const lsa_table *t = p->table;
    const lsa_sweep_layout *l = p->layout;
    line_series s[2];
    size_t ns = 0;
    if (p->zone)
        s[ns++] = (line_series){
            lsa_plot_metric_column(t, "ratio", p->metric), "R",
            strcmp(p->metric, "t_to") == 0 ? "direct / LaMSA" : "LaMSA / direct", RATIO_COLOUR};
    else {
        if (p->lamsa)
            s[ns++] = (line_series){lsa_plot_metric_column(t, "lamsa", p->metric), "L", "LaMSA",
                                    LAMSA_COLOUR};
        if (p->direct)
            s[ns++] = (line_series){lsa_plot_metric_column(t, "direct", p->metric), "D", "direct",
                                    DIRECT_COLOUR};
    }
    for (size_t i = 0; i < ns; i++)
        if (s[i].col < 0) {
            lsa_text_addf(err, "%s: no column '%s.%s'", t->path,
                          p->zone              ? "ratio"
                          : i == 0 && p->lamsa ? "lamsa"
                                               : "direct",
                          p->metric);
            return LSA_PLOT_BAD_INPUT;
        }
    /* All the values drawn: log y only if all are positive. */
    double *values = malloc((ns * t->nrows + 1) * sizeof *values);
    if (!values) {
        lsa_text_addf(err, "out of memory");
        return LSA_PLOT_INTERNAL;
    }
    size_t finite = 0;
    for (size_t i = 0; i < ns; i++) {
        double *v;
        size_t nf;
        int rc = lsa_table_numbers(t, (size_t)s[i].col, &v, &nf, err);
        if (rc != LSA_PLOT_OK) {
            free(values);
            return rc;
        }
        memcpy(values + i * t->nrows, v, t->nrows * sizeof *v);
        finite += nf;
        free(v);
    }
    if (finite == 0) {
        lsa_text_addf(err, "%s: no point has a value of %s (see the status columns)", t->path,
                      t->header[s[0].col]);
        free(values);
        return LSA_PLOT_BAD_INPUT;
    }
    int ylog = !p->linear && all_positive(values, ns * t->nrows);
    double r = p->zone ? ratio_range(values, ns * t->nrows) : 0;
    free(values);

    const char *xname = t->header[l->x.col];
    char what[512], title[512];
    const char *doc = lsa_plot_metric_doc(p->metric, NULL);
    snprintf(what, sizeof what, "%s%s against %s, from the sweep result %s",
             p->zone ? "the LaMSA/direct ratio of " : "", p->metric, xname, p->csv_name);
    lsa_gp_preamble(f, p->stem, what, 900,
                    l->nfamily ? 600 + 20 * (int)(l->ncurves < 12 ? l->ncurves : 12) : 600);
    fputs("file = dir . ", f);
    lsa_gp_quote(f, p->csv_name);
    fputc('\n', f);
    lsa_gp_string_var(f, "X", xname, "the axis");
    for (size_t i = 0; i < ns; i++) lsa_gp_string_var(f, s[i].var, t->header[s[i].col], s[i].label);
    for (size_t k = 0; k < l->nfamily; k++) {
        char name[32];
        snprintf(name, sizeof name, "F%zu", k + 1);
        lsa_gp_string_var(f, name, t->header[l->family[k]], "a curve per value");
    }
    if (l->nfamily) fputs("is(c, v) = abs(column(c) - v) <= 1e-9 * abs(v)  # column c is v\n", f);
    fputc('\n', f);
    if (l->x.log)
        fputs("set logscale x; set format x '%g'\n", f);
    else if (!p->linear)
        fputs("# linear x: the axis has values <= 0\n", f);
    if (ylog)
        fputs("set logscale y; set format y '%g'\n", f);
    else if (!p->linear)
        fputs("# linear y: some values are <= 0\n", f);
    fputs("set xlabel X\n", f);
    if (p->zone) {
        char ylabel[128];
        snprintf(ylabel, sizeof ylabel, "%s %s", p->metric, s[0].label);
        fputs("set ylabel ", f);
        lsa_gp_quote(f, ylabel);
        fprintf(f,
                "\n# a range symmetric around 1 (in log): above 1 LaMSA does better\n"
                "r = %.6g\n"
                "set yrange [1/r:r]\n"
                "set object 1 rectangle from graph 0, first 1 to graph 1, graph 1 behind "
                "fc rgb '#d1e5f0' fs solid 1.0 noborder\n"
                "set object 2 rectangle from graph 0, graph 0 to graph 1, first 1 behind "
                "fc rgb '#fddbc7' fs solid 1.0 noborder\n"
                "set arrow 1 from graph 0, first 1 to graph 1, first 1 nohead lw 1.5 lc rgb "
                "'black' front\n"
                "set label 1 'LaMSA does better' at graph 0.02, graph 0.95 front\n"
                "set label 2 'direct actuation does better' at graph 0.02, graph 0.05 front\n",
                r);
        snprintf(title, sizeof title, "LaMSA zone: %s, %s", p->metric, s[0].label);
    } else {
        char *unit = lsa_plot_column_unit(t->header[s[0].col]);
        char ylabel[128];
        snprintf(ylabel, sizeof ylabel, "%s %s", p->metric, unit ? unit : "");
        free(unit);
        fputs("set ylabel ", f);
        lsa_gp_quote(f, ylabel);
        fputc('\n', f);
        snprintf(title, sizeof title, "%s%s%s", p->metric, doc ? ": " : "", doc ? doc : "");
    }
    fputs("set title ", f);
    lsa_gp_quote(f, title);
    fputs("\nset grid\n", f);
    if (l->nfamily) {
        /* the curves' key below the plot, LaMSA and direct side by side */
        fprintf(f, "set key below maxcols %zu title ", ns);
        char keytitle[512];
        size_t len = (size_t)snprintf(keytitle, sizeof keytitle, "curves by");
        for (size_t k = 0; k < l->nfamily && len < sizeof keytitle; k++)
            len += (size_t)snprintf(keytitle + len, sizeof keytitle - len, "%s %s", k ? "," : "",
                                    t->header[l->family[k]]);
        lsa_gp_quote(f, keytitle);
        fputs("\n", f);
    } else
        fputs("set key outside right top\n", f);
    fputc('\n', f);
    write_curves(f, p, s, ns);
    fputs("unset output\n", f);
    return LSA_PLOT_OK;
}
