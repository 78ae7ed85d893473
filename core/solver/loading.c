/* loading.c — phase 1, quasi-static loading (model.md §2, paper eq. 1). */
#include "solver/loading.h"

#include <stdint.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include <math.h>
#include <stdio.h>

#include "solver/contact_law.h"
#include "solver/roots.h"

#define GRID_POINTS 120 /* log grid over GRID_DECADES below the bound */
#define GRID_DECADES 12.0
#define UNBOUNDED_SEARCH 1e3 /* m: search limit when every bound is ∞     */
#define ENERGY_RTOL 1e-13    /* E_spring's relative tolerance             */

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

/* The grid's point i, -bound 10^(-GRID_DECADES (1 - i/GRID_POINTS)). */
static double grid_point(double bound, int i)
{
    return -bound * pow(10.0, -GRID_DECADES * (1.0 - (double)i / GRID_POINTS));
}

/* f at grid point i: 1 if it is positive, 0 if not, -2 if NaN. */
static int positive_at(double (*f_of)(double, void *), void *ctx, double bound, int i, double *y)
{
    *y = grid_point(bound, i);
    double f = f_of(*y, ctx);
    return isnan(f) ? -2 : f > 0;
}

/* The first grid point after `from`, in steps of `stride` up to point
 * `to`, where f is not positive (1, *i that point), none (0) or NaN
 * (-2, *y there). */
static int first_not_positive(double (*f_of)(double, void *), void *ctx, double bound, int from,
                              int stride, int to, int *i, double *y)
{
    for (*i = from + stride; *i <= to; *i += stride) {
        int p = positive_at(f_of, ctx, bound, *i, y);
        if (p != 1) return p == 0 ? 1 : -2;
    }
    *i = to;
    return 0;
}

/* Scans |y| on a log grid up to `bound` for the first y where f(y) stops
 * being positive: first its points a decade apart, then the points of the
 * first decade that ends not positive (a sign change between two grid
 * points of one earlier decade that returns to positive by the decade's
 * end is not seen).  Returns 1 with a bracket on it, 0 if none, -1 if f is
 * not positive at the grid's first point, -2 if f is NaN (at *y_hi). */
static int first_sign_change(double (*f_of)(double, void *), void *ctx, double bound, double *y_lo,
                             double *y_hi)
{
    const int decade = GRID_POINTS / (int)GRID_DECADES;
    int p = positive_at(f_of, ctx, bound, 0, y_hi);
    if (p != 1) return p == 0 ? -1 : -2;
    int end, hit;
    int found = first_not_positive(f_of, ctx, bound, 0, decade, GRID_POINTS, &end, y_hi);
    if (found != 1) return found;
    found = first_not_positive(f_of, ctx, bound, end - decade, 1, end - 1, &hit, y_hi);
    if (found == -2) return -2;
    if (found == 0) hit = end; /* the decade's end, not positive */
    *y_hi = grid_point(bound, hit);
    *y_lo = grid_point(bound, hit - 1);
    return 1;
}

static double integrand(double y, void *params) { return relaxed_spring_force(params, y); }

/* E_spring = ∫_{y0}^0 F_sp dy, relaxed (model.md §7): GSL's non-adaptive
 * Gauss–Kronrod rules (QNG, no workspace to allocate), and QAGS where they
 * do not reach the tolerance. */
static double stored_energy(const lsa_system *sys, double y0)
{
    gsl_function f = {integrand, (void *)(uintptr_t)sys};
    double result = NAN, error = 0;
    size_t evaluations = 0;
    lsa_gsl_errors_off();
    if (gsl_integration_qng(&f, y0, 0.0, 0.0, ENERGY_RTOL, &result, &error, &evaluations) ==
        GSL_SUCCESS)
        return result;
    gsl_integration_workspace *w = gsl_integration_workspace_alloc(256);
    if (!w) return NAN;
    result = NAN;
    gsl_integration_qags(&f, y0, 0.0, 0.0, ENERGY_RTOL, 256, w, &result, &error);
    gsl_integration_workspace_free(w);
    return result;
}

static void fail(lsa_loaded *out, const char *why)
{
    out->status = LAMSA_STATUS_LOADING_FAILED;
    snprintf(out->reason, sizeof out->reason, "%s", why);
}

/* model.md §2 check 2: with a motor that pulls the latch out, μ ≥ y_L'(0);
 * a latch with a friction law holds what §9.4 says (friction_limit). */
