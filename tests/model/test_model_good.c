/* test_model_good.c — model files that load, and --set.
 *
 * Values are compared with the literal numbers written in the YAML files
 * and, for absent parameters, with the plugins' parameter tables
 * (default_value; NaN for DERIVED), never with the loader's own output. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "support.h"

#ifndef GOOD_MODEL_DIR
#error "GOOD_MODEL_DIR must name the directory of good model files"
#endif

#define TABLE_A1 GOOD_MODEL_DIR "/table-a1.yaml"
#define BLOCK_STYLE GOOD_MODEL_DIR "/block-style.yaml"
#define INFINITIES GOOD_MODEL_DIR "/infinities.yaml"

typedef struct literal {
    const char *param;
    double value;
} literal;

static const literal *find_literal(const literal *given, size_t n, const char *name)
{
    for (size_t i = 0; i < n; i++)
        if (strcmp(given[i].param, name) == 0) return &given[i];
    return NULL;
}

/* The role's plugin is `plugin`, the `given` values are as written, and
 * every other parameter has its table default (NaN if DERIVED). */
static void check_component(const test_fixture *f, lsa_role role, const char *plugin,
                            const literal *given, size_t n)
{
    const lsa_model_component *mc = &f->model.component[role];
    assert_non_null(mc->desc);
    assert_string_equal(mc->desc->name, plugin);
    assert_non_null(mc->plugin_path);
    for (size_t i = 0; i < n; i++) (void)test_param_index_of(mc->desc, given[i].param);
    for (uint32_t i = 0; i < mc->desc->param_count; i++) {
        const lamsa_param *p = lsa_param_at(mc->desc, i);
        const literal *lit = find_literal(given, n, p->name);
        if (lit) {
            assert_true(mc->values[i] == lit->value);
            assert_ptr_equal(mc->value_pos[i].file, f->model.file);
            assert_true(mc->value_pos[i].line > 0);
        } else if (p->flags & LAMSA_PARAM_DERIVED) {
            assert_true(isnan(mc->values[i]));
            assert_null(mc->value_pos[i].file);
        } else {
            assert_false(p->flags & LAMSA_PARAM_REQUIRED);
            assert_true(mc->values[i] == p->default_value ||
                        (isnan(p->default_value) && isnan(mc->values[i])));
            assert_null(mc->value_pos[i].file);
        }
    }
}

#define CHECK(f, role, plugin, ...)                                                                \
    do {                                                                                           \
        const literal given_[] = {__VA_ARGS__};                                                    \
        check_component(f, role, plugin, given_, sizeof given_ / sizeof given_[0]);                \
    } while (0)

static void test_table_a1(void **state)
{
    test_fixture *f = *state;
    test_assert_loads(f, TABLE_A1, NULL, 0);
    assert_string_equal(f->model.name, "Cook et al. 2022, Table A1");
    assert_string_equal(f->model.file, TABLE_A1);
    CHECK(f, LSA_ROLE_LOADING_MOTOR, "hill_muscle", {"F_max", 20}, {"v_max", 5}, {"L_opt", 0.010},
          {"L_initial", 0.010}, {"r_act", 200});
    CHECK(f, LSA_ROLE_UNLATCHING_MOTOR, "linear_motor", {"F_max", 0.25}, {"v_max", 1},
          {"range", 0.005});
    CHECK(f, LSA_ROLE_SPRING, "exponential_spring", {"k0", 2000}, {"l_c", 0.010}, {"F_max", 20},
          {"mass", 2.0e-5});
    CHECK(f, LSA_ROLE_LATCH, "rounded_latch", {"radius", 2.0e-4}, {"mass", 0.003});
    CHECK(f, LSA_ROLE_LOAD, "point_mass", {"mass", 0.01});
    assert_true(f->model.solver.rtol == 1.0e-10);
    assert_true(f->model.solver.atol == 1.0e-14);
    assert_int_equal(f->model.solver.max_steps, 1000000);
    assert_int_equal(f->model.solver.samples, 200);
}

