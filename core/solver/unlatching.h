/* unlatching.h — phase 2: latch and load in contact (model.md §3, eqs. 2–4).
 *
 * Two parametrisations of the same motion.  Where the latch surface is
 * shallow (|y_L'| ≤ 1) the state is the latch's (x, ẋ) and eq. (2) gives ẍ.
 * Where it is steep — up to the vertical tangent at a rounded latch's edge,
 * where x is a singular coordinate (model.md §6.3) — the state is the load's
 * (y, ẏ), x follows from the latch's position_at_rise, and eq. (2) is
 * rewritten in p = 1/y_L' and κ = y_L''/y_L'^3, both finite at the edge
 * (docs/solver.md).  A latch without position_at_rise stays in x. */
#ifndef LSA_UNLATCHING_H
#define LSA_UNLATCHING_H

#include "solver/contact_law.h"
#include "solver/phase.h"

/* State layout: u = [q, q̇, W_um, spring states..., motor states...,
 * W_friction] with q = x (shallow form) or q = y (steep form); W_friction
 * only where the latch has friction (mu > 0 or a law, model.md §9.5). */
enum { LSA_U_Q = 0, LSA_U_QDOT = 1, LSA_U_WORK = 2, LSA_U_CONTACT_STATES = 3 };

/* Terminal events of the phase, in priority order. */
enum {
    LSA_EV_CONTACT_LOST = 0,
    LSA_EV_EDGE,
    LSA_EV_SPRING_SLACK,
    LSA_EV_LATCH_REST,
    LSA_EV_STEEP,
    LSA_EV_UNLATCH_COUNT
};

typedef struct lsa_unlatching {
    const lsa_system *sys;
    double y0;                 /* loaded displacement, m                  */
    double height0;            /* y_L(0)                                  */
    double rise_edge;          /* y_L(max_width) - y_L(0): the edge in y  */
    lamsa_latch_geometry edge; /* surface at the edge, if finite     */
    int edge_known;            /* edge holds a finite surface             */
    double spring_mass;
    uint32_t ns, nm;                 /* spring and motor state counts           */
    int steep;                       /* 1: the state is (y, ẏ)                   */
    int can_switch;                  /* the latch has position_at_rise          */
    int has_law;                     /* the latch declares a friction law (§9)  */
    size_t friction_work;            /* index of W_friction in u, or 0: none  */
    double force_scale;              /* relaxed F_sp(y0), N                     */
    lsa_law_error law_error;         /* a hostile friction law's first value */
    double jam_t;                    /* first time no contact force was found
                                        (friction_jam, §9.2), or NaN             */
    const char *nan_source;          /* first component that returned NaN   */
    double fastest;                  /* largest sliding speed so far, m/s (at the
                                        accepted states)                         */
    double observed[3];              /* q, q̇ and the sliding speed of the last
                                        state observe() saw inside the domain
                                        (a step's end: its last stage)           */
    int observed_steep;              /* the form of that state, -1: none          */
    double atol_factor[LSA_MAX_DIM]; /* the states' absolute tolerances,
                                        in units of atol             */
} lsa_unlatching;

/* The contact quantities at one state. */
typedef struct lsa_contact {
    double x, xdot, xddot;       /* latch, eq. (2)                       */
    double y, ydot, yddot;       /* load, eq. (3)                        */
    double slope;                /* y_L' (may be +inf at the edge)       */
    double cos_theta, sin_theta; /* contact normal from the y axis     */
    double spring_force, drive_force, motor_force;
    double mass;        /* m_eff = m_load(y) + m_spring/3       */
    double denominator; /* of eq. (2), shallow form (Coulomb)   */
    double normal_y;    /* N_y = F - m ÿ, eq. (4)               */
    /* Under a friction law (model.md §9.2): */
    double normal_force; /* F_N, N                               */
    double friction;     /* φ_k(F_N), N                          */
    double margin;       /* R - R_f: its zero is contact loss    */
    int jam;             /* no contact force continues the branch */
} lsa_contact;

void lsa_unlatching_init(lsa_unlatching *c, const lsa_system *sys, double y0);
/* 0, or non-zero where (t, u) is outside the model's domain. */
int lsa_contact_eval(lsa_unlatching *c, double t, const double *u, lsa_contact *q);
/* Contact at q has already ended (§3's N_y ≤ 0; §9.2 under a law). */
int lsa_contact_released(const lsa_unlatching *c, const lsa_contact *q);
/* The latch at rest at x = 0 at time t: positive where it starts to slide
 * (model.md §3: ẍ of eq. 2 with ẋ = 0; §9.3 under a law: f - φ_s(F_N)
 * beyond the balance tolerance); NaN outside the domain. */
double lsa_contact_rest_push(lsa_unlatching *c, double t, const double *u);
/* Is the surface steep (|y_L'| > 1) at latch position x? */
int lsa_latch_is_steep(const lsa_unlatching *c, double x);
/* Rewrite a shallow-form state u in the steep form, in place. */
void lsa_contact_to_steep(lsa_unlatching *c, double t, double *u);
/* The phase description (rhs, events, observe) from (t0, u0), in the form
 * c->steep says. */
void lsa_unlatching_phase(lsa_unlatching *c, lsa_phase *ph, double t0, const double *u0);

#endif
