/* floor_table_a1.c — the floor of a Table A1 simulation (bench/README.md,
 * "The floor"): a plain Dormand–Prince 5(4) loop, hand-written for the
 * five components of models/cook2022-table-a1.yaml — hill_muscle loading
 * motor, linear_motor unlatching motor, exponential_spring with mass,
 * rounded_latch, point_mass — with their equations inlined, on plain
 * arrays, for the same phases, events and extrema as lamsa:
 *
 *   loading (docs/model.md §2): the root of F_lm(∞, -y, 0) = F_sp(y), eq. (1);
 *   unlatching (§3): eq. (2) with μ = 0 on (x, ẋ, W_um), until N_y = 0;
 *   spring actuation (§4): eq. (5) until F_sp = 0;
 *   direct actuation (§5): eq. (6) until the muscle leaves its range;
 *
 * with the metrics of §7, extrema located on the dense output.  The
 * integrator is DOPRI5 as docs/solver.md describes lamsa's `dopri5` backend
 * (Hairer, Nørsett & Wanner, Solving ODEs I, §II.4–II.6: FSAL, RMS error
 * norm, PI controller, their initial step, order-4 dense output).  It
 * computes what lamsa computes for this one system, so instructions per
 * simulation of lamsa over this program measure what lamsa's generality
 * costs.  Its own results are checked against lamsa's, run through the C
 * API (<lamsa/model.h>) on the same model file: exit status 1 if a metric
 * differs by more than --max-rel (default 1e-9) relative.
 *
 * The parameters come from the model file through the C API; a model with
 * other components, or with the features this program leaves out
 * (friction, v0, a runway, a lever, latching limits, braking or a reduced
 * voltage), is refused (exit 2), and so is a run that meets an event the
 * program does not continue from (the latch at rest, its edge or steep
 * part, a slack spring in contact, a motor force ending inside its range):
 * status "unsupported", exit 1.  Not one of lamsa's tests of physics: a
 * benchmark baseline that must agree with lamsa for the ratio to mean
 * anything. */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <lamsa/lamsa.h>
#include <lamsa/model.h>

#ifndef LAMSA_BENCH_MODEL
#define LAMSA_BENCH_MODEL "models/cook2022-table-a1.yaml"
#endif
#ifndef LAMSA_BENCH_PLUGIN_DIR
#define LAMSA_BENCH_PLUGIN_DIR "plugins"
#endif

/* The phases' integration loop is inlined into each phase, so that its
 * right-hand side is a direct, inlined call. */
#define INLINE static inline __attribute__((always_inline))
/* The simulations stay functions of their own: callgrind counts them by
 * name (bench/callgrind-count.sh). */
#define COUNTED __attribute__((noinline))

/* ---- the system ---- */

typedef struct table_a1 {
    /* loading motor, hill_muscle (model.md §6.1) */
    double lm_f_max, lm_v_max, lm_l_opt, lm_l_initial, lm_r_act, lm_a, lm_b, lm_s;
    /* unlatching motor, linear_motor (§6.1) */
    double um_f_max, um_v_max, um_range;
    /* spring, exponential_spring (§6.2) */
    double k0, l_c, sp_f_max, sp_mass;
    /* latch, rounded_latch (§6.3), and load, point_mass (§6.4) */
    double radius, m_latch, m_load;
    double rtol, atol;
} table_a1;

/* hill_muscle, model.md §6.1: F_max exp(-|(L^b - 1)/s|^a) (1 - v)/(1 + 4v)
 * min(r_act t, 1), v = |ẋ|/v_max, L = (L_initial - x)/L_opt, non-zero for
 * 0.7 ≤ L ≤ 1.3 only; t = ∞ is the relaxed (fully active) muscle. */
INLINE double hill_force(const table_a1 *p, double t, double x, double xdot)
{
    if (x < p->lm_l_initial - 1.3 * p->lm_l_opt || x > p->lm_l_initial - 0.7 * p->lm_l_opt)
        return 0.0;
    double l = (p->lm_l_initial - x) / p->lm_l_opt;
    double fl = exp(-pow(fabs((pow(l, p->lm_b) - 1.0) / p->lm_s), p->lm_a));
    double v = fabs(xdot) / p->lm_v_max;
    double act = isinf(t) || isinf(p->lm_r_act) ? 1.0 : fmin(p->lm_r_act * t, 1.0);
    return fmax(p->lm_f_max * fl * (1.0 - v) / (1.0 + 4.0 * v) * act, 0.0);
}

/* hill_muscle's range, the short end of its window (model.md §6.1). */
static double hill_range(const table_a1 *p) { return p->lm_l_initial - 0.7 * p->lm_l_opt; }

/* linear_motor, model.md §6.1: F_max (1 - ẋ/v_max) for |x| ≤ range, else
 * 0, clipped at 0 (no braking, full voltage). */
INLINE double linear_motor_force(const table_a1 *p, double x, double xdot)
{
    if (fabs(x) > p->um_range) return 0.0;
    return fmax(p->um_f_max * (1.0 - xdot / p->um_v_max), 0.0);
}

/* exponential_spring, model.md §6.2: min(l_c k0 (e^(-y/l_c) - 1), F_max). */
INLINE double spring_force(const table_a1 *p, double y)
{
    return fmin(p->l_c * p->k0 * expm1(-y / p->l_c), p->sp_f_max);
}

/* ---- right-hand sides of the three integrated phases ---- */

enum { NMAX = 3 }; /* unlatching: x, ẋ, W_um; actuation: y, ẏ */

typedef enum { PH_CONTACT, PH_SPRING, PH_DIRECT } phase_kind;

/* What a right-hand side evaluation also gives: the load's ẏ and ÿ, the
 * phase's terminal event function (it ends where g falls to 0), the force
 * driving the load and the unlatching motor's force; in unlatching also
 * the latch's slope. */
typedef struct obs {
    double ydot, yddot, g, force, f_um, slope;
} obs;

