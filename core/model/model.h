/* model.h — a LaMSA model as read from a YAML model file.
 *
 * One component per role, each naming its plugin and its parameter values
 * (every parameter resolved: given in the file or by --set, else the
 * plugin's default, NaN for an absent DERIVED parameter), plus the solver
 * settings.  Format: docs/model-format.md. */
#ifndef LSA_MODEL_H
#define LSA_MODEL_H

#include <stddef.h>

#include "diag.h"
#include "host/registry.h"

typedef struct lsa_solver_settings {
    double rtol;     /* relative tolerance (spec §7 default 1e-8)       */
    double atol;     /* absolute tolerance (spec §7 default 1e-12)      */
    long max_steps;  /* integrator steps per phase                      */
    int samples;     /* time-series rows per phase                      */
} lsa_solver_settings;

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
    char *name;   /* "name:" or the file's base name                    */
    char *file;   /* path as given                                      */
    lsa_model_component component[LSA_ROLE_COUNT];
    lsa_solver_settings solver;
    /* Owned by the model: the "--set '...'" labels value_pos may point at. */
    char **set_labels;
    size_t set_label_count;
} lsa_model;

void lsa_solver_settings_default(lsa_solver_settings *s);

/* Parses `path`, resolves plugins in `registry`, applies `sets` (strings
 * "role.param=value", from --set) and checks every value against its
 * plugin's parameter table.  Returns 0 on success; on failure returns -1
 * with every problem found in `diag` (file:line:column: error: ...), and
 * *model is left empty (safe to free). */
int lsa_model_load(const char *path, const lsa_registry *registry,
                   const char *const *sets, size_t nsets, lsa_model *model,
                   lsa_diag *diag);
void lsa_model_free(lsa_model *model);

/* As lsa_model_load, with the YAML given as `text` (len bytes); `file`
 * names it in messages (and is the model's file and default name). */
int lsa_model_load_text(const char *file, const char *text, size_t len,
                        const lsa_registry *registry, const char *const *sets,
                        size_t nsets, lsa_model *model, lsa_diag *diag);

/* Index of parameter `name` in c's table, or -1. */
int lsa_param_index(const lamsa_component *c, const char *name);

#endif
