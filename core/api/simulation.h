/* simulation.h — what a C API simulation holds (api/simulation.c makes
 * and changes it, api/run.c runs it).  Its plugin instances report into its
 * own diag (their host contexts point there), handed on to the context's
 * after each call: other threads' simulations may be writing that one. */
#ifndef LSA_API_SIMULATION_H
#define LSA_API_SIMULATION_H

#include "api/api.h"
#include "solver/simulate.h"

/* The rows of one system's last run, when recorded. */
typedef struct lsa_api_series {
    lsa_sample *rows;
    size_t count, capacity;
    int failed; /* out of memory: the run fails */
} lsa_api_series;

struct lamsa_simulation {
    lamsa_context *ctx;
    lsa_diag diag;
    lsa_api_origin origin;
    const lamsa_component *component[LSA_ROLE_COUNT];
    const char *file[LSA_ROLE_COUNT];
    double *values[LSA_ROLE_COUNT];
    lsa_solver_settings solver;
    lsa_system system;
    int instantiated; /* system holds instances of the current values */
    lsa_workspace *workspace;
    lsa_result result[2];
    int ran[2];
    int recording;            /* runs keep their time series           */
    lsa_api_series series[2]; /* per lamsa_system_kind                 */
};

#define API_EXPORT __attribute__((visibility("default")))
#define NOWHERE ((lsa_pos){NULL, 0, 0})

/* Creates the instances of the current values, if not yet done: 0, or -1
 * after reporting into sim->diag. */
int lsa_api_instantiate(lamsa_simulation *sim);

void lsa_api_series_free(lsa_api_series *s);

#endif