typedef struct sim {
    const table_a1 *p;
    double y0;    /* loaded displacement                      */
    double m_eff; /* m_load + m_spring/3 (model.md §1)        */
    double range; /* direct: the muscle's range               */
    long rhs_evals, steps;
} sim;

/* Unlatching, model.md §3, eq. (2) with μ = 0 and s = +1; u = (x, ẋ, W_um).
 * The rounded latch y_L = R(1 - sqrt(1 - x²/R²)) for 0 ≤ x < R, flat
 * before (model.md §6.3), in lamsa_circle_shape's cancellation-free form. */
INLINE int contact_rhs(sim *s, double t, const double *u, double *f, obs *o)
{
    (void)t;
    const table_a1 *p = s->p;
    double x = u[0], xdot = u[1], R = p->radius, height = 0.0, slope = 0.0, curv = 0.0;
    if (x >= 0.0) {
        if (!(x < R)) return 1; /* past the edge: outside the domain */
        double d2 = (R - x) * (R + x), d = sqrt(d2);
        height = x * x / (R + d);
        slope = x / d;
        curv = R * R / (d2 * d);
    }
    double F = spring_force(p, s->y0 + height); /* y = y0 + y_L(x) - y_L(0), eq. (3) */
    double F_um = linear_motor_force(p, x, xdot), m = s->m_eff;
    double xddot = (F_um + slope * F - xdot * xdot * m * slope * curv) /
                   (p->m_latch + m * slope * slope);   /* eq. (2) */
    double yddot = curv * xdot * xdot + slope * xddot; /* eq. (3) */
    f[0] = xdot;
    f[1] = xddot;
    f[2] = F_um * xdot; /* W_um = ∫ F_um dx (model.md §7) */
    *o = (obs){slope * xdot, yddot, F - m * yddot /* N_y, eq. (4) */, F, F_um, slope};
    return 0;
}

/* Spring actuation, model.md §4, eq. (5): ÿ = F_sp(y)/m_eff; u = (y, ẏ). */
INLINE int spring_rhs(sim *s, double t, const double *u, double *f, obs *o)
{
    (void)t;
    double F = spring_force(s->p, u[0]);
    f[0] = u[1];
    f[1] = F / s->m_eff;
    *o = (obs){u[1], f[1], F /* take-off: F_sp = 0 */, F, 0.0, 0.0};
    return 0;
}

/* Direct actuation, model.md §5, eq. (6): ÿ = F_lm(t, y, ẏ)/m_load, the
 * muscle evaluated at min(y, range) (docs/solver.md: continuous for the
 * stages that overshoot the range event). */
INLINE int direct_rhs(sim *s, double t, const double *u, double *f, obs *o)
{
    double F = hill_force(s->p, t, fmin(u[0], s->range), u[1]);
    f[0] = u[1];
    f[1] = F / s->p->m_load;
    *o = (obs){u[1], f[1], s->range - u[0] /* take-off at the range */, F, 0.0, 0.0};
    return 0;
}

INLINE int rhs(phase_kind k, sim *s, double t, const double *u, double *f, obs *o)
{
    s->rhs_evals++;
    switch (k) {
    case PH_CONTACT: return contact_rhs(s, t, u, f, o);
    case PH_SPRING: return spring_rhs(s, t, u, f, o);
    default: return direct_rhs(s, t, u, f, o);
    }
}

/* ---- Dormand–Prince 5(4), HNW Table II.5.2, and DOPRI5's dense output ---- */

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
static const double d1 = -12715105075.0 / 11282082432.0, d3 = 87487479700.0 / 32700410799.0,
                    d4 = -10690763975.0 / 1880347072.0, d5 = 701980252875.0 / 199316789632.0,
                    d6 = -1453857185.0 / 822651844.0, d7 = 69997945.0 / 29380423.0;

/* DOPRI5's controller constants (HNW §II.4, vol. II §IV.2). */
#define SAFETY 0.9
#define FAC_MIN 0.2
#define FAC_MAX 10.0
#define PI_BETA 0.04
#define PI_ALPHA (0.2 - 0.75 * PI_BETA)
#define MAX_REJECTIONS 40
#define MAX_DOMAIN_RETRIES 12

/* One accepted step [t0, t0 + h] and its dense output. */
typedef struct dense {
    double t0, h, cont[5][NMAX];
    double f0[NMAX]; /* f(t0): a re-step's first stage */
} dense;

typedef struct dp5 {
    int n;
    double rtol, atol[NMAX];
    double t, u[NMAX], f[NMAX]; /* the last accepted state, f(t, u) (FSAL) */
    obs o;                      /* what f's evaluation gave                */
    double h, facold;
    int rejected, domain_retries;
    dense step[2]; /* the last two accepted steps; cur indexes the last */
    int cur;
} dp5;

INLINE void dense_at(const dense *d, int n, double t, double *u)
{
    double th = (t - d->t0) / d->h, th1 = 1.0 - th;
    for (int i = 0; i < n; i++)
        u[i] = d->cont[0][i] +
               th * (d->cont[1][i] +
                     th1 * (d->cont[2][i] + th * (d->cont[3][i] + th1 * d->cont[4][i])));
}

/* The state at t in the last two steps. */
INLINE void state_at(const dp5 *s, double t, double *u)
{
    const dense *last = &s->step[s->cur], *before = &s->step[!s->cur];
    dense_at(t < last->t0 ? before : last, s->n, t, u);
}

/* HNW §II.4's starting step, its absolute fallback in units of the phase's
 * time scale T (as lamsa's dopri5). */
