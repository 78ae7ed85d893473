/*
 * exponential_elastic_extensional — a bar of exponentially stiffening
 * material (modulus E at zero strain, cross-section A, length L, density
 * rho, failure stress sigma_f, characteristic length l_c) as a spring
 * (spec §6.2; Monroy et al. 2017; Cook et al. 2022):
 *
 *   an exponential spring with k0 = E A / L, mass = rho A L,
 *   F_max = sigma_f A:  F_sp(y) = min(l_c k0 (e^(-y/l_c) - 1), F_max).
 */
#include "extensional.h"
#include "spring_laws.h"

#include <lamsa/plugin.h>
#include <math.h>
#include <stdlib.h>

struct lamsa_instance {
    extensional_spring bar; /* k0, mass, F_max, rest length */
    double l_c;             /* characteristic length, m     */
};

enum { P_L_C = EXTENSIONAL_PARAM_COUNT, P_COUNT };

static const lamsa_param params[P_COUNT] = {
    EXTENSIONAL_PARAMS,
    {"l_c", "m", NAN, 0.0, INFINITY,
     LAMSA_PARAM_REQUIRED | LAMSA_PARAM_MIN_EXCLUSIVE,
     "Characteristic length of the exponential stiffening."},
};

static lamsa_instance *create(const lamsa_host *host, const double *values)
{
    lamsa_instance *self = malloc(sizeof *self);
    if (!self) {
        host->error(host->context, NULL, "out of memory");
        return NULL;
    }
    self->l_c = values[P_L_C];
    if (extensional_read(host, values, &self->bar) != 0) {
        free(self);
        return NULL;
    }
    return self;
}

static void destroy(lamsa_instance *self)
{
    free(self);
}

static double spring_force(const lamsa_instance *self, double t, double y,
                           double ydot, const double *state)
{
    (void)t;
    (void)ydot;
    (void)state;
    /* l_c k0 (e^(-y/l_c) - 1) with k0 = E A / L, limited to sigma_f A
     * (spec §6.2). */
    return exponential_law_force(self->bar.stiffness, self->l_c,
                                 self->bar.f_max, y);
}

/* rho A L (spec §6.2). */
static double spring_mass(const lamsa_instance *self)
{
    return self->bar.mass;
}

/* l_c ln(F_max/(l_c k0) + 1) (spec §6.2); ∞ for sigma_f = ∞. */
static double spring_range(const lamsa_instance *self)
{
    return exponential_law_range(self->bar.stiffness, self->l_c,
                                 self->bar.f_max);
}

static const lamsa_spring_api spring_api = {
    .struct_size = sizeof(lamsa_spring_api),
    .force = spring_force,
    .mass = spring_mass,
    .range = spring_range,
};

static const lamsa_component descriptor = {
    LAMSA_COMPONENT_HEAD,
    .kind = LAMSA_KIND_SPRING,
    .name = "exponential_elastic_extensional",
    .version = "1.0.0",
    .summary = "Bar of exponentially stiffening material: k0 = E A / L, "
               "F_max = sigma_f A",
    .citation = "Monroy et al. 2017; Cook et al. 2022, Integr. Org. Biol. "
                "4:obac032; Didcock et al. 2020",
    LAMSA_PARAM_TABLE(params),
    .create = create,
    .destroy = destroy,
    .spring = &spring_api,
};

LAMSA_PLUGIN_SINGLE(descriptor)
