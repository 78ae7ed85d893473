/* sweep_point.c — one sweep point on one thread: its parameter values,
 * its plugin instances, both simulations. */
#include <string.h>

#include "sweep/sweep_point.h"
#include "system/system.h"

int lsa_sweep_worker_init(lsa_sweep_worker *w, const lsa_model *model)
{
    memset(w, 0, sizeof *w);
    w->model = model;
    lsa_diag_init(&w->diag);
    w->workspace = lsa_workspace_new();
    if (!w->workspace || lsa_point_values_alloc(model, &w->values) != 0) {
        lsa_sweep_worker_free(w);
        return -1;
    }
    return 0;
}

void lsa_sweep_worker_free(lsa_sweep_worker *w)
{
    lsa_workspace_free(w->workspace);
    lsa_point_values_free(&w->values);
    lsa_diag_free(&w->diag);
    memset(w, 0, sizeof *w);
}

/* Messages of an earlier point (a component's warning) are not this one's. */
static void forget_messages(lsa_diag *d)
{
    lsa_diag_free(d);
    lsa_diag_init(d);
}

void lsa_point_result_free(lsa_point_result *r) { forget_messages(&r->why); }

/* The messages a plugin reported at this point, for its reason. */
static void reject_from_diag(lsa_point_result *r, lsa_diag *d)
{
    r->valid = 0;
    lsa_diag_append(&r->why, d);
    if (!r->why.errors) lsa_diag_error(&r->why, (lsa_pos){0}, "a component could not be created");
    forget_messages(d);
}

static void record_coupled(const lsa_sweep_worker *w, lsa_point_result *r)
{
    const lsa_sweep *s = &w->model->sweep;
    for (size_t k = 0; k < s->nexpressions; k++)
        r->coupled[k] = w->values.values[s->expressions[k].role][s->expressions[k].param];
}

int lsa_sweep_point_values(lsa_sweep_worker *w, size_t index, lsa_point_result *r)
{
    const lsa_model *m = w->model;
    r->index = index;
    r->valid = 1;
    forget_messages(&r->why);
    lsa_sweep_coordinates(&m->sweep, index, r->coord);
    if (lsa_model_point(m, index, &w->values, &r->why) != 0) {
        r->valid = 0;
        return -1;
    }
    record_coupled(w, r);
    return 0;
}

/* Direct actuation, or an earlier point's same direct system's result
 * (direct_reuse.h) when there is no time series to record. */
static int simulate_direct(lsa_sweep_worker *w, const lsa_system *sys, const lsa_series *s,
                           lsa_result *r)
{
    lsa_direct_reuse *reuse = s ? NULL : w->direct_reuse;
    if (reuse && lsa_direct_reuse_find(reuse, sys, w->values.values, r)) return 0;
    int rc = lsa_simulate_direct(sys, &w->model->solver, w->workspace, r, s);
    if (reuse && rc == 0) lsa_direct_reuse_keep(reuse, sys, w->values.values, r);
    return rc;
}

static int simulate(lsa_sweep_worker *w, const lsa_system *sys, int system,
                    const lsa_series *const *series, lsa_point_result *r)
{
    const lsa_series *s = series ? series[system] : NULL;
    return system == LSA_SWEEP_LAMSA
               ? lsa_simulate_lamsa(sys, &w->model->solver, w->workspace, &r->lamsa, s)
               : simulate_direct(w, sys, s, &r->direct);
}

void lsa_sweep_point_simulate(lsa_sweep_worker *w, unsigned systems,
                              const lsa_series *const *series, lsa_point_result *r)
{
    lsa_system sys;
    forget_messages(&w->diag);
    if (lsa_model_system_create(&sys, w->model, &w->values, &w->diag) != 0) {
        reject_from_diag(r, &w->diag);
        return;
    }
    for (int k = LSA_SWEEP_LAMSA; k <= LSA_SWEEP_DIRECT; k++)
        if ((systems >> k & 1u) && simulate(w, &sys, k, series, r) != 0) {
            reject_from_diag(r, &w->diag); /* a component's prepare reported an error */
            break;
        }
    lsa_system_destroy(&sys);
}

void lsa_sweep_point(lsa_sweep_worker *w, size_t index, lsa_point_result *r)
{
    if (lsa_sweep_point_values(w, index, r) == 0)
        lsa_sweep_point_simulate(w, LSA_SWEEP_BOTH, NULL, r);
}
