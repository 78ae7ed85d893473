/* test_model_with_units.c — values written with a unit (core/model/
 * units.c, docs/model-format.md section 4): conversions against their
 * closed forms (1 g = 1e-3 kg, 1 mm = 1e-3 m, T/K = t/degC + 273.15), a
 * model file, --set and sweep axes with units, the errors, and loads with
 * units in several threads at once. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <string.h>

#include "model/units.h"
#include "support.h"

#ifndef GOOD_MODEL_DIR
#error "GOOD_MODEL_DIR must name the directory of good model files"
#endif

#define TABLE_A1 GOOD_MODEL_DIR "/table-a1.yaml"
#define TABLE_A1_UNITS GOOD_MODEL_DIR "/table-a1-units.yaml"

enum { THREADS = 8 };

/* |a - b| within a few ulps of b. */
static void assert_close(double a, double b)
{
    if (!(fabs(a - b) <= 1e-15 * fabs(b))) fail_msg("%.17g is not %.17g", a, b);
}

static double converted(double value, const char *unit, const char *to)
{
    double out = NAN;
    assert_int_equal(lsa_unit_convert(value, unit, to, &out), LSA_UNIT_OK);
    return out;
}

/* ---- conversions ---- */

/* The brief's examples exactly: the double nearest the closed form. */
static void test_exact_conversions(void **state)
{
    (void)state;
    assert_true(converted(10, "g", "kg") == 0.01);
    assert_true(converted(0.2, "mm", "m") == 2e-4);
    assert_true(converted(20, "degC", "K") == 293.15);
    assert_true(converted(5, "m/s", "m/s") == 5);
    assert_true(converted(50, "%", "") == 0.5);
    assert_true(converted(2, "kN/m", "N/m") == 2000);
    assert_true(converted(1, "N s/m", "kg/s") == 1);
}

static void test_close_conversions(void **state)
{
    (void)state;
    assert_close(converted(36, "km/h", "m/s"), 36 * 1000.0 / 3600);
    assert_close(converted(90, "degree", "rad"), 2 * atan(1.0)); /* pi/2 */
    assert_close(converted(3, "µm", "m"), 3e-6);
    assert_close(converted(1, "g/cm^3", "kg/m^3"), 1000);
    assert_close(converted(2, "ms", "s"), 2e-3);
}

/* A free variable's unit: the SI unit of the written unit's dimension. */
static void test_any_unit_is_si(void **state)
{
    (void)state;
    assert_true(converted(10, "g", lsa_unit_any) == 0.01);
    assert_true(converted(20, "degC", lsa_unit_any) == 293.15);
    assert_close(converted(3, "mm/ms", lsa_unit_any), 3);
    assert_close(converted(250, "mN", lsa_unit_any), 0.25);
    assert_true(converted(50, "%", lsa_unit_any) == 0.5);
    assert_true(converted(7, "m", lsa_unit_any) == 7);
}

static void test_conversion_errors(void **state)
{
    (void)state;
    double out = 42;
    assert_int_equal(lsa_unit_convert(3, "mm", "kg", &out), LSA_UNIT_MISMATCH);
    assert_int_equal(lsa_unit_convert(3, "m", "", &out), LSA_UNIT_MISMATCH);
    assert_int_equal(lsa_unit_convert(3, "gramm", "kg", &out), LSA_UNIT_UNKNOWN);
    assert_int_equal(lsa_unit_convert(3, "g g g (", "kg", &out), LSA_UNIT_UNKNOWN);
    assert_int_equal(lsa_unit_convert(10, "2 g", "kg", &out), LSA_UNIT_SCALED);
    assert_int_equal(lsa_unit_convert(10, "1e-3 kg", "kg", &out), LSA_UNIT_SCALED);
    assert_int_equal(lsa_unit_convert(10, "1", "", &out), LSA_UNIT_SCALED);
    assert_int_equal(lsa_unit_convert(1, "kg @ 5", "kg", &out), LSA_UNIT_SCALED);
    assert_true(out == 42);
    assert_true(converted(200, "1/ms", "1/s") == 200000);
}

