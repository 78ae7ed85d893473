/* test_example.c — the example plugin of docs/plugin-abi.md
 * (tests/host/example_spring.c) works: built as a module, found and
 * validated by the loader, meeting the plugin tests' descriptor contract
 * (tests/plugins/descriptor_rules.h), created through a host table,
 * evaluated as the ABI says, and driving a whole LaMSA simulation to the
 * analytic result of model.md §8 (instantaneous unlatching with a linear
 * spring).
 *
 * The same source is also linked into this program with its entry point
 * renamed (LAMSA_PLUGIN_ENTRY=example_entry, as a host that links plugins
 * in statically does), and added with lsa_registry_add.
 *
 * EXAMPLE_PLUGIN_DIR holds example_spring.so; PLUGIN_BUILD_DIR the
 * built-ins (tests/host/meson.build). */
#include "host_test.h"
#include "descriptor_rules.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "model/model.h"
#include "solver/simulate.h"
#include "system/system.h"

/* ---- a host table that records what the plugin reports ---- */

typedef struct recorder {
    int errors;
    char last[512];
} recorder;

static void record_log(void *context, lamsa_log_level level, const char *format, ...)
{
    (void)context, (void)level, (void)format;
}

static void record_error(void *context, const char *parameter, const char *format, ...)
{
    recorder *rec = context;
    rec->errors++;
    snprintf(rec->last, sizeof rec->last, "%s: %s", parameter ? parameter : "-", format);
}

static lamsa_host host_for(recorder *rec)
{
    return (lamsa_host){sizeof(lamsa_host), LAMSA_ABI_MAJOR, LAMSA_ABI_MINOR, rec,
                        record_log,         record_error};
}

/* |got - want| <= tol, with both printed on failure */
#define assert_near(got, want, tol) assert_near_((got), (want), (tol), #got, __LINE__)
static void assert_near_(double got, double want, double tol, const char *what, int line)
{
    if (!(fabs(got - want) <= tol))
        fail_msg("line %d: %s = %.17g, expected %.17g +- %g", line, what, got, want, tol);
}

/* ---- the module through the loader ---- */

static const lamsa_component *load_example(lsa_registry **r, lsa_diag *diag)
{
    *r = open_one(EXAMPLE_PLUGIN_DIR, diag);
    expect_clean(diag);
    assert_int_equal(lsa_registry_count(*r), 1);
    const char *path = NULL;
    const lamsa_component *c = lsa_registry_find(*r, "example_linear_spring", &path);
    assert_non_null(c);
    assert_string_equal(path, join(EXAMPLE_PLUGIN_DIR, "example_spring.so"));
    return c;
}

static int index_of(const lamsa_component *c, const char *name)
{
    for (uint32_t i = 0; i < c->param_count; i++)
        if (strcmp(lsa_param_at(c, i)->name, name) == 0) return (int)i;
    fail_msg("parameter %s missing", name);
    return -1;
}

static void descriptor_as_documented(void **state)
{
    (void)state;
    lsa_diag diag;
    lsa_diag_init(&diag);
    lsa_registry *r;
    const lamsa_component *c = load_example(&r, &diag);
    char why[512];
    if (descriptor_problem(c, why, sizeof why)) fail_msg("%s", why);
    assert_int_equal(c->kind, LAMSA_KIND_SPRING);
    assert_true(lsa_role_accepts(LSA_ROLE_SPRING, c));
    assert_int_equal(c->param_count, 3);
    const lamsa_param *k = lsa_param_at(c, (uint32_t)index_of(c, "k"));
    assert_string_equal(k->unit, "N/m");
    assert_true(k->flags & LAMSA_PARAM_REQUIRED);
    assert_true(k->flags & LAMSA_PARAM_MIN_EXCLUSIVE);
    const lamsa_param *fmax = lsa_param_at(c, (uint32_t)index_of(c, "F_max"));
    assert_true(fmax->flags & LAMSA_PARAM_INF_OK);
    assert_true(isinf(fmax->default_value));
    assert_null(c->prepare);
    assert_null(c->state_count);
    assert_null(c->breakpoints);
    lsa_registry_close(r);
    lsa_diag_free(&diag);
}

