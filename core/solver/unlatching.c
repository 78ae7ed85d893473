/* unlatching.c — phase 2, latch and load in contact (model.md §3). */
#include "solver/unlatching.h"

#include <float.h>
#include <math.h>
#include <string.h>

/* The surface at its edge: at max_width, or just inside it where a
 * vertical edge is outside the surface (the last x, stepping back by
 * doubling multiples of the rounding error, at which the latch still
 * reports a surface: one ulp of x may round back onto the edge in the
 * latch's own coordinate, x - runway).  Returns 0 if found (finite). */
static int edge_surface(const lsa_system *sys, lamsa_latch_geometry *g)
{
    double w = sys->latch.max_width;
    if (!isfinite(w)) return -1;
    if (lsa_latch_geometry(sys, w, g) == 0) return isfinite(g->height) ? 0 : -1;
    double back = fabs(w) * DBL_EPSILON;
    for (int k = 0; k < 40 && back > 0; k++, back *= 2.0)
        if (lsa_latch_geometry(sys, w - back, g) == 0) return isfinite(g->height) ? 0 : -1;
    return -1;
}

/* Positions and velocities share atol; the works W_um and W_friction, in
 * J, get atol times the loaded spring force, so that their absolute
 * tolerance scales with the model's energies (model.md §9.5), not with
 * metres. */
static void set_tolerances(lsa_unlatching *c)
{
    for (int i = 0; i < LSA_MAX_DIM; i++) c->atol_factor[i] = 1.0;
    double F = fabs(c->force_scale);
    if (isfinite(F) && F > 0) {
        c->atol_factor[LSA_U_WORK] = F;
        if (c->friction_work) c->atol_factor[c->friction_work] = F;
    }
}

void lsa_unlatching_init(lsa_unlatching *c, const lsa_system *sys, double y0)
{
    memset(c, 0, sizeof *c);
    c->sys = sys;
    c->y0 = y0;
    lamsa_latch_geometry g = {0, 0, 0};
    lsa_latch_geometry(sys, 0.0, &g);
    c->height0 = g.height;
    c->spring_mass = sys->spring_mass;
    c->ns = sys->part[LSA_ROLE_SPRING].nstates;
    c->nm = lsa_unlatching_motor(sys)->nstates;
    const lamsa_latch_api *api = sys->part[LSA_ROLE_LATCH].desc->latch;
    c->can_switch = api->struct_size > offsetof(lamsa_latch_api, position_at_rise) &&
                    api->position_at_rise != NULL;
    c->edge_known = edge_surface(sys, &c->edge) == 0;
    c->rise_edge = c->edge_known ? c->edge.height - c->height0 : INFINITY;
    c->has_law = sys->friction_law != NULL;
    c->friction_work = c->has_law || sys->latch.mu > 0 ? LSA_U_CONTACT_STATES + c->ns + c->nm : 0;
    c->force_scale = lsa_spring_force(sys, INFINITY, y0, 0.0, NULL);
    c->jam_t = NAN;
    c->observed_steep = -1;
    set_tolerances(c);
}

static const double *spring_states(const lsa_unlatching *c, const double *u)
{
    return c->ns ? u + LSA_U_CONTACT_STATES : NULL;
}

static const double *motor_states(const lsa_unlatching *c, const double *u)
{
    return c->nm ? u + LSA_U_CONTACT_STATES + c->ns : NULL;
}

static int note_nan(lsa_unlatching *c, const char *who, double v)
{
    if (isfinite(v)) return 0;
    if (!c->nan_source) c->nan_source = who;
    return 1;
}

/* Spring, motor and load terms once the kinematics (x, ẋ, y, ẏ) are set. */
static int contact_forces_at(lsa_unlatching *c, double t, const double *u, lsa_contact *q)
{
    const lsa_system *sys = c->sys;
    q->spring_force = lsa_spring_force(sys, t, q->y, q->ydot, spring_states(c, u));
    q->motor_force =
        lsa_motor_force(lsa_unlatching_motor(sys), t, q->x, q->xdot, motor_states(c, u));
    if (note_nan(c, "spring", q->spring_force) || note_nan(c, "unlatching_motor", q->motor_force))
        return 1;
    q->drive_force = q->spring_force + lsa_load_geometric_force(sys, q->y, q->ydot);
    q->mass = lsa_load_mass(sys, q->y) + c->spring_mass / 3.0; /* model.md §1 m_eff */
    return note_nan(c, "load", q->drive_force) || note_nan(c, "load", q->mass);
}

