/* loading.c — phase 1, quasi-static loading (model.md §2, paper eq. 1). */
#include "solver/loading.h"

#include <stdint.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include <math.h>
#include <stdio.h>

#include "solver/roots.h"

#define GRID_POINTS 120 /* log grid over GRID_DECADES below the bound */
#define GRID_DECADES 12.0
#define UNBOUNDED_SEARCH 1e3 /* m: search limit when every bound is ∞     */

/* Relaxed spring force (t = ∞, ẏ = 0). */
static double relaxed_spring_force(const lsa_system *sys, double y)
{
    return lsa_spring_force(sys, INFINITY, y, 0.0, NULL);
}

/* Eq. (1): F_lm(t=∞, x_m=-y, 0) - F_sp(t=∞, y, 0); its first root y < 0
 * is y0. */
static double load_balance(double y, void *params)
{
    const lsa_system *sys = params;
    return lsa_motor_force(lsa_loading_motor(sys), INFINITY, -y, 0.0, NULL) -
           relaxed_spring_force(sys, y);
}

/* bound = min(max_latching_dist, spring range, motor range) (model.md §2), and
 * the load's geometric range (ABI 1.1, e.g. a lever's). */
static double loading_bound(const lsa_system *sys)
{
    const lsa_part *spring = &sys->part[LSA_ROLE_SPRING];
    double b = sys->latch.max_latching_dist;
    b = fmin(b, spring->desc->spring->range(spring->self));
    b = fmin(b, lsa_load_range(sys));
    return fmin(b, lsa_motor_range(lsa_loading_motor(sys)));
}

/* Scans |y| on a log grid up to `bound`; returns 1 with a bracket on the
 * first sign change, 0 if none, -1 if the motor cannot load at all, -2 if a
 * component returned NaN (at *y_hi). */
static int bracket_root(const lsa_system *sys, double bound, double *y_lo, double *y_hi)
{
    double prev_y = -bound * pow(10.0, -GRID_DECADES);
    double prev_f = load_balance(prev_y, (void *)(uintptr_t)sys);
    *y_hi = prev_y;
    if (isnan(prev_f)) return -2;
    if (!(prev_f > 0)) return -1;
    for (int i = 1; i <= GRID_POINTS; i++) {
        double y = -bound * pow(10.0, -GRID_DECADES * (1.0 - (double)i / GRID_POINTS));
        double f = load_balance(y, (void *)(uintptr_t)sys);
        *y_hi = y;
        if (isnan(f)) return -2;
        if (!(f > 0)) {
            *y_lo = prev_y;
            *y_hi = y;
            return 1;
        }
        prev_y = y;
    }
    return 0;
}

static double integrand(double y, void *params) { return relaxed_spring_force(params, y); }

/* E_spring = ∫_{y0}^0 F_sp dy, relaxed (model.md §7). */
static double stored_energy(const lsa_system *sys, double y0)
{
    gsl_integration_workspace *w = gsl_integration_workspace_alloc(256);
    if (!w) return NAN;
    gsl_function f = {integrand, (void *)(uintptr_t)sys};
    double result = NAN, error = 0;
    lsa_gsl_errors_off();
    gsl_integration_qags(&f, y0, 0.0, 0.0, 1e-13, 256, w, &result, &error);
    gsl_integration_workspace_free(w);
    return result;
}

static void fail(lsa_loaded *out, const char *why)
{
    out->status = LAMSA_STATUS_LOADING_FAILED;
    snprintf(out->reason, sizeof out->reason, "%s", why);
}

/* model.md §2 check 2: with a motor that pulls the latch out, μ ≥ y_L'(0). */
static int latch_holds(const lsa_system *sys)
{
    const lsa_part *um = lsa_unlatching_motor(sys);
    if (um->desc->motor->flags & LAMSA_MOTOR_HOLDS_LATCH) return 1;
    lamsa_latch_geometry g;
    if (lsa_latch_geometry(sys, 0.0, &g) != 0) return 0;
    return sys->latch.mu >= g.slope;
}

static int find_y0(const lsa_system *sys, lsa_loaded *out)
{
    double bound = loading_bound(sys);
    if (!(bound > 0)) {
        fail(out, "loading bound <= 0 (motor range, spring range or latch)");
        return -1;
    }
    double search = isfinite(bound) ? bound : UNBOUNDED_SEARCH;
    double y_lo, y_hi;
    int found = bracket_root(sys, search, &y_lo, &y_hi);
    if (found == -2) {
        out->status = LAMSA_STATUS_SOLVER_FAILED;
        snprintf(out->reason, sizeof out->reason,
                 "loading: the loading motor (%s) or spring (%s) returned NaN at y = %.9g m",
                 lsa_loading_motor(sys)->desc->name, sys->part[LSA_ROLE_SPRING].desc->name, y_hi);
        return -1;
    }
    if (found < 0) {
        fail(out, "the loading motor cannot load the spring (y0 = 0)");
        return -1;
    }
    if (found == 0 && !isfinite(bound)) {
        fail(out, "no force balance and no finite loading bound");
        return -1;
    }
    if (found == 0 && bound == lsa_load_range(sys)) {
        /* The load's range is where its geometry ends (a lever turned
         * along the spring axis, docs/rotating-mass.md §1): not a state. */
        out->status = LAMSA_STATUS_LOADING_FAILED;
        snprintf(out->reason, sizeof out->reason,
                 "the load (%s) reaches the end of its range, |y| = %.9g m, before the "
                 "loading motor stalls",
                 sys->part[LSA_ROLE_LOAD].desc->name, bound);
        return -1;
    }
    if (found == 0)
        out->y0 = -bound;
    else if (lsa_find_root(load_balance, (void *)(uintptr_t)sys, y_hi, y_lo, &out->y0) != 0) {
        fail(out, "loading root finder did not converge");
        return -1;
    }
    return 0;
}

void lsa_load_spring(const lsa_system *sys, lsa_loaded *out)
{
    out->status = LAMSA_STATUS_OK;
    out->reason[0] = '\0';
    out->y0 = out->spring_force = out->E_spring = NAN;
    if (find_y0(sys, out) != 0) return;
    const char *problem = NULL;
    if (!isfinite(out->y0) || out->y0 == 0.0)
        problem = "y0 = 0: nothing loaded";
    else if (fabs(out->y0) < sys->latch.min_latching_dist)
        problem = "|y0| below the latch's min_latching_dist";
    else if (!latch_holds(sys))
        problem = "latch slope y_L'(0) exceeds friction mu: the latch cannot hold";
    if (problem) {
        fail(out, problem);
        return;
    }
    out->y0 = fmax(out->y0, -sys->latch.max_latching_dist); /* check 3 */
    out->spring_force = relaxed_spring_force(sys, out->y0);
    out->E_spring = stored_energy(sys, out->y0);
    if (!isfinite(out->spring_force) || !isfinite(out->E_spring))
        fail(out, "spring force not finite at y0");
}
