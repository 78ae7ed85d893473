/* test_backends.c — the two integrator backends (solver.method arkode and
 * dopri5, docs/solver.md) cross-check each other: every reference case
 * (the load masses and motors of tests/reference/table-a1.csv and
 * fig3.csv) and every model in models/, run at rtol 1e-10 through both,
 * give the same status, the same metrics, and values that agree to
 * AGREEMENT relative.
 *
 * Why 5e-7: both backends must be within 1e-6 of the independent reference
 * at rtol 1e-10 (test_reference), so two correct ones may differ by up to
 * 2e-6; in fact they differ by at most 1.4e-7, in direct actuation's KE_max
 * at a take-off at the end of the motor's range (Table A1, 1 g, v_max = ∞),
 * where ARKODE's v_to is 7e-8 off the reference (its root found to ~100
 * ulps of t on a step whose later stages overshoot the range, the state
 * its interpolant's) and dopri5's 5e-11 (re-stepped to the located end);
 * everywhere else they agree to ~1e-8.  5e-7 keeps that case with a
 * margin and fails a backend error of the default tolerances' order (the
 * metrics move by ~1e-6 between rtol 1e-10 and 1e-8).
 */
#include <dirent.h>
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "fixture.h"

#define AGREEMENT 5e-7
#define TIGHT_RTOL "solver.rtol=1e-10"
#define TIGHT_ATOL "solver.atol=1e-14"

static double worst; /* the largest relative difference seen */

static void compare_results(const lsa_result *a, const lsa_result *b, const char *what)
{
    if (a->status != b->status)
        fail_msg("%s: status %s with arkode, %s with dopri5 (%s | %s)", what,
                 lsa_status_name(a->status), lsa_status_name(b->status), a->reason, b->reason);
    if (a->present != b->present) fail_msg("%s: the backends report different metrics", what);
    for (int m = 0; m < LSA_METRIC_COUNT; m++) {
        if (!lsa_result_has(a, (lsa_metric)m)) continue;
        double x = a->value[m], y = b->value[m], scale = fmax(fabs(x), fabs(y));
        double rel = x == y ? 0.0 : fabs(x - y) / scale;
        if (!(rel <= AGREEMENT))
            fail_msg("%s: %s = %.17g with arkode, %.17g with dopri5 (relative %.3g > %g)", what,
                     lsa_metric_table[m].name, x, y, rel, AGREEMENT);
        if (rel > worst) worst = rel;
    }
}

/* Runs `model` with `sets` through both backends and compares. */
static void cross_check(const char *model, const char *const *sets, size_t nsets, const char *what)
{
    const char *with[16];
    assert_true(nsets + 1 <= 16);
    fixture f[2];
    static const char *const methods[2] = {"solver.method=arkode", "solver.method=dopri5"};
    for (int b = 0; b < 2; b++) {
        for (size_t i = 0; i < nsets; i++) with[i] = sets[i];
        with[nsets] = methods[b];
        fixture_open(&f[b], model, with, nsets + 1);
        fixture_run(&f[b]);
    }
    char label[256];
    snprintf(label, sizeof label, "%s, LaMSA", what);
    compare_results(&f[0].lamsa, &f[1].lamsa, label);
    snprintf(label, sizeof label, "%s, direct", what);
    compare_results(&f[0].direct, &f[1].direct, label);
    fixture_close(&f[0]);
    fixture_close(&f[1]);
}

/* The Table A1 system at each load mass and motor of a reference file:
 * column 0 the load mass, for each of the three motors. */
static void reference_masses(const char *file)
{
    FILE *in = fopen(source_path(file), "r");
    assert_non_null(in);
    char line[4096];
    assert_non_null(fgets(line, sizeof line, in)); /* header */
    static const char *const motors[3][2] = {
        {"loading_motor.v_max=5", "loading_motor.r_act=200"},
        {"loading_motor.v_max=.inf", "loading_motor.r_act=200"},
        {"loading_motor.v_max=5", "loading_motor.r_act=.inf"}};
    int rows = 0;
    double last = NAN;
    while (fgets(line, sizeof line, in)) {
        double mass = strtod(line, NULL);
        if (!(mass > 0) || mass == last) continue; /* table-a1 repeats a mass per motor */
        last = mass;
        for (int k = 0; k < 3; k++) {
            char set_mass[64], what[128];
            snprintf(set_mass, sizeof set_mass, "load.mass=%.17g", mass);
            snprintf(what, sizeof what, "%s: m = %g, %s %s", file, mass, motors[k][0],
                     motors[k][1]);
            const char *sets[] = {set_mass, motors[k][0], motors[k][1], TIGHT_RTOL, TIGHT_ATOL};
            cross_check("models/cook2022-table-a1.yaml", sets, 5, what);
        }
        rows++;
    }
    fclose(in);
    assert_true(rows >= 5);
}

static void table_a1_cases_agree(void **state)
{
    (void)state;
    reference_masses("tests/reference/table-a1.csv");
}

static void fig3_cases_agree(void **state)
{
    (void)state;
    reference_masses("tests/reference/fig3.csv");
}

static int yaml_name(const char *name)
{
    size_t n = strlen(name);
    return n > 5 && strcmp(name + n - 5, ".yaml") == 0;
}

/* Every model in models/, at its own settings and at rtol 1e-10. */
static void example_models_agree(void **state)
{
    (void)state;
    DIR *dir = opendir(source_path("models"));
    assert_non_null(dir);
    int models = 0;
    for (struct dirent *e; (e = readdir(dir)) != NULL;) {
        if (!yaml_name(e->d_name)) continue;
        char path[512];
        snprintf(path, sizeof path, "models/%s", e->d_name);
        const char *tight[] = {TIGHT_RTOL, TIGHT_ATOL};
        cross_check(path, tight, 2, path);
        models++;
    }
    closedir(dir);
    assert_true(models >= 10);
    printf("largest relative difference between the backends: %.3g\n", worst);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(table_a1_cases_agree),
        cmocka_unit_test(fig3_cases_agree),
        cmocka_unit_test(example_models_agree),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