/* ---- a model file ---- */

/* table-a1-units.yaml is table-a1.yaml written in g, mm, mN, N/mm: every
 * value is the SI one (exactly: each conversion's closed form). */
static void test_table_a1_with_units(void **state)
{
    test_fixture *f = *state;
    test_assert_loads(f, TABLE_A1_UNITS, NULL, 0);
    static const struct {
        lsa_role role;
        const char *param;
        double si;
    } values[] = {
        {LSA_ROLE_LOADING_MOTOR, "F_max", 20},
        {LSA_ROLE_LOADING_MOTOR, "v_max", 5},
        {LSA_ROLE_LOADING_MOTOR, "L_opt", 0.010},
        {LSA_ROLE_LOADING_MOTOR, "L_initial", 0.010},
        {LSA_ROLE_LOADING_MOTOR, "r_act", 200},
        {LSA_ROLE_UNLATCHING_MOTOR, "F_max", 0.25},
        {LSA_ROLE_UNLATCHING_MOTOR, "v_max", 1},
        {LSA_ROLE_UNLATCHING_MOTOR, "range", 0.005},
        {LSA_ROLE_SPRING, "k0", 2000},
        {LSA_ROLE_SPRING, "l_c", 0.010},
        {LSA_ROLE_SPRING, "F_max", 20},
        {LSA_ROLE_SPRING, "mass", 2.0e-5},
        {LSA_ROLE_LATCH, "radius", 2.0e-4},
        {LSA_ROLE_LATCH, "mass", 0.003},
        {LSA_ROLE_LOAD, "mass", 0.01},
    };
    for (size_t i = 0; i < sizeof values / sizeof values[0]; i++) {
        double v = test_value(f, values[i].role, values[i].param);
        if (v != values[i].si)
            fail_msg("%s: %.17g, expected %.17g", values[i].param, v, values[i].si);
    }
    lsa_pos mass = test_value_pos(f, LSA_ROLE_LOAD, "mass");
    assert_int_equal(mass.line, 9);
}

static void test_set_with_unit(void **state)
{
    test_fixture *f = *state;
    const char *sets[] = {"load.mass=3 g", "latch.radius = 0.3 mm ", "latch.mu=5 %"};
    test_assert_loads(f, TABLE_A1, sets, 3);
    assert_true(test_value(f, LSA_ROLE_LOAD, "mass") == 0.003);
    assert_close(test_value(f, LSA_ROLE_LATCH, "radius"), 3e-4);
    assert_close(test_value(f, LSA_ROLE_LATCH, "mu"), 0.05);
}

static const test_set_error set_errors[] = {
    {"load.mass=3 mm", "--set 'load.mass=3 mm': error: mass in load "
                       "(point_mass): cannot convert 'mm' to kg (in '3 "
                       "mm'); expected a number in SI units (kg), or a "
                       "number and a unit convertible to kg (NUMBER UNIT)"},
    {"load.mass=3 gramm", "error: mass in load (point_mass): unknown unit "
                          "'gramm' (in '3 gramm')"},
    {"load.mass=3g", "error: mass in load (point_mass): expected a number in "
                     "SI units (kg), or a number and a unit convertible to "
                     "kg (NUMBER UNIT), got '3g'"},
    {"load.mass=10 2 g", "error: mass in load (point_mass): a unit is "
                         "written without a number or an offset ('@'), got "
                         "'2 g' (in '10 2 g')"},
    {"load.mass=-3 g", "error: mass in load (point_mass): -3 g is out of "
                       "range; expected a value > 0 kg"},
};

static void test_set_unit_errors(void **state)
{
    test_assert_set_errors(state, TABLE_A1, set_errors, sizeof set_errors / sizeof set_errors[0]);
}

