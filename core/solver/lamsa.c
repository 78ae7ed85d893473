/* lamsa.c — one LaMSA simulation: loading (model.md §2), unlatching (§3) and
 * spring actuation (§4), with the metrics of §7. */
#include <math.h>
#include <string.h>

#include "solver/actuation.h"
#include "solver/budget.h"
#include "solver/loading.h"
#include "solver/motor_hold.h"
#include "solver/report.h"
#include "solver/roots.h"
#include "solver/unlatching.h"
#include "solver/workspace.h"

#define START_SCAN_POINTS 64  /* uniform scan for the latch's start time */
#define ACTUATION_HORIZON 1e4 /* phase 3 bound, in units of its time scale */

/* Phase spans of a first run, for the time-series rows of a second. */
typedef struct lsa_spans {
    double t_L, t_to;
} lsa_spans;

typedef struct lsa_run {
    const lsa_system *sys;
    const lsa_solver_settings *settings;
    lsa_integrator *it;
    lsa_result *result;
    const lsa_series *series; /* NULL on a first run            */
    lsa_spans *spans;         /* filled (first) or read (second) */
    lsa_loaded loaded;
    lamsa_loaded_state context;
    lsa_unlatching contact;
    lsa_tracker tracker;
    lsa_budget budget;
    double u[LSA_MAX_DIM];
} lsa_run;

/* ---- after loading: the context components receive (model.md §6.1) ---- */

/* What a component's prepare may return besides an error (plugin.h): the
 * other statuses are the host's to decide. */
static int prepare_may_decide(lamsa_status s)
{
    return s == LAMSA_STATUS_OK || s == LAMSA_STATUS_LATCH_STUCK;
}

/* F_deact for a motor that holds the latch (motor_hold.h); 1 with the
 * result's status set if the friction law fails. */
static int holding_force(lsa_run *run, double slope0)
{
    const lsa_system *sys = run->sys;
    if (!(lsa_unlatching_motor(sys)->desc->motor->flags & LAMSA_MOTOR_HOLDS_LATCH)) return 0;
    lsa_law_error err = {{0}, 0};
    if (lsa_motor_holding_force(sys, run->loaded.spring_force, slope0, &run->context.holding_force,
                                &err) == 0)
        return 0;
    lsa_result_status(run->result, LAMSA_STATUS_SOLVER_FAILED, "end of loading: %s", err.text);
    return 1;
}

static int prepare_components(lsa_run *run)
{
    const lsa_system *sys = run->sys;
    lamsa_latch_geometry g = {0, 0, 0};
    lsa_latch_geometry(sys, 0.0, &g);
    double m_eff = lsa_load_mass(sys, run->loaded.y0) + sys->spring_mass / 3.0;
    run->context = (lamsa_loaded_state){sizeof(lamsa_loaded_state),
                                        run->loaded.y0,
                                        run->loaded.spring_force,
                                        g.slope,
                                        sys->latch.mu,
                                        m_eff,
                                        sys->latch.mass,
                                        NAN};
    if (holding_force(run, g.slope) != 0) return 1;
    run->result->effective_mass = m_eff;
    for (int r = 0; r < LSA_ROLE_COUNT; r++) {
        const lsa_part *p = &sys->part[r];
        if (!p->desc->prepare) continue;
        int errors_before = p->host_context.errors;
        lamsa_status s = p->desc->prepare(p->self, &run->context);
        if (s == LAMSA_STATUS_ERROR) {
            if (p->host_context.errors == errors_before)
                lsa_part_unexplained(sys, (lsa_role)r, "prepare");
            return -1;
        }
        if (!prepare_may_decide(s)) {
            lsa_result_status(run->result, LAMSA_STATUS_SOLVER_FAILED,
                              "%s (%s): prepare returned %d, not a status it may decide "
                              "(ok or latch_stuck)",
                              lsa_role_name((lsa_role)r), p->desc->name, (int)s);
            return 1;
        }
        if (s != LAMSA_STATUS_OK) {
            lsa_result_status(run->result, s, "%s (%s) reports %s at the end of loading",
                              lsa_role_name((lsa_role)r), p->desc->name, lsa_status_name(s));
            return 1;
        }
    }
    return 0;
}

/* u at the start of unlatching: x = 0, ẋ = v0, W = 0, component states. */
static void initial_contact_state(lsa_run *run)
{
    const lsa_system *sys = run->sys;
    memset(run->u, 0, sizeof run->u);
    run->u[LSA_U_QDOT] = sys->latch.v0;
    const lsa_part *spring = &sys->part[LSA_ROLE_SPRING], *um = lsa_unlatching_motor(sys);
    if (spring->nstates)
        spring->desc->state_initial(spring->self, &run->context, run->u + LSA_U_CONTACT_STATES);
    if (um->nstates)
        um->desc->state_initial(um->self, &run->context,
                                run->u + LSA_U_CONTACT_STATES + spring->nstates);
}

