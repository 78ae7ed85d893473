/* integrator_dopri5.c — integrator.h on lamsa's own Dormand–Prince 5(4)
 * (Dormand & Prince 1980, J. Comput. Appl. Math. 6:19) on fixed-size state
 * arrays, as in Hairer, Nørsett & Wanner, "Solving Ordinary Differential
 * Equations I" (2nd ed., 1993; HNW below) §II.4–II.6 and their code DOPRI5:
 * FSAL (the last stage is f at the new state, the next step's first), the
 * embedded 4th-order error estimate, a PI step-size controller (HNW vol. II
 * §IV.2; DOPRI5's β = 0.04), the initial step of HNW §II.4, and the
 * continuous extension of order 4 of HNW §II.6 (DOPRI5's CONTD5) as dense
 * output.
 *
 * Events are sign changes of the problem's functions between the ends of
 * each accepted step (their values there come from the last stage when
 * the problem gives both at once), located on the dense output by the
 * Illinois method (a regula falsi that halves the weight of a retained
 * end) to a few ulps of t; then the step is taken again from its start
 * exactly to the event, whose state is that step's end.  Where that
 * re-step fails, like ARKODE's root finding, a step call returns each event
 * of a step in turn (the "piece" from the previous return to it), then the
 * rest of the step.
 *
 * Extrema of the problem's quantities: every step end is a sample; where
 * the middle of the last three is the best, Brent's minimisation on the
 * dense output of the last two steps locates the extremum between the
 * outer two (docs/solver.md, "Extrema"). */
#include "solver/integrator_backend.h"

#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "solver/extrema.h"
#include "solver/phase.h"

#define MAX_EVENTS (LSA_MAX_TERMINAL + LSA_TRACK_COUNT) /* events and quantities */

/* Step-size control (DOPRI5's defaults, HNW §II.4 and vol. II §IV.2). */
#define SAFETY 0.9
#define FAC_MIN 0.2  /* smallest step ratio after a step */
#define FAC_MAX 10.0 /* largest step ratio after a step  */
/* β = 0.04 of the PI controller (Lund stabilisation) and α = 1/5 - 0.75 β
 * = 0.17, DOPRI5's expo1: 4 and 17 times PI_ROOT, so that err^α and err^β
 * cost one pow (pi_ratio). */
#define PI_ROOT 0.01
#define FACOLD_MIN 1e-4
#define MAX_REJECTIONS 40 /* consecutive error-test failures of one step */
/* A stage outside the domain: the step is retried DOMAIN_SHRINK times
 * smaller, up to MAX_DOMAIN_RETRIES times from one start (then the caller
 * decides, as it does after ARKODE's first such failure: a phase whose
 * outside lies past an end restarts with smaller steps, another fails). */
#define DOMAIN_SHRINK 0.25
#define MAX_DOMAIN_RETRIES 12
/* Dense output is valid on the step widened by this many ulps (ARKODE's
 * FUZZ_FACTOR, so that both backends accept the same times). */
#define DENSE_FUZZ 100.0
#define ROOT_ITERATIONS 200

/* Dormand–Prince 5(4) (HNW Table II.5.2): nodes c, stages a, the 5th-order
 * weights b (= the last row, FSAL), the error weights e = b - b̂. */
static const double c2 = 1.0 / 5, c3 = 3.0 / 10, c4 = 4.0 / 5, c5 = 8.0 / 9;
static const double a21 = 1.0 / 5;
static const double a31 = 3.0 / 40, a32 = 9.0 / 40;
static const double a41 = 44.0 / 45, a42 = -56.0 / 15, a43 = 32.0 / 9;
static const double a51 = 19372.0 / 6561, a52 = -25360.0 / 2187, a53 = 64448.0 / 6561,
                    a54 = -212.0 / 729;
static const double a61 = 9017.0 / 3168, a62 = -355.0 / 33, a63 = 46732.0 / 5247, a64 = 49.0 / 176,
                    a65 = -5103.0 / 18656;
static const double b1 = 35.0 / 384, b3 = 500.0 / 1113, b4 = 125.0 / 192, b5 = -2187.0 / 6784,
                    b6 = 11.0 / 84;
static const double e1 = 71.0 / 57600, e3 = -71.0 / 16695, e4 = 71.0 / 1920, e5 = -17253.0 / 339200,
                    e6 = 22.0 / 525, e7 = -1.0 / 40;
