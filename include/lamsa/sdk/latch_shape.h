/* SPDX-License-Identifier: MIT */
/*
 * <lamsa/sdk/latch_shape.h> — latch surfaces (model.md §6.3): a curve
 * after a flat runway (u = x - runway, y_L = 0 for u < 0; a negative
 * runway starts the contact partway along the curve), and the rounded
 * latch's circle of radius R, y_L(u) = R(1 - sqrt(1 - u²/R²)), whose
 * tangent is vertical at its edge u = R.
 *
 * Part of the plugin SDK (see <lamsa/sdk/instance.h>): header-only, not
 * part of the binary ABI.  The built-in latches use it.
 */
#ifndef LAMSA_SDK_LATCH_SHAPE_H
#define LAMSA_SDK_LATCH_SHAPE_H

#include <lamsa/plugin.h>
#include <math.h>

/* The curved part at surface coordinate u ≥ 0: fill *g, return 0, or
 * non-zero if u is beyond the surface. */
typedef int (*lamsa_shape_fn)(const void *shape, double u, lamsa_latch_geometry *g);
/* Its inverse: the u ≥ 0 at which its height is `height`, or NaN. */
typedef double (*lamsa_shape_inverse_fn)(const void *shape, double height);

/* Geometry at latch coordinate x: flat (y_L = 0) for u = x - runway < 0,
 * else the shape at u.  Non-finite x, or u beyond the surface: *g is NaN
 * and the return non-zero. */
static inline int lamsa_runway_geometry(double runway, const void *shape, lamsa_shape_fn shape_at,
                                        double x, lamsa_latch_geometry *g)
{
    double u = x - runway;
    if (isfinite(x) && u < 0.0) { /* the flat runway: y_L = 0 */
        g->height = g->slope = g->curvature = 0.0;
        return 0;
    }
    if (isfinite(x) && shape_at(shape, u, g) == 0) return 0;
    g->height = g->slope = g->curvature = NAN;
    return 1;
}

/* lamsa_latch_api.position_at_rise: the x ≥ 0 at which
 * y_L(x) - y_L(0) = rise.  Rise 0 on a runway gives the runway's end,
 * where the surface starts to rise.  NaN for a negative or non-finite
 * rise, or one above the surface's edge. */
static inline double lamsa_runway_position_at_rise(double runway, const void *shape,
                                                   lamsa_shape_fn shape_at,
                                                   lamsa_shape_inverse_fn u_at_height, double rise)
{
    /* x = 0 sits at u0 = -runway on the curve, or on the runway (u0 = 0). */
    double u0 = fmax(0.0, -runway);
    lamsa_latch_geometry g0;
    if (!(rise >= 0.0) || !isfinite(rise) || shape_at(shape, u0, &g0) != 0) return NAN;
    /* Solve y_L(u) = y_L(u0) + rise on the curve, then x = u + runway. */
    return u_at_height(shape, g0.height + rise) + runway;
}

/* The circle of radius *(const double *)shape at u (a lamsa_shape_fn),
 * written with R² - u² = (R - u)(R + u) and y_L = u²/(R + sqrt(R² - u²)):
 * the same functions without cancellation near u = 0 or u = R. */
static inline int lamsa_circle_shape(const void *shape, double u, lamsa_latch_geometry *g)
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

/* Its inverse (a lamsa_shape_inverse_fn): y_L(u) = h ⇔ sqrt(R² - u²) =
 * R - h ⇔ u = sqrt(h (2R - h)), for 0 ≤ h ≤ R. */
static inline double lamsa_circle_u_at_height(const void *shape, double h)
{
    double r = *(const double *)shape;
    if (!(h >= 0.0 && h <= r)) return NAN;
    return sqrt(h * (2.0 * r - h));
}

#endif /* LAMSA_SDK_LATCH_SHAPE_H */