/* ---- the latch at rest waits for its motor (model.md §3) ---- */

typedef struct start_probe {
    lsa_unlatching *contact;
    const double *u;
} start_probe;

/* The latch's net outward push at rest (unlatching.h). */
static double rest_acceleration(double t, void *ctx)
{
    start_probe *p = ctx;
    return lsa_contact_rest_push(p->contact, t, p->u);
}

static int pushes(start_probe *p, double t) { return rest_acceleration(t, p) > 0; }

/* First t in (lo, hi] where the push turns positive (hi pushes). */
static double first_push(start_probe *p, double lo, double hi)
{
    double prev = lo;
    for (int i = 1; i <= START_SCAN_POINTS; i++) {
        double t = lo + (hi - lo) * i / START_SCAN_POINTS;
        if (pushes(p, t)) {
            double root = t;
            if (lsa_find_root(rest_acceleration, p, prev, t, &root) != 0) root = t;
            return root;
        }
        prev = t;
    }
    return hi;
}

/* The unlatching motor's and spring's breakpoints, in increasing order. */
static size_t start_candidates(const lsa_system *sys, double *t)
{
    size_t n = 0;
    const lsa_part *parts[2] = {lsa_unlatching_motor(sys), &sys->part[LSA_ROLE_SPRING]};
    for (int k = 0; k < 2; k++)
        for (uint32_t i = 0; i < parts[k]->nbreakpoints; i++) {
            double v = parts[k]->breakpoints[i];
            size_t j = n++;
            for (; j > 0 && t[j - 1] > v; j--) t[j] = t[j - 1];
            t[j] = v;
        }
    return n;
}

/* When the latch starts to slide; returns 0, or 1 if it never does. */
static int latch_start_time(lsa_run *run, double *t_start)
{
    const lsa_system *sys = run->sys;
    *t_start = 0.0;
    if (sys->latch.v0 > 0 ||
        (lsa_unlatching_motor(sys)->desc->motor->flags & LAMSA_MOTOR_HOLDS_LATCH))
        return 0;
    start_probe p = {&run->contact, run->u};
    if (pushes(&p, 0.0)) return 0;
    double t[2 * LSA_MAX_BREAKPOINTS + 1], prev = 0.0;
    size_t n = start_candidates(sys, t);
    if (n) { /* fully activated, well after the last ramp */
        t[n] = 10.0 * t[n - 1];
        n++;
    }
    for (size_t i = 0; i < n; i++) {
        if (pushes(&p, t[i])) {
            *t_start = first_push(&p, prev, t[i]);
            return 0;
        }
        prev = t[i];
    }
    return 1;
}

/* ---- phase 2 and 3 ---- */

static const lsa_phase_series *phase_series(lsa_run *run, lsa_phase_series *ps, double t0,
                                            double t1)
{
    if (!run->series || !(t1 > t0)) return NULL;
    *ps = (lsa_phase_series){run->series, t0, t1};
    return ps;
}

static double actuation_time_scale(const lsa_run *run)
{
    double F = fmax(fabs(run->loaded.spring_force), 1e-300);
    return sqrt(run->result->effective_mass * fabs(run->loaded.y0) / F);
}

static int run_phase(lsa_run *run, lsa_phase *ph, const lsa_phase_series *ps, lsa_phase_end *end)
{
    ph->budget = &run->budget;
    if (ph->time_scale <= 0) ph->time_scale = actuation_time_scale(run);
    return lsa_run_phase(run->it, ph, run->settings->rtol, run->settings->atol, &run->tracker, ps,
                         end);
}

