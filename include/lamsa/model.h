/*
 * lamsa/model.h — the public C API of liblamsa-model: simulations of model
 * files (docs/model-format.md), built on liblamsa (<lamsa/lamsa.h>), whose
 * contexts, runs and metrics they use.  `pkg-config --cflags --libs
 * lamsa-model`.
 */
#ifndef LAMSA_MODEL_H
#define LAMSA_MODEL_H

#include <stddef.h>

#include "lamsa/lamsa.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Loads a model file with overrides as `lamsa run --set` takes them
 * ("latch.mu=0.1"), instantiates its components at the file's values (a
 * sweep's point 0) and solver settings.  NULL on bad input; the reasons are
 * messages of ctx ("FILE:LINE:COL: error: ..."). */
lamsa_simulation *lamsa_simulation_load(lamsa_context *ctx, const char *model_path,
                                        const char *const *sets, size_t nsets);

/* The same with the model's YAML given as `text` (len bytes); `name`
 * stands for the file in messages. */
lamsa_simulation *lamsa_simulation_load_text(lamsa_context *ctx, const char *name,
                                             const char *text, size_t len,
                                             const char *const *sets, size_t nsets);

#ifdef __cplusplus
}
#endif

#endif /* LAMSA_MODEL_H */
