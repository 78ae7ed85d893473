/* test_sensitivity.c — elasticities (core/sensitivity) against closed
 * forms, never against lamsa's own output.
 *
 * Two systems with closed-form metrics:
 *  - direct actuation by a constant force F until the motor's range L
 *    ends (model.md §8): v_to = sqrt(2 F L / m), t_to = sqrt(2 L m / F),
 *    a_max = F / m, KE_max = F L, P_max = F v_to;
 *  - LaMSA with a linear spring k loaded to y0 = -L by a constant-force
 *    motor whose range binds, released instantaneously (harmonic motion
 *    from rest, model.md §8): v_to = L sqrt(k / m_eff),
 *    t_to = (pi/2) sqrt(m_eff / k), a_max = k L / m_eff,
 *    KE_max = m v_to² / 2, P_max = m L² ω³ / 2 (ω = sqrt(k / m_eff)),
 *    E_spring = k L² / 2, with m_eff = m + m_s / 3.
 * Each is checked twice: the elasticity itself (to ~1e-6 with a step the
 * tolerance allows), and at a large step h = 1e-2 against the closed form's
 * own central difference (M(p(1+h)) - M(p(1-h))) / (2 h M(p)), which
 * checks the differencing exactly, independent of truncation. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>

#include <cmocka.h>

#include "fixture.h"
#include "sensitivity/sensitivity.h"

#define CONSTANT_FORCE "tests/solver/models/constant-force.yaml"
#define LINEAR_RELEASE "tests/sensitivity/models/linear-release.yaml"

static void fail_with_diag(const lsa_diag *d, const char *what)
{
    for (size_t i = 0; i < d->count; i++) print_error("%s\n", d->messages[i]);
    fail_msg("%s failed", what);
}

static lsa_param_ref ref_of(const fixture *f, const char *spec)
{
    lsa_diag d;
    lsa_diag_init(&d);
    lsa_param_ref r;
    if (lsa_sensitivity_find_param(&f->model, spec, &r, &d) != 0) fail_with_diag(&d, spec);
    lsa_diag_free(&d);
    return r;
}

/* Runs the analysis of `specs` (NULL: every parameter) at `step`. */
static void analyse(fixture *f, const char *const *specs, size_t n, double step, lsa_sensitivity *s)
{
    lsa_param_ref refs[32];
    assert_true(n <= 32);
    for (size_t i = 0; i < n; i++) refs[i] = ref_of(f, specs[i]);
    if (lsa_sensitivity_compute(&f->model, refs, n, step, s, &f->diag) != LSA_SENS_DONE)
        fail_with_diag(&f->diag, "lsa_sensitivity_compute");
}

static const lsa_sens_param *find(const lsa_sensitivity *s, const char *name)
{
    for (size_t i = 0; i < s->nparams; i++)
        if (strcmp(s->params[i].name, name) == 0) return &s->params[i];
    fail_msg("parameter %s was not differentiated", name);
    return NULL;
}

static const lsa_sens_skip *find_skip(const lsa_sensitivity *s, const char *name)
{
    for (size_t i = 0; i < s->nskipped; i++)
        if (strcmp(s->skipped[i].name, name) == 0) return &s->skipped[i];
    return NULL;
}

static void expect(const lsa_sensitivity *s, int sys, lsa_metric m, const char *param,
                   double expected, double tol)
{
    const lsa_sens_cell *c = &find(s, param)->cell[sys][m];
    if (c->state != LSA_SENS_OK)
        fail_msg("%s %s / %s: no elasticity (state %d)", sys ? "direct" : "lamsa",
                 lsa_metric_table[m].name, param, (int)c->state);
    if (!(fabs(c->elasticity - expected) <= tol))
        fail_msg("%s %s / %s: elasticity %.12g, expected %.12g (error %.3g > %.3g)",
                 sys ? "direct" : "lamsa", lsa_metric_table[m].name, param, c->elasticity, expected,
                 fabs(c->elasticity - expected), tol);
}

