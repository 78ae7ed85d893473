/*
 * linear_elastic_extensional — a bar of linear elastic material (Young's
 * modulus E, cross-section A, length L, density rho, failure stress
 * sigma_f) as a spring (spec §6.2; Cook et al. 2022):
 *
 *   a linear spring with k = E A / L, mass = rho A L, F_max = sigma_f A,
 *   rest_length = L:  F_sp(y) = -k y, limited to ±F_max.
 */
#include "extensional.h"
#include "spring_laws.h"

#include <lamsa/plugin.h>
#include <math.h>
#include <stdlib.h>

struct lamsa_instance {
    extensional_spring bar; /* k, mass, F_max, rest length */
};

static const lamsa_param params[EXTENSIONAL_PARAM_COUNT] = {
    EXTENSIONAL_PARAMS,
};

static lamsa_instance *create(const lamsa_host *host, const double *values)
{
    lamsa_instance *self = malloc(sizeof *self);
    if (!self) {
        host->error(host->context, NULL, "out of memory");
        return NULL;
    }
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
    /* -k y with k = E A / L, limited to ±sigma_f A (spec §6.2). */
    return linear_law_force(self->bar.stiffness, self->bar.f_max, y);
}

/* rho A L (spec §6.2). */
static double spring_mass(const lamsa_instance *self)
{
    return self->bar.mass;
}

/* F_max/k = sigma_f L / E (spec §6.2); ∞ for sigma_f = ∞. */
static double spring_range(const lamsa_instance *self)
{
    return linear_law_range(self->bar.stiffness, self->bar.f_max);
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
    .name = "linear_elastic_extensional",
    .version = "1.0.0",
    .summary = "Bar of linear elastic material: k = E A / L, F_max = sigma_f A",
    .citation = "Cook et al. 2022, Integr. Org. Biol. 4:obac032; Didcock et al. "
                "2020",
    LAMSA_PARAM_TABLE(params),
    .create = create,
    .destroy = destroy,
    .spring = &spring_api,
};

LAMSA_PLUGIN_SINGLE(descriptor)