INLINE double initial_step(phase_kind k, sim *sm, dp5 *s, double T, double room)
{
    double dnf = 0.0, dny = 0.0, sk[NMAX], y1[NMAX], f1[NMAX];
    obs o;
    for (int i = 0; i < s->n; i++) {
        sk[i] = s->atol[i] + s->rtol * fabs(s->u[i]);
        dnf += (s->f[i] / sk[i]) * (s->f[i] / sk[i]);
        dny += (s->u[i] / sk[i]) * (s->u[i] / sk[i]);
    }
    double h = dnf <= 1e-10 || dny <= 1e-10 ? 1e-6 * T : 0.01 * sqrt(dny / dnf);
    double cap = fmin(T, room);
    h = fmin(h, cap);
    for (int i = 0; i < s->n; i++) y1[i] = s->u[i] + h * s->f[i];
    if (rhs(k, sm, s->t + h, y1, f1, &o) != 0) return 0.01 * h;
    double der2 = 0.0;
    for (int i = 0; i < s->n; i++)
        der2 += ((f1[i] - s->f[i]) / sk[i]) * ((f1[i] - s->f[i]) / sk[i]);
    double der12 = fmax(sqrt(der2) / h, sqrt(dnf));
    double h1 = der12 <= 1e-15 ? fmax(1e-6 * T, 1e-3 * h) : pow(0.01 / der12, 0.2);
    return fmin(fmin(100.0 * h, h1), cap);
}

/* The stages of a trial step of size h from (s->t, s->u, k1 = s->f): the
 * new state, k2..k7 (k7 = f there, FSAL) and its evaluation; the error
 * norm, the RMS of e_i / (atol_i + rtol max(|u_i|, |u_new_i|)).  0, or 1
 * for a stage outside the domain. */
typedef struct trial {
    double k[7][NMAX], y_new[NMAX], err;
    obs o;
} trial;

INLINE int dp5_trial(phase_kind k, sim *sm, const dp5 *s, double h, double t_new, trial *tr)
{
    double y[NMAX];
    const double *k1 = s->f, *u = s->u;
    double *k2 = tr->k[1], *k3 = tr->k[2], *k4 = tr->k[3], *k5 = tr->k[4], *k6 = tr->k[5],
           *k7 = tr->k[6];
    const int n = s->n;
    for (int i = 0; i < n; i++) y[i] = u[i] + h * a21 * k1[i];
    if (rhs(k, sm, s->t + c2 * h, y, k2, &tr->o) != 0) return 1;
    for (int i = 0; i < n; i++) y[i] = u[i] + h * (a31 * k1[i] + a32 * k2[i]);
    if (rhs(k, sm, s->t + c3 * h, y, k3, &tr->o) != 0) return 1;
    for (int i = 0; i < n; i++) y[i] = u[i] + h * (a41 * k1[i] + a42 * k2[i] + a43 * k3[i]);
    if (rhs(k, sm, s->t + c4 * h, y, k4, &tr->o) != 0) return 1;
    for (int i = 0; i < n; i++)
        y[i] = u[i] + h * (a51 * k1[i] + a52 * k2[i] + a53 * k3[i] + a54 * k4[i]);
    if (rhs(k, sm, s->t + c5 * h, y, k5, &tr->o) != 0) return 1;
    for (int i = 0; i < n; i++)
        y[i] = u[i] + h * (a61 * k1[i] + a62 * k2[i] + a63 * k3[i] + a64 * k4[i] + a65 * k5[i]);
    if (rhs(k, sm, t_new, y, k6, &tr->o) != 0) return 1;
    for (int i = 0; i < n; i++)
        tr->y_new[i] = u[i] + h * (b1 * k1[i] + b3 * k3[i] + b4 * k4[i] + b5 * k5[i] + b6 * k6[i]);
    if (rhs(k, sm, t_new, tr->y_new, k7, &tr->o) != 0) return 1;
    double sum = 0.0;
    for (int i = 0; i < n; i++) {
        double e =
            h * (e1 * k1[i] + e3 * k3[i] + e4 * k4[i] + e5 * k5[i] + e6 * k6[i] + e7 * k7[i]);
        double r = e / (s->atol[i] + s->rtol * fmax(fabs(u[i]), fabs(tr->y_new[i])));
        sum += r * r;
    }
    tr->err = sqrt(sum / n);
    return 0;
}

/* Accepts trial tr of size h: its dense output, then (t_new, y_new, k7). */
INLINE void dp5_accept(sim *sm, dp5 *s, double h, double t_new, const trial *tr)
{
    const double *k1 = s->f;
    const double(*kk)[NMAX] = tr->k;
    s->cur = !s->cur;
    dense *d = &s->step[s->cur];
    d->t0 = s->t;
    d->h = h;
    for (int i = 0; i < s->n; i++) {
        double diff = tr->y_new[i] - s->u[i], bspl = h * k1[i] - diff;
        d->cont[0][i] = s->u[i];
        d->cont[1][i] = diff;
        d->cont[2][i] = bspl;
        d->cont[3][i] = diff - h * kk[6][i] - bspl;
        d->cont[4][i] = h * (d1 * k1[i] + d3 * kk[2][i] + d4 * kk[3][i] + d5 * kk[4][i] +
                             d6 * kk[5][i] + d7 * kk[6][i]);
        d->f0[i] = k1[i];
    }
    s->t = t_new;
    memcpy(s->u, tr->y_new, sizeof tr->y_new);
    memcpy(s->f, kk[6], sizeof kk[6]);
    s->o = tr->o;
    sm->steps++;
}

/* One accepted step from (s->t, s->u), ending exactly at t_stop if it gets
 * within 1.01 h of it.  0, or -1 (step too small, too many rejections). */
