/*
 * point_mass — an end mass driven through a lever of effective mechanical
 * advantage EMA, small angles (model.md §6.4; Cook et al. 2022, Appendix B,
 * eq. B.5).  Its effective mass along y is constant; kinematics at the end
 * mass are the host's default (divide by EMA).
 */
#include <lamsa/sdk/instance.h>
#include "lever.h"

#include <lamsa/plugin.h>
#include <math.h>

struct lamsa_instance {
    double m_load; /* effective mass along y, kg */
    double ema;
};

enum { P_MASS, P_LEVER_MASS, P_EMA, P_COUNT };

static const lamsa_param params[P_COUNT] = {
    {"mass", "kg", NAN, 0.0, INFINITY, LAMSA_PARAM_REQUIRED | LAMSA_PARAM_MIN_EXCLUSIVE,
     "End mass m_end being accelerated."},
    {"lever_mass", "kg", 0.0, 0.0, INFINITY, 0u,
     "Mass m_rod of the uniform lever carrying the end mass."},
    {"EMA", "", 1.0, 0.0, INFINITY, LAMSA_PARAM_MIN_EXCLUSIVE,
     "Effective mechanical advantage: spring-end motion over end-mass motion."},
};

static lamsa_instance *create(const lamsa_host *host, const double *values)
{
    double ema = values[P_EMA];
    lamsa_instance load = {
        /* I/L1², constant at small angles (model.md §6.4, eq. B.5). */
        .m_load = lever_reduced_mass(values[P_MASS], values[P_LEVER_MASS], 1.0 / ema),
        .ema = ema,
    };
    return lamsa_instance_copy(host, &load, sizeof load);
}

/* Constant: y is unused. */
static double effective_mass(const lamsa_instance *self, double y)
{
    (void)y;
    return self->m_load;
}

static double load_ema(const lamsa_instance *self) { return self->ema; }

static const lamsa_load_api load_api = {
    .struct_size = sizeof(lamsa_load_api),
    .effective_mass = effective_mass,
    .ema = load_ema,
};

static const lamsa_component descriptor = {
    LAMSA_COMPONENT_HEAD,
    .kind = LAMSA_KIND_LOAD,
    .name = "point_mass",
    .version = "1.0.0",
    .summary = "End mass on a lever of given EMA, small angles",
    .citation = "Cook et al. 2022, Integr. Org. Biol. 4:obac032, Appendix B",
    LAMSA_PARAM_TABLE(params),
    .create = create,
    .destroy = lamsa_instance_free,
    .load = &load_api,
};

LAMSA_PLUGIN_SINGLE(descriptor)
