/* lamsa_sweep.c — the MEX function lamsa_sweep (docs/octave-matlab.md): a
 * model file's sweep grid (docs/sweeps.md), every point run as `lamsa
 * sweep` runs it, into a struct with a column vector per column of the
 * sweep CSV, named as its header without units ("lamsa.v_to [m/s]" ->
 * lamsa_v_to, "load.mass [kg]" -> load_mass): point (0-based, as the
 * CSV's), the axes, the coupled parameters, lamsa_status and
 * direct_status (cellstr; "bad_parameter" for a point that could not be
 * made), lamsa_loading_limit (cellstr: what set y0, '' where the spring
 * was not loaded), lamsa_*, direct_* and ratio_* (NaN where the CSV is empty).
 *   s = lamsa_sweep('fig3.yaml', 'latch.mu', 0.1, struct('plugin_path', 'p'))
 * Errors: lamsa:model (FILE:LINE:COL), lamsa:usage. */
#include "lamsa_mex.h"

#include <stdio.h>

/* The struct's columns, each N x 1, as they are filled point by point. */
typedef struct columns {
    double *point, **axis, **coupled;
    double **metric[2]; /* per system, per metric index (NULL: not reported) */
    double **ratio;     /* per metric index (NULL: no ratio)                 */
    mxArray *status[2];
    mxArray *loading_limit;
} columns;

static double *numeric(mxArray *out, const char *name, size_t points)
{
    mxArray *column = mxCreateDoubleMatrix(points, 1, mxREAL);
    double *v = mxGetPr(column);
    for (size_t i = 0; i < points; i++) v[i] = mxGetNaN();
    lamsa_mex_put(out, name, column);
    return v;
}

static double *prefixed(mxArray *out, const char *prefix, const char *name, size_t points)
{
    char full[128];
    snprintf(full, sizeof full, "%s_%s", prefix, name);
    return numeric(out, full, points);
}

static const char *const system_names[2] = {"lamsa", "direct"};

static void make_columns(mxArray *out, const lamsa_sweep *sw, columns *c)
{
    size_t n = lamsa_sweep_points(sw), metrics = lamsa_metric_count();
    c->point = numeric(out, "point", n);
    c->axis = mxMalloc((lamsa_sweep_axis_count(sw) + 1) * sizeof *c->axis);
    for (size_t k = 0; k < lamsa_sweep_axis_count(sw); k++)
        c->axis[k] = numeric(out, lamsa_sweep_axis(sw, k, NULL, NULL), n);
    c->coupled = mxMalloc((lamsa_sweep_coupled_count(sw) + 1) * sizeof *c->coupled);
    for (size_t k = 0; k < lamsa_sweep_coupled_count(sw); k++)
        c->coupled[k] = numeric(out, lamsa_sweep_coupled(sw, k, NULL), n);
    for (int s = 0; s < 2; s++) {
        char name[32];
        snprintf(name, sizeof name, "%s_status", system_names[s]);
        c->status[s] = mxCreateCellMatrix(n, 1);
        lamsa_mex_put(out, name, c->status[s]);
    }
    c->loading_limit = mxCreateCellMatrix(n, 1);
    lamsa_mex_put(out, "lamsa_loading_limit", c->loading_limit);
    for (int s = 0; s < 2; s++) {
        c->metric[s] = mxCalloc(metrics, sizeof *c->metric[s]);
        for (size_t m = 0; m < metrics; m++)
            if (lamsa_metric_reported(m, (lamsa_system_kind)s))
                c->metric[s][m] = prefixed(out, system_names[s], lamsa_metric_name(m, NULL), n);
    }
    c->ratio = mxCalloc(metrics, sizeof *c->ratio);
    for (size_t m = 0; m < metrics; m++)
        if (lamsa_metric_reported(m, LAMSA_SYSTEM_DIRECT))
            c->ratio[m] = prefixed(out, "ratio", lamsa_metric_name(m, NULL), n);
}

/* Point i's numbers from its simulation, both systems run. */
static void fill_results(const lamsa_sweep *sw, lamsa_simulation *sim, const lamsa_status st[2],
                         size_t i, columns *c)
{
    for (size_t k = 0; k < lamsa_sweep_coupled_count(sw); k++)
        lamsa_simulation_get(sim, lamsa_sweep_coupled(sw, k, NULL), &c->coupled[k][i]);
    for (int s = 0; s < 2; s++) {
        mxSetCell(c->status[s], i, mxCreateString(lamsa_status_name(st[s])));
        for (size_t m = 0; m < lamsa_metric_count(); m++)
            if (c->metric[s][m])
                lamsa_simulation_metric(sim, (lamsa_system_kind)s, lamsa_metric_name(m, NULL),
                                        &c->metric[s][m][i]);
    }
    mxSetCell(c->loading_limit, i,
              mxCreateString(lamsa_simulation_loading_limit(sim, LAMSA_SYSTEM_LAMSA)));
    for (size_t m = 0; m < lamsa_metric_count(); m++)
        if (c->ratio[m]) lamsa_simulation_ratio(sim, lamsa_metric_name(m, NULL), &c->ratio[m][i]);
}

static void run_point(lamsa_sweep *sw, size_t i, double *coord, columns *c)
{
    c->point[i] = (double)i;
    lamsa_sweep_coordinates(sw, i, coord);
    for (size_t k = 0; k < lamsa_sweep_axis_count(sw); k++) c->axis[k][i] = coord[k];
    lamsa_simulation *sim = lamsa_sweep_simulation(sw, i);
    lamsa_status st[2];
    if (sim && lamsa_simulation_run(sim, LAMSA_SYSTEM_LAMSA, &st[0]) == 0 &&
        lamsa_simulation_run(sim, LAMSA_SYSTEM_DIRECT, &st[1]) == 0) {
        fill_results(sw, sim, st, i, c);
    } else {
        for (int s = 0; s < 2; s++) mxSetCell(c->status[s], i, mxCreateString("bad_parameter"));
        mxSetCell(c->loading_limit, i, mxCreateString(""));
    }
    lamsa_simulation_free(sim);
}

void mexFunction(int nlhs, mxArray *plhs[], int nrhs, const mxArray *prhs[])
{
    (void)nlhs;
    lamsa_mex_call call;
    lamsa_mex_parse(nrhs, prhs, "lamsa_sweep", &call);
    lamsa_context *ctx = lamsa_mex_context(&call);
    lamsa_sweep *sw = lamsa_sweep_load(ctx, call.model, (const char *const *)call.sets, call.nsets);
    if (!sw) lamsa_mex_fail(ctx, "lamsa:model");
    size_t seen = lamsa_mex_warn(ctx, 0, 0);
    mxArray *out = lamsa_mex_struct();
    columns c;
    make_columns(out, sw, &c);
    double *coord = mxMalloc((lamsa_sweep_axis_count(sw) + 1) * sizeof *coord);
    for (size_t i = 0; i < lamsa_sweep_points(sw); i++) {
        run_point(sw, i, coord, &c);
        seen = lamsa_mex_warn(ctx, seen, 1); /* a bad point's why */
    }
    plhs[0] = out;
    lamsa_sweep_free(sw);
    lamsa_context_free(ctx);
}