/* The continuous extension of order 4 (HNW §II.6, DOPRI5's D coefficients). */
static const double d1 = -12715105075.0 / 11282082432.0, d3 = 87487479700.0 / 32700410799.0,
                    d4 = -10690763975.0 / 1880347072.0, d5 = 701980252875.0 / 199316789632.0,
                    d6 = -1453857185.0 / 822651844.0, d7 = 69997945.0 / 29380423.0;

typedef struct dopri5_state {
    lsa_problem p;
    double rtol, atol[LSA_MAX_DIM];
    double h_max;        /* 0: none                                   */
    double h;            /* the next step to try (0: not chosen yet)  */
    double facold_beta;  /* the PI controller's last error, ^β        */
    double facold_floor; /* FACOLD_MIN^β                             */
    int rejected;        /* the last attempt was rejected             */
    int domain_retries;  /* steps retried outside the domain since
                            the start                                 */
    /* the current state: the end of the last accepted step */
    double t, u[LSA_MAX_DIM], f[LSA_MAX_DIM];
    int have_f; /* f = f(t, u) (FSAL)                         */
    /* the last accepted step [t_old, t] and its dense output, and the
     * one before it, [t_prev, t_old] (when have_prev) */
    double t_old, h_step, t_prev, h_prev;
    double dense[2][5][LSA_MAX_DIM];
    int cur, have_prev;        /* dense[cur] is the last step's        */
    lsa_extrema extrema;       /* of the problem's quantities */
    double f_old[LSA_MAX_DIM]; /* f at t_old: the re-step's first stage */
    /* events: values and reference signs where the next piece starts */
    double g_lo[MAX_EVENTS], g_end[MAX_EVENTS];
    int sign_lo[MAX_EVENTS];
    int armed[MAX_EVENTS];     /* a crossing from sign_lo is one it reports */
    int direction[MAX_EVENTS]; /* the problem's directions (0: none given) */
    int fired[MAX_EVENTS];
    int have_g;      /* g_lo holds the values at t_report          */
    int have_g_end;  /* g_end holds the values at t (FSAL)         */
    int pending;     /* (t_report, t] of the step not yet returned */
    double t_report; /* where the next piece starts                */
    double t_piece;  /* where the last returned piece started      */
    long rhs_evals;
    int left_domain;
    char error[160];
} dopri5_state;

static void *dopri5_alloc(void)
{
    dopri5_state *s = calloc(1, sizeof *s);
    if (!s) return NULL;
    if (lsa_extrema_init(&s->extrema) != 0) {
        free(s);
        return NULL;
    }
    return s;
}

static void dopri5_free(void *state)
{
    dopri5_state *s = state;
    if (!s) return;
    lsa_extrema_free(&s->extrema);
    free(s);
}

/* The event functions and quantities: the length of a g vector. */
static size_t event_count(const dopri5_state *s) { return s->p.nevents + s->p.nquantities; }

static int failure(dopri5_state *s, const char *what)
{
    snprintf(s->error, sizeof s->error, "dopri5: %s at t = %.17g s (step %.3g s)", what, s->t,
             s->h);
    return -1;
}

/* err^α and err^β from r = err^PI_ROOT. */
static double power17(double r)
{
    double r2 = r * r, r4 = r2 * r2, r8 = r4 * r4;
    return r8 * r8 * r;
}

static double power4(double r)
{
    double r2 = r * r;
    return r2 * r2;
}

static int dopri5_start(void *state, const lsa_problem *p, double t0, const double *u0, double rtol,
                        double atol)
{
    dopri5_state *s = state;
    s->error[0] = '\0';
    s->left_domain = 0;
    if (p->dim > LSA_MAX_DIM || p->nevents + p->nquantities > MAX_EVENTS ||
        p->nquantities > LSA_MAX_QUANTITIES)
        return failure(s, "more states or events than the fixed arrays hold");
    s->p = *p;
    s->rtol = rtol;
    for (size_t i = 0; i < p->dim; i++)
        s->atol[i] = p->atol_factor ? atol * p->atol_factor[i] : atol;
    s->t = s->t_old = s->t_report = s->t_piece = t0;
    memcpy(s->u, u0, p->dim * sizeof *u0);
    s->h_max = s->h = s->h_step = 0.0;
    s->facold_floor = power4(pow(FACOLD_MIN, PI_ROOT));
    s->facold_beta = s->facold_floor;
    s->rejected = s->have_f = s->have_g = s->pending = s->domain_retries = 0;
    s->have_prev = 0;
    lsa_extrema_start(&s->extrema, p->nquantities, p->senses);
    for (size_t k = 0; k < p->nevents; k++) s->direction[k] = p->directions ? p->directions[k] : 0;
    memset(s->fired, 0, sizeof s->fired);
    return 0;
}

