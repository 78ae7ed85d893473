/* plugin_harness.c — see plugin_harness.h. */
#include "plugin_harness.h"

#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void *harness_open(const char *path, lamsa_plugin_entry_fn *entry, char *why, size_t size)
{
    void *handle = dlopen(path, RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
        snprintf(why, size, "dlopen %s: %s", path, dlerror());
        return NULL;
    }
    void *sym = dlsym(handle, LAMSA_PLUGIN_ENTRY_NAME);
    if (!sym) {
        snprintf(why, size, "%s: no %s", path, LAMSA_PLUGIN_ENTRY_NAME);
        dlclose(handle);
        return NULL;
    }
    memcpy(entry, &sym, sizeof *entry); /* object → function pointer */
    return handle;
}

int harness_load(harness_plugin *plugins, size_t n)
{
    const char *dir = getenv("LAMSA_PLUGIN_PATH");
    if (!dir) {
        fprintf(stderr, "LAMSA_PLUGIN_PATH is not set\n");
        return -1;
    }
    for (size_t i = 0; i < n; i++) {
        char path[4096], why[4200];
        snprintf(path, sizeof path, "%s/%s.so", dir, plugins[i].name);
        lamsa_plugin_entry_fn entry;
        plugins[i].handle = harness_open(path, &entry, why, sizeof why);
        if (!plugins[i].handle) {
            fprintf(stderr, "%s\n", why);
            return -1;
        }
        plugins[i].component = entry(0);
        if (!plugins[i].component || entry(1) != NULL) {
            fprintf(stderr, "%s: expected exactly one descriptor\n", path);
            return -1;
        }
    }
    return 0;
}

void harness_unload(harness_plugin *plugins, size_t n)
{
    for (size_t i = 0; i < n; i++)
        if (plugins[i].handle) dlclose(plugins[i].handle);
}

/* ---- the test program's set ---- */

static harness_plugin *set_plugins;
static size_t set_count;

void harness_use(harness_plugin *plugins, size_t n)
{
    set_plugins = plugins;
    set_count = n;
}

int harness_setup(void **state)
{
    (void)state;
    return harness_load(set_plugins, set_count);
}

int harness_teardown(void **state)
{
    (void)state;
    harness_unload(set_plugins, set_count);
    return 0;
}

const lamsa_component *component(int plugin)
{
    assert_true(plugin >= 0 && (size_t)plugin < set_count);
    return set_plugins[plugin].component;
}

/* ---- the fake host ---- */

harness_errors harness_last_errors;

static void fake_log(void *context, lamsa_log_level level, const char *format, ...)
{
    (void)context;
    (void)level;
    (void)format;
}

static void fake_error(void *context, const char *parameter, const char *format, ...)
{
    harness_errors *e = context;
    e->count++;
    snprintf(e->parameter, sizeof e->parameter, "%s", parameter ? parameter : "");
    va_list ap;
    va_start(ap, format);
    vsnprintf(e->message, sizeof e->message, format, ap);
    va_end(ap);
}

const lamsa_host harness_host = {
    .struct_size = sizeof(lamsa_host),
    .abi_major = LAMSA_ABI_MAJOR,
    .abi_minor = LAMSA_ABI_MINOR,
    .context = &harness_last_errors,
    .log = fake_log,
    .error = fake_error,
};

/* ---- parameter values ---- */

/* Index of parameter `name` of c, or -1. */
static int harness_param_index(const lamsa_component *c, const char *name)
{
    for (uint32_t i = 0; i < c->param_count; i++)
        if (strcmp(c->params[i].name, name) == 0) return (int)i;
    return -1;
}

/* Defaults, overridden by `set`; NaN for absent DERIVED parameters.  Fails
 * the test on an unknown name, a missing required value or a value the host
 * would refuse: create only ever sees valid single values. */
