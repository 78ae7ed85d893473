/*
 * test_components.c — unit tests of the five built-in component plugins.
 *
 * Each plugin is loaded as the host would load it and created through a
 * fake host table (plugin_harness.h), and every function is checked against
 * the closed forms of model.md §6, written out again here.
 */
#include "plugin_harness.h"

#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

enum { HILL, LINEAR, EXPSPRING, ROUNDED, POINT, N_PLUGINS };

static harness_plugin plugins[N_PLUGINS] = {
    [HILL] = {"hill_muscle", NULL, NULL},
    [LINEAR] = {"linear_motor", NULL, NULL},
    [EXPSPRING] = {"exponential_spring", NULL, NULL},
    [ROUNDED] = {"rounded_latch", NULL, NULL},
    [POINT] = {"point_mass", NULL, NULL},
};

#define RTOL 1e-13

/* ------------------------------------------------------------------ */
/* hill_muscle (model.md §6.1)                                          */
/* ------------------------------------------------------------------ */

/* Table A1 muscle. */
#define HILL_TABLE_A1                                                                              \
    {"F_max", 20.0}, {"v_max", 5.0}, {"L_opt", 0.010}, { "r_act", 200.0 }

/* F_max exp(-|((L_i - x)/L_o)^b - 1)/s|^a), the isometric, fully active
 * muscle (Appendix A, Table A1). */
static double hill_isometric(double f_max, double l_i, double l_o, double x)
{
    double l = (l_i - x) / l_o;
    return f_max * exp(-pow(fabs((pow(l, -2.89) - 1.0) / -0.75), 2.08));
}

static double hill(const lamsa_instance *m, double t, double x, double xdot)
{
    return component(HILL)->motor->force(m, t, x, xdot, NULL);
}

static void test_hill_force_length(void **state)
{
    (void)state;
    const named_value set[] = {HILL_TABLE_A1, END_VALUES};
    lamsa_instance *m = make(HILL, set);
    /* L_initial absent: L_initial = L_opt, optimum at x = 0. */
    expect_close(hill(m, INFINITY, 0.0, 0.0), 20.0, RTOL);
    const double xs[] = {0.001, 0.0025, -0.001, -0.0025, 0.0001};
    for (size_t i = 0; i < sizeof xs / sizeof xs[0]; i++)
        expect_close(hill(m, INFINITY, xs[i], 0.0), hill_isometric(20.0, 0.010, 0.010, xs[i]),
                     RTOL);
    /* The force falls on both sides of the optimum. */
    assert_true(hill(m, INFINITY, 0.002, 0.0) < hill(m, INFINITY, 0.001, 0.0));
    assert_true(hill(m, INFINITY, -0.002, 0.0) < hill(m, INFINITY, -0.001, 0.0));

    /* Window edges x = L_i - 0.7 L_o (L = 0.7) and x = L_i - 1.3 L_o
     * (L = 1.3): inside inclusive, zero just beyond. */
    double short_edge = 0.010 - 0.7 * 0.010, long_edge = 0.010 - 1.3 * 0.010;
    expect_close(component(HILL)->motor->range(m), short_edge, RTOL);
    expect_close(hill(m, INFINITY, short_edge, 0.0), hill_isometric(20.0, 0.010, 0.010, short_edge),
                 RTOL);
    expect_close(hill(m, INFINITY, short_edge, 0.0),
                 20.0 * exp(-pow(fabs((pow(0.7, -2.89) - 1.0) / 0.75), 2.08)), 1e-12);
    assert_true(hill(m, INFINITY, short_edge, 0.0) > 0.0);
    assert_true(hill(m, INFINITY, nextafter(short_edge, 1.0), 0.0) == 0.0);
    assert_true(hill(m, INFINITY, 0.004, 0.0) == 0.0);
    expect_close(hill(m, INFINITY, long_edge, 0.0),
                 20.0 * exp(-pow(fabs((pow(1.3, -2.89) - 1.0) / 0.75), 2.08)), 1e-12);
    assert_true(hill(m, INFINITY, long_edge, 0.0) > 0.0);
    assert_true(hill(m, INFINITY, nextafter(long_edge, -1.0), 0.0) == 0.0);
    assert_true(hill(m, INFINITY, -0.01, 0.0) == 0.0);
    destroy(HILL, m);

    /* Explicit L_initial shifts the curve: optimum at x = L_i - L_o. */
    const named_value longer[] = {HILL_TABLE_A1, {"L_initial", 0.012}, END_VALUES};
    m = make(HILL, longer);
    expect_close(hill(m, INFINITY, 0.002, 0.0), 20.0, 1e-12);
    expect_close(hill(m, INFINITY, 0.0, 0.0), hill_isometric(20.0, 0.012, 0.010, 0.0), RTOL);
    expect_close(component(HILL)->motor->range(m), 0.012 - 0.007, RTOL);
    destroy(HILL, m);

    /* L_initial < 0.7 L_opt: range ≤ 0 is returned as is. */
    const named_value too_short[] = {HILL_TABLE_A1, {"L_initial", 0.006}, END_VALUES};
    m = make(HILL, too_short);
    expect_close(component(HILL)->motor->range(m), 0.006 - 0.007, 1e-12);
    assert_true(component(HILL)->motor->range(m) < 0.0);
    assert_true(hill(m, INFINITY, 0.0, 0.0) == 0.0); /* L = 0.6 */
    destroy(HILL, m);

    /* Other shape parameters. */
    const named_value shape[] = {HILL_TABLE_A1, {"a_L", 1.5}, {"b_L", 2.0}, {"s", 0.5}, END_VALUES};
    m = make(HILL, shape);
    double l = (0.010 - 0.001) / 0.010;
    expect_close(hill(m, INFINITY, 0.001, 0.0), 20.0 * exp(-pow(fabs((l * l - 1.0) / 0.5), 1.5)),
                 RTOL);
    destroy(HILL, m);
}

