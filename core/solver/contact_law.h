/* contact_law.h — the contact force under a latch's friction law (model.md
 * §9): the law's values checked, the normal force as the root of
 * h(F_N) = A F_N + B φ_k(F_N) - R on the branch continued from the start
 * (§9.2), the static test for starting to slide (§9.3) and the latch's
 * holding force during loading (§9.4).  Only for latches that declare a
 * law (system.h friction_law): a Coulomb latch never comes here. */
#ifndef LSA_CONTACT_LAW_H
#define LSA_CONTACT_LAW_H

#include <stddef.h>

#include "system/system.h"

/* Why a law's value is unusable (a hostile law): "latch (NAME): ..." */
typedef struct lsa_law_error {
    char text[200];
    int set;
} lsa_law_error;

/* φ (branch LAMSA_FRICTION_*) at F_N ≥ 0, checked: finite, ≥ 0, 0 at
 * F_N = 0, slope ≥ 0 and finite for F_N > 0.  0, or -1 with *err set
 * (the first error is kept). */
int lsa_law_value(const lsa_system *sys, uint32_t which, double normal_force, lamsa_friction *f,
                  lsa_law_error *err);

/* h's coefficients at one state, in any positive scaling (§9.2). */
typedef struct lsa_law_problem {
    double A, B, R;
    double force_scale; /* a typical force, N (the loaded spring's) */
} lsa_law_problem;

typedef struct lsa_law_contact {
    double normal;   /* F_N on the branch, N (past its end: the odd
                        extension's root for B ≥ 0, the fold value F_m
                        for B < 0)                                      */
    double friction; /* φ_k(F_N) (odd in F_N), N                        */
    double margin;   /* R - R_f: positive while the branch has a root;
                        its zero is contact loss (R_f = 0 without fold) */
    int jam;         /* R > 0 and no root continues the branch          */
} lsa_law_contact;

/* Solves h = 0 to full precision.  0, or -1 on a hostile law (*err) or a
 * jam (out->jam). */
int lsa_law_contact_solve(const lsa_system *sys, const lsa_law_problem *p, lsa_law_contact *out,
                          lsa_law_error *err);

/* At rest (§9.3): the friction the balance needs, f, less the most the
 * contact holds, φ_s(F_N), at normal force F_N (φ_s(0) where F_N ≤ 0). */
double lsa_law_static_excess(const lsa_system *sys, double normal_force, double needed,
                             lsa_law_error *err);

/* Does the latch hold the relaxed spring force F at rest with F_um = 0
 * (§9.4)?  φ_s(F cos θ0) - F sin θ0, ≥ 0 while it holds. */
double lsa_law_hold_margin(const lsa_system *sys, double spring_force, double slope0,
                           lsa_law_error *err);

#endif
