/*
 * latch_common.h — what every built-in latch shares (model.md §6.3): the common
 * parameters (mass, mu, v0, min/max latching distance, runway), filling
 * lamsa_latch_properties, and the runway (u = x - runway, flat for u < 0).
 *
 * A latch plugin puts LATCH_COMMON_PARAMS first in its parameter table and
 * its own parameters after, at values[LATCH_COMMON_PARAM_COUNT + i].
 * These functions are compiled into each latch module with hidden
 * visibility: they are not part of the plugin ABI.
 */
#ifndef LAMSA_LATCH_COMMON_H
#define LAMSA_LATCH_COMMON_H

#include <lamsa/plugin.h>
#include <math.h>

#define LATCH_COMMON_PARAM_COUNT 6u

/* The common rows of a latch's parameter table, in the order read by
 * latch_common_read (model.md §6.3). */
#define LATCH_COMMON_PARAMS                                                                          \
    {"mass",           "kg", NAN, 0.0, INFINITY, LAMSA_PARAM_REQUIRED | LAMSA_PARAM_MIN_EXCLUSIVE,   \
     "Latch mass m_L."},                                                                             \
        {"mu", "", 0.0, 0.0, INFINITY, 0u, "Kinetic friction coefficient between latch and load."},  \
        {"v0", "m/s", 0.0, 0.0, INFINITY, 0u, "Initial latch velocity at the start of unlatching."}, \
        {"min_latching_dist",                                                                        \
         "m",                                                                                        \
         0.0,                                                                                        \
         0.0,                                                                                        \
         INFINITY,                                                                                   \
         0u,                                                                                         \
         "Smallest loaded displacement |y0| the latch can hold."},                                   \
        {"max_latching_dist",                                                                        \
         "m",                                                                                        \
         INFINITY,                                                                                   \
         0.0,                                                                                        \
         INFINITY,                                                                                   \
         LAMSA_PARAM_INF_OK | LAMSA_PARAM_MIN_EXCLUSIVE,                                             \
         "Largest |y0|: the latch catches the spring there if loading goes on."},                    \
    {                                                                                                \
        "runway", "m", 0.0, -INFINITY, INFINITY, 0u,                                                 \
            "Flat stretch before the curve; negative starts contact on the curve."                   \
    }

typedef struct latch_common {
    double mass;              /* m_L, kg                       */
    double mu;                /* kinetic friction coefficient  */
    double v0;                /* initial latch velocity, m/s   */
    double min_latching_dist; /* m                             */
    double max_latching_dist; /* m, may be +inf                */
    double runway;            /* m, may be negative            */
    double curve_length;      /* extent of the curved part along u, m */
} latch_common;

/* Shape of the curved part at surface coordinate u ≥ 0: fill *g, return 0,
 * or non-zero if u is beyond the surface. */
typedef int (*latch_shape_fn)(const void *shape, double u, lamsa_latch_geometry *g);

/* Copy the common values (values[0 .. LATCH_COMMON_PARAM_COUNT-1]) and
 * `curve_length`, the extent of the curved part along u, and check them
 * against each other (the runway must satisfy -runway < curve_length).
 * Returns 0, or -1 after host->error. */
int latch_common_read(const lamsa_host *host, const double *values, double curve_length,
                      latch_common *out);

/* Fill what fits of *p (p->struct_size set by the host); the load slides
 * off the edge at the end of the curve, max_width = curve_length + runway
 * (model.md §6.3). */
void latch_common_properties(const latch_common *c, lamsa_latch_properties *p);

/* Geometry at latch coordinate x: flat (y_L = 0) for u = x - runway < 0,
 * else the shape at u (model.md §6.3).  Non-finite x, or a shape that reports
 * u beyond the surface: *g is NaN and the return non-zero. */
int latch_common_geometry(const latch_common *c, const void *shape, latch_shape_fn shape_at,
                          double x, lamsa_latch_geometry *g);

/* Inverse of the curved part: the u ≥ 0 at which its height is `height`,
 * or NaN if no point of the surface has that height. */
typedef double (*latch_inverse_fn)(const void *shape, double height);

/* The x ≥ 0 at which y_L(x) - y_L(0) = rise (lamsa_latch_api's
 * position_at_rise), from the shape's height and inverse.  Rise 0 on a
 * runway gives the runway's end, where the surface starts to rise.  NaN for
 * a negative or non-finite rise, or one above the surface's edge. */
double latch_common_position_at_rise(const latch_common *c, const void *shape,
                                     latch_shape_fn shape_at, latch_inverse_fn u_at_height,
                                     double rise);

#endif /* LAMSA_LATCH_COMMON_H */
