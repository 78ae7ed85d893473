/* test_model_sweep.c — the sweep: section and expression parameters
 * (docs/model-format.md, section 9): axes and their values against the
 * closed forms, point coordinates, expressions at points against values
 * worked out by hand, lsa_model_point / lsa_model_apply_expressions,
 * --set expressions, and lsa_model_point from several threads at once. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "model/expr_syntax.h"
#include "support.h"

#ifndef GOOD_MODEL_DIR
#error "GOOD_MODEL_DIR must name the directory of good model files"
#endif

#define SWEEP GOOD_MODEL_DIR "/sweep.yaml"
#define COUPLED GOOD_MODEL_DIR "/coupled.yaml"
#define TABLE_A1 GOOD_MODEL_DIR "/table-a1.yaml"

/* sweep.yaml: load.mass {logspace: [1e-5, 1, 25]}, spring.k0 {linspace:
 * [1000, 4000, 7]}, loading_motor.r_act [200, .inf], s {linspace: [0.5, 2,
 * 4]}; latch.radius = 2e-4 * (load.mass / 0.01)^(1/3), latch.mass = 0.003
 * * s. */
enum { N_MASS = 25, N_K0 = 7, N_RACT = 2, N_S = 4 };
#define POINTS (N_MASS * N_K0 * N_RACT * N_S)

static void assert_loads_text(test_fixture *f, const char *text, const char *const *sets,
                              size_t nsets)
{
    int status = test_load_text(f->registry, "text.yaml", text, sets, nsets, &f->model, &f->diag);
    if (status != 0 || f->diag.errors != 0) test_diag_print(&f->diag);
    assert_int_equal(status, 0);
}

static int index_of(const test_fixture *f, lsa_role role, const char *name)
{
    return test_param_index_of(f->model.component[role].desc, name);
}

static double point_value(const test_fixture *f, const lsa_point_values *v, lsa_role role,
                          const char *name)
{
    return v->values[role][index_of(f, role, name)];
}

/* |a - b| within a few ulps of b. */
static void assert_close(double a, double b)
{
    if (!(fabs(a - b) <= 1e-15 * fabs(b))) fail_msg("%.17g is not %.17g", a, b);
}

/* ---- the closed forms ---- */

static double logspace_value(size_t k)
{
    return 1.0e-5 * pow(1.0 / 1.0e-5, (double)k / (N_MASS - 1));
}

static double linspace_value(double a, double b, size_t n, size_t k)
{
    return a + (double)k * (b - a) / (double)(n - 1);
}

/* Point p's index on each axis: row-major, the last axis fastest. */
static void indices(size_t p, size_t i[4])
{
    i[3] = p % N_S;
    i[2] = (p / N_S) % N_RACT;
    i[1] = (p / (N_S * N_RACT)) % N_K0;
    i[0] = p / (N_S * N_RACT * N_K0);
}

static double radius_of(double mass) { return 2e-4 * cbrt(mass / 0.01); }

/* ---- the section ---- */

static void test_axes(void **state)
{
    test_fixture *f = *state;
    test_assert_loads(f, SWEEP, NULL, 0);
    const lsa_sweep *s = &f->model.sweep;
    assert_int_equal(s->naxes, 4);
    assert_int_equal(s->points, POINTS);
    static const char *const names[] = {"load.mass", "spring.k0", "loading_motor.r_act", "s"};
    static const int roles[] = {LSA_ROLE_LOAD, LSA_ROLE_SPRING, LSA_ROLE_LOADING_MOTOR, -1};
    static const size_t counts[] = {N_MASS, N_K0, N_RACT, N_S};
    static const lsa_axis_spacing spacing[] = {LSA_AXIS_LOGSPACE, LSA_AXIS_LINSPACE, LSA_AXIS_LIST,
                                               LSA_AXIS_LINSPACE};
    for (size_t k = 0; k < 4; k++) {
        assert_string_equal(s->axes[k].name, names[k]);
        assert_int_equal(s->axes[k].role, roles[k]);
        assert_int_equal(s->axes[k].count, counts[k]);
        assert_int_equal(s->axes[k].spacing, spacing[k]);
        assert_string_equal(s->axes[k].pos.file, SWEEP);
        assert_int_equal(s->axes[k].pos.line, 5 + (int)k);
        assert_int_equal(s->axes[k].pos.column, 3);
    }
    assert_int_equal(s->axes[0].param, index_of(f, LSA_ROLE_LOAD, "mass"));
    assert_int_equal(s->axes[3].param, -1);
    for (size_t k = 0; k < N_MASS; k++) assert_close(s->axes[0].values[k], logspace_value(k));
    assert_true(s->axes[0].values[0] == 1.0e-5); /* the ends exactly */
    assert_true(s->axes[0].values[N_MASS - 1] == 1.0);
    for (size_t k = 0; k < N_K0; k++)
        assert_close(s->axes[1].values[k], linspace_value(1000, 4000, N_K0, k));
    assert_true(s->axes[2].values[0] == 200);
    assert_true(isinf(s->axes[2].values[1]));
    for (size_t k = 0; k < N_S; k++)
        assert_close(s->axes[3].values[k], linspace_value(0.5, 2, N_S, k));
}