/* Phase 3 from the end of contact (t_L, y, ẏ, spring states). */
static int spring_actuation(lsa_run *run, double t_L, const lsa_sample *at_unlatch,
                            const double *contact_u)
{
    const lsa_system *sys = run->sys;
    lsa_free_motion fm;
    lsa_spring_actuation_init(&fm, sys, at_unlatch->x, at_unlatch->xdot);
    double u0[LSA_MAX_DIM] = {at_unlatch->y, at_unlatch->ydot};
    memcpy(u0 + LSA_U_FREE_STATES, contact_u + LSA_U_CONTACT_STATES,
           sys->part[LSA_ROLE_SPRING].nstates * sizeof *u0);
    lsa_phase ph;
    lsa_free_motion_phase(&fm, &ph, t_L, u0);
    ph.time_scale = actuation_time_scale(run);
    ph.t_max = t_L + ACTUATION_HORIZON * ph.time_scale;
    lsa_phase_series ps;
    lsa_phase_end end;
    if (run_phase(run, &ph, phase_series(run, &ps, t_L, run->spans->t_to), &end) != 0) return -1;
    if (end.reason != 0 && end.reason != LSA_END_PREDICATE) {
        lsa_result_phase_failure(run->result, run->sys, run->it, &run->budget, &end,
                                 "spring actuation", fm.nan_source);
        return 0;
    }
    lsa_result_takeoff(run->result, sys, &end);
    run->spans->t_to = end.t;
    return 0;
}

/* W_um and W_friction from the contact state u at t_L (NULL: none). */
static void record_unlatch(lsa_run *run, double t_L, const lsa_sample *row, const double *u)
{
    lsa_result *r = run->result;
    size_t friction = run->contact.friction_work;
    lsa_result_set(r, LSA_T_L, t_L);
    lsa_result_set(r, LSA_Y_UNLATCH, lsa_end_displacement(run->sys, row->y));
    lsa_result_set(r, LSA_W_UM, u ? u[LSA_U_WORK] : 0.0);
    lsa_result_set(r, LSA_W_FRICTION, u && friction ? u[friction] : 0.0);
    r->xdot_unlatch = row->xdot;
    run->spans->t_L = t_L;
}

/* Integrates contact from (t0, run->u), switching to the steep form where
 * the surface turns steep (unlatching.h); *end is the phase's real end. */
static int integrate_contact(lsa_run *run, double t0, lsa_phase_end *end)
{
    double breakpoints[2 * LSA_MAX_BREAKPOINTS];
    size_t nbreakpoints = start_candidates(run->sys, breakpoints);
    lsa_phase_series ps;
    const lsa_phase_series *series = phase_series(run, &ps, t0, run->spans->t_L);
    if (lsa_latch_is_steep(&run->contact, 0.0)) lsa_contact_to_steep(&run->contact, t0, run->u);
    for (double t = t0;;) {
        lsa_phase ph;
        lsa_unlatching_phase(&run->contact, &ph, t, run->u);
        ph.t_max = INFINITY;
        ph.nbreakpoints = nbreakpoints;
        ph.breakpoints = breakpoints;
        if (run_phase(run, &ph, series, end) != 0) return -1;
        if (end->reason != LSA_EV_STEEP || run->contact.steep) return 0;
        t = end->t; /* same motion, now in the load's coordinate */
        memcpy(run->u, end->u, ph.dim * sizeof *run->u);
        lsa_contact_to_steep(&run->contact, t, run->u);
    }
}

/* A friction law that gave no unique contact force (friction_jam, model.md
 * §9.2) or an unusable value (a status naming the latch); 0 if neither. */
static int contact_failure(lsa_run *run, const char *when)
{
    const lsa_unlatching *c = &run->contact;
    if (!isnan(c->jam_t)) {
        lsa_result_status(run->result, LAMSA_STATUS_FRICTION_JAM,
                          "latch (%s): the friction law gives no unique contact force %s "
                          "(t = %.9g s, model.md §9.2)",
                          run->sys->part[LSA_ROLE_LATCH].desc->name, when, c->jam_t);
        return 1;
    }
    if (c->law_error.set) {
        lsa_result_status(run->result, LAMSA_STATUS_SOLVER_FAILED, "%s %s", c->law_error.text,
                          when);
        return 1;
    }
    return 0;
}

/* Unlatching by integration, then actuation (or take-off in contact). */
static int unlatch_and_actuate(lsa_run *run, double t_start)
{
    lsa_phase_end end;
    if (integrate_contact(run, t_start, &end) != 0) return -1;
    int released = end.reason == LSA_EV_CONTACT_LOST || end.reason == LSA_EV_EDGE;
    if (released && !(end.at_end.row.spring_force > 0))
        end.reason = LSA_EV_SPRING_SLACK; /* the spring went slack as contact ended */
    switch (end.reason) {
    case LSA_EV_CONTACT_LOST:
    case LSA_EV_EDGE:
        record_unlatch(run, end.t, &end.at_end.row, end.u);
        return spring_actuation(run, end.t, &end.at_end.row, end.u);
    case LSA_EV_SPRING_SLACK: /* take-off in contact, model.md §3 */
        record_unlatch(run, end.t, &end.at_end.row, end.u);
        lsa_result_takeoff(run->result, run->sys, &end);
        run->spans->t_to = end.t;
        return 0;
    case LSA_EV_LATCH_REST:
        lsa_result_status(run->result, LAMSA_STATUS_LATCH_STUCK,
                          "the latch came to rest in contact at t = %.9g s, x = %.9g m", end.t,
                          end.at_end.row.x);
        return 0;
    default:
        if (contact_failure(run, "during unlatching")) return 0;
        lsa_result_phase_failure(run->result, run->sys, run->it, &run->budget, &end, "unlatching",
                                 run->contact.nan_source);
        return 0;
    }
}