/* The surface at x; past the edge its quadratic continuation from the
 * edge, reached only by trial stages and root bracketing of the edge event
 * (so a step can cross x = max_width and the event be located). */
static int shallow_surface(const lsa_unlatching *c, double x, lamsa_latch_geometry *g)
{
    double past = x - c->sys->latch.max_width;
    if (!(past >= 0) || !c->edge_known) return lsa_latch_geometry(c->sys, x, g);
    if (!isfinite(c->edge.slope) || !isfinite(c->edge.curvature)) return 1;
    *g = (lamsa_latch_geometry){c->edge.height +
                                    past * (c->edge.slope + 0.5 * past * c->edge.curvature),
                                c->edge.slope + past * c->edge.curvature, c->edge.curvature};
    return 0;
}

/* Shallow form.  Eq. (2) with s = +1 (the latch slides outwards, ẋ ≥ 0,
 * throughout the phase, which ends when it comes to rest). */
/* Shallow form, kinematics: the load's y, ẏ from the latch's x, ẋ (eq. 3). */
static int shallow_kinematics(const lsa_unlatching *c, const double *u, lsa_contact *q,
                              lamsa_latch_geometry *g)
{
    q->x = u[LSA_U_Q];
    q->xdot = u[LSA_U_QDOT];
    if (shallow_surface(c, q->x, g) != 0) return 1;
    q->y = c->y0 + g->height - c->height0; /* eq. (3) */
    q->ydot = g->slope * q->xdot;
    q->slope = g->slope;
    q->cos_theta = 1.0 / sqrt(1.0 + g->slope * g->slope);
    q->sin_theta = g->slope * q->cos_theta;
    return 0;
}

/* F_N, φ_k and the contact-loss margin from h = 0 (model.md §9.2); a jam
 * is remembered with its time. */
static int law_contact(lsa_unlatching *c, double t, const lsa_law_problem *p, lsa_contact *q)
{
    lsa_law_contact root;
    int rc = lsa_law_contact_solve(c->sys, p, &root, &c->law_error);
    q->normal_force = root.normal;
    q->friction = root.friction;
    q->margin = root.margin;
    q->jam = root.jam;
    if (root.jam && !(t >= c->jam_t)) c->jam_t = t;
    return rc;
}

/* Shallow form under a friction law (model.md §9.2), h scaled by m_L:
 *   A = m_L + m y_L'²,  B = y_L' (m_L - m),
 *   R = (m_L (F - m y_L'' ẋ²) - m y_L' F_um) / cos θ;
 * then ẍ from the latch's equation, m_L ẍ = F_um + F_N sin θ - φ_k cos θ,
 * and ÿ from eq. (3). */
static int shallow_law_eval(lsa_unlatching *c, double t, const lamsa_latch_geometry *g,
                            lsa_contact *q)
{
    const double m_L = c->sys->latch.mass, m = q->mass, s1 = g->slope, k = g->curvature;
    const double F = q->drive_force, F_um = q->motor_force;
    lsa_law_problem p = {m_L + m * s1 * s1, s1 * (m_L - m),
                         (m_L * (F - m * k * q->xdot * q->xdot) - m * s1 * F_um) / q->cos_theta,
                         c->force_scale};
    if (law_contact(c, t, &p, q) != 0) return 1;
    q->xddot = (F_um + q->normal_force * q->sin_theta - q->friction * q->cos_theta) / m_L;
    q->yddot = k * q->xdot * q->xdot + s1 * q->xddot; /* eq. (3) */
    q->normal_y = F - m * q->yddot;                   /* eq. (4) */
    return isfinite(q->xddot) ? 0 : 1;
}