static int rhs(dopri5_state *s, double t, const double *u, double *dudt)
{
    s->rhs_evals++;
    return s->p.rhs(t, u, dudt, s->p.ctx);
}

/* ---- one step (HNW §II.4, DOPRI5) ---- */

typedef struct stages {
    double k[7][LSA_MAX_DIM]; /* k[j] = k_{j+1} for j ≥ 1 (k[6] = f(t + h,
                                 u_new)); k_1 is s->f */
    double u_new[LSA_MAX_DIM];
    double y[LSA_MAX_DIM]; /* the state of the stage being evaluated */
    double g[MAX_EVENTS];  /* the events at u_new, when have_g */
    int have_g;
} stages;

/* f at the step's end (the FSAL stage), with the events there from the
 * same evaluation where the problem offers both at once. */
static int end_stage(dopri5_state *s, double t_new, stages *st)
{
    st->have_g = s->p.rhs_events != NULL && event_count(s) > 0;
    if (!st->have_g) return rhs(s, t_new, st->u_new, st->k[6]);
    s->rhs_evals++;
    return s->p.rhs_events(t_new, st->u_new, st->k[6], st->g, s->p.ctx);
}

/* Stages 2–7 from (s->t, s->u) with k_1 = s->f; the new state at t_new
 * (t + h, or the stop time exactly), each stage's sum in the order of
 * HNW Table II.5.2's row.  Returns the right-hand side's code (0, > 0
 * outside the domain, < 0 failure). */
static int compute_stages(dopri5_state *s, double h, double t_new, stages *st)
{
    const size_t n = s->p.dim;
    const double *u = s->u, *k1 = s->f;
    double *k2 = st->k[1], *k3 = st->k[2], *k4 = st->k[3], *k5 = st->k[4], *k6 = st->k[5];
    double *y = st->y;
    int rc;
    for (size_t i = 0; i < n; i++) y[i] = u[i] + h * (a21 * k1[i]);
    if ((rc = rhs(s, s->t + c2 * h, y, k2)) != 0) return rc;
    for (size_t i = 0; i < n; i++) y[i] = u[i] + h * (a31 * k1[i] + a32 * k2[i]);
    if ((rc = rhs(s, s->t + c3 * h, y, k3)) != 0) return rc;
    for (size_t i = 0; i < n; i++) y[i] = u[i] + h * (a41 * k1[i] + a42 * k2[i] + a43 * k3[i]);
    if ((rc = rhs(s, s->t + c4 * h, y, k4)) != 0) return rc;
    for (size_t i = 0; i < n; i++)
        y[i] = u[i] + h * (a51 * k1[i] + a52 * k2[i] + a53 * k3[i] + a54 * k4[i]);
    if ((rc = rhs(s, s->t + c5 * h, y, k5)) != 0) return rc;
    for (size_t i = 0; i < n; i++)
        y[i] = u[i] + h * (a61 * k1[i] + a62 * k2[i] + a63 * k3[i] + a64 * k4[i] + a65 * k5[i]);
    if ((rc = rhs(s, t_new, y, k6)) != 0) return rc;
    for (size_t i = 0; i < n; i++)
        st->u_new[i] = u[i] + h * (b1 * k1[i] + b3 * k3[i] + b4 * k4[i] + b5 * k5[i] + b6 * k6[i]);
    return end_stage(s, t_new, st);
}

/* The error of the step in the norm of HNW (4.11): the RMS over components
 * of e_i / (atol_i + rtol max(|u_i|, |u_new_i|)). */
static double error_norm(const dopri5_state *s, double h, const stages *st)
{
    const double *k1 = s->f;
    double sum = 0.0;
    for (size_t i = 0; i < s->p.dim; i++) {
        double err = e1 * k1[i] + e3 * st->k[2][i] + e4 * st->k[3][i] + e5 * st->k[4][i] +
                     e6 * st->k[5][i] + e7 * st->k[6][i];
        double scale = s->atol[i] + s->rtol * fmax(fabs(s->u[i]), fabs(st->u_new[i]));
        double r = h * err / scale;
        sum += r * r;
    }
    return sqrt(sum / (double)s->p.dim);
}

