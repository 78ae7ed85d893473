/* SPDX-License-Identifier: MIT */
/*
 * <lamsa/sdk/hill.h> — the Hill-type muscle of model.md §6.1 (Rosario et al.
 * 2016; Cook et al. 2022, Appendix A, Table A1) as building blocks, so that
 * a plugin can be a Hill muscle with something added (the built-in
 * hill_muscle is exactly this; examples/q10-muscle scales it with
 * temperature):
 *
 *   F = F_max · force_length(L) · force_velocity(ẋ) · activation(t),
 *   L = (L_initial - x)/L_opt,
 *
 * non-zero only in the window 0.7 ≤ L ≤ 1.3, and never negative.
 *
 * LAMSA_HILL_PARAMS is the parameter table's eight rows, in the order of
 * enum lamsa_hill_param, for a plugin's own table to begin with;
 * lamsa_hill_from_values reads them.  A plugin whose struct lamsa_instance
 * begins with its lamsa_hill_muscle can use lamsa_hill_motor_force,
 * lamsa_hill_motor_range and lamsa_hill_motor_breakpoints as its motor
 * table's functions and its breakpoints.  Part of the plugin SDK (see
 * <lamsa/sdk/instance.h>): header-only, not part of the binary ABI.
 */
#ifndef LAMSA_SDK_HILL_H
#define LAMSA_SDK_HILL_H

#include <lamsa/plugin.h>
#include <lamsa/sdk/activation.h>
#include <math.h>

typedef struct lamsa_hill_muscle {
    double f_max;       /* N                       */
    double v_max;       /* m/s, may be +inf        */
    double l_opt;       /* m                       */
    double l_initial;   /* m                       */
    double r_act;       /* 1/s, may be +inf        */
    double a_l, b_l, s; /* force-length shape      */
} lamsa_hill_muscle;

enum lamsa_hill_param {
    LAMSA_HILL_F_MAX,
    LAMSA_HILL_V_MAX,
    LAMSA_HILL_L_OPT,
    LAMSA_HILL_L_INITIAL,
    LAMSA_HILL_R_ACT,
    LAMSA_HILL_A_L,
    LAMSA_HILL_B_L,
    LAMSA_HILL_S,
    LAMSA_HILL_PARAM_COUNT
};

/* model.md §6.1 and Table A1: the shape defaults are Rosario et al. 2016's. */
#define LAMSA_HILL_PARAMS                                                                          \
    {"F_max",                                                                                      \
     "N",                                                                                          \
     NAN,                                                                                          \
     0.0,                                                                                          \
     INFINITY,                                                                                     \
     LAMSA_PARAM_REQUIRED | LAMSA_PARAM_MIN_EXCLUSIVE,                                             \
     "Maximum isometric force at the optimal length."},                                            \
        {"v_max",                                                                                  \
         "m/s",                                                                                    \
         NAN,                                                                                      \
         0.0,                                                                                      \
         INFINITY,                                                                                 \
         LAMSA_PARAM_REQUIRED | LAMSA_PARAM_MIN_EXCLUSIVE | LAMSA_PARAM_INF_OK,                    \
         "Maximum contraction velocity (.inf: no force-velocity trade-off)."},                     \
        {"L_opt",                                                                                  \
         "m",                                                                                      \
         NAN,                                                                                      \
         0.0,                                                                                      \
         INFINITY,                                                                                 \
         LAMSA_PARAM_REQUIRED | LAMSA_PARAM_MIN_EXCLUSIVE,                                         \
         "Optimal muscle length."},                                                                \
        {"L_initial",                                                                              \
         "m",                                                                                      \
         NAN,                                                                                      \
         0.0,                                                                                      \
         INFINITY,                                                                                 \
         LAMSA_PARAM_DERIVED | LAMSA_PARAM_MIN_EXCLUSIVE,                                          \
         "Muscle length at zero contraction; defaults to L_opt."},                                 \
        {"r_act",                                                                                  \
         "1/s",                                                                                    \
         NAN,                                                                                      \
         0.0,                                                                                      \
         INFINITY,                                                                                 \
         LAMSA_PARAM_REQUIRED | LAMSA_PARAM_MIN_EXCLUSIVE | LAMSA_PARAM_INF_OK,                    \
         "Activation rate: full activation at t = 1/r_act (.inf: instantaneous)."},                \
        {"a_L",                                                                                    \
         "",                                                                                       \
         2.08,                                                                                     \
         0.0,                                                                                      \
         INFINITY,                                                                                 \
         LAMSA_PARAM_MIN_EXCLUSIVE,                                                                \
         "Exponent a of the force-length curve."},                                                 \
        {"b_L", "", -2.89, -INFINITY, INFINITY, 0u, "Exponent b of the force-length curve."},      \
    {                                                                                              \
        "s", "", -0.75, -INFINITY, INFINITY, 0u, "Width s of the force-length curve (non-zero)."   \
    }