/* Positions: line 2 is "loading_motor: {plugin: hill_muscle, F_max: 20, ...". */
static void test_table_a1_positions(void **state)
{
    test_fixture *f = *state;
    test_assert_loads(f, TABLE_A1, NULL, 0);
    lsa_pos sec = f->model.component[LSA_ROLE_LOADING_MOTOR].pos;
    assert_string_equal(sec.file, TABLE_A1);
    assert_int_equal(sec.line, 2);
    assert_int_equal(sec.column, 1);
    lsa_pos fmax = test_value_pos(f, LSA_ROLE_LOADING_MOTOR, "F_max");
    assert_int_equal(fmax.line, 2);
    assert_int_equal(fmax.column, 45);
    assert_int_equal(f->model.component[LSA_ROLE_LOAD].pos.line, 6);
}

static void test_block_style_defaults(void **state)
{
    test_fixture *f = *state;
    test_assert_loads(f, BLOCK_STYLE, NULL, 0);
    assert_string_equal(f->model.name, "block-style");
    CHECK(f, LSA_ROLE_LOADING_MOTOR, "hill_muscle", {"F_max", 20}, {"v_max", 5}, {"L_opt", 0.010},
          {"r_act", 200});
    CHECK(f, LSA_ROLE_UNLATCHING_MOTOR, "linear_motor", {"F_max", 0.25}, {"v_max", 1},
          {"range", 0.005}, {"braking", 1});
    CHECK(f, LSA_ROLE_SPRING, "exponential_spring", {"k0", 2000}, {"l_c", 0.010}, {"mass", 2.0e-5});
    CHECK(f, LSA_ROLE_LATCH, "rounded_latch", {"radius", 2.0e-4}, {"mass", 0.003}, {"mu", 0.05});
    CHECK(f, LSA_ROLE_LOAD, "point_mass", {"mass", 0.01}, {"EMA", 0.5});
    /* docs/model-format.md: the solver defaults. */
    assert_true(f->model.solver.rtol == 1e-8);
    assert_true(f->model.solver.atol == 1e-12);
    assert_int_equal(f->model.solver.max_steps, 1000000);
    assert_int_equal(f->model.solver.samples, 200);
}

static void test_solver_settings_default(void **state)
{
    (void)state;
    lsa_solver_settings s;
    lsa_solver_settings_default(&s);
    assert_true(s.rtol == 1e-8);
    assert_true(s.atol == 1e-12);
    assert_int_equal(s.max_steps, 1000000);
    assert_int_equal(s.samples, 200);
}

static void test_infinities(void **state)
{
    test_fixture *f = *state;
    test_assert_loads(f, INFINITIES, NULL, 0);
    CHECK(f, LSA_ROLE_LOADING_MOTOR, "hill_muscle", {"F_max", 20}, {"v_max", INFINITY},
          {"L_opt", 0.010}, {"r_act", INFINITY});
    CHECK(f, LSA_ROLE_UNLATCHING_MOTOR, "linear_motor", {"F_max", 0.25}, {"v_max", INFINITY},
          {"range", 0.005});
    CHECK(f, LSA_ROLE_SPRING, "exponential_spring", {"k0", 2000}, {"l_c", 0.010},
          {"F_max", INFINITY});
    CHECK(f, LSA_ROLE_LATCH, "rounded_latch", {"radius", 2.0e-4}, {"mass", 0.003},
          {"max_latching_dist", INFINITY});
    assert_int_equal(f->model.solver.max_steps, 5000);
    assert_int_equal(f->model.solver.samples, 2);
}

static const char *const booleans[][2] = {
    {"true", "1"},  {"True", "1"},  {"TRUE", "1"},  {"1", "1"},
    {"false", "0"}, {"False", "0"}, {"FALSE", "0"}, {"0", "0"},
};

