/*
 * deactivating_motor — an unlatching motor that holds a latch too steep for
 * friction (y_L'(0) > μ) and releases it by deactivating (model.md §6.1):
 *
 *   F(t) = F_hold e^(-r_deact t),
 *   F_hold = F_sp(y0) (μ cos θ0 - sin θ0)/(cos θ0 + μ sin θ0),
 *   θ0 = atan(y_L'(0)),
 *
 * F_hold < 0: it pushes the latch in, against the spring's outward push
 * through the sloped contact.
 *
 * Why it must be prepared.  F_hold is not a parameter of the motor: it is
 * the force that keeps the latch static at the end of loading, so it
 * depends on the spring force at the loaded displacement, on the latch's
 * slope at x = 0 and on the friction coefficient — on the loaded system as
 * a whole, which no single component's parameters determine and which only
 * exists once loading has found y0.  The ABI hands exactly this context to
 * `prepare` (lamsa_loaded_state: spring_force, latch_slope, mu); the motor
 * stores F_hold there, and its force is undefined (NaN) until it has been
 * prepared.  The motor declares LAMSA_MOTOR_HOLDS_LATCH, which exempts it
 * from the host's μ ≥ y_L'(0) loading test (model.md §2) and from the t = 0
 * stuck test (model.md §3): it starts in exact balance by construction.
 */
#include <lamsa/sdk/instance.h>

#include <lamsa/plugin.h>
#include <math.h>

struct lamsa_instance {
    const lamsa_host *host; /* for prepare's errors (valid until destroy) */
    double r_deact;         /* deactivation rate, 1/s                     */
    double f_hold;          /* N, < 0; NaN until prepared                 */
};

enum { P_R_DEACT, P_COUNT };

static const lamsa_param params[P_COUNT] = {
    {"r_deact", "1/s", NAN, 0.0, INFINITY, LAMSA_PARAM_REQUIRED | LAMSA_PARAM_MIN_EXCLUSIVE,
     "Deactivation rate: the holding force decays as exp(-r_deact t)."},
};

static lamsa_instance *create(const lamsa_host *host, const double *values)
{
    lamsa_instance motor = {
        .host = host, .r_deact = values[P_R_DEACT], .f_hold = NAN, /* not prepared yet */
    };
    return lamsa_instance_copy(host, &motor, sizeof motor);
}

/* F_hold = F_sp(y0)(μ cos θ0 - sin θ0)/(cos θ0 + μ sin θ0), θ0 = atan(y_L'(0)):
 * the motor force for which eq. (2) gives ẍ = 0 at x = 0, ẋ = 0, with
 * friction opposing the outward slide (model.md §6.1; paper eqs. B.6, B.7).
 * Evaluated divided through by cos θ0 (tan θ0 = y_L'(0)), as
 * F_sp (μ - y_L')/(1 + μ y_L'): μ - y_L' is exact near the friction limit,
 * so F_hold keeps its sign however close y_L'(0) is to μ. */
static double holding_force(double spring_force, double slope, double mu)
{
    return spring_force * (mu - slope) / (1.0 + mu * slope);
}

/* Whether the loaded state carries field f (it has since 1.0). */
#define HAS(s, f) LAMSA_STRUCT_HAS_FIELD(lamsa_loaded_state, s, f)

static lamsa_status prepare(lamsa_instance *self, const lamsa_loaded_state *loaded)
{
    self->f_hold = NAN;
    if (!HAS(loaded, spring_force) || !HAS(loaded, latch_slope) || !HAS(loaded, mu)) {
        self->host->error(self->host->context, NULL,
                          "the host's loaded state lacks the spring force, "
                          "latch slope or friction coefficient");
        return LAMSA_STATUS_ERROR;
    }
    double slope = loaded->latch_slope, mu = loaded->mu;
    if (!isfinite(loaded->spring_force) || !isfinite(slope) || !isfinite(mu)) {
        self->host->error(self->host->context, NULL,
                          "non-finite loaded state (F_sp = %g N, y_L'(0) = %g, "
                          "mu = %g)",
                          loaded->spring_force, slope, mu);
        return LAMSA_STATUS_ERROR;
    }
    /* y_L'(0) ≤ μ: friction alone holds the latch, and deactivating cannot
     * release it (model.md §6.1; the reference's test is inverted [fix]). */
    if (slope <= mu) return LAMSA_STATUS_LATCH_STUCK;
    self->f_hold = holding_force(loaded->spring_force, slope, mu);
    return LAMSA_STATUS_OK;
}

/* F(t) = F_hold e^(-r_deact t) (model.md §6.1): 0 at t = ∞; F_hold before the
 * clock starts (t < 0, the motor still holds); NaN until prepared. */
static double motor_force(const lamsa_instance *self, double t, double x, double xdot,
                          const double *state)
{
    (void)state;
    if (isnan(t) || !isfinite(x) || !isfinite(xdot)) return NAN;
    if (t <= 0.0) return self->f_hold;
    return self->f_hold * exp(-self->r_deact * t);
}

/* No contraction limit: the force depends on time only. */
static double motor_range(const lamsa_instance *self)
{
    (void)self;
    return INFINITY;
}

static const lamsa_motor_api motor_api = {
    .struct_size = sizeof(lamsa_motor_api),
    .roles = LAMSA_ROLE_UNLATCHING,
    .flags = LAMSA_MOTOR_HOLDS_LATCH,
    .force = motor_force,
    .range = motor_range,
};

static const lamsa_component descriptor = {
    LAMSA_COMPONENT_HEAD,
    .kind = LAMSA_KIND_MOTOR,
    .name = "deactivating_motor",
    .version = "1.0.0",
    .summary = "Unlatching motor holding a steep latch, released by "
               "exponential deactivation",
    .citation = "Cook et al. 2022 Integr. Org. Biol. 4:obac032 (lamsa "
                "docs/model.md section 6.1)",
    LAMSA_PARAM_TABLE(params),
    .create = create,
    .destroy = lamsa_instance_free,
    .prepare = prepare,
    .motor = &motor_api,
};

LAMSA_PLUGIN_SINGLE(descriptor)
