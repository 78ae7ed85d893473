/* phase.c — the shared phase driver (phase.h). */
#include "solver/phase.h"

#include <float.h>
#include <math.h>
#include <string.h>

void lsa_tracker_reset(lsa_tracker *tr)
{
    for (int k = 0; k < LSA_TRACK_COUNT; k++) tr->value[k] = k == LSA_TRACK_F_UM ? INFINITY : 0.0;
    tr->seen = 0;
}

void lsa_tracker_update(lsa_tracker *tr, const lsa_observation *o)
{
    for (int k = 0; k < LSA_TRACK_F_UM; k++)
        if (o->track[k] > tr->value[k]) tr->value[k] = o->track[k];
    if (o->track[LSA_TRACK_F_UM] < tr->value[LSA_TRACK_F_UM])
        tr->value[LSA_TRACK_F_UM] = o->track[LSA_TRACK_F_UM];
    tr->seen = 1;
}

#define LSA_MAX_PENDING 32

/* ---- events: terminal ones, then d(tracked)/dt along the flow ---- */

typedef struct driver {
    const lsa_phase *ph;
    size_t ntracked;
    int backend_extrema; /* the backend locates the tracked quantities'
                            extrema (their values are its quantities);
                            else their derivatives are events */
    double delta;        /* time step of the central difference */
    double rtol, atol;
    double t_last; /* the last clean piece end and its state */
    double u_last[LSA_MAX_DIM];
    /* Candidates found inside the current internal step, kept until the
     * step is known to be clean (the force did not end inside it). */
    lsa_observation pending[LSA_MAX_PENDING];
    int npending;
    int stop; /* why the callbacks refused to go on: LSA_END_BUDGET,
                 LSA_END_NONFINITE, or 0 */
} driver;

/* Charges n evaluations to the simulation's budget; 0, or -1 once it has
 * run out (the callbacks then fail, which ends the integrator's step). */
static int spend(driver *d, long n)
{
    lsa_budget *b = d->ph->budget;
    if (b->evaluations + n > b->max_evaluations) {
        d->stop = LSA_END_BUDGET;
        return -1;
    }
    b->evaluations += n;
    return 0;
}

static void flush_pending(driver *d, lsa_tracker *tr)
{
    for (int i = 0; i < d->npending; i++) lsa_tracker_update(tr, &d->pending[i]);
    d->npending = 0;
}

static void add_candidate(driver *d, lsa_tracker *tr, const lsa_observation *o)
{
    if (!d->ph->ended) {
        lsa_tracker_update(tr, o);
        return;
    }
    if (d->npending == LSA_MAX_PENDING) flush_pending(d, tr);
    d->pending[d->npending++] = *o;
}

/* The extrema the backend located in the last step call, as candidates. */
static void add_extrema(lsa_integrator *it, driver *d, lsa_tracker *tr)
{
    const double *rows;
    size_t n = lsa_integrator_extrema(it, &rows);
    for (size_t i = 0; i < n; i++) {
        lsa_observation o;
        o.track[LSA_TRACK_F_UM] = INFINITY; /* where it is not tracked */
        memcpy(o.track, rows + i * d->ntracked, d->ntracked * sizeof *rows);
        add_candidate(d, tr, &o);
    }
}

static size_t tracked_count(const lsa_phase *ph)
{
    return ph->track_f_um ? LSA_TRACK_COUNT : LSA_TRACK_F_UM;
}

/* Observation at (t + h, u + h·f): a point on the trajectory through (t, u)
 * to first order. */
static int observe_shifted(const lsa_phase *ph, double t, const double *u, const double *f,
                           double h, lsa_observation *o)
{
    double v[LSA_MAX_DIM];
    for (size_t i = 0; i < ph->dim; i++) v[i] = u[i] + h * f[i];
    return ph->observe(ph->ctx, t + h, v, o, NULL);
}

/* Terminal events from the observation at (t, u), then dM/dt along the
 * flow for each tracked M as a one-sided difference over δ =
 * max(1e-6 h, 1e-8 τ), h the last step and τ the phase's time scale (the
 * other side where the first leaves the domain); the floor keeps the
 * difference above round-off in the phase's first tiny steps.  Only its sign changes
 * matter: an extremum's value is evaluated exactly where the root lies, and
 * a time error of O(δ) enters the metric as O(δ²).  Two evaluations of the
 * equations of motion per call.  A non-finite value (a NaN state) stops the
 * integration: a root search on NaN never ends. */