static void test_coordinates(void **state)
{
    test_fixture *f = *state;
    test_assert_loads(f, SWEEP, NULL, 0);
    static const size_t points[] = {0, 1, 3, 4, 7, 8, 55, 56, 57, 700, 1001, POINTS - 1};
    for (size_t n = 0; n < sizeof points / sizeof points[0]; n++) {
        double coord[4];
        size_t i[4];
        lsa_sweep_coordinates(&f->model.sweep, points[n], coord);
        indices(points[n], i);
        assert_close(coord[0], logspace_value(i[0]));
        assert_close(coord[1], linspace_value(1000, 4000, N_K0, i[1]));
        assert_true(coord[2] == (i[2] ? INFINITY : 200));
        assert_close(coord[3], linspace_value(0.5, 2, N_S, i[3]));
    }
}

/* The model's values are point 0's, expressions evaluated. */
static void test_model_values_are_point_0(void **state)
{
    test_fixture *f = *state;
    test_assert_loads(f, SWEEP, NULL, 0);
    assert_true(test_value(f, LSA_ROLE_LOAD, "mass") == 1.0e-5);
    assert_true(test_value(f, LSA_ROLE_SPRING, "k0") == 1000);
    assert_true(test_value(f, LSA_ROLE_LOADING_MOTOR, "r_act") == 200);
    assert_close(test_value(f, LSA_ROLE_LATCH, "radius"), radius_of(1.0e-5));
    assert_close(test_value(f, LSA_ROLE_LATCH, "mass"), 0.003 * 0.5);
    assert_true(test_value(f, LSA_ROLE_LOADING_MOTOR, "F_max") == 20);
    /* A swept value's position is its axis's; a computed one's, its
     * expression's. */
    const lsa_model_component *load = &f->model.component[LSA_ROLE_LOAD];
    assert_int_equal(load->value_pos[index_of(f, LSA_ROLE_LOAD, "mass")].line, 5);
    assert_int_equal(f->model.sweep.nexpressions, 2);
    const lsa_expression *e = &f->model.sweep.expressions[0];
    assert_int_equal(e->role, LSA_ROLE_LATCH);
    assert_string_equal(e->text, "2e-4 * (load.mass / 0.01)^(1/3)");
    assert_int_equal(e->nnames, 1);
    assert_string_equal(e->names[0], "load.mass");
    assert_int_equal(e->pos.line, 12);
    assert_int_equal(e->pos.column, 40);
    assert_int_equal(e->text_column, 43); /* after the quote and "= " */
    assert_string_equal(f->model.sweep.expressions[1].names[0], "s");
}

static void test_points(void **state)
{
    test_fixture *f = *state;
    test_assert_loads(f, SWEEP, NULL, 0);
    lsa_point_values v;
    lsa_diag d;
    lsa_diag_init(&d);
    assert_int_equal(lsa_point_values_alloc(&f->model, &v), 0);
    static const size_t points[] = {0, 5, 57, 333, 1000, POINTS - 1};
    for (size_t n = 0; n < sizeof points / sizeof points[0]; n++) {
        size_t i[4];
        indices(points[n], i);
        assert_int_equal(lsa_model_point(&f->model, points[n], &v, &d), 0);
        double mass = point_value(f, &v, LSA_ROLE_LOAD, "mass");
        assert_close(mass, logspace_value(i[0]));
        assert_close(point_value(f, &v, LSA_ROLE_SPRING, "k0"),
                     linspace_value(1000, 4000, N_K0, i[1]));
        assert_true(point_value(f, &v, LSA_ROLE_LOADING_MOTOR, "r_act") == (i[2] ? INFINITY : 200));
        /* isometric scaling: R = 2e-4 m (m / 10 g)^(1/3) */
        assert_close(point_value(f, &v, LSA_ROLE_LATCH, "radius"), radius_of(mass));
        assert_close(point_value(f, &v, LSA_ROLE_LATCH, "mass"),
                     0.003 * linspace_value(0.5, 2, N_S, i[3]));
        assert_true(point_value(f, &v, LSA_ROLE_SPRING, "l_c") == 0.010);
    }
    assert_int_equal(d.count, 0);
    assert_int_equal(lsa_model_point(&f->model, POINTS, &v, &d), -1);
    assert_int_equal(d.errors, 1);
    assert_string_equal(lsa_diag_last_error(&d), "point 1400 is beyond the sweep's 1400 points");
    lsa_diag_free(&d);
    lsa_point_values_free(&v);
    lsa_point_values_free(&v); /* freeing twice is safe */
}