static void test_hill_force_velocity(void **state)
{
    (void)state;
    const named_value set[] = {HILL_TABLE_A1, END_VALUES};
    lamsa_instance *m = make(HILL, set);
    double f0 = hill_isometric(20.0, 0.010, 0.010, 0.001);
    /* (1 - |v|/v_max)/(1 + 4|v|/v_max), v_max = 5 m/s. */
    expect_close(hill(m, INFINITY, 0.001, 1.0), f0 * 0.8 / 1.8, RTOL);
    expect_close(hill(m, INFINITY, 0.001, -1.0), f0 * 0.8 / 1.8, RTOL);
    expect_close(hill(m, INFINITY, 0.001, 2.5), f0 * 0.5 / 3.0, RTOL);
    assert_true(hill(m, INFINITY, 0.001, 5.0) == 0.0);
    assert_true(hill(m, INFINITY, 0.001, 7.0) == 0.0); /* clipped, not < 0 */
    assert_true(hill(m, INFINITY, 0.001, -7.0) == 0.0);
    destroy(HILL, m);

    /* v_max = ∞: no force-velocity trade-off at any speed. */
    const named_value act_only[] = {
        {"F_max", 20.0}, {"v_max", INFINITY}, {"L_opt", 0.010}, {"r_act", 200.0}, END_VALUES};
    m = make(HILL, act_only);
    expect_close(hill(m, INFINITY, 0.001, 0.0), f0, RTOL);
    expect_close(hill(m, INFINITY, 0.001, 100.0), f0, RTOL);
    expect_close(hill(m, INFINITY, 0.001, -1e6), f0, RTOL);
    destroy(HILL, m);
}

static void test_hill_activation(void **state)
{
    (void)state;
    const named_value set[] = {HILL_TABLE_A1, END_VALUES};
    lamsa_instance *m = make(HILL, set);
    /* min(r_act t, 1) with r_act = 200/s: ramp over 5 ms. */
    assert_true(hill(m, 0.0, 0.0, 0.0) == 0.0);
    assert_true(hill(m, -1e-3, 0.0, 0.0) == 0.0);
    expect_close(hill(m, 0.001, 0.0, 0.0), 20.0 * 0.2, RTOL);
    expect_close(hill(m, 0.0025, 0.0, 0.0), 20.0 * 0.5, RTOL);
    expect_close(hill(m, 0.005, 0.0, 0.0), 20.0, RTOL);
    expect_close(hill(m, 0.02, 0.0, 0.0), 20.0, RTOL);
    expect_close(hill(m, 1e9, 0.0, 0.0), 20.0, RTOL);
    /* Activation, force-length and force-velocity multiply. */
    expect_close(hill(m, 0.0025, 0.001, 1.0),
                 0.5 * hill_isometric(20.0, 0.010, 0.010, 0.001) * 0.8 / 1.8, RTOL);

    /* The ramp's end is the breakpoint t = 1/r_act. */
    double times[4] = {-1.0, -1.0, -1.0, -1.0};
    assert_int_equal(component(HILL)->breakpoints(m, times, 4), 1);
    expect_close(times[0], 1.0 / 200.0, RTOL);
    assert_true(times[1] == -1.0);
    assert_int_equal(component(HILL)->breakpoints(m, NULL, 0), 1);
    destroy(HILL, m);

    /* r_act = ∞: fully active from t = 0, no breakpoint. */
    const named_value fv_only[] = {
        {"F_max", 20.0}, {"v_max", 5.0}, {"L_opt", 0.010}, {"r_act", INFINITY}, END_VALUES};
    m = make(HILL, fv_only);
    expect_close(hill(m, 0.0, 0.0, 0.0), 20.0, RTOL);
    expect_close(hill(m, 1e-6, 0.0, 0.0), 20.0, RTOL);
    expect_close(hill(m, INFINITY, 0.0, 0.0), 20.0, RTOL);
    assert_int_equal(component(HILL)->breakpoints(m, times, 4), 0);
    destroy(HILL, m);
}

