/*
 * linear_motor — a motor with a linear force-velocity relation, acting over
 * a fixed contraction range (model.md §6.1; Ilton et al. 2018):
 *
 *   F = Vf·F_max·(1 - ẋ/(Vf·v_max))  for |x| ≤ range, else 0,
 *
 * clipped at 0 unless it brakes (pushes back when faster than Vf·v_max).
 */
#include <lamsa/sdk/instance.h>

#include <lamsa/plugin.h>
#include <math.h>

struct lamsa_instance {
    double f_max;            /* N                       */
    double v_max;            /* m/s, may be +inf        */
    double range;            /* m                       */
    double voltage_fraction; /* Vf, in (0, 1]           */
    int braking;             /* may the force go < 0    */
};

enum { P_F_MAX, P_V_MAX, P_RANGE, P_VOLTAGE_FRACTION, P_BRAKING, P_COUNT };

static const lamsa_param params[P_COUNT] = {
    {"F_max", "N", NAN, 0.0, INFINITY, LAMSA_PARAM_REQUIRED | LAMSA_PARAM_MIN_EXCLUSIVE,
     "Stall force at full voltage."},
    {"v_max", "m/s", NAN, 0.0, INFINITY,
     LAMSA_PARAM_REQUIRED | LAMSA_PARAM_MIN_EXCLUSIVE | LAMSA_PARAM_INF_OK,
     "No-load velocity at full voltage (.inf: constant force)."},
    {"range", "m", NAN, 0.0, INFINITY, LAMSA_PARAM_REQUIRED | LAMSA_PARAM_MIN_EXCLUSIVE,
     "Largest contraction |x| over which the motor pulls."},
    {"voltage_fraction", "", 1.0, 0.0, 1.0, LAMSA_PARAM_MIN_EXCLUSIVE,
     "Fraction Vf of full voltage, scaling stall force and no-load velocity."},
    {"braking", "", 0.0, 0.0, 1.0, LAMSA_PARAM_BOOLEAN,
     "Whether the motor pushes back (negative force) above its no-load speed."},
};

static lamsa_instance *create(const lamsa_host *host, const double *values)
{
    lamsa_instance motor = {
        .f_max = values[P_F_MAX],
        .v_max = values[P_V_MAX],
        .range = values[P_RANGE],
        .voltage_fraction = values[P_VOLTAGE_FRACTION],
        .braking = values[P_BRAKING] != 0.0,
    };
    return lamsa_instance_copy(host, &motor, sizeof motor);
}

static double motor_force(const lamsa_instance *self, double t, double x, double xdot,
                          const double *state)
{
    (void)t;
    (void)state;
    if (!isfinite(x) || !isfinite(xdot)) return NAN;
    if (fabs(x) > self->range) /* beyond its range (model.md §6.1) */
        return 0.0;
    double vf = self->voltage_fraction;
    /* Vf·F_max·(1 - ẋ/(Vf·v_max)), Ilton et al. 2018 (model.md §6.1);
     * ẋ/∞ = 0 gives the constant force of v_max = ∞. */
    double f = vf * self->f_max * (1.0 - xdot / (vf * self->v_max));
    return self->braking ? f : fmax(f, 0.0);
}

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
    .name = "linear_motor",
    .version = "1.0.0",
    .summary = "Motor with a linear force-velocity relation over a fixed range",
    .citation = "Ilton et al. 2018",
    LAMSA_PARAM_TABLE(params),
    .create = create,
    .destroy = lamsa_instance_free,
    .motor = &motor_api,
};

LAMSA_PLUGIN_SINGLE(descriptor)