static int shallow_eval(lsa_unlatching *c, double t, const double *u, lsa_contact *q)
{
    lamsa_latch_geometry g;
    if (shallow_kinematics(c, u, q, &g) != 0 || contact_forces_at(c, t, u, q) != 0) return 1;
    if (c->has_law) return shallow_law_eval(c, t, &g, q);
    const double mu = c->sys->latch.mu, m_L = c->sys->latch.mass, m = q->mass;
    const double s1 = g.slope, k = g.curvature, F = q->drive_force, F_um = q->motor_force;
    double numerator = F_um + s1 * F + mu * (F_um * s1 - F) -
                       q->xdot * q->xdot * m * (s1 * k - mu * k); /* eq. (2) */
    q->denominator = m_L + m * s1 * s1 + mu * (m_L * s1 - m * s1);
    q->xddot = numerator / q->denominator;
    q->yddot = k * q->xdot * q->xdot + s1 * q->xddot; /* eq. (3) */
    q->normal_y = F - m * q->yddot;                   /* eq. (4) */
    return q->denominator > 0 && isfinite(q->xddot) ? 0 : 1;
}

/* Surface at rise h in p = 1/y_L' and κ = y_L''/y_L'^3.  At and past the
 * edge (reached by the edge event, trial stages and root bracketing) p and
 * κ keep their values at the edge, so ẋ = p ẏ stays continuous there (for
 * a vertical edge p is ~0 and κ ~ 1/R, its limits). */
static int steep_surface(const lsa_unlatching *c, double rise, double *x, double *p, double *kappa)
{
    const lsa_part *latch = &c->sys->part[LSA_ROLE_LATCH];
    lamsa_latch_geometry g;
    /* y = y0 + y_L(x) - y_L(0) rounds, so a start on a steep surface can
     * be a few ulps of y0 + y_L(0) below rise 0, where position_at_rise is
     * NaN. */
    if (rise < 0 && rise >= -4 * DBL_EPSILON * (fabs(c->y0) + fabs(c->height0))) rise = 0.0;
    double past = rise - c->rise_edge;
    if (past >= 0) {
        g = c->edge;
        *x = c->sys->latch.max_width;
    } else {
        *x = latch->desc->latch->position_at_rise(latch->self, rise);
        if (!isfinite(*x) || lsa_latch_geometry(c->sys, *x, &g) != 0) return 1;
    }
    if (!(g.slope > 0)) return 1;
    *p = 1.0 / g.slope;
    *kappa = g.curvature * *p * *p * *p;
    if (past > 0) *x += past * *p;
    return isfinite(*kappa) ? 0 : 1;
}

/* Steep form.  Eq. (2) with ẋ = p ẏ, ẍ = p ÿ - κ ẏ² (from eq. 3) and
 * multiplied through by p², s = +1:
 *   ÿ = [F_um p + F + μ F_um - μ F p + κ ẏ² m_L (p + μ)] / D,
 *   D = m + m_L p² + μ p (m_L - m),
 * finite at a vertical tangent (p → 0). */
/* Steep form, kinematics: the latch's x, ẋ = p ẏ from the load's y, ẏ. */
static int steep_kinematics(const lsa_unlatching *c, const double *u, lsa_contact *q, double *p,
                            double *kappa)
{
    q->y = u[LSA_U_Q];
    q->ydot = u[LSA_U_QDOT];
    if (steep_surface(c, q->y - c->y0, &q->x, p, kappa) != 0) return 1;
    q->xdot = *p * q->ydot;
    q->slope = *p > 0 ? 1.0 / *p : INFINITY;
    q->cos_theta = *p / sqrt(1.0 + *p * *p);
    q->sin_theta = 1.0 / sqrt(1.0 + *p * *p);
    return 0;
}

/* Steep form under a friction law (model.md §9.2): the two equations of
 * motion with ẋ = p ẏ, ẍ = p ÿ - κ ẏ², solved for F_N and scaled by
 * m/sin θ:
 *   A = m + m_L p²,  B = p (m_L - m),
 *   R = (m_L p F - m m_L κ ẏ² - m F_um) / sin θ;
 * then ÿ from the load's equation, m ÿ = F - F_N cos θ - φ_k sin θ. */
static int steep_law_eval(lsa_unlatching *c, double t, double p, double kappa, lsa_contact *q)
{
    const double m_L = c->sys->latch.mass, m = q->mass;
    const double F = q->drive_force, F_um = q->motor_force;
    lsa_law_problem h = {m + m_L * p * p, p * (m_L - m),
                         (m_L * p * F - m * m_L * kappa * q->ydot * q->ydot - m * F_um) /
                             q->sin_theta,
                         c->force_scale};
    if (law_contact(c, t, &h, q) != 0) return 1;
    q->yddot = (F - q->normal_force * q->cos_theta - q->friction * q->sin_theta) / m;
    q->xddot = p * q->yddot - kappa * q->ydot * q->ydot;
    q->normal_y = F - m * q->yddot; /* eq. (4) */
    return isfinite(q->yddot) ? 0 : 1;
}

