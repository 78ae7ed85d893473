/* hostile_latch.c — a test latch whose friction law breaks the rules of
 * docs/plugin-abi.md ("Friction laws"): the host must answer with a status
 * naming it, never with garbage.  Surface: the rounded latch's circle
 * (<lamsa/sdk/latch_shape.h>), radius 0.2 mm, no runway.  `mode` picks the
 * defect: 0 NaN, 1 a negative friction force, 2 a non-monotone law
 * φ = 0.1 F_N (8 - F_N/1 N) (its slope negative above 4 N), 3 a law that
 * reports itself undefined. */
#include <math.h>
#include <stdlib.h>

#include "lamsa/plugin.h"
#include "lamsa/sdk/instance.h"
#include "lamsa/sdk/latch_shape.h"

struct lamsa_instance {
    double radius;
    int mode;
};

static const lamsa_param params[] = {
    {"mode", "", 0.0, 0.0, 3.0, 0u, "Which defect the law has (0-3)."},
};

static lamsa_instance *create(const lamsa_host *host, const double *values)
{
    lamsa_instance latch = {2.0e-4, (int)values[0]};
    return lamsa_instance_copy(host, &latch, sizeof latch);
}

static int geometry(const lamsa_instance *self, double x, lamsa_latch_geometry *g)
{
    return lamsa_runway_geometry(0.0, &self->radius, lamsa_circle_shape, x, g);
}

static void properties(const lamsa_instance *self, lamsa_latch_properties *p)
{
    p->mass = 0.003;
    p->max_width = self->radius;
}

static int friction(const lamsa_instance *self, uint32_t which, double F, lamsa_friction *f)
{
    (void)which;
    f->force = 0.1 * F;
    f->slope = 0.1;
    switch (self->mode) {
    case 0: f->force = NAN; return 0;
    case 1: f->force = -0.1 * F; return 0;
    case 2:
        f->force = 0.1 * F * (8.0 - F);
        f->slope = 0.1 * (8.0 - 2.0 * F);
        return 0;
    default: return 1;
    }
}

static const lamsa_latch_api latch_api = {
    .struct_size = sizeof(lamsa_latch_api),
    .geometry = geometry,
    .properties = properties,
    .friction = friction,
};

static const lamsa_component descriptor = {
    LAMSA_COMPONENT_HEAD,
    .kind = LAMSA_KIND_LATCH,
    .name = "hostile_latch",
    .version = "1.0.0",
    .summary = "test: a latch with a broken friction law",
    .citation = "lamsa test suite",
    LAMSA_PARAM_TABLE(params),
    .create = create,
    .destroy = lamsa_instance_free,
    .latch = &latch_api,
};

LAMSA_PLUGIN_SINGLE(descriptor)
