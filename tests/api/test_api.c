/* test_api.c — the public API of <lamsa/model.h>, simulations of model
 * files, used as a library user would (only the public headers, the
 * shared liblamsa-model and liblamsa), checked against
 * tests/reference/table-a1.csv (10 g, fv+act row). */
#include <lamsa/model.h>

#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

static const char *model_path(void)
{
    static char buf[4096];
    snprintf(buf, sizeof buf, "%s/models/cook2022-table-a1.yaml", getenv("LAMSA_SOURCE_ROOT"));
    return buf;
}

static void runs_the_default_model(void **state)
{
    (void)state;
    lamsa_context *ctx = lamsa_context_new(NULL);
    assert_non_null(ctx);
    lamsa_simulation *sim = lamsa_simulation_load(ctx, model_path(), NULL, 0);
    assert_non_null(sim);
    lamsa_status s = LAMSA_STATUS_ERROR;
    assert_int_equal(lamsa_simulation_run(sim, LAMSA_SYSTEM_LAMSA, &s), 0);
    assert_int_equal(s, LAMSA_STATUS_OK);
    assert_string_equal(lamsa_status_name(s), "ok");
    double v = 0;
    assert_int_equal(lamsa_simulation_metric(sim, LAMSA_SYSTEM_LAMSA, "v_to", &v), 0);
    assert_true(fabs(v - 0.9245073681887327) < 1e-6 * 0.9245073681887327); /* reference */
    assert_int_equal(lamsa_simulation_run(sim, LAMSA_SYSTEM_DIRECT, &s), 0);
    assert_int_equal(lamsa_simulation_metric(sim, LAMSA_SYSTEM_DIRECT, "P_max", &v), 0);
    assert_true(fabs(v - 3.8244334461002434) < 1e-6 * 3.8244334461002434); /* reference */
    assert_int_equal(lamsa_simulation_metric(sim, LAMSA_SYSTEM_DIRECT, "W_um", &v), -1);
    assert_int_equal(lamsa_simulation_metric(sim, LAMSA_SYSTEM_DIRECT, "nonsense", &v), -1);
    lamsa_simulation_free(sim);
    lamsa_context_free(ctx);
}

static void overrides_and_statuses(void **state)
{
    (void)state;
    lamsa_context *ctx = lamsa_context_new(NULL);
    const char *sets[] = {"latch.mu=0.1"};
    lamsa_simulation *sim = lamsa_simulation_load(ctx, model_path(), sets, 1);
    assert_non_null(sim);
    lamsa_status s;
    assert_int_equal(lamsa_simulation_run(sim, LAMSA_SYSTEM_LAMSA, &s), 0);
    assert_int_equal(s, LAMSA_STATUS_LATCH_STUCK);
    double v;
    assert_int_equal(lamsa_simulation_metric(sim, LAMSA_SYSTEM_LAMSA, "t_to", &v), -1);
    assert_true(strlen(lamsa_simulation_reason(sim, LAMSA_SYSTEM_LAMSA)) > 0);
    lamsa_simulation_free(sim);
    lamsa_context_free(ctx);
    /* the host-reported status of a crashed isolated run has its name */
    assert_int_equal(LAMSA_STATUS_PLUGIN_FAILED, 6);
    assert_string_equal(lamsa_status_name(LAMSA_STATUS_PLUGIN_FAILED), "plugin_failed");
}

static void bad_input_gives_messages(void **state)
{
    (void)state;
    lamsa_context *ctx = lamsa_context_new(NULL);
    const char *sets[] = {"latch.radus=1"};
    assert_null(lamsa_simulation_load(ctx, model_path(), sets, 1));
    assert_true(lamsa_message_count(ctx) >= 1);
    int found = 0;
    for (size_t i = 0; i < lamsa_message_count(ctx); i++)
        found |= strstr(lamsa_message(ctx, i), "did you mean 'radius'") != NULL;
    assert_true(found);
    assert_null(lamsa_simulation_load(ctx, "/nonexistent.yaml", NULL, 0));
    lamsa_context_free(ctx);
}

/* An error in a model file, in parts: file, line and column of the value
 * (the YAML's own coordinates), the text without them. */
static void messages_in_parts(void **state)
{
    (void)state;
    static const char text[] =
        "name: t\n"
        "loading_motor: {plugin: hill_muscle, F_max: 20, v_max: 5, L_opt: 0.01, r_act: 200}\n"
        "unlatching_motor: {plugin: linear_motor, F_max: 0.25, v_max: 1, range: 0.005}\n"
        "spring: {plugin: linear_spring, k: 2000, mass: 0}\n"
        "latch: {plugin: rounded_latch, radius: -2.0e-4, mass: 0.003}\n"
        "load: {plugin: point_mass, mass: 0.01}\n";
    lamsa_context *ctx = lamsa_context_new(NULL);
    assert_null(lamsa_simulation_load_text(ctx, "inline.yaml", text, sizeof text - 1, NULL, 0));
    size_t n = lamsa_message_count(ctx);
    assert_true(n >= 1);
    int is_error = 0, line = 0, column = 0;
    const char *file = NULL;
    const char *body = lamsa_message_parts(ctx, n - 1, &is_error, &file, &line, &column);
    assert_non_null(body);
    assert_true(is_error);
    assert_string_equal(file, "inline.yaml");
    assert_int_equal(line, 5);
    assert_int_equal(column, (int)(strstr(text + 0, "radius: -2") - strstr(text, "latch:")) + 9);
    assert_non_null(strstr(body, "radius in latch"));
    assert_null(strstr(body, "inline.yaml"));
    assert_string_equal(
        lamsa_message(ctx, n - 1) + strlen(lamsa_message(ctx, n - 1)) - strlen(body), body);
    assert_null(lamsa_message_parts(ctx, n, NULL, NULL, NULL, NULL));
    lamsa_context_free(ctx);
}

