/*
 * lever.h — the rigid lever of the built-in loads (model.md §6.4; Cook et al.
 * 2022, Appendix B eq. B.5 and Appendix C), point_mass and rotating_mass:
 * an end mass at L2 from the pivot on a uniform rod reaching from the
 * spring attachment, at L1, to the end mass.
 *
 * Header-only (static inline), compiled into each load module with hidden
 * visibility: not part of the plugin ABI.
 */
#ifndef LAMSA_LEVER_H
#define LAMSA_LEVER_H

/* The lever's moment of inertia about the pivot over L1²,
 *   I/L1² = m_end/EMA² + m_rod((1 + 1/EMA)² + 3(1/EMA - 1)²)/12,
 * with inv_ema = 1/EMA = L2/L1: the mass the spring end feels at small
 * angles (from I = m_end L2² + m_rod(L1 + L2)²/12 + m_rod((L2 - L1)/2)²,
 * eq. B.2; paper eq. B.5 with the end mass added; model.md §6.4). */
static inline double lever_reduced_mass(double m_end, double m_rod, double inv_ema)
{
    double g = inv_ema;
    return m_end * g * g + m_rod * ((1.0 + g) * (1.0 + g) + 3.0 * (g - 1.0) * (g - 1.0)) / 12.0;
}

#endif /* LAMSA_LEVER_H */
