/* test_engine_api.c — liblamsa alone (<lamsa/lamsa.h>, no model file and
 * no liblamsa-model): a system made of components by name, its parameters
 * and solver settings set by name, run and checked against
 * tests/reference/table-a1.csv (the Table A1 system, fv+act rows); and
 * every way of asking for something that is not there gives -1 or NULL
 * with a message naming what was asked. */
#include <lamsa/lamsa.h>

#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

static const lamsa_components table_a1 = {"hill_muscle", "linear_motor", "exponential_spring",
                                          "rounded_latch", "point_mass"};

typedef struct setting {
    const char *name;
    double value;
} setting;

/* Table A1 of Cook et al. 2022 (as models/cook2022-table-a1.yaml). */
static const setting table_a1_values[] = {
    {"loading_motor.F_max", 20},
    {"loading_motor.v_max", 5},
    {"loading_motor.L_opt", 0.010},
    {"loading_motor.L_initial", 0.010},
    {"loading_motor.r_act", 200},
    {"unlatching_motor.F_max", 0.25},
    {"unlatching_motor.v_max", 1},
    {"unlatching_motor.range", 0.005},
    {"spring.k0", 2000},
    {"spring.l_c", 0.010},
    {"spring.F_max", 20},
    {"spring.mass", 2.0e-5},
    {"latch.radius", 2.0e-4},
    {"latch.mass", 0.003},
    {"load.mass", 0.01},
    {"solver.rtol", 1e-10},
    {"solver.atol", 1e-14},
};

static lamsa_simulation *table_a1_simulation(lamsa_context *ctx)
{
    lamsa_simulation *sim = lamsa_simulation_new(ctx, &table_a1);
    assert_non_null(sim);
    for (size_t i = 0; i < sizeof table_a1_values / sizeof *table_a1_values; i++)
        if (lamsa_simulation_set(sim, table_a1_values[i].name, table_a1_values[i].value) != 0)
            fail_msg("set %s: %s", table_a1_values[i].name,
                     lamsa_message(ctx, lamsa_message_count(ctx) - 1));
    return sim;
}

static void assert_close(double got, double want, double rel)
{
    if (!(fabs(got - want) <= rel * fabs(want))) fail_msg("%.17g, expected %.17g", got, want);
}

static double metric(lamsa_simulation *sim, lamsa_system_kind which, const char *name)
{
    double v = NAN;
    assert_int_equal(lamsa_simulation_metric(sim, which, name, &v), 0);
    return v;
}

static void runs_components_without_a_model_file(void **state)
{
    (void)state;
    lamsa_context *ctx = lamsa_context_new(NULL);
    assert_non_null(ctx);
    lamsa_simulation *sim = table_a1_simulation(ctx);
    lamsa_status s = LAMSA_STATUS_ERROR;
    assert_int_equal(lamsa_simulation_run(sim, LAMSA_SYSTEM_LAMSA, &s), 0);
    assert_int_equal(s, LAMSA_STATUS_OK);
    /* tests/reference/table-a1.csv, load_mass 0.01, fv+act */
    assert_close(metric(sim, LAMSA_SYSTEM_LAMSA, "v_to"), 0.9245073681887327, 1e-6);
    assert_int_equal(lamsa_simulation_run(sim, LAMSA_SYSTEM_DIRECT, &s), 0);
    assert_close(metric(sim, LAMSA_SYSTEM_DIRECT, "v_to"), 1.2242729188306536, 1e-6);
    /* a new value takes effect at the next run: load_mass 0.1, fv+act */
    assert_int_equal(lamsa_simulation_set(sim, "load.mass", 0.1), 0);
    double v = NAN;
    assert_int_equal(lamsa_simulation_metric(sim, LAMSA_SYSTEM_LAMSA, "v_to", &v), -1);
    assert_int_equal(lamsa_simulation_run(sim, LAMSA_SYSTEM_LAMSA, &s), 0);
    assert_close(metric(sim, LAMSA_SYSTEM_LAMSA, "v_to"), 0.2939049203056788, 1e-6);
    assert_int_equal(lamsa_simulation_get(sim, "load.mass", &v), 0);
    assert_true(v == 0.1);
    assert_int_equal(lamsa_simulation_get(sim, "solver.max_evaluations", &v), 0);
    assert_true(v == 0); /* the default: scaled to the model */
    lamsa_simulation_free(sim);
    lamsa_context_free(ctx);
}

/* Some message of ctx from index `from` on contains `needle`. */
static void assert_message(const lamsa_context *ctx, size_t from, const char *needle)
{
    for (size_t i = from; i < lamsa_message_count(ctx); i++)
        if (strstr(lamsa_message(ctx, i), needle)) return;
    fail_msg("no message contains \"%s\"", needle);
}

