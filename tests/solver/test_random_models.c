/* test_random_models.c — no run can hang (docs/solver.md, "Work budget"):
 * a few hundred random in-range models over every combination of built-in
 * components, from fixed seeds, each run within its work budget and ending
 * with a status (an ok run with finite take-off metrics).
 *
 * LSA_RANDOM_MODELS=N changes the number of models per combination and
 * LSA_RANDOM_SEED the first seed; LSA_RANDOM_VERBOSE=1 prints each model's
 * statuses and work (for looking into a failure). */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "fixture.h"
#include "solver/budget.h"

typedef struct rng {
    uint64_t state;
} rng;

/* xorshift64* (Vigna 2016): uniform in [0, 1). */
static double uniform(rng *r)
{
    r->state ^= r->state >> 12;
    r->state ^= r->state << 25;
    r->state ^= r->state >> 27;
    return (double)((r->state * 0x2545F4914F6CDD1DULL) >> 11) * 0x1.0p-53;
}

static double between(rng *r, double lo, double hi) { return lo + (hi - lo) * uniform(r); }

/* centre · 10^U(-decades, decades) */
static double around(rng *r, double centre, double decades)
{
    return centre * pow(10.0, between(r, -decades, decades));
}

static int chance(rng *r, double p) { return uniform(r) < p; }

typedef struct text {
    char buf[2048];
    size_t len;
} text;

static void add(text *t, const char *format, ...) LAMSA_PRINTF(2, 3);
static void add(text *t, const char *format, ...)
{
    va_list ap;
    va_start(ap, format);
    int n = vsnprintf(t->buf + t->len, sizeof t->buf - t->len, format, ap);
    va_end(ap);
    assert_true(n > 0 && (size_t)n < sizeof t->buf - t->len);
    t->len += (size_t)n;
}

/* ".inf" with probability p, else a value around centre. */
static void add_speed(text *t, rng *r, const char *name, double centre, double p_inf)
{
    if (chance(r, p_inf))
        add(t, ", %s: .inf", name);
    else
        add(t, ", %s: %.6g", name, around(r, centre, 1.0));
}

/* ---- one writer per component, parameters around Table A1's ---- */

static void loading_motor(text *t, rng *r, int which)
{
    double F = around(r, 20.0, 1.0), L = around(r, 0.01, 0.5);
    switch (which) {
    case 0:
        add(t, "loading_motor: {plugin: linear_motor, F_max: %.6g, range: %.6g", F,
            around(r, 0.005, 1.0));
        add_speed(t, r, "v_max", 5.0, 0.2);
        break;
    case 1:
        add(t, "loading_motor: {plugin: hill_muscle, F_max: %.6g, L_opt: %.6g, L_initial: %.6g", F,
            L, L * between(r, 0.75, 1.25));
        add_speed(t, r, "v_max", 5.0, 0.2);
        add_speed(t, r, "r_act", 200.0, 0.2);
        break;
    default:
        add(t,
            "loading_motor: {plugin: two_part_muscle, F_max: %.6g, l_CEopt: %.6g, "
            "L_initial: %.6g",
            F, L, L * between(r, 0.8, 1.2));
        add_speed(t, r, "r_act", 200.0, 0.2);
        break;
    }
    add(t, "}\n");
}

static void unlatching_motor(text *t, rng *r, int which)
{
    switch (which) {
    case 0:
        add(t, "unlatching_motor: {plugin: linear_motor, F_max: %.6g, v_max: %.6g, range: %.6g}\n",
            around(r, 0.25, 1.0), around(r, 1.0, 1.0), around(r, 0.005, 1.0));
        break;
    case 1:
        add(t,
            "unlatching_motor: {plugin: hill_muscle, F_max: %.6g, v_max: %.6g, L_opt: %.6g, "
            "r_act: %.6g}\n",
            around(r, 0.25, 1.0), around(r, 1.0, 1.0), around(r, 0.005, 0.5),
            around(r, 200.0, 1.0));
        break;
    default:
        add(t, "unlatching_motor: {plugin: deactivating_motor, r_deact: %.6g}\n",
            around(r, 500.0, 1.0));
        break;
    }
}