/* Contact at the start: jam, instantaneous release, or integration. */
static int unlatching(lsa_run *run)
{
    initial_contact_state(run);
    lsa_contact q;
    if (lsa_contact_eval(&run->contact, 0.0, run->u, &q) != 0) {
        if (contact_failure(run, "at the start of unlatching")) return 0;
        if (isfinite(q.denominator) && q.denominator <= 0)
            lsa_result_status(run->result, LAMSA_STATUS_FRICTION_JAM,
                              "denominator of eq. (2) is %.6g kg <= 0 at the start of "
                              "unlatching (Painleve's paradox)",
                              q.denominator);
        else
            lsa_result_status(run->result, LAMSA_STATUS_SOLVER_FAILED,
                              "unlatching cannot start: %s returned a non-finite value at x = 0",
                              run->contact.nan_source ? run->contact.nan_source : "latch");
        return 0;
    }
    double t_start;
    int stuck = latch_start_time(run, &t_start);
    if (contact_failure(run, "while the latch waits to slide")) return 0;
    if (stuck) {
        lsa_result_status(run->result, LAMSA_STATUS_LATCH_STUCK,
                          "the unlatching motor never overcomes friction and the spring at x = 0");
        return 0;
    }
    run->result->t_release = t_start;
    if (lsa_contact_eval(&run->contact, t_start, run->u, &q) == 0 &&
        lsa_contact_released(&run->contact, &q)) {
        lsa_observation o; /* instantaneous unlatching, model.md §3 */
        o.row = (lsa_sample){.y = q.y, .ydot = q.ydot, .x = 0.0, .xdot = run->u[LSA_U_QDOT]};
        o.track[LSA_TRACK_F_UM] = q.motor_force;
        run->tracker.value[LSA_TRACK_F_UM] = q.motor_force;
        record_unlatch(run, t_start, &o.row, NULL);
        return spring_actuation(run, t_start, &o.row, run->u);
    }
    return unlatch_and_actuate(run, t_start);
}

static int simulate_once(lsa_run *run)
{
    lsa_result *r = run->result;
    if (lsa_check_properties(run->sys, r) != 0) return 0;
    lsa_load_spring(run->sys, &run->loaded);
    if (run->loaded.status != LAMSA_STATUS_OK) {
        lsa_result_status(r, run->loaded.status, "%s", run->loaded.reason);
        return 0;
    }
    r->loading_limit = run->loaded.limit;
    lsa_result_set(r, LSA_Y0, lsa_end_displacement(run->sys, run->loaded.y0));
    lsa_result_set(r, LSA_E_SPRING, run->loaded.E_spring);
    int prepared = prepare_components(run);
    if (prepared != 0) return prepared < 0 ? -1 : 0;
    lsa_unlatching_init(&run->contact, run->sys, run->loaded.y0);
    lsa_tracker_reset(&run->tracker);
    int rc = unlatching(run);
    if (rc == 0 && r->status == LAMSA_STATUS_OK) lsa_result_extrema(r, &run->tracker, 1);
    return rc;
}

static int simulate(lsa_run *run)
{
    lsa_result_reset(run->result);
    lsa_budget_init(&run->budget, run->sys, run->settings);
    int rc = simulate_once(run);
    run->result->rhs_evals = run->budget.evaluations;
    return rc;
}

int lsa_simulate_lamsa(const lsa_system *sys, const lsa_solver_settings *s, lsa_workspace *w,
                       lsa_result *result, const lsa_series *series)
{
    lsa_spans spans = {0, 0};
    lsa_run run = {.sys = sys,
                   .settings = s,
                   .it = lsa_workspace_integrator(w, s->method),
                   .result = result,
                   .spans = &spans};
    int rc = simulate(&run);
    if (rc != 0 || !series) return rc;
    run.series = series; /* second run, same trajectory, rows at uniform times */
    long first_evals = result->rhs_evals;
    rc = simulate(&run);
    result->rhs_evals += first_evals;
    return rc;
}
