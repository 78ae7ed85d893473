/* fuzz_model_loader.c — libFuzzer target for the YAML model loader
 * (core/model; docs/fuzzing.md).
 *
 * Each input is the text of a model file, handed to lsa_model_load_text —
 * the function lsa_model_load calls with a file's bytes once it has read
 * them (core/model/model.c) — against the registry of the build tree's
 * plugins, opened once.  Every input must end in a loaded model (no
 * errors) or in at least one error, and everything is freed (leaks are
 * findings under ASan).  A loaded model is used further as the commands
 * use it, short of simulating: a few sweep points evaluated
 * (lsa_model_point), the expressions re-applied, and the five plugin
 * instances created and destroyed (lsa_model_system_create). */
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>

#include "lamsa_config.h"
#include "base/diag.h"
#include "host/registry.h"
#include "model/model.h"
#include "model/ylimits.h"
#include "system/system.h"

int LLVMFuzzerInitialize(int *argc, char ***argv);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
const char *__asan_default_options(void);
const char *__ubsan_default_options(void);

/* Sanitizer defaults (the environment's ASAN_OPTIONS / UBSAN_OPTIONS add
 * to them): leaks and undefined behaviour are findings, never just a
 * line of output. */
const char *__asan_default_options(void) { return "detect_leaks=1"; }

const char *__ubsan_default_options(void) { return "halt_on_error=1:print_stacktrace=1"; }

/* The name inputs are loaded under (it appears in messages). */
#define INPUT_NAME "fuzz-input.yaml"

/* Most sweep points evaluated per input. */
#define MAX_POINTS 4

static lsa_registry *registry; /* alive for the whole run */

static void print_messages(const lsa_diag *diag)
{
    for (size_t i = 0; i < diag->count; i++) fprintf(stderr, "%s\n", diag->messages[i]);
}

/* Opens the build tree's plugins; a run without them would not reach
 * most of the loader, so any problem there stops it. */
int LLVMFuzzerInitialize(int *argc, char ***argv)
{
    (void)argc;
    (void)argv;
    const char *dir = LAMSA_PLUGIN_BUILD_DIR;
    lsa_diag diag;
    lsa_diag_init(&diag);
    registry = lsa_registry_open(&dir, 1, &diag);
    print_messages(&diag);
    if (!registry || diag.errors > 0 || lsa_registry_count(registry) == 0) {
        fprintf(stderr, "fuzz_model_loader: cannot use the plugins in %s\n", dir);
        abort();
    }
    lsa_diag_free(&diag);
    return 0;
}

/* Sweep point i of the model, and the expressions applied to it again. */
static void use_point(const lsa_model *model, size_t i)
{
    lsa_point_values values;
    if (lsa_point_values_alloc(model, &values) != 0) return;
    lsa_diag diag;
    lsa_diag_init(&diag);
    if (lsa_model_point(model, i, &values, &diag) == 0)
        (void)lsa_model_apply_expressions(model, &values, &diag);
    lsa_diag_free(&diag);
    lsa_point_values_free(&values);
}

/* The first, last and a middle point of the grid (the model's point 0 is
 * what lamsa run simulates). */
static void use_points(const lsa_model *model)
{
    size_t n = model->sweep.points;
    size_t pick[MAX_POINTS] = {0, n - 1, n / 2, n / 3};
    for (size_t k = 0; k < MAX_POINTS && k < n; k++) use_point(model, pick[k]);
}

/* The plugin instances of the model's values; failing is fine (a
 * component may refuse a combination of values), crashing is not. */
static void use_system(const lsa_model *model)
{
    lsa_diag diag;
    lsa_diag_init(&diag);
    lsa_system sys;
    if (lsa_model_system_create(&sys, model, NULL, &diag) == 0) lsa_system_destroy(&sys);
    lsa_diag_free(&diag);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    /* lsa_model_load refuses a larger file before parsing (source.c). */
    if (size > LSA_MODEL_MAX_BYTES) return -1;
    lsa_diag diag;
    lsa_diag_init(&diag);
    lsa_model model;
    int status =
        lsa_model_load_text(INPUT_NAME, (const char *)data, size, registry, NULL, 0, &model, &diag);
    if ((status == 0) != (diag.errors == 0)) {
        print_messages(&diag);
        fprintf(stderr, "fuzz_model_loader: load returned %d with %zu errors\n", status,
                diag.errors);
        abort();
    }
    if (status == 0) {
        use_points(&model);
        use_system(&model);
        lsa_model_free(&model);
    }
    lsa_diag_free(&diag);
    return 0;
}
