/*
 * deactivating_motor — an unlatching motor that holds a latch too steep for
 * friction and releases it by deactivating (model.md §6.1):
 *
 *   F(t) = F_hold e^(-r_deact t),
 *
 * F_hold < 0: it pushes the latch in, against the spring's outward push
 * through the sloped contact, just hard enough to keep it at rest.
 *
 * Why it must be prepared.  F_hold is not a parameter of the motor: it is
 * the force that keeps the latch static at the end of loading, so it
 * depends on the spring force at the loaded displacement, on the latch's
 * slope at x = 0 and on its friction — on the loaded system as a whole,
 * which no single component's parameters determine and which only exists
 * once loading has found y0.  The host computes it (F_deact: a closed form
 * for Coulomb friction, F_sp(y0)(μ - y_L'(0))/(1 + μ y_L'(0)), a root under
 * a friction law, model.md §9.4) and hands it to `prepare` in
 * lamsa_loaded_state.holding_force; the motor's force is undefined (NaN)
 * until it has been prepared.  The motor declares LAMSA_MOTOR_HOLDS_LATCH,
 * which exempts it from the host's μ ≥ y_L'(0) loading test (model.md §2)
 * and from the t = 0 stuck test (model.md §3): it starts in exact balance
 * by construction.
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

/* Whether the loaded state carries field f (holding_force since 1.2). */
#define HAS(s, f) LAMSA_STRUCT_HAS_FIELD(lamsa_loaded_state, s, f)

/* F_hold is the host's F_deact: the motor force that keeps the latch at
 * rest at x = 0 against the loaded spring, with friction (Coulomb's or the
 * latch's law) opposing the outward slide (model.md §6.1, §9.4). */
static lamsa_status prepare(lamsa_instance *self, const lamsa_loaded_state *loaded)
{
    self->f_hold = NAN;
    if (!HAS(loaded, holding_force) || !isfinite(loaded->holding_force)) {
        self->host->error(self->host->context, NULL,
                          "the host's loaded state lacks a finite holding force");
        return LAMSA_STATUS_ERROR;
    }
    /* F_deact ≥ 0: friction alone holds the latch, and deactivating cannot
     * release it (model.md §6.1; the reference's test is inverted [fix]). */
    if (loaded->holding_force >= 0) return LAMSA_STATUS_LATCH_STUCK;
    self->f_hold = loaded->holding_force;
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
    .version = "1.1.0",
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