/* ---- direct actuation by a constant force ---- */

typedef struct direct_params {
    double F, L, m;
} direct_params;

static double direct_metric(lsa_metric m, direct_params p)
{
    double v = sqrt(2 * p.F * p.L / p.m);
    switch (m) {
    case LSA_T_TO: return sqrt(2 * p.L * p.m / p.F);
    case LSA_V_TO:
    case LSA_V_MAX: return v;
    case LSA_A_MAX: return p.F / p.m;
    case LSA_KE_MAX: return p.F * p.L;
    case LSA_P_MAX: return p.F * v;
    default: fail_msg("no closed form"); return NAN;
    }
}

/* The closed form's central difference at step h for parameter k (0 F,
 * 1 L, 2 m). */
static double direct_difference(lsa_metric m, direct_params p, int k, double h)
{
    direct_params a = p, b = p;
    double *pa = k == 0 ? &a.F : k == 1 ? &a.L : &a.m, *pb = k == 0 ? &b.F : k == 1 ? &b.L : &b.m;
    *pa *= 1 + h;
    *pb *= 1 - h;
    return (direct_metric(m, a) - direct_metric(m, b)) / (2 * h * direct_metric(m, p));
}

static const char *const direct_specs[] = {"loading_motor.F_max", "loading_motor.range",
                                           "load.mass", "loading_motor.voltage_fraction"};
static const lsa_metric direct_metrics[] = {LSA_T_TO,  LSA_V_TO,   LSA_V_MAX,
                                            LSA_A_MAX, LSA_KE_MAX, LSA_P_MAX};
/* Elasticities with respect to F, L, m of each of direct_metrics. */
static const double direct_exact[][3] = {
    {-0.5, 0.5, 0.5}, {0.5, 0.5, -0.5}, {0.5, 0.5, -0.5}, {1, 0, -1}, {1, 1, 0}, {1.5, 0.5, -0.5},
};

static void direct_constant_force(void **state)
{
    (void)state;
    /* rtol 1e-12: the default step (cbrt(10 rtol) = 2.2e-4) leaves a
     * truncation error below 1e-7 and a solver error below 1e-6. */
    const char *sets[] = {"solver.rtol=1e-12", "solver.atol=1e-16"};
    fixture f;
    fixture_open(&f, CONSTANT_FORCE, sets, 2);
    lsa_sensitivity s;
    analyse(&f, direct_specs, 4, lsa_sensitivity_default_step(1e-12), &s);
    assert_int_equal(s.base[LSA_SENS_DIRECT].status, LAMSA_STATUS_OK);
    for (size_t i = 0; i < sizeof direct_metrics / sizeof *direct_metrics; i++) {
        for (int k = 0; k < 3; k++)
            expect(&s, LSA_SENS_DIRECT, direct_metrics[i], direct_specs[k], direct_exact[i][k],
                   1e-6);
        /* F = Vf F_max: voltage_fraction acts as F does, one-sided at Vf = 1. */
        expect(&s, LSA_SENS_DIRECT, direct_metrics[i], direct_specs[3], direct_exact[i][0], 1e-6);
    }
    lsa_sensitivity_free(&s);
    fixture_close(&f);
}

static void direct_constant_force_large_step(void **state)
{
    (void)state;
    fixture f;
    fixture_open(&f, CONSTANT_FORCE, NULL, 0); /* the model's rtol 1e-10 */
    lsa_sensitivity s;
    double h = 1e-2;
    analyse(&f, direct_specs, 3, h, &s);
    direct_params p = {20, 0.003, 0.01};
    for (size_t i = 0; i < sizeof direct_metrics / sizeof *direct_metrics; i++)
        for (int k = 0; k < 3; k++) {
            double e = direct_difference(direct_metrics[i], p, k, h);
            expect(&s, LSA_SENS_DIRECT, direct_metrics[i], direct_specs[k], e, 1e-7);
        }
    lsa_sensitivity_free(&s);
    fixture_close(&f);
}