/* The dense output of the accepted step (HNW §II.6, DOPRI5's CONTD5),
 * into the slot of the last step. */
static void set_dense(dopri5_state *s, double h, const stages *st)
{
    double(*cont)[LSA_MAX_DIM] = s->dense[s->cur];
    for (size_t i = 0; i < s->p.dim; i++) {
        const double k1 = s->f[i];
        double diff = st->u_new[i] - s->u[i], bspl = h * k1 - diff;
        cont[0][i] = s->u[i];
        cont[1][i] = diff;
        cont[2][i] = bspl;
        cont[3][i] = diff - h * st->k[6][i] - bspl;
        cont[4][i] = h * (d1 * k1 + d3 * st->k[2][i] + d4 * st->k[3][i] + d5 * st->k[4][i] +
                          d6 * st->k[5][i] + d7 * st->k[6][i]);
    }
}

/* The last step becomes the one before the next (its dense output stays
 * in its slot). */
static void keep_previous_dense(dopri5_state *s)
{
    s->have_prev = s->h_step > 0;
    s->t_prev = s->t_old;
    s->h_prev = s->h_step;
    s->cur ^= 1;
}

static double limit_step(const dopri5_state *s, double h)
{
    return s->h_max > 0 ? fmin(h, s->h_max) : h;
}

static double time_scale(const dopri5_state *s)
{
    double T = s->p.time_scale;
    return T > 0 && isfinite(T) ? T : 1.0;
}

/* The first step (HNW §II.4, "Starting step size"): h0 = 0.01 |u|/|f| in
 * the error norm's weights, one Euler step to estimate the second
 * derivative, h = min(100 h0, (0.01 / max(|f'|, |f|))^(1/5)).  Hairer's
 * absolute fallback 1e-6 is in units of the problem's time scale here, and
 * no first step exceeds that scale. */
static double initial_step(dopri5_state *s, double room)
{
    size_t n = s->p.dim;
    double T = time_scale(s), dnf = 0.0, dny = 0.0, sk[LSA_MAX_DIM];
    for (size_t i = 0; i < n; i++) {
        sk[i] = s->atol[i] + s->rtol * fabs(s->u[i]);
        dnf += (s->f[i] / sk[i]) * (s->f[i] / sk[i]);
        dny += (s->u[i] / sk[i]) * (s->u[i] / sk[i]);
    }
    double h = dnf <= 1e-10 || dny <= 1e-10 ? 1e-6 * T : 0.01 * sqrt(dny / dnf);
    double h_cap = fmin(limit_step(s, T), room);
    h = fmin(h, h_cap);
    double y1[LSA_MAX_DIM], f1[LSA_MAX_DIM];
    for (size_t i = 0; i < n; i++) y1[i] = s->u[i] + h * s->f[i];
    if (rhs(s, s->t + h, y1, f1) != 0) return 0.01 * h; /* stay well inside */
    double der2 = 0.0;
    for (size_t i = 0; i < n; i++)
        der2 += ((f1[i] - s->f[i]) / sk[i]) * ((f1[i] - s->f[i]) / sk[i]);
    double der12 = fmax(sqrt(der2) / h, sqrt(dnf));
    double h1 = der12 <= 1e-15 ? fmax(1e-6 * T, 1e-3 * h) : pow(0.01 / der12, 0.2);
    return fmin(fmin(100.0 * h, h1), h_cap);
}

/* The PI controller (HNW vol. II §IV.2; DOPRI5's FAC11 / FACOLD^β): the
 * ratio h / h_new, err^α / err_old^β / safety, within [1/FAC_MAX, 1/FAC_MIN]. */
static double pi_ratio(double err_alpha, double facold_beta)
{
    double fac = err_alpha / facold_beta / SAFETY;
    return fmax(1.0 / FAC_MAX, fmin(1.0 / FAC_MIN, fac));
}

/* After an accepted step of size h with error err (err_root = err^PI_ROOT):
 * the new state, its dense output, the events at its end if the last stage
 * gave them, the next step. */
