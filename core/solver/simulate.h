/* simulate.h — the LaMSA simulation (model.md §2–§4) and its direct-actuation
 * comparison (model.md §5), with the metrics of model.md §7. */
#ifndef LSA_SIMULATE_H
#define LSA_SIMULATE_H

#include "solver/results.h"
#include "solver/settings.h"
#include "system/system.h"

/* Per-thread scratch: the integrator memory, reused across runs. */
typedef struct lsa_workspace lsa_workspace;
lsa_workspace *lsa_workspace_new(void);
void lsa_workspace_free(lsa_workspace *w);

/* Run the LaMSA system (model.md §2–§4).  Returns 0 with *result filled (any
 * physical status), -1 if a component reported an error (in diag). */
int lsa_simulate_lamsa(const lsa_system *sys, const lsa_solver_settings *s, lsa_workspace *w,
                       lsa_result *result, const lsa_series *series);
/* Direct actuation by the loading motor (model.md §5). */
int lsa_simulate_direct(const lsa_system *sys, const lsa_solver_settings *s, lsa_workspace *w,
                        lsa_result *result, const lsa_series *series);

#endif
