/* host_test.h — helpers shared by the host loader tests: finding a
 * diagnostic by its parts, and scratch directories in the build tree. */
#ifndef LSA_HOST_TEST_H
#define LSA_HOST_TEST_H

#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>

#include <cmocka.h>

#include "base/diag.h"
#include "host/registry.h"

/* Prints every collected message (for a failing test's log). */
void print_diag(const lsa_diag *d);

/* The message that starts with "<file>: <severity>: " (severity "error"
 * or "warning") and contains every non-NULL string of parts[], or NULL. */
const char *find_message(const lsa_diag *d, const char *file, const char *severity,
                         const char *const *parts, size_t nparts);

/* Fail the test (printing all messages) unless find_message finds one.
 * The loader reports a broken plugin as a warning (the others stay
 * usable) and a duplicate component name as an error. */
#define expect_message(d, file, severity, ...)                                                     \
    expect_message_((d), (file), (severity), (const char *const[]){__VA_ARGS__},                   \
                    sizeof((const char *const[]){__VA_ARGS__}) / sizeof(const char *), __FILE__,   \
                    __LINE__)
#define expect_error(d, file, ...) expect_message(d, file, "error", __VA_ARGS__)
#define expect_warning(d, file, ...) expect_message(d, file, "warning", __VA_ARGS__)
void expect_message_(const lsa_diag *d, const char *file, const char *severity,
                     const char *const *parts, size_t nparts, const char *src, int line);

/* Fails the test unless d has exactly `messages` messages of which
 * `errors` are errors (the rest warnings). */
void expect_counts(const lsa_diag *d, size_t messages, size_t errors);
/* No message at all. */
#define expect_clean(d) expect_counts((d), 0, 0)

/* Fails the test if any message mentions `text`. */
void expect_no_message_with(const lsa_diag *d, const char *text);

/* "<dir>/<name>" in a static ring of buffers (a few may be live at once). */
const char *join(const char *dir, const char *name);

/* A fresh scratch directory under `parent` (mkdtemp); fails on error. */
char *scratch_dir(const char *parent, const char *tag);
/* Removes a scratch directory and everything directly in it. */
void remove_scratch_dir(char *dir);

/* A registry over one directory (or ':'-list); fails if it is NULL. */
lsa_registry *open_one(const char *dir, lsa_diag *d);

#endif