/* Chained expressions, written in the reverse of their order. */
static void test_chain(void **state)
{
    test_fixture *f = *state;
    test_assert_loads(f, COUPLED, NULL, 0);
    const lsa_sweep *s = &f->model.sweep;
    assert_int_equal(s->naxes, 0);
    assert_int_equal(s->points, 1);
    assert_int_equal(s->nexpressions, 3);
    assert_int_equal(s->expressions[0].role, LSA_ROLE_SPRING);
    assert_int_equal(s->expressions[1].role, LSA_ROLE_LOAD);
    assert_int_equal(s->expressions[2].role, LSA_ROLE_LATCH);
    /* k0 = 100 F_max = 2000; m = k0 / 2e5 = 0.01; R = 2e-4 (m/0.01)^(1/3) */
    assert_true(test_value(f, LSA_ROLE_SPRING, "k0") == 2000);
    assert_true(test_value(f, LSA_ROLE_LOAD, "mass") == 0.01);
    assert_true(test_value(f, LSA_ROLE_LATCH, "radius") == 2e-4);
    lsa_point_values v;
    assert_int_equal(lsa_point_values_alloc(&f->model, &v), 0);
    assert_int_equal(lsa_model_point(&f->model, 0, &v, &f->diag), 0);
    assert_true(point_value(f, &v, LSA_ROLE_LATCH, "radius") == 2e-4);
    lsa_point_values_free(&v);
}

/* After a caller changes an input, the chain follows it. */
static void test_apply_expressions(void **state)
{
    test_fixture *f = *state;
    test_assert_loads(f, COUPLED, NULL, 0);
    lsa_point_values v;
    lsa_diag d;
    lsa_diag_init(&d);
    assert_int_equal(lsa_point_values_alloc(&f->model, &v), 0);
    v.values[LSA_ROLE_LOADING_MOTOR][index_of(f, LSA_ROLE_LOADING_MOTOR, "F_max")] = 40;
    assert_int_equal(lsa_model_apply_expressions(&f->model, &v, &d), 0);
    assert_int_equal(d.count, 0);
    assert_true(point_value(f, &v, LSA_ROLE_SPRING, "k0") == 4000);
    assert_true(point_value(f, &v, LSA_ROLE_LOAD, "mass") == 0.02);
    assert_close(point_value(f, &v, LSA_ROLE_LATCH, "radius"), 2e-4 * cbrt(2.0));
    /* the model itself is unchanged */
    assert_true(test_value(f, LSA_ROLE_SPRING, "k0") == 2000);
    v.values[LSA_ROLE_LOADING_MOTOR][index_of(f, LSA_ROLE_LOADING_MOTOR, "F_max")] = -1;
    assert_int_equal(lsa_model_apply_expressions(&f->model, &v, &d), -1);
    assert_int_equal(d.errors, 1);
    assert_non_null(strstr(lsa_diag_last_error(&d), "spring.k0 = -100 is out of range; expected "
                                                    "a value > 0"));
    lsa_diag_free(&d);
    lsa_point_values_free(&v);
}

static const char s_model[] =
    "sweep: {s: [1, -1, 2]}\n"
    "loading_motor: {plugin: hill_muscle, F_max: 20, v_max: 5, L_opt: 0.01, "
    "r_act: 200}\n"
    "unlatching_motor: {plugin: linear_motor, F_max: 0.25, v_max: 1, "
    "range: 0.005}\n"
    "spring: {plugin: exponential_spring, k0: 2000, l_c: 0.010}\n"
    "latch: {plugin: rounded_latch, radius: \"= 2e-4 * s\", mass: 0.003}\n"
    "load: {plugin: point_mass, mass: 0.01}\n";