INLINE int dp5_step(phase_kind k, sim *sm, dp5 *s, double t_stop)
{
    trial tr;
    for (int rejections = 0;;) {
        double h = s->h, t_new = s->t + h;
        int to_stop = s->t + 1.01 * h >= t_stop;
        if (to_stop) {
            h = t_stop - s->t;
            t_new = t_stop;
        } else if (0.1 * h <= fabs(s->t) * DBL_EPSILON || !(h > 0)) {
            return -1;
        }
        if (dp5_trial(k, sm, s, h, t_new, &tr) != 0) { /* outside: four times smaller */
            s->rejected = 1;
            s->h = 0.25 * h;
            if (++s->domain_retries > MAX_DOMAIN_RETRIES) return -1;
            continue;
        }
        double err = tr.err;
        if (!(err <= 1.0)) {
            s->rejected = 1;
            s->h = h / fmin(1.0 / FAC_MIN, pow(err, PI_ALPHA) / SAFETY);
            if (!(err == err) || ++rejections > MAX_REJECTIONS) return -1;
            continue;
        }
        /* accepted: PI controller, dense output, FSAL */
        double fac = fmax(1.0 / FAC_MAX, fmin(1.0 / FAC_MIN, pow(err, PI_ALPHA) /
                                                                 pow(s->facold, PI_BETA) / SAFETY));
        double h_next = h / fac, planned = s->h;
        if (s->rejected) h_next = fmin(h_next, h);
        s->facold = fmax(err, 1e-4);
        s->rejected = 0;
        dp5_accept(sm, s, h, t_new, &tr);
        s->h = h_next;
        if (to_stop && h < planned) s->h = fmax(s->h, planned);
        return 0;
    }
}

/* A clean re-step to the located event t_e, as lamsa's dopri5 does: one
 * step from the start of the last, of size t_e - t0, so that the end state
 * is a step's end, not a value of the interpolant.  1 with (u, o) the
 * state and evaluation there; 0 (nothing changed) where a stage leaves the
 * domain or the error test fails. */
INLINE int dp5_restep(phase_kind k, sim *sm, dp5 *s, double t_e, double *u, obs *o)
{
    const dense *d = &s->step[s->cur];
    if (!(t_e > d->t0 && t_e < s->t)) return 0;
    dp5 back = *s;
    back.t = d->t0;
    memcpy(back.u, d->cont[0], sizeof back.u);
    memcpy(back.f, d->f0, sizeof back.f);
    trial tr;
    if (dp5_trial(k, sm, &back, t_e - d->t0, t_e, &tr) != 0 || !(tr.err <= 1.0)) return 0;
    memcpy(u, tr.y_new, sizeof tr.y_new);
    *o = tr.o;
    return 1;
}

/* ---- extrema and events on the dense output ---- */

enum { TR_V, TR_A, TR_P, TR_F_UM, TR_COUNT }; /* KE_max = m v_max²/2 */

/* The tracked quantities of an evaluation (model.md §7): |ẏ|, |ÿ|,
 * |m_load ÿ ẏ|, and -F_um (so that every one is a maximum). */
INLINE void tracked(const sim *s, const obs *o, double *m)
{
    m[TR_V] = fabs(o->ydot);
    m[TR_A] = fabs(o->yddot);
    m[TR_P] = fabs(s->p->m_load * o->yddot * o->ydot);
    m[TR_F_UM] = -o->f_um;
}

typedef struct extrema {
    double value[TR_COUNT]; /* largest so far */
} extrema;

INLINE void keep(extrema *ex, const double *m, int count)
{
    for (int j = 0; j < count; j++)
        if (m[j] > ex->value[j]) ex->value[j] = m[j];
}

/* Tracked quantity j at t on the dense output (one evaluation). */
INLINE double tracked_at(phase_kind k, sim *sm, const dp5 *s, int j, double t)
{
    double u[NMAX], f[NMAX], m[TR_COUNT];
    obs o;
    state_at(s, t, u);
    if (rhs(k, sm, t, u, f, &o) != 0) return -INFINITY;
    tracked(sm, &o, m);
    return m[j];
}

/* The largest value of tracked quantity j on [a, b] (inside the last two
 * steps): Brent's minimisation (golden section and parabolic steps;
 * Brent 1973, ch. 5) of -M to a relative 1e-8 in t (the value's error is
 * the square of it). */
INLINE double maximise(phase_kind k, sim *sm, const dp5 *s, int j, double a, double b)
{
    const double golden = 0.3819660112501051, tol_rel = 1e-8;
    double x = a + golden * (b - a), w = x, v = x, e = 0.0, d = 0.0;
    double fx = -tracked_at(k, sm, s, j, x), fw = fx, fv = fx;
    for (int it = 0; it < 100; it++) {
        double m = 0.5 * (a + b), tol = tol_rel * fabs(x) + 1e-300, tol2 = 2.0 * tol;
        if (fabs(x - m) <= tol2 - 0.5 * (b - a)) break;
        int golden_step = 1;
        if (fabs(e) > tol) { /* try a parabola through x, w, v */
            double r = (x - w) * (fx - fv), q = (x - v) * (fx - fw), pp = (x - v) * q - (x - w) * r;
            q = 2.0 * (q - r);
            if (q > 0) pp = -pp;
            q = fabs(q);
            if (fabs(pp) < fabs(0.5 * q * e) && pp > q * (a - x) && pp < q * (b - x)) {
                e = d;
                d = pp / q;
                double uu = x + d;
                if (uu - a < tol2 || b - uu < tol2) d = x < m ? tol : -tol;
                golden_step = 0;
            }
        }
        if (golden_step) {
            e = (x < m ? b : a) - x;
            d = golden * e;
        }
        double uu = x + (fabs(d) >= tol ? d : d > 0 ? tol : -tol);
        double fu = -tracked_at(k, sm, s, j, uu);
        if (fu <= fx) {
            if (uu < x)
                b = x;
            else
                a = x;
            v = w, fv = fw, w = x, fw = fx, x = uu, fx = fu;
        } else {
            if (uu < x)
                a = uu;
            else
                b = uu;
            if (fu <= fw || w == x) {
                v = w, fv = fw, w = uu, fw = fu;
            } else if (fu <= fv || v == x || v == w) {
                v = uu, fv = fu;
            }
        }
    }
    return -fx;
}

/* The first zero of the event function in the last step (g > 0 at its
 * start, <= 0 at its end) by the Illinois method to a few ulps of t; the
 * time on the crossed side, its state and evaluation. */
