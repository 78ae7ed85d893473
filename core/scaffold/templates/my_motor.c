/* SPDX-License-Identifier: MIT */
/*
 * my_motor — a lamsa motor plugin (kind motor), scaffolded by
 * `lamsa new-plugin`: a motor with a linear force-velocity relation over a
 * fixed contraction range (Ilton et al. 2018; lamsa's docs/model.md §6.1):
 *
 *   F(t, x, ẋ) = max(0, F_max (1 - ẋ/v_max))   for 0 ≤ x ≤ range,
 *
 * the force (N) with which it pulls at contraction x (m) and contraction
 * velocity ẋ (m/s), t seconds after it was switched on.  Replace the
 * equations with your motor's; keep the comment naming their source.
 */
#include <lamsa/plugin.h>
#include <lamsa/sdk/instance.h>
#include <math.h>

/* What create keeps of the parameter values (SI units). */
struct lamsa_instance {
    double f_max; /* stall force, N               */
    double v_max; /* no-load velocity, m/s         */
    double range; /* largest contraction, m        */
};

/* The parameter table: one row per model-file key, in the order of the
 * values create receives.  The host checks every value against min/max
 * and the flags before create sees it (docs/plugin-abi.md). */
enum { P_F_MAX, P_V_MAX, P_RANGE, P_COUNT };

static const lamsa_param params[P_COUNT] = {
    {"F_max", "N", 20.0, 0.0, INFINITY, LAMSA_PARAM_MIN_EXCLUSIVE,
     "Stall force (the force at zero velocity)."},
    {"v_max", "m/s", 5.0, 0.0, INFINITY, LAMSA_PARAM_MIN_EXCLUSIVE | LAMSA_PARAM_INF_OK,
     "No-load velocity (.inf: a constant force)."},
    {"range", "m", 0.005, 0.0, INFINITY, LAMSA_PARAM_MIN_EXCLUSIVE,
     "Largest contraction over which the motor pulls."},
};

static lamsa_instance *create(const lamsa_host *host, const double *values)
{
    lamsa_instance motor = {
        .f_max = values[P_F_MAX],
        .v_max = values[P_V_MAX],
        .range = values[P_RANGE],
    };
    return lamsa_instance_copy(host, &motor, sizeof motor);
}

/* F = max(0, F_max (1 - ẋ/v_max)) within the range, else 0 (Ilton et al.
 * 2018); ẋ/∞ = 0 gives the constant force of v_max = ∞. */
static double motor_force(const lamsa_instance *self, double t, double x, double xdot,
                          const double *state)
{
    (void)t;
    (void)state;
    if (!isfinite(x) || !isfinite(xdot))
        return NAN; /* the host turns NaN into a status naming this plugin */
    if (x < 0.0 || x > self->range) return 0.0;
    return fmax(0.0, self->f_max * (1.0 - xdot / self->v_max));
}

/* The largest contraction: bounds the host's loading search. */
static double motor_range(const lamsa_instance *self) { return self->range; }

static const lamsa_motor_api motor_api = {
    .struct_size = sizeof(lamsa_motor_api),
    .roles = LAMSA_ROLE_LOADING | LAMSA_ROLE_UNLATCHING,
    .flags = 0u,
    .force = motor_force,
    .range = motor_range,
};

static const lamsa_component descriptor = {
    LAMSA_COMPONENT_HEAD,
    .kind = LAMSA_KIND_MOTOR,
    .name = "my_motor",
    .version = "0.1.0",
    .summary = "Motor with a linear force-velocity relation (scaffold)",
    .citation = "Ilton et al. 2018, Integr. Comp. Biol. 58:1139",
    LAMSA_PARAM_TABLE(params),
    .create = create,
    .destroy = lamsa_instance_free,
    .motor = &motor_api,
};

/* The one exported symbol: lamsa_plugin_descriptor(0) is this component. */
LAMSA_PLUGIN_SINGLE(descriptor)