static int latch_holds(const lsa_system *sys)
{
    const lsa_part *um = lsa_unlatching_motor(sys);
    if (sys->friction_law || (um->desc->motor->flags & LAMSA_MOTOR_HOLDS_LATCH)) return 1;
    lamsa_latch_geometry g;
    if (lsa_latch_geometry(sys, 0.0, &g) != 0) return 0;
    return sys->latch.mu >= g.slope;
}

/* ---- the latch's holding force under a friction law (model.md §9.4) ---- */

typedef struct hold_probe {
    const lsa_system *sys;
    double slope0; /* y_L'(0) */
    lsa_law_error error;
} hold_probe;

/* φ_s(F_sp cos θ0) - F_sp sin θ0 at y: positive while the latch holds. */
static double hold_margin(double y, void *ctx)
{
    hold_probe *p = ctx;
    return lsa_law_hold_margin(p->sys, relaxed_spring_force(p->sys, y), p->slope0, &p->error);
}

#define LIMIT_TIE 1e-12 /* relative: on a tie the motor wins (model.md §9.4) */

/* y0 is the first y where F_sp reaches min(F_lm, F_hold): the latch slips
 * before the motor stalls where the hold margin turns negative inside
 * (y0, 0).  0, or -1 with out's status set. */
static int friction_limit(const lsa_system *sys, lsa_loaded *out)
{
    const lsa_part *um = lsa_unlatching_motor(sys);
    lamsa_latch_geometry g;
    if (!sys->friction_law) return 0;
    if (um->desc->motor->flags & LAMSA_MOTOR_HOLDS_LATCH) {
        /* The motor holds the latch (F_hold = ∞, model.md §9.4) with the
         * host's F_deact, which a motor built before ABI 1.2 does not read:
         * it computes a Coulomb one from the loaded state's mu. */
        if (um->desc->abi_minor >= 2) return 0;
        out->status = LAMSA_STATUS_SOLVER_FAILED;
        snprintf(out->reason, sizeof out->reason,
                 "unlatching_motor (%s, ABI 1.%u) holds the latch with a force for Coulomb "
                 "friction; a latch with a friction law (%s) needs a motor built against ABI "
                 "1.2, which reads lamsa_loaded_state.holding_force",
                 um->desc->name, (unsigned)um->desc->abi_minor,
                 sys->part[LSA_ROLE_LATCH].desc->name);
        return -1;
    }
    if (lsa_latch_geometry(sys, 0.0, &g) != 0 || !(g.slope > 0))
        return 0; /* θ0 = 0 holds everything (F_hold = ∞) */
    hold_probe p = {sys, g.slope, {{0}, 0}};
    double y_lo, y_hi, y_f;
    int found = first_sign_change(hold_margin, &p, fabs(out->y0), &y_lo, &y_hi);
    if (p.error.set || found == -2) {
        out->status = LAMSA_STATUS_SOLVER_FAILED;
        snprintf(out->reason, sizeof out->reason, "loading: %s",
                 p.error.set ? p.error.text : "the friction law's hold margin is NaN");
        return -1;
    }
    if (found < 0) {
        fail(out, "the latch's static friction holds no load (F_hold = 0, model.md §9.4)");
        return -1;
    }
    if (found == 0) return 0;
    if (lsa_find_root(hold_margin, &p, y_hi, y_lo, &y_f) != 0 || p.error.set) {
        fail(out, "the root finder for the latch's holding force did not converge");
        return -1;
    }
    if (fabs(y_f - out->y0) > LIMIT_TIE * fabs(out->y0)) {
        out->y0 = y_f;
        out->limit = LSA_LIMIT_FRICTION;
    }
    return 0;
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
    int found = first_sign_change(load_balance, (void *)(uintptr_t)sys, search, &y_lo, &y_hi);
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
    out->limit = found                                   ? LSA_LIMIT_MOTOR
                 : bound == sys->latch.max_latching_dist ? LSA_LIMIT_MAX_LATCHING_DIST
                                                         : LSA_LIMIT_RANGE;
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
    if (find_y0(sys, out) != 0 || friction_limit(sys, out) != 0) return;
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
    if (out->y0 < -sys->latch.max_latching_dist) { /* check 3 */
        out->y0 = -sys->latch.max_latching_dist;
        out->limit = LSA_LIMIT_MAX_LATCHING_DIST;
    }
    out->spring_force = relaxed_spring_force(sys, out->y0);
    out->E_spring = stored_energy(sys, out->y0);
    if (!isfinite(out->spring_force) || !isfinite(out->E_spring))
        fail(out, "spring force not finite at y0");
}