INLINE double locate_event(phase_kind k, sim *sm, const dp5 *s, double g_lo, double *u, obs *o)
{
    const dense *d = &s->step[s->cur];
    double lo = d->t0, hi = s->t, g_hi = s->o.g, f[NMAX];
    int last = 0;
    memcpy(u, s->u, sizeof s->u);
    *o = s->o;
    for (int it = 0; it < 200 && hi - lo > 2 * DBL_EPSILON * fabs(hi); it++) {
        double t = hi - (hi - lo) * g_hi / (g_hi - g_lo), margin = DBL_EPSILON * fabs(hi);
        if (!(t > lo + margin)) t = lo + margin;
        if (!(t < hi - margin)) t = hi - margin;
        double ut[NMAX];
        obs ot;
        dense_at(d, s->n, t, ut);
        if (rhs(k, sm, t, ut, f, &ot) != 0) ot.g = -1.0;
        if (ot.g <= 0) { /* crossed in (lo, t] */
            hi = t, g_hi = ot.g;
            memcpy(u, ut, sizeof ut);
            *o = ot;
            if (last == 1) g_lo *= 0.5;
            last = 1;
        } else {
            lo = t, g_lo = ot.g;
            if (last == -1) g_hi *= 0.5;
            last = -1;
        }
    }
    return hi;
}

/* ---- one phase ---- */

typedef struct phase_end {
    double t, u[NMAX];
    obs o;
    const char *unsupported; /* an end this program does not continue from */
} phase_end;

/* Integrates phase k from (t0, u0) until its event function falls to 0:
 * stop time t_stop (a breakpoint, model.md §7), horizon t_max, time scale
 * T.  Extrema: a tracked quantity larger at a step end than at the ends
 * before and after it has its maximum in those two steps, found there on
 * the dense output; the phase's start and end are candidates too. */
INLINE int run_phase(phase_kind k, sim *sm, int n, const double *atol, double t0, const double *u0,
                     double t_stop, double t_max, double T, extrema *ex, phase_end *end)
{
    const int ntrack = k == PH_CONTACT ? TR_COUNT : TR_F_UM;
    dp5 s;
    s.n = n;
    s.rtol = sm->p->rtol;
    memcpy(s.atol, atol, sizeof s.atol);
    s.t = t0;
    memcpy(s.u, u0, sizeof s.u);
    s.facold = 1e-4;
    s.rejected = s.domain_retries = 0;
    s.cur = 0;
    s.step[0].t0 = s.step[1].t0 = t0;
    s.step[0].h = s.step[1].h = 0.0;
    if (rhs(k, sm, t0, s.u, s.f, &s.o) != 0) return -1;
    double before[TR_COUNT], at[TR_COUNT], next[TR_COUNT], t_before = t0;
    tracked(sm, &s.o, at);
    keep(ex, at, ntrack);
    for (int j = 0; j < TR_COUNT; j++) before[j] = INFINITY; /* no peak at the start */
    double fastest2 = 0.0;                                   /* sliding speed², unlatching */
    s.h = initial_step(k, sm, &s, T, fmin(t_stop, t_max) - t0);
    end->unsupported = NULL;
    for (;;) {
        double g_lo = s.o.g, stop = fmin(t_stop, t_max);
        if (dp5_step(k, sm, &s, stop) != 0) return -1;
        int ended = s.o.g <= 0;
        if (ended) {
            end->t = locate_event(k, sm, &s, g_lo, end->u, &end->o);
            dp5_restep(k, sm, &s, end->t, end->u, &end->o);
            tracked(sm, &end->o, next);
        } else {
            tracked(sm, &s.o, next);
        }
        for (int j = 0; j < ntrack; j++)
            if (at[j] > before[j] && at[j] >= next[j]) {
                double peak = maximise(k, sm, &s, j, t_before, ended ? end->t : s.t);
                if (peak > ex->value[j]) ex->value[j] = peak;
            }
        if (ended) {
            if (k == PH_CONTACT) /* N_y = 0: the free acceleration (docs/solver.md) */
                end->o.yddot = end->o.force / sm->m_eff;
            tracked(sm, &end->o, next);
            keep(ex, next, ntrack);
            return 0;
        }
        /* the events lamsa watches that this program does not follow */
        if (k == PH_CONTACT) {
            double speed2 = s.f[0] * s.f[0] + s.o.ydot * s.o.ydot; /* ẋ² + ẏ² */
            fastest2 = fmax(fastest2, speed2);
            if (fabs(s.o.slope) > 1.0) end->unsupported = "the latch turned steep (|y_L'| > 1)";
            if (!(s.o.force > 0)) end->unsupported = "the spring went slack in contact";
            if (!(speed2 > 1e-18 * fastest2)) end->unsupported = "the latch came to rest";
        } else if (k == PH_DIRECT && !(s.o.force > 0)) {
            end->unsupported = "the motor force ended inside its range";
        }
        if (end->unsupported) return 0;
        t_before = s.step[s.cur].t0;
        memcpy(before, at, sizeof at);
        memcpy(at, next, sizeof at);
        if (s.t >= t_max) {
            end->unsupported = "no take-off within the horizon";
            return 0;
        }
        if (s.t >= t_stop) { /* a breakpoint: a candidate, then on */
            keep(ex, at, ntrack);
            t_stop = INFINITY;
        }
    }
}

/* ---- the two simulations ---- */

enum {
    M_Y0,
    M_T_L,
    M_Y_UNLATCH,
    M_T_TO,
    M_V_TO,
    M_V_MAX,
    M_A_MAX,
    M_KE_MAX,
    M_P_MAX,
    M_F_UM_MIN,
    M_W_UM,
    M_E_SPRING,
    M_W_FRICTION,
    M_COUNT
};
static const char *const metric_names[M_COUNT] = {
    "y0",     "t_L",   "y_unlatch", "t_to", "v_to",     "v_max",     "a_max",
    "KE_max", "P_max", "F_um_min",  "W_um", "E_spring", "W_friction"};
#define DIRECT_METRICS                                                                             \
    ((1u << M_T_TO) | (1u << M_V_TO) | (1u << M_V_MAX) | (1u << M_A_MAX) | (1u << M_KE_MAX) |      \
     (1u << M_P_MAX))
#define LAMSA_METRICS ((1u << M_COUNT) - 1u)

