/* workspace.h — what a per-thread lsa_workspace holds. */
#ifndef LSA_WORKSPACE_H
#define LSA_WORKSPACE_H

#include "solver/integrator.h"

struct lsa_workspace {
    lsa_integrator *integrator; /* reused across runs (its buffers; each start
                                   begins afresh, integrator.h) */
};

#endif