/* create → evaluate → destroy, as a host does it. */
static void create_evaluate_destroy(void **state)
{
    (void)state;
    lsa_diag diag;
    lsa_diag_init(&diag);
    lsa_registry *r;
    const lamsa_component *c = load_example(&r, &diag);
    recorder rec = {0, ""};
    lamsa_host host = host_for(&rec);
    double values[3];
    values[index_of(c, "k")] = 1000.0;
    values[index_of(c, "mass")] = 0.003;
    values[index_of(c, "F_max")] = 2.0;
    lamsa_instance *self = c->create(&host, values);
    assert_non_null(self);
    assert_int_equal(rec.errors, 0);
    const lamsa_spring_api *s = c->spring;
    /* model.md §1: positive when pushing towards y = 0; the loaded y is < 0 */
    assert_near(s->force(self, 0.0, -1e-3, 0.0, NULL), 1.0, 1e-15);
    assert_near(s->force(self, 0.0, 1e-3, 0.0, NULL), -1.0, 1e-15);
    /* saturation at ±F_max; range = F_max / k */
    assert_near(s->force(self, 0.0, -0.01, 0.0, NULL), 2.0, 0.0);
    assert_near(s->force(self, 0.0, 0.01, 0.0, NULL), -2.0, 0.0);
    assert_near(s->range(self), 2e-3, 1e-18);
    assert_near(s->mass(self), 0.003, 0.0);
    /* the relaxed state: t = +inf, state NULL */
    assert_near(s->force(self, INFINITY, -1e-3, 0.0, NULL), 1.0, 1e-15);
    /* outside the domain: NaN */
    assert_true(isnan(s->force(self, 0.0, NAN, 0.0, NULL)));
    assert_true(isnan(s->force(self, 0.0, -INFINITY, 0.0, NULL)));
    c->destroy(self);

    values[index_of(c, "F_max")] = INFINITY;
    self = c->create(&host, values);
    assert_non_null(self);
    assert_true(isinf(s->range(self)));
    assert_near(s->force(self, 0.0, -1.0, 0.0, NULL), 1000.0, 1e-12);
    c->destroy(self);
    lsa_registry_close(r);
    lsa_diag_free(&diag);
}

/* The same source linked in, entry renamed, added by lsa_registry_add. */
static void linked_in_with_renamed_entry(void **state)
{
    (void)state;
    lsa_diag diag;
    lsa_diag_init(&diag);
    lsa_registry *r = lsa_registry_new();
    assert_non_null(r);
    assert_int_equal(lsa_registry_add(r, LAMSA_PLUGIN_ENTRY, "(linked in)", &diag), 0);
    expect_clean(&diag);
    const char *path = NULL;
    const lamsa_component *c = lsa_registry_find(r, "example_linear_spring", &path);
    assert_non_null(c);
    assert_ptr_equal(c, LAMSA_PLUGIN_ENTRY(0));
    assert_null(LAMSA_PLUGIN_ENTRY(1));
    assert_string_equal(path, "(linked in)");
    lsa_registry_close(r);
    lsa_diag_free(&diag);
}

/* ---- a whole simulation with the example as the spring ---- */

