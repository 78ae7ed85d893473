/* direct.c — direct actuation: the loading motor drives the load from rest
 * (model.md §5, eq. 6), the comparison system of the paper. */
#include <math.h>

#include "solver/actuation.h"
#include "solver/budget.h"
#include "solver/report.h"
#include "solver/workspace.h"

/* sqrt(m L / F): time to cross its range (≤ 1 m) at its isometric force. */
static double direct_time_scale(const lsa_system *sys, double F0)
{
    double L = fmin(lsa_motor_range(lsa_loading_motor(sys)), 1.0);
    return sqrt(lsa_load_mass(sys, 0.0) * fmax(L, 1e-12) / F0);
}

static int run_direct(const lsa_system *sys, const lsa_solver_settings *s, lsa_integrator *it,
                      lsa_result *r, const lsa_series *series, double *t_to)
{
    if (lsa_check_load_properties(sys, r) != 0) return 0;
    const lsa_part *motor = lsa_loading_motor(sys);
    double F0 = lsa_motor_force(motor, INFINITY, 0.0, 0.0, NULL);
    if (!(F0 > 0)) {
        lsa_result_status(r, LAMSA_STATUS_NO_FORCE,
                          "the loading motor (%s) exerts no force from rest (F = %g N)",
                          motor->desc->name, F0);
        return 0;
    }
    double range = lsa_motor_range(motor);
    if (!(range > 0)) {
        lsa_result_status(r, LAMSA_STATUS_NO_FORCE,
                          "the loading motor (%s) has no range to move the load in "
                          "(range = %g m)",
                          motor->desc->name, range);
        return 0;
    }
    lsa_free_motion fm;
    lsa_direct_actuation_init(&fm, sys, s->rtol, s->atol);
    double u0[LSA_MAX_DIM] = {0.0, 0.0};
    if (motor->nstates) motor->desc->state_initial(motor->self, NULL, u0 + LSA_U_FREE_STATES);
    lsa_phase ph;
    lsa_free_motion_phase(&fm, &ph, 0.0, u0);
    ph.time_scale = direct_time_scale(sys, F0);
    /* No horizon (model.md §5): a slow motor (small v_max or r_act) may need
     * any number of time scales; the work budget bounds the run. */
    ph.t_max = INFINITY;
    lsa_budget budget;
    lsa_budget_init(&budget, sys, s);
    ph.budget = &budget;
    lsa_tracker tr;
    lsa_tracker_reset(&tr);
    lsa_phase_series ps = {series, 0.0, *t_to};
    lsa_phase_end end;
    int rc = lsa_run_phase(it, &ph, s->rtol, s->atol, &tr, series ? &ps : NULL, &end);
    r->rhs_evals = budget.evaluations;
    if (rc != 0) return -1;
    if (end.reason != 0 && end.reason != LSA_END_PREDICATE) {
        lsa_result_phase_failure(r, sys, it, &budget, &end, "direct actuation", fm.nan_source);
        return 0;
    }
    lsa_result_takeoff(r, sys, &end);
    lsa_result_extrema(r, &tr, 0);
    *t_to = end.t;
    return 0;
}

int lsa_simulate_direct(const lsa_system *sys, const lsa_solver_settings *s, lsa_workspace *w,
                        lsa_result *result, const lsa_series *series)
{
    double t_to = 0.0;
    lsa_integrator *it = lsa_workspace_integrator(w, s->method);
    lsa_result_reset(result);
    int rc = run_direct(sys, s, it, result, NULL, &t_to);
    if (rc == 0 && series && result->status == LAMSA_STATUS_OK) {
        long first_evals = result->rhs_evals;
        lsa_result_reset(result); /* second run: rows at uniform times */
        rc = run_direct(sys, s, it, result, series, &t_to);
        result->rhs_evals += first_evals;
    }
    return rc;
}