static void test_booleans(void **state)
{
    test_fixture *f = *state;
    for (size_t i = 0; i < sizeof booleans / sizeof booleans[0]; i++) {
        char set[64];
        snprintf(set, sizeof set, "unlatching_motor.braking=%s", booleans[i][0]);
        const char *sets[] = {set};
        test_assert_loads(f, TABLE_A1, sets, 1);
        double expected = strtod(booleans[i][1], NULL);
        assert_true(test_value(f, LSA_ROLE_UNLATCHING_MOTOR, "braking") == expected);
        test_fixture_teardown(state);
        test_fixture_setup(state);
    }
}

static void test_set_overrides(void **state)
{
    test_fixture *f = *state;
    const char *sets[] = {
        "latch.mu=0.1",          "solver.rtol=1e-6",  "loading_motor.F_max=30",
        " solver.samples = 50 ", "spring.F_max=.inf", "latch.mu=0.2", /* the last one wins */
    };
    test_assert_loads(f, TABLE_A1, sets, sizeof sets / sizeof sets[0]);
    assert_true(test_value(f, LSA_ROLE_LATCH, "mu") == 0.2);
    assert_true(test_value(f, LSA_ROLE_LOADING_MOTOR, "F_max") == 30);
    assert_true(isinf(test_value(f, LSA_ROLE_SPRING, "F_max")));
    assert_true(test_value(f, LSA_ROLE_LOADING_MOTOR, "v_max") == 5);
    assert_true(f->model.solver.rtol == 1e-6);
    assert_true(f->model.solver.atol == 1.0e-14);
    assert_int_equal(f->model.solver.samples, 50);
    lsa_pos mu = test_value_pos(f, LSA_ROLE_LATCH, "mu");
    assert_string_equal(mu.file, "--set 'latch.mu=0.2'");
    assert_int_equal(mu.line, 0);
}

/* --set may supply a required parameter the file leaves out. */
static void test_set_supplies_required(void **state)
{
    test_fixture *f = *state;
    static const char text[] = "loading_motor: {plugin: hill_muscle, F_max: 20, v_max: 5, L_opt: "
                               "0.01, r_act: 200}\n"
                               "unlatching_motor: {plugin: linear_motor, F_max: 0.25, v_max: 1, "
                               "range: 0.005}\n"
                               "spring: {plugin: exponential_spring, k0: 2000, l_c: 0.010}\n"
                               "latch: {plugin: rounded_latch, mass: 0.003}\n"
                               "load: {plugin: point_mass, mass: 0.01}\n";
    const char *sets[] = {"latch.radius=3e-4"};
    assert_int_equal(test_load_text(f->registry, "text.yaml", text, sets, 1, &f->model, &f->diag),
                     0);
    assert_true(test_value(f, LSA_ROLE_LATCH, "radius") == 3e-4);
    assert_string_equal(f->model.name, "text");
}

