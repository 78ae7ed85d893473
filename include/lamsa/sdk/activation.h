/* SPDX-License-Identifier: MIT */
/*
 * <lamsa/sdk/activation.h> — the muscles' activation ramp (model.md §6.1, hill_muscle and
 * two_part_muscle): activation rises linearly from t = 0 at the rate
 * r_act, min(r_act t, 1), and is full from t = 1/r_act on, the end of the
 * ramp being the muscle's one breakpoint (model.md §7; plugin ABI §10).  Each
 * muscle decides what a ramp value ≤ 0 (t ≤ 0) means for its force.
 *
 * Part of the plugin SDK (see <lamsa/sdk/instance.h>): header-only, not
 * part of the binary ABI.
 */
#ifndef LAMSA_SDK_ACTIVATION_H
#define LAMSA_SDK_ACTIVATION_H

#include <math.h>
#include <stdint.h>

/* min(r_act t, 1), ≤ 0 for t ≤ 0; 1 at t = ∞ (the relaxed evaluation of
 * loading) or for r_act = ∞ (instantaneous activation), model.md §6.1; NaN for
 * a NaN t (fmin alone would return 1). */
static inline double lamsa_activation_ramp(double r_act, double t)
{
    if (isnan(t)) return t;
    if ((isinf(t) && t > 0) || isinf(r_act)) return 1.0;
    return fmin(r_act * t, 1.0);
}

/* lamsa_component.breakpoints of a muscle with this ramp: its end,
 * t = 1/r_act (model.md §7); none for r_act = ∞. */
static inline uint32_t lamsa_activation_breakpoints(double r_act, double *times, uint32_t capacity)
{
    if (isinf(r_act)) return 0;
    if (capacity >= 1) times[0] = 1.0 / r_act;
    return 1;
}

#endif /* LAMSA_SDK_ACTIVATION_H */