static void unknown_or_misplaced_components_are_refused(void **state)
{
    (void)state;
    lamsa_context *ctx = lamsa_context_new(NULL);
    lamsa_components c = table_a1;
    c.loading_motor = "hill_musle";
    assert_null(lamsa_simulation_new(ctx, &c));
    assert_message(ctx, 0,
                   "unknown plugin 'hill_musle' for loading_motor; did you mean "
                   "'hill_muscle'?");
    size_t before = lamsa_message_count(ctx);
    c = table_a1;
    c.spring = "rounded_latch";
    assert_null(lamsa_simulation_new(ctx, &c));
    assert_message(ctx, before, "plugin 'rounded_latch' is a latch; spring needs a spring");
    before = lamsa_message_count(ctx);
    c = table_a1;
    c.load = NULL;
    assert_null(lamsa_simulation_new(ctx, &c));
    assert_message(ctx, before, "no component named for load");
    lamsa_context_free(ctx);
}

static void required_parameters_must_be_set_before_a_run(void **state)
{
    (void)state;
    lamsa_context *ctx = lamsa_context_new(NULL);
    lamsa_simulation *sim = lamsa_simulation_new(ctx, &table_a1);
    assert_non_null(sim);
    double v = 0;
    assert_int_equal(lamsa_simulation_get(sim, "load.mass", &v), 0);
    assert_true(isnan(v)); /* point_mass's mass has no default */
    lamsa_status s;
    size_t before = lamsa_message_count(ctx);
    assert_int_equal(lamsa_simulation_run(sim, LAMSA_SYSTEM_LAMSA, &s), -1);
    assert_message(ctx, before,
                   "missing required parameter 'mass' in load (point_mass): set "
                   "load.mass");
    assert_string_equal(lamsa_simulation_reason(sim, LAMSA_SYSTEM_LAMSA), "not run");
    lamsa_simulation_free(sim);
    lamsa_context_free(ctx);
}

static void bad_values_and_names_change_nothing(void **state)
{
    (void)state;
    lamsa_context *ctx = lamsa_context_new(NULL);
    lamsa_simulation *sim = table_a1_simulation(ctx);
    static const struct {
        const char *name;
        double value;
        const char *message;
    } bad[] = {
        {"latch.mu", -0.1, "latch.mu: -0.1 is out of range; expected a value >= 0"},
        {"latch.radius", NAN, "latch.radius: nan is not a number (NaN)"},
        {"load.mass", INFINITY,
         "load.mass: inf is not allowed (this parameter must be "
         "finite)"},
        {"latch.radus", 1,
         "unknown parameter 'latch.radus' (expected ROLE.PARAMETER or "
         "solver.SETTING); did you mean 'latch.radius'?"},
        {"spring", 1, "unknown parameter 'spring'"},
        {"solver.rtl", 1e-6, "unknown setting 'rtl' in solver; did you mean 'rtol'?"},
        {"solver.samples", 2.5, "solver.samples: 2.5 is not an integer"},
    };
    for (size_t i = 0; i < sizeof bad / sizeof *bad; i++) {
        size_t before = lamsa_message_count(ctx);
        if (lamsa_simulation_set(sim, bad[i].name, bad[i].value) != -1)
            fail_msg("%s = %g was taken", bad[i].name, bad[i].value);
        assert_message(ctx, before, bad[i].message);
    }
    lamsa_status s;
    size_t before = lamsa_message_count(ctx);
    if (lamsa_simulation_run(sim, LAMSA_SYSTEM_LAMSA, &s) != 0)
        fail_msg("run: %s", lamsa_message(ctx, before));
    assert_close(metric(sim, LAMSA_SYSTEM_LAMSA, "v_to"), 0.9245073681887327, 1e-6);
    lamsa_simulation_free(sim);
    lamsa_context_free(ctx);
}

/* solver.method takes a name (lamsa_simulation_set_name), not a number; the
 * other backend gives the same take-off (tests/reference/table-a1.csv). */
static void chooses_the_integrator_by_name(void **state)
{
    (void)state;
    lamsa_context *ctx = lamsa_context_new(NULL);
    lamsa_simulation *sim = table_a1_simulation(ctx);
    lamsa_status s = LAMSA_STATUS_ERROR;
    assert_string_equal(lamsa_simulation_get_name(sim, "solver.method"), "dopri5");
    assert_int_equal(lamsa_simulation_set_name(sim, "solver.method", "arkode"), 0);
    assert_string_equal(lamsa_simulation_get_name(sim, "solver.method"), "arkode");
    assert_null(lamsa_simulation_get_name(sim, "solver.rtol"));
    assert_int_equal(lamsa_simulation_run(sim, LAMSA_SYSTEM_LAMSA, &s), 0);
    assert_int_equal(s, LAMSA_STATUS_OK);
    assert_close(metric(sim, LAMSA_SYSTEM_LAMSA, "v_to"), 0.9245073681887327, 1e-6);
    size_t before = lamsa_message_count(ctx);
    assert_int_equal(lamsa_simulation_set_name(sim, "solver.method", "dopri"), -1);
    assert_message(ctx, before,
                   "expected one of arkode, dopri5, got 'dopri'; did you mean "
                   "'dopri5'?");
    double v = 0;
    assert_int_equal(lamsa_simulation_set(sim, "solver.method", 1.0), -1);
    assert_int_equal(lamsa_simulation_get(sim, "solver.method", &v), -1);
    assert_int_equal(lamsa_simulation_set_name(sim, "solver.rtol", "1e-8"), -1);
    lamsa_simulation_free(sim);
    lamsa_context_free(ctx);
}