typedef struct result {
    double value[M_COUNT];
    const char *failed; /* NULL: ok */
    long rhs_evals, steps;
} result;

static void take_off(const sim *s, const extrema *ex, const phase_end *end, result *r)
{
    r->value[M_T_TO] = end->t;
    r->value[M_V_TO] = end->o.ydot;
    r->value[M_V_MAX] = ex->value[TR_V];
    r->value[M_A_MAX] = ex->value[TR_A];
    r->value[M_KE_MAX] = 0.5 * s->p->m_load * ex->value[TR_V] * ex->value[TR_V];
    r->value[M_P_MAX] = ex->value[TR_P];
}

/* Loading, model.md §2: the root of F_lm(∞, -y, 0) - F_sp(y) in
 * [-bound, 0), bound = min(spring range, motor range), by the Illinois
 * method to a few ulps; -bound if there is none. */
static double loaded_displacement(const table_a1 *p)
{
    double bound = fmin(p->l_c * log1p(p->sp_f_max / (p->l_c * p->k0)), hill_range(p));
    double lo = -bound, hi = -1e-12 * bound; /* g(lo) < 0 < g(hi) */
    double g_lo = hill_force(p, INFINITY, -lo, 0.0) - spring_force(p, lo);
    double g_hi = hill_force(p, INFINITY, -hi, 0.0) - spring_force(p, hi);
    if (!(g_lo < 0) || !(g_hi > 0)) return lo;
    for (int it = 0, last = 0; it < 200 && hi - lo > 4 * DBL_EPSILON * fabs(lo); it++) {
        double y = hi - (hi - lo) * g_hi / (g_hi - g_lo);
        double g = hill_force(p, INFINITY, -y, 0.0) - spring_force(p, y);
        if (g <= 0) {
            lo = y, g_lo = g;
            if (last == 1) g_hi *= 0.5;
            last = 1;
        } else {
            hi = y, g_hi = g;
            if (last == -1) g_lo *= 0.5;
            last = -1;
        }
        if (g == 0) break;
    }
    return 0.5 * (lo + hi);
}

/* Loading, unlatching and spring actuation (model.md §2–§4). */
COUNTED void floor_simulate_lamsa(const table_a1 *p, result *r)
{
    memset(r, 0, sizeof *r);
    sim s = {p, loaded_displacement(p), p->m_load + p->sp_mass / 3.0, 0.0, 0, 0};
    double F0 = spring_force(p, s.y0);
    r->value[M_Y0] = s.y0;
    /* E_spring = ∫_{y0}^0 F_sp dy = l_c k0 (l_c (e^(-y0/l_c) - 1) + y0),
     * F_sp below F_max on [y0, 0] (y0 within the spring's range). */
    r->value[M_E_SPRING] = p->l_c * p->k0 * (p->l_c * expm1(-s.y0 / p->l_c) + s.y0);
    double T = sqrt(s.m_eff * fabs(s.y0) / F0); /* the phases' time scale */
    extrema ex = {{0.0, 0.0, 0.0, -INFINITY}};
    double u0[NMAX] = {0.0, 0.0, 0.0}, atol[NMAX] = {p->atol, p->atol, p->atol * F0};
    phase_end contact = {0}, flight = {0};
    if (run_phase(PH_CONTACT, &s, 3, atol, 0.0, u0, INFINITY, INFINITY, T, &ex, &contact) != 0) {
        r->failed = "unlatching: the integrator failed";
    } else if (contact.unsupported) {
        r->failed = contact.unsupported;
    } else {
        double t_L = contact.t, x = contact.u[0], R = p->radius;
        r->value[M_T_L] = t_L;
        r->value[M_Y_UNLATCH] = s.y0 + x * x / (R + sqrt((R - x) * (R + x)));
        r->value[M_W_UM] = contact.u[2];
        r->value[M_F_UM_MIN] = -ex.value[TR_F_UM];
        double u1[NMAX] = {r->value[M_Y_UNLATCH], contact.o.ydot, 0.0};
        double atol1[NMAX] = {p->atol, p->atol, p->atol};
        if (run_phase(PH_SPRING, &s, 2, atol1, t_L, u1, INFINITY, t_L + 1e4 * T, T, &ex, &flight) !=
            0)
            r->failed = "spring actuation: the integrator failed";
        else if (flight.unsupported)
            r->failed = flight.unsupported;
        else
            take_off(&s, &ex, &flight, r);
    }
    r->rhs_evals = s.rhs_evals;
    r->steps = s.steps;
}

/* Direct actuation (model.md §5): the muscle's activation ramp ends at
 * t = 1/r_act, a stop time. */
COUNTED void floor_simulate_direct(const table_a1 *p, result *r)
{
    memset(r, 0, sizeof *r);
    sim s = {p, 0.0, p->m_load, hill_range(p), 0, 0};
    double F0 = hill_force(p, INFINITY, 0.0, 0.0);
    double T = sqrt(p->m_load * fmax(fmin(s.range, 1.0), 1e-12) / F0);
    double t_ramp = isinf(p->lm_r_act) ? INFINITY : 1.0 / p->lm_r_act;
    extrema ex = {{0.0, 0.0, 0.0, -INFINITY}};
    double u0[NMAX] = {0.0, 0.0, 0.0}, atol[NMAX] = {p->atol, p->atol, p->atol};
    phase_end end = {0};
    if (run_phase(PH_DIRECT, &s, 2, atol, 0.0, u0, t_ramp, INFINITY, T, &ex, &end) != 0)
        r->failed = "direct actuation: the integrator failed";
    else if (end.unsupported)
        r->failed = end.unsupported;
    else
        take_off(&s, &ex, &end, r);
    r->rhs_evals = s.rhs_evals;
    r->steps = s.steps;
}

/* ---- the model's parameters and lamsa's results, through the C API ---- */

typedef struct param_ref {
    const char *name;
    size_t offset;
} param_ref;

#define P(name, member)                                                                            \
    {                                                                                              \
        name, offsetof(table_a1, member)                                                           \
    }