static const test_set_error set_errors[] = {
    {"latch.mu=-0.1", "--set 'latch.mu=-0.1': error: mu in latch "
                      "(rounded_latch): -0.1 is out of range; expected a "
                      "value >= 0"},
    {"latch.muu=0.1", "--set 'latch.muu=0.1': error: unknown parameter "
                      "'muu' in latch (rounded_latch); did you mean 'mu'?"},
    {"lach.mu=0.1", "--set 'lach.mu=0.1': error: unknown section 'lach'; "
                    "did you mean 'latch'?"},
    {"output.file=x", "--set 'output.file=x': error: unknown section "
                      "'output'; valid sections: loading_motor, "
                      "unlatching_motor, spring, latch, load, solver"},
    {"solver.rtl=1e-6", "--set 'solver.rtl=1e-6': error: unknown setting "
                        "'rtl' in solver; did you mean 'rtol'?"},
    {"solver.rtol=0", "--set 'solver.rtol=0': error: rtol in solver: 0 is "
                      "out of range; expected a value in (0, 1)"},
    {"solver.samples=2.5", "--set 'solver.samples=2.5': error: samples in "
                           "solver: expected an integer, got '2.5'"},
    {"latch.mu=.nan", "--set 'latch.mu=.nan': error: mu in latch "
                      "(rounded_latch): .nan is not allowed"},
    {"loading_motor.v_max=-.inf", "error: v_max in loading_motor "
                                  "(hill_muscle): -.inf is not allowed"},
    {"load.mass=.inf", "error: mass in load (point_mass): .inf is not "
                       "allowed (this parameter must be finite)"},
    {"loading_motor.F_max=20 mm", "--set 'loading_motor.F_max=20 mm': "
                                  "error: F_max in loading_motor "
                                  "(hill_muscle): cannot convert 'mm' to N "
                                  "(in '20 mm'); expected a number in SI "
                                  "units (N), or a number and a unit "
                                  "convertible to N (NUMBER UNIT)"},
    {"load.mass=3 gramm", "--set 'load.mass=3 gramm': error: mass in load "
                          "(point_mass): unknown unit 'gramm' (in '3 "
                          "gramm')"},
    {"latch.mu=5 m", "error: mu in latch (rounded_latch): cannot convert 'm' "
                     "to a dimensionless number (in '5 m'); expected a "
                     "number (dimensionless), or a number and a "
                     "dimensionless unit (e.g. 50 %)"},
    {"load.mass=1e999 g", "error: mass in load (point_mass): 1e999 g is not "
                          "allowed (beyond the range of a double)"},
    {"load.mass=1e308 Mg", "error: mass in load (point_mass): 1e308 Mg is "
                           "not allowed (beyond the range of a double)"},
    {"load.mass=-2 g", "error: mass in load (point_mass): -2 g is out of "
                       "range; expected a value > 0 kg"},
    {"unlatching_motor.braking=1 %", "error: braking in unlatching_motor "
                                     "(linear_motor): expected true or "
                                     "false (or 1 or 0), got '1 %'"},
    {"unlatching_motor.braking=maybe", "error: braking in unlatching_motor "
                                       "(linear_motor): expected true or "
                                       "false"},
    {"latch.mu=", "--set 'latch.mu=': error: mu in latch (rounded_latch): "
                  "expected a number (dimensionless), got no value"},
    {"latch.mu", "--set 'latch.mu': error: expected "
                 "SECTION.PARAMETER=VALUE"},
    {"mu=0.1", "--set 'mu=0.1': error: expected SECTION.PARAMETER=VALUE"},
    {"loading_motor.plugin=linear_motor",
     "--set 'loading_motor.plugin=linear_motor': error: --set cannot change "
     "the plugin of loading_motor"},
    {"latch.mu=1e-310", "--set 'latch.mu=1e-310': error: mu in latch "
                        "(rounded_latch): 1e-310 is subnormal (nonzero, but of "
                        "magnitude below 2.2250738585072014e-308"},
    {"spring.F_max=-4.9e-324", "error: F_max in spring (exponential_spring): "
                               "-4.9e-324 is subnormal"},
    {"latch.mu=1e-400", "error: mu in latch (rounded_latch): 1e-400 is "
                        "subnormal"},
    {"solver.atol=1e300", "--set 'solver.atol=1e300': error: atol in solver: "
                          "1e300 is out of range; expected a value in (0, 0.001)"},
    {"solver.atol=1e-3", "error: atol in solver: 1e-3 is out of range"},
};

static void test_set_errors(void **state)
{
    test_assert_set_errors(state, TABLE_A1, set_errors, sizeof set_errors / sizeof set_errors[0]);
}

/* A value of hundreds of digits: the message is whole (what is wrong,
 * what is expected), the value and the option shortened. */
static void test_long_set_value(void **state)
{
    enum { DIGITS = 600 };
    char huge[DIGITS + 32], tiny[DIGITS + 32];
    snprintf(huge, sizeof huge, "latch.mu=1%0*d", DIGITS - 1, 0);
    snprintf(tiny, sizeof tiny, "latch.mu=0.%0*d1", DIGITS - 3, 0);
    const test_set_error cases[] = {
        {huge, "--set 'latch.mu=1000000000000000000000000000000000000000000000000000000...': "
               "error: mu in latch (rounded_latch): 1000000000000000000000000000000000000000"
               "00000000... (600 characters) is not allowed (beyond the range of a double); "
               "expected a number (dimensionless)"},
        {tiny, "error: mu in latch (rounded_latch): 0.000000000000000000000000000000000000"
               "0000000000... (600 characters) is subnormal"},
    };
    test_assert_set_errors(state, TABLE_A1, cases, sizeof cases / sizeof cases[0]);
}

