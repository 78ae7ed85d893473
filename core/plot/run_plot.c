/* run_plot.c — the Fig. 2-style figure (Cook et al. 2022) of the output
 * of `lamsa run -o DIR`: stacked panels against time of positions,
 * velocities and forces, with direct actuation for comparison and the end
 * of unlatching t_L marked on every panel; see plot.h. */
#define _DEFAULT_SOURCE
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "plot/plot.h"
#include "solver/results.h"

/* The time-series columns the figure uses (docs/cli.md). */
enum { C_T, C_Y, C_YDOT, C_X, C_XDOT, C_LATCH_N, C_LOAD_N, C_FSP, C_FMOTOR, C_PHASE, NCOLS };
static const char *column_name(int c)
{
    static const int sample_column[NCOLS - 1] = {
        LSA_COL_T,           LSA_COL_Y,    LSA_COL_YDOT,
        LSA_COL_X,           LSA_COL_XDOT, LSA_COL_LATCH_NORMAL,
        LSA_COL_LOAD_NORMAL, LSA_COL_F_SP, LSA_COL_F_MOTOR};
    return c == C_PHASE ? LSA_PHASE_COLUMN : lsa_sample_columns[sample_column[c]].header;
}

typedef struct series {
    lsa_table table;
    long col[NCOLS];
    double *v[NCOLS - 1]; /* the numeric columns, nrows each */
} series;

static void series_free(series *s)
{
    for (int c = 0; c < NCOLS - 1; c++) free(s->v[c]);
    lsa_table_free(&s->table);
}

static char *join(const char *dir, const char *name)
{
    size_t n = strlen(dir) + strlen(name) + 2;
    char *p = malloc(n);
    if (p) snprintf(p, n, "%s/%s", dir, name);
    return p;
}

static int load_series(series *s, const char *dir, const char *name, lsa_text *err)
{
    memset(s, 0, sizeof *s);
    char *path = join(dir, name);
    if (!path) return LSA_PLOT_INTERNAL;
    int rc = lsa_table_read(&s->table, path, err);
    if (rc == LSA_PLOT_OK && strcmp(s->table.header[0], "point") == 0) {
        lsa_text_addf(err, "%s: a sweep result, not a time series", path);
        rc = LSA_PLOT_BAD_INPUT;
    }
    for (int c = 0; rc == LSA_PLOT_OK && c < NCOLS; c++)
        if ((s->col[c] = lsa_table_column(&s->table, column_name(c))) < 0) {
            lsa_text_addf(err, "%s: not a lamsa time series (no column '%s'; see docs/cli.md)",
                          path, column_name(c));
            rc = LSA_PLOT_BAD_INPUT;
        }
    for (int c = 0; rc == LSA_PLOT_OK && c < NCOLS - 1; c++) {
        s->v[c] = malloc((s->table.nrows + 1) * sizeof *s->v[c]);
        if (!s->v[c]) rc = LSA_PLOT_INTERNAL;
        for (size_t r = 0; rc == LSA_PLOT_OK && r < s->table.nrows; r++)
            if (lsa_table_number(&s->table, r, (size_t)s->col[c], &s->v[c][r]) != 1) {
                lsa_text_addf(err, "%s:%d: column '%s': '%s' is not a number", path,
                              s->table.lines[r], column_name(c),
                              lsa_table_cell(&s->table, r, (size_t)s->col[c]));
                rc = LSA_PLOT_BAD_INPUT;
            }
    }
    free(path);
    if (rc != LSA_PLOT_OK) series_free(s);
    return rc;
}

static double max_abs(const series *s, int c, double m)
{
    for (size_t r = 0; r < s->table.nrows; r++)
        if (fabs(s->v[c][r]) > m) m = fabs(s->v[c][r]);
    return m;
}

static double max_normal(const series *s, double m)
{
    for (size_t r = 0; r < s->table.nrows; r++) {
        double n = hypot(s->v[C_LATCH_N][r], s->v[C_LOAD_N][r]);
        if (n > m) m = n;
    }
    return m;
}

/* The end of unlatching: the time of the last "unlatching" row when an
 * "actuation" row follows it (the latch released); NaN otherwise. */
static double unlatching_end(const series *s)
{
    double t_L = NAN;
    int released = 0;
    for (size_t r = 0; r < s->table.nrows; r++) {
        const char *phase = lsa_table_cell(&s->table, r, (size_t)s->col[C_PHASE]);
        if (strcmp(phase, lsa_phase_name(LSA_PHASE_UNLATCHING)) == 0) {
            t_L = s->v[C_T][r];
            released = 0;
        } else if (strcmp(phase, lsa_phase_name(LSA_PHASE_ACTUATION)) == 0)
            released = 1;
    }
    return released ? t_L : NAN;
}

