/* contact_law.c — the contact force under a friction law (contact_law.h,
 * model.md §9). */
#include "solver/contact_law.h"

#include <float.h>
#include <math.h>
#include <stdio.h>

#include "solver/roots.h"

#define SHRINK_STEPS 2100 /* halvings that reach 0 from any double       */
#define GROW_STEPS                                                                                 \
    200 /* doublings: a bracket's upper end up to 2^200                                            \
           times the force scale, beyond any contact   */

static const char *branch_name(uint32_t which)
{
    return which == LAMSA_FRICTION_STATIC ? "phi_s" : "phi_k";
}

static int law_error(const lsa_system *sys, lsa_law_error *err, const char *what, uint32_t which,
                     double F, double value)
{
    if (!err->set)
        snprintf(err->text, sizeof err->text, "latch (%s): friction law: %s(F_N = %.9g N) %s %.9g",
                 sys->part[LSA_ROLE_LATCH].desc->name, branch_name(which), F, what, value);
    err->set = 1;
    return -1;
}

int lsa_law_value(const lsa_system *sys, uint32_t which, double normal_force, lamsa_friction *f,
                  lsa_law_error *err)
{
    f->force = f->slope = NAN;
    if (lsa_latch_friction(sys, which, normal_force, f) != 0)
        return law_error(sys, err, "is undefined; the law returned", which, normal_force, f->force);
    if (!isfinite(f->force) || f->force < 0)
        return law_error(sys, err, "is not a finite force >= 0:", which, normal_force, f->force);
    if (normal_force == 0 && f->force != 0) /* model.md §9: φ(0) = 0 */
        return law_error(sys, err, "is not 0:", which, normal_force, f->force);
    if (isnan(f->slope) || f->slope < 0 || (isinf(f->slope) && normal_force > 0))
        return law_error(sys, err,
                         "has a slope that is not finite and >= 0 (the law must "
                         "be non-decreasing):",
                         which, normal_force, f->slope);
    return 0;
}

/* ---- h(F) = A F + B φ_k(F) - R and h'(F) (model.md §9.2) ---- */

typedef struct law_eval {
    const lsa_system *sys;
    const lsa_law_problem *p;
    double target; /* solve A F + B φ_k(F) = target */
    lsa_law_error *err;
    int failed;
} law_eval;

static double kinetic(law_eval *e, double F, double *slope)
{
    lamsa_friction f;
    if (lsa_law_value(e->sys, LAMSA_FRICTION_KINETIC, F, &f, e->err) != 0) {
        e->failed = 1;
        return NAN;
    }
    if (slope) *slope = f.slope;
    return f.force;
}

/* A F + B φ_k(F) - target, for F ≥ 0. */
static double h_of(double F, void *ctx)
{
    law_eval *e = ctx;
    return e->p->A * F + e->p->B * kinetic(e, F, NULL) - e->target;
}

/* h'(F) = A + B φ_k'(F). */
static double h_slope(double F, void *ctx)
{
    law_eval *e = ctx;
    double slope = NAN;
    kinetic(e, F, &slope);
    return e->p->A + e->p->B * slope;
}

/* The root of A F + B φ_k(F) = target in [lo, ∞) where h(lo) ≤ 0 and h
 * increases past it: the upper end grows from `hi` until h > 0.  0, or -1
 * (a law error, or no sign change within the range of doubles). */
static int root_above(law_eval *e, double target, double lo, double hi, double *root)
{
    e->target = target;
    hi = fmax(hi, lo);
    if (!(hi > 0)) hi = fmax(e->p->force_scale, 1e-300);
    for (int i = 0; i < GROW_STEPS && !e->failed && !(h_of(hi, e) > 0); i++) {
        lo = hi;
        hi *= 2.0;
        if (!isfinite(hi)) return -1;
    }
    if (e->failed) return -1;
    if (lsa_find_root(h_of, e, lo, hi, root) != 0 || e->failed) return -1;
    return 0;
}

/* h is stationary at the fold, so R_f = h(F_m) + R is exact to rounding
 * with F_m to this relative precision (its error enters squared). */
#define FOLD_TOLERANCE 1e-9
#define FOLD_STEP 256.0 /* the fold's bracket is searched in steps of this factor */

/* The fold (model.md §9.2): F_m > 0 where h'(F_m) = 0, given h'(0) < 0
 * (the slope of friction at 0 exceeds A/|B|).  0, or 1 if h' never turns
 * positive (no branch: a jam wherever R > 0), -1 on a law error. */
