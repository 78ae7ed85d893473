/*
 * parabolic_latch — a latch whose surface is a parabola of coefficient c,
 * ending after a width w (model.md §6.3; Cook et al. 2022; Didcock et al. 2020).
 *
 * With u = x - runway (flat for u < 0, latch_common), the surface is
 * y_L(u) = c u² for 0 ≤ u ≤ w, slope 2 c u, curvature 2 c; at u = w it ends
 * (max_width = w + runway) with the finite slope 2 c w.  Unlike the rounded
 * latch's vertical edge, the edge point itself is on the surface.
 */
#include <lamsa/sdk/instance.h>
#include "latch_common.h"

#include <lamsa/plugin.h>
#include <math.h>

typedef struct parabola {
    double c; /* coefficient, 1/m      */
    double w; /* width of the curve, m */
} parabola;

struct lamsa_instance {
    latch_common common;
    parabola shape;
};

enum { P_COEFFICIENT = LATCH_COMMON_PARAM_COUNT, P_WIDTH, P_COUNT };

static const lamsa_param params[P_COUNT] = {
    LATCH_COMMON_PARAMS,
    {"coefficient", "1/m", NAN, 0.0, INFINITY, LAMSA_PARAM_REQUIRED | LAMSA_PARAM_MIN_EXCLUSIVE,
     "Coefficient c of the surface y_L = c u^2."},
    {"width", "m", NAN, 0.0, INFINITY, LAMSA_PARAM_REQUIRED | LAMSA_PARAM_MIN_EXCLUSIVE,
     "Length w of the curved part along x, after which the load slides off."},
};

/* Height, slope and curvature of the parabola at u (model.md §6.3):
 * y_L = c u², y_L' = 2 c u, y_L'' = 2 c, for 0 ≤ u ≤ w. */
static int parabola_shape(const void *shape, double u, lamsa_latch_geometry *g)
{
    const parabola *p = shape;
    if (!(u >= 0.0 && u <= p->w)) return 1; /* beyond the edge (or NaN) */
    g->height = p->c * u * u;
    g->slope = 2.0 * p->c * u;
    g->curvature = 2.0 * p->c;
    return 0;
}

/* Inverse of the parabola: c u² = h ⇔ u = sqrt(h/c), for 0 ≤ h ≤ c w²
 * (clamped to the edge u = w against rounding of c w²). */
static double parabola_u_at_height(const void *shape, double h)
{
    const parabola *p = shape;
    if (!(h >= 0.0 && h <= p->c * p->w * p->w)) return NAN;
    return fmin(sqrt(h / p->c), p->w);
}

static lamsa_instance *create(const lamsa_host *host, const double *values)
{
    lamsa_instance latch = {
        .shape = {.c = values[P_COEFFICIENT], .w = values[P_WIDTH]},
    };
    if (latch_common_read(host, values, latch.shape.w, &latch.common) != 0) return NULL;
    return lamsa_instance_copy(host, &latch, sizeof latch);
}

static int latch_geometry(const lamsa_instance *self, double x, lamsa_latch_geometry *g)
{
    return latch_common_geometry(&self->common, &self->shape, parabola_shape, x, g);
}

static void latch_properties(const lamsa_instance *self, lamsa_latch_properties *p)
{
    /* The load slides off the edge at u = w (model.md §6.3). */
    latch_common_properties(&self->common, p);
}

static double latch_position_at_rise(const lamsa_instance *self, double rise)
{
    return latch_common_position_at_rise(&self->common, &self->shape, parabola_shape,
                                         parabola_u_at_height, rise);
}

static const lamsa_latch_api latch_api = {
    .struct_size = sizeof(lamsa_latch_api),
    .geometry = latch_geometry,
    .properties = latch_properties,
    .position_at_rise = latch_position_at_rise,
};

static const lamsa_component descriptor = {
    LAMSA_COMPONENT_HEAD,
    .kind = LAMSA_KIND_LATCH,
    .name = "parabolic_latch",
    .version = "1.0.0",
    .summary = "Latch with a parabolic surface y_L = c u^2 of width w",
    .citation = "Cook et al. 2022, Integr. Org. Biol. 4:obac032; Didcock et al. "
                "2020",
    LAMSA_PARAM_TABLE(params),
    .create = create,
    .destroy = lamsa_instance_free,
    .latch = &latch_api,
};

LAMSA_PLUGIN_SINGLE(descriptor)