/* The JSON string value after `key` ("\"model\": ") in text, decoded
 * (escapes other than \" \\ \n \t kept as written); NULL if absent. */
static char *json_string_after(const char *text, const char *key)
{
    const char *p = text ? strstr(text, key) : NULL;
    if (!p) return NULL;
    p += strlen(key);
    if (*p != '"') return NULL;
    p++;
    char *out = malloc(strlen(p) + 1), *w = out;
    if (!out) return NULL;
    for (; *p && *p != '"'; p++) {
        if (*p == '\\' && p[1]) {
            p++;
            *w++ = *p == 'n' ? ' ' : *p == 't' ? ' ' : *p;
        } else
            *w++ = *p;
    }
    *w = '\0';
    return out;
}

static char *read_text(const char *path)
{
    FILE *f = fopen(path, "r");
    if (!f) return NULL;
    char *buf = NULL;
    size_t cap = 0;
    ssize_t n = getdelim(&buf, &cap, '\0', f);
    fclose(f);
    if (n < 0) {
        free(buf);
        return NULL;
    }
    return buf;
}

/* "Cook et al. 2022, Table A1 (LaMSA: ok, direct: ok)" from metrics.json;
 * NULL when there is none. */
static char *figure_title(const char *dir)
{
    char *path = join(dir, "metrics.json");
    char *json = path ? read_text(path) : NULL;
    free(path);
    char *model = json_string_after(json, "{\"model\": ");
    char *ls = json_string_after(json, "\"lamsa\": {\"status\": ");
    char *ds = json_string_after(json, "\"direct\": {\"status\": ");
    char *title = NULL;
    if (model) {
        size_t n = strlen(model) + (ls ? strlen(ls) : 1) + (ds ? strlen(ds) : 1) + 40;
        title = malloc(n);
        if (title)
            snprintf(title, n, "%s (LaMSA: %s, direct: %s)", model, ls ? ls : "?", ds ? ds : "?");
    }
    free(model);
    free(ls);
    free(ds);
    free(json);
    return title;
}

/* `file using (column('t [s]')*ts):(EXPR) with lines STYLE title 'T'` */
static void curve(FILE *f, const char **sep, const char *file, const char *expr, const char *style,
                  const char *title)
{
    fprintf(f, "%s%s using (column('t [s]')*ts):(%s) with lines %s title ", *sep, file, expr,
            style);
    lsa_gp_quote(f, title);
    *sep = ", \\\n     ";
}

static void panel(FILE *f, double top, double bottom, int last, const char *ylabel)
{
    fprintf(f,
            "set tmargin at screen %.3f; set bmargin at screen %.3f\n"
            "set key at screen 0.70, screen %.3f left top\n",
            top, bottom, top);
    if (last)
        fputs("set format x '%g'; set xlabel sprintf('t [%s]', t_unit)\n", f);
    else
        fputs("set format x ''; unset xlabel\n", f);
    fputs("set ylabel ", f);
    lsa_gp_quote(f, ylabel);
    fputc('\n', f);
}

#define LATCH "lw 2 lc rgb '#1b9e77'"
#define LOAD "lw 2 lc rgb '#1f78b4'"
#define DIRECT "lw 2 dt 2 lc rgb '#e31a1c'"
#define NORMAL "lw 2 dt 2 lc rgb '#333333'"
#define SPRING "lw 2 lc rgb '#6a3d9a'"
#define TL_STYLE "lw 2 dt 3 lc rgb '#e7298a'"

