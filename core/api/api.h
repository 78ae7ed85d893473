/* api.h — the C API's own parts (<lamsa/lamsa.h>'s contexts and
 * simulations) as the application libraries built on the engine reach
 * them: liblamsa-model makes simulations of model files with these.
 * Exported from liblamsa in its LAMSA_PRIVATE version node, for lamsa's
 * own libraries of the same version only. */
#ifndef LSA_API_H
#define LSA_API_H

#include "lamsa/lamsa.h"
#include "base/diag.h"
#include "host/registry.h"
#include "solver/settings.h"
#include "system/system.h"

/* The context's plugin registry. */
const lsa_registry *lsa_api_registry(const lamsa_context *ctx);

/* Moves the messages of `from` to the end of the context's, under its
 * lock (a context's simulations may run on several threads), leaving
 * `from` empty. */
void lsa_api_hand_on(lamsa_context *ctx, lsa_diag *from);

/* Where a simulation's values come from: made of components by the C API
 * (lamsa_simulation_set may change them) or loaded from a model file
 * (its values follow from the file: coupled parameters would not follow a
 * change, so only solver settings may be set). */
typedef enum lsa_api_origin { LSA_API_COMPONENTS, LSA_API_MODEL_FILE } lsa_api_origin;

/* A simulation of the components and values of `spec` (copied) with
 * `settings`; a model file's instances are created now, components' at
 * the first run.  NULL after reporting why into the context's messages. */
lamsa_simulation *lsa_api_simulation_new(lamsa_context *ctx, const lsa_system_spec *spec,
                                         const lsa_solver_settings *settings,
                                         lsa_api_origin origin);

#endif
