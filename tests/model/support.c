/* support.c — shared helpers of the model-loader tests; see support.h. */
#include "support.h"

#include <setjmp.h>
#include <stdarg.h>
#include <stdint.h>

#include <cmocka.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

lsa_registry *test_registry_open(void)
{
    const char *dir = getenv("LAMSA_PLUGIN_PATH");
    if (!dir) {
        fprintf(stderr, "LAMSA_PLUGIN_PATH is not set\n");
        exit(1);
    }
    lsa_diag d;
    lsa_diag_init(&d);
    lsa_registry *r = lsa_registry_open(&dir, 1, &d);
    if (!r || d.errors || lsa_registry_count(r) == 0) {
        fprintf(stderr, "cannot open the plugin registry at %s\n", dir);
        test_diag_print(&d);
        exit(1);
    }
    lsa_diag_free(&d);
    return r;
}

void test_diag_print(const lsa_diag *d)
{
    for (size_t i = 0; i < d->count; i++) fprintf(stderr, "  | %s\n", d->messages[i]);
}

static int positioned(const char *msg, const char *file)
{
    size_t n = strlen(file);
    if (strncmp(msg, file, n) != 0 || msg[n] != ':') return 0;
    int line = 0, column = 0, used = 0;
    if (sscanf(msg + n, ":%d:%d: error: %n", &line, &column, &used) != 2) return 0;
    return used > 0 && line > 0 && column > 0;
}

int test_diag_all_positioned(const lsa_diag *d, const char *file)
{
    for (size_t i = 0; i < d->count; i++)
        if (!positioned(d->messages[i], file)) return 0;
    return 1;
}

int test_model_is_empty(const lsa_model *m)
{
    static const lsa_model zero;
    return memcmp(m, &zero, sizeof zero) == 0;
}

int test_load_text(const lsa_registry *r, const char *file, const char *text,
                   const char *const *sets, size_t nsets, lsa_model *m, lsa_diag *d)
{
    return lsa_model_load_text(file, text, strlen(text), r, sets, nsets, m, d);
}

int test_fixture_group_setup(void **state)
{
    test_fixture *f = calloc(1, sizeof *f);
    if (!f) return -1;
    f->registry = test_registry_open();
    *state = f;
    return 0;
}

int test_fixture_group_teardown(void **state)
{
    test_fixture *f = *state;
    lsa_registry_close(f->registry);
    free(f);
    return 0;
}

int test_fixture_setup(void **state)
{
    test_fixture *f = *state;
    lsa_diag_init(&f->diag);
    memset(&f->model, 0, sizeof f->model);
    return 0;
}

int test_fixture_teardown(void **state)
{
    test_fixture *f = *state;
    lsa_model_free(&f->model);
    lsa_diag_free(&f->diag);
    return 0;
}

int test_load(test_fixture *f, const char *path, const char *const *sets, size_t nsets)
{
    return lsa_model_load(path, f->registry, sets, nsets, &f->model, &f->diag);
}

void test_assert_loads(test_fixture *f, const char *path, const char *const *sets, size_t nsets)
{
    int status = test_load(f, path, sets, nsets);
    if (status != 0 || f->diag.errors != 0) test_diag_print(&f->diag);
    assert_int_equal(status, 0);
    assert_int_equal(f->diag.errors, 0);
}

int test_param_index_of(const lamsa_component *c, const char *name)
{
    int i = lsa_param_index(c, name);
    if (i < 0) fail_msg("%s has no parameter '%s'", c->name, name);
    return i;
}

double test_value(const test_fixture *f, lsa_role role, const char *name)
{
    const lsa_model_component *mc = &f->model.component[role];
    return mc->values[test_param_index_of(mc->desc, name)];
}

lsa_pos test_value_pos(const test_fixture *f, lsa_role role, const char *name)
{
    const lsa_model_component *mc = &f->model.component[role];
    return mc->value_pos[test_param_index_of(mc->desc, name)];
}

void test_assert_errors(const test_fixture *f, int status, const char *const *expect, size_t n)
{
    if (f->diag.errors != n) test_diag_print(&f->diag);
    assert_int_equal(status, -1);
    assert_int_equal(f->diag.errors, n);
    for (size_t i = 0; i < n; i++)
        if (!lsa_diag_contains(&f->diag, expect[i]))
            fail_msg("no message containing \"%s\"", expect[i]);
}

void test_assert_set_errors(void **state, const char *path, const test_set_error *cases, size_t n)
{
    test_fixture *f = *state;
    for (size_t i = 0; i < n; i++) {
        const char *sets[] = {cases[i].set};
        int status = test_load(f, path, sets, 1);
        if (status != -1 || f->diag.errors != 1 || !lsa_diag_contains(&f->diag, cases[i].expect)) {
            fprintf(stderr, "--set %s: expected \"%s\", got:\n", cases[i].set, cases[i].expect);
            test_diag_print(&f->diag);
        }
        assert_int_equal(status, -1);
        assert_int_equal(f->diag.errors, 1);
        assert_true(lsa_diag_contains(&f->diag, cases[i].expect));
        assert_true(test_model_is_empty(&f->model));
        test_fixture_teardown(state);
        test_fixture_setup(state);
    }
}
