/*
 * hill_muscle — a Hill-type muscle motor (spec §6.1; Rosario et al. 2016;
 * Cook et al. 2022, Appendix A, Table A1):
 *
 *   F = F_max · force_length(L) · force_velocity(ẋ) · activation(t),
 *   L = (L_initial - x)/L_opt,
 *
 * non-zero only in the window L_initial - 1.3 L_opt ≤ x ≤ L_initial - 0.7 L_opt
 * (0.7 ≤ L ≤ 1.3), and never negative.
 */
#include "activation.h"
#include "instance.h"

#include <lamsa/plugin.h>
#include <math.h>

struct lamsa_instance {
    double f_max;     /* N                       */
    double v_max;     /* m/s, may be +inf        */
    double l_opt;     /* m                       */
    double l_initial; /* m                       */
    double r_act;     /* 1/s, may be +inf        */
    double a_l, b_l, s; /* force-length shape    */
};

enum { P_F_MAX, P_V_MAX, P_L_OPT, P_L_INITIAL, P_R_ACT, P_A_L, P_B_L, P_S,
       P_COUNT };

static const lamsa_param params[P_COUNT] = {
    {"F_max", "N", NAN, 0.0, INFINITY,
     LAMSA_PARAM_REQUIRED | LAMSA_PARAM_MIN_EXCLUSIVE,
     "Maximum isometric force at the optimal length."},
    {"v_max", "m/s", NAN, 0.0, INFINITY,
     LAMSA_PARAM_REQUIRED | LAMSA_PARAM_MIN_EXCLUSIVE | LAMSA_PARAM_INF_OK,
     "Maximum contraction velocity (.inf: no force-velocity trade-off)."},
    {"L_opt", "m", NAN, 0.0, INFINITY,
     LAMSA_PARAM_REQUIRED | LAMSA_PARAM_MIN_EXCLUSIVE,
     "Optimal muscle length."},
    {"L_initial", "m", NAN, 0.0, INFINITY,
     LAMSA_PARAM_DERIVED | LAMSA_PARAM_MIN_EXCLUSIVE,
     "Muscle length at zero contraction; defaults to L_opt."},
    {"r_act", "1/s", NAN, 0.0, INFINITY,
     LAMSA_PARAM_REQUIRED | LAMSA_PARAM_MIN_EXCLUSIVE | LAMSA_PARAM_INF_OK,
     "Activation rate: full activation at t = 1/r_act (.inf: instantaneous)."},
    {"a_L", "", 2.08, 0.0, INFINITY, LAMSA_PARAM_MIN_EXCLUSIVE,
     "Exponent a of the force-length curve."},
    {"b_L", "", -2.89, -INFINITY, INFINITY, 0u,
     "Exponent b of the force-length curve."},
    {"s", "", -0.75, -INFINITY, INFINITY, 0u,
     "Width s of the force-length curve (non-zero)."},
};

static lamsa_instance *create(const lamsa_host *host, const double *values)
{
    if (values[P_S] == 0.0) {
        host->error(host->context, "s", "s must be non-zero");
        return NULL;
    }
    lamsa_instance muscle = {
        .f_max = values[P_F_MAX],
        .v_max = values[P_V_MAX],
        .l_opt = values[P_L_OPT],
        /* DERIVED: absent (NaN) means L_initial = L_opt (spec §6.1). */
        .l_initial = isnan(values[P_L_INITIAL]) ? values[P_L_OPT]
                                                : values[P_L_INITIAL],
        .r_act = values[P_R_ACT],
        .a_l = values[P_A_L],
        .b_l = values[P_B_L],
        .s = values[P_S],
    };
    return instance_copy(host, &muscle, sizeof muscle);
}

/* exp(-|(L^b - 1)/s|^a), Rosario et al. 2016 (spec §6.1). */
static double force_length(const lamsa_instance *m, double l)
{
    return exp(-pow(fabs((pow(l, m->b_l) - 1.0) / m->s), m->a_l));
}

/* (1 - |ẋ|/v_max)/(1 + 4|ẋ|/v_max), 1 for v_max = ∞ (spec §6.1). */
static double force_velocity(const lamsa_instance *m, double xdot)
{
    if (isinf(m->v_max))
        return 1.0;
    double v = fabs(xdot) / m->v_max;
    return (1.0 - v) / (1.0 + 4.0 * v);
}

/* max(0, min(r_act t, 1)); 1 for t = ∞ (relaxed) or r_act = ∞ (spec §6.1). */
static double activation(const lamsa_instance *m, double t)
{
    return fmax(0.0, activation_ramp(m->r_act, t));
}

static double muscle_force(const lamsa_instance *self, double t, double x,
                           double xdot, const double *state)
{
    (void)state;
    if (!isfinite(x) || !isfinite(xdot) || isnan(t) || t == -INFINITY)
        return NAN;
    /* Force-length window 0.7 ≤ L ≤ 1.3, written on x (spec §6.1). */
    if (x < self->l_initial - 1.3 * self->l_opt ||
        x > self->l_initial - 0.7 * self->l_opt)
        return 0.0;
    double l = (self->l_initial - x) / self->l_opt;
    double f = self->f_max * force_length(self, l) *
               force_velocity(self, xdot) * activation(self, t);
    return fmax(f, 0.0); /* a muscle only pulls */
}

/* Largest contraction: the short end of the window, L = 0.7 (spec §6.1).
 * May be ≤ 0 (L_initial < 0.7 L_opt): the host reports loading_failed. */
static double muscle_range(const lamsa_instance *self)
{
    return self->l_initial - 0.7 * self->l_opt;
}

/* The activation ramp ends at t = 1/r_act (spec §7). */
static uint32_t breakpoints(const lamsa_instance *self, double *times,
                            uint32_t capacity)
{
    return activation_breakpoints(self->r_act, times, capacity);
}

static const lamsa_motor_api motor_api = {
    .struct_size = sizeof(lamsa_motor_api),
    .roles = LAMSA_ROLE_LOADING | LAMSA_ROLE_UNLATCHING,
    .flags = 0u,
    .force = muscle_force,
    .range = muscle_range,
};

static const lamsa_component descriptor = {
    LAMSA_COMPONENT_HEAD,
    .kind = LAMSA_KIND_MOTOR,
    .name = "hill_muscle",
    .version = "1.0.0",
    .summary = "Hill-type muscle with force-length, force-velocity, activation",
    .citation = "Rosario et al. 2016; Cook et al. 2022 Integr. Org. Biol. "
                "4:obac032, Appendix A",
    LAMSA_PARAM_TABLE(params),
    .create = create,
    .destroy = instance_free,
    .breakpoints = breakpoints,
    .motor = &motor_api,
};

LAMSA_PLUGIN_SINGLE(descriptor)
