/* unlatching.c — phase 2, latch and load in contact (spec §3). */
#include "solver/unlatching.h"

#include <math.h>
#include <string.h>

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
}

static const double *spring_states(const lsa_unlatching *c, const double *u)
{
    return c->ns ? u + LSA_U_CONTACT_STATES : NULL;
}

static const double *motor_states(const lsa_unlatching *c, const double *u)
{
    return c->nm ? u + LSA_U_CONTACT_STATES + c->ns : NULL;
}

/* Eq. (2) with s = +1: the latch slides outwards (ẋ ≥ 0) throughout the
 * phase, which ends when it comes to rest. */
static void latch_acceleration(const lsa_unlatching *c, double xdot, lsa_contact *q)
{
    const double mu = c->sys->latch.mu, m_L = c->sys->latch.mass, m = q->mass;
    const double slope = q->g.slope, curv = q->g.curvature, F = q->drive_force;
    const double F_um = q->motor_force;
    double numerator = F_um + slope * F + mu * (F_um * slope - F) -
                       xdot * xdot * m * (slope * curv - mu * curv);
    q->denominator = m_L + m * slope * slope + mu * (m_L * slope - m * slope);
    q->xddot = numerator / q->denominator;
}

static int note_nan(lsa_unlatching *c, const char *who, double v)
{
    if (isfinite(v)) return 0;
    if (!c->nan_source) c->nan_source = who;
    return 1;
}

int lsa_contact_eval(lsa_unlatching *c, double t, const double *u, lsa_contact *q)
{
    const lsa_system *sys = c->sys;
    const double x = u[LSA_U_X], xdot = u[LSA_U_XDOT];
    q->denominator = NAN;
    if (lsa_latch_geometry(sys, x, &q->g) != 0) return 1;
    /* eq. (3): the load rides on the latch surface */
    q->y = c->y0 + q->g.height - c->height0;
    q->ydot = q->g.slope * xdot;
    q->spring_force = lsa_spring_force(sys, t, q->y, q->ydot, spring_states(c, u));
    q->motor_force = lsa_motor_force(lsa_unlatching_motor(sys), t, x, xdot, motor_states(c, u));
    if (note_nan(c, "spring", q->spring_force) || note_nan(c, "unlatching_motor", q->motor_force))
        return 1;
    q->drive_force = q->spring_force + lsa_load_geometric_force(sys, q->y, q->ydot);
    q->mass = lsa_load_mass(sys, q->y) + c->spring_mass / 3.0; /* spec §1 m_eff */
    latch_acceleration(c, xdot, q);
    q->yddot = q->g.curvature * xdot * xdot + q->g.slope * q->xddot; /* eq. (3) */
    q->normal_y = q->drive_force - q->mass * q->yddot;               /* eq. (4) */
    if (!(q->denominator > 0) || !isfinite(q->xddot)) return 1;
    return 0;
}

/* du/dt from the contact quantities q at (t, u). */
static void contact_rates(const lsa_unlatching *c, double t, const double *u,
                          const lsa_contact *q, double *dudt)
{
    dudt[LSA_U_X] = u[LSA_U_XDOT];
    dudt[LSA_U_XDOT] = q->xddot;
    dudt[LSA_U_WORK] = q->motor_force * u[LSA_U_XDOT]; /* W_um = ∫ F_um dx, spec §7 */
    const lsa_part *spring = &c->sys->part[LSA_ROLE_SPRING];
    if (c->ns)
        spring->desc->state_derivative(spring->self, t, q->y, q->ydot, spring_states(c, u),
                                       dudt + LSA_U_CONTACT_STATES);
    const lsa_part *um = lsa_unlatching_motor(c->sys);
    if (c->nm)
        um->desc->state_derivative(um->self, t, u[LSA_U_X], u[LSA_U_XDOT], motor_states(c, u),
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

/* Phase ends (spec §3): contact lost, the load at the latch's edge, the
 * spring slack while in contact, the latch at rest.  Outside the domain
 * (past an end) the load counts as released. */
static void contact_events(const lsa_unlatching *c, const double *u, const lsa_contact *q,
                           int outside, double *g)
{
    g[LSA_EV_CONTACT_LOST] = outside ? -1.0 : q->normal_y;
    g[LSA_EV_EDGE] = isfinite(c->sys->latch.max_width) ? u[LSA_U_X] - c->sys->latch.max_width
                                                       : -1.0;
    g[LSA_EV_SPRING_SLACK] = outside ? 1.0 : q->spring_force;
    g[LSA_EV_LATCH_REST] = u[LSA_U_XDOT];
}

/* Contact forces (spec §7, eqs. B.6–B.7) from N_y = F_N (cos θ + μ sin θ). */
static void contact_forces(const lsa_unlatching *c, const lsa_contact *q, lsa_sample *row)
{
    const double mu = c->sys->latch.mu;
    double cos_t = 1.0 / sqrt(1.0 + q->g.slope * q->g.slope), sin_t = q->g.slope * cos_t;
    double F_N = q->normal_y / (cos_t + mu * sin_t);
    row->latch_normal = F_N * sin_t;
    row->latch_friction = -mu * F_N * cos_t;
    row->load_normal = -F_N * cos_t;
    row->load_friction = -mu * F_N * sin_t;
}

static int contact_observe(void *ctx, double t, const double *u, lsa_observation *o,
                           double *dudt)
{
    lsa_unlatching *c = ctx;
    lsa_contact q;
    int outside = lsa_contact_eval(c, t, u, &q) != 0;
    contact_events(c, u, &q, outside, o->event);
    if (outside) return 1;
    if (dudt) contact_rates(c, t, u, &q, dudt);
    lsa_sample *row = &o->row;
    *row = (lsa_sample){.t = t, .y = q.y, .ydot = q.ydot, .yddot = q.yddot,
                        .x = u[LSA_U_X], .xdot = u[LSA_U_XDOT],
                        .spring_force = q.spring_force, .motor_force = q.motor_force,
                        .phase = 2};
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

void lsa_unlatching_phase(lsa_unlatching *c, lsa_phase *ph, double t0, const double *u0)
{
    memset(ph, 0, sizeof *ph);
    ph->dim = LSA_U_CONTACT_STATES + c->ns + c->nm;
    ph->rhs = contact_rhs;
    ph->nterminal = LSA_EV_UNLATCH_COUNT;
    ph->directions[LSA_EV_CONTACT_LOST] = -1;
    ph->directions[LSA_EV_EDGE] = +1;
    ph->directions[LSA_EV_SPRING_SLACK] = -1;
    ph->directions[LSA_EV_LATCH_REST] = -1;
    ph->observe = contact_observe;
    ph->track_f_um = 1;
    ph->ctx = c;
    ph->t0 = t0;
    ph->u0 = u0;
}