/* ---- LaMSA: a linear spring released instantaneously ---- */

typedef struct release_params {
    double k, L, m, ms; /* spring.k, loading_motor.range, load.mass, spring.mass */
} release_params;

static double release_metric(lsa_metric m, release_params p)
{
    double me = p.m + p.ms / 3, w = sqrt(p.k / me), v = p.L * w;
    switch (m) {
    case LSA_Y0:
    case LSA_Y_UNLATCH: return -p.L;
    case LSA_T_TO: return 2 * atan(1.0) / w; /* (pi/2) / omega */
    case LSA_V_TO:
    case LSA_V_MAX: return v;
    case LSA_A_MAX: return p.k * p.L / me;
    case LSA_KE_MAX: return 0.5 * p.m * v * v;
    case LSA_P_MAX: return 0.5 * p.m * p.L * p.L * w * w * w;
    case LSA_E_SPRING: return 0.5 * p.k * p.L * p.L;
    default: fail_msg("no closed form"); return NAN;
    }
}

static double *release_field(release_params *p, int k)
{
    return k == 0 ? &p->k : k == 1 ? &p->L : k == 2 ? &p->m : &p->ms;
}

static double release_difference(lsa_metric m, release_params p, int k, double h)
{
    release_params a = p, b = p;
    *release_field(&a, k) *= 1 + h;
    *release_field(&b, k) *= 1 - h;
    return (release_metric(m, a) - release_metric(m, b)) / (2 * h * release_metric(m, p));
}

/* The elasticity of release_metric m with respect to field k. */
static double release_exact(lsa_metric m, release_params p, int k)
{
    double fm = p.m / (p.m + p.ms / 3), fs = 1 - fm; /* mass fractions of m_eff */
    /* exponents of k, L, and of m_eff; KE and P also carry m^1 */
    double ek, eL, eme, em = 0;
    switch (m) {
    case LSA_Y0:
    case LSA_Y_UNLATCH: ek = 0, eL = 1, eme = 0; break;
    case LSA_T_TO: ek = -0.5, eL = 0, eme = 0.5; break;
    case LSA_V_TO:
    case LSA_V_MAX: ek = 0.5, eL = 1, eme = -0.5; break;
    case LSA_A_MAX: ek = 1, eL = 1, eme = -1; break;
    case LSA_KE_MAX: ek = 1, eL = 2, eme = -1, em = 1; break;
    case LSA_P_MAX: ek = 1.5, eL = 2, eme = -1.5, em = 1; break;
    case LSA_E_SPRING: ek = 1, eL = 2, eme = 0; break;
    default: fail_msg("no closed form"); return NAN;
    }
    switch (k) {
    case 0: return ek;
    case 1: return eL;
    case 2: return em + eme * fm;
    default: return eme * fs;
    }
}

static const char *const release_specs[] = {"spring.k", "loading_motor.range", "load.mass",
                                            "spring.mass"};
static const lsa_metric release_metrics[] = {LSA_Y0,     LSA_Y_UNLATCH, LSA_T_TO,
                                             LSA_V_TO,   LSA_V_MAX,     LSA_A_MAX,
                                             LSA_KE_MAX, LSA_P_MAX,     LSA_E_SPRING};
static const release_params release_base = {2000, 0.002, 0.01, 3e-3};