static int driver_events(double t, const double *u, double *g, void *ctx)
{
    driver *d = ctx;
    const lsa_phase *ph = d->ph;
    double f[LSA_MAX_DIM];
    lsa_observation centre, shifted;
    if (spend(d, 2) != 0) return -1;
    int inside = ph->observe(ph->ctx, t, u, &centre, f) == 0;
    for (size_t k = 0; k < ph->nterminal; k++) g[k] = centre.event[k];
    double *dM = g + ph->nterminal, h = d->delta;
    if (inside && observe_shifted(ph, t, u, f, h, &shifted) != 0) {
        h = -h;
        inside = observe_shifted(ph, t, u, f, h, &shifted) == 0;
    }
    /* A difference lost in round-off is exactly 0, and ARKODE refuses a
     * function that is 0 at a root and just after it: count it as positive
     * (such a function only yields candidates, never a phase end).  The
     * stand-in is 1e-100, not DBL_MIN: ARKODE tests a sign change as
     * g_lo·g_hi < 0, and DBL_MIN times any |g| < DBL_EPSILON underflows to
     * 0, which broke its bracketing and left the root search looping. */
    for (size_t k = 0; k < d->ntracked; k++) {
        dM[k] = inside ? (shifted.track[k] - centre.track[k]) / h : 0.0;
        if (dM[k] == 0.0) dM[k] = 1e-100;
    }
    for (size_t k = 0; k < ph->nterminal + d->ntracked; k++)
        if (!isfinite(g[k])) {
            d->stop = LSA_END_NONFINITE;
            return -1;
        }
    return 0;
}

/* For a backend that locates extrema: the terminal events, then the
 * tracked quantities, from one evaluation (and du/dt into f unless it is
 * NULL).  Outside the domain the quantities are the worst values they can
 * have, so that no extremum lies there.  Returns 0, 1 where (t, u) is
 * outside the domain, or -1 when the integration must stop: a non-finite
 * value (a NaN state) or the budget spent. */
static int events_and_quantities(driver *d, double t, const double *u, double *g, double *f)
{
    const lsa_phase *ph = d->ph;
    lsa_observation o;
    if (spend(d, 1) != 0) return -1;
    int outside = ph->observe(ph->ctx, t, u, &o, f) != 0;
    double probe = 0.0; /* stays 0 unless a value is NaN or infinite (v · 0) */
    for (size_t k = 0; k < ph->nterminal; k++) {
        g[k] = o.event[k];
        probe += g[k] * 0.0;
    }
    double *M = g + ph->nterminal;
    for (size_t k = 0; k < d->ntracked; k++) {
        M[k] = !outside ? o.track[k] : k == LSA_TRACK_F_UM ? DBL_MAX : -DBL_MAX;
        probe += M[k] * 0.0;
    }
    if (probe != 0.0) {
        d->stop = LSA_END_NONFINITE;
        return -1;
    }
    return outside;
}

static int driver_quantities(double t, const double *u, double *g, void *ctx)
{
    return events_and_quantities(ctx, t, u, g, NULL) < 0 ? -1 : 0;
}

static int driver_rhs_quantities(double t, const double *u, double *dudt, double *g, void *ctx)
{
    return events_and_quantities(ctx, t, u, g, dudt);
}

static int driver_rhs(double t, const double *u, double *dudt, void *ctx)
{
    driver *d = ctx;
    if (spend(d, 1) != 0) return -1;
    return d->ph->rhs(t, u, dudt, d->ph->ctx);
}

/* ---- series rows ---- */

typedef struct sampler {
    const lsa_phase_series *ps;
    int next; /* index of the next uniform row */
    double dt;
    int failed;
} sampler;

static void sampler_init(sampler *s, const lsa_phase_series *ps)
{
    s->ps = ps;
    s->next = 0;
    s->failed = 0;
    s->dt = ps ? (ps->t_last - ps->t_first) / (ps->series->samples - 1) : 0;
}

static void emit(sampler *s, const lsa_observation *o)
{
    if (s->ps->series->sink(&o->row, s->ps->series->ctx) != 0) s->failed = 1;
}

/* Rows at uniform times in [t_from, t_to], from the dense output. */
static void sample_piece(sampler *s, lsa_integrator *it, const lsa_phase *ph, double t_to)
{
    if (!s->ps) return;
    for (; s->next < s->ps->series->samples - 1; s->next++) {
        double t = s->ps->t_first + s->next * s->dt;
        if (t > t_to) break;
        double u[LSA_MAX_DIM];
        lsa_observation o;
        if (lsa_integrator_dense(it, t, u) == 0 && ph->observe(ph->ctx, t, u, &o, NULL) == 0)
            emit(s, &o);
    }
}