/* A model file's values are the file's (coupled parameters follow from
 * it): set takes solver settings only, and says so for a parameter. */
static void a_model_simulation_sets_solver_settings_only(void **state)
{
    (void)state;
    lamsa_context *ctx = lamsa_context_new(NULL);
    lamsa_simulation *sim = lamsa_simulation_load(ctx, model_path(), NULL, 0);
    assert_non_null(sim);
    double v = 0;
    assert_int_equal(lamsa_simulation_get(sim, "solver.rtol", &v), 0);
    assert_true(v == 1e-10); /* the file's solver: section */
    assert_int_equal(lamsa_simulation_get(sim, "load.mass", &v), 0);
    assert_true(v == 0.01);
    size_t before = lamsa_message_count(ctx);
    assert_int_equal(lamsa_simulation_set(sim, "load.mass", 0.02), -1);
    assert_non_null(strstr(lamsa_message(ctx, before), "only solver settings can be set"));
    assert_int_equal(lamsa_simulation_set(sim, "solver.rtol", 1e-9), 0);
    lamsa_simulation_free(sim);
    lamsa_context_free(ctx);
}

static size_t column_index(const char *name)
{
    for (size_t j = 0; j < lamsa_series_column_count(); j++)
        if (strcmp(lamsa_series_column_name(j, NULL), name) == 0) return j;
    fail_msg("no column %s", name);
    return 0;
}

/* A recorded run's rows (docs/model.md §7): solver.samples per phase, from
 * t = 0 in time order, the phases in order, the last row at take-off with
 * the metrics' t_to and v_to (the load is a point mass: y is the end
 * mass's coordinate). */
static void recorded_runs_keep_their_time_series(void **state)
{
    (void)state;
    lamsa_context *ctx = lamsa_context_new(NULL);
    lamsa_simulation *sim = lamsa_simulation_load(ctx, model_path(), NULL, 0);
    assert_non_null(sim);
    lamsa_simulation_record(sim, 1);
    double samples = 0;
    assert_int_equal(lamsa_simulation_get(sim, "solver.samples", &samples), 0);
    static const struct {
        lamsa_system_kind which;
        size_t phases;
        const char *phase[2];
    } systems[] = {{LAMSA_SYSTEM_LAMSA, 2, {"unlatching", "actuation"}},
                   {LAMSA_SYSTEM_DIRECT, 1, {"direct", NULL}}};
    for (size_t k = 0; k < 2; k++) {
        lamsa_system_kind which = systems[k].which;
        lamsa_status s;
        assert_int_equal(lamsa_simulation_run(sim, which, &s), 0);
        size_t rows = lamsa_simulation_rows(sim, which);
        assert_int_equal(rows, systems[k].phases * (size_t)samples);
        double *t = malloc(rows * sizeof *t), *ydot = malloc(rows * sizeof *ydot);
        assert_int_equal(lamsa_simulation_column(sim, which, column_index("t"), t), 0);
        assert_int_equal(lamsa_simulation_column(sim, which, column_index("ydot"), ydot), 0);
        assert_true(t[0] == 0.0);
        size_t phase = 0;
        for (size_t i = 0; i < rows; i++) {
            if (i) assert_true(t[i] >= t[i - 1]);
            if (strcmp(lamsa_simulation_phase(sim, which, i), systems[k].phase[phase]) != 0)
                assert_string_equal(lamsa_simulation_phase(sim, which, i),
                                    systems[k].phase[++phase]);
        }
        assert_int_equal(phase, systems[k].phases - 1);
        assert_null(lamsa_simulation_phase(sim, which, rows));
        double t_to, v_to;
        assert_int_equal(lamsa_simulation_metric(sim, which, "t_to", &t_to), 0);
        assert_int_equal(lamsa_simulation_metric(sim, which, "v_to", &v_to), 0);
        assert_true(fabs(t[rows - 1] - t_to) <= 1e-12 * t_to);
        assert_true(fabs(ydot[rows - 1] - v_to) <= 1e-12 * v_to);
        assert_int_equal(lamsa_simulation_column(sim, which, lamsa_series_column_count(), t), -1);
        free(t);
        free(ydot);
    }
    lamsa_simulation_record(sim, 0);
    lamsa_status s;
    assert_int_equal(lamsa_simulation_run(sim, LAMSA_SYSTEM_LAMSA, &s), 0);
    assert_int_equal(lamsa_simulation_rows(sim, LAMSA_SYSTEM_LAMSA), 0);
    lamsa_simulation_free(sim);
    lamsa_context_free(ctx);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(runs_the_default_model),
        cmocka_unit_test(overrides_and_statuses),
        cmocka_unit_test(bad_input_gives_messages),
        cmocka_unit_test(messages_in_parts),
        cmocka_unit_test(a_model_simulation_sets_solver_settings_only),
        cmocka_unit_test(recorded_runs_keep_their_time_series),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
