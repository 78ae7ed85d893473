/* budget.c — the work budget of one simulation (budget.h). */
#include "solver/budget.h"

#include <math.h>

/* Evaluations allowed per integration start at rtol = 1e-8: every ordinary
 * model needs a few thousand (docs/solver.md). */
#define EVALUATIONS_PER_START 1.0e6
#define REFERENCE_RTOL 1e-8

/* Steps of a 5th-order method grow as rtol^(-1/5); so does the allowance
 * below the default tolerance. */
static double tolerance_factor(double rtol) { return fmax(1.0, pow(REFERENCE_RTOL / rtol, 0.2)); }

/* Each breakpoint restarts the integration, and the latch's start search
 * and the phases are one start each. */
static double integration_starts(const lsa_system *sys)
{
    double starts = 3.0;
    for (int r = 0; r < LSA_ROLE_COUNT; r++) starts += sys->part[r].nbreakpoints;
    return starts;
}

void lsa_budget_init(lsa_budget *b, const lsa_system *sys, const lsa_solver_settings *s)
{
    b->steps = b->evaluations = 0;
    b->max_steps = s->max_steps;
    b->max_evaluations = s->max_evaluations;
    if (b->max_evaluations <= 0)
        b->max_evaluations =
            (long)(EVALUATIONS_PER_START * integration_starts(sys) * tolerance_factor(s->rtol));
}