static void test_hill_domain_and_create(void **state)
{
    (void)state;
    const named_value set[] = {HILL_TABLE_A1, END_VALUES};
    lamsa_instance *m = make(HILL, set);
    expect_nan(hill(m, NAN, 0.0, 0.0));
    expect_nan(hill(m, INFINITY, NAN, 0.0));
    expect_nan(hill(m, INFINITY, 0.0, NAN));
    expect_nan(hill(m, INFINITY, INFINITY, 0.0));
    expect_nan(hill(m, INFINITY, 0.0, -INFINITY));
    destroy(HILL, m);

    const named_value flat[] = {HILL_TABLE_A1, {"s", 0.0}, END_VALUES};
    expect_rejected(HILL, flat, "s");
}

/* ------------------------------------------------------------------ */
/* linear_motor (model.md §6.1)                                         */
/* ------------------------------------------------------------------ */

/* Table A1 unlatching motor. */
#define LINEAR_TABLE_A1                                                                            \
    {"F_max", 0.25}, {"v_max", 1.0}, { "range", 0.005 }

static double linear(const lamsa_instance *m, double t, double x, double xdot)
{
    return component(LINEAR)->motor->force(m, t, x, xdot, NULL);
}

static void test_linear_motor(void **state)
{
    (void)state;
    const named_value set[] = {LINEAR_TABLE_A1, END_VALUES};
    lamsa_instance *m = make(LINEAR, set);
    /* F_max (1 - ẋ/v_max) inside the range, independent of t. */
    expect_close(linear(m, 0.0, 0.0, 0.0), 0.25, RTOL);
    expect_close(linear(m, 0.01, 0.002, 0.3), 0.25 * 0.7, RTOL);
    expect_close(linear(m, INFINITY, 0.002, 0.3), 0.25 * 0.7, RTOL);
    expect_close(linear(m, 0.0, 0.002, -0.5), 0.25 * 1.5, RTOL);
    /* |x| = range is inside; beyond it, nothing. */
    expect_close(linear(m, 0.0, 0.005, 0.0), 0.25, RTOL);
    expect_close(linear(m, 0.0, -0.005, 0.0), 0.25, RTOL);
    assert_true(linear(m, 0.0, nextafter(0.005, 1.0), 0.0) == 0.0);
    assert_true(linear(m, 0.0, nextafter(-0.005, -1.0), 0.0) == 0.0);
    assert_true(linear(m, 0.0, 0.01, 0.0) == 0.0);
    expect_close(component(LINEAR)->motor->range(m), 0.005, 0.0);
    /* Faster than v_max: clipped at 0 without braking. */
    assert_true(linear(m, 0.0, 0.002, 1.0) == 0.0);
    assert_true(linear(m, 0.0, 0.002, 1.5) == 0.0);
    expect_nan(linear(m, 0.0, NAN, 0.0));
    expect_nan(linear(m, 0.0, 0.0, INFINITY));
    destroy(LINEAR, m);

    /* Braking: the same line continues below 0, but not outside the range. */
    const named_value brake[] = {LINEAR_TABLE_A1, {"braking", 1.0}, END_VALUES};
    m = make(LINEAR, brake);
    expect_close(linear(m, 0.0, 0.002, 0.3), 0.25 * 0.7, RTOL);
    expect_close(linear(m, 0.0, 0.002, 1.5), 0.25 * -0.5, RTOL);
    expect_close(linear(m, 0.0, 0.005, 3.0), 0.25 * -2.0, RTOL);
    assert_true(linear(m, 0.0, 0.006, 3.0) == 0.0);
    destroy(LINEAR, m);

    /* Voltage fraction Vf scales stall force and no-load speed:
     * Vf F_max (1 - ẋ/(Vf v_max)). */
    const named_value half[] = {LINEAR_TABLE_A1, {"voltage_fraction", 0.5}, END_VALUES};
    m = make(LINEAR, half);
    expect_close(linear(m, 0.0, 0.001, 0.0), 0.125, RTOL);
    expect_close(linear(m, 0.0, 0.001, 0.3), 0.125 * (1.0 - 0.6), RTOL);
    assert_true(linear(m, 0.0, 0.001, 0.6) == 0.0);
    destroy(LINEAR, m);
    const named_value half_brake[] = {
        LINEAR_TABLE_A1, {"voltage_fraction", 0.5}, {"braking", 1.0}, END_VALUES};
    m = make(LINEAR, half_brake);
    expect_close(linear(m, 0.0, 0.001, 1.0), 0.125 * (1.0 - 2.0), RTOL);
    destroy(LINEAR, m);

    /* v_max = ∞: constant force over the range (model.md §8's direct case). */
    const named_value constant[] = {{"F_max", 2.0},
                                    {"v_max", INFINITY},
                                    {"range", 0.003},
                                    {"voltage_fraction", 0.8},
                                    END_VALUES};
    m = make(LINEAR, constant);
    expect_close(linear(m, 0.0, 0.0, 0.0), 1.6, RTOL);
    expect_close(linear(m, 0.0, 0.002, 1e6), 1.6, RTOL);
    expect_close(linear(m, 0.0, 0.003, 50.0), 1.6, RTOL);
    assert_true(linear(m, 0.0, 0.0031, 0.0) == 0.0);
    destroy(LINEAR, m);
}

