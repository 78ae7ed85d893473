/*
 * spring_laws.h — the elastic force laws shared by the built-in springs
 * (model.md §6.2): one definition of each law and of its range, used by
 * linear_spring, exponential_spring and the two extensional springs.
 *
 * Header-only (static inline), compiled into each spring module with hidden
 * visibility: not part of the plugin ABI.  Forces follow model.md §1: positive
 * when pushing the load towards y = 0, so positive for the loaded y < 0.
 * Every force returns NaN for a non-finite y, or when the law overflows
 * (plugin ABI §8: never ±∞ from an evaluation).
 */
#ifndef LAMSA_SPRING_LAWS_H
#define LAMSA_SPRING_LAWS_H

#include <math.h>

/* The finite force f, or NaN (an overflow with F_max = ∞). */
static inline double spring_law_finite(double f) { return isfinite(f) ? f : NAN; }

/* Linear spring, model.md §6.2 linear_spring: F = -k y, limited to ±F_max
 * (Table A1: the spring saturates rather than dropping to 0). */
static inline double linear_law_force(double k, double f_max, double y)
{
    if (!isfinite(y)) return NAN;
    return spring_law_finite(fmax(-f_max, fmin(-k * y, f_max)));
}

/* Range of the linear spring, model.md §6.2: |y| = F_max/k at which it
 * saturates; ∞ for F_max = ∞. */
static inline double linear_law_range(double k, double f_max) { return f_max / k; }

/* Exponential spring, model.md §6.2 exponential_spring (Monroy et al. 2017):
 * F = min(l_c k0 (e^(-y/l_c) - 1), F_max); expm1 keeps it accurate (slope
 * k0) for small |y|. */
static inline double exponential_law_force(double k0, double l_c, double f_max, double y)
{
    if (!isfinite(y)) return NAN;
    return spring_law_finite(fmin(l_c * k0 * expm1(-y / l_c), f_max));
}

/* Range of the exponential spring, model.md §6.2: the |y| at which the force
 * reaches F_max, l_c ln(F_max/(l_c k0) + 1); ∞ for F_max = ∞. */
static inline double exponential_law_range(double k0, double l_c, double f_max)
{
    return l_c * log1p(f_max / (l_c * k0));
}

#endif /* LAMSA_SPRING_LAWS_H */