/* A file's error names its position, the written unit and the SI one. */
static void test_file_unit_errors(void **state)
{
    test_fixture *f = *state;
    static const char text[] =
        "loading_motor: {plugin: hill_muscle, F_max: 20 mm, v_max: 5, L_opt: "
        "0.01, r_act: 200}\n"
        "unlatching_motor: {plugin: linear_motor, F_max: 0.25, v_max: 1, "
        "range: 5 mmm}\n"
        "spring: {plugin: exponential_spring, k0: 2000, l_c: 0.010}\n"
        "latch: {plugin: rounded_latch, radius: 2e-4, mass: 0.003, mu: 2 "
        "s}\n"
        "load: {plugin: point_mass, mass: 0.01}\n";
    int status = test_load_text(f->registry, "u.yaml", text, NULL, 0, &f->model, &f->diag);
    static const char *const expect[] = {
        "u.yaml:1:45: error: F_max in loading_motor (hill_muscle): cannot "
        "convert 'mm' to N (in '20 mm')",
        "u.yaml:2:72: error: range in unlatching_motor (linear_motor): "
        "unknown unit 'mmm' (in '5 mmm')",
        "u.yaml:4:63: error: mu in latch (rounded_latch): cannot convert 's' "
        "to a dimensionless number (in '2 s')",
    };
    test_assert_errors(f, status, expect, sizeof expect / sizeof expect[0]);
}

/* ---- sweep axes ---- */

static const char sweep_text[] =
    "sweep:\n"
    "  load.mass: {logspace: [0.01 g, 1 kg, 41]}\n"
    "  spring.k0: [1000, 2 kN/m, 3000]\n"
    "  latch.radius: {linspace: [0.1 mm, 3e-4, 3]}\n"
    "  s: [1 g, 2 g]\n"
    "loading_motor: {plugin: hill_muscle, F_max: 20, v_max: 5, L_opt: 0.01, "
    "r_act: 200}\n"
    "unlatching_motor: {plugin: linear_motor, F_max: 0.25, v_max: 1, range: "
    "0.005}\n"
    "spring: {plugin: exponential_spring, k0: 2000, l_c: 0.010}\n"
    "latch: {plugin: rounded_latch, mass: \"= 3 * s\"}\n"
    "load: {plugin: point_mass}\n";

static const lsa_sweep_axis *axis(const test_fixture *f, const char *name)
{
    for (size_t k = 0; k < f->model.sweep.naxes; k++)
        if (strcmp(f->model.sweep.axes[k].name, name) == 0) return &f->model.sweep.axes[k];
    fail_msg("no axis %s", name);
    return NULL;
}

static void test_sweep_axes_with_units(void **state)
{
    test_fixture *f = *state;
    int status = test_load_text(f->registry, "s.yaml", sweep_text, NULL, 0, &f->model, &f->diag);
    if (status != 0) test_diag_print(&f->diag);
    assert_int_equal(status, 0);
    /* logspace from 1e-5 kg to 1 kg: 1e-5 * (1e5)^(k/40) */
    const lsa_sweep_axis *mass = axis(f, "load.mass");
    assert_int_equal(mass->count, 41);
    assert_close(mass->values[0], 1e-5);
    assert_true(mass->values[40] == 1);
    for (size_t k = 1; k < 40; k++) assert_close(mass->values[k], 1e-5 * pow(1e5, (double)k / 40));
    const lsa_sweep_axis *k0 = axis(f, "spring.k0");
    assert_true(k0->values[0] == 1000 && k0->values[1] == 2000 && k0->values[2] == 3000);
    const lsa_sweep_axis *radius = axis(f, "latch.radius");
    assert_close(radius->values[0], 1e-4);
    assert_close(radius->values[1], 2e-4);
    assert_true(radius->values[2] == 3e-4);
    const lsa_sweep_axis *s = axis(f, "s"); /* a free variable: in kg */
    assert_true(s->values[0] == 0.001 && s->values[1] == 0.002);
}