/* The muscle of the first LAMSA_HILL_PARAM_COUNT values of a table that
 * begins with LAMSA_HILL_PARAMS; 0 after host->error when s = 0. */
static inline int lamsa_hill_from_values(const lamsa_host *host, const double *values,
                                         lamsa_hill_muscle *muscle)
{
    if (values[LAMSA_HILL_S] == 0.0) {
        host->error(host->context, "s", "s must be non-zero");
        return 0;
    }
    double l_opt = values[LAMSA_HILL_L_OPT];
    double l_initial = values[LAMSA_HILL_L_INITIAL];
    muscle->f_max = values[LAMSA_HILL_F_MAX];
    muscle->v_max = values[LAMSA_HILL_V_MAX];
    muscle->l_opt = l_opt;
    /* DERIVED: absent (NaN) means L_initial = L_opt (model.md §6.1). */
    muscle->l_initial = isnan(l_initial) ? l_opt : l_initial;
    muscle->r_act = values[LAMSA_HILL_R_ACT];
    muscle->a_l = values[LAMSA_HILL_A_L];
    muscle->b_l = values[LAMSA_HILL_B_L];
    muscle->s = values[LAMSA_HILL_S];
    return 1;
}

/* exp(-|(L^b - 1)/s|^a), Rosario et al. 2016 (model.md §6.1). */
static inline double lamsa_hill_force_length(const lamsa_hill_muscle *m, double l)
{
    return exp(-pow(fabs((pow(l, m->b_l) - 1.0) / m->s), m->a_l));
}

/* (1 - |ẋ|/v_max)/(1 + 4|ẋ|/v_max), 1 for v_max = ∞ (model.md §6.1). */
static inline double lamsa_hill_force_velocity(const lamsa_hill_muscle *m, double xdot)
{
    if (isinf(m->v_max)) return 1.0;
    double v = fabs(xdot) / m->v_max;
    return (1.0 - v) / (1.0 + 4.0 * v);
}

/* The motor force at time t, contraction x and velocity ẋ (model.md §6.1);
 * NaN for a non-finite x or ẋ. */
static inline double lamsa_hill_force(const lamsa_hill_muscle *m, double t, double x, double xdot)
{
    if (!isfinite(x) || !isfinite(xdot) || isnan(t) || t == -INFINITY) return NAN;
    /* Force-length window 0.7 ≤ L ≤ 1.3, written on x (model.md §6.1). */
    if (x < m->l_initial - 1.3 * m->l_opt || x > m->l_initial - 0.7 * m->l_opt) return 0.0;
    double l = (m->l_initial - x) / m->l_opt;
    /* max(0, min(r_act t, 1)); 1 at t = ∞ or r_act = ∞ (model.md §6.1). */
    double activation = fmax(0.0, lamsa_activation_ramp(m->r_act, t));
    double f =
        m->f_max * lamsa_hill_force_length(m, l) * lamsa_hill_force_velocity(m, xdot) * activation;
    return fmax(f, 0.0); /* a muscle only pulls */
}

/* Largest contraction: the short end of the window, L = 0.7 (model.md §6.1).
 * May be ≤ 0 (L_initial < 0.7 L_opt): the host reports loading_failed. */
static inline double lamsa_hill_range(const lamsa_hill_muscle *m)
{
    return m->l_initial - 0.7 * m->l_opt;
}

/* The muscle of an instance whose first member is a lamsa_hill_muscle (a
 * pointer to a struct converts to one to its first member, C17 6.7.2.1). */
static inline const lamsa_hill_muscle *lamsa_hill_of(const lamsa_instance *self)
{
    return (const lamsa_hill_muscle *)(const void *)self;
}

/* lamsa_motor_api.force of such an instance: lamsa_hill_force (§6.1). */
static inline double lamsa_hill_motor_force(const lamsa_instance *self, double t, double x,
                                            double xdot, const double *state)
{
    (void)state; /* no internal states */
    return lamsa_hill_force(lamsa_hill_of(self), t, x, xdot);
}

/* lamsa_motor_api.range: the short end of the window, L = 0.7 (§6.1). */
static inline double lamsa_hill_motor_range(const lamsa_instance *self)
{
    return lamsa_hill_range(lamsa_hill_of(self));
}

/* lamsa_component.breakpoints: the activation ramp ends at t = 1/r_act
 * (model.md §7). */
static inline uint32_t lamsa_hill_motor_breakpoints(const lamsa_instance *self, double *times,
                                                    uint32_t capacity)
{
    return lamsa_activation_breakpoints(lamsa_hill_of(self)->r_act, times, capacity);
}

#endif /* LAMSA_SDK_HILL_H */
