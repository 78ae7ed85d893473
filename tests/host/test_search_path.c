/* test_search_path.c — lsa_plugin_search_path (core/host/search_path.c):
 * --plugin-path, then $LAMSA_PLUGIN_PATH, then the built-in directory,
 * which $LAMSA_BUILTIN_PLUGIN_DIR overrides and, set empty, blanks.
 *
 * This program does not run from the build's core/ directory, so its
 * built-in directory, not overridden, is the installed one:
 * PLUGIN_INSTALL_DIR (from tests/host/meson.build). */
#define _DEFAULT_SOURCE /* setenv, unsetenv */
#include "host_test.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static void set(const char *var, const char *value)
{
    if (value)
        assert_int_equal(setenv(var, value, 1), 0);
    else
        assert_int_equal(unsetenv(var), 0);
}

/* Sets both variables (NULL: unset), computes the path for `cli`, and
 * compares it with the expected list (NULL-terminated). */
static void expect_path(const char *cli, const char *env, const char *builtin,
                        const char *const *expected)
{
    set("LAMSA_PLUGIN_PATH", env);
    set("LAMSA_BUILTIN_PLUGIN_DIR", builtin);
    const char *dirs[3] = {"(unset)", "(unset)", "(unset)"};
    size_t n = lsa_plugin_search_path(cli, dirs);
    size_t want = 0;
    while (expected[want]) want++;
    if (n != want) {
        for (size_t i = 0; i < n && i < 3; i++) print_error("dirs[%zu] = %s\n", i, dirs[i]);
        fail_msg("search path has %zu entries, expected %zu", n, want);
    }
    for (size_t i = 0; i < n; i++) assert_string_equal(dirs[i], expected[i]);
}

static void precedence_cli_env_builtin(void **state)
{
    (void)state;
    expect_path("/cli", "/env1:/env2", "/builtin",
                (const char *const[]){"/cli", "/env1:/env2", "/builtin", NULL});
}

static void absent_or_empty_entries_are_dropped(void **state)
{
    (void)state;
    /* no --plugin-path */
    expect_path(NULL, "/env", "/builtin", (const char *const[]){"/env", "/builtin", NULL});
    expect_path("", "/env", "/builtin", (const char *const[]){"/env", "/builtin", NULL});
    /* no LAMSA_PLUGIN_PATH, or an empty one */
    expect_path("/cli", NULL, "/builtin", (const char *const[]){"/cli", "/builtin", NULL});
    expect_path("/cli", "", "/builtin", (const char *const[]){"/cli", "/builtin", NULL});
    /* nothing but the built-in directory */
    expect_path(NULL, NULL, "/builtin", (const char *const[]){"/builtin", NULL});
}

static void empty_builtin_variable_blanks_builtin_dir(void **state)
{
    (void)state;
    expect_path("/cli", "/env", "", (const char *const[]){"/cli", "/env", NULL});
    expect_path(NULL, NULL, "", (const char *const[]){NULL});
}

static void unset_builtin_variable_means_installed_dir(void **state)
{
    (void)state;
    expect_path("/cli", "/env", NULL,
                (const char *const[]){"/cli", "/env", PLUGIN_INSTALL_DIR, NULL});
    expect_path(NULL, NULL, NULL, (const char *const[]){PLUGIN_INSTALL_DIR, NULL});
}

/* The order is the order of loading: with the same component in the
 * --plugin-path directory and in $LAMSA_PLUGIN_PATH, the --plugin-path
 * one is indexed and the other reported as the duplicate. */
static void earlier_entries_are_loaded_first(void **state)
{
    (void)state;
    set("LAMSA_PLUGIN_PATH", DUP_PLUGIN_DIR);
    set("LAMSA_BUILTIN_PLUGIN_DIR", "");
    char *dir = scratch_dir(SCRATCH_PARENT, "cli-dir");
    assert_int_equal(symlink(join(DUP_PLUGIN_DIR, "dup_b.so"), join(dir, "first.so")), 0);
    const char *dirs[3];
    size_t n = lsa_plugin_search_path(dir, dirs);
    assert_int_equal(n, 2);
    lsa_diag diag;
    lsa_diag_init(&diag);
    lsa_registry *r = lsa_registry_open(dirs, n, &diag);
    assert_non_null(r);
    const char *path = NULL;
    assert_non_null(lsa_registry_find(r, "duplicate_name", &path));
    assert_string_equal(path, join(dir, "first.so"));
    char expected[8192];
    snprintf(expected, sizeof expected, "defined twice: in %s and in %s", join(dir, "first.so"),
             join(DUP_PLUGIN_DIR, "dup_a.so"));
    expect_error(&diag, join(DUP_PLUGIN_DIR, "dup_a.so"), expected);
    lsa_registry_close(r);
    lsa_diag_free(&diag);
    remove_scratch_dir(dir);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(precedence_cli_env_builtin),
        cmocka_unit_test(absent_or_empty_entries_are_dropped),
        cmocka_unit_test(empty_builtin_variable_blanks_builtin_dir),
        cmocka_unit_test(unset_builtin_variable_means_installed_dir),
        cmocka_unit_test(earlier_entries_are_loaded_first),
    };
    return cmocka_run_group_tests_name("plugin search path", tests, NULL, NULL);
}