/* Names are used as written (a free variable may contain "__"), and the
 * syntax's constants and functions are libmatheval's: 1_pi is 1/pi,
 * step(x) 1 for x >= 0, sec(x) 1/cos(x), and (a^b)^c needs its
 * parentheses. */
static void test_names_and_functions(void **state)
{
    test_fixture *f = *state;
    static const char text[] =
        "sweep: {s__2: [2]}\n"
        "loading_motor: {plugin: hill_muscle, F_max: 20, v_max: 5, L_opt: "
        "0.01, r_act: 200}\n"
        "unlatching_motor: {plugin: linear_motor, F_max: 0.25, v_max: 1, "
        "range: 0.005}\n"
        "spring: {plugin: exponential_spring, k0: 2000, l_c: 0.010}\n"
        "latch: {plugin: rounded_latch, radius: \"= 1e-4 * s__2 * 1_pi * pi "
        "* step(s__2 - 2)\", mass: 0.003}\n"
        "load: {plugin: point_mass, mass: \"= 0.01 * sec(0) * (2^3)^2 / 64\"}"
        "\n";
    assert_loads_text(f, text, NULL, 0);
    assert_close(test_value(f, LSA_ROLE_LATCH, "radius"), 2e-4);
    assert_close(test_value(f, LSA_ROLE_LOAD, "mass"), 0.01);
}

/* A point whose expression's value is out of range is refused. */
static void test_point_out_of_range(void **state)
{
    test_fixture *f = *state;
    assert_loads_text(f, s_model, NULL, 0);
    assert_int_equal(f->diag.count, 0); /* point 0 is fine: no warning */
    lsa_point_values v;
    lsa_diag d;
    lsa_diag_init(&d);
    assert_int_equal(lsa_point_values_alloc(&f->model, &v), 0);
    assert_int_equal(lsa_model_point(&f->model, 0, &v, &d), 0);
    assert_int_equal(d.count, 0);
    assert_int_equal(lsa_model_point(&f->model, 1, &v, &d), -1);
    assert_int_equal(d.count, 1);
    assert_int_equal(d.errors, 1);
    assert_string_equal(lsa_diag_last_error(&d), "latch.radius = -0.0002 is out of range; "
                                                 "expected a value > 0 m");
    /* positioned at the model's file, as `lamsa run` prints it */
    assert_true(lsa_diag_contains(&d, "text.yaml: error: latch.radius = -0.0002"));
    assert_int_equal(lsa_model_point(&f->model, 2, &v, &d), 0);
    assert_int_equal(d.count, 1);
    assert_close(point_value(f, &v, LSA_ROLE_LATCH, "radius"), 4e-4);
    lsa_diag_free(&d);
    lsa_point_values_free(&v);
}

/* With a sweep, a bad point 0 is a warning: the sweep records the point. */
static void test_bad_point_0_warns(void **state)
{
    test_fixture *f = *state;
    const char *sets[] = {"latch.radius== -2e-4 * s"};
    assert_loads_text(f, s_model, sets, 1);
    assert_int_equal(f->diag.errors, 0);
    assert_int_equal(f->diag.count, 1);
    assert_true(lsa_diag_contains(&f->diag, "warning: radius in latch "
                                            "(rounded_latch): the expression "
                                            "'-2e-4 * s' gives -0.0002 at the "
                                            "sweep's first point"));
    lsa_point_values v;
    assert_int_equal(lsa_point_values_alloc(&f->model, &v), 0);
    assert_int_equal(lsa_model_point(&f->model, 0, &v, &f->diag), -1);
    assert_int_equal(f->diag.errors, 1);
    assert_int_equal(lsa_model_point(&f->model, 1, &v, &f->diag), 0);
    assert_int_equal(f->diag.errors, 1);
    lsa_point_values_free(&v);
}

/* --set may give an expression, replace one, or replace one by a value. */
static void test_set_expressions(void **state)
{
    test_fixture *f = *state;
    const char *sets[] = {"latch.radius== 2e-4 * (load.mass / 0.01)^(1/3)", "load.mass=0.02"};
    test_assert_loads(f, TABLE_A1, sets, 2);
    assert_close(test_value(f, LSA_ROLE_LATCH, "radius"), 2e-4 * cbrt(2.0));
    const lsa_expression *e = &f->model.sweep.expressions[0];
    assert_string_equal(e->pos.file, "--set 'latch.radius== 2e-4 * (load.mass "
                                     "/ 0.01)^(1/3)'");
    assert_int_equal(e->pos.line, 0);
    test_fixture_teardown(state);
    test_fixture_setup(state);

    const char *replace[] = {"load.mass=0.02", "spring.k0== 2e5 * 0.03"};
    test_assert_loads(f, COUPLED, replace, 2);
    assert_int_equal(f->model.sweep.nexpressions, 2);
    assert_true(test_value(f, LSA_ROLE_LOAD, "mass") == 0.02);
    assert_true(test_value(f, LSA_ROLE_SPRING, "k0") == 2e5 * 0.03);
    assert_close(test_value(f, LSA_ROLE_LATCH, "radius"), 2e-4 * cbrt(2.0));
}