/* ------------------------------------------------------------------ */
/* exponential_spring (model.md §6.2)                                   */
/* ------------------------------------------------------------------ */

/* Table A1 spring. */
#define SPRING_TABLE_A1                                                                            \
    {"k0", 2000.0}, {"l_c", 0.010}, {"F_max", 20.0}, { "mass", 2.0e-5 }

static double spring(const lamsa_instance *s, double y)
{
    return component(EXPSPRING)->spring->force(s, INFINITY, y, 0.0, NULL);
}

static void test_exponential_spring(void **state)
{
    (void)state;
    const named_value set[] = {SPRING_TABLE_A1, END_VALUES};
    lamsa_instance *s = make(EXPSPRING, set);
    const lamsa_spring_api *api = component(EXPSPRING)->spring;
    /* l_c k0 (e^(-y/l_c) - 1), with l_c k0 = 20 N. */
    assert_true(spring(s, 0.0) == 0.0);
    expect_close(spring(s, -0.002), 20.0 * (exp(0.2) - 1.0), 1e-12);
    expect_close(spring(s, -0.005), 20.0 * (exp(0.5) - 1.0), 1e-12);
    expect_close(spring(s, 0.003), 20.0 * (exp(-0.3) - 1.0), 1e-12);
    assert_true(spring(s, 0.003) < 0.0); /* pulls back from y > 0 */
    /* Stiffness k0 at rest, accurate for tiny |y| (series of e^z - 1,
     * z = 1e-7: error below 1e-28 relative). */
    double z = 1e-9 / 0.010;
    expect_close(spring(s, -1e-9), 20.0 * (z + z * z / 2.0 + z * z * z / 6.0), 1e-14);
    /* Independent of t and ẏ. */
    expect_close(api->force(s, 0.0, -0.002, 3.0, NULL), spring(s, -0.002), 0.0);
    /* Saturation: F_max reached at |y| = l_c ln(F_max/(l_c k0) + 1). */
    double range = 0.010 * log(2.0);
    expect_close(api->range(s), range, RTOL);
    expect_close(spring(s, -range), 20.0, 1e-12);
    assert_true(spring(s, -1.5 * range) == 20.0);
    assert_true(spring(s, -1.0) == 20.0);
    assert_true(spring(s, -1e4) == 20.0); /* e^(1e6) overflows, F_max holds */
    expect_close(api->mass(s), 2.0e-5, 0.0);
    expect_nan(spring(s, NAN));
    expect_nan(spring(s, -INFINITY));
    destroy(EXPSPRING, s);

    /* F_max = ∞ (the default): unlimited, infinite range. */
    const named_value unlimited[] = {{"k0", 500.0}, {"l_c", 0.002}, END_VALUES};
    s = make(EXPSPRING, unlimited);
    assert_true(api->range(s) == INFINITY);
    expect_close(spring(s, -0.01), 0.002 * 500.0 * (exp(5.0) - 1.0), 1e-12);
    expect_close(spring(s, -0.1), 0.002 * 500.0 * (exp(50.0) - 1.0), 1e-12);
    assert_true(api->mass(s) == 0.0);
    expect_nan(spring(s, -10.0)); /* e^5000 overflows: not a finite force */
    destroy(EXPSPRING, s);

    /* Another saturation level. */
    const named_value soft[] = {{"k0", 100.0}, {"l_c", 0.05}, {"F_max", 1.0}, END_VALUES};
    s = make(EXPSPRING, soft);
    range = 0.05 * log(1.0 / (0.05 * 100.0) + 1.0);
    expect_close(api->range(s), range, RTOL);
    expect_close(spring(s, -range), 1.0, 1e-12);
    expect_close(spring(s, -0.5 * range), 5.0 * (exp(0.5 * range / 0.05) - 1.0), 1e-12);
    destroy(EXPSPRING, s);
}

