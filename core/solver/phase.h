/* phase.h — the driver every integrated phase shares (unlatching, spring
 * actuation, direct actuation): step loop, terminal events, breakpoints,
 * metric extrema on the continuous solution, time-series rows.
 *
 * Extrema (model.md §7): a phase's observe() gives the tracked quantities
 * (|v|, |a|, KE, P, F_um at the end mass).  A backend that locates extrema
 * (dopri5) gets them as its problem's quantities and reports the interior
 * extrema it finds on its dense output; for another (ARKODE) their time
 * derivatives along the flow are added as extra event functions, so that
 * its root finding locates them.  The quantities are evaluated there, at
 * phase ends and at breakpoints. */
#ifndef LSA_PHASE_H
#define LSA_PHASE_H

#include "solver/integrator.h"
#include "solver/simulate.h"

enum { LSA_TRACK_V, LSA_TRACK_A, LSA_TRACK_KE, LSA_TRACK_P, LSA_TRACK_F_UM, LSA_TRACK_COUNT };

#define LSA_MAX_DIM 17 /* 4 + LSA_MAX_COMPONENT_STATES (system.h): q, q̇, W_um, W_friction */
_Static_assert(4 + LSA_MAX_COMPONENT_STATES <= LSA_MAX_DIM, "state vector too small");
#define LSA_MAX_TERMINAL 6

typedef struct lsa_observation {
    lsa_sample row;                 /* the time-series row at (t, u)    */
    double track[LSA_TRACK_COUNT];  /* tracked quantities               */
    double event[LSA_MAX_TERMINAL]; /* the phase's terminal event values */
} lsa_observation;

/* Extremes seen so far (maxima; minimum for F_um). */
typedef struct lsa_tracker {
    double value[LSA_TRACK_COUNT];
    int seen;
} lsa_tracker;

void lsa_tracker_reset(lsa_tracker *tr);
void lsa_tracker_update(lsa_tracker *tr, const lsa_observation *o);

/* The work one simulation may do, shared by its phases: a run cannot hang
 * (docs/solver.md, "Work budget").  Every evaluation of the equations of
 * motion (integrator stages, event and extremum functions, end searches)
 * and every integrator step counts; past a limit the phase ends as
 * LSA_END_STEPS or LSA_END_BUDGET. */
typedef struct lsa_budget {
    long steps, evaluations;         /* used so far            */
    long max_steps, max_evaluations; /* limits                 */
} lsa_budget;

typedef struct lsa_phase {
    size_t dim;
    lsa_rhs_fn rhs;
    /* Terminal events g_k, k < nterminal (o->event), each with a direction. */
    size_t nterminal;
    int directions[LSA_MAX_TERMINAL];
    /* Fills *o at (t, u), and du/dt into `dudt` unless it is NULL: one
     * evaluation of the equations of motion.  Returns non-zero outside the
     * domain, with o->event still set (to values saying "ended"). */
    int (*observe)(void *ctx, double t, const double *u, lsa_observation *o, double *dudt);
    /* Optional: an end that is not a sign change (a force that drops to 0
     * without changing sign, model.md §5): true if (t, u) is past it. */
    int (*ended)(void *ctx, double t, const double *u);
    /* Optional: corrects the observation at terminal event k, at the end
     * of the phase (an end that is a discontinuity of the equations). */
    void (*at_event)(void *ctx, int k, double t, const double *u, lsa_observation *o);
    /* Optional: sees every state the integration accepts (the start and
     * each step's end), in order. */
    void (*accepted)(void *ctx, double t, const double *u);
    int track_f_um;          /* F_um is tracked in this phase    */
    int outside_is_past_end; /* states outside the domain lie past
                                a terminal event (a step that ends
                                there is retried smaller), not
                                past a component's limits         */
    void *ctx;
    double t0;
    const double *u0;
    double t_max;              /* horizon: end as LSA_END_HORIZON  */
    lsa_budget *budget;        /* the simulation's work budget     */
    const double *breakpoints; /* increasing times                 */
    size_t nbreakpoints;
    double time_scale;         /* rough duration, for the first
                                  difference step                 */
    const double *atol_factor; /* per state: its absolute tolerance
                                  in units of atol (NULL: 1 each)  */
    int handover_event;        /* terminal event after which the same
                                  physical phase continues in other
                                  coordinates (no end row), or -1   */
} lsa_phase;

typedef enum lsa_end_reason {
    LSA_END_FAILED = -1,
    LSA_END_HORIZON = -2,
    LSA_END_STEPS = -3,     /* the step budget ran out              */
    LSA_END_PREDICATE = -4, /* ended() became true                  */
    LSA_END_BUDGET = -5,    /* the evaluation budget ran out        */
    LSA_END_NONFINITE = -6, /* the state or an event became NaN/inf  */
    LSA_END_OUTSIDE = -7    /* it ended at a state outside the domain */
    /* >= 0: index of the terminal event that fired */
} lsa_end_reason;

typedef struct lsa_phase_end {
    int reason;
    double t;
    double u[LSA_MAX_DIM];
    lsa_observation at_end;
} lsa_phase_end;

/* Series sampling inside one phase: rows at t_first + i·dt for
 * i = 0..samples-2 and a row at the phase's end. */
typedef struct lsa_phase_series {
    const lsa_series *series;
    double t_first, t_last; /* the phase's span, from a first run */
} lsa_phase_series;
/* (A phase starting after t_first continues the grid: rows at or before
 * its start were written by the part before it.) */

/* Runs the phase.  Returns 0 with *end filled, or -1 if a sink failed. */
int lsa_run_phase(lsa_integrator *it, const lsa_phase *ph, double rtol, double atol,
                  lsa_tracker *tr, const lsa_phase_series *ps, lsa_phase_end *end);

#endif
