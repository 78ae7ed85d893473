/* sweep_point.h — simulating one sweep point (a thread's worker). */
#ifndef LSA_SWEEP_POINT_H
#define LSA_SWEEP_POINT_H

#include "sweep/sweep_run.h"

/* A thread's scratch: its integrator memory, parameter buffers, messages. */
typedef struct lsa_sweep_worker {
    const lsa_model *model;
    lsa_workspace *workspace;
    lsa_point_values values;
    lsa_diag diag;
} lsa_sweep_worker;

int lsa_sweep_worker_init(lsa_sweep_worker *w, const lsa_model *model);
void lsa_sweep_worker_free(lsa_sweep_worker *w);

/* Point `index` into *r (r->coord, r->coupled must point to storage). */
void lsa_sweep_point(lsa_sweep_worker *w, size_t index, lsa_point_result *r);

#endif
