/* actuation.h — phase 3, spring actuation after contact is lost (model.md §4,
 * eq. 5), and direct actuation by the loading motor (model.md §5, eq. 6).
 * Both integrate u = [y, ẏ, internal states...] of one force element. */
#ifndef LSA_ACTUATION_H
#define LSA_ACTUATION_H

#include "solver/phase.h"

enum { LSA_U_Y = 0, LSA_U_YDOT = 1, LSA_U_FREE_STATES = 2 };

typedef struct lsa_free_motion {
    const lsa_system *sys;
    const lsa_part *element;    /* the spring (phase 3) or loading motor (direct) */
    int direct;                 /* 1: motor drives the load (eq. 6)              */
    double added_mass;          /* m_spring/3 in phase 3, 0 in direct actuation   */
    double range;               /* direct: the motor's range (+inf: none)         */
    double latch_x, latch_xdot; /* latch state at t_L (phase 3 rows)            */
    double rtol, atol;          /* direct: the integrator's tolerances            */
    const char *nan_source;
} lsa_free_motion;

void lsa_spring_actuation_init(lsa_free_motion *c, const lsa_system *sys, double latch_x,
                               double latch_xdot);
void lsa_direct_actuation_init(lsa_free_motion *c, const lsa_system *sys, double rtol, double atol);

/* The element's force at (t, u): F_sp or F_lm. */
double lsa_free_force(const lsa_free_motion *c, double t, const double *u);

void lsa_free_motion_phase(lsa_free_motion *c, lsa_phase *ph, double t0, const double *u0);

#endif