static const param_ref params[] = {
    P("loading_motor.F_max", lm_f_max),
    P("loading_motor.v_max", lm_v_max),
    P("loading_motor.L_opt", lm_l_opt),
    P("loading_motor.L_initial", lm_l_initial),
    P("loading_motor.r_act", lm_r_act),
    P("loading_motor.a_L", lm_a),
    P("loading_motor.b_L", lm_b),
    P("loading_motor.s", lm_s),
    P("unlatching_motor.F_max", um_f_max),
    P("unlatching_motor.v_max", um_v_max),
    P("unlatching_motor.range", um_range),
    P("spring.k0", k0),
    P("spring.l_c", l_c),
    P("spring.F_max", sp_f_max),
    P("spring.mass", sp_mass),
    P("latch.radius", radius),
    P("latch.mass", m_latch),
    P("load.mass", m_load),
    P("solver.rtol", rtol),
    P("solver.atol", atol),
};
#undef P

/* Parameters the equations above leave out, at the values they assume. */
static const struct {
    const char *name;
    double value;
} assumed[] = {
    {"unlatching_motor.voltage_fraction", 1.0},
    {"unlatching_motor.braking", 0.0},
    {"latch.mu", 0.0},
    {"latch.v0", 0.0},
    {"latch.runway", 0.0},
    {"latch.min_latching_dist", 0.0},
    {"latch.max_latching_dist", INFINITY},
    {"load.lever_mass", 0.0},
    {"load.EMA", 1.0},
};

static const char *const roles[5][2] = {
    {"loading_motor", "hill_muscle"}, {"unlatching_motor", "linear_motor"},
    {"spring", "exponential_spring"}, {"latch", "rounded_latch"},
    {"load", "point_mass"},
};

static void print_messages(const lamsa_context *ctx)
{
    for (size_t i = 0; i < lamsa_message_count(ctx); i++)
        fprintf(stderr, "floor_table_a1: %s\n", lamsa_message(ctx, i));
}

/* The simulation's components and parameters into *p; 0, or -1 (said why). */
static int read_system(lamsa_simulation *sim, table_a1 *p)
{
    for (size_t r = 0; r < 5; r++) {
        const lamsa_component *c = lamsa_simulation_component(sim, roles[r][0], NULL);
        if (!c || strcmp(c->name, roles[r][1]) != 0) {
            fprintf(stderr, "floor_table_a1: the %s is %s; this program implements %s only\n",
                    roles[r][0], c ? c->name : "?", roles[r][1]);
            return -1;
        }
    }
    for (size_t i = 0; i < sizeof params / sizeof params[0]; i++)
        if (lamsa_simulation_get(sim, params[i].name, (double *)((char *)p + params[i].offset)) !=
            0)
            return -1;
    if (isnan(p->lm_l_initial)) p->lm_l_initial = p->lm_l_opt; /* its default, model.md §6.1 */
    for (size_t i = 0; i < sizeof assumed / sizeof assumed[0]; i++) {
        double v;
        if (lamsa_simulation_get(sim, assumed[i].name, &v) != 0) return -1;
        if (v != assumed[i].value) {
            fprintf(stderr, "floor_table_a1: %s is %g; this program implements %g only\n",
                    assumed[i].name, v, assumed[i].value);
            return -1;
        }
    }
    return 0;
}

/* lamsa's metrics for one system into r (the mask of those it gave). */
static int lamsa_metrics(lamsa_simulation *sim, lamsa_system_kind which, result *r,
                         unsigned *present)
{
    lamsa_status status;
    memset(r, 0, sizeof *r);
    *present = 0;
    if (lamsa_simulation_run(sim, which, &status) != 0) return -1;
    if (status != LAMSA_STATUS_OK) r->failed = lamsa_simulation_reason(sim, which);
    for (int m = 0; m < M_COUNT; m++)
        if (lamsa_simulation_metric(sim, which, metric_names[m], &r->value[m]) == 0)
            *present |= 1u << m;
    return 0;
}

/* ---- the report ---- */

typedef struct options {
    const char *model, *method, *plugin_path;
    int tolerance_default; /* the model.md §7 defaults, not the file's */
    int system;            /* -1 both, else lamsa_system_kind */
    long runs;             /* floor simulations after the first */
    int compare;
    double max_rel;
} options;

static double rel_diff(double a, double b)
{
    double scale = fmax(fabs(a), fabs(b));
    return scale == 0.0 ? 0.0 : fabs(a - b) / scale;
}

/* Prints both systems' rows; returns the largest relative difference
 * (INFINITY if a metric is missing on either side). */
static double compare(const char *system, unsigned expected, const result *mine,
                      const result *theirs, unsigned present)
{
    double worst = 0.0;
    if (mine->failed || theirs->failed) {
        printf("%-7s status: floor %s, lamsa %s\n", system, mine->failed ? mine->failed : "ok",
               theirs->failed ? theirs->failed : "ok");
        return INFINITY;
    }
    for (int m = 0; m < M_COUNT; m++) {
        if (!(expected & (1u << m))) continue;
        if (!(present & (1u << m))) {
            printf("%-7s %-10s lamsa gave no value\n", system, metric_names[m]);
            worst = INFINITY;
            continue;
        }
        double d = rel_diff(mine->value[m], theirs->value[m]);
        printf("%-7s %-10s %24.17g %24.17g %10.2e\n", system, metric_names[m], mine->value[m],
               theirs->value[m], d);
        worst = fmax(worst, d);
    }
    return worst;
}

