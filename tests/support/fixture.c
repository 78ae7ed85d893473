/* fixture.c — see fixture.h. */
#include "fixture.h"

#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

const char *source_path(const char *relative)
{
    static char buf[4096];
    const char *root = getenv("LAMSA_SOURCE_ROOT");
    if (!root) fail_msg("LAMSA_SOURCE_ROOT is not set (run the tests through meson test)");
    snprintf(buf, sizeof buf, "%s/%s", root, relative);
    return buf;
}

static void fail_with_diag(const lsa_diag *d, const char *what)
{
    for (size_t i = 0; i < d->count; i++) print_error("%s\n", d->messages[i]);
    fail_msg("%s failed", what);
}

static void open_registry(fixture *f)
{
    memset(f, 0, sizeof *f);
    lsa_diag_init(&f->diag);
    const char *dirs[1] = {getenv("LAMSA_PLUGIN_PATH")}; /* may be a ':' list */
    f->registry = lsa_registry_open(dirs, 1, &f->diag);
    assert_non_null(f->registry);
    if (f->diag.errors) fail_with_diag(&f->diag, "opening the plugin registry");
}

/* LAMSA_TEST_METHOD=NAME runs every model of the test with that
 * solver.method (the suites' runs with each backend, tests/solver). */
static void choose_method(fixture *f)
{
    const char *method = getenv("LAMSA_TEST_METHOD");
    if (method && lsa_solver_setting_store_name(&f->model.solver, lsa_solver_setting_find("method"),
                                                method) != 0)
        fail_msg("LAMSA_TEST_METHOD=%s is no solver.method", method);
}

static void create_system(fixture *f)
{
    choose_method(f);
    if (lsa_model_system_create(&f->system, &f->model, NULL, &f->diag) != 0)
        fail_with_diag(&f->diag, "creating the system");
    f->workspace = lsa_workspace_new();
    assert_non_null(f->workspace);
}

void fixture_open(fixture *f, const char *model, const char *const *sets, size_t nsets)
{
    open_registry(f);
    char path[4096];
    snprintf(path, sizeof path, "%s", source_path(model));
    if (lsa_model_load(path, f->registry, sets, nsets, &f->model, &f->diag) != 0)
        fail_with_diag(&f->diag, "loading the model");
    create_system(f);
}

int fixture_try_open_text(fixture *f, const char *name, const char *text)
{
    open_registry(f);
    if (lsa_model_load_text(name, text, strlen(text), f->registry, NULL, 0, &f->model, &f->diag) !=
        0)
        return -1;
    create_system(f);
    return 0;
}

void fixture_open_text(fixture *f, const char *name, const char *text)
{
    if (fixture_try_open_text(f, name, text) != 0) fail_with_diag(&f->diag, "loading the model");
}

void fixture_run(fixture *f)
{
    assert_int_equal(
        lsa_simulate_lamsa(&f->system, &f->model.solver, f->workspace, &f->lamsa, NULL), 0);
    assert_int_equal(
        lsa_simulate_direct(&f->system, &f->model.solver, f->workspace, &f->direct, NULL), 0);
}

void fixture_close(fixture *f)
{
    if (f->workspace) {
        lsa_workspace_free(f->workspace);
        lsa_system_destroy(&f->system);
        lsa_model_free(&f->model);
    }
    lsa_registry_close(f->registry);
    lsa_diag_free(&f->diag);
}

void assert_close(double a, double b, double rel, const char *what)
{
    double err = fabs(a - b);
    if (!(err <= rel * fabs(b)))
        fail_msg("%s: got %.17g, expected %.17g (relative error %.3g > %.3g)", what, a, b,
                 err / fabs(b), rel);
}
