/* model.h — a LaMSA model as read from a YAML model file.
 *
 * One component per role, each naming its plugin and its parameter values
 * (every parameter resolved: given in the file or by --set, else the
 * plugin's default, NaN for an absent DERIVED parameter), plus the solver
 * settings.  Format: docs/model-format.md. */
#ifndef LSA_MODEL_H
#define LSA_MODEL_H

#include <stddef.h>

#include "base/diag.h"
#include "host/registry.h"
#include "model/sweep.h"
#include "solver/settings.h"
#include "system/system.h"

typedef struct lsa_model_component {
    const lamsa_component *desc; /* borrowed from the registry          */
    const char *plugin_path;     /* borrowed from the registry          */
    double *values;              /* desc->param_count resolved values   */
    lsa_pos *value_pos;          /* where each value was set (file NULL:
                                    the default; line 0 with a file
                                    "--set '...'": by that --set)       */
    lsa_pos pos;                 /* where the component section starts  */
} lsa_model_component;

typedef struct lsa_model {
    char *name; /* "name:" or the file's base name                    */
    char *file; /* path as given                                      */
    lsa_model_component component[LSA_ROLE_COUNT];
    lsa_solver_settings solver;
    /* Owned by the model: the "--set '...'" labels value_pos may point at. */
    char **set_labels;
    size_t set_label_count;
    /* The sweep section and expression parameters (naxes 0 and
     * nexpressions 0 when the file has none); component[].values hold the
     * values at the sweep's point 0 with every expression evaluated. */
    lsa_sweep sweep;
} lsa_model;

/* Per-role parameter values of one point of a model: the buffers are owned
 * by the caller, values[r] sized component[r].desc->param_count.  Made by
 * lsa_point_values_alloc, they carry their own evaluators of the model's
 * expressions (core/model/evaluator.h), so that threads with a set each
 * evaluate without sharing anything. */
typedef struct lsa_evaluators lsa_evaluators;
typedef struct lsa_point_values {
    double *values[LSA_ROLE_COUNT];
    lsa_evaluators *evaluators; /* NULL: made and dropped at each call */
} lsa_point_values;

/* The system spec (system.h) of the model's components with `values` (a
 * sweep point's, a perturbed set) or, for NULL, the model's own. */
void lsa_model_system_spec(const lsa_model *m, const lsa_point_values *values,
                           lsa_system_spec *spec);
/* lsa_system_create of that spec. */
int lsa_model_system_create(lsa_system *sys, const lsa_model *m, const lsa_point_values *values,
                            lsa_diag *diag);

/* Fills `out` (allocated by the caller) with the parameter values of sweep
 * point `index`: the model's values, the point's axis values, then every
 * expression evaluated in order; each value is checked against its
 * parameter's range like a value in the file.  Returns 0, or -1 with an
 * error in `diag`, positioned at the model's file (e.g. "m.yaml: error:
 * latch.radius = -0.001 is out of range; expected a value > 0 m") — the
 * point is then not simulated (a sweep records it with status
 * "bad_parameter" and goes on).  Thread-safe for distinct `out` (each from
 * lsa_point_values_alloc) and distinct `diag`: no lock is taken. */
int lsa_model_point(const lsa_model *model, size_t index, lsa_point_values *out, lsa_diag *diag);

/* Re-evaluates every expression parameter in `values` (in order) from the
 * other values in it — after a caller changed one, e.g. a sensitivity's
 * perturbation — and checks the results as lsa_model_point does.  The
 * free sweep variables take their point-0 values.  Returns 0 or -1 (diag). */
int lsa_model_apply_expressions(const lsa_model *model, lsa_point_values *values, lsa_diag *diag);

/* Copies the model's values into freshly allocated buffers (free with
 * lsa_point_values_free); returns 0 or -1 (out of memory). */
int lsa_point_values_alloc(const lsa_model *model, lsa_point_values *out);
void lsa_point_values_free(lsa_point_values *v);

/* Parses `path`, resolves plugins in `registry`, applies `sets` (strings
 * "role.param=value", from --set) and checks every value against its
 * plugin's parameter table.  Returns 0 on success; on failure returns -1
 * with every problem found in `diag` (file:line:column: error: ...), and
 * *model is left empty (safe to free). */
int lsa_model_load(const char *path, const lsa_registry *registry, const char *const *sets,
                   size_t nsets, lsa_model *model, lsa_diag *diag);
void lsa_model_free(lsa_model *model);

/* As lsa_model_load, with the YAML given as `text` (len bytes); `file`
 * names it in messages (and is the model's file and default name). */
int lsa_model_load_text(const char *file, const char *text, size_t len,
                        const lsa_registry *registry, const char *const *sets, size_t nsets,
                        lsa_model *model, lsa_diag *diag);

/* A sweep column's unit (docs/sweeps.md): the parameter's, "-" for a free
 * variable (role -1) or a parameter without one. */
const char *lsa_sweep_unit(const lsa_model *model, int role, int param);
/* A coupled parameter's name, "ROLE.PARAM", into buf (size n). */
void lsa_sweep_coupled_name(const lsa_model *model, const lsa_expression *e, char *buf, size_t n);

#endif
