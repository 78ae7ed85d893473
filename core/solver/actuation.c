/* actuation.c — free motion of the load under one force element: the
 * spring after unlatching (model.md §4, eq. 5) or the loading motor in direct
 * actuation (model.md §5, eq. 6). */
#include "solver/actuation.h"

#include <math.h>
#include <string.h>

void lsa_spring_actuation_init(lsa_free_motion *c, const lsa_system *sys, double latch_x,
                               double latch_xdot)
{
    memset(c, 0, sizeof *c);
    c->sys = sys;
    c->element = &sys->part[LSA_ROLE_SPRING];
    c->added_mass = sys->spring_mass / 3.0; /* model.md §1: m_eff = m_load + m_s/3 */
    c->latch_x = latch_x;
    c->latch_xdot = latch_xdot;
}

void lsa_direct_actuation_init(lsa_free_motion *c, const lsa_system *sys, double rtol, double atol)
{
    memset(c, 0, sizeof *c);
    c->sys = sys;
    c->element = lsa_loading_motor(sys);
    c->direct = 1; /* model.md §5: m_load, no spring; the motor moves the load by y = x_m */
    c->range = lsa_motor_range(c->element);
    c->rtol = rtol;
    c->atol = atol;
}

static const double *element_states(const lsa_free_motion *c, const double *u)
{
    return c->element->nstates ? u + LSA_U_FREE_STATES : NULL;
}

/* The force at (t, u).  In direct actuation the motor is evaluated at
 * min(y, range): past its range a motor's force drops to 0 (model.md §5), and
 * integrator stages that overshoot the range event would otherwise see
 * that jump and pollute the step that locates it; the continuation is
 * never part of a result (the phase ends at the range). */
double lsa_free_force(const lsa_free_motion *c, double t, const double *u)
{
    const lsa_part *e = c->element;
    if (c->direct)
        return e->desc->motor->force(e->self, t, fmin(u[LSA_U_Y], c->range), u[LSA_U_YDOT],
                                     element_states(c, u));
    return e->desc->spring->force(e->self, t, u[LSA_U_Y], u[LSA_U_YDOT], element_states(c, u));
}

/* ÿ of eq. (5) / eq. (6); NaN outside the domain. */
static double load_acceleration(lsa_free_motion *c, double t, const double *u, double *F)
{
    *F = lsa_free_force(c, t, u);
    if (!isfinite(*F)) {
        if (!c->nan_source) c->nan_source = c->direct ? "loading_motor" : "spring";
        return NAN;
    }
    double y = u[LSA_U_Y], ydot = u[LSA_U_YDOT];
    double mass = lsa_load_mass(c->sys, y) + c->added_mass;
    double F_geo = lsa_load_geometric_force(c->sys, y, ydot);
    if (!isfinite(mass) || !isfinite(F_geo)) {
        if (!c->nan_source) c->nan_source = "load";
        return NAN;
    }
    return (*F + F_geo) / mass;
}

/* du/dt at (t, u) given ÿ = a. */
static void free_rates(const lsa_free_motion *c, double t, const double *u, double a, double *dudt)
{
    dudt[LSA_U_Y] = u[LSA_U_YDOT];
    dudt[LSA_U_YDOT] = a;
    if (c->element->nstates)
        c->element->desc->state_derivative(c->element->self, t, u[LSA_U_Y], u[LSA_U_YDOT],
                                           element_states(c, u), dudt + LSA_U_FREE_STATES);
}

static int free_rhs(double t, const double *u, double *dudt, void *ctx)
{
    lsa_free_motion *c = ctx;
    double F, a = load_acceleration(c, t, u, &F);
    if (!isfinite(a)) return 1;
    free_rates(c, t, u, a, dudt);
    return 0;
}

/* How far below the current speed force_ended looks again, in units of
 * the integrator's tolerance on ẏ: far above the integration error, far
 * below any physical margin (and at most half the speed). */