static const test_set_error set_errors[] = {
    {"latch.radius== 2e-4 * s", "--set 'latch.radius== 2e-4 * s': error: radius in latch "
                                "(rounded_latch): unknown name 's' in the expression"},
    {"latch.radius== latch.radius * 2",
     "--set 'latch.radius== latch.radius * 2': error: radius in latch "
     "(rounded_latch): the expression uses latch.radius itself"},
    {"latch.radius== 2e-4 *", "error: radius in latch (rounded_latch): "
                              "invalid expression '2e-4 *': expected a "
                              "number, a name or '(' at the end"},
    {"latch.radius==", "error: radius in latch (rounded_latch): invalid "
                       "expression '': the expression is empty"},
    {"latch.radius== loading_motor.F_max - 30",
     "error: radius in latch (rounded_latch): the expression "
     "'loading_motor.F_max - 30' gives -10, which is out of range"},
    {"latch.radius== sqrt(-1)", "gives nan, which is not a number (NaN)"},
    {"load.mass== 1e400", "gives inf, which is not allowed (this parameter "
                          "must be finite)"},
    {"unlatching_motor.braking== 0.5", "gives 0.5, which is neither 0 nor 1"},
};

static void test_set_expression_errors(void **state)
{
    test_assert_set_errors(state, TABLE_A1, set_errors, sizeof set_errors / sizeof set_errors[0]);
}

/* Problems of several axes and expressions are all reported at once. */
static void test_all_problems_reported(void **state)
{
    test_fixture *f = *state;
    static const char text[] =
        "sweep:\n"
        "  load.mas: [1, 2]\n"
        "  spring.k0: {linspace: [1, 2, 0]}\n"
        "  s: [1, 2]\n"
        "loading_motor: {plugin: hill_muscle, F_max: 20, v_max: 5, L_opt: "
        "0.01, r_act: \"= 2 *\"}\n"
        "unlatching_motor: {plugin: linear_motor, F_max: \"= t\", v_max: 1, "
        "range: 0.005}\n"
        "spring: {plugin: exponential_spring, k0: 2000, l_c: \"= load.mass\"}\n"
        "latch: {plugin: rounded_latch, radius: \"= spring.l_c\", mass: "
        "0.003}\n"
        "load: {plugin: point_mass, mass: \"= latch.radius * s\"}\n";
    int status = test_load_text(f->registry, "many.yaml", text, NULL, 0, &f->model, &f->diag);
    static const char *const expect[] = {
        "many.yaml:2:3: error: unknown parameter 'load.mas' in sweep; did "
        "you mean 'load.mass'?",
        "many.yaml:3:32: error: sweep axis 'spring.k0': linspace",
        "many.yaml:5:85: error: r_act in loading_motor (hill_muscle): invalid "
        "expression",
        "many.yaml:6:52: error: F_max in unlatching_motor (linear_motor): "
        "unknown name 't' in the expression",
        "many.yaml:7:53: error: l_c in spring (exponential_spring): the "
        "expressions depend on each other in a cycle: spring.l_c -> "
        "load.mass -> latch.radius -> spring.l_c",
    };
    test_assert_errors(f, status, expect, sizeof expect / sizeof expect[0]);
    assert_true(test_model_is_empty(&f->model));
}

/* A required parameter may be given by an axis or an expression alone. */
static void test_required_from_sweep(void **state)
{
    test_fixture *f = *state;
    static const char text[] = "sweep: {latch.radius: [1e-4, 2e-4]}\n"
                               "loading_motor: {plugin: hill_muscle, F_max: 20, v_max: 5, L_opt: "
                               "0.01, r_act: 200}\n"
                               "unlatching_motor: {plugin: linear_motor, F_max: 0.25, v_max: 1, "
                               "range: 0.005}\n"
                               "spring: {plugin: exponential_spring, k0: 2000, l_c: 0.010}\n"
                               "latch: {plugin: rounded_latch, mass: 0.003}\n"
                               "load: {plugin: point_mass, mass: \"= latch.radius * 50\"}\n";
    assert_loads_text(f, text, NULL, 0);
    assert_true(test_value(f, LSA_ROLE_LATCH, "radius") == 1e-4);
    assert_close(test_value(f, LSA_ROLE_LOAD, "mass"), 5e-3);
}