static void accept(dopri5_state *s, double h, double t_new, double err, double err_root,
                   const stages *st)
{
    double h_new = h / pi_ratio(power17(err_root), s->facold_beta);
    if (s->rejected) h_new = fmin(h_new, h); /* no growth right after a rejection */
    s->facold_beta = err > FACOLD_MIN ? power4(err_root) : s->facold_floor;
    s->rejected = 0;
    keep_previous_dense(s);
    set_dense(s, h, st);
    s->t_old = s->t;
    s->h_step = h;
    s->t = t_new;
    memcpy(s->f_old, s->f, s->p.dim * sizeof *s->f);
    memcpy(s->u, st->u_new, s->p.dim * sizeof *s->u);
    memcpy(s->f, st->k[6], s->p.dim * sizeof *s->f);
    s->have_g_end = st->have_g;
    if (st->have_g) memcpy(s->g_end, st->g, event_count(s) * sizeof *s->g_end);
    s->h = limit_step(s, h_new);
}

static int too_small(const dopri5_state *s, double h)
{
    return 0.1 * h <= fabs(s->t) * DBL_EPSILON || !(h > 0);
}

/* One accepted step from (s->t, s->u), never past t_stop: retried smaller
 * after a failed error test (the PI controller's reduction) or a stage
 * outside the domain.  Returns 0, or -1 (s->error says why). */
static int advance(dopri5_state *s, double t_stop)
{
    if (!s->have_f) {
        int rc = rhs(s, s->t, s->u, s->f);
        if (rc != 0) {
            s->left_domain = rc > 0;
            return failure(s, rc > 0 ? "the state is outside the model's domain"
                                     : "the right-hand side failed");
        }
        s->have_f = 1;
    }
    if (!(s->h > 0)) s->h = initial_step(s, t_stop - s->t);
    stages st;
    int rejections = 0, retried_here = 0;
    for (;;) {
        double h = limit_step(s, s->h), t_new = s->t + h;
        int to_stop = s->t + 1.01 * h >= t_stop; /* DOPRI5: reach it exactly */
        if (to_stop) {
            h = t_stop - s->t;
            t_new = t_stop;
        }
        if (!to_stop && too_small(s, h)) {
            s->left_domain = retried_here;
            return failure(s, "step size too small");
        }
        int rc = compute_stages(s, h, t_new, &st);
        if (rc < 0) return failure(s, "the right-hand side failed");
        if (rc > 0) { /* a stage outside the domain: retry smaller */
            s->rejected = 1;
            s->h = h * DOMAIN_SHRINK;
            retried_here = 1;
            if (++s->domain_retries > MAX_DOMAIN_RETRIES) {
                s->left_domain = 1;
                return failure(s, "stages stay outside the model's domain");
            }
            continue;
        }
        double err = error_norm(s, h, &st), err_root = pow(err, PI_ROOT);
        if (err <= 1.0) {
            double planned = s->h;
            accept(s, h, t_new, err, err_root, &st);
            /* a step cut short by the stop time says little about the next */
            if (to_stop && h < planned) s->h = fmax(s->h, limit_step(s, planned));
            return 0;
        }
        s->rejected = 1;
        s->h = h / fmin(1.0 / FAC_MIN, power17(err_root) / SAFETY);
        if (!(err == err) || ++rejections > MAX_REJECTIONS)
            return failure(s, "error test failed repeatedly");
    }
}

/* ---- dense output ---- */

/* The continuous extension on the step [t0, t0 + h] of coefficients cont. */
static void interpolate_on(const dopri5_state *s, const double (*cont)[LSA_MAX_DIM], double t0,
                           double h, double t, double *u)
{
    double theta = (t - t0) / h, theta1 = 1.0 - theta;
    for (size_t i = 0; i < s->p.dim; i++)
        u[i] = cont[0][i] +
               theta * (cont[1][i] +
                        theta1 * (cont[2][i] + theta * (cont[3][i] + theta1 * cont[4][i])));
}

static void interpolate(const dopri5_state *s, double t, double *u)
{
    interpolate_on(s, (const double(*)[LSA_MAX_DIM])s->dense[s->cur], s->t_old, s->h_step, t, u);
}

/* The state at t in the last step; the ends exactly as computed. */
static void state_at(const dopri5_state *s, double t, double *u)
{
    if (t == s->t)
        memcpy(u, s->u, s->p.dim * sizeof *u);
    else if (t == s->t_old)
        memcpy(u, s->dense[s->cur][0], s->p.dim * sizeof *u);
    else
        interpolate(s, t, u);
}

