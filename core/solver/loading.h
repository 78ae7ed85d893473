/* loading.h — phase 1, quasi-static loading (model.md §2). */
#ifndef LSA_LOADING_H
#define LSA_LOADING_H

#include "solver/simulate.h"

typedef struct lsa_loaded {
    lamsa_status status;
    char reason[256];
    double y0;           /* loaded displacement, m (< 0)      */
    double spring_force; /* relaxed F_sp(y0), N               */
    double E_spring;     /* ∫_{y0}^0 F_sp dy (relaxed), J     */
} lsa_loaded;

/* Finds y0 and applies model.md §2's checks 1–3 in order. */
void lsa_load_spring(const lsa_system *sys, lsa_loaded *out);

#endif
