/* direct_reuse.h — direct actuation's results shared between a sweep's
 * points.  Direct actuation is the loading motor driving the load (model.md
 * §5): its result depends on those two components, their values and the
 * solver settings (the model's: the same at every point of its sweep; a
 * table serves one sweep), and on nothing of the spring, the latch or the
 * unlatching motor (but the number of breakpoints, which sizes every run's
 * work budget).  So points that differ only there — a LaMSA-zone map's
 * spring axis — share one simulation: the result is the same bits either
 * way (a run does not depend on the runs before it).  One table for all of
 * a sweep's threads, bounded in size; thread-safe. */
#ifndef LSA_DIRECT_REUSE_H
#define LSA_DIRECT_REUSE_H

#include "solver/results.h"
#include "system/system.h"

typedef struct lsa_direct_reuse lsa_direct_reuse;

/* NULL when out of memory (the sweep then simulates every point). */
lsa_direct_reuse *lsa_direct_reuse_new(void);
void lsa_direct_reuse_free(lsa_direct_reuse *reuse);

/* An earlier point's direct result for system `sys` made with `values` (a
 * sweep point's, per role): 1 with *r filled, 0 if there is none. */
int lsa_direct_reuse_find(lsa_direct_reuse *reuse, const lsa_system *sys,
                          double *const values[LSA_ROLE_COUNT], lsa_result *r);
/* Keeps r for later points (ignored when the table is full). */
void lsa_direct_reuse_keep(lsa_direct_reuse *reuse, const lsa_system *sys,
                           double *const values[LSA_ROLE_COUNT], const lsa_result *r);

#endif
