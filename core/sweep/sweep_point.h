/* sweep_point.h — simulating one sweep point (a thread's worker). */
#ifndef LSA_SWEEP_POINT_H
#define LSA_SWEEP_POINT_H

#include "sweep/direct_reuse.h"
#include "sweep/sweep_run.h"

/* A thread's scratch: its integrator memory, parameter buffers, messages;
 * and the sweep's table of direct-actuation results (NULL: none). */
typedef struct lsa_sweep_worker {
    const lsa_model *model;
    lsa_workspace *workspace;
    lsa_point_values values;
    lsa_diag diag;
    lsa_direct_reuse *direct_reuse;
} lsa_sweep_worker;

int lsa_sweep_worker_init(lsa_sweep_worker *w, const lsa_model *model);
void lsa_sweep_worker_free(lsa_sweep_worker *w);

/* Point `index` into *r (r->coord, r->coupled must point to storage). */
void lsa_sweep_point(lsa_sweep_worker *w, size_t index, lsa_point_result *r);

/* lsa_sweep_point in two steps, for running the systems apart (isolate.h).
 * The point's coordinates, parameter values (into w->values) and coupled
 * values into *r: 0, or -1 with r invalid and r->why saying why. */
int lsa_sweep_point_values(lsa_sweep_worker *w, size_t index, lsa_point_result *r);
/* Then: creates the components with w->values and simulates the systems
 * `systems` (bit LSA_SWEEP_LAMSA into r->lamsa, bit LSA_SWEEP_DIRECT into
 * r->direct), each with its time series series[system] (series may be
 * NULL); a component refusing its values or failing makes r invalid (its
 * messages in r->why). */
enum { LSA_SWEEP_LAMSA = 0, LSA_SWEEP_DIRECT = 1, LSA_SWEEP_BOTH = 3 };
void lsa_sweep_point_simulate(lsa_sweep_worker *w, unsigned systems,
                              const lsa_series *const *series, lsa_point_result *r);

/* Gives r's row to out (formatted into buf, `capacity` bytes: the sink's
 * format(), then its row()) and counts it in t.  0, or -1 if writing
 * failed. */
int lsa_sweep_emit(const lsa_sweep_sink *out, const lsa_model *m, const lsa_point_result *r,
                   char *buf, size_t capacity, lsa_sweep_totals *t);

#endif