/* A run's result is a function of the system and settings alone: direct
 * actuation alone, after a LaMSA run, and after itself give the same bits
 * (ARKODE's ReInit once carried its step controller's history over, so the
 * second of two runs differed in the last bits: this system showed it in
 * a_max). */
static void a_run_does_not_depend_on_the_run_before(void **state)
{
    (void)state;
    static const char *const metrics[] = {"t_to", "v_to", "v_max", "a_max", "KE_max", "P_max"};
    lamsa_context *ctx = lamsa_context_new(NULL);
    double first[6] = {0};
    for (int before = 0; before < 3; before++) {
        lamsa_simulation *sim = table_a1_simulation(ctx);
        assert_int_equal(lamsa_simulation_set(sim, "spring.k0", 200), 0);
        assert_int_equal(lamsa_simulation_set(sim, "load.mass", 1e-5), 0);
        assert_int_equal(lamsa_simulation_set(sim, "solver.rtol", 1e-8), 0);
        assert_int_equal(lamsa_simulation_set(sim, "solver.atol", 1e-12), 0);
        lamsa_status s;
        if (before == 1) assert_int_equal(lamsa_simulation_run(sim, LAMSA_SYSTEM_LAMSA, &s), 0);
        if (before == 2) assert_int_equal(lamsa_simulation_run(sim, LAMSA_SYSTEM_DIRECT, &s), 0);
        assert_int_equal(lamsa_simulation_run(sim, LAMSA_SYSTEM_DIRECT, &s), 0);
        for (int m = 0; m < 6; m++) {
            double v = metric(sim, LAMSA_SYSTEM_DIRECT, metrics[m]);
            if (before == 0)
                first[m] = v;
            else if (memcmp(&v, &first[m], sizeof v) != 0)
                fail_msg("%s %.17g after %s, %.17g alone", metrics[m], v,
                         before == 1 ? "a LaMSA run" : "a direct run", first[m]);
        }
        lamsa_simulation_free(sim);
    }
    lamsa_context_free(ctx);
}

/* The registry as plugin.h describes it: the built-in rounded latch
 * (docs/components.md) and its radius; a simulation's components. */
static void components_and_their_parameters(void **state)
{
    (void)state;
    lamsa_context *ctx = lamsa_context_new(NULL);
    assert_true(lamsa_component_count(ctx) >= 13);
    int seen = 0;
    for (size_t i = 0; i < lamsa_component_count(ctx); i++) {
        const char *file = NULL;
        const lamsa_component *c = lamsa_component_at(ctx, i, &file);
        assert_non_null(c);
        assert_non_null(strstr(file, c->name));
        seen += strcmp(c->name, "rounded_latch") == 0;
    }
    assert_int_equal(seen, 1);
    assert_null(lamsa_component_at(ctx, lamsa_component_count(ctx), NULL));
    const lamsa_component *latch = lamsa_component_find(ctx, "rounded_latch", NULL);
    assert_non_null(latch);
    assert_int_equal(latch->kind, LAMSA_KIND_LATCH);
    const lamsa_param *radius = NULL;
    for (uint32_t i = 0; i < latch->param_count; i++)
        if (strcmp(lamsa_component_param(latch, i)->name, "radius") == 0)
            radius = lamsa_component_param(latch, i);
    assert_non_null(radius);
    assert_string_equal(radius->unit, "m");
    assert_null(lamsa_component_param(latch, latch->param_count));
    assert_null(lamsa_component_find(ctx, "no_such_component", NULL));
    lamsa_simulation *sim = lamsa_simulation_new(ctx, &table_a1);
    assert_ptr_equal(lamsa_simulation_component(sim, "latch", NULL), latch);
    assert_null(lamsa_simulation_component(sim, "lever", NULL));
    const char *unit = NULL;
    int v_to = 0;
    for (size_t m = 0; m < lamsa_metric_count(); m++)
        if (strcmp(lamsa_metric_name(m, &unit), "v_to") == 0) v_to = strcmp(unit, "m/s") == 0;
    assert_true(v_to);
    assert_null(lamsa_metric_name(lamsa_metric_count(), NULL));
    lamsa_simulation_free(sim);
    lamsa_context_free(ctx);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(runs_components_without_a_model_file),
        cmocka_unit_test(chooses_the_integrator_by_name),
        cmocka_unit_test(unknown_or_misplaced_components_are_refused),
        cmocka_unit_test(required_parameters_must_be_set_before_a_run),
        cmocka_unit_test(bad_values_and_names_change_nothing),
        cmocka_unit_test(a_run_does_not_depend_on_the_run_before),
        cmocka_unit_test(components_and_their_parameters),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
