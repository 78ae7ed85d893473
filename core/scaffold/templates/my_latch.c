/* SPDX-License-Identifier: MIT */
/*
 * my_latch — a lamsa latch plugin (kind latch), scaffolded by
 * `lamsa new-plugin`: a latch whose surface is a parabola of tip radius R,
 *
 *   y_L(x) = x²/(2R),  y_L'(x) = x/R,  y_L''(x) = 1/R,  0 ≤ x ≤ width,
 *
 * the height (m) of the surface the load rests on at the latch's
 * displacement x (m); the load slides off at x = width (lamsa's docs/model.md §2,
 * §6.3).  Replace the equations with your latch's; keep the comment naming
 * their source.
 */
#include <lamsa/plugin.h>
#include <lamsa/sdk/instance.h>
#include <math.h>
#include <stddef.h>
#include <string.h>

/* What create keeps of the parameter values (SI units). */
struct lamsa_instance {
    double mass;   /* latch mass, kg                        */
    double mu;     /* kinetic friction coefficient           */
    double radius; /* tip radius R of the parabola, m        */
    double width;  /* where the surface ends, m              */
};

/* The parameter table: one row per model-file key, in the order of the
 * values create receives.  The host checks every value against min/max
 * and the flags before create sees it (docs/plugin-abi.md). */
enum { P_MASS, P_MU, P_RADIUS, P_WIDTH, P_COUNT };

static const lamsa_param params[P_COUNT] = {
    {"mass", "kg", 0.003, 0.0, INFINITY, LAMSA_PARAM_MIN_EXCLUSIVE, "Latch mass."},
    {"mu", "", 0.0, 0.0, INFINITY, 0u, "Kinetic friction coefficient between latch and load."},
    {"radius", "m", 2.0e-4, 0.0, INFINITY, LAMSA_PARAM_MIN_EXCLUSIVE,
     "Radius of curvature R of the surface at its tip."},
    {"width", "m", 2.0e-4, 0.0, INFINITY, LAMSA_PARAM_MIN_EXCLUSIVE,
     "Length of the surface along x, after which the load slides off."},
};

static lamsa_instance *create(const lamsa_host *host, const double *values)
{
    lamsa_instance latch = {
        .mass = values[P_MASS],
        .mu = values[P_MU],
        .radius = values[P_RADIUS],
        .width = values[P_WIDTH],
    };
    return lamsa_instance_copy(host, &latch, sizeof latch);
}

/* y_L = x²/(2R), y_L' = x/R, y_L'' = 1/R on 0 ≤ x ≤ width: the parabola
 * osculating a circle of radius R at its tip. */
static int latch_geometry(const lamsa_instance *self, double x, lamsa_latch_geometry *g)
{
    if (!(x >= 0.0 && x <= self->width)) return 1; /* off the surface (or NaN) */
    g->height = x * x / (2.0 * self->radius);
    g->slope = x / self->radius;
    g->curvature = 1.0 / self->radius;
    return 0;
}

/* The host sets p->struct_size; a field exists only if it fits (ABI §13). */
static void latch_properties(const lamsa_instance *self, lamsa_latch_properties *p)
{
    lamsa_latch_properties all = {
        .struct_size = p->struct_size,
        .mass = self->mass,
        .mu = self->mu,
        .v0 = 0.0,                /* the latch starts at rest      */
        .min_latching_dist = 0.0, /* it holds any loaded spring    */
        .max_latching_dist = INFINITY,
        .max_width = self->width, /* the load slides off there     */
    };
    size_t size = p->struct_size < sizeof all ? p->struct_size : sizeof all;
    memcpy(p, &all, size);
}

static const lamsa_latch_api latch_api = {
    .struct_size = sizeof(lamsa_latch_api),
    .geometry = latch_geometry,
    .properties = latch_properties,
    .position_at_rise = NULL, /* optional: see docs/plugin-abi.md */
};

static const lamsa_component descriptor = {
    LAMSA_COMPONENT_HEAD,
    .kind = LAMSA_KIND_LATCH,
    .name = "my_latch",
    .version = "0.1.0",
    .summary = "Latch with a parabolic surface of tip radius R (scaffold)",
    .citation = "lamsa new-plugin scaffold; cite your source here",
    LAMSA_PARAM_TABLE(params),
    .create = create,
    .destroy = lamsa_instance_free,
    .latch = &latch_api,
};

/* The one exported symbol: lamsa_plugin_descriptor(0) is this component. */
LAMSA_PLUGIN_SINGLE(descriptor)