/* The state at t in the last two steps. */
static void state_at_two(const dopri5_state *s, double t, double *u)
{
    if (t >= s->t_old || !s->have_prev)
        state_at(s, t, u);
    else
        interpolate_on(s, (const double(*)[LSA_MAX_DIM])s->dense[s->cur ^ 1], s->t_prev, s->h_prev,
                       t, u);
}

static int dopri5_dense(void *state, double t, double *u)
{
    dopri5_state *s = state;
    double fuzz = DENSE_FUZZ * DBL_EPSILON * (fabs(s->t) + fabs(s->h_step));
    if (!(t >= s->t_old - fuzz && t <= s->t + fuzz)) return -1;
    if (s->h_step > 0)
        state_at(s, t, u);
    else
        memcpy(u, s->u, s->p.dim * sizeof *u);
    return 0;
}

/* ---- events ---- */

static int events_at(dopri5_state *s, double t, const double *u, double *g)
{
    if (event_count(s) == 0) return 0;
    if (s->p.events(t, u, g, s->p.ctx) < 0) return failure(s, "an event function failed");
    return 0;
}

static int sign_of(double v) { return (v > 0) - (v < 0); }

/* Has event k crossed at a point where it is g, from its sign where the
 * piece starts (0 there: it waits until it is non-zero), in a direction
 * it reports? */
static int crossed(const dopri5_state *s, size_t k, double g)
{
    return s->armed[k] && !(g * s->sign_lo[k] > 0); /* NaN: crossed */
}

static int any_crossed(const dopri5_state *s, const double *g)
{
    for (size_t k = 0; k < s->p.nevents; k++)
        if (crossed(s, k, g[k])) return 1;
    return 0;
}

/* The crossing event whose secant root lies earliest in (lo, hi]. */
static size_t leading_event(const dopri5_state *s, const double *g_lo, const double *g_hi)
{
    size_t lead = 0;
    double best = -1.0;
    for (size_t k = 0; k < s->p.nevents; k++) {
        if (!crossed(s, k, g_hi[k])) continue;
        double frac = g_hi[k] == 0.0 ? 0.0 : fabs(g_hi[k] / (g_hi[k] - g_lo[k]));
        if (frac > best) {
            best = frac;
            lead = k;
        }
    }
    return lead;
}

/* The trial point of the regula falsi on the leading event's values
 * (weighted), at least an ulp or so inside (lo, hi). */
static double secant_point(double lo, double hi, double g_lo, double g_hi)
{
    double t = hi - (hi - lo) * g_hi / (g_hi - g_lo);
    double margin = DBL_EPSILON * fmax(fabs(lo), fabs(hi));
    if (!(t >= lo + margin)) t = lo + margin;
    if (!(t <= hi - margin)) t = hi - margin;
    return t;
}

typedef struct bracket {
    double lo, hi;
    double g_lo[MAX_EVENTS], g_hi[MAX_EVENTS];
} bracket;

static int bracket_done(const bracket *b)
{
    double mid = 0.5 * (b->lo + b->hi);
    return b->hi - b->lo <= 2 * DBL_EPSILON * fmax(fabs(b->lo), fabs(b->hi)) || mid <= b->lo ||
           mid >= b->hi;
}

/* Moves the end of the bracket that t replaces; 1 if that is hi. */
static int narrow(dopri5_state *s, bracket *b, double t, const double *g)
{
    int root_below = any_crossed(s, g); /* the first crossing is in (lo, t] */
    if (root_below)
        b->hi = t;
    else
        b->lo = t;
    memcpy(root_below ? b->g_hi : b->g_lo, g, event_count(s) * sizeof *g);
    return root_below;
}

/* Narrows [lo, hi] around the first crossing (hi crossed, lo not) to a few
 * ulps of t: the Illinois method (the weight of an end retained twice in a
 * row is halved), bisecting when four trials have not halved the bracket. */
static int locate(dopri5_state *s, bracket *b)
{
    double u[LSA_MAX_DIM], g[MAX_EVENTS], w_lo = 1.0, w_hi = 1.0, width = b->hi - b->lo;
    int last = -1, slow = 0;
    for (int i = 0; i < ROOT_ITERATIONS && !bracket_done(b); i++) {
        size_t k = leading_event(s, b->g_lo, b->g_hi);
        double t = slow >= 4 ? 0.5 * (b->lo + b->hi)
                             : secant_point(b->lo, b->hi, w_lo * b->g_lo[k], w_hi * b->g_hi[k]);
        state_at(s, t, u);
        if (events_at(s, t, u, g) != 0) return -1;
        int moved_hi = narrow(s, b, t, g);
        w_lo = moved_hi && last == 1 ? 0.5 * w_lo : 1.0;
        w_hi = !moved_hi && last == 0 ? 0.5 * w_hi : 1.0;
        last = moved_hi;
        if (b->hi - b->lo <= 0.5 * width) {
            width = b->hi - b->lo;
            slow = 0;
        } else {
            slow++;
        }
    }
    return 0;
}