/* ---- the step loop ---- */

static double next_stop(const lsa_phase *ph, double t)
{
    for (size_t i = 0; i < ph->nbreakpoints; i++)
        if (ph->breakpoints[i] > t * (1 + 4 * DBL_EPSILON) && ph->breakpoints[i] < ph->t_max)
            return ph->breakpoints[i];
    return ph->t_max;
}

/* One integrator step, charged to the budget's steps. */
static lsa_step_result take_step(lsa_integrator *it, driver *d, double t_stop, double *t, double *u)
{
    lsa_budget *b = d->ph->budget;
    if (b->steps >= b->max_steps) {
        d->stop = LSA_END_STEPS;
        return LSA_STEP_FAILED;
    }
    b->steps++;
    return lsa_integrator_step(it, t_stop, t, u);
}

static int setup(lsa_integrator *it, const lsa_phase *ph, driver *d, double rtol, double atol,
                 int *dirs)
{
    static const int senses[LSA_TRACK_COUNT] = {1, 1, 1, 1, -1}; /* F_um: its minimum */
    size_t nevents = ph->nterminal + (d->backend_extrema ? 0 : d->ntracked);
    for (size_t k = 0; k < nevents; k++) dirs[k] = k < ph->nterminal ? ph->directions[k] : 0;
    lsa_problem p = {.dim = ph->dim,
                     .rhs = driver_rhs,
                     .nevents = nevents,
                     .events = d->backend_extrema ? driver_quantities : driver_events,
                     .directions = dirs,
                     .ctx = d,
                     .time_scale = ph->time_scale,
                     .atol_factor = ph->atol_factor,
                     .rhs_events = d->backend_extrema ? driver_rhs_quantities : NULL,
                     .nquantities = d->backend_extrema ? d->ntracked : 0,
                     .senses = senses};
    return lsa_integrator_start(it, &p, ph->t0, ph->u0, rtol, atol);
}

/* First t in (t_lo, t_hi] with ended(t): bisection on the dense output of
 * the last step (model.md §5: never take the step end). */
static double bisect_end(lsa_integrator *it, const lsa_phase *ph, double t_lo, double t_hi,
                         double *u, lsa_observation *before)
{
    for (int i = 0; i < 200 && t_hi - t_lo > 2 * DBL_EPSILON * fabs(t_hi); i++) {
        double mid = 0.5 * (t_lo + t_hi);
        if (lsa_integrator_dense(it, mid, u) != 0) break;
        if (ph->ended(ph->ctx, mid, u))
            t_hi = mid;
        else
            t_lo = mid;
    }
    /* Metrics see the force's last instant (its left limit), take-off is
     * the first instant without it. */
    before->row.t = NAN;
    if (lsa_integrator_dense(it, t_lo, u) != 0 || ph->observe(ph->ctx, t_lo, u, before, NULL) != 0)
        before->row.t = NAN;
    lsa_integrator_dense(it, t_hi, u);
    return t_hi;
}

#define END_REFINE_ROUNDS 3
#define END_REFINE_SHRINK 16.0
#define END_APPROACH_MARGIN 1e-6 /* of the polluted step */
#define END_APPROACH_STEPS 64

/* Re-integrates from the clean state (*t_a, u_a) towards t_stop with steps
 * of at most h_max (0: no limit).  Returns 1 when ended() holds (at *t_b),
 * 0 when t_stop or the step budget is reached first, -1 on failure;
 * (*t_a, u_a) follow the last clean step end. */
static int approach_end(lsa_integrator *it, const lsa_phase *ph, driver *d, double *t_a,
                        double *u_a, double t_stop, double h_max, double *t_b, double *u)
{
    int dirs[LSA_MAX_TERMINAL + LSA_TRACK_COUNT];
    lsa_phase restart = *ph;
    restart.t0 = *t_a;
    restart.u0 = u_a;
    if (setup(it, &restart, d, d->rtol, d->atol, dirs) != 0 ||
        lsa_integrator_set_max_step(it, h_max) != 0)
        return -1;
    double t = *t_a;
    for (int steps = 0; steps < END_APPROACH_STEPS; steps++) {
        lsa_step_result r = take_step(it, d, t_stop, &t, u);
        if (r == LSA_STEP_FAILED) return -1;
        if (ph->ended(ph->ctx, t, u)) {
            *t_b = t;
            return 1;
        }
        *t_a = t;
        memcpy(u_a, u, ph->dim * sizeof *u);
        if (r == LSA_STEP_STOP || t >= t_stop) return 0;
    }
    return 0;
}

