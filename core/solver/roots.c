/* roots.c — lsa_find_root on GSL's Brent solver (roots.h). */
#include "solver/roots.h"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>
#include <pthread.h>
#include <stddef.h>

#define MAX_ITERATIONS 200

static void turn_gsl_handler_off(void) { gsl_set_error_handler_off(); }

void lsa_gsl_errors_off(void)
{
    static pthread_once_t once = PTHREAD_ONCE_INIT;
    pthread_once(&once, turn_gsl_handler_off);
}

int lsa_find_root(double (*f)(double, void *), void *ctx, double lo, double hi, double *root)
{
    return lsa_find_root_within(f, ctx, lo, hi, 4 * GSL_DBL_EPSILON, root);
}

/* GSL's Brent solver with its state on the stack: gsl_root_fsolver_alloc
 * would allocate both at every call — once per simulation in loading, at
 * every evaluation of the equations of motion in a friction law's contact
 * solve.  gsl_roots.h defines the solver's struct; its state is
 * type->size bytes, which these hold (or the solver is allocated). */
#define STATE_BYTES 256

static int iterate(gsl_root_fsolver *s, gsl_function *fn, double lo, double hi, double rel_tol,
                   double *root)
{
    lsa_gsl_errors_off();
    int status = gsl_root_fsolver_set(s, fn, lo, hi);
    int converged = 0;
    for (int i = 0; status == GSL_SUCCESS && i < MAX_ITERATIONS && !converged; i++) {
        status = gsl_root_fsolver_iterate(s);
        converged = gsl_root_test_interval(gsl_root_fsolver_x_lower(s), gsl_root_fsolver_x_upper(s),
                                           0.0, rel_tol) == GSL_SUCCESS;
    }
    *root = gsl_root_fsolver_root(s);
    return converged ? 0 : -1;
}

int lsa_find_root_within(double (*f)(double, void *), void *ctx, double lo, double hi,
                         double rel_tol, double *root)
{
    if (lo > hi) {
        double swap = lo;
        lo = hi;
        hi = swap;
    }
    double f_lo = f(lo, ctx), f_hi = f(hi, ctx);
    if (f_lo == 0.0 || f_hi == 0.0) {
        *root = f_lo == 0.0 ? lo : hi;
        return 0;
    }
    gsl_function fn = {f, ctx};
    const gsl_root_fsolver_type *brent = gsl_root_fsolver_brent;
    _Alignas(max_align_t) unsigned char state[STATE_BYTES];
    if (brent->size <= sizeof state) {
        gsl_root_fsolver s = {brent, NULL, 0.0, 0.0, 0.0, state};
        return iterate(&s, &fn, lo, hi, rel_tol, root);
    }
    gsl_root_fsolver *s = gsl_root_fsolver_alloc(brent);
    if (!s) return -1;
    int rc = iterate(s, &fn, lo, hi, rel_tol, root);
    gsl_root_fsolver_free(s);
    return rc;
}
