/* SPDX-License-Identifier: MIT */
/*
 * soft_friction_latch — a rounded latch whose friction grows less than
 * linearly with load: compressible pads such as the finger pads of a
 * finger snap (Acharya, Challita, Ilton & Bhamla 2021, J. R. Soc.
 * Interface 18:20210672; lamsa's docs/model.md §9.1).
 *
 *     φ(F_N) = μ F_N (F_N / N0)^n,   -1 < n ≤ 0,
 *
 * with μ = μ_s at rest and μ = μ_k while sliding.  Its surface is lamsa's
 * rounded_latch (<lamsa/sdk/latch_shape.h>): a quarter circle of radius R
 * after a runway.  It declares the law through the plugin ABI 1.2
 * (lamsa_latch_api.friction); the host solves the contact with it.  With
 * n = 0 and μ_s = μ_k = μ it is rounded_latch with mu = μ.
 */
#include <lamsa/plugin.h>
#include <lamsa/sdk/friction.h>
#include <lamsa/sdk/instance.h>
#include <lamsa/sdk/latch_shape.h>
#include <math.h>

struct lamsa_instance {
    double radius;            /* R, m                          */
    double mass;              /* m_L, kg                       */
    double mu_s, mu_k;        /* static and kinetic μ          */
    double n;                 /* exponent of the load          */
    double N0;                /* reference normal force, N     */
    double v0;                /* initial latch velocity, m/s   */
    double min_latching_dist; /* m                             */
    double max_latching_dist; /* m, may be +inf                */
    double runway;            /* m, may be negative            */
};

enum {
    P_RADIUS,
    P_MASS,
    P_MU_S,
    P_MU_K,
    P_N,
    P_N0,
    P_V0,
    P_MIN_DIST,
    P_MAX_DIST,
    P_RUNWAY,
    P_COUNT
};

static const lamsa_param params[P_COUNT] = {
    {"radius", "m", NAN, 0.0, INFINITY, LAMSA_PARAM_REQUIRED | LAMSA_PARAM_MIN_EXCLUSIVE,
     "Radius R of the latch's rounded edge."},
    {"mass", "kg", NAN, 0.0, INFINITY, LAMSA_PARAM_REQUIRED | LAMSA_PARAM_MIN_EXCLUSIVE,
     "Latch mass m_L."},
    {"mu_s", "", 0.0, 0.0, INFINITY, 0u,
     "Static friction coefficient mu_s of the law mu F_N (F_N/N0)^n."},
    {"mu_k", "", NAN, 0.0, INFINITY, LAMSA_PARAM_DERIVED,
     "Kinetic friction coefficient mu_k <= mu_s (default: mu_s)."},
    {"n", "", -0.35, -1.0, 0.0, LAMSA_PARAM_MIN_EXCLUSIVE,
     "Exponent n of the load in the friction law, -1 < n <= 0 (0: Coulomb)."},
    {"N0", "N", 1.0, 0.0, INFINITY, LAMSA_PARAM_MIN_EXCLUSIVE,
     "Reference normal force N0 of the friction law."},
    {"v0", "m/s", 0.0, 0.0, INFINITY, 0u, "Initial latch velocity at the start of unlatching."},
    {"min_latching_dist", "m", 0.0, 0.0, INFINITY, 0u,
     "Smallest loaded displacement |y0| the latch can hold."},
    {"max_latching_dist", "m", INFINITY, 0.0, INFINITY,
     LAMSA_PARAM_INF_OK | LAMSA_PARAM_MIN_EXCLUSIVE,
     "Largest |y0|: the latch catches the spring there if loading goes on."},
    {"runway", "m", 0.0, -INFINITY, INFINITY, 0u,
     "Flat stretch before the curve; negative starts contact on the curve."},
};

