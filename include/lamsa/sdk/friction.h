/* SPDX-License-Identifier: MIT */
/*
 * <lamsa/sdk/friction.h> — power-law friction for a latch's friction law
 * (plugin ABI 1.2, lamsa_latch_api.friction; model.md §9.1): the friction
 * of a compressible pad grows less than linearly with load,
 *
 *     φ(F_N) = μ F_N (F_N / N0)^n,    dφ/dF_N = μ (1 + n) (F_N / N0)^n,
 *
 * with -1 < n ≤ 0 (n = 0 is Coulomb, φ = μ F_N) and μ = μ_s at rest, μ_k
 * while sliding (Acharya et al. 2021, J. R. Soc. Interface 18:20210672).
 *
 * Part of the plugin SDK (see <lamsa/sdk/instance.h>): header-only, not
 * part of the binary ABI.
 */
#ifndef LAMSA_SDK_FRICTION_H
#define LAMSA_SDK_FRICTION_H

#include <lamsa/plugin.h>
#include <math.h>

/* The power law's value and slope at F_N ≥ 0 into *f; returns 0, or 1 for
 * a negative or NaN F_N.  At F_N = 0 the force is 0 and the slope μ for
 * n = 0, +∞ for n < 0 (0 for μ = 0). */
static inline int lamsa_power_law_friction(double mu, double n, double N0, double F_N,
                                           lamsa_friction *f)
{
    if (!(F_N >= 0)) return 1;
    if (F_N == 0) {
        f->force = 0.0;
        f->slope = n == 0 || mu == 0 ? mu : INFINITY;
        return 0;
    }
    double ratio = n == 0 ? 1.0 : pow(F_N / N0, n); /* (F_N/N0)^n */
    f->force = mu * F_N * ratio;
    f->slope = mu * (1.0 + n) * ratio;
    return 0;
}

/* The largest spring force a latch with static power-law friction holds
 * at rest at contact angle θ0 = atan(slope0) (model.md §9.4):
 * F_N* / cos θ0 with F_N* = N0 (tan θ0 / μ_s)^(1/n) for n < 0; +∞ for
 * θ0 = 0 (or slope0 ≤ 0), or n = 0 with μ_s ≥ tan θ0; 0 for μ_s = 0 or
 * n = 0 with μ_s < tan θ0. */
static inline double lamsa_power_law_holding_force(double mu_s, double n, double N0, double slope0)
{
    if (!(slope0 > 0)) return INFINITY;
    if (mu_s == 0) return 0.0;
    if (n == 0) return mu_s >= slope0 ? INFINITY : 0.0;
    double cos0 = 1.0 / sqrt(1.0 + slope0 * slope0);
    return N0 * pow(slope0 / mu_s, 1.0 / n) / cos0;
}

#endif /* LAMSA_SDK_FRICTION_H */
