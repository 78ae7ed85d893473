/* support.h — shared helpers of the model-loader tests. */
#ifndef LSA_TEST_MODEL_SUPPORT_H
#define LSA_TEST_MODEL_SUPPORT_H

#include <stddef.h>

#include "diag.h"
#include "host/registry.h"
#include "model/model.h"

/* The registry of the build's plugins (LAMSA_PLUGIN_PATH); aborts the test
 * program if it cannot be opened cleanly. */
lsa_registry *test_registry_open(void);

/* Prints every message of d to stderr (for a failing assertion). */
void test_diag_print(const lsa_diag *d);

/* Does every message in d start with "<file>:<line>:<column>: error: "? */
int test_diag_all_positioned(const lsa_diag *d, const char *file);

/* Is every field of the model zero / NULL (as after a failed load)? */
int test_model_is_empty(const lsa_model *m);

/* Loads `text` (named `file`) with `sets`; returns lsa_model_load_text's
 * result. */
int test_load_text(const lsa_registry *r, const char *file, const char *text,
                   const char *const *sets, size_t nsets, lsa_model *m,
                   lsa_diag *d);

#endif