/* All problems of one file (and its --set options) are reported at once. */
static void test_all_problems_reported(void **state)
{
    test_fixture *f = *state;
    static const char text[] = "loading_motor: {plugin: hill_muscle, F_max: -20, v_max: 5, L_opt: "
                               "0.01, r_act: 200}\n"
                               "unlatching_motor: {plugin: linear_motr, F_max: 0.25}\n"
                               "spring: {plugin: exponential_spring, k0: 2000, l_c: 0.010, "
                               "colour: red}\n"
                               "latch: {plugin: rounded_latch, mass: 0.003}\n"
                               "solver: {rtol: 2}\n";
    const char *sets[] = {"latch.mu=x"};
    int status = test_load_text(f->registry, "many.yaml", text, sets, 1, &f->model, &f->diag);
    static const char *const expect[] = {
        "many.yaml:1:45: error: F_max in loading_motor (hill_muscle): -20 is "
        "out of range",
        "many.yaml:2:28: error: unknown plugin 'linear_motr' for "
        "unlatching_motor; did you mean 'linear_motor'?",
        "many.yaml:3:60: error: unknown parameter 'colour' in spring",
        "many.yaml:5:16: error: rtol in solver: 2 is out of range",
        "many.yaml:1:1: error: missing section 'load:'",
        "--set 'latch.mu=x': error: mu in latch (rounded_latch): expected a "
        "number (dimensionless), or a number and a dimensionless unit (e.g. "
        "50 %), got 'x'",
        "many.yaml:4:1: error: missing required parameter 'radius' in latch "
        "(rounded_latch)",
    };
    test_assert_errors(f, status, expect, sizeof expect / sizeof expect[0]);
}

/* The message names the parameter, its unit and its doc (from the table). */
static void test_missing_required_describes_param(void **state)
{
    test_fixture *f = *state;
    static const char text[] = "loading_motor: {plugin: hill_muscle, v_max: 5, L_opt: 0.01, "
                               "r_act: 200}\n"
                               "unlatching_motor: {plugin: linear_motor, F_max: 0.25, v_max: 1, "
                               "range: 0.005}\n"
                               "spring: {plugin: exponential_spring, k0: 2000, l_c: 0.010}\n"
                               "latch: {plugin: rounded_latch, radius: 2.0e-4, mass: 0.003}\n"
                               "load: {plugin: point_mass, mass: 0.01}\n";
    assert_int_equal(test_load_text(f->registry, "m.yaml", text, NULL, 0, &f->model, &f->diag), -1);
    const lamsa_component *c = lsa_registry_find(f->registry, "hill_muscle", NULL);
    assert_non_null(c);
    const lamsa_param *p = lsa_param_at(c, (uint32_t)test_param_index_of(c, "F_max"));
    char doc[256];
    snprintf(doc, sizeof doc, "%s", p->doc);
    size_t n = strlen(doc);
    if (n && doc[n - 1] == '.') doc[n - 1] = '\0';
    char expect[512];
    snprintf(expect, sizeof expect,
             "m.yaml:1:1: error: missing required parameter 'F_max' in "
             "loading_motor (hill_muscle): %s (%s)",
             doc, p->unit);
    if (!lsa_diag_contains(&f->diag, expect)) {
        fprintf(stderr, "expected \"%s\", got:\n", expect);
        test_diag_print(&f->diag);
        fail();
    }
    assert_int_equal(f->diag.errors, 1);
}

/* An unknown plugin lists every registered component that fits the role,
 * and none that does not. */