/* The fallback: steps limited to 1/16 of the window, a few times. */
static int shrink_to_end(lsa_integrator *it, const lsa_phase *ph, driver *d, double *t_a,
                         double *u_a, double *t_b, double *u)
{
    int found = 0;
    for (int round = 0; round<END_REFINE_ROUNDS && * t_b> * t_a; round++) {
        double window = *t_b - *t_a;
        found =
            approach_end(it, ph, d, t_a, u_a, *t_b + window, window / END_REFINE_SHRINK, t_b, u);
        if (found != 1) break;
    }
    return found;
}

/* The step in which the force dropped to 0 integrated its later stages
 * with the force already gone, which pollutes its dense output (~ the
 * local tolerance).  So: estimate the end on that step, re-integrate from
 * the last clean state (t_a, u_a) to just before the estimate, and cross
 * it with steps of a millionth of the polluted step, so that the step that
 * straddles the end is tiny; then bisect on it (model.md §5). */
static double refine_end(lsa_integrator *it, const lsa_phase *ph, driver *d, double t_a,
                         double *u_a, double t_b, double *u, lsa_observation *before)
{
    double estimate = bisect_end(it, ph, lsa_integrator_step_start(it), t_b, u, before);
    double u_estimate[LSA_MAX_DIM];
    lsa_observation before_estimate = *before;
    memcpy(u_estimate, u, ph->dim * sizeof *u);
    double margin = END_APPROACH_MARGIN * (t_b - t_a);
    int found = approach_end(it, ph, d, &t_a, u_a, estimate - margin, 0.0, &t_b, u);
    if (found == 0) found = approach_end(it, ph, d, &t_a, u_a, t_b, 4 * margin, &t_b, u);
    if (found == 0) found = shrink_to_end(it, ph, d, &t_a, u_a, &t_b, u);
    if (found != 1) { /* keep the estimate: no cleaner end found */
        memcpy(u, u_estimate, ph->dim * sizeof *u);
        *before = before_estimate;
        return estimate;
    }
    return bisect_end(it, ph, lsa_integrator_step_start(it), t_b, u, before);
}

#define DOMAIN_RETRIES 12
#define DOMAIN_SHRINK 8.0

/* A step that ended outside the domain (past an end of the phase that the
 * events had not yet located: at its end the backend must evaluate the
 * right-hand side, and cannot make the step smaller) is taken again from
 * the last clean state with steps a DOMAIN_SHRINK-th of the one that
 * failed, until the event falls inside a step that ends in the domain.
 * Returns 0 with (*t, u) the restart state, -1 if it cannot. */
static int step_back(lsa_integrator *it, driver *d, double *t, double *u)
{
    if (!d->ph->outside_is_past_end || !lsa_integrator_left_domain(it)) return -1;
    double h = fabs(lsa_integrator_last_step(it));
    int dirs[LSA_MAX_TERMINAL + LSA_TRACK_COUNT];
    lsa_phase restart = *d->ph;
    restart.t0 = d->t_last;
    restart.u0 = d->u_last;
    if (!(h > 0) || setup(it, &restart, d, d->rtol, d->atol, dirs) != 0 ||
        lsa_integrator_set_max_step(it, h / DOMAIN_SHRINK) != 0)
        return -1;
    *t = d->t_last;
    memcpy(u, d->u_last, d->ph->dim * sizeof *u);
    return 0;
}

static int first_terminal(const lsa_phase *ph, const int *fired)
{
    for (size_t k = 0; k < ph->nterminal; k++)
        if (fired[k]) return (int)k;
    return -1;
}

static void finish(lsa_phase_end *end, const lsa_phase *ph, int reason, double t, const double *u)
{
    end->reason = reason;
    end->t = t;
    memcpy(end->u, u, ph->dim * sizeof *u);
    if (ph->observe(ph->ctx, t, u, &end->at_end, NULL) != 0) {
        memset(&end->at_end, 0, sizeof end->at_end);
        if (reason >= 0 || reason == LSA_END_PREDICATE) end->reason = LSA_END_OUTSIDE;
    } else if (reason >= 0 && ph->at_event)
        ph->at_event(ph->ctx, reason, t, u, &end->at_end);
}

