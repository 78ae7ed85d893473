/* test_sweep_api.c — sweeps through <lamsa/model.h>: the Fig. 3 grid of
 * models/cook2022-fig3.yaml point by point against
 * tests/reference/table-a1.csv (every row is one of its points; the
 * LaMSA/direct ratios from the reference's own columns), the metrics
 * direct actuation reports being those lamsa_metric_reported says, the
 * same points run on two threads at once giving the same bits, the
 * columns' units and coupled parameters, and a point whose value is out of
 * range refused with a message. */
#include <lamsa/model.h>

#include <math.h>
#include <pthread.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#define MAX_ROWS 32

/* A row of the reference table: the point's coordinates and numbers. */
typedef struct reference_row {
    double load_mass, v_max, r_act;
    double lamsa_v_to, direct_v_to, direct_p_max;
    double lamsa_t_to, direct_t_to;
} reference_row;

static char *source_path(const char *relative)
{
    static char buf[2][4096];
    static int next;
    char *b = buf[next++ % 2];
    snprintf(b, sizeof buf[0], "%s/%s", getenv("LAMSA_SOURCE_ROOT"), relative);
    return b;
}

/* The columns named in the header, by index. */
static int column(const char *header, const char *name)
{
    char copy[2048];
    snprintf(copy, sizeof copy, "%s", header);
    int k = 0;
    for (char *f = strtok(copy, ",\r\n"); f; f = strtok(NULL, ",\r\n"), k++)
        if (strcmp(f, name) == 0) return k;
    fail_msg("no column %s", name);
    return -1;
}

static double field(const char *line, int k)
{
    const char *p = line;
    for (int i = 0; i < k; i++) p = strchr(p, ',') + 1;
    return strtod(p, NULL);
}

static size_t read_reference(reference_row *rows)
{
    FILE *f = fopen(source_path("tests/reference/table-a1.csv"), "r");
    assert_non_null(f);
    char header[2048], line[4096];
    assert_non_null(fgets(header, sizeof header, f));
    int c[8] = {column(header, "load_mass"),   column(header, "v_max"),
                column(header, "r_act"),       column(header, "lamsa_v_to"),
                column(header, "direct_v_to"), column(header, "direct_P_max"),
                column(header, "lamsa_t_to"),  column(header, "direct_t_to")};
    size_t n = 0;
    while (n < MAX_ROWS && fgets(line, sizeof line, f))
        rows[n++] = (reference_row){field(line, c[0]), field(line, c[1]), field(line, c[2]),
                                    field(line, c[3]), field(line, c[4]), field(line, c[5]),
                                    field(line, c[6]), field(line, c[7])};
    fclose(f);
    return n;
}

static int same(double a, double b)
{
    return a == b || (isfinite(b) && fabs(a - b) <= 1e-12 * fabs(b));
}

/* The point of `sw` at the row's coordinates (axes: v_max, r_act, mass). */
static size_t point_of(const lamsa_sweep *sw, const reference_row *row)
{
    for (size_t i = 0; i < lamsa_sweep_points(sw); i++) {
        double coord[3];
        assert_int_equal(lamsa_sweep_coordinates(sw, i, coord), 0);
        if (same(coord[0], row->v_max) && same(coord[1], row->r_act) &&
            same(coord[2], row->load_mass))
            return i;
    }
    fail_msg("no point at load mass %g", row->load_mass);
    return 0;
}

typedef struct outcome {
    double lamsa_v_to, direct_v_to, direct_p_max;
    double ratio_v_to, ratio_t_to;
} outcome;

static double metric(lamsa_simulation *sim, lamsa_system_kind which, const char *name)
{
    double v = NAN;
    lamsa_simulation_metric(sim, which, name, &v);
    return v;
}

static double ratio(lamsa_simulation *sim, const char *name)
{
    double v = NAN;
    lamsa_simulation_ratio(sim, name, &v);
    return v;
}

/* Direct actuation's run has exactly the metrics lamsa_metric_reported
 * gives it; LaMSA's has all. */
