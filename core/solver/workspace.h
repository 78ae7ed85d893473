/* workspace.h — what a per-thread lsa_workspace holds. */
#ifndef LSA_WORKSPACE_H
#define LSA_WORKSPACE_H

#include "solver/integrator.h"

struct lsa_workspace {
    /* one of each backend (lsa_integrator_types' order), reused across
     * runs (their buffers; each start begins afresh, integrator.h) */
    lsa_integrator *integrator[LSA_INTEGRATOR_TYPE_COUNT];
};

/* The workspace's integrator of backend `type`. */
lsa_integrator *lsa_workspace_integrator(lsa_workspace *w, const lsa_integrator_type *type);

#endif