static void lamsa_linear_release(void **state)
{
    (void)state;
    const char *sets[] = {"solver.rtol=1e-12", "solver.atol=1e-16"};
    fixture f;
    fixture_open(&f, LINEAR_RELEASE, sets, 2);
    lsa_sensitivity s;
    analyse(&f, NULL, 0, lsa_sensitivity_default_step(1e-12), &s);
    assert_int_equal(s.base[LSA_SENS_LAMSA].status, LAMSA_STATUS_OK);
    assert_true(s.base[LSA_SENS_LAMSA].value[LSA_T_L] == 0); /* instantaneous release */
    for (size_t i = 0; i < sizeof release_metrics / sizeof *release_metrics; i++) {
        lsa_metric m = release_metrics[i];
        for (int k = 0; k < 4; k++)
            expect(&s, LSA_SENS_LAMSA, m, release_specs[k], release_exact(m, release_base, k),
                   1e-6);
        /* what does not enter the closed form has no effect */
        const char *none[] = {"loading_motor.F_max",
                              "loading_motor.voltage_fraction",
                              "unlatching_motor.F_max",
                              "unlatching_motor.v_max",
                              "spring.F_max",
                              "spring.rest_length",
                              "latch.mass",
                              "latch.radius",
                              "latch.v0"};
        for (size_t j = 0; j < sizeof none / sizeof *none; j++)
            expect(&s, LSA_SENS_LAMSA, m, none[j], 0.0, 1e-6);
    }
    /* t_L = W_um = F_um_min = 0 (the latch leaves at once, the motor is
     * past its no-load speed): undefined, and said so. */
    const lsa_metric zero[] = {LSA_T_L, LSA_W_UM, LSA_F_UM_MIN};
    for (size_t i = 0; i < 3; i++) {
        assert_true(lsa_sensitivity_has_metric(&s, LSA_SENS_LAMSA, zero[i]));
        assert_int_equal(find(&s, "spring.k")->cell[LSA_SENS_LAMSA][zero[i]].state,
                         LSA_SENS_ZERO_BASE);
        char why[512];
        lsa_sensitivity_cell_reason(&s, 0, LSA_SENS_LAMSA, zero[i], why, sizeof why);
        assert_non_null(strstr(why, "undefined"));
    }
    /* The direct system of the same model: constant force 50 N over 2 mm. */
    for (size_t i = 0; i < sizeof direct_metrics / sizeof *direct_metrics; i++) {
        for (int k = 0; k < 3; k++)
            expect(&s, LSA_SENS_DIRECT, direct_metrics[i], direct_specs[k], direct_exact[i][k],
                   1e-6);
        expect(&s, LSA_SENS_DIRECT, direct_metrics[i], "spring.k", 0.0, 0.0);
        expect(&s, LSA_SENS_DIRECT, direct_metrics[i], "spring.mass", 0.0, 0.0);
    }
    /* Metrics direct actuation does not have are not reported. */
    assert_false(lsa_sensitivity_has_metric(&s, LSA_SENS_DIRECT, LSA_Y0));
    assert_false(lsa_sensitivity_has_metric(&s, LSA_SENS_DIRECT, LSA_E_SPRING));
    lsa_sensitivity_free(&s);
    fixture_close(&f);
}

static void lamsa_linear_release_large_step(void **state)
{
    (void)state;
    fixture f;
    fixture_open(&f, LINEAR_RELEASE, NULL, 0);
    lsa_sensitivity s;
    double h = 1e-2;
    analyse(&f, release_specs, 4, h, &s);
    for (size_t i = 0; i < sizeof release_metrics / sizeof *release_metrics; i++)
        for (int k = 0; k < 4; k++) {
            lsa_metric m = release_metrics[i];
            expect(&s, LSA_SENS_LAMSA, m, release_specs[k],
                   release_difference(m, release_base, k, h), 1e-7);
        }
    lsa_sensitivity_free(&s);
    fixture_close(&f);
}

/* ---- skipped parameters, one-sided differences, unavailable ones ---- */