static void write_script(FILE *f, const series *ls, const series *ds, const char *title)
{
    int have_l = ls->table.nrows > 0, have_d = ds->table.nrows > 0;
    double t_L = have_l ? unlatching_end(ls) : NAN;
    double tmax = fmax(max_abs(ls, C_T, 0), max_abs(ds, C_T, 0));
    double pmax = fmax(fmax(max_abs(ls, C_X, 0), max_abs(ls, C_Y, 0)), max_abs(ds, C_Y, 0));
    double vmax =
        fmax(fmax(max_abs(ls, C_XDOT, 0), max_abs(ls, C_YDOT, 0)), max_abs(ds, C_YDOT, 0));
    double fmax_ = fmax(fmax(max_normal(ls, 0), max_abs(ls, C_FSP, 0)), max_abs(ds, C_FMOTOR, 0));
    char tu[16], pu[16], vu[16], fu[16];
    double ts = lsa_gp_scale(tmax, "s", tu), ps = lsa_gp_scale(pmax, "m", pu);
    double vs = lsa_gp_scale(vmax, "m/s", vu), fs = lsa_gp_scale(fmax_, "N", fu);

    lsa_gp_preamble(f, "plot-run",
                    "the time series of `lamsa run -o DIR` against time, after Fig. 2 of "
                    "Cook et al. 2022",
                    900, 1050);
    fputs("lamsa = dir . 'timeseries-lamsa.csv'\n"
          "direct = dir . 'timeseries-direct.csv'\n",
          f);
    if (isfinite(t_L))
        fprintf(f,
                "# the end of unlatching [s]: the last row with phase 'unlatching'\n"
                "t_L = %.17g\n",
                t_L);
    fprintf(f,
            "# display units: the values are multiplied by these factors\n"
            "ts = %g; t_unit = '%s'\n"
            "ps = %g; p_unit = '%s'\n"
            "vs = %g; v_unit = '%s'\n"
            "fs = %g; f_unit = '%s'\n"
            "# the magnitude of the latch-load contact force from its components\n"
            "normal(a, b) = sqrt(a**2 + b**2)\n\n",
            ts, tu, ps, pu, vs, vu, fs, fu);
    fprintf(f, "set xrange [0:%.17g]\n", tmax * ts);
    fputs("set grid\n"
          "set key reverse Left samplen 3\n"
          "set lmargin at screen 0.12; set rmargin at screen 0.68\n"
          "set mytics 2\n",
          f);
    if (isfinite(t_L))
        fputs("set arrow 1 from first t_L*ts, graph 0 to first t_L*ts, graph 1 nohead " TL_STYLE
              " front\n"
              "set label 1 't_L' at first t_L*ts, graph 0.92 offset 0.5,0 tc rgb '#e7298a' front\n",
              f);
    fputs("set multiplot", f);
    if (title) {
        fputs(" title ", f);
        lsa_gp_quote(f, title);
    }
    fputs("\n\n", f);

    const char *sep;
    char ylabel[64];
    fputs("# (A) positions: the latch x, the load y (the spring coordinate)\n", f);
    snprintf(ylabel, sizeof ylabel, "position [%s]", pu);
    panel(f, 0.93, 0.66, 0, ylabel);
    fputs("plot ", f);
    sep = "";
    if (have_l) {
        curve(f, &sep, "lamsa", "column('x [m]')*ps", LATCH, "latch x");
        curve(f, &sep, "lamsa", "column('y [m]')*ps", LOAD, "load y (LaMSA)");
    }
    if (have_d) curve(f, &sep, "direct", "column('y [m]')*ps", DIRECT, "load y (direct)");
    if (isfinite(t_L))
        fputs(", \\\n     keyentry with lines " TL_STYLE " title 'end of unlatching t_L'", f);
    fputs("\n\n# (B) velocities\n", f);
    snprintf(ylabel, sizeof ylabel, "velocity [%s]", vu);
    panel(f, 0.64, 0.37, 0, ylabel);
    fputs("plot ", f);
    sep = "";
    if (have_l) {
        curve(f, &sep, "lamsa", "column('xdot [m/s]')*vs", LATCH, "latch xdot");
        curve(f, &sep, "lamsa", "column('ydot [m/s]')*vs", LOAD, "load ydot (LaMSA)");
    }
    if (have_d) curve(f, &sep, "direct", "column('ydot [m/s]')*vs", DIRECT, "load ydot (direct)");
    fputs("\n\n# (C) forces: the contact normal force N (0 after unlatching), the spring\n"
          "# force, and direct actuation's motor force\n",
          f);
    snprintf(ylabel, sizeof ylabel, "force [%s]", fu);
    panel(f, 0.35, 0.08, 1, ylabel);
    fputs("plot ", f);
    sep = "";
    if (have_l) {
        curve(f, &sep, "lamsa", "normal(column('latch_normal [N]'), column('load_normal [N]'))*fs",
              NORMAL, "contact normal N");
        curve(f, &sep, "lamsa", "column('F_sp [N]')*fs", SPRING, "spring F_sp (LaMSA)");
    }
    if (have_d)
        curve(f, &sep, "direct", "column('F_motor [N]')*fs", DIRECT, "motor force (direct)");
    fputs("\n\nunset multiplot\nunset output\n", f);
}

int lsa_plot_run_script(FILE *f, const char *dir, lsa_text *err)
{
    series ls, ds;
    int rc = load_series(&ls, dir, "timeseries-lamsa.csv", err);
    if (rc != LSA_PLOT_OK) return rc;
    rc = load_series(&ds, dir, "timeseries-direct.csv", err);
    if (rc != LSA_PLOT_OK) {
        series_free(&ls);
        return rc;
    }
    if (ls.table.nrows == 0 && ds.table.nrows == 0) {
        lsa_text_addf(err, "%s: both time series are empty: nothing to plot", dir);
        rc = LSA_PLOT_BAD_INPUT;
    } else {
        char *title = figure_title(dir);
        write_script(f, &ls, &ds, title);
        free(title);
    }
    series_free(&ls);
    series_free(&ds);
    return rc;
}