static void test_empty_sweep(void **state)
{
    test_fixture *f = *state;
    static const char text[] = "loading_motor: {plugin: hill_muscle, F_max: 20, v_max: 5, L_opt: "
                               "0.01, r_act: 200}\n"
                               "unlatching_motor: {plugin: linear_motor, F_max: 0.25, v_max: 1, "
                               "range: 0.005}\n"
                               "spring: {plugin: exponential_spring, k0: 2000, l_c: 0.010}\n"
                               "latch: {plugin: rounded_latch, radius: 2e-4, mass: 0.003}\n"
                               "load: {plugin: point_mass, mass: 0.01}\n"
                               "sweep:\n";
    assert_loads_text(f, text, NULL, 0);
    assert_int_equal(f->model.sweep.naxes, 0);
    assert_int_equal(f->model.sweep.nexpressions, 0);
    assert_int_equal(f->model.sweep.points, 1);
    lsa_point_values v;
    assert_int_equal(lsa_point_values_alloc(&f->model, &v), 0);
    assert_int_equal(lsa_model_point(&f->model, 0, &v, &f->diag), 0);
    assert_true(point_value(f, &v, LSA_ROLE_LOAD, "mass") == 0.01);
    lsa_point_values_free(&v);
}

/* An unused free variable only repeats points: a warning. */
static void test_unused_free_variable(void **state)
{
    test_fixture *f = *state;
    const char *sets[] = {"latch.radius=2e-4"};
    assert_loads_text(f, s_model, sets, 1);
    assert_int_equal(f->diag.count, 1);
    assert_true(lsa_diag_contains(&f->diag, "text.yaml:1:9: warning: sweep: "
                                            "the free variable 's' is used by "
                                            "no expression"));
}

/* The axis gives a swept parameter's values: a --set of it is not used. */
static void test_set_of_swept_parameter(void **state)
{
    test_fixture *f = *state;
    const char *sets[] = {"load.mass=0.5"};
    test_assert_loads(f, SWEEP, sets, 1);
    assert_true(test_value(f, LSA_ROLE_LOAD, "mass") == 1.0e-5);
    assert_int_equal(f->diag.count, 1);
    assert_true(lsa_diag_contains(&f->diag, "--set 'load.mass=0.5': warning: "
                                            "load.mass is swept (the sweep "
                                            "axis at line 5, column 3 gives "
                                            "its values); this --set is not "
                                            "used"));
}

/* ---- the expression syntax ---- */

typedef struct syntax_case {
    const char *text;
    const char *result; /* the names, each followed by a space, or the error */
    size_t where;       /* the error's offset in text */
} syntax_case;

static const syntax_case syntax_cases[] = {
    {"2e-4 * (load.mass / 0.01)^(1/3)", "load.mass ", 0},
    {"-x^-2 + -y * +x", "x y ", 0},
    {"sqrt2 * 1_pi + 2_sqrtpi - pi_2 + e + sinx", "sinx ", 0},
    {"sin(x) + exp(log(x))\n\t* abs(x.y)", "x x.y ", 0},
    {".5 + 5. + 1E+3 + 2.e-1 + 1e400", "", 0},
    {"2^3*4^5 + (2^3)^2 + 2^(3^2) + 2^1e-4*3", "", 0},
    {"", "the expression is empty", 0},
    {"   ", "the expression is empty", 0},
    {"x +", "expected a number, a name or '(' at the end", 3},
    {"x * * y", "expected a number, a name or '(' at '* y'", 4},
    {"--x", "expected a number, a name or '(' at '-x'", 1},
    {"(x", "expected ')' at the end", 2},
    {"x)", "unmatched ')' at ')'", 1},
    {"()", "expected a number, a name or '(' at ')'", 1},
    {"2 x",
     "expected an operator (+ - * / ^) at 'x' (a product is written "
     "with '*'; an expression takes no units: it computes in SI "
     "units)",
     2},
    {"2*x y", "expected an operator (+ - * / ^) at 'y'", 4},
    {"2(x)", "expected an operator (+ - * / ^) at '(x)'", 1},
    {"1_pix", "expected an operator (+ - * / ^) at '_pix'", 1},
    {"sin x", "expected '(' after the function 'sin' (write sin(x))", 3},
    {"2 * sqr (x)", "unknown function 'sqr'; did you mean 'sqrt'?", 4},
    {"x $ y", "unexpected character '$'", 2},
    {"x.y.z",
     "invalid name 'x.y.z' (a name is a free variable of the sweep "
     "or SECTION.PARAMETER)",
     0},
    {"x == y", "unexpected character '='", 2},
    {"x, y", "unexpected character ','", 1},
    {"x ? 1 : 2", "unexpected character '?'", 2},
    {"2^3^2", "a^b^c needs parentheses: write (a^b)^c or a^(b^c) at '^2'", 3},
    {"2^-x^2", "a^b^c needs parentheses: write (a^b)^c or a^(b^c) at '^2'", 4},
    {"\xc3\xa9", "unexpected character '\xc3\xa9'", 0},
};

