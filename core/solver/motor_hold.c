/* motor_hold.c — F_deact, the unlatching motor's holding force at the end
 * of loading (model.md §6.1, §9.4). */
#include "solver/motor_hold.h"

#include <math.h>
#include <stdio.h>

#include "solver/roots.h"

typedef struct hold_balance {
    const lsa_system *sys;
    double spring_force, cos0, sin0;
    lsa_law_error *err;
} hold_balance;

/* φ_s(F_sp cos θ0 - F_um sin θ0) - (F_um cos θ0 + F_sp sin θ0): the static
 * friction the contact offers less the friction the rest balance needs
 * (model.md §9.3 with ẋ = 0), as a function of the motor force F_um;
 * decreasing in F_um, so its root is unique. */
static double static_slack(double motor_force, void *ctx)
{
    const hold_balance *b = ctx;
    double normal = b->spring_force * b->cos0 - motor_force * b->sin0;
    double needed = motor_force * b->cos0 + b->spring_force * b->sin0;
    return -lsa_law_static_excess(b->sys, normal, needed, b->err);
}

/* Under a law: the root of static_slack in [-F_sp tan θ0, 0], where the
 * slack is φ_s(F_sp / cos θ0) ≥ 0 at the left end (model.md §9.4). */
static int law_holding_force(const lsa_system *sys, double spring_force, double slope0,
                             double *force, lsa_law_error *err)
{
    double cos0 = 1.0 / sqrt(1.0 + slope0 * slope0);
    hold_balance b = {sys, spring_force, cos0, slope0 * cos0, err};
    double at_rest = static_slack(0.0, &b);
    if (err->set) return -1;
    if (at_rest >= 0) { /* friction alone holds: the motor is not needed */
        *force = 0.0;
        return 0;
    }
    double pushed_in = -spring_force * slope0; /* no friction needed: slack φ_s ≥ 0 */
    double at_push = static_slack(pushed_in, &b);
    if (err->set) return -1;
    if (at_push <= 0) { /* φ_s ≡ 0, or rounding of needed = 0 there */
        *force = pushed_in;
        return 0;
    }
    if (lsa_find_root(static_slack, &b, pushed_in, 0.0, force) == 0 && !err->set) return 0;
    if (!err->set) {
        snprintf(err->text, sizeof err->text,
                 "the root finder for the unlatching motor's holding force did not converge");
        err->set = 1;
    }
    return -1;
}

int lsa_motor_holding_force(const lsa_system *sys, double spring_force, double slope0,
                            double *force, lsa_law_error *err)
{
    if (sys->friction_law) return law_holding_force(sys, spring_force, slope0, force, err);
    /* F_deact = F_sp (μ cos θ0 - sin θ0)/(cos θ0 + μ sin θ0) (model.md §6.1;
     * paper eqs. B.6, B.7), divided through by cos θ0: μ - y_L'(0) is exact
     * near the friction limit, so F_deact keeps its sign however close
     * y_L'(0) is to μ. */
    double mu = sys->latch.mu;
    *force = spring_force * (mu - slope0) / (1.0 + mu * slope0);
    return 0;
}
