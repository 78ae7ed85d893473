/* loader.h — internal: the state of one lsa_model_load, and the pieces of
 * the loader that share it (one file each):
 *   toplevel.c       the document's top-level mapping and its sections
 *   role_section.c   a component section: its parameters, defaults
 *   plugin_choice.c  the section's "plugin:" resolved in the registry
 *   solver_section.c the solver settings
 *   set_option.c     --set "section.parameter=value" overrides
 *   sweep_section.c  the sweep section: its axes and their values
 *   sweep_resolve.c  the axes' parameters, their values checked
 *   expression.c     expression parameters ("= EXPR"): recorded, parsed,
 *                    their names resolved, evaluated at point 0
 *   expr_order.c     the expressions' dependency order, cycles
 *   ref.c            "role.param" names (sweep axes, expressions) */
#ifndef LSA_MODEL_LOADER_H
#define LSA_MODEL_LOADER_H

#include <yaml.h>

#include "model.h"
#include "base/suggest.h"
#include "base/text.h"
#include "value.h"
#include "ydoc.h"

/* Most values one sweep axis may have. */
#define LSA_SWEEP_AXIS_MAX 1000000

/* Most distinct names one expression may use. */
#define LSA_EXPR_MAX_NAMES 64

typedef struct lsa_loader {
    lsa_diag *diag;
    const lsa_registry *registry;
    lsa_ydoc *ydoc; /* the parsed file (alive until the load is finished) */
    lsa_model *model;
    size_t errors_before; /* diag->errors when the load started        */
    /* The sweep's axes: room in model->sweep.axes, and for each axis the
     * YAML sequence of its values (a list, or linspace's [a, b, n]). */
    size_t axis_capacity;
    yaml_node_t **axis_lists;
    int too_many_points;        /* reported */
    size_t expression_capacity; /* room in model->sweep.expressions */
} lsa_loader;

/* toplevel.c: reads every top-level key of the document, reporting unknown
 * and missing ones. */
void lsa_toplevel_read(lsa_loader *ld);

/* role_section.c */
void lsa_role_section_read(lsa_loader *ld, int role, yaml_node_t *key, yaml_node_t *value);
/* "latch (rounded_latch)", or just "latch" before the plugin is known. */
void lsa_role_where(lsa_text *t, const lsa_loader *ld, lsa_role role);
/* Index of parameter `name` of the role's plugin, or -1 after reporting it
 * unknown at `pos` (with a suggestion). */
int lsa_role_param_find(lsa_loader *ld, lsa_role role, const char *name, lsa_pos pos);
/* Reads and stores the value of parameter `index` (its position is
 * recorded even when the value is rejected). */
void lsa_role_param_assign(lsa_loader *ld, lsa_role role, int index, const lsa_value_src *src);
/* Fills absent parameters with defaults (NaN if DERIVED) and reports
 * absent REQUIRED ones. */
void lsa_role_finish(lsa_loader *ld, lsa_role role);

/* plugin_choice.c: the component the value of "plugin:" names, checked to
 * fit the role; NULL after reporting why not. */
const lamsa_component *lsa_plugin_choose(lsa_loader *ld, lsa_role role, yaml_node_t *node,
                                         const char **path);
/* Reports a section without "plugin:" at `pos`. */
void lsa_plugin_missing(lsa_loader *ld, lsa_role role, lsa_pos pos);

/* solver_section.c */
void lsa_solver_section_read(lsa_loader *ld, int unused, yaml_node_t *key, yaml_node_t *value);
/* Reads setting `name` from src; reports an unknown name at name_pos. */
void lsa_solver_assign(lsa_loader *ld, const char *name, lsa_pos name_pos,
                       const lsa_value_src *src);

/* set_option.c */
void lsa_sets_apply(lsa_loader *ld, const char *const *sets, size_t nsets);

/* Has the load reported no error so far? */
int lsa_loader_clean(const lsa_loader *ld);

/* sweep_section.c */
void lsa_sweep_section_read(lsa_loader *ld, int unused, yaml_node_t *key, yaml_node_t *value);

/* sweep_resolve.c: the parameter of each "role.param" axis (its value then
 * counts as given); before lsa_role_finish. */
void lsa_sweep_resolve(lsa_loader *ld);
/* Reads and checks every axis's values against its parameter; the model's
 * values take point 0's.  After lsa_role_finish. */
void lsa_sweep_values_read(lsa_loader *ld);
/* Fills a linspace / logspace axis's count values from its ends. */
void lsa_sweep_spaced_fill(lsa_sweep_axis *axis, double first, double last);
/* Reports that item i (0 first, 1 last, 2 count) of the axis's [first,
 * last, count] must be `expected`; returns -1. */
int lsa_sweep_spaced_error(lsa_loader *ld, const char *axis, int logarithmic, yaml_node_t *item,
                           int i, const char *expected);
/* The free-variable axis named `name`, or -1. */
int lsa_sweep_free_variable(const lsa_sweep *s, const char *name);

/* expression.c */
/* Is the value an expression ("= EXPR")? */
int lsa_expression_given(const lsa_value_src *src);
/* Records (or, from a later --set, replaces) the expression of a
 * parameter; its value is NaN until evaluated. */
void lsa_expression_record(lsa_loader *ld, lsa_role role, int param, const lsa_value_src *src);
/* Drops the parameter's expression, if any (a later plain value). */
void lsa_expression_forget(lsa_loader *ld, lsa_role role, int param);
/* Parses every expression and resolves its names. */
void lsa_expressions_prepare(lsa_loader *ld);
/* If the load is clean so far, evaluates the expressions at point 0 into
 * the model's values and checks them. */
void lsa_expressions_evaluate(lsa_loader *ld);
/* "radius in latch (rounded_latch)": how messages name the parameter. */
void lsa_expression_where(lsa_text *t, const lsa_loader *ld, const lsa_expression *e);

/* expr_order.c: reports axes over computed parameters and cycles among
 * expressions, and sorts the expressions so that each one's inputs come
 * before it. */
void lsa_expressions_order(lsa_loader *ld);

/* ref.c */
typedef enum lsa_ref_status {
    LSA_REF_FOUND,
    LSA_REF_SKIP,   /* its section has an error of its own: say nothing */
    LSA_REF_UNKNOWN /* hint holds what to write ("; did you mean ...?")  */
} lsa_ref_status;
/* The parameter "role.param" names; `extra` (may be NULL) are further
 * candidates for a suggestion (the free variables).  `hint` is not a
 * message: the caller's error ("unknown parameter 'x' in sweep") ends
 * with it. */
lsa_ref_status lsa_ref_find(const lsa_loader *ld, const char *name, const lsa_names *extra,
                            int *role, int *param, lsa_text *hint);
/* "latch.radius" */
void lsa_text_ref(lsa_text *t, const lsa_model *m, int role, int param);

#endif