static int steep_eval(lsa_unlatching *c, double t, const double *u, lsa_contact *q)
{
    double p, kappa;
    if (steep_kinematics(c, u, q, &p, &kappa) != 0 || contact_forces_at(c, t, u, q) != 0) return 1;
    if (c->has_law) return steep_law_eval(c, t, p, kappa, q);
    const double mu = c->sys->latch.mu, m_L = c->sys->latch.mass, m = q->mass;
    const double F = q->drive_force, F_um = q->motor_force;
    double D = m + m_L * p * p + mu * p * (m_L - m);
    q->denominator = D * q->slope * q->slope; /* eq. (2)'s, where finite */
    q->yddot =
        (F_um * p + F + mu * F_um - mu * F * p + kappa * q->ydot * q->ydot * m_L * (p + mu)) / D;
    q->xddot = p * q->yddot - kappa * q->ydot * q->ydot;
    q->normal_y = F - m * q->yddot; /* eq. (4) */
    return D > 0 && isfinite(q->yddot) ? 0 : 1;
}

int lsa_contact_eval(lsa_unlatching *c, double t, const double *u, lsa_contact *q)
{
    q->denominator = NAN;
    q->jam = 0;
    return c->steep ? steep_eval(c, t, u, q) : shallow_eval(c, t, u, q);
}

int lsa_contact_released(const lsa_unlatching *c, const lsa_contact *q)
{
    return c->has_law ? q->margin <= 0 : q->normal_y <= 0;
}

/* Balance within this fraction of the loaded spring force is no push
 * (model.md §9.3): never the sign of a rounding residual. */
#define REST_BALANCE 1e-12

double lsa_contact_rest_push(lsa_unlatching *c, double t, const double *u)
{
    lsa_contact q;
    if (!c->has_law) return lsa_contact_eval(c, t, u, &q) == 0 ? q.xddot : NAN;
    lamsa_latch_geometry g;
    if (shallow_kinematics(c, u, &q, &g) != 0 || contact_forces_at(c, t, u, &q) != 0) return NAN;
    const double F = q.drive_force, F_um = q.motor_force; /* model.md §9.3, at rest */
    double normal = F * q.cos_theta - F_um * q.sin_theta;
    double needed = F_um * q.cos_theta + F * q.sin_theta;
    return lsa_law_static_excess(c->sys, normal, needed, &c->law_error) -
           REST_BALANCE * fabs(c->force_scale);
}

int lsa_latch_is_steep(const lsa_unlatching *c, double x)
{
    lamsa_latch_geometry g;
    return c->can_switch && lsa_latch_geometry(c->sys, x, &g) == 0 && fabs(g.slope) > 1.0;
}

void lsa_contact_to_steep(lsa_unlatching *c, double t, double *u)
{
    lsa_contact q;
    c->steep = 0;
    shallow_eval(c, t, u, &q);
    u[LSA_U_Q] = q.y;
    u[LSA_U_QDOT] = q.ydot;
    c->steep = 1;
}

/* The normal force F_N and the kinetic friction at q: the law's root, or
 * Coulomb's, from N_y = F_N (cos θ + μ sin θ) (eq. 4). */
static void normal_and_friction(const lsa_unlatching *c, const lsa_contact *q, double *F_N,
                                double *friction)
{
    if (c->has_law) {
        *F_N = q->normal_force;
        *friction = q->friction;
        return;
    }
    const double mu = c->sys->latch.mu;
    *F_N = q->normal_y / (q->cos_theta + mu * q->sin_theta);
    *friction = mu * *F_N;
}