static const char usage[] =
    "usage: floor_table_a1 [options]\n"
    "  --model PATH        a Table A1 model (default " LAMSA_BENCH_MODEL ")\n"
    "  --tolerance T       model (the file's solver: rtol, atol; default) or default\n"
    "                      (docs/model.md §7: 1e-8, 1e-12)\n"
    "  --method NAME       lamsa's integrator backend for the comparison, arkode or\n"
    "                      dopri5 (default dopri5: the floor's own method, so the\n"
    "                      two take the same steps)\n"
    "  --system S          lamsa or direct (default both)\n"
    "  --runs N            simulate N more times after the first (callgrind counts)\n"
    "  --no-compare        do not run lamsa (only the floor's own simulations)\n"
    "  --max-rel R         largest relative difference accepted (default 1e-9)\n"
    "  --plugin-path DIRS  plugin directories (default $LAMSA_PLUGIN_PATH, else\n"
    "                      " LAMSA_BENCH_PLUGIN_DIR ")\n"
    "exit status: 0 the floor agrees with lamsa, 1 it does not (or a run failed),\n"
    "2 bad arguments or a model this program does not implement\n";

static int parse_args(int argc, char **argv, options *o)
{
    *o = (options){LAMSA_BENCH_MODEL, "dopri5", NULL, 0, -1, 0, 1, 1e-9};
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
        if (strcmp(a, "--help") == 0) {
            fputs(usage, stdout);
            exit(0);
        }
        if (strcmp(a, "--no-compare") == 0) {
            o->compare = 0;
            continue;
        }
        if (!v) {
            fprintf(stderr, "floor_table_a1: %s: unknown, or needs a value\n%s", a, usage);
            return -1;
        }
        i++;
        char *end;
        errno = 0;
        if (strcmp(a, "--model") == 0) {
            o->model = v;
        } else if (strcmp(a, "--method") == 0) {
            o->method = v;
        } else if (strcmp(a, "--plugin-path") == 0) {
            o->plugin_path = v;
        } else if (strcmp(a, "--tolerance") == 0 &&
                   (strcmp(v, "model") == 0 || strcmp(v, "default") == 0)) {
            o->tolerance_default = strcmp(v, "default") == 0;
        } else if (strcmp(a, "--system") == 0 &&
                   (strcmp(v, "lamsa") == 0 || strcmp(v, "direct") == 0)) {
            o->system = strcmp(v, "lamsa") == 0 ? LAMSA_SYSTEM_LAMSA : LAMSA_SYSTEM_DIRECT;
        } else if (strcmp(a, "--runs") == 0 && (o->runs = strtol(v, &end, 10), !errno) && !*end &&
                   o->runs >= 0) {
        } else if (strcmp(a, "--max-rel") == 0 && (o->max_rel = strtod(v, &end), !errno) && !*end &&
                   o->max_rel >= 0) {
        } else {
            fprintf(stderr, "floor_table_a1: bad argument %s %s\n%s", a, v, usage);
            return -1;
        }
    }
    return 0;
}

/* Sets up lamsa's simulation of the model at the chosen tolerances and
 * backend, and reads the floor's parameters from it. */
static lamsa_simulation *open_model(lamsa_context *ctx, const options *o, table_a1 *p)
{
    lamsa_simulation *sim = lamsa_simulation_load(ctx, o->model, NULL, 0);
    if (!sim) return NULL;
    int bad = 0;
    if (o->tolerance_default) /* model.md §7 */
        bad = lamsa_simulation_set(sim, "solver.rtol", 1e-8) != 0 ||
              lamsa_simulation_set(sim, "solver.atol", 1e-12) != 0;
    if (!bad) bad = lamsa_simulation_set_name(sim, "solver.method", o->method) != 0;
    if (bad || read_system(sim, p) != 0) {
        lamsa_simulation_free(sim);
        return NULL;
    }
    return sim;
}

int main(int argc, char **argv)
{
    options o;
    if (parse_args(argc, argv, &o) != 0) return 2;
    /* as bench_simulate: this build's plugins unless told otherwise */
    const char *dirs = o.plugin_path;
    if (!dirs || !*dirs) dirs = getenv("LAMSA_PLUGIN_PATH");
    if (!dirs || !*dirs) dirs = LAMSA_BENCH_PLUGIN_DIR;
    lamsa_context *ctx = lamsa_context_new(dirs);
    table_a1 p;
    lamsa_simulation *sim = ctx ? open_model(ctx, &o, &p) : NULL;
    if (!sim) {
        if (ctx) print_messages(ctx);
        lamsa_context_free(ctx);
        return 2;
    }
    const char *method = lamsa_simulation_get_name(sim, "solver.method");
    printf("floor vs lamsa (%s): %s, rtol %g, atol %g\n", method ? method : "?", o.model, p.rtol,
           p.atol);
    printf("%-7s %-10s %24s %24s %10s\n", "system", "metric", "floor", "lamsa", "rel. diff");
    double worst = 0.0;
    int rc = 0;
    for (int which = 0; which < 2 && rc == 0; which++) {
        if (o.system >= 0 && o.system != which) continue;
        int is_lamsa = which == LAMSA_SYSTEM_LAMSA;
        result mine, theirs;
        for (long run = 0; run <= o.runs; run++)
            (is_lamsa ? floor_simulate_lamsa : floor_simulate_direct)(&p, &mine);
        unsigned present = 0;
        if (o.compare && lamsa_metrics(sim, (lamsa_system_kind)which, &theirs, &present) != 0) {
            print_messages(ctx);
            rc = 1;
            break;
        }
        const char *name = is_lamsa ? "lamsa" : "direct";
        if (o.compare)
            worst = fmax(worst, compare(name, is_lamsa ? LAMSA_METRICS : DIRECT_METRICS, &mine,
                                        &theirs, present));
        else if (mine.failed)
            worst = INFINITY;
        printf("%-7s floor: %s, %ld steps, %ld right-hand sides per simulation\n", name,
               mine.failed ? mine.failed : "ok", mine.steps, mine.rhs_evals);
    }
    if (rc == 0 && o.compare) {
        int agree = worst <= o.max_rel;
        printf("largest relative difference %.3g: %s (limit %g)\n", worst,
               agree ? "agree" : "DISAGREE", o.max_rel);
        rc = !agree;
    } else if (rc == 0 && !(worst == 0.0)) {
        rc = 1;
    }
    lamsa_simulation_free(sim);
    lamsa_context_free(ctx);
    return rc;
}
