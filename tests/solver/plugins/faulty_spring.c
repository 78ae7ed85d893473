/* faulty_spring.c — a test plugin: a linear spring (F = -k y) that, while
 * the system moves (t finite), returns NaN once the load has risen above
 * fail_above, the way a broken third-party plugin might, and whose
 * prepare returns prepare_status, which may be no status at all.  The host
 * must turn this into a solver_failed status naming the spring, never a
 * crash, NaN metrics or an unknown status.  A prepare_status of -1 (error)
 * reports why through host->error if explain is set, naming k. */
#include <math.h>
#include <stdlib.h>

#include "lamsa/plugin.h"

struct lamsa_instance {
    double k;
};

static const lamsa_param params[] = {
    {"k", "N/m", 2000.0, 0.0, INFINITY, LAMSA_PARAM_MIN_EXCLUSIVE, "stiffness"},
    {"fail_above", "m", -0.001, -INFINITY, 0.0, 0, "NaN for y above this"},
    {"reported_mass", "kg", 0.0, -INFINITY, INFINITY, 0, "what mass() reports"},
    {"prepare_status", "", 0.0, -INFINITY, INFINITY, 0, "what prepare() returns"},
    {"explain", "", 1.0, 0.0, 1.0, LAMSA_PARAM_BOOLEAN, "whether a failing prepare says why"},
};

typedef struct faulty {
    struct lamsa_instance base;
    double fail_above;
    double reported_mass;
    double prepare_status;
    int explain;
    const lamsa_host *host;
} faulty;

static lamsa_instance *create(const lamsa_host *host, const double *values)
{
    faulty *f = malloc(sizeof *f);
    if (!f) return NULL;
    f->base.k = values[0];
    f->fail_above = values[1];
    f->reported_mass = values[2];
    f->prepare_status = values[3];
    f->explain = values[4] != 0;
    f->host = host;
    return &f->base;
}

static void destroy(lamsa_instance *self) { free(self); }

static double force(const lamsa_instance *self, double t, double y, double ydot,
                    const double *state)
{
    (void)ydot, (void)state;
    const faulty *f = (const faulty *)(const void *)self;
    return isfinite(t) && y > f->fail_above ? NAN : -self->k * y;
}

static double mass(const lamsa_instance *self)
{
    return ((const faulty *)(const void *)self)->reported_mass; /* may be nonsense */
}
static double range(const lamsa_instance *self)
{
    (void)self;
    return INFINITY;
}

static lamsa_status prepare(lamsa_instance *self, const lamsa_loaded_state *loaded)
{
    (void)loaded;
    const faulty *f = (const faulty *)(const void *)self;
    lamsa_status s = (lamsa_status)f->prepare_status;
    if (s == LAMSA_STATUS_ERROR && f->explain)
        f->host->error(f->host->context, "prepare_status", "prepare fails as asked (k = %g N/m)",
                       self->k);
    return s;
}

static const lamsa_spring_api spring = {sizeof(lamsa_spring_api), force, mass, range};

static const lamsa_component descriptor = {
    .abi_major = LAMSA_ABI_MAJOR,
    .abi_minor = LAMSA_ABI_MINOR,
    .struct_size = sizeof(lamsa_component),
    .kind = LAMSA_KIND_SPRING,
    .name = "faulty_spring",
    .version = "1.0.0",
    .summary = "test: NaN mid-stroke",
    .citation = "lamsa test suite",
    .params = params,
    .param_count = 5,
    .param_size = sizeof(lamsa_param),
    .create = create,
    .destroy = destroy,
    .prepare = prepare,
    .spring = &spring,
};

LAMSA_EXPORT const lamsa_component *LAMSA_PLUGIN_ENTRY(uint32_t index)
{
    return index == 0 ? &descriptor : NULL;
}