static void test_unknown_plugin_lists_available(void **state)
{
    test_fixture *f = *state;
    assert_int_equal(test_load(f, GOOD_MODEL_DIR "/../bad/unknown-plugin-near.yaml", NULL, 0), -1);
    assert_int_equal(f->diag.count, 1);
    const char *msg = f->diag.messages[0];
    const char *list = strstr(msg, "available: ");
    assert_non_null(list);
    for (size_t i = 0; i < lsa_registry_count(f->registry); i++) {
        const lamsa_component *c = lsa_registry_at(f->registry, i, NULL);
        char item[128];
        snprintf(item, sizeof item, " %s", c->name);
        int listed = strstr(list, item) != NULL;
        assert_int_equal(listed, lsa_role_accepts(LSA_ROLE_LOADING_MOTOR, c) != 0);
    }
}

static void test_cannot_read(void **state)
{
    test_fixture *f = *state;
    assert_int_equal(test_load(f, GOOD_MODEL_DIR "/no-such-file.yaml", NULL, 0), -1);
    assert_true(lsa_diag_contains(&f->diag, "no-such-file.yaml: error: cannot "
                                            "read model file: "));
    assert_true(test_model_is_empty(&f->model));
    lsa_model_free(&f->model); /* freeing an empty model is safe, twice */
}

static void test_param_index(void **state)
{
    test_fixture *f = *state;
    const lamsa_component *c = lsa_registry_find(f->registry, "rounded_latch", NULL);
    assert_non_null(c);
    int i = lsa_param_index(c, "radius");
    assert_true(i >= 0);
    assert_string_equal(lsa_param_at(c, (uint32_t)i)->name, "radius");
    assert_int_equal(lsa_param_index(c, "radiu"), -1);
    assert_int_equal(lsa_param_index(c, "plugin"), -1);
}

/* Anchors, aliases, quoted keys and comments are plain YAML. */
static void test_yaml_features(void **state)
{
    test_fixture *f = *state;
    static const char text[] = "# comment\n"
                               "name: 'quoted: name'\n"
                               "loading_motor: &motor {plugin: linear_motor, F_max: 0.25, "
                               "v_max: 1, range: 0.005}\n"
                               "unlatching_motor: *motor\n"
                               "\"spring\": {plugin: exponential_spring, k0: 2000, l_c: 0.010}\n"
                               "latch: {plugin: rounded_latch, radius: 2.0e-4, mass: 0.003}\n"
                               "load:\n"
                               "  plugin: point_mass\n"
                               "  mass: &m 1.0e-2\n"
                               "  lever_mass: *m\n"
                               "solver:\n"
                               "...\n";
    int status = test_load_text(f->registry, "features.yaml", text, NULL, 0, &f->model, &f->diag);
    if (status != 0) test_diag_print(&f->diag);
    assert_int_equal(status, 0);
    assert_string_equal(f->model.name, "quoted: name");
    assert_string_equal(f->model.component[LSA_ROLE_UNLATCHING_MOTOR].desc->name, "linear_motor");
    assert_true(test_value(f, LSA_ROLE_LOAD, "lever_mass") == 0.01);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        TEST_FIXTURE_TEST(test_table_a1),
        TEST_FIXTURE_TEST(test_table_a1_positions),
        TEST_FIXTURE_TEST(test_block_style_defaults),
        cmocka_unit_test(test_solver_settings_default),
        TEST_FIXTURE_TEST(test_infinities),
        TEST_FIXTURE_TEST(test_booleans),
        TEST_FIXTURE_TEST(test_set_overrides),
        TEST_FIXTURE_TEST(test_set_supplies_required),
        TEST_FIXTURE_TEST(test_set_errors),
        TEST_FIXTURE_TEST(test_long_set_value),
        TEST_FIXTURE_TEST(test_all_problems_reported),
        TEST_FIXTURE_TEST(test_missing_required_describes_param),
        TEST_FIXTURE_TEST(test_unknown_plugin_lists_available),
        TEST_FIXTURE_TEST(test_cannot_read),
        TEST_FIXTURE_TEST(test_param_index),
        TEST_FIXTURE_TEST(test_yaml_features),
    };
    return cmocka_run_group_tests(tests, test_fixture_group_setup, test_fixture_group_teardown);
}