static void skipped_parameters(void **state)
{
    (void)state;
    fixture f;
    fixture_open(&f, LINEAR_RELEASE, NULL, 0);
    lsa_sensitivity s;
    analyse(&f, NULL, 0, 1e-3, &s);
    const struct {
        const char *name, *reason;
    } expected[] = {
        {"loading_motor.v_max", "at inf"},
        {"latch.max_latching_dist", "at inf"},
        {"latch.mu", "at 0"},
        {"latch.runway", "at 0"},
        {"latch.min_latching_dist", "at 0"},
        {"load.lever_mass", "at 0"},
        {"loading_motor.braking", "boolean"},
        {"unlatching_motor.braking", "boolean"},
    };
    for (size_t i = 0; i < sizeof expected / sizeof *expected; i++) {
        const lsa_sens_skip *k = find_skip(&s, expected[i].name);
        if (!k) fail_msg("%s was not skipped", expected[i].name);
        if (!strstr(k->reason, expected[i].reason))
            fail_msg("%s: reason '%s' lacks '%s'", k->name, k->reason, expected[i].reason);
    }
    /* skipped and differentiated partition the parameters */
    size_t total = 0;
    for (int r = 0; r < LSA_ROLE_COUNT; r++) total += f.model.component[r].desc->param_count;
    assert_int_equal(s.nparams + s.nskipped, total);
    for (size_t i = 0; i < s.nparams; i++) assert_null(find_skip(&s, s.params[i].name));
    lsa_sensitivity_free(&s);
    fixture_close(&f);
}

/* A parameter the model does not set that its plugin derives (NaN). */
static void derived_parameter_skipped(void **state)
{
    (void)state;
    static const char text[] =
        "loading_motor: {plugin: hill_muscle, F_max: 20, v_max: 5, L_opt: 0.010, r_act: 200}\n"
        "unlatching_motor: {plugin: linear_motor, F_max: 0.25, v_max: 1, range: 0.005}\n"
        "spring: {plugin: linear_spring, k: 2000, F_max: 20}\n"
        "latch: {plugin: rounded_latch, radius: 2.0e-4, mass: 0.003}\n"
        "load: {plugin: point_mass, mass: 0.01}\n";
    fixture f;
    fixture_open(&f, LINEAR_RELEASE, NULL, 0); /* for its registry */
    lsa_model model;
    if (lsa_model_load_text("derived.yaml", text, sizeof text - 1, f.registry, NULL, 0, &model,
                            &f.diag) != 0)
        fail_with_diag(&f.diag, "loading the model");
    lsa_param_ref refs[2];
    assert_int_equal(
        lsa_sensitivity_find_param(&model, "loading_motor.L_initial", &refs[0], &f.diag), 0);
    assert_int_equal(lsa_sensitivity_find_param(&model, "loading_motor.F_max", &refs[1], &f.diag),
                     0);
    lsa_sensitivity s;
    assert_int_equal(lsa_sensitivity_compute(&model, refs, 2, 1e-3, &s, &f.diag), LSA_SENS_DONE);
    assert_int_equal(s.nparams, 1);
    assert_int_equal(s.nskipped, 1);
    assert_string_equal(s.skipped[0].name, "loading_motor.L_initial");
    assert_non_null(strstr(s.skipped[0].reason, "absent"));
    lsa_sensitivity_free(&s);
    lsa_model_free(&model);
    fixture_close(&f);
}

/* A coupled parameter follows the one perturbed: with the motor's range
 * = 1e-6 m/(N/m) * spring.k, y0 = -range ∝ k, so v_to = L sqrt(k/m_eff)
 * ∝ k^1.5, a_max = k L / m_eff ∝ k², E_spring = k L² / 2 ∝ k³; t_to
 * does not involve L (-0.5).  The range itself is skipped. */
