/*
 * linear_spring — a Hookean spring saturating at ±F_max (spec §6.2; Cook et
 * al. 2022, Table A1):
 *
 *   F_sp(y) = -k y, limited to ±F_max,
 *
 * positive (pushing towards y = 0) for the loaded y < 0; range F_max/k.
 */
#include "spring_laws.h"

#include <lamsa/plugin.h>
#include <math.h>
#include <stdlib.h>

struct lamsa_instance {
    double k;     /* stiffness, N/m  */
    double mass;  /* kg              */
    double f_max; /* N, may be +inf  */
};

enum { P_K, P_MASS, P_F_MAX, P_REST_LENGTH, P_COUNT };

static const lamsa_param params[P_COUNT] = {
    {"k", "N/m", NAN, 0.0, INFINITY,
     LAMSA_PARAM_REQUIRED | LAMSA_PARAM_MIN_EXCLUSIVE,
     "Stiffness of the spring."},
    {"mass", "kg", 0.0, 0.0, INFINITY, 0u,
     "Spring mass (a third of it moves with the load)."},
    {"F_max", "N", INFINITY, 0.0, INFINITY,
     LAMSA_PARAM_MIN_EXCLUSIVE | LAMSA_PARAM_INF_OK,
     "Force at which the spring saturates (.inf: never)."},
    {"rest_length", "m", 0.01, 0.0, INFINITY, LAMSA_PARAM_MIN_EXCLUSIVE,
     "Stress-free length (informational; the model uses displacements)."},
};

static lamsa_instance *create(const lamsa_host *host, const double *values)
{
    lamsa_instance *self = malloc(sizeof *self);
    if (!self) {
        host->error(host->context, NULL, "out of memory");
        return NULL;
    }
    *self = (lamsa_instance){
        .k = values[P_K],
        .mass = values[P_MASS],
        .f_max = values[P_F_MAX],
    };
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
    /* -k y, limited to ±F_max (spec §6.2). */
    return linear_law_force(self->k, self->f_max, y);
}

static double spring_mass(const lamsa_instance *self)
{
    return self->mass;
}

/* |y| at which the force reaches F_max: F_max/k (spec §6.2); ∞ for
 * F_max = ∞. */
static double spring_range(const lamsa_instance *self)
{
    return linear_law_range(self->k, self->f_max);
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
    .name = "linear_spring",
    .version = "1.0.0",
    .summary = "Linear (Hookean) spring, saturating at F_max",
    .citation = "Cook et al. 2022, Integr. Org. Biol. 4:obac032, Table A1",
    LAMSA_PARAM_TABLE(params),
    .create = create,
    .destroy = destroy,
    .spring = &spring_api,
};

LAMSA_PLUGIN_SINGLE(descriptor)
