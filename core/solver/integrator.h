/* integrator.h — the one small interface between lamsa's phases and an ODE
 * integrator backend (today SUNDIALS ARKODE ERKStep, Dormand–Prince 5(4);
 * another backend implements these functions).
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
/* Event functions g_k(t, u); an event is a sign change of a g_k. */
typedef int (*lsa_event_fn)(double t, const double *u, double *g, void *ctx);

typedef struct lsa_problem {
    size_t dim;
    lsa_rhs_fn rhs;
    size_t nevents;
    lsa_event_fn events;   /* may be NULL when nevents == 0 */
    const int *directions; /* per event: +1 rising only, -1 falling only,
                              0 both; NULL: all 0 */
    void *ctx;
    double time_scale;         /* rough duration: sets the first step */
    const double *atol_factor; /* per component: its absolute tolerance
                                  is atol times this (NULL: atol for all) */
} lsa_problem;

typedef enum lsa_step_result {
    LSA_STEP_OK = 0,     /* an ordinary step                            */
    LSA_STEP_EVENT = 1,  /* stopped at an event; see lsa_integrator_events */
    LSA_STEP_STOP = 2,   /* reached the stop time                       */
    LSA_STEP_FAILED = -1 /* see lsa_integrator_error                    */
} lsa_step_result;

typedef struct lsa_integrator lsa_integrator;

lsa_integrator *lsa_integrator_new(void);
void lsa_integrator_free(lsa_integrator *it);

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
/* Start time and size of the last step. */
double lsa_integrator_step_start(const lsa_integrator *it);
double lsa_integrator_last_step(const lsa_integrator *it);
/* Right-hand-side evaluations since lsa_integrator_new (all starts). */
long lsa_integrator_rhs_evals(const lsa_integrator *it);
const char *lsa_integrator_error(const lsa_integrator *it);
/* After LSA_STEP_FAILED: true when the failure was the right-hand side
 * reporting states outside the domain (> 0) that the backend could not
 * step around — a step end or its stages past an end of the phase. */
int lsa_integrator_left_domain(const lsa_integrator *it);

#endif