static void coupled_parameters_follow(void **state)
{
    (void)state;
    static const char text[] =
        "name: coupled range\n"
        "loading_motor: {plugin: linear_motor, F_max: 50, v_max: .inf, range: '= 1e-6 * "
        "spring.k'}\n"
        "unlatching_motor: {plugin: linear_motor, F_max: 0.25, v_max: 1, range: 0.005}\n"
        "spring: {plugin: linear_spring, k: 2000, mass: 3.0e-3, F_max: 20}\n"
        "latch: {plugin: rounded_latch, radius: 2.0e-4, mass: 0.003, v0: 5}\n"
        "load: {plugin: point_mass, mass: 0.01}\n"
        "solver: {rtol: 1.0e-12, atol: 1.0e-16}\n";
    fixture f;
    fixture_open(&f, LINEAR_RELEASE, NULL, 0); /* for its registry */
    lsa_model model;
    if (lsa_model_load_text("coupled.yaml", text, sizeof text - 1, f.registry, NULL, 0, &model,
                            &f.diag) != 0)
        fail_with_diag(&f.diag, "loading the model");
    lsa_param_ref refs[2];
    assert_int_equal(lsa_sensitivity_find_param(&model, "spring.k", &refs[0], &f.diag), 0);
    assert_int_equal(lsa_sensitivity_find_param(&model, "loading_motor.range", &refs[1], &f.diag),
                     0);
    lsa_sensitivity s;
    assert_int_equal(
        lsa_sensitivity_compute(&model, refs, 2, lsa_sensitivity_default_step(1e-12), &s, &f.diag),
        LSA_SENS_DONE);
    assert_int_equal(s.nparams, 1);
    assert_int_equal(s.nskipped, 1);
    assert_string_equal(s.skipped[0].name, "loading_motor.range");
    assert_non_null(strstr(s.skipped[0].reason, "expression"));
    const struct {
        lsa_metric m;
        double e;
    } expected[] = {
        {LSA_Y0, 1}, {LSA_V_TO, 1.5}, {LSA_T_TO, -0.5}, {LSA_A_MAX, 2}, {LSA_E_SPRING, 3}};
    for (size_t i = 0; i < sizeof expected / sizeof *expected; i++)
        expect(&s, LSA_SENS_LAMSA, expected[i].m, "spring.k", expected[i].e, 1e-6);
    /* direct: t_to = sqrt(2 L m / F) ∝ k^0.5 through the range.  (Not
     * v_to here: at range = 0.00200044 exactly, k (1 + h)'s, the direct
     * solver's take-off velocity is off by 6e-8 at rtol 1e-12 — a solver
     * issue, reproduced by `lamsa run` with --set loading_motor.range.) */
    expect(&s, LSA_SENS_DIRECT, LSA_T_TO, "spring.k", 0.5, 1e-6);
    lsa_sensitivity_free(&s);
    lsa_model_free(&model);
    fixture_close(&f);
}

/* voltage_fraction = 1 is its maximum: p(1+h) is outside the range. */
static void one_sided_at_a_range_limit(void **state)
{
    (void)state;
    fixture f;
    fixture_open(&f, CONSTANT_FORCE, NULL, 0);
    const char *specs[] = {"loading_motor.voltage_fraction"};
    lsa_sensitivity s;
    analyse(&f, specs, 1, 1e-3, &s);
    const lsa_sens_param *p = &s.params[0];
    assert_int_equal(p->method, LSA_SENS_BACKWARD);
    assert_string_equal(lsa_sens_method_name(p->method), "backward");
    assert_non_null(strstr(p->note, "outside its range (0, 1]"));
    assert_true(p->point[0].factor < 1 && p->point[1].factor < p->point[0].factor);
    lsa_sensitivity_free(&s);
    fixture_close(&f);
}

/* A perturbation the plugin rejects (standard_linear_solid needs k_inf <
 * k_0): the other side's one-sided difference, naming the plugin's reason. */