/* ------------------------------------------------------------------ */
/* rounded_latch (model.md §6.3)                                        */
/* ------------------------------------------------------------------ */

#define R_A1 2.0e-4

/* The circle at u = R - d, 0 < d ≤ R, from R² - u² = d(2R - d):
 * y_L = R - sqrt(R² - u²), y_L' = u/sqrt(R² - u²),
 * y_L'' = R²/(R² - u²)^(3/2). */
static lamsa_latch_geometry circle_at_gap(double r, double d)
{
    double u = r - d, w = d * (2.0 * r - d);
    return (lamsa_latch_geometry){r - sqrt(w), u / sqrt(w), r * r / pow(w, 1.5)};
}

/* The same at u directly, in model.md's form R(1 - sqrt(1 - u²/R²)). */
static lamsa_latch_geometry circle_at(double r, double u)
{
    double c = sqrt(1.0 - u * u / (r * r));
    return (lamsa_latch_geometry){r * (1.0 - c), (u / r) / c, 1.0 / (r * c * c * c)};
}

/* The latch's geometry at x, on the surface. */
static void expect_circle(const lamsa_instance *l, double x, lamsa_latch_geometry c, double rtol)
{
    expect_geometry(ROUNDED, l, x, c, rtol);
}

static void test_rounded_latch_geometry(void **state)
{
    (void)state;
    const named_value set[] = {{"radius", R_A1}, {"mass", 0.003}, END_VALUES};
    lamsa_instance *l = make(ROUNDED, set);
    /* Start of the curve: flat, curvature 1/R. */
    expect_circle(l, 0.0, (lamsa_latch_geometry){0.0, 0.0, 1.0 / R_A1}, RTOL);
    /* Interior points. */
    const double fractions[] = {0.1, 0.25, 0.5, 0.8, 0.95};
    for (size_t i = 0; i < sizeof fractions / sizeof fractions[0]; i++)
        expect_circle(l, fractions[i] * R_A1, circle_at(R_A1, fractions[i] * R_A1), 1e-12);
    /* At u = R/2: y_L = R(1 - √3/2), y_L' = 1/√3, y_L'' = (2/√3)³/R. */
    expect_circle(l, 0.5 * R_A1,
                  (lamsa_latch_geometry){R_A1 * (1.0 - sqrt(3.0) / 2.0), 1.0 / sqrt(3.0),
                                         pow(2.0 / sqrt(3.0), 3.0) / R_A1},
                  1e-12);
    /* Near the vertical edge u → R the slope diverges as sqrt(R/2d). */
    const double gaps[] = {1e-3, 1e-6, 1e-9, 1e-12};
    for (size_t i = 0; i < sizeof gaps / sizeof gaps[0]; i++) {
        double u = R_A1 - gaps[i] * R_A1;
        double d = R_A1 - u; /* exact (Sterbenz) */
        expect_circle(l, u, circle_at_gap(R_A1, d), 1e-12);
    }
    lamsa_latch_geometry g = latch_at(ROUNDED, l, nextafter(R_A1, 0.0), 0);
    assert_true(isfinite(g.slope) && g.slope > 1e7);
    expect_close(g.height, R_A1, 1e-7);
    /* At and beyond the edge, and for non-finite x: off the surface. */
    expect_off_surface(ROUNDED, l, R_A1);
    expect_off_surface(ROUNDED, l, 1.5 * R_A1);
    expect_off_surface(ROUNDED, l, NAN);
    expect_off_surface(ROUNDED, l, INFINITY);
    expect_off_surface(ROUNDED, l, -INFINITY);
    /* Behind the curve (x < runway = 0): flat. */
    g = latch_at(ROUNDED, l, -1e-3, 0);
    assert_true(g.height == 0.0 && g.slope == 0.0 && g.curvature == 0.0);
    destroy(ROUNDED, l);
}

