/* choose.c — a component for a role by name: found in the registry, and
 * of a kind (and, for motors, role bits) that fits the role; otherwise a
 * message saying what is available. */
#include <string.h>

#include "host/registry.h"
#include "base/suggest.h"

/* The registry's components that can fill `role`, in registry order. */
static void available(const lsa_registry *r, lsa_role role, lsa_names *names)
{
    size_t n = lsa_registry_count(r);
    for (size_t i = 0; i < n; i++) {
        const lamsa_component *c = lsa_registry_at(r, i, NULL);
        if (c && lsa_role_accepts(role, c)) lsa_names_add(names, c->name);
    }
}

void lsa_text_available(lsa_text *t, const lsa_registry *r, lsa_role role)
{
    lsa_names names;
    lsa_names_init(&names);
    available(r, role, &names);
    lsa_text_addf(t, "available: ");
    lsa_text_names(t, &names);
    lsa_names_free(&names);
}

/* What a component is, e.g. "a latch", "an unlatching motor". */
static const char *describe(const lamsa_component *c)
{
    uint32_t roles = c->motor ? c->motor->roles : 0;
    switch (c->kind) {
    case LAMSA_KIND_MOTOR:
        if ((roles & LAMSA_ROLE_LOADING) && (roles & LAMSA_ROLE_UNLATCHING))
            return "a loading and unlatching motor";
        if (roles & LAMSA_ROLE_LOADING) return "a loading motor (it cannot unlatch)";
        if (roles & LAMSA_ROLE_UNLATCHING) return "an unlatching motor (it cannot load)";
        return "a motor with no role";
    case LAMSA_KIND_SPRING: return "a spring";
    case LAMSA_KIND_LATCH: return "a latch";
    case LAMSA_KIND_LOAD: return "a load";
    default: return "a component of unknown kind";
    }
}

/* What a role needs. */
static const char *needs(lsa_role role)
{
    static const char *const need[LSA_ROLE_COUNT] = {"a motor that can load the spring",
                                                     "a motor that can unlatch", "a spring",
                                                     "a latch", "a load mass"};
    return (unsigned)role < LSA_ROLE_COUNT ? need[role] : "a component";
}

static const lamsa_component *unknown(const lsa_registry *r, lsa_role role, const char *name,
                                      lsa_pos pos, lsa_diag *diag)
{
    lsa_names names;
    lsa_names_init(&names);
    available(r, role, &names);
    const char *near = lsa_suggest(name, &names);
    lsa_names_free(&names);
    lsa_text t;
    lsa_text_init(&t);
    lsa_text_addf(&t, "unknown plugin ");
    lsa_text_quote(&t, name, strlen(name));
    lsa_text_addf(&t, " for %s; ", lsa_role_name(role));
    if (near) lsa_text_addf(&t, "did you mean '%s'? ", near);
    lsa_text_available(&t, r, role);
    lsa_diag_error(diag, pos, "%s", lsa_text_str(&t));
    return NULL;
}

static const lamsa_component *wrong_kind(const lsa_registry *r, lsa_role role,
                                         const lamsa_component *c, lsa_pos pos, lsa_diag *diag)
{
    lsa_text t;
    lsa_text_init(&t);
    lsa_text_addf(&t, "plugin '%s' is %s; %s needs %s; ", c->name, describe(c), lsa_role_name(role),
                  needs(role));
    lsa_text_available(&t, r, role);
    lsa_diag_error(diag, pos, "%s", lsa_text_str(&t));
    return NULL;
}

const lamsa_component *lsa_registry_choose(const lsa_registry *r, lsa_role role, const char *name,
                                           lsa_pos pos, lsa_diag *diag, const char **path)
{
    const lamsa_component *c = lsa_registry_find(r, name, path);
    if (!c) return unknown(r, role, name, pos, diag);
    if (!lsa_role_accepts(role, c)) return wrong_kind(r, role, c, pos, diag);
    return c;
}
