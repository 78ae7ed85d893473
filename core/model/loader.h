/* loader.h — internal: the state of one lsa_model_load, and the pieces of
 * the loader that share it (one file each):
 *   toplevel.c       the document's top-level mapping and its sections
 *   role_section.c   a component section: its parameters, defaults
 *   plugin_choice.c  the section's "plugin:" resolved in the registry
 *   solver_section.c the solver settings
 *   set_option.c     --set "section.parameter=value" overrides */
#ifndef LSA_MODEL_LOADER_H
#define LSA_MODEL_LOADER_H

#include <yaml.h>

#include "model.h"
#include "text.h"
#include "value.h"
#include "ydoc.h"

typedef struct lsa_loader {
    lsa_diag *diag;
    const lsa_registry *registry;
    lsa_ydoc *ydoc; /* the parsed file */
    lsa_model *model;
} lsa_loader;

/* toplevel.c: reads every top-level key of the document, reporting unknown
 * and missing ones. */
void lsa_toplevel_read(lsa_loader *ld);

/* role_section.c */
void lsa_role_section_read(lsa_loader *ld, int role, yaml_node_t *key,
                           yaml_node_t *value);
/* "latch (rounded_latch)", or just "latch" before the plugin is known. */
void lsa_role_where(lsa_text *t, const lsa_loader *ld, lsa_role role);
/* Index of parameter `name` of the role's plugin, or -1 after reporting it
 * unknown at `pos` (with a suggestion). */
int lsa_role_param_find(lsa_loader *ld, lsa_role role, const char *name,
                        lsa_pos pos);
/* Reads and stores the value of parameter `index` (its position is
 * recorded even when the value is rejected). */
void lsa_role_param_assign(lsa_loader *ld, lsa_role role, int index,
                           const lsa_value_src *src);
/* Fills absent parameters with defaults (NaN if DERIVED) and reports
 * absent REQUIRED ones. */
void lsa_role_finish(lsa_loader *ld, lsa_role role);

/* plugin_choice.c: the component the value of "plugin:" names, checked to
 * fit the role; NULL after reporting why not. */
const lamsa_component *lsa_plugin_choose(lsa_loader *ld, lsa_role role,
                                         yaml_node_t *node,
                                         const char **path);
/* Reports a section without "plugin:" at `pos`. */
void lsa_plugin_missing(lsa_loader *ld, lsa_role role, lsa_pos pos);

/* solver_section.c */
void lsa_solver_section_read(lsa_loader *ld, int unused, yaml_node_t *key,
                             yaml_node_t *value);
/* Reads setting `name` from src; reports an unknown name at name_pos. */
void lsa_solver_assign(lsa_loader *ld, const char *name, lsa_pos name_pos,
                       const lsa_value_src *src);

/* set_option.c */
void lsa_sets_apply(lsa_loader *ld, const char *const *sets, size_t nsets);

#endif
