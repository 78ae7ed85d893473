/*
 * latch_common.c — parameters, properties and runway shared by the built-in
 * latches (model.md §6.3).  See latch_common.h.
 */
#include "latch_common.h"

#include <lamsa/sdk/instance.h>

enum { P_MASS, P_MU, P_V0, P_MIN_DIST, P_MAX_DIST, P_RUNWAY };

int latch_common_read(const lamsa_host *host, const double *values, double curve_length,
                      latch_common *out)
{
    out->mass = values[P_MASS];
    out->mu = values[P_MU];
    out->v0 = values[P_V0];
    out->min_latching_dist = values[P_MIN_DIST];
    out->max_latching_dist = values[P_MAX_DIST];
    out->runway = values[P_RUNWAY];
    out->curve_length = curve_length;
    if (out->min_latching_dist > out->max_latching_dist) {
        host->error(host->context, "min_latching_dist",
                    "min_latching_dist (%g m) exceeds max_latching_dist (%g m)",
                    out->min_latching_dist, out->max_latching_dist);
        return -1;
    }
    /* A negative runway starts contact partway along the curve (§6.3): it
     * must start on the surface, before its edge. */
    if (!(-out->runway < curve_length)) {
        host->error(host->context, "runway",
                    "runway %g m starts contact beyond the latch's edge "
                    "(the curve is %g m long)",
                    out->runway, curve_length);
        return -1;
    }
    return 0;
}

/* Whether field f of *p lies within the struct_size the host declared. */
#define FITS(p, f) LAMSA_STRUCT_HAS_FIELD(lamsa_latch_properties, p, f)

void latch_common_properties(const latch_common *c, lamsa_latch_properties *p)
{
    if (FITS(p, mass)) p->mass = c->mass;
    if (FITS(p, mu)) p->mu = c->mu;
    if (FITS(p, v0)) p->v0 = c->v0;
    if (FITS(p, min_latching_dist)) p->min_latching_dist = c->min_latching_dist;
    if (FITS(p, max_latching_dist)) p->max_latching_dist = c->max_latching_dist;
    if (FITS(p, max_width))
        p->max_width = c->curve_length + c->runway; /* the edge, model.md §6.3 */
}

int latch_common_geometry(const latch_common *c, const void *shape, latch_shape_fn shape_at,
                          double x, lamsa_latch_geometry *g)
{
    double u = x - c->runway;     /* surface coordinate, model.md §6.3 */
    if (isfinite(x) && u < 0.0) { /* the flat runway: y_L = 0 */
        g->height = g->slope = g->curvature = 0.0;
        return 0;
    }
    if (isfinite(x) && shape_at(shape, u, g) == 0) return 0;
    g->height = g->slope = g->curvature = NAN;
    return 1;
}

double latch_common_position_at_rise(const latch_common *c, const void *shape,
                                     latch_shape_fn shape_at, latch_inverse_fn u_at_height,
                                     double rise)
{
    /* x = 0 sits at u0 = -runway on the curve, or on the runway (u0 = 0). */
    double u0 = fmax(0.0, -c->runway);
    lamsa_latch_geometry g0;
    if (!(rise >= 0.0) || !isfinite(rise) || shape_at(shape, u0, &g0) != 0) return NAN;
    /* Solve y_L(u) = y_L(u0) + rise on the curve, then x = u + runway. */
    return u_at_height(shape, g0.height + rise) + c->runway;
}
