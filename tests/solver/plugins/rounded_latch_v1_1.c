/* rounded_latch_v1_1.c — a test plugin built the way a latch compiled
 * against ABI 1.1 is: it declares abi_minor 1 and hands over a latch table
 * of the 1.1 layout (without 1.2's `friction`), reproduced here as it was.
 * The host must load it as a Coulomb latch with its mu (docs/plugin-abi.md,
 * versioning).  Physics: the rounded latch (model.md §6.3) without runway,
 * from the SDK's circle. */
#include <math.h>
#include <stddef.h>

#include "lamsa/plugin.h"
#include "lamsa/sdk/instance.h"
#include "lamsa/sdk/latch_shape.h"

/* lamsa_latch_api as ABI 1.1 defined it. */
typedef struct latch_api_v1_1 {
    uint32_t struct_size;
    int (*geometry)(const lamsa_instance *self, double x, lamsa_latch_geometry *g);
    void (*properties)(const lamsa_instance *self, lamsa_latch_properties *p);
    double (*position_at_rise)(const lamsa_instance *self, double rise);
} latch_api_v1_1;

_Static_assert(offsetof(lamsa_latch_api, friction) == sizeof(latch_api_v1_1),
               "1.2 appended exactly one field to the 1.1 latch table");

struct lamsa_instance {
    double radius, mass, mu;
};

static const lamsa_param params[] = {
    {"radius", "m", NAN, 0.0, INFINITY, LAMSA_PARAM_REQUIRED | LAMSA_PARAM_MIN_EXCLUSIVE,
     "Radius R."},
    {"mass", "kg", NAN, 0.0, INFINITY, LAMSA_PARAM_REQUIRED | LAMSA_PARAM_MIN_EXCLUSIVE,
     "Latch mass."},
    {"mu", "", 0.0, 0.0, INFINITY, 0u, "Kinetic friction coefficient."},
};

static lamsa_instance *create(const lamsa_host *host, const double *values)
{
    lamsa_instance latch = {values[0], values[1], values[2]};
    return lamsa_instance_copy(host, &latch, sizeof latch);
}

static int geometry(const lamsa_instance *self, double x, lamsa_latch_geometry *g)
{
    return lamsa_runway_geometry(0.0, &self->radius, lamsa_circle_shape, x, g);
}

static void properties(const lamsa_instance *self, lamsa_latch_properties *p)
{
    p->mass = self->mass;
    p->mu = self->mu;
    p->max_width = self->radius; /* the vertical edge */
}

static double position_at_rise(const lamsa_instance *self, double rise)
{
    return lamsa_runway_position_at_rise(0.0, &self->radius, lamsa_circle_shape,
                                         lamsa_circle_u_at_height, rise);
}

static const latch_api_v1_1 latch_api = {sizeof(latch_api_v1_1), geometry, properties,
                                         position_at_rise};

static const lamsa_component descriptor = {
    .abi_major = 1,
    .abi_minor = 1,
    .struct_size = sizeof(lamsa_component), /* unchanged by 1.2 */
    .kind = LAMSA_KIND_LATCH,
    .name = "rounded_latch_v1_1",
    .version = "1.0.0",
    .summary = "test: a rounded latch built against ABI 1.1",
    .citation = "lamsa test suite",
    LAMSA_PARAM_TABLE(params),
    .create = create,
    .destroy = lamsa_instance_free,
    .latch = (const lamsa_latch_api *)(const void *)&latch_api,
};

LAMSA_PLUGIN_SINGLE(descriptor)