/* New reference signs where the next piece starts, from the values there. */
static void restart_signs(dopri5_state *s, const double *g)
{
    for (size_t k = 0; k < s->p.nevents; k++) {
        s->g_lo[k] = g[k];
        int from = s->sign_lo[k] = sign_of(g[k]);
        s->armed[k] = from != 0 && s->direction[k] * from <= 0; /* 0: both ways */
    }
}

/* ---- extrema of the quantities ---- */

/* The quantities at t on the dense output of the last two steps. */
static int quantities_at(void *ctx, double t, double *m)
{
    dopri5_state *s = ctx;
    double u[LSA_MAX_DIM], g[MAX_EVENTS];
    state_at_two(s, t, u);
    if (s->p.events(t, u, g, s->p.ctx) < 0) return -1;
    memcpy(m, g + s->p.nevents, s->p.nquantities * sizeof *m);
    return 0;
}

/* g's quantities at t (a step's end, the start, a located event) as the
 * next sample of the extrema (extrema.h); -1 if locating one failed. */
static int take_sample(dopri5_state *s, double t, const double *g)
{
    return lsa_extrema_sample(&s->extrema, t, g + s->p.nevents, quantities_at, s);
}

/* ---- a clean re-step to a located event ---- */

/* One step from the start of the last one, (t_old, u_old), of size
 * t_e - t_old, so that the state at the located event t_e is a step's end
 * rather than a value of the interpolant (an error of the method's order,
 * not of the dense output's).  The controller's state is that of the
 * step it replaces.  0 with g the events there, or -1 with nothing
 * changed (a stage outside the domain, a failed error test). */
static int restep_to(dopri5_state *s, double t_e, double *g)
{
    if (!(t_e > s->t_old && t_e < s->t)) return -1;
    const size_t n = s->p.dim;
    double t_end = s->t, u_end[LSA_MAX_DIM], f_end[LSA_MAX_DIM];
    memcpy(u_end, s->u, n * sizeof *u_end);
    memcpy(f_end, s->f, n * sizeof *f_end);
    s->t = s->t_old;
    memcpy(s->u, s->dense[s->cur][0], n * sizeof *s->u);
    memcpy(s->f, s->f_old, n * sizeof *s->f);
    double h = t_e - s->t_old;
    stages st;
    if (compute_stages(s, h, t_e, &st) != 0 || !(error_norm(s, h, &st) <= 1.0) ||
        (!st.have_g && events_at(s, t_e, st.u_new, st.g) != 0)) {
        s->t = t_end;
        memcpy(s->u, u_end, n * sizeof *s->u);
        memcpy(s->f, f_end, n * sizeof *s->f);
        return -1;
    }
    set_dense(s, h, &st);
    s->h_step = h;
    s->t = t_e;
    memcpy(s->u, st.u_new, n * sizeof *s->u);
    memcpy(s->f, st.k[6], n * sizeof *s->f);
    memcpy(g, st.g, event_count(s) * sizeof *g);
    return 0;
}

/* ---- one call: the next piece of the current step ---- */

static void deliver(const dopri5_state *s, double t_at, double *t, double *u)
{
    *t = t_at;
    state_at(s, t_at, u);
}

/* The piece (t_report, t_end] of the current step: up to its first event,
 * or to its end. */