static int reports_what_it_should(lamsa_simulation *sim)
{
    int agree = !lamsa_metric_reported(lamsa_metric_count(), LAMSA_SYSTEM_LAMSA);
    for (size_t i = 0; i < lamsa_metric_count(); i++) {
        double v;
        int has =
            lamsa_simulation_metric(sim, LAMSA_SYSTEM_DIRECT, lamsa_metric_name(i, NULL), &v) == 0;
        agree &= has == lamsa_metric_reported(i, LAMSA_SYSTEM_DIRECT);
        agree &= lamsa_metric_reported(i, LAMSA_SYSTEM_LAMSA);
    }
    return agree;
}

static outcome run_point(lamsa_sweep *sw, size_t point)
{
    lamsa_simulation *sim = lamsa_sweep_simulation(sw, point);
    outcome o = {NAN, NAN, NAN, NAN, NAN};
    lamsa_status s;
    if (sim && lamsa_simulation_run(sim, LAMSA_SYSTEM_LAMSA, &s) == 0 &&
        lamsa_simulation_run(sim, LAMSA_SYSTEM_DIRECT, &s) == 0)
        o = (outcome){
            metric(sim, LAMSA_SYSTEM_LAMSA, "v_to"), metric(sim, LAMSA_SYSTEM_DIRECT, "v_to"),
            metric(sim, LAMSA_SYSTEM_DIRECT, "P_max"), ratio(sim, "v_to"), ratio(sim, "t_to")};
    lamsa_simulation_free(sim);
    return o;
}

static void assert_close(double got, double want)
{
    if (!(fabs(got - want) <= 1e-6 * fabs(want))) fail_msg("%.17g, expected %.17g", got, want);
}

static void the_fig3_grid_point_by_point(void **state)
{
    (void)state;
    lamsa_context *ctx = lamsa_context_new(NULL);
    lamsa_sweep *sw = lamsa_sweep_load(ctx, source_path("models/cook2022-fig3.yaml"), NULL, 0);
    assert_non_null(sw);
    assert_int_equal(lamsa_sweep_points(sw), 2 * 2 * 41);
    assert_int_equal(lamsa_sweep_axis_count(sw), 3);
    size_t count = 0;
    const double *values = NULL;
    assert_string_equal(lamsa_sweep_axis(sw, 2, &count, &values), "load.mass");
    assert_int_equal(count, 41);
    assert_true(values[0] == 1e-5 && values[40] == 1.0);
    assert_null(lamsa_sweep_axis(sw, 3, NULL, NULL));
    assert_string_equal(lamsa_sweep_axis_unit(sw, 0), "m/s");
    assert_string_equal(lamsa_sweep_axis_unit(sw, 2), "kg");
    assert_null(lamsa_sweep_axis_unit(sw, 3));
    assert_int_equal(lamsa_sweep_coupled_count(sw), 0);
    assert_null(lamsa_sweep_coupled(sw, 0, NULL));
    reference_row rows[MAX_ROWS];
    size_t n = read_reference(rows);
    assert_true(n >= 15);
    for (size_t r = 0; r < n; r++) {
        outcome o = run_point(sw, point_of(sw, &rows[r]));
        assert_close(o.lamsa_v_to, rows[r].lamsa_v_to);
        assert_close(o.direct_v_to, rows[r].direct_v_to);
        assert_close(o.direct_p_max, rows[r].direct_p_max);
        assert_close(o.ratio_v_to, rows[r].lamsa_v_to / rows[r].direct_v_to);
        assert_close(o.ratio_t_to, rows[r].direct_t_to / rows[r].lamsa_t_to);
    }
    lamsa_simulation *sim = lamsa_sweep_simulation(sw, point_of(sw, &rows[0]));
    lamsa_status status;
    assert_int_equal(lamsa_simulation_run(sim, LAMSA_SYSTEM_DIRECT, &status), 0);
    assert_int_equal(status, LAMSA_STATUS_OK);
    assert_true(reports_what_it_should(sim));
    double unrun;
    assert_int_equal(lamsa_simulation_ratio(sim, "v_to", &unrun), -1); /* LaMSA not run */
    lamsa_simulation_free(sim);
    assert_null(lamsa_sweep_simulation(sw, lamsa_sweep_points(sw)));
    lamsa_sweep_free(sw);
    lamsa_context_free(ctx);
}