/* du/dt from the contact quantities q at (t, u). */
static void contact_rates(const lsa_unlatching *c, double t, const double *u, const lsa_contact *q,
                          double *dudt)
{
    dudt[LSA_U_Q] = u[LSA_U_QDOT];
    dudt[LSA_U_QDOT] = c->steep ? q->yddot : q->xddot;
    dudt[LSA_U_WORK] = q->motor_force * q->xdot; /* W_um = ∫ F_um dx, model.md §7 */
    if (c->friction_work) {
        double F_N, friction;
        normal_and_friction(c, q, &F_N, &friction);
        /* W_friction = ∫ φ_k ẋ / cos θ dt, the sliding speed ẋ √(1 + y_L'²)
         * = √(ẋ² + ẏ²) (model.md §9.5) */
        dudt[c->friction_work] = friction * hypot(q->xdot, q->ydot);
    }
    const lsa_part *spring = &c->sys->part[LSA_ROLE_SPRING];
    if (c->ns)
        spring->desc->state_derivative(spring->self, t, q->y, q->ydot, spring_states(c, u),
                                       dudt + LSA_U_CONTACT_STATES);
    const lsa_part *um = lsa_unlatching_motor(c->sys);
    if (c->nm)
        um->desc->state_derivative(um->self, t, q->x, q->xdot, motor_states(c, u),
                                   dudt + LSA_U_CONTACT_STATES + c->ns);
}

static int contact_rhs(double t, const double *u, double *dudt, void *ctx)
{
    lsa_unlatching *c = ctx;
    lsa_contact q;
    if (lsa_contact_eval(c, t, u, &q) != 0) return 1; /* trial stage past an end */
    contact_rates(c, t, u, &q, dudt);
    return 0;
}

/* A latch whose sliding speed falls below this fraction of its largest is
 * at rest (model.md §3): one creeping towards a balance of motor force and
 * friction never reaches 0. */
#define REST_FRACTION 1e-9

/* Sliding speed ẋ sqrt(1 + y_L'²) = sqrt(ẋ² + ẏ²) (eq. 3), signed as the
 * state's velocity: finite at a vertical edge, where ẋ → 0 while the load
 * slides off (model.md §3). */
static double sliding_speed(const double *u, const lsa_contact *q)
{
    return copysign(hypot(q->xdot, q->ydot), u[LSA_U_QDOT]);
}

/* The largest sliding speed, from the kinematics alone (no forces: this
 * runs at every accepted step), or the last observed state's where u is
 * that state (the step's last stage evaluated it). */
static void contact_accepted(void *ctx, double t, const double *u)
{
    (void)t;
    lsa_unlatching *c = ctx;
    if (c->observed_steep == c->steep && c->observed[0] == u[LSA_U_Q] &&
        c->observed[1] == u[LSA_U_QDOT]) {
        c->fastest = fmax(c->fastest, c->observed[2]);
        return;
    }
    lsa_contact q;
    lamsa_latch_geometry g;
    double p, kappa;
    int known = c->steep ? steep_kinematics(c, u, &q, &p, &kappa) == 0
                         : shallow_kinematics(c, u, &q, &g) == 0;
    if (known) c->fastest = fmax(c->fastest, sliding_speed(u, &q));
}

/* Phase ends (model.md §3): contact lost, the load at the latch's edge, the
 * spring slack while in contact, the latch at rest; and, in the shallow
 * form, the surface turning steep (a change of coordinates, not an end).
 * Outside the domain (past an end) the load counts as released. */
static void contact_events(const lsa_unlatching *c, const double *u, const lsa_contact *q,
                           int outside, double speed, double *g)
{
    double width = c->sys->latch.max_width;
    g[LSA_EV_CONTACT_LOST] = outside ? -1.0 : c->has_law ? q->margin : q->normal_y;
    if (c->steep)
        g[LSA_EV_EDGE] = c->edge_known ? (u[LSA_U_Q] - c->y0) - c->rise_edge : -1.0;
    else
        g[LSA_EV_EDGE] = isfinite(width) ? u[LSA_U_Q] - width : -1.0;
    g[LSA_EV_SPRING_SLACK] = outside ? 1.0 : q->spring_force;
    g[LSA_EV_LATCH_REST] = outside ? u[LSA_U_QDOT] /* ẋ, or ẏ = ẋ/p with p > 0 */
                                   : speed - REST_FRACTION * c->fastest;
    g[LSA_EV_STEEP] = c->steep || !c->can_switch || outside ? -1.0 : fabs(q->slope) - 1.0;
}