static void test_rounded_latch_runway(void **state)
{
    (void)state;
    /* A flat runway of R/2: u = x - R/2. */
    const double runway = 0.5 * R_A1;
    const named_value flat[] = {{"radius", R_A1}, {"mass", 0.003}, {"runway", runway}, END_VALUES};
    lamsa_instance *l = make(ROUNDED, flat);
    lamsa_latch_geometry g = latch_at(ROUNDED, l, 0.0, 0);
    assert_true(g.height == 0.0 && g.slope == 0.0 && g.curvature == 0.0);
    g = latch_at(ROUNDED, l, 0.3 * R_A1, 0);
    assert_true(g.height == 0.0 && g.slope == 0.0 && g.curvature == 0.0);
    expect_circle(l, runway, (lamsa_latch_geometry){0.0, 0.0, 1.0 / R_A1}, RTOL);
    expect_circle(l, runway + 0.6 * R_A1, circle_at(R_A1, 0.6 * R_A1), 1e-12);
    double u = nextafter(R_A1 + runway, 0.0) - runway;
    expect_circle(l, runway + u, circle_at_gap(R_A1, R_A1 - u), 1e-9);
    expect_off_surface(ROUNDED, l, R_A1 + runway);
    destroy(ROUNDED, l);

    /* A negative runway starts on the curve: u = x + 0.6 R, a sloped latch
     * at x = 0 with y_L'(0) = 0.6/0.8 = 0.75. */
    const named_value steep[] = {
        {"radius", R_A1}, {"mass", 0.003}, {"runway", -0.6 * R_A1}, END_VALUES};
    l = make(ROUNDED, steep);
    expect_circle(l, 0.0, circle_at(R_A1, 0.6 * R_A1), 1e-12);
    g = latch_at(ROUNDED, l, 0.0, 0);
    expect_close(g.slope, 0.75, 1e-12);
    expect_close(g.height, 0.2 * R_A1, 1e-12);
    expect_circle(l, 0.2 * R_A1, circle_at(R_A1, 0.8 * R_A1), 1e-12);
    /* Flat again behind the start of the curve, x < -0.6 R. */
    g = latch_at(ROUNDED, l, -0.7 * R_A1, 0);
    assert_true(g.height == 0.0 && g.slope == 0.0 && g.curvature == 0.0);
    expect_off_surface(ROUNDED, l, 0.4 * R_A1 + 1e-12);
    destroy(ROUNDED, l);
}

static void test_rounded_latch_properties(void **state)
{
    (void)state;
    const named_value set[] = {{"radius", R_A1},
                               {"mass", 0.003},
                               {"mu", 0.2},
                               {"v0", 0.5},
                               {"min_latching_dist", 1e-4},
                               {"max_latching_dist", 2e-3},
                               {"runway", -0.25 * R_A1},
                               END_VALUES};
    lamsa_instance *l = make(ROUNDED, set);
    lamsa_latch_properties p = latch_properties(ROUNDED, l);
    assert_int_equal(p.struct_size, sizeof p);
    expect_latch_values(&p, 0.003, 0.2, 0.5, 1e-4, 2e-3);
    expect_close(p.max_width, 0.75 * R_A1, RTOL); /* R + runway */

    /* A host with a shorter struct: only what fits is written. */
    lamsa_latch_properties q;
    memset(&q, 0, sizeof q);
    q.max_width = -7.0;
    q.max_latching_dist = -7.0;
    q.struct_size = (uint32_t)offsetof(lamsa_latch_properties, max_latching_dist);
    component(ROUNDED)->latch->properties(l, &q);
    assert_true(q.mass == 0.003 && q.mu == 0.2 && q.v0 == 0.5);
    assert_true(q.min_latching_dist == 1e-4);
    assert_true(q.max_latching_dist == -7.0);
    assert_true(q.max_width == -7.0);
    destroy(ROUNDED, l);

    /* Defaults: frictionless, at rest, latching anywhere, max_width = R. */
    const named_value plain[] = {{"radius", R_A1}, {"mass", 0.003}, END_VALUES};
    l = make(ROUNDED, plain);
    p = latch_properties(ROUNDED, l);
    assert_true(p.mu == 0.0 && p.v0 == 0.0 && p.min_latching_dist == 0.0);
    assert_true(p.max_latching_dist == INFINITY);
    expect_close(p.max_width, R_A1, 0.0);
    destroy(ROUNDED, l);
}