static lsa_step_result next_piece(dopri5_state *s, double t_end, int at_stop, double *t, double *u)
{
    s->t_piece = s->t_report;
    if (s->p.nevents > 0 && any_crossed(s, s->g_end)) {
        bracket b = {.lo = s->t_report, .hi = t_end};
        memcpy(b.g_lo, s->g_lo, event_count(s) * sizeof *b.g_lo);
        memcpy(b.g_hi, s->g_end, event_count(s) * sizeof *b.g_hi);
        if (locate(s, &b) != 0) return LSA_STEP_FAILED;
        for (size_t k = 0; k < s->p.nevents; k++)
            s->fired[k] = crossed(s, k, b.g_hi[k]) ? -s->sign_lo[k] : 0;
        restart_signs(s, b.g_hi); /* the crossed side, whatever the re-step's values */
        double g_at[MAX_EVENTS];
        const double *g = b.g_hi;
        if (restep_to(s, b.hi, g_at) == 0) { /* the step now ends at the event */
            s->pending = 0;
            g = g_at;
        }
        s->t_report = b.hi;
        if (take_sample(s, b.hi, g) != 0) return LSA_STEP_FAILED;
        deliver(s, b.hi, t, u);
        return LSA_STEP_EVENT;
    }
    restart_signs(s, s->g_end);
    s->pending = 0;
    s->t_report = t_end;
    if (take_sample(s, t_end, s->g_end) != 0) return LSA_STEP_FAILED;
    deliver(s, t_end, t, u);
    return at_stop ? LSA_STEP_STOP : LSA_STEP_OK;
}

/* The stop time moved inside the step whose rest is pending: the step
 * ends there, on its dense output (which stays that of the whole step;
 * the next step starts from it anew). */
static void truncate_step(dopri5_state *s, double t_stop)
{
    double u[LSA_MAX_DIM];
    interpolate(s, t_stop, u);
    memcpy(s->u, u, s->p.dim * sizeof *u);
    s->t = t_stop;
    s->have_f = 0;
}

static lsa_step_result dopri5_step(void *state, double t_stop, double *t, double *u)
{
    dopri5_state *s = state;
    s->left_domain = 0;
    lsa_extrema_clear(&s->extrema);
    double now = s->pending ? s->t_report : s->t;
    if (t_stop <= now) { /* already there: no step */
        s->t_piece = now;
        deliver(s, now, t, u);
        return LSA_STEP_STOP;
    }
    if (!s->pending) {
        if (!s->have_g) { /* the events where the integration starts */
            if (events_at(s, s->t, s->u, s->g_lo) != 0 || take_sample(s, s->t, s->g_lo) != 0)
                return LSA_STEP_FAILED;
            restart_signs(s, s->g_lo);
            s->have_g = 1;
        }
        if (advance(s, t_stop) != 0) return LSA_STEP_FAILED;
        if (!s->have_g_end && events_at(s, s->t, s->u, s->g_end) != 0) return LSA_STEP_FAILED;
        s->t_report = s->t_old;
        s->pending = 1;
    } else if (t_stop < s->t) {
        truncate_step(s, t_stop);
        state_at(s, t_stop, u);
        if (events_at(s, t_stop, u, s->g_end) != 0) return LSA_STEP_FAILED;
    }
    return next_piece(s, s->t, s->t == t_stop, t, u);
}

static const int *dopri5_events(const void *state)
{
    const dopri5_state *s = state;
    return s->fired;
}

static int dopri5_set_max_step(void *state, double h_max)
{
    dopri5_state *s = state;
    s->h_max = h_max > 0 ? h_max : 0.0;
    return 0;
}

static double dopri5_step_start(const void *state)
{
    const dopri5_state *s = state;
    return s->t_piece;
}

static double dopri5_last_step(const void *state)
{
    const dopri5_state *s = state;
    return s->h_step;
}

static long dopri5_rhs_evals(const void *state)
{
    const dopri5_state *s = state;
    return s->rhs_evals;
}

static const char *dopri5_error(const void *state)
{
    const dopri5_state *s = state;
    return s->error;
}

static int dopri5_left_domain(const void *state)
{
    const dopri5_state *s = state;
    return s->left_domain;
}

static size_t dopri5_extrema(const void *state, const double **rows)
{
    const dopri5_state *s = state;
    return lsa_extrema_found(&s->extrema, rows);
}

const lsa_integrator_type lsa_integrator_dopri5_type = {
    .name = "dopri5",
    .alloc = dopri5_alloc,
    .free = dopri5_free,
    .start = dopri5_start,
    .step = dopri5_step,
    .events = dopri5_events,
    .set_max_step = dopri5_set_max_step,
    .dense = dopri5_dense,
    .step_start = dopri5_step_start,
    .last_step = dopri5_last_step,
    .rhs_evals = dopri5_rhs_evals,
    .error = dopri5_error,
    .left_domain = dopri5_left_domain,
    .locates_extrema = 1,
    .extrema = dopri5_extrema,
};
const lsa_integrator_type *const lsa_integrator_dopri5 = &lsa_integrator_dopri5_type;