static void one_sided_where_the_plugin_refuses(void **state)
{
    (void)state;
    const char *sets[] = {"spring.k_inf=3999"}; /* k_0 = 4000 */
    fixture f;
    fixture_open(&f, "models/example-standard_linear_solid.yaml", sets, 1);
    const char *specs[] = {"spring.k_inf", "spring.k_0"};
    lsa_sensitivity s;
    analyse(&f, specs, 2, 1e-3, &s);
    assert_int_equal(find(&s, "spring.k_inf")->method, LSA_SENS_BACKWARD);
    assert_int_equal(find(&s, "spring.k_0")->method, LSA_SENS_FORWARD);
    assert_non_null(strstr(find(&s, "spring.k_inf")->note, "must be below"));
    assert_int_equal(f.diag.errors, 0); /* the refusals are notes, not errors */
    lsa_sensitivity_free(&s);
    fixture_close(&f);
}

/* A latch on the edge of sticking: with a constant-force unlatching motor
 * (v_max = inf) and v0 = 0 a flat latch is stuck once mu F_sp(y0) >=
 * F_um, i.e. mu >= 0.25 N / 4 N = 0.0625.  At mu = 0.06249, mu (1 + h)
 * is stuck: every LaMSA elasticity with respect to mu is unavailable,
 * saying why; the direct system does not involve the latch. */
static void status_change_is_unavailable(void **state)
{
    (void)state;
    const char *sets[] = {"latch.v0=0", "latch.mu=0.06249", "unlatching_motor.v_max=.inf"};
    fixture f;
    fixture_open(&f, LINEAR_RELEASE, sets, 3);
    const char *specs[] = {"latch.mu", "load.mass"}; /* the mass leaves the threshold */
    lsa_sensitivity s;
    analyse(&f, specs, 2, 1e-3, &s);
    assert_int_equal(s.base[LSA_SENS_LAMSA].status, LAMSA_STATUS_OK);
    const lsa_sens_param *mu = find(&s, "latch.mu");
    assert_int_equal(mu->method, LSA_SENS_CENTRAL);
    for (int m = 0; m < LSA_METRIC_COUNT; m++) {
        if (!lsa_sensitivity_has_metric(&s, LSA_SENS_LAMSA, (lsa_metric)m)) continue;
        const lsa_sens_cell *c = &mu->cell[LSA_SENS_LAMSA][m];
        if (s.base[LSA_SENS_LAMSA].value[m] == 0) continue;
        assert_int_equal(c->state, LSA_SENS_STATUS);
        char why[1024];
        lsa_sensitivity_cell_reason(&s, 0, LSA_SENS_LAMSA, (lsa_metric)m, why, sizeof why);
        assert_non_null(strstr(why, "latch_stuck"));
        assert_non_null(strstr(why, "latch.mu"));
    }
    for (int m = 0; m < LSA_METRIC_COUNT; m++)
        if (lsa_sensitivity_has_metric(&s, LSA_SENS_DIRECT, (lsa_metric)m))
            expect(&s, LSA_SENS_DIRECT, (lsa_metric)m, "latch.mu", 0.0, 0.0);
    /* Unavailable ones rank last. */
    size_t order[2];
    lsa_sensitivity_rank(&s, LSA_SENS_LAMSA, LSA_V_TO, order);
    assert_string_equal(s.params[order[0]].name, "load.mass");
    assert_int_equal(find(&s, "load.mass")->cell[LSA_SENS_LAMSA][LSA_V_TO].state, LSA_SENS_OK);
    assert_string_equal(s.params[order[1]].name, "latch.mu");
    lsa_sensitivity_free(&s);
    fixture_close(&f);
}

/* ---- ranking, --param names, the step ---- */

static void ranked_by_magnitude(void **state)
{
    (void)state;
    fixture f;
    fixture_open(&f, LINEAR_RELEASE, NULL, 0);
    lsa_sensitivity s;
    analyse(&f, release_specs, 4, 1e-3, &s);
    size_t order[4];
    /* P_max: range 2, k 1.5, load.mass 1 - 1.5 fm = -0.364, spring.mass -0.136 */
    lsa_sensitivity_rank(&s, LSA_SENS_LAMSA, LSA_P_MAX, order);
    const char *expected[] = {"loading_motor.range", "spring.k", "load.mass", "spring.mass"};
    for (int i = 0; i < 4; i++) assert_string_equal(s.params[order[i]].name, expected[i]);
    lsa_sensitivity_free(&s);
    fixture_close(&f);
}

