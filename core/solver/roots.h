/* roots.h — scalar root finding on a bracket (GSL's Brent solver). */
#ifndef LSA_ROOTS_H
#define LSA_ROOTS_H

/* Root of f in [lo, hi] (f(lo), f(hi) of opposite signs, or one zero) to
 * full double precision.  Returns 0, or -1 if GSL does not converge. */
int lsa_find_root(double (*f)(double, void *), void *ctx, double lo, double hi, double *root);

/* Turns GSL's error handler (abort) off, once for the process: lamsa
 * checks every GSL status itself.  Saving and restoring it around each
 * call would race between threads, one thread's restore re-arming abort()
 * under another's call. */
void lsa_gsl_errors_off(void);

#endif
