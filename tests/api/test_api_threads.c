/* test_api_threads.c — simulations of one context on concurrent threads
 * (<lamsa/lamsa.h> allows it), made of components through the engine's
 * API alone (no model file), each with a spring whose prepare fails and
 * says why through host->error, naming its own k (tests/solver/plugins/
 * faulty_spring.c).  Every run must return -1 and leave exactly its
 * message, intact, in the context's messages.  The messages must not
 * race: meson also runs this under helgrind (tests/api/meson.build). */
#include <lamsa/lamsa.h>

#include <pthread.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#define THREADS 4
#define RUNS 10 /* per thread */

typedef struct worker {
    lamsa_simulation *sim;
    int errors; /* runs that returned -1 */
} worker;

static void *run_failing(void *arg)
{
    worker *w = arg;
    for (int i = 0; i < RUNS; i++) {
        lamsa_status s;
        w->errors += lamsa_simulation_run(w->sim, LAMSA_SYSTEM_LAMSA, &s) == -1;
    }
    return NULL;
}

static double stiffness(int t) { return 2000.0 + t; }

/* tests/solver/models/faulty-spring.yaml, with prepare failing */
static void set_values(lamsa_simulation *sim, int t)
{
    static const struct {
        const char *name;
        double value;
    } values[] = {
        {"loading_motor.F_max", 20},
        {"loading_motor.v_max", 5},
        {"loading_motor.L_opt", 0.010},
        {"loading_motor.r_act", 200},
        {"unlatching_motor.F_max", 0.25},
        {"unlatching_motor.v_max", 1},
        {"unlatching_motor.range", 0.005},
        {"spring.fail_above", -0.001},
        {"spring.prepare_status", -1},
        {"latch.radius", 2.0e-4},
        {"latch.mass", 0.003},
        {"load.mass", 0.01},
    };
    for (size_t i = 0; i < sizeof values / sizeof *values; i++)
        assert_int_equal(lamsa_simulation_set(sim, values[i].name, values[i].value), 0);
    assert_int_equal(lamsa_simulation_set(sim, "spring.k", stiffness(t)), 0);
}

static void concurrent_prepare_errors_reach_the_context_intact(void **state)
{
    (void)state;
    lamsa_context *ctx = lamsa_context_new(NULL);
    assert_non_null(ctx);
    const lamsa_components components = {"hill_muscle", "linear_motor", "faulty_spring",
                                         "rounded_latch", "point_mass"};
    worker w[THREADS];
    for (int t = 0; t < THREADS; t++) {
        w[t] = (worker){lamsa_simulation_new(ctx, &components), 0};
        assert_non_null(w[t].sim);
        set_values(w[t].sim, t);
    }
    size_t before = lamsa_message_count(ctx);
    pthread_t thread[THREADS];
    for (int t = 0; t < THREADS; t++)
        assert_int_equal(pthread_create(&thread[t], NULL, run_failing, &w[t]), 0);
    for (int t = 0; t < THREADS; t++) assert_int_equal(pthread_join(thread[t], NULL), 0);
    assert_int_equal(lamsa_message_count(ctx) - before, THREADS * RUNS);
    for (int t = 0; t < THREADS; t++) {
        assert_int_equal(w[t].errors, RUNS);
        char expected[256];
        snprintf(expected, sizeof expected,
                 "error: spring (faulty_spring): parameter 'prepare_status': prepare fails as "
                 "asked (k = %g N/m)",
                 stiffness(t));
        int found = 0;
        for (size_t i = before; i < lamsa_message_count(ctx); i++)
            found += strcmp(lamsa_message(ctx, i), expected) == 0;
        if (found != RUNS) fail_msg("\"%s\" %d times, not %d", expected, found, RUNS);
        lamsa_simulation_free(w[t].sim);
    }
    lamsa_context_free(ctx);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(concurrent_prepare_errors_reach_the_context_intact),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
