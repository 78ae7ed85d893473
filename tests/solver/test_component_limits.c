/* test_component_limits.c — what a component may declare beyond the
 * host's room (core/system/system.c): more breakpoints than
 * LSA_MAX_BREAKPOINTS, more internal states than LSA_MAX_COMPONENT_STATES
 * (also where a sum of two counts would wrap around in 32 bits), and a
 * prepare that fails without saying why.  Each is an error naming the
 * component, never a silent cut or a crash; at the limits the system is
 * created and runs. */
#include "fixture.h"

#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "system/system.h"

#define MODEL "tests/solver/models/declaring.yaml"

/* Loads MODEL with `sets` and tries to create its system: 0 (created,
 * then destroyed) or -1 (f->diag says why). */
static int try_create(fixture *f, const char *const *sets, size_t nsets)
{
    memset(f, 0, sizeof *f);
    lsa_diag_init(&f->diag);
    const char *dirs[1] = {getenv("LAMSA_PLUGIN_PATH")};
    f->registry = lsa_registry_open(dirs, 1, &f->diag);
    assert_non_null(f->registry);
    if (lsa_model_load(source_path(MODEL), f->registry, sets, nsets, &f->model, &f->diag) != 0) {
        for (size_t i = 0; i < f->diag.count; i++) print_error("%s\n", f->diag.messages[i]);
        fail_msg("loading %s failed", MODEL);
    }
    int rc = lsa_model_system_create(&f->system, &f->model, NULL, &f->diag);
    lsa_system_destroy(&f->system);
    lsa_model_free(&f->model);
    lsa_registry_close(f->registry);
    return rc;
}

static void expect_refused(const char *set, const char *const *parts, size_t nparts)
{
    fixture f;
    if (try_create(&f, &set, 1) == 0) fail_msg("%s: the system was created", set);
    assert_int_equal(f.diag.errors, 1);
    for (size_t i = 0; i < nparts; i++)
        if (!strstr(f.diag.messages[0], parts[i]))
            fail_msg("%s: \"%s\" lacks \"%s\"", set, f.diag.messages[0], parts[i]);
    lsa_diag_free(&f.diag);
}

#define EXPECT_REFUSED(set, ...)                                                                   \
    expect_refused(set, (const char *const[]){__VA_ARGS__},                                        \
                   sizeof((const char *const[]){__VA_ARGS__}) / sizeof(const char *))

static void expect_created(const char *const *sets, size_t nsets)
{
    fixture f;
    if (try_create(&f, sets, nsets) != 0) {
        for (size_t i = 0; i < f.diag.count; i++) print_error("%s\n", f.diag.messages[i]);
        fail_msg("%s: the system was refused", sets[0]);
    }
    lsa_diag_free(&f.diag);
}

static void breakpoints_past_the_limit_are_an_error(void **state)
{
    (void)state;
    const char *at_limit[] = {"spring.breakpoints=16", "unlatching_motor.breakpoints=16"};
    expect_created(at_limit, 2);
    EXPECT_REFUSED("spring.breakpoints=17", "spring (declaring_spring)", "17 breakpoints",
                   "at most 16");
    EXPECT_REFUSED("unlatching_motor.breakpoints=4294967295", "unlatching_motor (declaring_motor)",
                   "4294967295 breakpoints", "at most 16");
}

static void states_past_the_limit_are_an_error(void **state)
{
    (void)state;
    const char *at_limit[] = {"spring.states=6", "unlatching_motor.states=7"};
    expect_created(at_limit, 2);
    EXPECT_REFUSED("spring.states=14", "spring (declaring_spring)", "14 internal states",
                   "at most 13");
    /* 4294967295 + 1 wraps to 0 in 32 bits: still 4294967296 states */
    fixture f;
    const char *wrap[] = {"spring.states=4294967295", "unlatching_motor.states=1"};
    assert_int_equal(try_create(&f, wrap, 2), -1);
    assert_true(lsa_diag_contains(&f.diag, "declare 4294967296 internal states together"));
    lsa_diag_free(&f.diag);
}

/* Breakpoints at the limit are used: the system runs to take-off. */
static void breakpoints_at_the_limit_run(void **state)
{
    (void)state;
    const char *sets[] = {"spring.breakpoints=16", "unlatching_motor.breakpoints=16"};
    fixture f;
    fixture_open(&f, MODEL, sets, 2);
    assert_int_equal(f.system.part[LSA_ROLE_SPRING].nbreakpoints, 16);
    fixture_run(&f);
    assert_int_equal(f.lamsa.status, LAMSA_STATUS_OK);
    fixture_close(&f);
}

/* A prepare that returns error without host->error: the run's error
 * still names the component. */
static void unexplained_prepare_error_names_the_component(void **state)
{
    (void)state;
    const char *sets[] = {"spring.prepare_status=-1", "spring.explain=false"};
    fixture f;
    fixture_open(&f, "tests/solver/models/faulty-spring.yaml", sets, 2);
    assert_int_equal(lsa_simulate_lamsa(&f.system, &f.model.solver, f.workspace, &f.lamsa, NULL),
                     -1);
    assert_int_equal(f.diag.errors, 1);
    assert_true(lsa_diag_contains(&f.diag, "spring (faulty_spring, "));
    assert_true(lsa_diag_contains(&f.diag, "): prepare failed without a reason"));
    fixture_close(&f);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(breakpoints_past_the_limit_are_an_error),
        cmocka_unit_test(states_past_the_limit_are_an_error),
        cmocka_unit_test(breakpoints_at_the_limit_run),
        cmocka_unit_test(unexplained_prepare_error_names_the_component),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