/* One reported piece ended at (t, u) with result r.  Returns 1 when the
 * phase is over (end filled). */
static int handle_piece(lsa_integrator *it, driver *d, lsa_step_result r, double t, double *u,
                        lsa_tracker *tr, lsa_phase_end *end)
{
    const lsa_phase *ph = d->ph;
    if (ph->ended && ph->ended(ph->ctx, t, u)) {
        d->npending = 0; /* found on a polluted step */
        lsa_observation before;
        double t_end = refine_end(it, ph, d, d->t_last, d->u_last, t, u, &before);
        if (!isnan(before.row.t)) lsa_tracker_update(tr, &before);
        finish(end, ph, d->stop ? d->stop : LSA_END_PREDICATE, t_end, u);
        return 1;
    }
    if (r != LSA_STEP_EVENT) { /* an event inside a step is not a clean restart point */
        d->t_last = t;
        memcpy(d->u_last, u, ph->dim * sizeof *u);
        flush_pending(d, tr);
    }
    int k = r == LSA_STEP_EVENT ? first_terminal(ph, lsa_integrator_events(it)) : -1;
    lsa_observation o;
    if (k >= 0) {
        finish(end, ph, k, t, u);
        return 1;
    }
    if ((r == LSA_STEP_EVENT || r == LSA_STEP_STOP) && ph->observe(ph->ctx, t, u, &o, NULL) == 0)
        add_candidate(d, tr, &o);
    if (t >= ph->t_max) {
        finish(end, ph, LSA_END_HORIZON, t, u);
        return 1;
    }
    return 0;
}

int lsa_run_phase(lsa_integrator *it, const lsa_phase *ph, double rtol, double atol,
                  lsa_tracker *tr, const lsa_phase_series *ps, lsa_phase_end *end)
{
    static const driver blank;
    driver d = blank;
    d.ph = ph;
    d.ntracked = tracked_count(ph);
    d.backend_extrema = lsa_integrator_type_of(it)->locates_extrema;
    d.delta = 1e-8 * ph->time_scale;
    d.rtol = rtol;
    d.atol = atol;
    d.t_last = ph->t0;
    memcpy(d.u_last, ph->u0, ph->dim * sizeof *d.u_last);
    int dirs[LSA_MAX_TERMINAL + LSA_TRACK_COUNT];
    double u[LSA_MAX_DIM];
    memcpy(u, ph->u0, ph->dim * sizeof *u);
    sampler s;
    sampler_init(&s, ps);
    while (ps && s.next < ps->series->samples - 1 && ph->t0 > ps->t_first &&
           ps->t_first + s.next * s.dt <= ph->t0)
        s.next++;
    lsa_observation o;
    if (ph->observe(ph->ctx, ph->t0, u, &o, NULL) == 0) lsa_tracker_update(tr, &o);
    if (ph->accepted) ph->accepted(ph->ctx, ph->t0, u);
    if (setup(it, ph, &d, rtol, atol, dirs) != 0) {
        finish(end, ph, LSA_END_FAILED, ph->t0, u);
        return 0;
    }
    double t = ph->t0;
    int retries = 0;
    for (;;) {
        lsa_step_result r = take_step(it, &d, next_stop(ph, t), &t, u);
        if (r == LSA_STEP_FAILED && !d.stop && retries < DOMAIN_RETRIES &&
            step_back(it, &d, &t, u) == 0) {
            retries++;
            continue;
        }
        if (r == LSA_STEP_FAILED) {
            finish(end, ph, d.stop ? d.stop : LSA_END_FAILED, t, u);
            break;
        }
        if (ph->accepted) ph->accepted(ph->ctx, t, u);
        add_extrema(it, &d, tr);
        double h = fabs(lsa_integrator_last_step(it));
        if (h > 0) d.delta = fmax(1e-6 * h, 1e-8 * ph->time_scale);
        int over = handle_piece(it, &d, r, t, u, tr, end);
        sample_piece(&s, it, ph, over ? end->t : t);
        if (over) break;
    }
    if (end->reason >= 0 || end->reason == LSA_END_PREDICATE || end->reason == LSA_END_HORIZON)
        lsa_tracker_update(tr, &end->at_end);
    if (ps && !(ph->handover_event >= 0 && end->reason == ph->handover_event))
        emit(&s, &end->at_end);
    return s.failed ? -1 : 0;
}
