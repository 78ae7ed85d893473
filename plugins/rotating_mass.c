/*
 * rotating_mass — an end mass M on a rigid lever turning through large
 * angles about a fixed pivot (model.md §6.4; Cook et al. 2022, Appendix C).
 * The geometry and the derivation are in docs/rotating-mass.md; in brief:
 *
 *   the spring acts along a fixed axis at the lever's attachment point, a
 *   distance L1 from the pivot; θ is the lever angle such that the
 *   attachment's coordinate along the spring axis is L1 sin θ, and
 *   theta0 is θ with the spring at rest (y = 0):
 *
 *     sin θ = sin θ0 + y/L1,                      θ ∈ (-π/2, π/2),
 *     T = ½ I θ̇² = ½ m_int ẏ²/cos²θ,              m_int = I/L1² (C, B.5),
 *
 * so in the host's coordinate y (Lagrange) m(y) ÿ + ½ m'(y) ẏ² = F with
 *
 *     m(y)  = m_int / cos²θ,
 *     F_geo = -½ m'(y) ẏ² = -m_int sin θ ẏ² / (L1 cos⁴θ),
 *
 * which is eq. (C.4) multiplied by 1/cos θ.  The end mass sits L2 from the
 * pivot: EMA = L1/L2, arc displacement L2 (θ - θ0), speed L2 θ̇ and
 * tangential acceleration L2 θ̈.  Outside the geometry (|sin θ| ≥ 1) every
 * function returns NaN.
 */
#include <lamsa/sdk/instance.h>
#include "lever.h"

#include <lamsa/plugin.h>
#include <math.h>

#define HALF_PI 1.5707963267948966 /* π/2 */

struct lamsa_instance {
    double m_int;      /* I/L1², kg                                  */
    double l1;         /* pivot to spring attachment, m              */
    double l2;         /* pivot to end mass, m                       */
    double theta0;     /* lever angle with the spring at rest, rad   */
    double sin0, cos0; /* sin θ0, cos θ0                             */
};

enum { P_MASS, P_LEVER_MASS, P_L1, P_L2, P_THETA0, P_COUNT };

static const lamsa_param params[P_COUNT] = {
    {"mass", "kg", NAN, 0.0, INFINITY, LAMSA_PARAM_REQUIRED | LAMSA_PARAM_MIN_EXCLUSIVE,
     "End mass M at distance L2 from the pivot."},
    {"lever_mass", "kg", 0.0, 0.0, INFINITY, 0u,
     "Mass m of the uniform lever reaching from the spring attachment to the "
     "end mass."},
    {"L1", "m", NAN, 0.0, INFINITY, LAMSA_PARAM_REQUIRED | LAMSA_PARAM_MIN_EXCLUSIVE,
     "Distance from the pivot to the spring attachment (in-lever)."},
    {"L2", "m", NAN, 0.0, INFINITY, LAMSA_PARAM_REQUIRED | LAMSA_PARAM_MIN_EXCLUSIVE,
     "Distance from the pivot to the end mass (out-lever)."},
    {"theta0", "rad", NAN, -HALF_PI, HALF_PI,
     LAMSA_PARAM_REQUIRED | LAMSA_PARAM_MIN_EXCLUSIVE | LAMSA_PARAM_MAX_EXCLUSIVE,
     "Lever angle with the spring at rest, measured so that the attachment "
     "sits at L1 sin(theta) along the spring axis."},
};

static lamsa_instance *create(const lamsa_host *host, const double *values)
{
    /* m_int = I/L1² with EMA = L1/L2 (paper Appendix C; model.md §6.4). */
    double m_int =
        lever_reduced_mass(values[P_MASS], values[P_LEVER_MASS], values[P_L2] / values[P_L1]);
    if (!(isfinite(m_int) && m_int > 0.0)) {
        host->error(host->context, "mass",
                    "the lever's effective mass I/L1^2 = %g kg is not a "
                    "positive finite number",
                    m_int);
        return NULL;
    }
    lamsa_instance lever = {
        .m_int = m_int,
        .l1 = values[P_L1],
        .l2 = values[P_L2],
        .theta0 = values[P_THETA0],
        .sin0 = sin(values[P_THETA0]),
        .cos0 = cos(values[P_THETA0]),
    };
    return lamsa_instance_copy(host, &lever, sizeof lever);
}

/* The lever at spring coordinate y: sin θ = sin θ0 + y/L1 and
 * cos θ = sqrt((1 - sin θ)(1 + sin θ)) > 0 (docs/rotating-mass.md §1).
 * Returns 0, or -1 outside the geometry (|sin θ| ≥ 1, non-finite y). */
typedef struct lever_angle {
    double s, c; /* sin θ, cos θ */
} lever_angle;