#define SPEED_MARGIN_TOLERANCES 1e3
#define SPEED_MARGIN_MAX 0.5

/* model.md §5: a force that drops to 0 without changing sign — where the
 * motor leaves its range or force-length window, a slack element, or a
 * load faster than the motor can contract.  A force-velocity factor such
 * as 1 - ẏ/v_max that only tends to 0 as ẏ → v_max, and is 0 there once
 * rounding or the integration error puts ẏ at or just past v_max, is never
 * take-off: the motor still pulls at a speed lower by a few tolerances,
 * and then the force has not ended. */
static int force_ended(void *ctx, double t, const double *u)
{
    if (lsa_free_force(ctx, t, u) > 0) return 0;
    const lsa_free_motion *c = ctx;
    double slower[LSA_MAX_DIM], ydot = u[LSA_U_YDOT];
    double margin = SPEED_MARGIN_TOLERANCES * (c->rtol * fabs(ydot) + c->atol);
    memcpy(slower, u, (LSA_U_FREE_STATES + c->element->nstates) * sizeof *u);
    slower[LSA_U_YDOT] = ydot - copysign(fmin(margin, SPEED_MARGIN_MAX * fabs(ydot)), ydot);
    return !(lsa_free_force(ctx, t, slower) > 0);
}

static int free_observe(void *ctx, double t, const double *u, lsa_observation *o, double *dudt)
{
    lsa_free_motion *c = ctx;
    double F, a = load_acceleration(c, t, u, &F);
    /* take-off: the spring's force reaches 0; the motor reaches its range */
    if (c->direct)
        o->event[0] = c->range - u[LSA_U_Y];
    else
        o->event[0] = isfinite(F) ? F : 1.0;
    if (!isfinite(a)) return 1;
    if (dudt) free_rates(c, t, u, a, dudt);
    double y = u[LSA_U_Y], ydot = u[LSA_U_YDOT];
    o->row = (lsa_sample){.t = t,
                          .y = y,
                          .ydot = ydot,
                          .yddot = a,
                          .x = c->latch_x,
                          .xdot = c->latch_xdot,
                          .spring_force = c->direct ? 0.0 : F,
                          .motor_force = c->direct ? F : 0.0,
                          .phase = c->direct ? LSA_PHASE_DIRECT : LSA_PHASE_ACTUATION};
    lamsa_end_kinematics end;
    lsa_end_kinematics(c->sys, y, ydot, a, &end);
    o->track[LSA_TRACK_V] = fabs(end.velocity);
    o->track[LSA_TRACK_A] = fabs(end.acceleration);
    o->track[LSA_TRACK_KE] = lsa_load_kinetic_energy(c->sys, y, ydot);
    o->track[LSA_TRACK_P] = fabs(lsa_load_power(c->sys, y, ydot, a)); /* model.md §7 P */
    o->track[LSA_TRACK_F_UM] = INFINITY;                              /* no unlatching motor here */
    return 0;
}

void lsa_free_motion_phase(lsa_free_motion *c, lsa_phase *ph, double t0, const double *u0)
{
    memset(ph, 0, sizeof *ph);
    ph->dim = LSA_U_FREE_STATES + c->element->nstates;
    ph->rhs = free_rhs;
    /* Spring: take-off is a sign change of F_sp, located by root finding.
     * Motor: the end of its range, located by root finding; before it, its
     * force may drop to 0 without changing sign (a window edge, clipping),
     * which ended() finds (model.md §5). */
    ph->nterminal = c->direct && !isfinite(c->range) ? 0 : 1;
    ph->directions[0] = -1;
    ph->observe = free_observe;
    ph->ended = c->direct ? force_ended : NULL;
    ph->handover_event = -1;
    ph->ctx = c;
    ph->t0 = t0;
    ph->u0 = u0;
    ph->breakpoints = c->element->breakpoints;
    ph->nbreakpoints = c->element->nbreakpoints;
}
