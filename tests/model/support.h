/* support.h — shared helpers of the model-loader tests. */
#ifndef LSA_TEST_MODEL_SUPPORT_H
#define LSA_TEST_MODEL_SUPPORT_H

#include <stddef.h>

#include "base/diag.h"
#include "host/registry.h"
#include "model/model.h"

/* The registry of the build's plugins (LAMSA_PLUGIN_PATH); aborts the test
 * program if it cannot be opened cleanly. */
lsa_registry *test_registry_open(void);

/* Prints every message of d to stderr (for a failing assertion). */
void test_diag_print(const lsa_diag *d);

/* Does every message in d start with "<file>:<line>:<column>: error: "? */
int test_diag_all_positioned(const lsa_diag *d, const char *file);

/* Is every field of the model zero / NULL (as after a failed load)? */
int test_model_is_empty(const lsa_model *m);

/* Loads `text` (named `file`) with `sets`; returns lsa_model_load_text's
 * result. */
int test_load_text(const lsa_registry *r, const char *file, const char *text,
                   const char *const *sets, size_t nsets, lsa_model *m, lsa_diag *d);

/* The registry, diagnostics and model of a cmocka group's tests (the
 * state of test_fixture_group_setup and test_fixture_setup). */
typedef struct test_fixture {
    lsa_registry *registry;
    lsa_diag diag;
    lsa_model model;
} test_fixture;

/* cmocka group setup / teardown: a test_fixture with the registry open. */
int test_fixture_group_setup(void **state);
int test_fixture_group_teardown(void **state);

/* cmocka test setup / teardown: empty diagnostics and model; frees them. */
int test_fixture_setup(void **state);
int test_fixture_teardown(void **state);

/* A cmocka test (in a group of test_fixture_group_setup) run between
 * test_fixture_setup and test_fixture_teardown. */
#define TEST_FIXTURE_TEST(test)                                                                    \
    cmocka_unit_test_setup_teardown(test, test_fixture_setup, test_fixture_teardown)

/* Loads the model file `path` with `sets` into f; returns lsa_model_load's
 * result. */
int test_load(test_fixture *f, const char *path, const char *const *sets, size_t nsets);

/* Asserts that `path` loads with `sets` without errors (printing the
 * messages if not). */
void test_assert_loads(test_fixture *f, const char *path, const char *const *sets, size_t nsets);

/* The index of c's parameter `name`; fails the test if there is none. */
int test_param_index_of(const lamsa_component *c, const char *name);

/* The loaded value of the role's parameter `name`, and its position. */
double test_value(const test_fixture *f, lsa_role role, const char *name);
lsa_pos test_value_pos(const test_fixture *f, lsa_role role, const char *name);

/* Asserts that a load that gave `status` failed with exactly n errors, the
 * i-th containing expect[i] (in any order); prints the messages if their
 * count is not n. */
void test_assert_errors(const test_fixture *f, int status, const char *const *expect, size_t n);

/* A --set option that fails the load, and part of its one error. */
typedef struct test_set_error {
    const char *set;
    const char *expect;
} test_set_error;

/* Asserts that `path`, with each case's --set alone, fails with exactly
 * that one error and an empty model; the fixture in *state is reset
 * (teardown, setup) after each case. */
void test_assert_set_errors(void **state, const char *path, const test_set_error *cases, size_t n);

#endif
