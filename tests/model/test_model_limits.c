/* test_model_limits.c — hostile model files are refused quickly, with one
 * error (docs/model-format.md, section 8): a file over 4 MiB (read from
 * disk, and as text), the "billion laughs" file of the bad corpus (nested
 * aliases), nesting a million levels deep, more than 100000 nodes, more
 * than 1000 anchors.  Files just inside the limits are not refused for
 * them. */
#define _POSIX_C_SOURCE 200809L /* clock_gettime, mkstemp, fdopen */

#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "support.h"

#ifndef BAD_MODEL_DIR
#error "BAD_MODEL_DIR must name the corpus directory"
#endif

#define MIB ((size_t)1 << 20)
/* Generous: each of these takes milliseconds. */
#define QUICK_SECONDS 1.0

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

/* Loads generated YAML (freeing it) and asserts it took < QUICK_SECONDS. */
static int quick_load_text(test_fixture *f, const char *name, char *text)
{
    double t0 = now();
    int status = test_load_text(f->registry, name, text, NULL, 0, &f->model, &f->diag);
    double elapsed = now() - t0;
    free(text);
    assert_true(elapsed < QUICK_SECONDS);
    return status;
}

/* Asserts the load gave exactly one error, containing `expect`. */
static void assert_one_error(const test_fixture *f, int status, const char *expect)
{
    test_assert_errors(f, status, &expect, 1);
    assert_true(test_model_is_empty(&f->model));
}

/* Asserts that no message of the load mentions a limit. */
static void assert_no_limit_error(const test_fixture *f)
{
    static const char *const limits[] = {"too large", "too deep", "too many YAML anchors",
                                         "recursive alias"};
    for (size_t i = 0; i < sizeof limits / sizeof *limits; i++) {
        if (lsa_diag_contains(&f->diag, limits[i])) test_diag_print(&f->diag);
        assert_false(lsa_diag_contains(&f->diag, limits[i]));
    }
}

static const char model_head[] =
    "name: big\n"
    "loading_motor: {plugin: hill_muscle, F_max: 20, v_max: 5, L_opt: 0.010, "
    "r_act: 200}\n"
    "unlatching_motor: {plugin: linear_motor, F_max: 0.25, v_max: 1, "
    "range: 0.005}\n"
    "spring: {plugin: exponential_spring, k0: 2000, l_c: 0.010, F_max: 20, "
    "mass: 2.0e-5}\n"
    "latch: {plugin: rounded_latch, radius: 2.0e-4, mass: 0.003}\n"
    "load: {plugin: point_mass, mass: 0.01}\n";

/* A good model padded with comment lines to at least `size` bytes
 * (malloc'd, NUL-terminated). */
static char *padded_model(size_t size)
{
    char *text = malloc(size + 128);
    assert_non_null(text);
    size_t n = strlen(model_head);
    memcpy(text, model_head, n);
    static const char pad[] = "# padding padding padding padding padding\n";
    while (n < size) {
        memcpy(text + n, pad, sizeof pad - 1);
        n += sizeof pad - 1;
    }
    text[n] = '\0';
    return text;
}

static void test_big_file(void **state)
{
    test_fixture *f = *state;
    char path[] = "/tmp/lamsa-big-model-XXXXXX";
    int fd = mkstemp(path);
    assert_true(fd >= 0);
    FILE *out = fdopen(fd, "wb");
    assert_non_null(out);
    char *text = padded_model(4 * MIB + 1);
    size_t len = strlen(text);
    assert_int_equal(fwrite(text, 1, len, out), len);
    assert_int_equal(fclose(out), 0);
    free(text);

    double t0 = now();
    int status = test_load(f, path, NULL, 0);
    double elapsed = now() - t0;
    unlink(path);
    assert_one_error(f, status, "model file too large (more than 4194304");
    assert_true(elapsed < QUICK_SECONDS);
}

static void test_big_text(void **state)
{
    test_fixture *f = *state;
    int status = quick_load_text(f, "big.yaml", padded_model(4 * MIB + 1));
    assert_one_error(f, status, "model file too large (");
}

/* Just under 4 MiB is not too large (the comments cost nothing). */
static void test_almost_big_text(void **state)
{
    test_fixture *f = *state;
    char *text = padded_model(4 * MIB - 64);
    int status = test_load_text(f->registry, "big.yaml", text, NULL, 0, &f->model, &f->diag);
    free(text);
    if (status != 0) test_diag_print(&f->diag);
    assert_int_equal(status, 0);
}

