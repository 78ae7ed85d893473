/* example_spring.c — a complete lamsa plugin: a linear spring F = -k y,
 * saturating at ±F_max (docs/plugin-abi.md).  Build it with
 *   cc -std=c17 -O2 -fPIC -shared -fvisibility=hidden \
 *      -I<prefix>/include example_spring.c -o example_spring.so -lm   */
#include <lamsa/plugin.h>

#include <math.h>
#include <stdlib.h>

struct lamsa_instance {
    double k, mass, f_max; /* N/m, kg, N */
};

enum { P_K, P_MASS, P_F_MAX, P_COUNT }; /* index = position in params[] */

static const lamsa_param params[P_COUNT] = {
    {"k", "N/m", NAN, 0.0, INFINITY, LAMSA_PARAM_REQUIRED | LAMSA_PARAM_MIN_EXCLUSIVE,
     "Stiffness."},
    {"mass", "kg", 0.0, 0.0, INFINITY, 0u, "Spring mass (a third of it moves with the load)."},
    {"F_max", "N", INFINITY, 0.0, INFINITY, LAMSA_PARAM_MIN_EXCLUSIVE | LAMSA_PARAM_INF_OK,
     "Force at which the spring saturates (.inf: never)."},
};

static lamsa_instance *create(const lamsa_host *host, const double *values)
{
    lamsa_instance *self = malloc(sizeof *self);
    if (!self) {
        host->error(host->context, NULL, "out of memory");
        return NULL;
    }
    *self = (lamsa_instance){values[P_K], values[P_MASS], values[P_F_MAX]};
    return self;
}

static void destroy(lamsa_instance *self) { free(self); }

/* Positive when it pushes the load towards y = 0 (the loaded y is < 0). */
static double force(const lamsa_instance *self, double t, double y, double ydot,
                    const double *state)
{
    (void)t, (void)ydot, (void)state; /* elastic: no rate or time effects */
    if (!isfinite(y)) return NAN;     /* outside the domain */
    return fmax(-self->f_max, fmin(-self->k * y, self->f_max));
}

static double mass(const lamsa_instance *self) { return self->mass; }

static double range(const lamsa_instance *self) /* |y| where F = F_max */
{
    return self->f_max / self->k;
}

static const lamsa_spring_api spring = {
    .struct_size = sizeof(lamsa_spring_api),
    .force = force,
    .mass = mass,
    .range = range,
};

static const lamsa_component descriptor = {
    .abi_major = LAMSA_ABI_MAJOR,
    .abi_minor = LAMSA_ABI_MINOR,
    .struct_size = sizeof(lamsa_component),
    .kind = LAMSA_KIND_SPRING,
    .name = "example_linear_spring",
    .version = "1.0.0",
    .summary = "Linear spring saturating at F_max (ABI example)",
    .citation = "Cook et al. 2022, Table A1",
    .params = params,
    .param_count = P_COUNT,
    .param_size = sizeof(lamsa_param),
    .create = create,
    .destroy = destroy,
    .spring = &spring,
};

LAMSA_EXPORT const lamsa_component *LAMSA_PLUGIN_ENTRY(uint32_t index)
{
    return index == 0 ? &descriptor : NULL;
}
