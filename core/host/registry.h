/* registry.h — plugin discovery and loading (the host side of the ABI).
 *
 * Searches directories in order (--plugin-path, then LAMSA_PLUGIN_PATH,
 * then the built-in plugin directory), dlopens every "*.so" with
 * RTLD_NOW | RTLD_LOCAL through the descriptor its trust was checked on,
 * validates each descriptor, and indexes the components by name.  A
 * broken plugin is reported as a warning (naming its file and the
 * problem) and skipped, so the others stay usable; two components with
 * one name are an error naming both files (which one a model means would
 * be ambiguous). */
#ifndef LSA_REGISTRY_H
#define LSA_REGISTRY_H

#include <stddef.h>

#include "base/diag.h"
#include "base/names.h"
#include "base/suggest.h"
#include "base/text.h"
#include "lamsa/plugin.h"

typedef struct lsa_registry lsa_registry;

/* Loads every plugin found in `dirs` (each may itself be a ':'-separated
 * list; NULL entries are skipped).  Never returns NULL except on memory
 * exhaustion; problems go to `diag`. */
lsa_registry *lsa_registry_open(const char *const *dirs, size_t ndirs, lsa_diag *diag);
void lsa_registry_close(lsa_registry *r);

/* How lsa_registry_open_with loads (docs/plugin-abi.md, section 17).  By
 * default a plugin is loaded only if root or the effective user owns the
 * file, its directory and every directory above it, none writable by
 * group or others (host/trust.h); otherwise it, or its whole search
 * directory, is refused with a warning.  So is a relative entry unless it
 * is one of the first `nexplicit` entries of dirs (those named
 * explicitly, i.e. --plugin-path).  allow_insecure lifts both.
 * lsa_registry_open is lsa_registry_open_with(NULL options): all of its
 * dirs explicit, the checks on. */
typedef struct lsa_registry_options {
    int allow_insecure;
    size_t nexplicit;
} lsa_registry_options;
lsa_registry *lsa_registry_open_with(const char *const *dirs, size_t ndirs,
                                     const lsa_registry_options *options, lsa_diag *diag);

/* Every file (or search-path entry) rejected while loading, in order,
 * with its reason: the text of the warning or error reported for it,
 * without the "FILE: warning: " prefix.  A file rejected for several
 * components appears once per component.  NULL past the end. */
size_t lsa_registry_rejected_count(const lsa_registry *r);
const char *lsa_registry_rejected_at(const lsa_registry *r, size_t i, const char **reason);

/* An empty registry, and adding the components of an entry function
 * linked into the program (benchmarks, embedding); `label` stands for the
 * file name in messages.  Returns 0 if at least one component was added. */
lsa_registry *lsa_registry_new(void);
int lsa_registry_add(lsa_registry *r, lamsa_plugin_entry_fn entry, const char *label,
                     lsa_diag *diag);

/* The search path of spec'd precedence: `cli_path` (--plugin-path, may be
 * NULL), then $LAMSA_PLUGIN_PATH, then the built-in directory (the build
 * tree's plugins/ when this program runs from the build tree, else the
 * installed <libdir>/lamsa-1).  Fills dirs[0..2]; returns the count. */
size_t lsa_plugin_search_path(const char *cli_path, const char *dirs[3]);

/* Component by name, or NULL.  *path (if non-NULL) receives its file. */
const lamsa_component *lsa_registry_find(const lsa_registry *r, const char *name,
                                         const char **path);

size_t lsa_registry_count(const lsa_registry *r);
const lamsa_component *lsa_registry_at(const lsa_registry *r, size_t i, const char **path);

/* Parameter i of c, honouring the descriptor's param_size stride (a
 * plugin built against another minor may have a different lamsa_param). */
const lamsa_param *lsa_param_at(const lamsa_component *c, uint32_t i);

/* Index of parameter `name` in c's table, or -1. */
int lsa_param_index(const lamsa_component *c, const char *name);

/* Does component c fit a model role?  (kind, and motor role bits.) */
int lsa_role_accepts(lsa_role role, const lamsa_component *c);

/* The component `name` for `role` (host/choose.c): NULL, after reporting
 * at `pos` why not (unknown, with a suggestion; or of a kind the role
 * cannot take) and what is available.  *path (if non-NULL) receives its
 * file. */
const lamsa_component *lsa_registry_choose(const lsa_registry *r, lsa_role role, const char *name,
                                           lsa_pos pos, lsa_diag *diag, const char **path);

/* Every "role.param" of the components (NULL entries skipped), as
 * candidates of a suggestion (base/suggest.h); without memory, none. */
typedef struct lsa_param_names {
    char *buf;
    lsa_names names;
} lsa_param_names;
void lsa_param_names_init(lsa_param_names *p,
                          const lamsa_component *const component[LSA_ROLE_COUNT]);
void lsa_param_names_free(lsa_param_names *p);

/* Appends "available: NAME, NAME" (the components that can fill role). */
void lsa_text_available(lsa_text *t, const lsa_registry *r, lsa_role role);

#endif