static void test_billion_laughs(void **state)
{
    test_fixture *f = *state;
    double t0 = now();
    int status = test_load(f, BAD_MODEL_DIR "/billion-laughs.yaml", NULL, 0);
    double elapsed = now() - t0;
    assert_one_error(f, status, "model file too large: alias '*lol");
    assert_true(elapsed < QUICK_SECONDS);
}

/* name: [[[[...0...]]]] nested `levels` deep (malloc'd). */
static char *nested(size_t levels)
{
    char *text = malloc(2 * levels + 16);
    assert_non_null(text);
    size_t n = 0;
    memcpy(text, "name: ", 6);
    n += 6;
    for (size_t i = 0; i < levels; i++) text[n++] = '[';
    text[n++] = '0';
    for (size_t i = 0; i < levels; i++) text[n++] = ']';
    text[n++] = '\n';
    text[n] = '\0';
    return text;
}

static void test_million_levels(void **state)
{
    test_fixture *f = *state;
    int status = quick_load_text(f, "deep.yaml", nested(1000000));
    /* level 1 is the top mapping: the 32nd '[' (column 38) is level 33 */
    assert_one_error(f, status, "deep.yaml:1:38: error: YAML nested too deep");
}

static void test_32_levels(void **state)
{
    test_fixture *f = *state;
    char *text = nested(31);
    test_load_text(f->registry, "deep.yaml", text, NULL, 0, &f->model, &f->diag);
    free(text);
    assert_no_limit_error(f);
}

/* name: [0, 0, ...] with `n` zeros: n + 3 nodes (malloc'd). */
static char *long_sequence(size_t n)
{
    char *text = malloc(3 * n + 16);
    assert_non_null(text);
    size_t len = 0;
    memcpy(text, "name: [", 7);
    len += 7;
    for (size_t i = 0; i < n; i++) {
        memcpy(text + len, i ? ", 0" : "0", i ? 3 : 1);
        len += i ? 3 : 1;
    }
    memcpy(text + len, "]\n", 3);
    return text;
}

static void test_too_many_nodes(void **state)
{
    test_fixture *f = *state;
    char *text = long_sequence(100000 - 2); /* 100001 nodes */
    int status = test_load_text(f->registry, "long.yaml", text, NULL, 0, &f->model, &f->diag);
    free(text);
    assert_one_error(f, status,
                     "long.yaml:1:299999: error: model file too large: more "
                     "than 100000 YAML nodes");
}

static void test_100000_nodes(void **state)
{
    test_fixture *f = *state;
    char *text = long_sequence(100000 - 3);
    test_load_text(f->registry, "long.yaml", text, NULL, 0, &f->model, &f->diag);
    free(text);
    assert_no_limit_error(f);
}

/* name: [&a0 0, &a1 0, ...] with n anchors (malloc'd). */
static char *anchors(size_t n)
{
    char *text = malloc(16 * n + 16);
    if (!text) abort();
    memcpy(text, "name: [", 7);
    size_t len = 7;
    for (size_t i = 0; i < n; i++)
        len += (size_t)sprintf(text + len, "%s&a%zu 0", i ? ", " : "", i);
    memcpy(text + len, "]\n", 3);
    return text;
}

static void test_too_many_anchors(void **state)
{
    test_fixture *f = *state;
    char *text = anchors(1001);
    int status = test_load_text(f->registry, "anchors.yaml", text, NULL, 0, &f->model, &f->diag);
    free(text);
    assert_one_error(f, status, "error: too many YAML anchors (more than 1000");
}

static void test_1000_anchors(void **state)
{
    test_fixture *f = *state;
    char *text = anchors(1000);
    test_load_text(f->registry, "anchors.yaml", text, NULL, 0, &f->model, &f->diag);
    free(text);
    assert_no_limit_error(f);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        TEST_FIXTURE_TEST(test_big_file),         TEST_FIXTURE_TEST(test_big_text),
        TEST_FIXTURE_TEST(test_almost_big_text),  TEST_FIXTURE_TEST(test_billion_laughs),
        TEST_FIXTURE_TEST(test_million_levels),   TEST_FIXTURE_TEST(test_32_levels),
        TEST_FIXTURE_TEST(test_too_many_nodes),   TEST_FIXTURE_TEST(test_100000_nodes),
        TEST_FIXTURE_TEST(test_too_many_anchors), TEST_FIXTURE_TEST(test_1000_anchors),
    };
    return cmocka_run_group_tests(tests, test_fixture_group_setup, test_fixture_group_teardown);
}
