/* extrema.c — extrema of quantities from best samples (extrema.h). */
#include "solver/extrema.h"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_machine.h>
#include <math.h>
#include <string.h>

#include "solver/roots.h"

/* Brent's method stops when the bracket is this fraction of the samples'
 * span, or twice the method's own resolution in t (GSL's, sqrt(ε) |t|), or
 * after POLISH_ITERATIONS (then the values differ in round-off: every
 * model's metrics are bit for bit those of 60): an extremum's value
 * depends on its time quadratically, so the metric is then exact to
 * ~1e-14 of its curvature term. */
#define POLISH_TOLERANCE 1e-7
#define POLISH_ITERATIONS 12

int lsa_extrema_init(lsa_extrema *e)
{
    memset(e, 0, sizeof *e);
    e->minimizer = gsl_min_fminimizer_alloc(gsl_min_fminimizer_brent);
    return e->minimizer ? 0 : -1;
}

void lsa_extrema_free(lsa_extrema *e)
{
    if (e->minimizer) gsl_min_fminimizer_free(e->minimizer);
    e->minimizer = NULL;
}

void lsa_extrema_start(lsa_extrema *e, size_t n, const int *senses)
{
    e->nquantities = n;
    for (size_t q = 0; q < n; q++) e->sense[q] = senses ? senses[q] : 1.0;
    for (int j = 0; j < 3; j++) e->sample[j] = e->sample_m[j];
    e->nsamples = 0;
    e->nfound = 0;
}

void lsa_extrema_clear(lsa_extrema *e) { e->nfound = 0; }

size_t lsa_extrema_found(const lsa_extrema *e, const double **rows)
{
    *rows = e->found;
    return e->nfound;
}

typedef struct polish {
    const lsa_extrema *e;
    lsa_quantities_at_fn at;
    void *ctx;
    size_t q;
    double sense;
    double best;                    /* -sense M_q at the best point so far */
    double row[LSA_MAX_QUANTITIES]; /* every quantity there                */
    int failed;
} polish;

/* -sense M_q(t); remembers the best point's row. */
static double polish_value(double t, void *ctx)
{
    polish *p = ctx;
    double m[LSA_MAX_QUANTITIES];
    if (p->failed || p->at(p->ctx, t, m) < 0) {
        p->failed = 1;
        return NAN;
    }
    double v = -p->sense * m[p->q];
    if (v < p->best) {
        p->best = v;
        memcpy(p->row, m, p->e->nquantities * sizeof *m);
    }
    return v;
}

/* The extremum of M_q between the first and last of the three samples,
 * whose middle one is the best: Brent's minimisation (GSL) of -sense M_q
 * from that bracket; the row found goes to e->found. */
static int polish_extremum(lsa_extrema *e, size_t q, lsa_quantities_at_fn at, void *ctx)
{
    const size_t nq = e->nquantities;
    const double *const *m = (const double *const *)e->sample, sense = e->sense[q];
    polish p = {e, at, ctx, q, sense, -sense * m[1][q], {0}, 0};
    memcpy(p.row, m[1], nq * sizeof *p.row);
    gsl_function F = {polish_value, &p};
    double lo = e->sample_t[0], hi = e->sample_t[2];
    double tol =
        fmax(POLISH_TOLERANCE * (hi - lo), 2 * GSL_SQRT_DBL_EPSILON * fabs(e->sample_t[1]));
    lsa_gsl_errors_off();
    /* a tie with the earlier sample is no bracket: that sample is kept */
    if (gsl_min_fminimizer_set_with_values(e->minimizer, &F, e->sample_t[1], p.best, lo,
                                           -sense * m[0][q], hi, -sense * m[2][q]) == GSL_SUCCESS)
        for (int i = 0; i < POLISH_ITERATIONS && !p.failed; i++)
            if (gsl_min_fminimizer_iterate(e->minimizer) != GSL_SUCCESS ||
                gsl_min_test_interval(gsl_min_fminimizer_x_lower(e->minimizer),
                                      gsl_min_fminimizer_x_upper(e->minimizer), tol,
                                      0.0) == GSL_SUCCESS)
                break;
    if (p.failed) return -1;
    memcpy(e->found + e->nfound * nq, p.row, nq * sizeof *p.row);
    e->nfound++;
    return 0;
}

/* The middle of the last three samples is a best sample of M_q where
 * sense M_q there is at least the one before and beyond the one after:
 * the extremum lies between those two. */
int lsa_extrema_sample(lsa_extrema *e, double t, const double *m, lsa_quantities_at_fn at,
                       void *ctx)
{
    const size_t nq = e->nquantities;
    if (nq == 0) return 0;
    double *row = e->sample[0]; /* the oldest row takes the new sample */
    e->sample[0] = e->sample[1];
    e->sample[1] = e->sample[2];
    e->sample[2] = row;
    e->sample_t[0] = e->sample_t[1];
    e->sample_t[1] = e->sample_t[2];
    e->sample_t[2] = t;
    for (size_t q = 0; q < nq; q++) row[q] = m[q];
    if (e->nsamples < 3 && ++e->nsamples < 3) return 0;
    const double *a = e->sample[0], *b = e->sample[1];
    for (size_t q = 0; q < nq; q++) {
        double sense = e->sense[q];
        if (sense * b[q] >= sense * a[q] && sense * b[q] > sense * row[q] &&
            polish_extremum(e, q, at, ctx) != 0)
            return -1;
    }
    return 0;
}
