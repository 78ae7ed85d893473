/* deactivating_motor_v1_1.c — a test plugin built the way a holding
 * unlatching motor compiled against ABI 1.1 is: it declares abi_minor 1,
 * and computes its holding force itself, for Coulomb friction with the
 * loaded state's mu (model.md §6.1), since 1.1's loaded state has no
 * holding_force.  With a latch that has a friction law the host must
 * refuse it (model.md §9.4), not run it with a wrong force. */
#include <math.h>

#include "lamsa/plugin.h"
#include "lamsa/sdk/instance.h"

struct lamsa_instance {
    double r_deact, f_hold;
};

static const lamsa_param params[] = {
    {"r_deact", "1/s", NAN, 0.0, INFINITY, LAMSA_PARAM_REQUIRED | LAMSA_PARAM_MIN_EXCLUSIVE,
     "Deactivation rate."},
};

static lamsa_instance *create(const lamsa_host *host, const double *values)
{
    lamsa_instance motor = {values[0], NAN};
    return lamsa_instance_copy(host, &motor, sizeof motor);
}

/* Coulomb's F_hold = F_sp (μ - y_L'(0))/(1 + μ y_L'(0)) (model.md §6.1). */
static lamsa_status prepare(lamsa_instance *self, const lamsa_loaded_state *loaded)
{
    double slope = loaded->latch_slope, mu = loaded->mu;
    if (slope <= mu) return LAMSA_STATUS_LATCH_STUCK;
    self->f_hold = loaded->spring_force * (mu - slope) / (1.0 + mu * slope);
    return LAMSA_STATUS_OK;
}

static double motor_force(const lamsa_instance *self, double t, double x, double xdot,
                          const double *state)
{
    (void)x, (void)xdot, (void)state;
    return t <= 0.0 ? self->f_hold : self->f_hold * exp(-self->r_deact * t);
}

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
    .abi_major = 1,
    .abi_minor = 1,
    .struct_size = sizeof(lamsa_component),
    .kind = LAMSA_KIND_MOTOR,
    .name = "deactivating_motor_v1_1",
    .version = "1.0.0",
    .summary = "test: a deactivating motor built against ABI 1.1",
    .citation = "lamsa test suite",
    LAMSA_PARAM_TABLE(params),
    .create = create,
    .destroy = lamsa_instance_free,
    .prepare = prepare,
    .motor = &motor_api,
};

LAMSA_PLUGIN_SINGLE(descriptor)