static void spring_mass_and_limit(text *t, rng *r, const char *limit, double centre)
{
    if (!chance(r, 0.4)) add(t, ", mass: %.6g", around(r, 2e-5, 1.0));
    if (chance(r, 0.5)) add(t, ", %s: %.6g", limit, around(r, centre, 1.0));
}

static void spring(text *t, rng *r, int which)
{
    switch (which) {
    case 0:
        add(t, "spring: {plugin: linear_spring, k: %.6g", around(r, 2000.0, 1.0));
        spring_mass_and_limit(t, r, "F_max", 20.0);
        break;
    case 1:
        add(t, "spring: {plugin: exponential_spring, k0: %.6g, l_c: %.6g", around(r, 2000.0, 1.0),
            around(r, 0.01, 0.5));
        spring_mass_and_limit(t, r, "F_max", 20.0);
        break;
    case 2:
    case 3:
        add(t, "spring: {plugin: %s_elastic_extensional, E: %.6g, A: %.6g, L: %.6g, rho: %.6g",
            which == 2 ? "linear" : "exponential", around(r, 1e9, 1.0), around(r, 2e-8, 0.5),
            around(r, 0.01, 0.5), chance(r, 0.3) ? 0.0 : around(r, 1000.0, 1.0));
        if (chance(r, 0.5)) add(t, ", sigma_f: %.6g", around(r, 1e9, 1.0));
        if (which == 3) add(t, ", l_c: %.6g", around(r, 0.01, 0.5));
        break;
    default: {
        double k0 = around(r, 4000.0, 1.0);
        add(t, "spring: {plugin: standard_linear_solid, k_0: %.6g, k_inf: %.6g, eta: %.6g", k0,
            k0 * between(r, 0.1, 0.9), around(r, 1.0, 2.0));
        if (!chance(r, 0.4)) add(t, ", mass: %.6g", around(r, 2e-5, 1.0));
        break;
    }
    }
    add(t, "}\n");
}

/* The deactivating motor holds a steep latch: start on the curve. */
static void latch(text *t, rng *r, int which, int steep)
{
    double R = around(r, 2e-4, 1.0), curve = R; /* the curve's length along x */
    if (which == 0) {
        add(t, "latch: {plugin: rounded_latch, radius: %.6g", R);
    } else {
        curve = around(r, R, 0.5);
        add(t, "latch: {plugin: parabolic_latch, coefficient: %.6g, width: %.6g",
            around(r, 1.0 / (2.0 * R), 0.5), curve);
    }
    add(t, ", mass: %.6g", around(r, 0.003, 1.0));
    if (chance(r, 0.5)) add(t, ", mu: %.6g", between(r, 0.0, 0.3));
    if (chance(r, 0.3)) add(t, ", v0: %.6g", around(r, 0.05, 1.0));
    double p = uniform(r);
    if (steep || p < 0.2)
        add(t, ", runway: %.6g", -curve * between(r, 0.05, 0.9));
    else if (p < 0.4)
        add(t, ", runway: %.6g", around(r, 0.5 * curve, 1.0));
    add(t, "}\n");
}

static void load(text *t, rng *r, int which)
{
    if (which == 0) {
        add(t, "load: {plugin: point_mass, mass: %.6g, EMA: %.6g", around(r, 0.01, 2.0),
            around(r, 1.0, 0.5));
    } else {
        add(t, "load: {plugin: rotating_mass, mass: %.6g, L1: %.6g, L2: %.6g, theta0: %.6g",
            around(r, 0.0025, 1.0), around(r, 0.02, 0.5), around(r, 0.04, 0.5),
            between(r, -1.0, 1.0));
    }
    if (chance(r, 0.5)) add(t, ", lever_mass: %.6g", around(r, 0.001, 1.0));
    add(t, "}\n");
}

enum {
    LOADING = 3,
    UNLATCHING = 3,
    SPRINGS = 5,
    LATCHES = 2,
    LOADS = 2,
    COMBINATIONS = LOADING * UNLATCHING * SPRINGS * LATCHES * LOADS
};

