/*
 * linear_elastic_extensional — a bar of linear elastic material (Young's
 * modulus E, cross-section A, length L, density rho, failure stress
 * sigma_f) as a spring (model.md §6.2; Cook et al. 2022):
 *
 *   a linear spring with k = E A / L, mass = rho A L, F_max = sigma_f A,
 *   rest_length = L:  F_sp(y) = -k y, limited to ±F_max.
 */
#include "extensional.h" /* the instance: an elastic spring */
#include <lamsa/sdk/instance.h>

#include <lamsa/plugin.h>
#include <math.h>

static const lamsa_param params[EXTENSIONAL_PARAM_COUNT] = {
    EXTENSIONAL_PARAMS,
};

static lamsa_instance *create(const lamsa_host *host, const double *values)
{
    elastic_spring bar;
    if (extensional_read(host, values, &bar) != 0) return NULL;
    return lamsa_instance_copy(host, &bar, sizeof bar);
}

/* -k y with k = E A / L, limited to ±sigma_f A; mass rho A L; range
 * F_max/k = sigma_f L / E, ∞ for sigma_f = ∞ (model.md §6.2). */
static const lamsa_spring_api spring_api = {
    .struct_size = sizeof(lamsa_spring_api),
    .force = linear_spring_force,
    .mass = elastic_spring_mass,
    .range = linear_spring_range,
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
    .destroy = lamsa_instance_free,
    .spring = &spring_api,
};

LAMSA_PLUGIN_SINGLE(descriptor)