static int fold(law_eval *e, double *F_m)
{
    double hi = fmax(e->p->force_scale, 1e-300), lo = 0.0;
    if (h_slope(hi, e) > 0) { /* shrink towards 0 for a point below the fold */
        lo = hi / FOLD_STEP;
        for (int i = 0; i < SHRINK_STEPS && lo >= DBL_MIN && !e->failed && h_slope(lo, e) > 0;
             i++) {
            hi = lo;
            lo /= FOLD_STEP;
        }
        if (!(lo >= DBL_MIN) && !e->failed) { /* below every normal double (B ≈ 0): 0 */
            *F_m = 0.0;
            return 0;
        }
    } else {
        for (int i = 0; i < GROW_STEPS && !e->failed && !(h_slope(hi, e) > 0); i++) {
            lo = hi;
            hi *= FOLD_STEP;
            if (!isfinite(hi)) return 1;
        }
    }
    if (e->failed) return -1;
    if (!(h_slope(hi, e) > 0)) return 1;
    /* Not converged to FOLD_TOLERANCE is still a point of the bracket,
     * and R_f's error is quadratic in it. */
    *F_m = NAN;
    lsa_find_root_within(h_slope, e, lo, hi, FOLD_TOLERANCE, F_m);
    return e->failed || !(*F_m >= lo && *F_m <= hi) ? -1 : 0;
}

/* Without a fold (h increasing from 0): the root for R > 0, its odd
 * extension F = -G, A G + B φ_k(G) = -R, past the end (R ≤ 0). */
static int solve_increasing(law_eval *e, lsa_law_contact *out)
{
    const lsa_law_problem *p = e->p;
    double target = fabs(p->R), G = 0.0;
    out->margin = p->R;
    if (target > 0) {
        double slope0 = h_slope(0.0, e);
        double hi = p->B >= 0 ? target / p->A : target / slope0; /* h ≥ 0 there (§9.2) */
        if (!isfinite(hi) || !(hi > 0)) hi = target / p->A;
        if (root_above(e, target, 0.0, hi, &G) != 0) return -1;
    }
    out->normal = p->R >= 0 ? G : -G;
    double phi = kinetic(e, G, NULL);
    out->friction = p->R >= 0 ? phi : -phi;
    return e->failed ? -1 : 0;
}

/* With a fold F_m: the larger root, in [F_m, ∞), while R ≥ R_f; the fold
 * value past the end (model.md §9.2). */
static int solve_folded(law_eval *e, double F_m, lsa_law_contact *out)
{
    const lsa_law_problem *p = e->p;
    double phi_m = kinetic(e, F_m, NULL);
    double R_f = p->A * F_m + p->B * phi_m; /* min of A F + B φ_k(F) */
    out->margin = p->R - R_f;
    out->normal = F_m;
    out->friction = phi_m;
    if (e->failed) return -1;
    if (!(out->margin > 0)) return 0;
    double start = fmax(2.0 * F_m, fabs(p->R) / p->A);
    if (root_above(e, p->R, F_m, start, &out->normal) != 0) return -1;
    out->friction = kinetic(e, out->normal, NULL);
    return e->failed ? -1 : 0;
}

int lsa_law_contact_solve(const lsa_system *sys, const lsa_law_problem *p, lsa_law_contact *out,
                          lsa_law_error *err)
{
    law_eval e = {sys, p, 0.0, err, 0};
    *out = (lsa_law_contact){0.0, 0.0, p->R, 0};
    if (!isfinite(p->A) || !isfinite(p->B) || !isfinite(p->R) || !(p->A > 0)) return -1;
    if (p->B >= 0 || !(h_slope(0.0, &e) < 0)) {
        if (e.failed) return -1;
        return solve_increasing(&e, out);
    }
    double F_m;
    int folded = fold(&e, &F_m);
    if (folded < 0) return -1;
    if (folded > 0) { /* h decreases for ever: no branch (model.md §9.2) */
        out->jam = p->R > 0;
        return out->jam ? -1 : 0;
    }
    return solve_folded(&e, F_m, out);
}

double lsa_law_static_excess(const lsa_system *sys, double normal_force, double needed,
                             lsa_law_error *err)
{
    lamsa_friction f;
    if (lsa_law_value(sys, LAMSA_FRICTION_STATIC, fmax(normal_force, 0.0), &f, err) != 0)
        return NAN;
    return needed - f.force; /* model.md §9.3: slides where f > φ_s(F_N) */
}

double lsa_law_hold_margin(const lsa_system *sys, double spring_force, double slope0,
                           lsa_law_error *err)
{
    double cos0 = 1.0 / sqrt(1.0 + slope0 * slope0), sin0 = slope0 * cos0;
    lamsa_friction f;
    if (lsa_law_value(sys, LAMSA_FRICTION_STATIC, fmax(spring_force * cos0, 0.0), &f, err) != 0)
        return NAN;
    return f.force - spring_force * sin0; /* model.md §9.4 */
}