static void test_syntax(void **state)
{
    (void)state;
    for (size_t i = 0; i < sizeof syntax_cases / sizeof syntax_cases[0]; i++) {
        const syntax_case *c = &syntax_cases[i];
        lsa_text names;
        lsa_text_init(&names);
        lsa_diag why;
        lsa_diag_init(&why);
        lsa_expr_parse p;
        size_t where = 99;
        int status = lsa_expr_parse_text(c->text, &p, &why, &where);
        for (size_t j = 0; j < p.nnames; j++) lsa_text_addf(&names, "%s ", p.names[j]);
        const char *got = status == 0 ? lsa_text_str(&names) : lsa_diag_last_error(&why);
        if (strcmp(got, c->result) != 0 || (status != 0 && where != c->where) ||
            why.count != (status == 0 ? 0u : 1u))
            fail_msg("'%s': got \"%s\" at %zu, expected \"%s\" at %zu", c->text, got, where,
                     c->result, c->where);
        lsa_expr_parse_free(&p);
        lsa_diag_free(&why);
    }
}

/* "((...(x)...))" with `depth` "(" and `closing` ")". */
static char *nested(size_t depth, size_t closing)
{
    char *text = malloc(depth + closing + 2);
    if (!text) return NULL;
    memset(text, '(', depth);
    text[depth] = 'x';
    memset(text + depth + 1, ')', closing);
    text[depth + 1 + closing] = '\0';
    return text;
}

static void test_syntax_limits(void **state)
{
    (void)state;
    size_t depth = (LSA_EXPR_MAX_LEN - 1) / 2;
    lsa_diag why;
    lsa_diag_init(&why);
    lsa_expr_parse p;
    char *text = nested(depth, depth); /* as deep as the length allows */
    assert_non_null(text);
    size_t where = 0;
    assert_int_equal(lsa_expr_parse_text(text, &p, &why, &where), 0);
    lsa_expr_parse_free(&p);
    free(text);
    text = nested(depth, depth - 1);
    assert_non_null(text);
    assert_int_equal(lsa_expr_parse_text(text, &p, &why, &where), -1);
    assert_string_equal(lsa_diag_last_error(&why), "expected ')' at the end");
    assert_int_equal(where, strlen(text));
    free(text);
    text = nested(depth + 1, depth + 1);
    assert_non_null(text);
    assert_int_equal(lsa_expr_parse_text(text, &p, &why, &where), -1);
    assert_int_equal(why.errors, 2);
    assert_string_equal(lsa_diag_last_error(&why), "the expression is longer than 1000 characters");
    lsa_diag_free(&why);
    free(text);
    assert_true(lsa_expr_is_keyword("pi"));
    assert_true(lsa_expr_is_keyword("nandelta"));
    assert_false(lsa_expr_is_keyword("pix"));
    assert_true(lsa_expr_is_identifier("_a1"));
    assert_false(lsa_expr_is_identifier("1a"));
    assert_false(lsa_expr_is_identifier("a.b"));
}

/* ---- threads ---- */

#define THREADS 8
#define ROUNDS 25

typedef struct worker {
    const test_fixture *f;
    const double *reference; /* radius and latch mass of every point */
    int mismatches;
    lsa_diag diag; /* the thread's own (zeroed: empty) */
} worker;

