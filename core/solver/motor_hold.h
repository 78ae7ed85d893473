/* motor_hold.h — the force with which an unlatching motor that holds the
 * latch (LAMSA_MOTOR_HOLDS_LATCH, a deactivating motor) keeps it at rest at
 * x = 0 at the end of loading: F_deact of model.md §6.1 and §9.4, handed to
 * components in lamsa_loaded_state.holding_force. */
#ifndef LSA_MOTOR_HOLD_H
#define LSA_MOTOR_HOLD_H

#include "solver/contact_law.h"

/* F_deact for the relaxed spring force F_sp at y_L'(0) = slope0: Coulomb's
 * closed form, or the root under the latch's friction law; ≥ 0 where
 * friction alone holds the latch (0 under a law).  0, or -1 with *err set
 * (a hostile law, or no root). */
int lsa_motor_holding_force(const lsa_system *sys, double spring_force, double slope0,
                            double *force, lsa_law_error *err);

#endif