static void fill_values(const lamsa_component *c, const named_value *set, double *values)
{
    assert_true(c->param_count <= HARNESS_MAX_PARAMS);
    for (uint32_t i = 0; i < c->param_count; i++)
        values[i] = (c->params[i].flags & (LAMSA_PARAM_REQUIRED | LAMSA_PARAM_DERIVED))
                        ? NAN
                        : c->params[i].default_value;
    for (const named_value *s = set; s->name; s++) {
        int i = harness_param_index(c, s->name);
        if (i < 0) fail_msg("%s has no parameter %s", c->name, s->name);
        values[i] = s->value;
    }
    for (uint32_t i = 0; i < c->param_count; i++)
        if (!param_value_allowed(&c->params[i], values[i]))
            fail_msg("%s: %s = %g is not allowed", c->name, c->params[i].name, values[i]);
}

lamsa_instance *make(int plugin, const named_value *set)
{
    const lamsa_component *c = component(plugin);
    double values[HARNESS_MAX_PARAMS];
    fill_values(c, set, values);
    memset(&harness_last_errors, 0, sizeof harness_last_errors);
    lamsa_instance *self = c->create(&harness_host, values);
    if (!self)
        fail_msg("%s: create failed: %s: %s", c->name, harness_last_errors.parameter,
                 harness_last_errors.message);
    assert_int_equal(harness_last_errors.count, 0);
    return self;
}

void expect_rejected(int plugin, const named_value *set, const char *parameter)
{
    const lamsa_component *c = component(plugin);
    double values[HARNESS_MAX_PARAMS];
    fill_values(c, set, values);
    memset(&harness_last_errors, 0, sizeof harness_last_errors);
    lamsa_instance *self = c->create(&harness_host, values);
    if (self) {
        c->destroy(self);
        fail_msg("%s: create accepted an inconsistent set (%s)", c->name, parameter);
    }
    assert_true(harness_last_errors.count >= 1);
    assert_string_equal(harness_last_errors.parameter, parameter);
    assert_true(strlen(harness_last_errors.message) > 0);
}

void destroy(int plugin, lamsa_instance *self) { component(plugin)->destroy(self); }

/* ---- latches ---- */

lamsa_latch_geometry latch_at(int plugin, const lamsa_instance *l, double x, int expected_status)
{
    lamsa_latch_geometry g = {-1.0, -1.0, -1.0};
    int status = component(plugin)->latch->geometry(l, x, &g);
    if ((status != 0) != (expected_status != 0)) fail_msg("geometry(%.17g) returned %d", x, status);
    return g;
}

void expect_geometry(int plugin, const lamsa_instance *l, double x, lamsa_latch_geometry expected,
                     double rtol)
{
    lamsa_latch_geometry g = latch_at(plugin, l, x, 0);
    expect_close(g.height, expected.height, rtol);
    expect_close(g.slope, expected.slope, rtol);
    expect_close(g.curvature, expected.curvature, rtol);
}

void expect_flat(int plugin, const lamsa_instance *l, double x)
{
    lamsa_latch_geometry g = latch_at(plugin, l, x, 0);
    assert_true(g.height == 0.0 && g.slope == 0.0 && g.curvature == 0.0);
}

void expect_off_surface(int plugin, const lamsa_instance *l, double x)
{
    lamsa_latch_geometry g = latch_at(plugin, l, x, 1);
    expect_nan(g.height);
    expect_nan(g.slope);
    expect_nan(g.curvature);
}

double rise_at(int plugin, const lamsa_instance *l, double x)
{
    return latch_at(plugin, l, x, 0).height - latch_at(plugin, l, 0.0, 0).height;
}

lamsa_latch_properties latch_properties(int plugin, const lamsa_instance *l)
{
    lamsa_latch_properties p;
    memset(&p, 0, sizeof p);
    p.struct_size = sizeof p;
    component(plugin)->latch->properties(l, &p);
    return p;
}

void expect_latch_values(const lamsa_latch_properties *p, double mass, double mu, double v0,
                         double min_latching_dist, double max_latching_dist)
{
    assert_true(p->mass == mass);
    assert_true(p->mu == mu);
    assert_true(p->v0 == v0);
    assert_true(p->min_latching_dist == min_latching_dist);
    assert_true(p->max_latching_dist == max_latching_dist);
}
