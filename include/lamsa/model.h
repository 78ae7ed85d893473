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
lamsa_simulation *lamsa_simulation_load_text(lamsa_context *ctx, const char *name, const char *text,
                                             size_t len, const char *const *sets, size_t nsets);

/* ---- sweeps (docs/sweeps.md): a model file's grid, point by point ---- */

typedef struct lamsa_sweep lamsa_sweep;

/* Loads a model file (or its YAML text) for its sweep: section's grid (one
 * point if it has none).  NULL on bad input (messages of ctx).  The
 * context must outlive the sweep. */
lamsa_sweep *lamsa_sweep_load(lamsa_context *ctx, const char *model_path, const char *const *sets,
                              size_t nsets);
lamsa_sweep *lamsa_sweep_load_text(lamsa_context *ctx, const char *name, const char *text,
                                   size_t len, const char *const *sets, size_t nsets);
void lamsa_sweep_free(lamsa_sweep *sweep);

/* The grid: its points (the product of the axes' counts), numbered with
 * the last axis varying fastest, as the sweep CSV's rows are. */
size_t lamsa_sweep_points(const lamsa_sweep *sweep);
/* Axis `axis`: its name ("load.mass", or a free variable "s"), and if
 * non-NULL *count and *values (valid while the sweep lives).  NULL past
 * the end. */
size_t lamsa_sweep_axis_count(const lamsa_sweep *sweep);
const char *lamsa_sweep_axis(const lamsa_sweep *sweep, size_t axis, size_t *count,
                             const double **values);
/* The unit of axis `axis`'s values as the sweep CSV's header writes it
 * ("kg"; "-" for a free variable or a parameter without one); NULL past
 * the end. */
const char *lamsa_sweep_axis_unit(const lamsa_sweep *sweep, size_t axis);
/* The coupled (expression) parameters, the sweep CSV's columns after the
 * axes, in its order: "ROLE.PARAM" ("latch.radius"), and if non-NULL
 * *unit as for an axis.  A point's value is lamsa_simulation_get of its
 * simulation.  NULL past the end. */
size_t lamsa_sweep_coupled_count(const lamsa_sweep *sweep);
const char *lamsa_sweep_coupled(const lamsa_sweep *sweep, size_t index, const char **unit);
/* Point `point`'s value on every axis into coord[0 .. axis_count-1];
 * 0, or -1 past the end. */
int lamsa_sweep_coordinates(const lamsa_sweep *sweep, size_t point, double *coord);

/* A simulation of point `point`: the model's values with the point's axis
 * values and coupled parameters applied.  NULL when a value of the point is
 * outside its parameter's range (the sweep CSV's "bad_parameter"; a message
 * of the context says which) or past the end.  Separate points may be made
 * and run on separate threads at once. */
lamsa_simulation *lamsa_sweep_simulation(lamsa_sweep *sweep, size_t point);

#ifdef __cplusplus
}
#endif

#endif /* LAMSA_MODEL_H */
