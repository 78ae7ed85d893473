/* sweep_api.c — liblamsa-model's sweeps (<lamsa/model.h>): a model file's
 * grid, point by point, each point a simulation of the engine's C API
 * (api/api.h), so that a binding streams a sweep at its own pace and on as
 * many threads as it likes. */
#include "lamsa/model.h"

#include <stdio.h>
#include <stdlib.h>

#include "api/api.h"
#include "model/model.h"

#define API_EXPORT __attribute__((visibility("default")))

typedef char coupled_name[128]; /* "ROLE.PARAM" */

struct lamsa_sweep {
    lamsa_context *ctx;
    lsa_model model;
    coupled_name *coupled; /* one per expression parameter */
};

/* Names the coupled parameters; 0, or -1 when out of memory. */
static int name_coupled(lamsa_sweep *sw)
{
    size_t n = sw->model.sweep.nexpressions;
    sw->coupled = calloc(n ? n : 1, sizeof *sw->coupled);
    if (!sw->coupled) return -1;
    for (size_t k = 0; k < n; k++)
        lsa_sweep_coupled_name(&sw->model, &sw->model.sweep.expressions[k], sw->coupled[k],
                               sizeof sw->coupled[k]);
    return 0;
}

static lamsa_sweep *sweep_of(lamsa_context *ctx, lamsa_sweep *sw, int loaded, lsa_diag *diag)
{
    if (loaded == 0 && name_coupled(sw) != 0) {
        lsa_diag_error(diag, (lsa_pos){sw->model.file, 0, 0}, "out of memory");
        lsa_model_free(&sw->model);
        loaded = -1;
    }
    lsa_api_hand_on(ctx, diag);
    if (loaded != 0) {
        free(sw);
        return NULL;
    }
    sw->ctx = ctx;
    return sw;
}

API_EXPORT lamsa_sweep *lamsa_sweep_load(lamsa_context *ctx, const char *model_path,
                                         const char *const *sets, size_t nsets)
{
    lamsa_sweep *sw = calloc(1, sizeof *sw);
    if (!sw) return NULL;
    lsa_diag diag;
    lsa_diag_init(&diag);
    int loaded = lsa_model_load(model_path, lsa_api_registry(ctx), sets, nsets, &sw->model, &diag);
    return sweep_of(ctx, sw, loaded, &diag);
}

API_EXPORT lamsa_sweep *lamsa_sweep_load_text(lamsa_context *ctx, const char *name,
                                              const char *text, size_t len, const char *const *sets,
                                              size_t nsets)
{
    lamsa_sweep *sw = calloc(1, sizeof *sw);
    if (!sw) return NULL;
    lsa_diag diag;
    lsa_diag_init(&diag);
    int loaded =
        lsa_model_load_text(name, text, len, lsa_api_registry(ctx), sets, nsets, &sw->model, &diag);
    return sweep_of(ctx, sw, loaded, &diag);
}

API_EXPORT void lamsa_sweep_free(lamsa_sweep *sw)
{
    if (!sw) return;
    lsa_model_free(&sw->model);
    free(sw->coupled);
    free(sw);
}

API_EXPORT size_t lamsa_sweep_points(const lamsa_sweep *sw) { return sw->model.sweep.points; }

API_EXPORT size_t lamsa_sweep_axis_count(const lamsa_sweep *sw) { return sw->model.sweep.naxes; }

API_EXPORT const char *lamsa_sweep_axis(const lamsa_sweep *sw, size_t axis, size_t *count,
                                        const double **values)
{
    if (axis >= sw->model.sweep.naxes) return NULL;
    const lsa_sweep_axis *a = &sw->model.sweep.axes[axis];
    if (count) *count = a->count;
    if (values) *values = a->values;
    return a->name;
}

API_EXPORT const char *lamsa_sweep_axis_unit(const lamsa_sweep *sw, size_t axis)
{
    if (axis >= sw->model.sweep.naxes) return NULL;
    const lsa_sweep_axis *a = &sw->model.sweep.axes[axis];
    return lsa_sweep_unit(&sw->model, a->role, a->param);
}

API_EXPORT size_t lamsa_sweep_coupled_count(const lamsa_sweep *sw)
{
    return sw->model.sweep.nexpressions;
}

API_EXPORT const char *lamsa_sweep_coupled(const lamsa_sweep *sw, size_t index, const char **unit)
{
    if (index >= sw->model.sweep.nexpressions) return NULL;
    const lsa_expression *e = &sw->model.sweep.expressions[index];
    if (unit) *unit = lsa_sweep_unit(&sw->model, e->role, e->param);
    return sw->coupled[index];
}

API_EXPORT int lamsa_sweep_coordinates(const lamsa_sweep *sw, size_t point, double *coord)
{
    if (point >= sw->model.sweep.points) return -1;
    lsa_sweep_coordinates(&sw->model.sweep, point, coord);
    return 0;
}

API_EXPORT lamsa_simulation *lamsa_sweep_simulation(lamsa_sweep *sw, size_t point)
{
    if (point >= sw->model.sweep.points) return NULL;
    lsa_diag diag;
    lsa_diag_init(&diag);
    lsa_point_values values;
    lamsa_simulation *sim = NULL;
    if (lsa_point_values_alloc(&sw->model, &values) != 0) {
        lsa_diag_error(&diag, (lsa_pos){sw->model.file, 0, 0}, "out of memory");
    } else {
        if (lsa_model_point(&sw->model, point, &values, &diag) == 0) {
            lsa_system_spec spec;
            lsa_model_system_spec(&sw->model, &values, &spec);
            lsa_api_hand_on(sw->ctx, &diag);
            sim = lsa_api_simulation_new(sw->ctx, &spec, &sw->model.solver, LSA_API_MODEL_FILE);
        }
        lsa_point_values_free(&values);
    }
    lsa_api_hand_on(sw->ctx, &diag);
    return sim;
}
