/*
 * rounded_latch — a latch with a circular edge of radius R (model.md §6.3;
 * Cook et al. 2022, Fig. 1B and Table A1).
 *
 * With u = x - runway (flat for u < 0, latch_common), the surface is the
 * quarter circle y_L(u) = R(1 - sqrt(1 - u²/R²)) for 0 ≤ u < R; at u = R the
 * tangent is vertical and the surface ends (max_width = R + runway).
 */
#include <lamsa/sdk/instance.h>
#include "latch_common.h"

#include <lamsa/plugin.h>
#include <math.h>

struct lamsa_instance {
    latch_common common;
    double radius; /* R, m */
};

enum { P_RADIUS = LATCH_COMMON_PARAM_COUNT, P_COUNT };

static const lamsa_param params[P_COUNT] = {
    LATCH_COMMON_PARAMS,
    {"radius", "m", NAN, 0.0, INFINITY, LAMSA_PARAM_REQUIRED | LAMSA_PARAM_MIN_EXCLUSIVE,
     "Radius R of the latch's rounded edge."},
};

/* Height, slope and curvature of the circle at u (model.md §6.3), written with
 * R² - u² = (R - u)(R + u) and y_L = u²/(R + sqrt(R² - u²)) — the same
 * functions, without cancellation near u = 0 or u = R. */
static int circle_shape(const void *shape, double u, lamsa_latch_geometry *g)
{
    double r = *(const double *)shape;
    if (!(u >= 0.0 && u < r)) return 1; /* beyond the edge (or NaN) */
    double d2 = (r - u) * (r + u);      /* R² - u² */
    double d = sqrt(d2);
    g->height = u * u / (r + d);     /* R(1 - sqrt(1 - u²/R²)) */
    g->slope = u / d;                /* u / sqrt(R² - u²)      */
    g->curvature = r * r / (d2 * d); /* R² / (R² - u²)^(3/2)   */
    return 0;
}

/* Inverse of the circle: y_L(u) = h ⇔ sqrt(R² - u²) = R - h
 * ⇔ u = sqrt(h (2R - h)), for 0 ≤ h ≤ R. */
static double circle_u_at_height(const void *shape, double h)
{
    double r = *(const double *)shape;
    if (!(h >= 0.0 && h <= r)) return NAN;
    return sqrt(h * (2.0 * r - h));
}

static lamsa_instance *create(const lamsa_host *host, const double *values)
{
    lamsa_instance latch = {.radius = values[P_RADIUS]};
    if (latch_common_read(host, values, latch.radius, &latch.common) != 0) return NULL;
    return lamsa_instance_copy(host, &latch, sizeof latch);
}

static int latch_geometry(const lamsa_instance *self, double x, lamsa_latch_geometry *g)
{
    return latch_common_geometry(&self->common, &self->radius, circle_shape, x, g);
}

static void latch_properties(const lamsa_instance *self, lamsa_latch_properties *p)
{
    /* The load slides off the edge at u = R (model.md §6.3). */
    latch_common_properties(&self->common, p);
}

static double latch_position_at_rise(const lamsa_instance *self, double rise)
{
    return latch_common_position_at_rise(&self->common, &self->radius, circle_shape,
                                         circle_u_at_height, rise);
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
    .name = "rounded_latch",
    .version = "1.0.0",
    .summary = "Latch with a circular edge of radius R",
    .citation = "Cook et al. 2022, Integr. Org. Biol. 4:obac032, Table A1",
    LAMSA_PARAM_TABLE(params),
    .create = create,
    .destroy = lamsa_instance_free,
    .latch = &latch_api,
};

LAMSA_PLUGIN_SINGLE(descriptor)