static void test_rounded_latch_position_at_rise(void **state)
{
    (void)state;
    double (*at_rise)(const lamsa_instance *, double) = component(ROUNDED)->latch->position_at_rise;
    const named_value plain[] = {{"radius", R_A1}, {"mass", 0.003}, END_VALUES};
    lamsa_instance *l = make(ROUNDED, plain);
    /* y_L(u) = h ⇔ u = sqrt(h (2R - h)). */
    expect_close(at_rise(l, 0.0), 0.0, 0.0);
    expect_close(at_rise(l, R_A1 * (1.0 - sqrt(0.75))), 0.5 * R_A1, 1e-12);
    expect_close(at_rise(l, 0.4 * R_A1), 0.8 * R_A1, 1e-12); /* 3-4-5 */
    expect_close(at_rise(l, R_A1), R_A1, RTOL);              /* the edge */
    expect_close(at_rise(l, 1e-12 * R_A1), R_A1 * sqrt(2e-12 - 1e-24), 1e-9);
    /* Round trip on the steep part. */
    const double rises[] = {0.5 * R_A1, 0.9 * R_A1, 0.999 * R_A1};
    for (size_t i = 0; i < sizeof rises / sizeof rises[0]; i++)
        expect_close(rise_at(ROUNDED, l, at_rise(l, rises[i])), rises[i], 1e-12);
    expect_nan(at_rise(l, -1e-9));
    expect_nan(at_rise(l, 1.01 * R_A1));
    expect_nan(at_rise(l, NAN));
    expect_nan(at_rise(l, INFINITY));
    destroy(ROUNDED, l);

    /* Positive runway: the rise starts at its end. */
    const named_value flat[] = {
        {"radius", R_A1}, {"mass", 0.003}, {"runway", 0.3 * R_A1}, END_VALUES};
    l = make(ROUNDED, flat);
    expect_close(at_rise(l, 0.0), 0.3 * R_A1, RTOL);
    expect_close(at_rise(l, 0.4 * R_A1), 1.1 * R_A1, 1e-12);
    destroy(ROUNDED, l);

    /* Negative runway: y_L(0) = 0.2 R already (u0 = 0.6 R); rising a further
     * 0.2 R reaches u = 0.8 R, x = 0.2 R; 0.79 R, u = R sqrt(0.99·1.01);
     * beyond 0.8 R, above the edge. */
    const named_value steep[] = {
        {"radius", R_A1}, {"mass", 0.003}, {"runway", -0.6 * R_A1}, END_VALUES};
    l = make(ROUNDED, steep);
    assert_true(fabs(at_rise(l, 0.0)) < 1e-15);
    expect_close(at_rise(l, 0.2 * R_A1), 0.2 * R_A1, 1e-11);
    expect_close(at_rise(l, 0.79 * R_A1), R_A1 * (sqrt(0.99 * 1.01) - 0.6), 1e-11);
    expect_close(rise_at(ROUNDED, l, at_rise(l, 0.7 * R_A1)), 0.7 * R_A1, 1e-12);
    expect_nan(at_rise(l, 0.81 * R_A1));
    destroy(ROUNDED, l);
}