/* Runs the LaMSA system of `yaml` with the built-ins and the example. */
static void simulate(const char *yaml, lsa_result *result)
{
    lsa_diag diag;
    lsa_diag_init(&diag);
    const char *dirs[2] = {PLUGIN_BUILD_DIR, EXAMPLE_PLUGIN_DIR};
    lsa_registry *r = lsa_registry_open(dirs, 2, &diag);
    assert_non_null(r);
    expect_clean(&diag);
    lsa_model model;
    if (lsa_model_load_text("example.yaml", yaml, strlen(yaml), r, NULL, 0, &model, &diag) != 0) {
        print_diag(&diag);
        fail_msg("the model with the example spring does not load");
    }
    lsa_system sys;
    if (lsa_model_system_create(&sys, &model, NULL, &diag) != 0) {
        print_diag(&diag);
        fail_msg("the system with the example spring cannot be created");
    }
    lsa_workspace *w = lsa_workspace_new();
    assert_non_null(w);
    assert_int_equal(lsa_simulate_lamsa(&sys, &model.solver, w, result, NULL), 0);
    if (result->status != LAMSA_STATUS_OK)
        fail_msg("status %s: %s", lsa_status_name(result->status), result->reason);
    lsa_workspace_free(w);
    lsa_system_destroy(&sys);
    lsa_model_free(&model);
    lsa_registry_close(r);
    lsa_diag_free(&diag);
}

static void close_to(double got, double want, double rel, const char *what)
{
    if (!(fabs(got - want) <= rel * fabs(want)))
        fail_msg("%s: got %.17g, expected %.17g", what, got, want);
}

/* model.md §8: a rounded latch leaving with v0² ≥ F_sp(y0) R / m_eff unlatches
 * instantly; with a linear spring the rest is harmonic motion from rest:
 * v_to = |y0| sqrt(k / m_eff), t_to = (π/2) sqrt(m_eff / k).  The loading
 * motor's constant 1 N loads k = 1000 N/m to y0 = -1 mm. */
static void drives_a_simulation(void **state)
{
    (void)state;
    const char *yaml =
        "loading_motor: {plugin: linear_motor, F_max: 1, v_max: .inf, range: 0.01}\n"
        "unlatching_motor: {plugin: linear_motor, F_max: 0.25, v_max: 1, range: 0.005}\n"
        "spring: {plugin: example_linear_spring, k: 1000, mass: 0.003}\n"
        "latch: {plugin: rounded_latch, radius: 1.0e-4, mass: 0.003, v0: 1}\n"
        "load: {plugin: point_mass, mass: 0.01}\n"
        "solver: {rtol: 1.0e-10, atol: 1.0e-14}\n";
    lsa_result res;
    simulate(yaml, &res);
    const double k = 1000.0, y0 = -1e-3, m_eff = 0.01 + 0.003 / 3.0;
    close_to(res.value[LSA_Y0], y0, 1e-9, "y0");
    assert_true(res.value[LSA_T_L] == 0.0);
    close_to(res.value[LSA_E_SPRING], 0.5 * k * y0 * y0, 1e-8, "E_spring");
    close_to(fabs(res.value[LSA_V_TO]), fabs(y0) * sqrt(k / m_eff), 1e-7, "v_to");
    close_to(res.value[LSA_T_TO], acos(-1.0) / 2 * sqrt(m_eff / k), 1e-7, "t_to");

    /* Saturating at F_max = 0.5 N < the motor's 1 N: loading stops at the
     * spring's range, F_max / k (model.md §2: y0 = -bound). */
    const char *saturating =
        "loading_motor: {plugin: linear_motor, F_max: 1, v_max: .inf, range: 0.01}\n"
        "unlatching_motor: {plugin: linear_motor, F_max: 0.25, v_max: 1, range: 0.005}\n"
        "spring: {plugin: example_linear_spring, k: 1000, F_max: 0.5}\n"
        "latch: {plugin: rounded_latch, radius: 1.0e-4, mass: 0.003, v0: 1}\n"
        "load: {plugin: point_mass, mass: 0.01}\n";
    simulate(saturating, &res);
    close_to(res.value[LSA_Y0], -0.5 / k, 1e-9, "y0 at the spring's range");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(descriptor_as_documented),
        cmocka_unit_test(create_evaluate_destroy),
        cmocka_unit_test(linked_in_with_renamed_entry),
        cmocka_unit_test(drives_a_simulation),
    };
    return cmocka_run_group_tests_name("example plugin", tests, NULL, NULL);
}
