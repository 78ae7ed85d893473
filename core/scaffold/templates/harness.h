/* SPDX-License-Identifier: MIT */
/*
 * harness.h — a small test harness for one lamsa plugin module, scaffolded
 * by `lamsa new-plugin`: load the module as lamsa does (dlopen with
 * RTLD_NOW | RTLD_LOCAL, then its one entry symbol), check the descriptor's
 * head and parameter table, and create instances from the table's defaults.
 * CHECK and CHECK_CLOSE count failures; main returns harness_result().
 */
#ifndef HARNESS_H
#define HARNESS_H

#include <lamsa/plugin.h>

#include <dlfcn.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

static int harness_failures;

static void harness_check(int ok, const char *what, const char *file, int line)
{
    if (!ok) {
        fprintf(stderr, "%s:%d: check failed: %s\n", file, line, what);
        harness_failures++;
    }
}

#define CHECK(cond) harness_check((cond) != 0, #cond, __FILE__, __LINE__)

/* |got - want| ≤ rtol |want| (or ≤ rtol when want = 0). */
#define CHECK_CLOSE(got, want, rtol)                                                               \
    harness_check(fabs((got) - (want)) <= (rtol) * (fabs(want) > 0.0 ? fabs(want) : 1.0),          \
                  #got " == " #want, __FILE__, __LINE__)

static int harness_result(void)
{
    if (harness_failures) fprintf(stderr, "%d check(s) failed\n", harness_failures);
    return harness_failures ? 1 : 0;
}

/* The host table a plugin's create receives: messages go to stderr. */
static void harness_log(void *context, lamsa_log_level level, const char *format, ...)
{
    (void)context;
    va_list ap;
    va_start(ap, format);
    fprintf(stderr, "plugin log (%d): ", (int)level);
    vfprintf(stderr, format, ap);
    fputc('\n', stderr);
    va_end(ap);
}

static void harness_error(void *context, const char *parameter, const char *format, ...)
{
    (void)context;
    va_list ap;
    va_start(ap, format);
    fprintf(stderr, "plugin error (%s): ", parameter ? parameter : "-");
    vfprintf(stderr, format, ap);
    fputc('\n', stderr);
    va_end(ap);
}

static const lamsa_host harness_host = {
    .struct_size = sizeof(lamsa_host),
    .abi_major = LAMSA_ABI_MAJOR,
    .abi_minor = LAMSA_ABI_MINOR,
    .context = NULL,
    .log = harness_log,
    .error = harness_error,
};

/* The module's one component, its head and table checked; NULL if the
 * module does not load.  *handle is for dlclose. */
static const lamsa_component *harness_load(const char *path, void **handle)
{
    *handle = dlopen(path, RTLD_NOW | RTLD_LOCAL);
    if (!*handle) {
        fprintf(stderr, "cannot load %s: %s\n", path, dlerror());
        return NULL;
    }
    void *symbol = dlsym(*handle, LAMSA_PLUGIN_ENTRY_NAME);
    lamsa_plugin_entry_fn entry;
    CHECK(symbol != NULL);
    if (!symbol) return NULL;
    memcpy(&entry, &symbol, sizeof entry); /* POSIX: object to function */
    const lamsa_component *c = entry(0);
    CHECK(c != NULL && entry(1) == NULL);
    if (!c) return NULL;
    CHECK(c->abi_major == LAMSA_ABI_MAJOR && c->abi_minor <= LAMSA_ABI_MINOR);
    CHECK(c->struct_size == sizeof(lamsa_component));
    CHECK(c->param_size == sizeof(lamsa_param));
    for (uint32_t i = 0; i < c->param_count; i++) {
        const lamsa_param *p = &c->params[i];
        CHECK(p->name && p->unit && p->doc && p->min <= p->max);
        /* every default lies within [min, max] (no REQUIRED rows here) */
        CHECK(p->default_value >= p->min && p->default_value <= p->max);
    }
    return c;
}

/* An instance from the defaults, with parameter `name` (NULL: none) set to
 * `value`. */
static lamsa_instance *harness_create(const lamsa_component *c, const char *name, double value)
{
    double values[64];
    CHECK(c->param_count <= 64);
    for (uint32_t i = 0; i < c->param_count && i < 64; i++)
        values[i] =
            name && strcmp(c->params[i].name, name) == 0 ? value : c->params[i].default_value;
    lamsa_instance *self = c->create(&harness_host, values);
    CHECK(self != NULL);
    return self;
}

#endif /* HARNESS_H */