static void *work(void *arg)
{
    worker *w = arg;
    lsa_point_values v;
    if (lsa_point_values_alloc(&w->f->model, &v) != 0) {
        w->mismatches = -1;
        return NULL;
    }
    int radius = index_of(w->f, LSA_ROLE_LATCH, "radius");
    int mass = index_of(w->f, LSA_ROLE_LATCH, "mass");
    for (int round = 0; round < ROUNDS; round++) {
        for (size_t p = 0; p < POINTS; p++) {
            if (lsa_model_point(&w->f->model, p, &v, &w->diag) != 0 ||
                v.values[LSA_ROLE_LATCH][radius] != w->reference[2 * p] ||
                v.values[LSA_ROLE_LATCH][mass] != w->reference[2 * p + 1])
                w->mismatches++;
        }
    }
    lsa_point_values_free(&v);
    return NULL;
}

/* Each set of point values evaluates with its own muParser handles, so
 * threads with a set each share no evaluator state (and take no lock). */
static void test_own_evaluators(void **state)
{
    test_fixture *f = *state;
    test_assert_loads(f, SWEEP, NULL, 0);
    lsa_point_values a, b;
    assert_int_equal(lsa_point_values_alloc(&f->model, &a), 0);
    assert_int_equal(lsa_point_values_alloc(&f->model, &b), 0);
    assert_non_null(a.evaluators);
    assert_non_null(b.evaluators);
    assert_ptr_not_equal(a.evaluators, b.evaluators);
    assert_int_equal(lsa_model_point(&f->model, 1, &a, &f->diag), 0);
    assert_int_equal(lsa_model_point(&f->model, 1, &b, &f->diag), 0);
    assert_true(point_value(f, &a, LSA_ROLE_LATCH, "radius") ==
                point_value(f, &b, LSA_ROLE_LATCH, "radius"));
    lsa_point_values_free(&a);
    lsa_point_values_free(&b);
}

/* Threads sharing one model get exactly the values one thread gets. */
static void test_threads(void **state)
{
    test_fixture *f = *state;
    test_assert_loads(f, SWEEP, NULL, 0);
    double *reference = malloc(2 * POINTS * sizeof *reference);
    assert_non_null(reference);
    lsa_point_values v;
    assert_int_equal(lsa_point_values_alloc(&f->model, &v), 0);
    for (size_t p = 0; p < POINTS; p++) {
        assert_int_equal(lsa_model_point(&f->model, p, &v, &f->diag), 0);
        reference[2 * p] = point_value(f, &v, LSA_ROLE_LATCH, "radius");
        reference[2 * p + 1] = point_value(f, &v, LSA_ROLE_LATCH, "mass");
    }
    lsa_point_values_free(&v);
    pthread_t threads[THREADS];
    worker workers[THREADS];
    for (int i = 0; i < THREADS; i++) {
        workers[i] = (worker){.f = f, .reference = reference};
        assert_int_equal(pthread_create(&threads[i], NULL, work, &workers[i]), 0);
    }
    int mismatches = 0;
    for (int i = 0; i < THREADS; i++) {
        pthread_join(threads[i], NULL);
        mismatches += workers[i].mismatches;
        assert_int_equal(workers[i].diag.count, 0);
        lsa_diag_free(&workers[i].diag);
    }
    free(reference);
    assert_int_equal(mismatches, 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        TEST_FIXTURE_TEST(test_axes),
        TEST_FIXTURE_TEST(test_coordinates),
        TEST_FIXTURE_TEST(test_model_values_are_point_0),
        TEST_FIXTURE_TEST(test_points),
        TEST_FIXTURE_TEST(test_chain),
        TEST_FIXTURE_TEST(test_apply_expressions),
        TEST_FIXTURE_TEST(test_point_out_of_range),
        TEST_FIXTURE_TEST(test_bad_point_0_warns),
        TEST_FIXTURE_TEST(test_set_expressions),
        TEST_FIXTURE_TEST(test_set_expression_errors),
        TEST_FIXTURE_TEST(test_all_problems_reported),
        TEST_FIXTURE_TEST(test_required_from_sweep),
        TEST_FIXTURE_TEST(test_empty_sweep),
        TEST_FIXTURE_TEST(test_unused_free_variable),
        TEST_FIXTURE_TEST(test_set_of_swept_parameter),
        cmocka_unit_test(test_syntax),
        cmocka_unit_test(test_syntax_limits),
        TEST_FIXTURE_TEST(test_names_and_functions),
        TEST_FIXTURE_TEST(test_own_evaluators),
        TEST_FIXTURE_TEST(test_threads),
    };
    return cmocka_run_group_tests(tests, test_fixture_group_setup, test_fixture_group_teardown);
}