/* Contact forces (model.md §7, eqs. B.6–B.7; §9.5 under a law). */
static void contact_forces(const lsa_unlatching *c, const lsa_contact *q, lsa_sample *row)
{
    double F_N, friction;
    normal_and_friction(c, q, &F_N, &friction);
    row->latch_normal = F_N * q->sin_theta;
    row->latch_friction = -friction * q->cos_theta;
    row->load_normal = -F_N * q->cos_theta;
    row->load_friction = -friction * q->sin_theta;
}

static int contact_observe(void *ctx, double t, const double *u, lsa_observation *o, double *dudt)
{
    lsa_unlatching *c = ctx;
    lsa_contact q;
    int outside = lsa_contact_eval(c, t, u, &q) != 0;
    double speed = outside ? 0.0 : sliding_speed(u, &q);
    contact_events(c, u, &q, outside, speed, o->event);
    if (outside) return 1;
    c->observed_steep = c->steep;
    c->observed[0] = u[LSA_U_Q];
    c->observed[1] = u[LSA_U_QDOT];
    c->observed[2] = speed;
    if (dudt) contact_rates(c, t, u, &q, dudt);
    lsa_sample *row = &o->row;
    *row = (lsa_sample){.t = t,
                        .y = q.y,
                        .ydot = q.ydot,
                        .yddot = q.yddot,
                        .x = q.x,
                        .xdot = q.xdot,
                        .spring_force = q.spring_force,
                        .motor_force = q.motor_force,
                        .phase = LSA_PHASE_UNLATCHING};
    contact_forces(c, &q, row);
    lamsa_end_kinematics end;
    lsa_end_kinematics(c->sys, q.y, q.ydot, q.yddot, &end);
    o->track[LSA_TRACK_V] = fabs(end.velocity);
    o->track[LSA_TRACK_A] = fabs(end.acceleration);
    o->track[LSA_TRACK_KE] = lsa_load_kinetic_energy(c->sys, q.y, q.ydot);
    o->track[LSA_TRACK_P] = fabs(lsa_load_power(c->sys, q.y, q.ydot, q.yddot));
    o->track[LSA_TRACK_F_UM] = q.motor_force;
    return 0;
}

/* Contact lost (model.md §3): N_y = 0 there by definition, so the load's
 * acceleration is the free one, (F_sp + F_geo)/m (eq. 5), continuous with
 * phase 3, and the contact forces are 0.  Where the latch's curvature jumps
 * (a runway meeting the curve) N_y jumps from positive to negative at the
 * located event, and the curved side's y_L'' ẋ² is an acceleration the
 * load never has. */
static void contact_at_event(void *ctx, int k, double t, const double *u, lsa_observation *o)
{
    lsa_unlatching *c = ctx;
    lsa_contact q;
    if (k != LSA_EV_CONTACT_LOST || lsa_contact_eval(c, t, u, &q) != 0) return;
    lsa_sample *row = &o->row;
    row->yddot = q.drive_force / q.mass;
    row->latch_normal = row->latch_friction = row->load_normal = row->load_friction = 0.0;
    lamsa_end_kinematics end;
    lsa_end_kinematics(c->sys, row->y, row->ydot, row->yddot, &end);
    o->track[LSA_TRACK_A] = fabs(end.acceleration);
    o->track[LSA_TRACK_P] = fabs(lsa_load_power(c->sys, row->y, row->ydot, row->yddot));
}

void lsa_unlatching_phase(lsa_unlatching *c, lsa_phase *ph, double t0, const double *u0)
{
    memset(ph, 0, sizeof *ph);
    ph->dim = LSA_U_CONTACT_STATES + c->ns + c->nm + (c->friction_work ? 1 : 0);
    ph->rhs = contact_rhs;
    ph->nterminal = LSA_EV_UNLATCH_COUNT;
    ph->directions[LSA_EV_CONTACT_LOST] = -1;
    ph->directions[LSA_EV_EDGE] = +1;
    ph->directions[LSA_EV_SPRING_SLACK] = -1;
    ph->directions[LSA_EV_LATCH_REST] = -1;
    ph->directions[LSA_EV_STEEP] = +1;
    ph->observe = contact_observe;
    ph->at_event = contact_at_event;
    ph->accepted = contact_accepted;
    ph->atol_factor = c->atol_factor;
    ph->handover_event = LSA_EV_STEEP;
    ph->track_f_um = 1;
    ph->outside_is_past_end = 1;
    ph->ctx = c;
    ph->t0 = t0;
    ph->u0 = u0;
}
