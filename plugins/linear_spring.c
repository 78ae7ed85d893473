/*
 * linear_spring — a Hookean spring saturating at ±F_max (model.md §6.2; Cook et
 * al. 2022, Table A1):
 *
 *   F_sp(y) = -k y, limited to ±F_max,
 *
 * positive (pushing towards y = 0) for the loaded y < 0; range F_max/k.
 */
#include <lamsa/sdk/instance.h>
#include "spring_common.h" /* the instance: an elastic spring */

#include <lamsa/plugin.h>
#include <math.h>

enum { P_K, P_MASS, P_F_MAX, P_REST_LENGTH, P_COUNT };

static const lamsa_param params[P_COUNT] = {
    {"k", "N/m", NAN, 0.0, INFINITY, LAMSA_PARAM_REQUIRED | LAMSA_PARAM_MIN_EXCLUSIVE,
     "Stiffness of the spring."},
    ELASTIC_SPRING_COMMON_PARAMS,
};

static lamsa_instance *create(const lamsa_host *host, const double *values)
{
    elastic_spring spring = {
        .stiffness = values[P_K],
        .mass = values[P_MASS],
        .f_max = values[P_F_MAX],
    };
    return lamsa_instance_copy(host, &spring, sizeof spring);
}

/* -k y, limited to ±F_max; range F_max/k (model.md §6.2). */
static const lamsa_spring_api spring_api = {
    .struct_size = sizeof(lamsa_spring_api),
    .force = linear_spring_force,
    .mass = elastic_spring_mass,
    .range = linear_spring_range,
};

static const lamsa_component descriptor = {
    LAMSA_COMPONENT_HEAD,
    .kind = LAMSA_KIND_SPRING,
    .name = "linear_spring",
    .version = "1.0.0",
    .summary = "Linear (Hookean) spring, saturating at F_max",
    .citation = "Cook et al. 2022, Integr. Org. Biol. 4:obac032, Table A1",
    LAMSA_PARAM_TABLE(params),
    .create = create,
    .destroy = lamsa_instance_free,
    .spring = &spring_api,
};

LAMSA_PLUGIN_SINGLE(descriptor)
