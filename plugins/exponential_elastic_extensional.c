/*
 * exponential_elastic_extensional — a bar of exponentially stiffening
 * material (modulus E at zero strain, cross-section A, length L, density
 * rho, failure stress sigma_f, characteristic length l_c) as a spring
 * (model.md §6.2; Monroy et al. 2017; Cook et al. 2022):
 *
 *   an exponential spring with k0 = E A / L, mass = rho A L,
 *   F_max = sigma_f A:  F_sp(y) = min(l_c k0 (e^(-y/l_c) - 1), F_max).
 */
#include "extensional.h" /* the instance: an elastic spring */
#include <lamsa/sdk/instance.h>

#include <lamsa/plugin.h>
#include <math.h>

enum { P_L_C = EXTENSIONAL_PARAM_COUNT, P_COUNT };

static const lamsa_param params[P_COUNT] = {
    EXTENSIONAL_PARAMS,
    {"l_c", "m", NAN, 0.0, INFINITY, LAMSA_PARAM_REQUIRED | LAMSA_PARAM_MIN_EXCLUSIVE,
     "Characteristic length of the exponential stiffening."},
};

static lamsa_instance *create(const lamsa_host *host, const double *values)
{
    elastic_spring bar;
    if (extensional_read(host, values, &bar) != 0) return NULL;
    bar.l_c = values[P_L_C];
    return lamsa_instance_copy(host, &bar, sizeof bar);
}

/* l_c k0 (e^(-y/l_c) - 1) with k0 = E A / L, limited to sigma_f A; mass
 * rho A L; range l_c ln(F_max/(l_c k0) + 1), ∞ for sigma_f = ∞
 * (model.md §6.2). */
static const lamsa_spring_api spring_api = {
    .struct_size = sizeof(lamsa_spring_api),
    .force = exponential_spring_force,
    .mass = elastic_spring_mass,
    .range = exponential_spring_range,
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
    .destroy = lamsa_instance_free,
    .spring = &spring_api,
};

LAMSA_PLUGIN_SINGLE(descriptor)
