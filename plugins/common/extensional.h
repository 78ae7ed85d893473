/*
 * extensional.h — a bar of elastic material loaded in tension or
 * compression, as a spring (model.md §6.2, linear_elastic_extensional and
 * exponential_elastic_extensional): the material parameters E, A, L, rho,
 * sigma_f and their mapping to the spring's stiffness, mass and force limit.
 *
 * A plugin puts EXTENSIONAL_PARAMS first in its parameter table, its own
 * parameters after, at values[EXTENSIONAL_PARAM_COUNT + i], and reads the
 * mapping into its elastic spring (spring_common.h) with extensional_read.
 * Header-only, compiled into each module with hidden visibility: not part
 * of the plugin ABI.
 */
#ifndef LAMSA_EXTENSIONAL_H
#define LAMSA_EXTENSIONAL_H

#include "spring_common.h"

#include <lamsa/plugin.h>
#include <math.h>

#define EXTENSIONAL_PARAM_COUNT 5u

/* The material rows of an extensional spring's parameter table, in the
 * order read by extensional_read (model.md §6.2). */
#define EXTENSIONAL_PARAMS                                                                         \
    {"E",                                                                                          \
     "Pa",                                                                                         \
     NAN,                                                                                          \
     0.0,                                                                                          \
     INFINITY,                                                                                     \
     LAMSA_PARAM_REQUIRED | LAMSA_PARAM_MIN_EXCLUSIVE,                                             \
     "Young's modulus of the material."},                                                          \
        {"A",                                                                                      \
         "m^2",                                                                                    \
         NAN,                                                                                      \
         0.0,                                                                                      \
         INFINITY,                                                                                 \
         LAMSA_PARAM_REQUIRED | LAMSA_PARAM_MIN_EXCLUSIVE,                                         \
         "Cross-sectional area of the bar."},                                                      \
        {"L",                                                                                      \
         "m",                                                                                      \
         NAN,                                                                                      \
         0.0,                                                                                      \
         INFINITY,                                                                                 \
         LAMSA_PARAM_REQUIRED | LAMSA_PARAM_MIN_EXCLUSIVE,                                         \
         "Stress-free length of the bar (its rest length)."},                                      \
        {"rho",                                                                                    \
         "kg/m^3",                                                                                 \
         0.0,                                                                                      \
         0.0,                                                                                      \
         INFINITY,                                                                                 \
         0u,                                                                                       \
         "Density of the material (0: a massless spring)."},                                       \
    {                                                                                              \
        "sigma_f", "Pa", INFINITY, 0.0, INFINITY, LAMSA_PARAM_MIN_EXCLUSIVE | LAMSA_PARAM_INF_OK,  \
            "Failure stress, where the force saturates (.inf: never)."                             \
    }

/* Map values[0 .. EXTENSIONAL_PARAM_COUNT-1] (E, A, L, rho, sigma_f) to the
 * spring a bar makes, model.md §6.2: k = E A / L (k0 of the exponential law),
 * mass = rho A L, F_max = sigma_f A; its rest length L is informational.
 * *out's l_c is left 0.  Each value is valid alone (the host checked it);
 * their products must be too.  Returns 0, or -1 after host->error. */
static inline int extensional_read(const lamsa_host *host, const double *values,
                                   elastic_spring *out)
{
    enum { P_E, P_A, P_L, P_RHO, P_SIGMA_F };
    double e = values[P_E], a = values[P_A], l = values[P_L];
    *out = (elastic_spring){
        .stiffness = e * a / l,         /* k = E A / L, model.md §6.2 */
        .mass = values[P_RHO] * a * l,  /* m = rho A L, model.md §6.2 */
        .f_max = values[P_SIGMA_F] * a, /* F_max = sigma_f A, §6.2    */
    };
    if (!(isfinite(out->stiffness) && out->stiffness > 0.0)) {
        host->error(host->context, "E",
                    "stiffness E A / L = %g N/m (E = %g Pa, A = %g m^2, "
                    "L = %g m) is not a finite positive number",
                    out->stiffness, e, a, l);
        return -1;
    }
    if (!isfinite(out->mass)) {
        host->error(host->context, "rho", "mass rho A L = %g kg is not finite", out->mass);
        return -1;
    }
    if (!(out->f_max > 0.0) || (isfinite(values[P_SIGMA_F]) && !isfinite(out->f_max))) {
        host->error(host->context, "sigma_f",
                    "force limit sigma_f A = %g N (sigma_f = %g Pa) is not a "
                    "positive number",
                    out->f_max, values[P_SIGMA_F]);
        return -1;
    }
    return 0;
}

#endif /* LAMSA_EXTENSIONAL_H */
