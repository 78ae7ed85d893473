/* plugin_choice.c — a section's "plugin:" value: a component in the
 * registry whose kind (and, for motors, role bits) fits the role
 * (host/choose.c), or a message on what the value should be. */
#include <string.h>

#include "loader.h"
#include "base/suggest.h"

static const lamsa_component *not_a_name(lsa_loader *ld, lsa_role role, yaml_node_t *node)
{
    const char *text = lsa_ydoc_text(node);
    lsa_text t;
    lsa_text_init(&t);
    lsa_text_addf(&t, "plugin in %s: expected a component name, got %s; ", lsa_role_name(role),
                  text ? "no value" : lsa_ydoc_kind(node));
    lsa_text_available(&t, ld->registry, role);
    lsa_diag_error(ld->diag, lsa_ydoc_pos(ld->ydoc, node), "%s", lsa_text_str(&t));
    return NULL;
}

const lamsa_component *lsa_plugin_choose(lsa_loader *ld, lsa_role role, yaml_node_t *node,
                                         const char **path)
{
    const char *name = lsa_ydoc_text(node);
    if (!name || lsa_ydoc_is_null(node)) return not_a_name(ld, role, node);
    return lsa_registry_choose(ld->registry, role, name, lsa_ydoc_pos(ld->ydoc, node), ld->diag,
                               path);
}

void lsa_plugin_missing(lsa_loader *ld, lsa_role role, lsa_pos pos)
{
    lsa_text t;
    lsa_text_init(&t);
    lsa_text_addf(&t, "missing 'plugin:' in %s (the component to use); ", lsa_role_name(role));
    lsa_text_available(&t, ld->registry, role);
    lsa_diag_error(ld->diag, pos, "%s", lsa_text_str(&t));
}
