/*
 * exponential_spring — a tendon-like spring stiffening exponentially with
 * deformation (model.md §6.2; Monroy et al. 2017; Cook et al. 2022, Table A1):
 *
 *   F_sp(y) = min(l_c k0 (e^(-y/l_c) - 1), F_max),
 *
 * positive (pushing towards y = 0) for the loaded y < 0; stiffness k0 at
 * y = 0.
 */
#include <lamsa/sdk/instance.h>
#include "spring_common.h" /* the instance: an elastic spring */

#include <lamsa/plugin.h>
#include <math.h>

enum { P_K0, P_L_C, P_MASS, P_F_MAX, P_REST_LENGTH, P_COUNT };

static const lamsa_param params[P_COUNT] = {
    {"k0", "N/m", NAN, 0.0, INFINITY, LAMSA_PARAM_REQUIRED | LAMSA_PARAM_MIN_EXCLUSIVE,
     "Stiffness at zero deformation."},
    {"l_c", "m", NAN, 0.0, INFINITY, LAMSA_PARAM_REQUIRED | LAMSA_PARAM_MIN_EXCLUSIVE,
     "Characteristic length of the exponential stiffening."},
    ELASTIC_SPRING_COMMON_PARAMS,
};

static lamsa_instance *create(const lamsa_host *host, const double *values)
{
    elastic_spring spring = {
        .stiffness = values[P_K0],
        .l_c = values[P_L_C],
        .mass = values[P_MASS],
        .f_max = values[P_F_MAX],
    };
    return lamsa_instance_copy(host, &spring, sizeof spring);
}

/* l_c k0 (e^(-y/l_c) - 1), limited to F_max; range
 * l_c ln(F_max/(l_c k0) + 1) (model.md §6.2). */
static const lamsa_spring_api spring_api = {
    .struct_size = sizeof(lamsa_spring_api),
    .force = exponential_spring_force,
    .mass = elastic_spring_mass,
    .range = exponential_spring_range,
};

static const lamsa_component descriptor = {
    LAMSA_COMPONENT_HEAD,
    .kind = LAMSA_KIND_SPRING,
    .name = "exponential_spring",
    .version = "1.0.0",
    .summary = "Spring stiffening exponentially, saturating at F_max",
    .citation = "Monroy et al. 2017",
    LAMSA_PARAM_TABLE(params),
    .create = create,
    .destroy = lamsa_instance_free,
    .spring = &spring_api,
};

LAMSA_PLUGIN_SINGLE(descriptor)