static void random_model(text *t, rng *r, int combination)
{
    int c = combination;
    int lm = c % LOADING, um = (c /= LOADING) % UNLATCHING, sp = (c /= UNLATCHING) % SPRINGS;
    int la = (c /= SPRINGS) % LATCHES, lo = (c / LATCHES) % LOADS;
    static const double rtols[3] = {1e-6, 1e-8, 1e-10};
    t->len = 0;
    add(t, "name: random model\n");
    loading_motor(t, r, lm);
    unlatching_motor(t, r, um);
    spring(t, r, sp);
    latch(t, r, la, um == 2);
    load(t, r, lo);
    add(t, "solver: {rtol: %g, atol: 1e-14}\n", rtols[(int)(3.0 * uniform(r))]);
}

static long env_long(const char *name, long fallback)
{
    const char *v = getenv(name);
    return v && *v ? strtol(v, NULL, 10) : fallback;
}

typedef struct tally {
    long runs, status[8], most_evaluations;
} tally;

/* The run is bounded and ends with a status; an ok run has a take-off. */
static void check_run(const fixture *f, const lsa_result *r, int lamsa, tally *tl,
                      const char *model)
{
    lsa_budget b;
    lsa_budget_init(&b, &f->system, &f->model.solver);
    if (r->rhs_evals > b.max_evaluations)
        fail_msg("%s used %ld evaluations, budget %ld:\n%s", lamsa ? "LaMSA" : "direct",
                 r->rhs_evals, b.max_evaluations, model);
    assert_true(r->status >= LAMSA_STATUS_OK && r->status <= LAMSA_STATUS_SOLVER_FAILED);
    if (r->status == LAMSA_STATUS_OK &&
        !(isfinite(r->value[LSA_T_TO]) && isfinite(r->value[LSA_V_TO])))
        fail_msg("ok without a finite take-off:\n%s", model);
    tl->runs++;
    tl->status[r->status]++;
    if (r->rhs_evals > tl->most_evaluations) tl->most_evaluations = r->rhs_evals;
}

static void every_random_model_is_bounded(void **state)
{
    (void)state;
    long per_combination = env_long("LSA_RANDOM_MODELS", 2);
    long verbose = env_long("LSA_RANDOM_VERBOSE", 0);
    rng r = {(uint64_t)env_long("LSA_RANDOM_SEED", 20261216)};
    tally tl = {0};
    text t;
    for (long i = 0; i < per_combination * COMBINATIONS; i++) {
        random_model(&t, &r, (int)(i % COMBINATIONS));
        fixture f;
        if (fixture_try_open_text(&f, "random.yaml", t.buf) != 0) {
            for (size_t k = 0; k < f.diag.count; k++) print_error("%s\n", f.diag.messages[k]);
            fail_msg("random model %ld does not load:\n%s", i, t.buf);
        }
        fixture_run(&f);
        if (verbose)
            printf("model %ld: %s %ld (%s), %s %ld (%s)\n%s", i, lsa_status_name(f.lamsa.status),
                   f.lamsa.rhs_evals, f.lamsa.reason, lsa_status_name(f.direct.status),
                   f.direct.rhs_evals, f.direct.reason, t.buf);
        check_run(&f, &f.lamsa, 1, &tl, t.buf);
        check_run(&f, &f.direct, 0, &tl, t.buf);
        fixture_close(&f);
    }
    printf("%ld runs: ok %ld, loading_failed %ld, latch_stuck %ld, friction_jam %ld, "
           "no_force %ld, solver_failed %ld; most evaluations %ld\n",
           tl.runs, tl.status[LAMSA_STATUS_OK], tl.status[LAMSA_STATUS_LOADING_FAILED],
           tl.status[LAMSA_STATUS_LATCH_STUCK], tl.status[LAMSA_STATUS_FRICTION_JAM],
           tl.status[LAMSA_STATUS_NO_FORCE], tl.status[LAMSA_STATUS_SOLVER_FAILED],
           tl.most_evaluations);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(every_random_model_is_bounded),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