static void test_rounded_latch_create(void **state)
{
    (void)state;
    const named_value off_edge[] = {
        {"radius", R_A1}, {"mass", 0.003}, {"runway", -R_A1}, END_VALUES};
    expect_rejected(ROUNDED, off_edge, "runway");
    const named_value far_off[] = {
        {"radius", R_A1}, {"mass", 0.003}, {"runway", -3.0 * R_A1}, END_VALUES};
    expect_rejected(ROUNDED, far_off, "runway");
    const named_value crossed[] = {{"radius", R_A1},
                                   {"mass", 0.003},
                                   {"min_latching_dist", 2e-3},
                                   {"max_latching_dist", 1e-3},
                                   END_VALUES};
    expect_rejected(ROUNDED, crossed, "min_latching_dist");

    /* Just inside the edge, a long flat runway, and equal distances are
     * consistent. */
    const named_value nearly[] = {
        {"radius", R_A1}, {"mass", 0.003}, {"runway", -0.999 * R_A1}, END_VALUES};
    destroy(ROUNDED, make(ROUNDED, nearly));
    const named_value long_runway[] = {
        {"radius", R_A1}, {"mass", 0.003}, {"runway", 5.0 * R_A1}, END_VALUES};
    destroy(ROUNDED, make(ROUNDED, long_runway));
    const named_value equal[] = {{"radius", R_A1},
                                 {"mass", 0.003},
                                 {"min_latching_dist", 1e-3},
                                 {"max_latching_dist", 1e-3},
                                 END_VALUES};
    destroy(ROUNDED, make(ROUNDED, equal));
}

/* ------------------------------------------------------------------ */
/* point_mass (model.md §6.4)                                           */
/* ------------------------------------------------------------------ */

static void test_point_mass(void **state)
{
    (void)state;
    const lamsa_load_api *api = component(POINT)->load;
    const named_value plain[] = {{"mass", 0.01}, END_VALUES};
    lamsa_instance *p = make(POINT, plain);
    expect_close(api->effective_mass(p, 0.0), 0.01, RTOL);
    expect_close(api->effective_mass(p, -0.005), 0.01, RTOL);
    assert_true(api->ema(p) == 1.0);
    destroy(POINT, p);

    /* EMA = 2 with a lever: m/EMA² + m_rod((1 + 1/2)² + 3(1/2 - 1)²)/12
     * = 0.0025 + 0.004·3/12 = 0.0035 kg. */
    const named_value lever[] = {{"mass", 0.01}, {"lever_mass", 0.004}, {"EMA", 2.0}, END_VALUES};
    p = make(POINT, lever);
    expect_close(api->effective_mass(p, 0.0), 0.0035, 1e-14);
    expect_close(api->effective_mass(p, -0.003), 0.0035, 1e-14);
    assert_true(api->ema(p) == 2.0);
    destroy(POINT, p);

    /* EMA = 1: a rod pivoting at one end, force at the other: m_rod/3. */
    const named_value rod[] = {{"mass", 0.01}, {"lever_mass", 0.006}, END_VALUES};
    p = make(POINT, rod);
    expect_close(api->effective_mass(p, 0.0), 0.01 + 0.006 / 3.0, 1e-14);
    destroy(POINT, p);

    /* EMA = 0.25, in the paper's B.5 form: m_rod((1+1/EMA)²/12 +
     * (1-1/EMA)²/4) = m_rod(25/12 + 9/4), plus m_end·16. */
    const named_value small[] = {{"mass", 0.002}, {"lever_mass", 0.003}, {"EMA", 0.25}, END_VALUES};
    p = make(POINT, small);
    expect_close(api->effective_mass(p, 0.0), 0.002 * 16.0 + 0.003 * (25.0 / 12.0 + 9.0 / 4.0),
                 1e-14);
    assert_true(api->ema(p) == 0.25);
    destroy(POINT, p);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_hill_force_length),
        cmocka_unit_test(test_hill_force_velocity),
        cmocka_unit_test(test_hill_activation),
        cmocka_unit_test(test_hill_domain_and_create),
        cmocka_unit_test(test_linear_motor),
        cmocka_unit_test(test_exponential_spring),
        cmocka_unit_test(test_rounded_latch_geometry),
        cmocka_unit_test(test_rounded_latch_runway),
        cmocka_unit_test(test_rounded_latch_properties),
        cmocka_unit_test(test_rounded_latch_position_at_rise),
        cmocka_unit_test(test_rounded_latch_create),
        cmocka_unit_test(test_point_mass),
    };
    harness_use(plugins, N_PLUGINS);
    return cmocka_run_group_tests_name("plugins", tests, harness_setup, harness_teardown);
}
