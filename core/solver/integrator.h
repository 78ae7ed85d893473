/* integrator.h — the one small interface between lamsa's phases and an ODE
 * integrator backend, chosen at run time (solver.method, docs/solver.md)
 * from a table of types in the manner of GSL's gsl_odeiv2_step_type:
 * lsa_integrator_arkode (SUNDIALS ARKODE ERKStep, Dormand–Prince 5(4)) and
 * lsa_integrator_dopri5 (lamsa's own Dormand–Prince 5(4)).
 *
 * The phases drive it one step at a time: after every step they may read
 * the dense output anywhere inside that step, and events (sign changes of
 * user functions, located on the dense output by the backend) end a step. */
#ifndef LSA_INTEGRATOR_H
#define LSA_INTEGRATOR_H

#include <stddef.h>

/* Right-hand side du/dt = f(t, u).  Return 0, > 0 when (t, u) is outside
 * the model's domain (a trial stage past an event: the step is retried
 * smaller), < 0 for an unrecoverable failure. */
typedef int (*lsa_rhs_fn)(double t, const double *u, double *dudt, void *ctx);
/* Event functions g_k(t, u); an event is a sign change of a g_k.  For a
 * problem with quantities (nquantities > 0) g continues with their values
 * M_j(t, u), after the nevents event functions. */
typedef int (*lsa_event_fn)(double t, const double *u, double *g, void *ctx);
/* Both at once, in one evaluation: du/dt as lsa_rhs_fn (and its return
 * code) and the event functions g_k, set also outside the domain. */
typedef int (*lsa_rhs_events_fn)(double t, const double *u, double *dudt, double *g, void *ctx);

typedef struct lsa_problem {
    size_t dim;
    lsa_rhs_fn rhs;
    size_t nevents;
    lsa_event_fn events;   /* may be NULL when nevents == 0 */
    const int *directions; /* per event: +1 rising only, -1 falling only,
                              0 both; NULL: all 0 */
    void *ctx;
    double time_scale;            /* rough duration: sets the first step */
    const double *atol_factor;    /* per component: its absolute tolerance
                                     is atol times this (NULL: atol for all) */
    lsa_rhs_events_fn rhs_events; /* optional: a backend that evaluates f
                                     at a step's end (FSAL) gets the events
                                     there from the same evaluation */
    /* Quantities whose extrema inside the steps the backend locates
     * (only a backend whose type says locates_extrema; others take 0):
     * senses[j] = +1 for a maximum of M_j, -1 for a minimum. */
    size_t nquantities;
    const int *senses;
} lsa_problem;

typedef enum lsa_step_result {
    LSA_STEP_OK = 0,     /* an ordinary step                            */
    LSA_STEP_EVENT = 1,  /* stopped at an event; see lsa_integrator_events */
    LSA_STEP_STOP = 2,   /* reached the stop time                       */
    LSA_STEP_FAILED = -1 /* see lsa_integrator_error                    */
} lsa_step_result;

/* A backend: what each function of lsa_integrator_* below does, on its
 * own state (made by alloc, released by free). */
typedef struct lsa_integrator_type {
    const char *name; /* its solver.method value */
    void *(*alloc)(void);
    void (*free)(void *state);
    int (*start)(void *state, const lsa_problem *p, double t0, const double *u0, double rtol,
                 double atol);
    lsa_step_result (*step)(void *state, double t_stop, double *t, double *u);
    const int *(*events)(const void *state);
    int (*set_max_step)(void *state, double h_max);
    int (*dense)(void *state, double t, double *u);
    double (*step_start)(const void *state);
    double (*last_step)(const void *state);
    long (*rhs_evals)(const void *state);
    const char *(*error)(const void *state);
    int (*left_domain)(const void *state);
    /* Locates extrema of a problem's quantities itself (nquantities > 0
     * allowed); then extrema() gives those the last step call found. */
    int locates_extrema;
    size_t (*extrema)(const void *state, const double **rows);
} lsa_integrator_type;

extern const lsa_integrator_type *const lsa_integrator_arkode, *const lsa_integrator_dopri5;

/* Every backend, in the order docs/solver.md lists them. */
enum { LSA_INTEGRATOR_TYPE_COUNT = 2 };
extern const lsa_integrator_type *const lsa_integrator_types[LSA_INTEGRATOR_TYPE_COUNT];
/* The backend named `name`, or NULL. */
const lsa_integrator_type *lsa_integrator_type_find(const char *name);

typedef struct lsa_integrator lsa_integrator;

lsa_integrator *lsa_integrator_new(const lsa_integrator_type *type);
void lsa_integrator_free(lsa_integrator *it);
const lsa_integrator_type *lsa_integrator_type_of(const lsa_integrator *it);

/* (Re)start on `p` from (t0, u0).  Nothing of an earlier start carries
 * over (step size, controller history): a run's result must not depend on
 * what the integrator did before it (the same simulation after another, in
 * a sweep's thread or after a LaMSA run, gives the same bits). */
int lsa_integrator_start(lsa_integrator *it, const lsa_problem *p, double t0, const double *u0,
                         double rtol, double atol);
/* One step, never past t_stop.  *t and u receive the new state. */
lsa_step_result lsa_integrator_step(lsa_integrator *it, double t_stop, double *t, double *u);
/* After LSA_STEP_EVENT: flags[k] != 0 for the events that fired (the
 * backend's sign of the crossing). */
const int *lsa_integrator_events(const lsa_integrator *it);
/* Limit the step size (0: no limit) until the next start. */
int lsa_integrator_set_max_step(lsa_integrator *it, double h_max);
/* State at t inside the last step (dense output). */
int lsa_integrator_dense(lsa_integrator *it, double t, double *u);
/* Start of the last reported piece (the time the last step call started
 * from) and size of the last internal step. */
double lsa_integrator_step_start(const lsa_integrator *it);
double lsa_integrator_last_step(const lsa_integrator *it);
/* Right-hand-side evaluations since lsa_integrator_new (all starts). */
long lsa_integrator_rhs_evals(const lsa_integrator *it);
const char *lsa_integrator_error(const lsa_integrator *it);
/* After LSA_STEP_FAILED: true when the failure was the right-hand side
 * reporting states outside the domain (> 0) that the backend could not
 * step around — a step end or its stages past an end of the phase. */
int lsa_integrator_left_domain(const lsa_integrator *it);
/* The extrema of the problem's quantities that the last step call located
 * (a backend that locates_extrema; 0 for others): their number, and in
 * *rows that many rows of nquantities values, every quantity at the time
 * of one extremum (each row a point of the trajectory, before or inside
 * the piece the call returned). */
size_t lsa_integrator_extrema(const lsa_integrator *it, const double **rows);

#endif
