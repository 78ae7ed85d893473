/* lamsa_run.c — the MEX function lamsa_run (docs/octave-matlab.md): one
 * model file run as `lamsa run --json` runs it, both systems, into a
 * struct:
 *   r = lamsa_run('model.yaml', 'load.mass', 0.02, ..., struct('series', false))
 *   r.status, r.reason, r.metrics, r.series     the LaMSA system
 *   r.loading_limit                             what set y0 ('' if unloaded)
 *   r.direct.{status, reason, metrics, series,  direct actuation
 *             loading_limit}                    (loading_limit always '')
 *   r.provenance                                lamsa, solver, components
 * Errors: lamsa:model (the model, FILE:LINE:COL), lamsa:run, lamsa:usage. */
#include "lamsa_mex.h"

#include <stdio.h>

static const char *const roles[] = {"loading_motor", "unlatching_motor", "spring", "latch", "load"};
static const char *const solver_settings[] = {"rtol", "atol", "max_steps", "max_evaluations"};

/* The run's time series: a column vector per column, phase a cellstr. */
static mxArray *series(const lamsa_simulation *sim, lamsa_system_kind which)
{
    size_t rows = lamsa_simulation_rows(sim, which);
    mxArray *s = lamsa_mex_struct();
    for (size_t c = 0; c < lamsa_series_column_count(); c++) {
        mxArray *column = mxCreateDoubleMatrix(rows, 1, mxREAL);
        lamsa_simulation_column(sim, which, c, mxGetPr(column));
        lamsa_mex_put(s, lamsa_series_column_name(c, NULL), column);
    }
    mxArray *phase = mxCreateCellMatrix(rows, 1);
    for (size_t r = 0; r < rows; r++)
        mxSetCell(phase, r, mxCreateString(lamsa_simulation_phase(sim, which, r)));
    lamsa_mex_put(s, "phase", phase);
    return s;
}

static mxArray *system_result(const lamsa_simulation *sim, lamsa_system_kind which,
                              lamsa_status status, int with_series)
{
    mxArray *r = lamsa_mex_struct();
    lamsa_mex_put(r, "status", mxCreateString(lamsa_status_name(status)));
    lamsa_mex_put(r, "reason", mxCreateString(lamsa_simulation_reason(sim, which)));
    lamsa_mex_put(r, "loading_limit", mxCreateString(lamsa_simulation_loading_limit(sim, which)));
    lamsa_mex_put(r, "metrics", lamsa_mex_metrics(sim, which));
    if (with_series) lamsa_mex_put(r, "series", series(sim, which));
    return r;
}

static mxArray *abi_string(unsigned major, unsigned minor)
{
    char abi[32];
    snprintf(abi, sizeof abi, "%u.%u", major, minor);
    return mxCreateString(abi);
}

/* Per role: plugin, version, ABI, file and every parameter's value (NaN:
 * a derived value the plugin computes), as `lamsa run --json` writes. */
static mxArray *component(lamsa_simulation *sim, const char *role)
{
    const char *file = NULL;
    const lamsa_component *c = lamsa_simulation_component(sim, role, &file);
    mxArray *p = lamsa_mex_struct();
    lamsa_mex_put(p, "plugin", mxCreateString(c->name));
    lamsa_mex_put(p, "version", mxCreateString(c->version));
    lamsa_mex_put(p, "abi", abi_string(c->abi_major, c->abi_minor));
    lamsa_mex_put(p, "file", mxCreateString(file ? file : ""));
    mxArray *values = lamsa_mex_struct();
    for (uint32_t i = 0; i < c->param_count; i++) {
        const char *param = lamsa_component_param(c, i)->name;
        char name[256];
        snprintf(name, sizeof name, "%s.%s", role, param);
        double v = mxGetNaN();
        lamsa_simulation_get(sim, name, &v);
        lamsa_mex_put(values, param, mxCreateDoubleScalar(v));
    }
    lamsa_mex_put(p, "parameters", values);
    return p;
}

static mxArray *provenance(lamsa_simulation *sim, const char *model_file)
{
    mxArray *p = lamsa_mex_struct();
    lamsa_mex_put(p, "lamsa", mxCreateString(lamsa_version()));
    lamsa_mex_put(p, "abi", abi_string(LAMSA_ABI_MAJOR, LAMSA_ABI_MINOR));
    lamsa_mex_put(p, "model_file", mxCreateString(model_file));
    mxArray *solver = lamsa_mex_struct();
    for (size_t i = 0; i < sizeof solver_settings / sizeof *solver_settings; i++) {
        char name[64];
        snprintf(name, sizeof name, "solver.%s", solver_settings[i]);
        double v = mxGetNaN();
        lamsa_simulation_get(sim, name, &v);
        lamsa_mex_put(solver, solver_settings[i], mxCreateDoubleScalar(v));
    }
    lamsa_mex_put(p, "solver", solver);
    mxArray *components = lamsa_mex_struct();
    for (size_t r = 0; r < sizeof roles / sizeof *roles; r++)
        lamsa_mex_put(components, roles[r], component(sim, roles[r]));
    lamsa_mex_put(p, "components", components);
    return p;
}

/* The result struct: the LaMSA system's fields, then direct, provenance. */
static mxArray *result(lamsa_simulation *sim, const lamsa_status status[2],
                       const lamsa_mex_call *call)
{
    mxArray *r = system_result(sim, LAMSA_SYSTEM_LAMSA, status[0], call->series);
    lamsa_mex_put(r, "direct", system_result(sim, LAMSA_SYSTEM_DIRECT, status[1], call->series));
    lamsa_mex_put(r, "provenance", provenance(sim, call->model));
    return r;
}

void mexFunction(int nlhs, mxArray *plhs[], int nrhs, const mxArray *prhs[])
{
    (void)nlhs;
    lamsa_mex_call call;
    lamsa_mex_parse(nrhs, prhs, "lamsa_run", &call);
    lamsa_context *ctx = lamsa_mex_context(&call);
    lamsa_simulation *sim =
        lamsa_simulation_load(ctx, call.model, (const char *const *)call.sets, call.nsets);
    if (!sim) lamsa_mex_fail(ctx, "lamsa:model");
    lamsa_simulation_record(sim, call.series);
    lamsa_status status[2];
    if (lamsa_simulation_run(sim, LAMSA_SYSTEM_LAMSA, &status[0]) != 0 ||
        lamsa_simulation_run(sim, LAMSA_SYSTEM_DIRECT, &status[1]) != 0) {
        lamsa_simulation_free(sim);
        lamsa_mex_fail(ctx, "lamsa:run");
    }
    lamsa_mex_warn(ctx, 0, 0);
    plhs[0] = result(sim, status, &call);
    lamsa_simulation_free(sim);
    lamsa_context_free(ctx);
}
