/*
 * plugin_harness.h — what a unit test of component plugins needs to treat
 * them as the host would: load modules by name (dlopen from
 * $LAMSA_PLUGIN_PATH, RTLD_NOW | RTLD_LOCAL, the one entry symbol), a fake
 * host table recording errors, parameter values by name checked as the
 * host checks them, create/reject helpers, latch probes and tolerant
 * comparisons.
 *
 * A test program lists its plugins in a harness_plugin array indexed by an
 * enum of its own, hands it to harness_use, and runs its cmocka group with
 * harness_setup / harness_teardown; the helpers below then take that index
 * (`plugin`).  cmocka-based: failures call fail_msg.
 */
#ifndef LAMSA_TEST_PLUGIN_HARNESS_H
#define LAMSA_TEST_PLUGIN_HARNESS_H

#include <lamsa/plugin.h>

#include "descriptor_rules.h"

#include <math.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>

#define HARNESS_MAX_PARAMS 32

/* A loaded plugin module and its one descriptor. */
typedef struct harness_plugin {
    const char *name; /* module and component name */
    void *handle;
    const lamsa_component *component;
} harness_plugin;

/* dlopen the module at `path` as the host does (RTLD_NOW | RTLD_LOCAL) and
 * find its entry point; NULL with the reason in why[0 .. size-1]. */
void *harness_open(const char *path, lamsa_plugin_entry_fn *entry, char *why, size_t size);

/* dlopen each of plugins[0 .. n-1] by name; 0, or -1 with a message on
 * stderr (each module must hold exactly one descriptor). */
int harness_load(harness_plugin *plugins, size_t n);
void harness_unload(harness_plugin *plugins, size_t n);

/* The test program's plugins, loaded by the cmocka group setup
 * harness_setup and unloaded by harness_teardown. */
void harness_use(harness_plugin *plugins, size_t n);
int harness_setup(void **state);
int harness_teardown(void **state);

/* The descriptor of plugin `plugin` of the set given to harness_use. */
const lamsa_component *component(int plugin);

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
#define END_VALUES                                                                                 \
    {                                                                                              \
        NULL, 0.0                                                                                  \
    }

/* create(values from defaults overridden by `set`); fails the test if a
 * value is not one the host would pass, or create fails or reports. */
lamsa_instance *make(int plugin, const named_value *set);
/* create must refuse `set` with an error naming `parameter`. */
void expect_rejected(int plugin, const named_value *set, const char *parameter);
void destroy(int plugin, lamsa_instance *self);

/* ---- latches ---- */

/* geometry(l, x), which must return a status that is zero exactly when
 * expected_status is (fails the test otherwise). */
lamsa_latch_geometry latch_at(int plugin, const lamsa_instance *l, double x, int expected_status);
/* geometry at x on the surface equals `expected` within rtol, field by
 * field. */
void expect_geometry(int plugin, const lamsa_instance *l, double x, lamsa_latch_geometry expected,
                     double rtol);
/* On the surface at x, and flat there (y_L = y_L' = y_L'' = 0). */
void expect_flat(int plugin, const lamsa_instance *l, double x);
/* Off the surface at x: non-zero status, every field NaN. */
void expect_off_surface(int plugin, const lamsa_instance *l, double x);
/* y_L(x) - y_L(0). */
double rise_at(int plugin, const lamsa_instance *l, double x);
/* properties(l) into a zeroed, full-size struct. */
lamsa_latch_properties latch_properties(int plugin, const lamsa_instance *l);
/* *p carries exactly these common latch values (model.md §6.3). */
void expect_latch_values(const lamsa_latch_properties *p, double mass, double mu, double v0,
                         double min_latching_dist, double max_latching_dist);

/* ---- comparisons ---- */

#define expect_close(actual, expected, rtol)                                                       \
    do {                                                                                           \
        double a_ = (actual), e_ = (expected);                                                     \
        if (!(fabs(a_ - e_) <= (rtol)*fabs(e_) || a_ == e_))                                       \
            fail_msg("%s = %.17g, expected %.17g (rtol %g)", #actual, a_, e_, (double)(rtol));     \
    } while (0)

/* |actual - expected| ≤ tol (an absolute tolerance). */
#define expect_near(actual, expected, tol)                                                         \
    do {                                                                                           \
        double a_ = (actual), e_ = (expected);                                                     \
        if (!(fabs(a_ - e_) <= (tol)))                                                             \
            fail_msg("%s = %.17g, expected %.17g (tol %g)", #actual, a_, e_, (double)(tol));       \
    } while (0)

#define expect_nan(actual)                                                                         \
    do {                                                                                           \
        double a_ = (actual);                                                                      \
        if (!isnan(a_)) fail_msg("%s = %.17g, expected NaN", #actual, a_);                         \
    } while (0)

#endif /* LAMSA_TEST_PLUGIN_HARNESS_H */