typedef struct worker {
    lamsa_sweep *sw;
    size_t first, step, points;
    outcome *out;
} worker;

static void *run_points(void *arg)
{
    worker *w = arg;
    for (size_t i = w->first; i < w->points; i += w->step) w->out[i] = run_point(w->sw, i);
    return NULL;
}

static void points_on_two_threads_give_the_same_bits(void **state)
{
    (void)state;
    lamsa_context *ctx = lamsa_context_new(NULL);
    const char *sets[] = {"solver.rtol=1e-8", "solver.atol=1e-12"};
    lamsa_sweep *sw = lamsa_sweep_load(ctx, source_path("models/cook2022-fig3.yaml"), sets, 2);
    assert_non_null(sw);
    size_t points = 24;
    outcome serial[24], parallel[24];
    worker one = {sw, 0, 1, points, serial};
    run_points(&one);
    worker w[2] = {{sw, 0, 2, points, parallel}, {sw, 1, 2, points, parallel}};
    pthread_t thread[2];
    for (int t = 0; t < 2; t++)
        assert_int_equal(pthread_create(&thread[t], NULL, run_points, &w[t]), 0);
    for (int t = 0; t < 2; t++) assert_int_equal(pthread_join(thread[t], NULL), 0);
    assert_memory_equal(serial, parallel, sizeof serial);
    lamsa_sweep_free(sw);
    lamsa_context_free(ctx);
}

static void a_point_out_of_range_is_refused(void **state)
{
    (void)state;
    static const char text[] =
        "name: bad point\n"
        "loading_motor: {plugin: hill_muscle, F_max: 20, v_max: 5, L_opt: 0.01, r_act: 200}\n"
        "unlatching_motor: {plugin: linear_motor, F_max: 0.25, v_max: 1, range: 0.005}\n"
        "spring: {plugin: linear_spring, k: 2000, mass: 0}\n"
        "latch: {plugin: rounded_latch, radius: '= 2.0e-4 * s', mass: 0.003}\n"
        "load: {plugin: point_mass, mass: 0.01}\n"
        "sweep: {s: [1, -1]}\n";
    lamsa_context *ctx = lamsa_context_new(NULL);
    lamsa_sweep *sw = lamsa_sweep_load_text(ctx, "bad.yaml", text, sizeof text - 1, NULL, 0);
    if (!sw) fail_msg("%s", lamsa_message(ctx, lamsa_message_count(ctx) - 1));
    assert_string_equal(lamsa_sweep_axis_unit(sw, 0), "-");
    assert_int_equal(lamsa_sweep_coupled_count(sw), 1);
    const char *unit = NULL;
    assert_string_equal(lamsa_sweep_coupled(sw, 0, &unit), "latch.radius");
    assert_string_equal(unit, "m");
    lamsa_simulation *ok = lamsa_sweep_simulation(sw, 0);
    assert_non_null(ok);
    double radius = 0;
    assert_int_equal(lamsa_simulation_get(ok, "latch.radius", &radius), 0);
    assert_true(radius == 2.0e-4 * 1);
    lamsa_simulation_free(ok);
    size_t before = lamsa_message_count(ctx);
    assert_null(lamsa_sweep_simulation(sw, 1));
    assert_int_equal(lamsa_message_count(ctx), before + 1);
    assert_non_null(strstr(lamsa_message(ctx, before), "latch.radius"));
    assert_non_null(strstr(lamsa_message(ctx, before), "out of range"));
    lamsa_sweep_free(sw);
    lamsa_context_free(ctx);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(the_fig3_grid_point_by_point),
        cmocka_unit_test(points_on_two_threads_give_the_same_bits),
        cmocka_unit_test(a_point_out_of_range_is_refused),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