static int angle_at(const lamsa_instance *self, double y, lever_angle *a)
{
    a->s = self->sin0 + y / self->l1;
    if (!(fabs(a->s) < 1.0)) return -1;
    a->c = sqrt((1.0 - a->s) * (1.0 + a->s));
    return a->c > 0.0 ? 0 : -1;
}

/* m(y) = m_int / cos²θ (docs/rotating-mass.md §3; eq. C.4 times 1/cos θ). */
static double effective_mass(const lamsa_instance *self, double y)
{
    lever_angle a;
    if (angle_at(self, y, &a) != 0) return NAN;
    return self->m_int / (a.c * a.c);
}

static double load_ema(const lamsa_instance *self)
{
    return self->l1 / self->l2; /* EMA = L1/L2 (Appendix C) */
}

/* F_geo = -½ m'(y) ẏ² = -m_int sin θ ẏ² / (L1 cos⁴θ): the centripetal term
 * of eq. (C.4), divided by cos θ (docs/rotating-mass.md §3). */
static double geometric_force(const lamsa_instance *self, double y, double ydot)
{
    lever_angle a;
    if (!isfinite(ydot) || angle_at(self, y, &a) != 0) return NAN;
    double c2 = a.c * a.c;
    return -self->m_int * a.s * ydot * ydot / (self->l1 * c2 * c2);
}

/* θ - θ0 = atan2(sin(θ - θ0), cos(θ - θ0)), with
 * sin(θ - θ0) = δ (cos θ0 + sin θ0 (sin θ + sin θ0)/(cos θ0 + cos θ)),
 * δ = y/L1, free of the cancellation in asin(sin θ) - θ0 at small y
 * (docs/rotating-mass.md §4). */
static double angle_from_rest(const lamsa_instance *self, double y, lever_angle a)
{
    double delta = y / self->l1;
    double sin_d = delta * (self->cos0 + self->sin0 * (a.s + self->sin0) / (self->cos0 + a.c));
    double cos_d = a.c * self->cos0 + a.s * self->sin0;
    return atan2(sin_d, cos_d);
}

/* At the end mass (docs/rotating-mass.md §4): arc L2 (θ - θ0), speed
 * L2 θ̇ with θ̇ = ẏ/(L1 cos θ), tangential acceleration L2 θ̈ with
 * θ̈ = ÿ/(L1 cos θ) + sin θ ẏ²/(L1² cos³θ) (eq. C.2).  The centripetal part
 * L2 θ̇², normal to the path, is not included. */
static void end_kinematics(const lamsa_instance *self, double y, double ydot, double yddot,
                           lamsa_end_kinematics *out)
{
    lever_angle a;
    if (!isfinite(ydot) || !isfinite(yddot) || angle_at(self, y, &a) != 0) {
        *out = (lamsa_end_kinematics){NAN, NAN, NAN};
        return;
    }
    double l1c = self->l1 * a.c;
    double theta_dot = ydot / l1c;
    double theta_ddot = yddot / l1c + a.s * ydot * ydot / (l1c * l1c * a.c);
    *out = (lamsa_end_kinematics){
        .displacement = self->l2 * angle_from_rest(self, y, a),
        .velocity = self->l2 * theta_dot,
        .acceleration = self->l2 * theta_ddot,
    };
}

/* T = ½ I θ̇² = ½ m_int ẏ²/cos²θ (Appendix C; docs/rotating-mass.md §2). */
static double kinetic_energy(const lamsa_instance *self, double y, double ydot)
{
    lever_angle a;
    if (!isfinite(ydot) || angle_at(self, y, &a) != 0) return NAN;
    return 0.5 * self->m_int * ydot * ydot / (a.c * a.c);
}

/* The loading search may go as far as the lever turning to -90 degrees:
 * sin θ0 + y/L1 = -1, |y| = L1 (1 + sin θ0) (docs/rotating-mass.md §1;
 * ABI 1.1's load range). */
static double lever_range(const lamsa_instance *self) { return self->l1 * (1.0 + self->sin0); }

static const lamsa_load_api load_api = {
    .struct_size = sizeof(lamsa_load_api),
    .effective_mass = effective_mass,
    .ema = load_ema,
    .geometric_force = geometric_force,
    .end_kinematics = end_kinematics,
    .kinetic_energy = kinetic_energy,
    .range = lever_range,
};

static const lamsa_component descriptor = {
    LAMSA_COMPONENT_HEAD,
    .kind = LAMSA_KIND_LOAD,
    .name = "rotating_mass",
    .version = "1.0.0",
    .summary = "End mass on a lever turning through large angles",
    .citation = "Cook et al. 2022, Integr. Org. Biol. 4:obac032, Appendix C",
    LAMSA_PARAM_TABLE(params),
    .create = create,
    .destroy = lamsa_instance_free,
    .load = &load_api,
};

LAMSA_PLUGIN_SINGLE(descriptor)
