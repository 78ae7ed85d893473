/* point_mass_v1_0.c — a test plugin built the way a plugin compiled against
 * ABI 1.0 is: it declares abi_minor 0 and hands over a load table of the
 * 1.0 layout (without 1.1's `range`), reproduced here as it was.  The host
 * must load it and run it (docs/plugin-abi.md, versioning: minor versions
 * only append; a field beyond a plugin's struct_size is taken as absent).
 * Physics: a point mass with EMA 1 (model.md §6.4). */
#include <math.h>
#include <stddef.h>
#include <stdlib.h>

#include "lamsa/plugin.h"

/* lamsa_load_api as ABI 1.0 defined it. */
typedef struct load_api_v1_0 {
    uint32_t struct_size;
    double (*effective_mass)(const lamsa_instance *self, double y);
    double (*ema)(const lamsa_instance *self);
    double (*geometric_force)(const lamsa_instance *self, double y, double ydot);
    void (*end_kinematics)(const lamsa_instance *self, double y, double ydot, double yddot,
                           lamsa_end_kinematics *out);
    double (*kinetic_energy)(const lamsa_instance *self, double y, double ydot);
} load_api_v1_0;

_Static_assert(offsetof(lamsa_load_api, range) == sizeof(load_api_v1_0),
               "1.1 appended exactly one field to the 1.0 load table");

struct lamsa_instance {
    double mass;
};

static const lamsa_param params[] = {
    {"mass", "kg", NAN, 0.0, INFINITY, LAMSA_PARAM_REQUIRED | LAMSA_PARAM_MIN_EXCLUSIVE,
     "End mass."},
};

static lamsa_instance *create(const lamsa_host *host, const double *values)
{
    (void)host;
    lamsa_instance *self = malloc(sizeof *self);
    if (self) self->mass = values[0];
    return self;
}

static void destroy(lamsa_instance *self) { free(self); }

static double effective_mass(const lamsa_instance *self, double y)
{
    (void)y;
    return self->mass; /* model.md §6.4 with EMA 1, no lever */
}

static double ema(const lamsa_instance *self)
{
    (void)self;
    return 1.0;
}

static const load_api_v1_0 load_api = {
    sizeof(load_api_v1_0), effective_mass, ema, NULL, NULL, NULL};

static const lamsa_component descriptor = {
    .abi_major = 1,
    .abi_minor = 0,
    .struct_size = sizeof(lamsa_component), /* unchanged by 1.1 */
    .kind = LAMSA_KIND_LOAD,
    .name = "point_mass_v1_0",
    .version = "1.0.0",
    .summary = "test: a point mass built against ABI 1.0",
    .citation = "lamsa test suite",
    LAMSA_PARAM_TABLE(params),
    .create = create,
    .destroy = destroy,
    .load = (const lamsa_load_api *)(const void *)&load_api,
};

LAMSA_PLUGIN_SINGLE(descriptor)