/* Cross-parameter checks: 0, or -1 after host->error. */
static int check(const lamsa_host *host, const lamsa_instance *latch)
{
    if (latch->mu_k > latch->mu_s) {
        host->error(host->context, "mu_k",
                    "mu_k (%g) exceeds mu_s (%g): kinetic friction "
                    "cannot exceed static friction",
                    latch->mu_k, latch->mu_s);
        return -1;
    }
    if (latch->min_latching_dist > latch->max_latching_dist) {
        host->error(host->context, "min_latching_dist",
                    "min_latching_dist (%g m) exceeds max_latching_dist (%g m)",
                    latch->min_latching_dist, latch->max_latching_dist);
        return -1;
    }
    if (!(-latch->runway < latch->radius)) { /* contact must start before the edge */
        host->error(host->context, "runway",
                    "runway %g m starts contact beyond the latch's edge (radius %g m)",
                    latch->runway, latch->radius);
        return -1;
    }
    return 0;
}

static lamsa_instance *create(const lamsa_host *host, const double *values)
{
    lamsa_instance latch = {.radius = values[P_RADIUS],
                            .mass = values[P_MASS],
                            .mu_s = values[P_MU_S],
                            .mu_k = isnan(values[P_MU_K]) ? values[P_MU_S] : values[P_MU_K],
                            .n = values[P_N],
                            .N0 = values[P_N0],
                            .v0 = values[P_V0],
                            .min_latching_dist = values[P_MIN_DIST],
                            .max_latching_dist = values[P_MAX_DIST],
                            .runway = values[P_RUNWAY]};
    if (check(host, &latch) != 0) return NULL;
    return lamsa_instance_copy(host, &latch, sizeof latch);
}

static int latch_geometry(const lamsa_instance *self, double x, lamsa_latch_geometry *g)
{
    return lamsa_runway_geometry(self->runway, &self->radius, lamsa_circle_shape, x, g);
}

/* Whether field f of *p lies within the struct_size the host declared. */
#define FITS(p, f) LAMSA_STRUCT_HAS_FIELD(lamsa_latch_properties, p, f)

static void latch_properties(const lamsa_instance *self, lamsa_latch_properties *p)
{
    if (FITS(p, mass)) p->mass = self->mass;
    if (FITS(p, mu)) p->mu = 0.0; /* the friction law replaces mu */
    if (FITS(p, v0)) p->v0 = self->v0;
    if (FITS(p, min_latching_dist)) p->min_latching_dist = self->min_latching_dist;
    if (FITS(p, max_latching_dist)) p->max_latching_dist = self->max_latching_dist;
    if (FITS(p, max_width))
        p->max_width = self->radius + self->runway; /* the vertical edge u = R */
}

static double latch_position_at_rise(const lamsa_instance *self, double rise)
{
    return lamsa_runway_position_at_rise(self->runway, &self->radius, lamsa_circle_shape,
                                         lamsa_circle_u_at_height, rise);
}

/* φ_s or φ_k: the power law with μ_s or μ_k (model.md §9.1). */
static int latch_friction(const lamsa_instance *self, uint32_t which, double normal_force,
                          lamsa_friction *f)
{
    double mu = which == LAMSA_FRICTION_STATIC ? self->mu_s : self->mu_k;
    return lamsa_power_law_friction(mu, self->n, self->N0, normal_force, f);
}

static const lamsa_latch_api latch_api = {
    .struct_size = sizeof(lamsa_latch_api),
    .geometry = latch_geometry,
    .properties = latch_properties,
    .position_at_rise = latch_position_at_rise,
    .friction = latch_friction,
};

static const lamsa_component descriptor = {
    LAMSA_COMPONENT_HEAD,
    .kind = LAMSA_KIND_LATCH,
    .name = "soft_friction_latch",
    .version = "1.0.0",
    .summary = "Rounded latch with power-law friction mu F_N (F_N/N0)^n of compressible pads",
    .citation = "Acharya, Challita, Ilton & Bhamla 2021, J. R. Soc. Interface 18:20210672",
    LAMSA_PARAM_TABLE(params),
    .create = create,
    .destroy = lamsa_instance_free,
    .latch = &latch_api,
};

LAMSA_PLUGIN_SINGLE(descriptor)
