/*
 * hill_muscle — a Hill-type muscle motor (model.md §6.1; Rosario et al. 2016;
 * Cook et al. 2022, Appendix A, Table A1):
 *
 *   F = F_max · force_length(L) · force_velocity(ẋ) · activation(t),
 *   L = (L_initial - x)/L_opt,
 *
 * non-zero only in the window L_initial - 1.3 L_opt ≤ x ≤ L_initial - 0.7 L_opt
 * (0.7 ≤ L ≤ 1.3), and never negative.  The equations are the SDK's
 * <lamsa/sdk/hill.h>, which third-party muscles build on too.
 */
#include <lamsa/sdk/hill.h>
#include <lamsa/sdk/instance.h>

#include <lamsa/plugin.h>

struct lamsa_instance {
    lamsa_hill_muscle muscle; /* first: the SDK's motor functions read it */
};

static const lamsa_param params[LAMSA_HILL_PARAM_COUNT] = {LAMSA_HILL_PARAMS};

static lamsa_instance *create(const lamsa_host *host, const double *values)
{
    lamsa_instance self;
    if (!lamsa_hill_from_values(host, values, &self.muscle)) return NULL;
    return lamsa_instance_copy(host, &self, sizeof self);
}

/* The SDK's Hill muscle functions: the instance begins with the muscle. */
static const lamsa_motor_api motor_api = {
    .struct_size = sizeof(lamsa_motor_api),
    .roles = LAMSA_ROLE_LOADING | LAMSA_ROLE_UNLATCHING,
    .flags = 0u,
    .force = lamsa_hill_motor_force,
    .range = lamsa_hill_motor_range,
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
    .destroy = lamsa_instance_free,
    .breakpoints = lamsa_hill_motor_breakpoints,
    .motor = &motor_api,
};

LAMSA_PLUGIN_SINGLE(descriptor)