static void test_sweep_unit_errors(void **state)
{
    test_fixture *f = *state;
    static const char text[] = "sweep:\n"
                               "  load.mass: {logspace: [0.01 mm, 1 kg, 3]}\n"
                               "  spring.k0: [1000, 2 kN]\n"
                               "  s: {logspace: [-1 g, 1 g, 3]}\n"
                               "loading_motor: {plugin: hill_muscle, F_max: 20, v_max: 5, L_opt: "
                               "0.01, r_act: 200}\n"
                               "unlatching_motor: {plugin: linear_motor, F_max: 0.25, v_max: 1, "
                               "range: 0.005}\n"
                               "spring: {plugin: exponential_spring, l_c: 0.010}\n"
                               "latch: {plugin: rounded_latch, radius: 2e-4, mass: \"= 3 * s\"}\n"
                               "load: {plugin: point_mass}\n";
    int status = test_load_text(f->registry, "e.yaml", text, NULL, 0, &f->model, &f->diag);
    static const char *const expect[] = {
        "e.yaml:2:26: error: mass in the sweep of load (point_mass): cannot "
        "convert 'mm' to kg (in '0.01 mm')",
        "e.yaml:3:21: error: k0 in the sweep of spring (exponential_spring): "
        "cannot convert 'kN' to N/m (in '2 kN')",
        "e.yaml:4:18: error: sweep axis 's': logspace [first, last, count]: "
        "first must be a number > 0, got '-1 g'",
    };
    test_assert_errors(f, status, expect, sizeof expect / sizeof expect[0]);
}

/* ---- threads ---- */

typedef struct loader_thread {
    const lsa_registry *registry;
    int wrong;
} loader_thread;

static void *load_with_units(void *arg)
{
    loader_thread *t = arg;
    for (int round = 0; round < 4; round++) {
        lsa_diag diag;
        lsa_diag_init(&diag);
        lsa_model m;
        const char *sets[] = {"load.mass=7 g"};
        if (lsa_model_load(TABLE_A1_UNITS, t->registry, sets, 1, &m, &diag) != 0) {
            t->wrong++;
        } else {
            const lsa_model_component *load = &m.component[LSA_ROLE_LOAD];
            int i = test_param_index_of(load->desc, "mass");
            t->wrong += load->values[i] != 0.007;
            lsa_model_free(&m);
        }
        lsa_diag_free(&diag);
    }
    return NULL;
}

static void test_threads(void **state)
{
    test_fixture *f = *state;
    pthread_t threads[THREADS];
    loader_thread work[THREADS];
    for (int i = 0; i < THREADS; i++) {
        work[i] = (loader_thread){f->registry, 0};
        assert_int_equal(pthread_create(&threads[i], NULL, load_with_units, &work[i]), 0);
    }
    int wrong = 0;
    for (int i = 0; i < THREADS; i++) {
        pthread_join(threads[i], NULL);
        wrong += work[i].wrong;
    }
    assert_int_equal(wrong, 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_exact_conversions),
        cmocka_unit_test(test_close_conversions),
        cmocka_unit_test(test_any_unit_is_si),
        cmocka_unit_test(test_conversion_errors),
        TEST_FIXTURE_TEST(test_table_a1_with_units),
        TEST_FIXTURE_TEST(test_set_with_unit),
        TEST_FIXTURE_TEST(test_set_unit_errors),
        TEST_FIXTURE_TEST(test_file_unit_errors),
        TEST_FIXTURE_TEST(test_sweep_axes_with_units),
        TEST_FIXTURE_TEST(test_sweep_unit_errors),
        TEST_FIXTURE_TEST(test_threads),
    };
    return cmocka_run_group_tests(tests, test_fixture_group_setup, test_fixture_group_teardown);
}
