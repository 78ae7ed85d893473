/* toplevel.c — the top-level mapping of a model file.
 *
 * Each top-level key has an entry in `keys` below: its name, whether the
 * file must have it, and the function reading its value.  A new section
 * is one more entry. */
#include <stdlib.h>
#include <string.h>

#include "loader.h"
#include "base/suggest.h"

typedef void (*section_reader)(lsa_loader *ld, int arg, yaml_node_t *key, yaml_node_t *value);

typedef struct top_key {
    const char *name;
    int required;
    section_reader read;
    int arg; /* passed to read: the role of a component section */
} top_key;

static void read_name(lsa_loader *ld, int arg, yaml_node_t *key, yaml_node_t *value);

static const top_key keys[] = {
    {"name", 0, read_name, 0},
    {"loading_motor", 1, lsa_role_section_read, LSA_ROLE_LOADING_MOTOR},
    {"unlatching_motor", 1, lsa_role_section_read, LSA_ROLE_UNLATCHING_MOTOR},
    {"spring", 1, lsa_role_section_read, LSA_ROLE_SPRING},
    {"latch", 1, lsa_role_section_read, LSA_ROLE_LATCH},
    {"load", 1, lsa_role_section_read, LSA_ROLE_LOAD},
    {"solver", 0, lsa_solver_section_read, 0},
    {"sweep", 0, lsa_sweep_section_read, 0},
};

#define KEY_COUNT (sizeof keys / sizeof keys[0])

typedef struct walk {
    lsa_loader *ld;
    int seen[KEY_COUNT];
} walk;

static void read_name(lsa_loader *ld, int arg, yaml_node_t *key, yaml_node_t *value)
{
    (void)arg;
    (void)key;
    const char *text = lsa_ydoc_text(value);
    if (!text) {
        lsa_diag_error(ld->diag, lsa_ydoc_pos(ld->ydoc, value), "name: expected a string, got %s",
                       lsa_ydoc_kind(value));
        return;
    }
    if (lsa_ydoc_is_null(value)) return; /* "name:" with no value: the default */
    free(ld->model->name);
    ld->model->name = lsa_copy_string(text);
    if (!ld->model->name) lsa_diag_error(ld->diag, lsa_ydoc_pos(ld->ydoc, value), "out of memory");
}

static void unknown_key(lsa_loader *ld, const char *name, yaml_node_t *key)
{
    lsa_names names;
    lsa_names_init(&names);
    for (size_t i = 0; i < KEY_COUNT; i++) lsa_names_add(&names, keys[i].name);
    lsa_text t;
    lsa_text_init(&t);
    lsa_text_addf(&t, "unknown top-level key ");
    lsa_text_quote(&t, name, strlen(name));
    lsa_text_suggestion(&t, name, &names, "top-level keys");
    lsa_names_free(&names);
    lsa_diag_error(ld->diag, lsa_ydoc_pos(ld->ydoc, key), "%s", lsa_text_str(&t));
}

static void read_pair(void *context, const char *name, yaml_node_t *key, yaml_node_t *value)
{
    walk *w = context;
    for (size_t i = 0; i < KEY_COUNT; i++) {
        if (strcmp(name, keys[i].name) == 0) {
            w->seen[i] = 1;
            keys[i].read(w->ld, keys[i].arg, key, value);
            return;
        }
    }
    unknown_key(w->ld, name, key);
}

static void report_missing(lsa_loader *ld, const walk *w, lsa_pos pos)
{
    for (size_t i = 0; i < KEY_COUNT; i++)
        if (keys[i].required && !w->seen[i])
            lsa_diag_error(ld->diag, pos,
                           "missing section '%s:' (its plugin and "
                           "parameters)",
                           keys[i].name);
}

static void add_required(lsa_text *t)
{
    const char *sep = "";
    for (size_t i = 0; i < KEY_COUNT; i++) {
        if (keys[i].required) {
            lsa_text_addf(t, "%s%s", sep, keys[i].name);
            sep = ", ";
        }
    }
}

static void not_a_mapping(lsa_loader *ld, yaml_node_t *root)
{
    lsa_text t;
    lsa_text_init(&t);
    if (root)
        lsa_text_addf(&t, "expected a mapping of sections at the top level "
                          "(");
    else
        lsa_text_addf(&t, "empty model file; expected a mapping of sections "
                          "(");
    add_required(&t);
    if (root)
        lsa_text_addf(&t, "), got %s", lsa_ydoc_kind(root));
    else
        lsa_text_addf(&t, ")");
    lsa_pos pos = root ? lsa_ydoc_pos(ld->ydoc, root) : (lsa_pos){ld->model->file, 1, 1};
    lsa_diag_error(ld->diag, pos, "%s", lsa_text_str(&t));
}

void lsa_toplevel_read(lsa_loader *ld)
{
    yaml_node_t *root = lsa_ydoc_root(ld->ydoc);
    if (!root || root->type != YAML_MAPPING_NODE) {
        not_a_mapping(ld, root);
        return;
    }
    walk w = {ld, {0}};
    lsa_ydoc_each_pair(ld->ydoc, root, "the model", ld->diag, read_pair, &w);
    report_missing(ld, &w, lsa_ydoc_pos(ld->ydoc, root));
}
