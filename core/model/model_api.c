/* model_api.c — liblamsa-model's C API (<lamsa/model.h>): a simulation of
 * a model file, made through the engine's C API (api/api.h). */
#include "lamsa/model.h"

#include <stdlib.h>

#include "api/api.h"
#include "model/model.h"

#define API_EXPORT __attribute__((visibility("default")))

/* A simulation of a loaded model (`loaded`: lsa_model_load's return). */
static lamsa_simulation *simulation_of(lamsa_context *ctx, int loaded, lsa_model *model,
                                       lsa_diag *diag)
{
    lamsa_simulation *sim = NULL;
    if (loaded == 0) {
        lsa_system_spec spec;
        lsa_model_system_spec(model, NULL, &spec);
        lsa_api_hand_on(ctx, diag);
        sim = lsa_api_simulation_new(ctx, &spec, &model->solver, LSA_API_MODEL_FILE);
        lsa_model_free(model);
    }
    lsa_api_hand_on(ctx, diag);
    return sim;
}

API_EXPORT lamsa_simulation *lamsa_simulation_load(lamsa_context *ctx, const char *model_path,
                                                   const char *const *sets, size_t nsets)
{
    lsa_diag diag;
    lsa_diag_init(&diag);
    lsa_model model;
    int loaded = lsa_model_load(model_path, lsa_api_registry(ctx), sets, nsets, &model, &diag);
    return simulation_of(ctx, loaded, &model, &diag);
}

API_EXPORT lamsa_simulation *lamsa_simulation_load_text(lamsa_context *ctx, const char *name,
                                                        const char *text, size_t len,
                                                        const char *const *sets, size_t nsets)
{
    lsa_diag diag;
    lsa_diag_init(&diag);
    lsa_model model;
    int loaded =
        lsa_model_load_text(name, text, len, lsa_api_registry(ctx), sets, nsets, &model, &diag);
    return simulation_of(ctx, loaded, &model, &diag);
}
