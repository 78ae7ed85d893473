/*
 * spring_common.h — the instance and spring functions of the built-in
 * elastic springs (model.md §6.2).  linear_spring, exponential_spring and the
 * two extensional springs are each one of the elastic laws of spring_laws.h
 * with a stiffness, a mass and a force limit (the exponential law also with
 * its characteristic length); they differ only in their parameters and in
 * how those map to these constants.
 *
 * A plugin including this header has this struct lamsa_instance (also
 * named elastic_spring): its create maps its values to one (instance.h's
 * lamsa_instance_copy puts it on the heap), and its lamsa_spring_api lists the
 * functions of its law.  Header-only (static inline), compiled into each
 * spring module with hidden visibility: not part of the plugin ABI.
 */
#ifndef LAMSA_SPRING_COMMON_H
#define LAMSA_SPRING_COMMON_H

#include <lamsa/sdk/instance.h>
#include "spring_laws.h"

#include <lamsa/plugin.h>

/* The last rows of the parameter tables of linear_spring and
 * exponential_spring, after their law's own (model.md §6.2). */
#define ELASTIC_SPRING_COMMON_PARAMS                                                               \
    {"mass", "kg", 0.0, 0.0, INFINITY, 0u, "Spring mass (a third of it moves with the load)."},    \
        {"F_max",                                                                                  \
         "N",                                                                                      \
         INFINITY,                                                                                 \
         0.0,                                                                                      \
         INFINITY,                                                                                 \
         LAMSA_PARAM_MIN_EXCLUSIVE | LAMSA_PARAM_INF_OK,                                           \
         "Force at which the spring saturates (.inf: never)."},                                    \
    {                                                                                              \
        "rest_length", "m", 0.01, 0.0, INFINITY, LAMSA_PARAM_MIN_EXCLUSIVE,                        \
            "Stress-free length (informational; the model uses displacements)."                    \
    }

/* The constants of an elastic spring. */
struct lamsa_instance {
    double stiffness; /* k, or k0 of the exponential law, N/m       */
    double l_c;       /* characteristic length, m (exponential law) */
    double mass;      /* kg                                          */
    double f_max;     /* N, may be +inf                              */
};
typedef struct lamsa_instance elastic_spring;

/* The spring's own mass (a third of it moves with the load, model.md §6.2). */
static inline double elastic_spring_mass(const lamsa_instance *self) { return self->mass; }

/* -k y, limited to ±F_max (model.md §6.2); independent of t and ẏ. */
static inline double linear_spring_force(const lamsa_instance *self, double t, double y,
                                         double ydot, const double *state)
{
    (void)t;
    (void)ydot;
    (void)state;
    return linear_law_force(self->stiffness, self->f_max, y);
}

/* |y| at which the force reaches F_max: F_max/k (model.md §6.2); ∞ for
 * F_max = ∞. */
static inline double linear_spring_range(const lamsa_instance *self)
{
    return linear_law_range(self->stiffness, self->f_max);
}

/* l_c k0 (e^(-y/l_c) - 1), limited to F_max (model.md §6.2); independent of t
 * and ẏ. */
static inline double exponential_spring_force(const lamsa_instance *self, double t, double y,
                                              double ydot, const double *state)
{
    (void)t;
    (void)ydot;
    (void)state;
    return exponential_law_force(self->stiffness, self->l_c, self->f_max, y);
}

/* |y| at which the force reaches F_max: l_c ln(F_max/(l_c k0) + 1)
 * (model.md §6.2); ∞ for F_max = ∞. */
static inline double exponential_spring_range(const lamsa_instance *self)
{
    return exponential_law_range(self->stiffness, self->l_c, self->f_max);
}

#endif /* LAMSA_SPRING_COMMON_H */
