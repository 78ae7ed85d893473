/* unlatching.h — phase 2: latch and load in contact (spec §3, eqs. 2–4). */
#ifndef LSA_UNLATCHING_H
#define LSA_UNLATCHING_H

#include "solver/phase.h"

/* State layout: u = [x, ẋ, W_um, spring states..., motor states...]. */
enum { LSA_U_X = 0, LSA_U_XDOT = 1, LSA_U_WORK = 2, LSA_U_CONTACT_STATES = 3 };

/* Terminal events of the phase, in priority order. */
enum { LSA_EV_CONTACT_LOST = 0, LSA_EV_EDGE, LSA_EV_SPRING_SLACK,
       LSA_EV_LATCH_REST, LSA_EV_UNLATCH_COUNT };

typedef struct lsa_unlatching {
    const lsa_system *sys;
    double y0;        /* loaded displacement, m        */
    double height0;   /* y_L(0)                        */
    double spring_mass;
    uint32_t ns, nm;  /* spring and motor state counts */
    const char *nan_source; /* first component that returned NaN */
} lsa_unlatching;

/* The contact quantities at one state. */
typedef struct lsa_contact {
    lamsa_latch_geometry g;
    double y, ydot, yddot;   /* load, eq. (3)                    */
    double xddot;            /* latch, eq. (2)                   */
    double spring_force, drive_force, motor_force;
    double mass;             /* m_eff = m_load(y) + m_spring/3   */
    double denominator;      /* of eq. (2)                       */
    double normal_y;         /* N_y = F - m ÿ, eq. (4)           */
} lsa_contact;

void lsa_unlatching_init(lsa_unlatching *c, const lsa_system *sys, double y0);
/* 0, or non-zero where (t, u) is outside the model's domain. */
int lsa_contact_eval(lsa_unlatching *c, double t, const double *u, lsa_contact *q);
/* The phase description (rhs, events, observe) from (t0, u0). */
void lsa_unlatching_phase(lsa_unlatching *c, lsa_phase *ph, double t0,
                          const double *u0);

#endif
