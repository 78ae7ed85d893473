/* names.h — the names lamsa writes things by, each written once: the roles
 * a model fills, the kinds of component (plugin.h's lamsa_kind) and the
 * statuses of a run (plugin.h's lamsa_status).  (The phases' names stand
 * with their enum in solver/results.h; the metrics' in its table.) */
#ifndef LSA_BASE_NAMES_H
#define LSA_BASE_NAMES_H

#include "lamsa/plugin.h"

/* The five roles of a system (model.md §1). */
typedef enum lsa_role {
    LSA_ROLE_LOADING_MOTOR = 0,
    LSA_ROLE_UNLATCHING_MOTOR,
    LSA_ROLE_SPRING,
    LSA_ROLE_LATCH,
    LSA_ROLE_LOAD,
    LSA_ROLE_COUNT
} lsa_role;

const char *lsa_role_name(lsa_role role); /* "loading_motor", ...; "?" */
/* The role of that name, or -1. */
int lsa_role_of_name(const char *name);
/* "motor", "spring", "latch", "load"; "?" for any other value. */
const char *lsa_kind_name(uint32_t kind);
/* The kind of that name, or 0 (no kind). */
uint32_t lsa_kind_of_name(const char *name);

/* Name of a status as model.md §7 writes it ("ok", "latch_stuck", ...). */
const char *lsa_status_name(lamsa_status s);

#endif
