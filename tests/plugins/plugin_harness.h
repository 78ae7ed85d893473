/*
 * plugin_harness.h — what a unit test of component plugins needs to treat
 * them as the host would: load modules by name (dlopen from
 * $LAMSA_PLUGIN_PATH, RTLD_NOW | RTLD_LOCAL, the one entry symbol), a fake
 * host table recording errors, parameter values by name checked as the
 * host checks them, create/reject helpers and tolerant comparisons.
 * cmocka-based: failures call fail_msg.
 */
#ifndef LAMSA_TEST_PLUGIN_HARNESS_H
#define LAMSA_TEST_PLUGIN_HARNESS_H

#include <lamsa/plugin.h>

#include <math.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>

#define HARNESS_MAX_PARAMS 32

/* A loaded plugin module and its one descriptor. */
typedef struct harness_plugin {
    const char *name;          /* module and component name */
    uint32_t kind;             /* expected lamsa_kind       */
    void *handle;
    const lamsa_component *component;
} harness_plugin;

/* dlopen each of plugins[0 .. n-1] by name; 0, or -1 with a message on
 * stderr (each module must hold exactly one descriptor). */
int harness_load(harness_plugin *plugins, size_t n);
void harness_unload(harness_plugin *plugins, size_t n);

/* The errors the fake host received since the last make/reject. */
typedef struct harness_errors {
    int count;
    char parameter[64]; /* of the last error; "" for NULL */
    char message[256];
} harness_errors;
extern harness_errors harness_last_errors;
extern const lamsa_host harness_host;

typedef struct named_value {
    const char *name;
    double value;
} named_value;
#define END_VALUES {NULL, 0.0}

/* Index of parameter `name` of c, or -1. */
int harness_param_index(const lamsa_component *c, const char *name);
/* The parameter `name` of c (fails the test if absent). */
const lamsa_param *harness_param(const lamsa_component *c, const char *name);
/* Whether v satisfies p's bounds and flags (the host's check). */
int harness_value_allowed(const lamsa_param *p, double v);

/* create(values from defaults overridden by `set`); fails the test if a
 * value is not one the host would pass, or create fails or reports. */
lamsa_instance *harness_make(const lamsa_component *c, const named_value *set);
/* create must refuse `set` with an error naming `parameter`. */
void harness_expect_rejected(const lamsa_component *c, const named_value *set,
                             const char *parameter);
/* The descriptor-level checks every plugin passes: ABI fields, kind,
 * exactly its kind's table, and a well-formed parameter table. */
void harness_check_descriptor(const harness_plugin *p);

#define expect_close(actual, expected, rtol)                                  \
    do {                                                                      \
        double a_ = (actual), e_ = (expected);                                \
        if (!(fabs(a_ - e_) <= (rtol) * fabs(e_) || a_ == e_))                \
            fail_msg("%s = %.17g, expected %.17g (rtol %g)", #actual, a_, e_, \
                     (double)(rtol));                                         \
    } while (0)

/* |actual - expected| ≤ tol (an absolute tolerance). */
#define expect_near(actual, expected, tol)                                    \
    do {                                                                      \
        double a_ = (actual), e_ = (expected);                                \
        if (!(fabs(a_ - e_) <= (tol)))                                        \
            fail_msg("%s = %.17g, expected %.17g (tol %g)", #actual, a_, e_,  \
                     (double)(tol));                                          \
    } while (0)

#define expect_nan(actual)                                                    \
    do {                                                                      \
        double a_ = (actual);                                                 \
        if (!isnan(a_))                                                       \
            fail_msg("%s = %.17g, expected NaN", #actual, a_);                \
    } while (0)

#endif /* LAMSA_TEST_PLUGIN_HARNESS_H */
