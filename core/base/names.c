/* names.c — names.h. */
#include "names.h"

#include <string.h>

static const char *const role_names[LSA_ROLE_COUNT] = {"loading_motor", "unlatching_motor",
                                                       "spring", "latch", "load"};

static const char *const kind_names[] = {[LAMSA_KIND_MOTOR] = "motor",
                                         [LAMSA_KIND_SPRING] = "spring",
                                         [LAMSA_KIND_LATCH] = "latch",
                                         [LAMSA_KIND_LOAD] = "load"};

#define KIND_LIMIT (sizeof kind_names / sizeof *kind_names)

const char *lsa_role_name(lsa_role role) { return role < LSA_ROLE_COUNT ? role_names[role] : "?"; }

int lsa_role_of_name(const char *name)
{
    for (int r = 0; name && r < LSA_ROLE_COUNT; r++)
        if (strcmp(name, role_names[r]) == 0) return r;
    return -1;
}

const char *lsa_status_name(lamsa_status s)
{
    switch (s) {
    case LAMSA_STATUS_OK: return "ok";
    case LAMSA_STATUS_LOADING_FAILED: return "loading_failed";
    case LAMSA_STATUS_LATCH_STUCK: return "latch_stuck";
    case LAMSA_STATUS_FRICTION_JAM: return "friction_jam";
    case LAMSA_STATUS_NO_FORCE: return "no_force";
    case LAMSA_STATUS_SOLVER_FAILED: return "solver_failed";
    case LAMSA_STATUS_PLUGIN_FAILED: return "plugin_failed";
    default: return "error";
    }
}

const char *lsa_kind_name(uint32_t kind)
{
    return kind < KIND_LIMIT && kind_names[kind] ? kind_names[kind] : "?";
}

uint32_t lsa_kind_of_name(const char *name)
{
    for (uint32_t k = 0; name && k < KIND_LIMIT; k++)
        if (kind_names[k] && strcmp(name, kind_names[k]) == 0) return k;
    return 0;
}