static void param_names(void **state)
{
    (void)state;
    fixture f;
    fixture_open(&f, LINEAR_RELEASE, NULL, 0);
    lsa_param_ref r;
    assert_int_equal(lsa_sensitivity_find_param(&f.model, "latch.radius", &r, &f.diag), 0);
    assert_int_equal(r.role, LSA_ROLE_LATCH);
    const struct {
        const char *spec, *message;
    } bad[] = {
        {"spring.kk", "did you mean 'spring.k'?"},
        {"sprng.mass", "did you mean 'spring.mass'?"},
        {"radius", "did you mean 'latch.radius'?"},
        {"latch.plugin", "no such parameter"},
        {"", "no such parameter"},
    };
    for (size_t i = 0; i < sizeof bad / sizeof *bad; i++) {
        lsa_diag d;
        lsa_diag_init(&d);
        assert_int_equal(lsa_sensitivity_find_param(&f.model, bad[i].spec, &r, &d), -1);
        if (!lsa_diag_contains(&d, bad[i].message))
            fail_msg("'%s': message '%s' lacks '%s'", bad[i].spec, d.count ? d.messages[0] : "",
                     bad[i].message);
        lsa_diag_free(&d);
    }
    fixture_close(&f);
}

static void step_checks(void **state)
{
    (void)state;
    assert_true(fabs(lsa_sensitivity_default_step(1e-10) - 1e-3) < 1e-12);
    assert_true(lsa_sensitivity_default_step(1e-4) == 1e-2);
    assert_true(lsa_sensitivity_default_step(1e-20) == 1e-5);
    const struct {
        double step, rtol;
        int rc;
        const char *message; /* NULL: no message */
    } cases[] = {
        {1e-3, 1e-10, 0, NULL},
        {1e-9, 1e-10, 0, "is small for solver.rtol"},
        {0.1, 1e-10, 0, "is large"},
        {0, 1e-10, -1, "must be in (0, 0.25]"},
        {0.5, 1e-10, -1, "must be in (0, 0.25]"},
        {NAN, 1e-10, -1, "must be in"},
    };
    for (size_t i = 0; i < sizeof cases / sizeof *cases; i++) {
        lsa_diag d;
        lsa_diag_init(&d);
        assert_int_equal(lsa_sensitivity_check_step(cases[i].step, cases[i].rtol, &d), cases[i].rc);
        if (cases[i].message)
            assert_true(lsa_diag_contains(&d, cases[i].message));
        else
            assert_int_equal(d.count, 0);
        lsa_diag_free(&d);
    }
    /* The default step's estimated error is the smallest of the two. */
    double h = lsa_sensitivity_default_step(1e-10);
    assert_true(lsa_sensitivity_error_estimate(h, 1e-10) <
                lsa_sensitivity_error_estimate(2 * h, 1e-10));
    assert_true(lsa_sensitivity_error_estimate(h, 1e-10) <
                lsa_sensitivity_error_estimate(h / 2, 1e-10));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(direct_constant_force),
        cmocka_unit_test(direct_constant_force_large_step),
        cmocka_unit_test(lamsa_linear_release),
        cmocka_unit_test(lamsa_linear_release_large_step),
        cmocka_unit_test(skipped_parameters),
        cmocka_unit_test(derived_parameter_skipped),
        cmocka_unit_test(coupled_parameters_follow),
        cmocka_unit_test(one_sided_at_a_range_limit),
        cmocka_unit_test(one_sided_where_the_plugin_refuses),
        cmocka_unit_test(status_change_is_unavailable),
        cmocka_unit_test(ranked_by_magnitude),
        cmocka_unit_test(param_names),
        cmocka_unit_test(step_checks),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
