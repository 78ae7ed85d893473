/* extrema.h — the extrema of quantities along an integration, from samples
 * at the step ends (docs/solver.md, "Extrema"): where the middle of the
 * last three samples is the best, Brent's minimisation on the dense output
 * locates the extremum between the outer two; no work otherwise.  Used by
 * the dopri5 backend, whose last stage gives the quantities at each step's
 * end. */
#ifndef LSA_EXTREMA_H
#define LSA_EXTREMA_H

#include <gsl/gsl_min.h>
#include <stddef.h>

#include "solver/phase.h"

#define LSA_MAX_QUANTITIES LSA_TRACK_COUNT

/* The quantities m at time t inside the span of the last three samples
 * (on the dense output); 0, or < 0 when they cannot be had (the budget,
 * a non-finite value). */
typedef int (*lsa_quantities_at_fn)(void *ctx, double t, double *m);

typedef struct lsa_extrema {
    size_t nquantities;
    double sense[LSA_MAX_QUANTITIES]; /* +1 maximum, -1 minimum     */
    double sample_t[3], sample_m[3][LSA_MAX_QUANTITIES];
    double *sample[3]; /* rows of sample_m, oldest first (the lsa_extrema
                          is not moved after lsa_extrema_start) */
    int nsamples;
    double found[LSA_MAX_QUANTITIES * LSA_MAX_QUANTITIES]; /* rows of nquantities */
    size_t nfound;
    gsl_min_fminimizer *minimizer;
} lsa_extrema;

/* 0, or -1 if the minimiser cannot be allocated; lsa_extrema_free frees it. */
int lsa_extrema_init(lsa_extrema *e);
void lsa_extrema_free(lsa_extrema *e);
/* A new integration of n ≤ LSA_MAX_QUANTITIES quantities with these senses
 * (NULL: all maxima); no samples yet. */
void lsa_extrema_start(lsa_extrema *e, size_t n, const int *senses);
/* The quantities m at t, the next sample (a step's end, the start, a
 * located event); at(ctx, ·) gives them between the last three samples.
 * The rows found are added to those since lsa_extrema_clear.  -1 if at()
 * failed. */
int lsa_extrema_sample(lsa_extrema *e, double t, const double *m, lsa_quantities_at_fn at,
                       void *ctx);
void lsa_extrema_clear(lsa_extrema *e);
/* The extrema found since lsa_extrema_clear: their number, *rows that many
 * rows of every quantity at the time of one. */
size_t lsa_extrema_found(const lsa_extrema *e, const double **rows);

#endif
