/*
 * test_motors_loads.c — unit tests of the motors and loads of the complete
 * library: two_part_muscle, deactivating_motor, rotating_mass
 * (and point_mass, for the rotating mass's small-angle limit).
 *
 * Each plugin is loaded as the host would load it and created through a
 * fake host table (plugin_harness.h), and every function is checked against
 * closed forms of model.md §6.1 / §6.4 and docs/rotating-mass.md written out again
 * here, and where possible against a second, independent route (finite
 * differences of the kinetic energy and of θ(t), the balance of eq. 2).
 */
#include "plugin_harness.h"

#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

enum { TWO_PART, DEACT, ROTATING, POINT, N_PLUGINS };

static harness_plugin plugins[N_PLUGINS] = {
    [TWO_PART] = {"two_part_muscle", NULL, NULL},
    [DEACT] = {"deactivating_motor", NULL, NULL},
    [ROTATING] = {"rotating_mass", NULL, NULL},
    [POINT] = {"point_mass", NULL, NULL},
};

#define RTOL 1e-13
#define HALF_PI 1.5707963267948966

/* ------------------------------------------------------------------ */
/* two_part_muscle (model.md §6.1), written out again                   */
/* ------------------------------------------------------------------ */

typedef struct muscle_params {
    double f_max, l_opt, l_pee0, l_initial, r_act, dw_des, dw_asc;
} muscle_params;

static const muscle_params MUSCLE = {20.0, 0.010, 0.9, 0.010, 200.0, 0.15, 0.15};

#define MUSCLE_SET(p)                                                                              \
    {"F_max", (p).f_max}, {"l_CEopt", (p).l_opt}, {"L_PEE0", (p).l_pee0},                          \
        {"L_initial", (p).l_initial}, {"r_act", (p).r_act}, {"dW_des", (p).dw_des},                \
    {                                                                                              \
        "dW_asc", (p).dw_asc                                                                       \
    }

static lamsa_instance *make_muscle(muscle_params p)
{
    const named_value set[] = {MUSCLE_SET(p), END_VALUES};
    return make(TWO_PART, set);
}

static double ref_activation(muscle_params p, double t)
{
    if (t == INFINITY || p.r_act == INFINITY) return 1.0;
    double q = p.r_act * t < 1.0 ? p.r_act * t : 1.0;
    return q <= 0.0 ? 0.001 : q;
}

static double ref_isometric(muscle_params p, double l_ce)
{
    double r = l_ce / p.l_opt - 1.0;
    return l_ce >= p.l_opt ? exp(-pow(fabs(r) / p.dw_des, 1.5))
                           : exp(-pow(fabs(r) / p.dw_asc, 3.0));
}

/* F_CE of model.md §6.1 at activation q, CE length l and velocity v. */
static double ref_contractile(muscle_params p, double q, double l, double v)
{
    double fi = ref_isometric(p, l);
    double a_c = 0.25 * (1.0 + 3.0 * q) / 4.0 * (l >= p.l_opt ? fi : 1.0);
    double b_c = 2.25 * (3.0 + 4.0 * q) / 7.0;
    double a = a_c, b = b_c;
    if (v > 0.0) {
        a = -1.5 * q * fi;
        b = q * fi * (1.0 - 1.5) / (q * fi + a_c) * b_c / 2.0;
    }
    return p.f_max * ((q * fi + a) / (1.0 - v / (p.l_opt * b)) - a);
}

static double ref_parallel(muscle_params p, double l)
{
    double k = 2.0 * p.f_max / pow(p.l_opt * (p.dw_des + 1.0 - p.l_pee0), 2.5);
    return l >= p.l_pee0 * p.l_opt ? k * pow(l - p.l_pee0 * p.l_opt, 2.5) : 0.0;
}

static double ref_muscle(muscle_params p, double t, double x, double xdot)
{
    double l = p.l_initial - x, v = -xdot, q = ref_activation(p, t);
    return fmax(ref_contractile(p, q, l, v), 0.0) + fmax(ref_parallel(p, l), 0.0);
}

static double muscle(const lamsa_instance *m, double t, double x, double xdot)
{
    return component(TWO_PART)->motor->force(m, t, x, xdot, NULL);
}

static void test_two_part_isometric(void **state)
{
    (void)state;
    lamsa_instance *m = make_muscle(MUSCLE);
    /* At l_CE = l_CEopt (x = 0): F_max from the CE, plus the PEE stretched
     * by 0.1 l_CEopt: 2 F_max (0.1/0.25)^2.5. */
    expect_close(muscle(m, INFINITY, 0.0, 0.0), 20.0 + 2.0 * 20.0 * pow(0.1 / 0.25, 2.5), RTOL);
    /* Ascending limb (l_CE < l_CEopt, x > 0): ν = 3, dW_asc; the PEE pulls
     * only while l_CE ≥ 0.9 l_CEopt. */
    expect_close(muscle(m, INFINITY, 0.0005, 0.0),
                 20.0 * exp(-pow(0.05 / 0.15, 3.0)) + 2.0 * 20.0 * pow(0.05 / 0.25, 2.5), 1e-12);
    expect_close(muscle(m, INFINITY, 0.002, 0.0), 20.0 * exp(-pow(0.2 / 0.15, 3.0)), 1e-12);
    /* Descending limb (l_CE > l_CEopt, x < 0): ν = 1.5, dW_des.  At
     * l_CE = (1 + dW_des) l_CEopt the PEE pulls exactly 2 F_max (K_PEE's
     * definition) and F_isom = e^-1. */
    expect_close(muscle(m, INFINITY, -0.0015, 0.0), 20.0 * exp(-1.0) + 40.0, 1e-12);
    expect_close(muscle(m, INFINITY, -0.0005, 0.0),
                 20.0 * exp(-pow(0.05 / 0.15, 1.5)) + 2.0 * 20.0 * pow(0.15 / 0.25, 2.5), 1e-12);
    /* Against the written-out model at more points (its model.md form loses
     * about 1e-16 F_max to cancellation: an absolute floor). */
    const double xs[] = {-0.004, -0.002, -1e-4, 1e-4, 0.001, 0.0015, 0.0025, 0.003, 0.004, 0.009};
    for (size_t i = 0; i < sizeof xs / sizeof xs[0]; i++) {
        double ref = ref_muscle(MUSCLE, INFINITY, xs[i], 0.0);
        expect_near(muscle(m, INFINITY, xs[i], 0.0), ref, 1e-12 * ref + 1e-14 * 20.0);
    }
    /* At l_CE = 0.1 l_CEopt, isometric: exactly F_max F_isom. */
    expect_close(muscle(m, INFINITY, 0.009, 0.0), 20.0 * exp(-pow(0.9 / 0.15, 3.0)), 1e-12);
    /* No window: far from the optimum the force is small but not cut. */
    assert_true(muscle(m, INFINITY, 0.0045, 0.0) > 0.0);
    /* range = L_initial - 0.7 l_CEopt: the loading search bound only. */
    expect_close(component(TWO_PART)->motor->range(m), 0.003, 1e-12);
    destroy(TWO_PART, m);

    /* l_CE = L_initial - x [fix]: with L_initial = 1.2 l_CEopt the CE is
     * optimal at x = 0.2 l_CEopt, and at x = 0 it is on the descending
     * limb. */
    muscle_params longer = MUSCLE;
    longer.l_initial = 0.012;
    m = make_muscle(longer);
    double pee_at_opt = 2.0 * 20.0 * pow(0.1 / 0.25, 2.5);
    expect_close(muscle(m, INFINITY, 0.002, 0.0), 20.0 + pee_at_opt, 1e-12);
    expect_close(muscle(m, INFINITY, 0.0, 0.0),
                 20.0 * exp(-pow(0.2 / 0.15, 1.5)) + 2.0 * 20.0 * pow(0.3 / 0.25, 2.5), 1e-12);
    expect_close(component(TWO_PART)->motor->range(m), 0.012 - 0.007, 1e-12);
    destroy(TWO_PART, m);

    /* L_initial < 0.7 l_CEopt: range ≤ 0 is returned as is. */
    muscle_params too_short = MUSCLE;
    too_short.l_initial = 0.006;
    m = make_muscle(too_short);
    assert_true(component(TWO_PART)->motor->range(m) < 0.0);
    expect_close(component(TWO_PART)->motor->range(m), -0.001, 1e-12);
    destroy(TWO_PART, m);
}

static void test_two_part_parallel_element(void **state)
{
    (void)state;
    /* Around the threshold l_CE = L_PEE0 l_CEopt = 9 mm (x = 1 mm), F
     * minus the isometric CE force is the PEE's. */
    lamsa_instance *m = make_muscle(MUSCLE);
    double x0 = 0.001; /* l_CE = 0.9 l_CEopt exactly (in exact arithmetic) */
    double ce_only = 20.0 * exp(-pow(0.1 / 0.15, 3.0));
    /* Just shorter than the PEE's rest length: no PEE force. */
    double shorter = x0 + 1e-9;
    expect_close(muscle(m, INFINITY, shorter, 0.0), 20.0 * ref_isometric(MUSCLE, 0.010 - shorter),
                 1e-12);
    /* Just longer: K_PEE (1e-9)^2.5, tiny but positive. */
    double longer = x0 - 1e-6;
    double k = 2.0 * 20.0 / pow(0.010 * 0.25, 2.5);
    expect_close(muscle(m, INFINITY, longer, 0.0) - 20.0 * ref_isometric(MUSCLE, 0.010 - longer),
                 k * pow(1e-6, 2.5), 1e-6);
    expect_close(muscle(m, INFINITY, x0, 0.0), ce_only, 1e-9);
    /* Continuous through the threshold: only the CE's force on either
     * side. */
    expect_close(muscle(m, INFINITY, x0 - 1e-12, 0.0),
                 20.0 * ref_isometric(MUSCLE, 0.010 - (x0 - 1e-12)), 1e-12);
    expect_close(muscle(m, INFINITY, x0 + 1e-12, 0.0),
                 20.0 * ref_isometric(MUSCLE, 0.010 - (x0 + 1e-12)), 1e-12);
    destroy(TWO_PART, m);

    /* Another PEE rest length and width: K_PEE = 2 F_max/(l (dW_des + 1 -
     * L_PEE0))^2.5. */
    muscle_params p = {5.0, 0.02, 0.95, 0.024, 100.0, 0.3, 0.4};
    m = make_muscle(p);
    double k2 = 2.0 * 5.0 / pow(0.02 * (0.3 + 1.0 - 0.95), 2.5);
    double l = 0.024 - 0.001; /* x = 1 mm */
    expect_close(muscle(m, INFINITY, 0.001, 0.0),
                 5.0 * exp(-pow((l / 0.02 - 1.0) / 0.3, 1.5)) + k2 * pow(l - 0.95 * 0.02, 2.5),
                 1e-12);
    /* At (1 + dW_des) l_CEopt = 26 mm (x = -2 mm): 2 F_max + F_max/e. */
    expect_close(muscle(m, INFINITY, -0.002, 0.0), 10.0 + 5.0 * exp(-1.0), 1e-12);
    destroy(TWO_PART, m);
}

static void test_two_part_concentric(void **state)
{
    (void)state;
    lamsa_instance *m = make_muscle(MUSCLE);
    /* Shortening (ẋ > 0, v_CE < 0), full activation, l_CE = 0.95 l_CEopt
     * (ascending: A_rel = 0.25), B_rel = 2.25:
     * F_CE = F_max [(F_isom + 0.25)/(1 + ẋ/(l 2.25)) - 0.25]. */
    double x = 0.0005, fi = exp(-pow(0.05 / 0.15, 3.0));
    double pee = 2.0 * 20.0 * pow(0.05 / 0.25, 2.5);
    const double speeds[] = {1e-4, 0.005, 0.01, 0.02};
    for (size_t i = 0; i < sizeof speeds / sizeof speeds[0]; i++) {
        double v = speeds[i];
        double ce = 20.0 * ((fi + 0.25) / (1.0 + v / (0.010 * 2.25)) - 0.25);
        expect_close(muscle(m, INFINITY, x, v), ce + pee, 1e-12);
    }
    /* Descending limb (l_CE = 1.05 l_CEopt): A_rel = 0.25 F_isom. */
    x = -0.0005;
    fi = exp(-pow(0.05 / 0.15, 1.5));
    pee = 2.0 * 20.0 * pow(0.15 / 0.25, 2.5);
    double v = 0.01;
    double ce = 20.0 * ((fi + 0.25 * fi) / (1.0 + v / (0.010 * 2.25)) - 0.25 * fi);
    expect_close(muscle(m, INFINITY, x, v), ce + pee, 1e-12);
    /* Max shortening speed: F_CE = 0 at ẋ = l B_rel q F_isom/A_rel; beyond,
     * the CE is clipped at 0 and only the PEE is left (here slack). */
    x = 0.002; /* l_CE = 0.8 l_CEopt: PEE slack */
    fi = exp(-pow(0.2 / 0.15, 3.0));
    double v_zero = 0.010 * 2.25 * fi / 0.25;
    expect_near(muscle(m, INFINITY, x, v_zero), 0.0, 1e-12);
    assert_true(muscle(m, INFINITY, x, 0.999 * v_zero) > 0.0);
    assert_true(muscle(m, INFINITY, x, 1.001 * v_zero) == 0.0);
    assert_true(muscle(m, INFINITY, x, 1.0) == 0.0);
    /* Partial activation changes A_rel and B_rel (q = 0.5 at t = 2.5 ms). */
    double q = 0.5, a = 0.25 * (1.0 + 3.0 * q) / 4.0, b = 2.25 * (3.0 + 4.0 * q) / 7.0;
    v = 0.003;
    expect_close(muscle(m, 0.0025, x, v), 20.0 * ((q * fi + a) / (1.0 + v / (0.010 * b)) - a),
                 1e-12);
    /* Against the written-out model on a grid. */
    const double ts[] = {0.0, 1e-4, 0.0025, 0.005, INFINITY};
    const double xs[] = {-0.002, 0.0, 0.0008, 0.002};
    const double vs[] = {0.0, 1e-3, 0.01, 0.05};
    for (size_t i = 0; i < 5; i++)
        for (size_t j = 0; j < 4; j++)
            for (size_t k = 0; k < 4; k++)
                expect_near(muscle(m, ts[i], xs[j], vs[k]), ref_muscle(MUSCLE, ts[i], xs[j], vs[k]),
                            1e-12 * 20.0);
    destroy(TWO_PART, m);
}

static void test_two_part_eccentric(void **state)
{
    (void)state;
    lamsa_instance *m = make_muscle(MUSCLE);
    /* Lengthening (ẋ < 0, v_CE > 0), q = 1, l_CE = 0.95 l_CEopt:
     * A_rel = -1.5 F_isom, B_rel = F_isom (1 - 1.5)/(F_isom + 0.25) ·
     * 2.25/2 (Haeufle et al. 2014). */
    double x = 0.0005, fi = exp(-pow(0.05 / 0.15, 3.0));
    double pee = 2.0 * 20.0 * pow(0.05 / 0.25, 2.5);
    double a = -1.5 * fi, b = fi * -0.5 / (fi + 0.25) * 2.25 / 2.0;
    const double speeds[] = {1e-4, 0.003, 0.01, 0.1};
    for (size_t i = 0; i < sizeof speeds / sizeof speeds[0]; i++) {
        double v = speeds[i];
        double ce = 20.0 * ((fi + a) / (1.0 - v / (0.010 * b)) - a);
        expect_close(muscle(m, INFINITY, x, -v), ce + pee, 1e-12);
        assert_true(ce > 20.0 * fi); /* lengthening resists more */
    }
    /* Continuous at v_CE = 0, the eccentric slope S_ecc = 2 times the
     * concentric one, and the force tends to F_ecc q F_isom F_max. */
    double f0 = muscle(m, INFINITY, x, 0.0), h = 1e-7;
    expect_close(muscle(m, INFINITY, x, -1e-15), f0, 1e-12);
    double slope_ecc = (muscle(m, INFINITY, x, -h) - f0) / h;
    double slope_conc = (f0 - muscle(m, INFINITY, x, h)) / h;
    expect_close(slope_ecc / slope_conc, 2.0, 1e-4);
    expect_close(muscle(m, INFINITY, x, -1e6), 1.5 * 20.0 * fi + pee, 1e-6);
    /* Descending limb, partial activation: A_rel,conc carries F_isom. */
    x = -0.001;
    fi = exp(-pow(0.1 / 0.15, 1.5));
    double q = 0.4, a_c = 0.25 * (1.0 + 3.0 * q) / 4.0 * fi;
    double b_c = 2.25 * (3.0 + 4.0 * q) / 7.0;
    a = -1.5 * q * fi;
    b = q * fi * -0.5 / (q * fi + a_c) * b_c / 2.0;
    double v = 0.004;
    pee = 2.0 * 20.0 * pow(0.2 / 0.25, 2.5);
    expect_close(muscle(m, 0.002, x, -v), 20.0 * ((q * fi + a) / (1.0 - v / (0.010 * b)) - a) + pee,
                 1e-12);
    /* Against the written-out model on a grid. */
    const double ts[] = {0.0, 1e-4, 0.0025, INFINITY};
    const double xs[] = {-0.002, 0.0, 0.0008, 0.002};
    const double vs[] = {-1e-3, -0.01, -0.05, -1.0};
    for (size_t i = 0; i < 4; i++)
        for (size_t j = 0; j < 4; j++)
            for (size_t k = 0; k < 4; k++)
                expect_close(muscle(m, ts[i], xs[j], vs[k]),
                             ref_muscle(MUSCLE, ts[i], xs[j], vs[k]), 1e-12);
    destroy(TWO_PART, m);
}

static void test_two_part_activation(void **state)
{
    (void)state;
    lamsa_instance *m = make_muscle(MUSCLE);
    /* Isometric at l_CE = 0.8 l_CEopt (PEE slack): F = F_max q F_isom. */
    double x = 0.002, fi = exp(-pow(0.2 / 0.15, 3.0));
    /* q = min(r_act t, 1) with r_act = 200/s. */
    expect_close(muscle(m, 0.001, x, 0.0), 20.0 * 0.2 * fi, 1e-12);
    expect_close(muscle(m, 0.0025, x, 0.0), 20.0 * 0.5 * fi, 1e-12);
    expect_close(muscle(m, 0.005, x, 0.0), 20.0 * fi, 1e-12);
    expect_close(muscle(m, 0.5, x, 0.0), 20.0 * fi, 1e-12);
    expect_close(muscle(m, INFINITY, x, 0.0), 20.0 * fi, 1e-12);
    /* q = max(min(r_act t, 1), 0.001) (model.md §6.1): the floor holds until
     * r_act t = 0.001 (t = 5 µs here), so q is continuous at t = 0. */
    expect_close(muscle(m, 0.0, x, 0.0), 20.0 * 0.001 * fi, 1e-12);
    expect_close(muscle(m, -1.0, x, 0.0), 20.0 * 0.001 * fi, 1e-12);
    expect_close(muscle(m, 1e-7, x, 0.0), 20.0 * 0.001 * fi, 1e-12);
    expect_close(muscle(m, 1e-20, x, 0.0), 20.0 * 0.001 * fi, 1e-12);
    expect_close(muscle(m, 1e-5, x, 0.0), 20.0 * 0.002 * fi, 1e-12);
    /* The activation also enters A_rel and B_rel when shortening: q floor
     * 0.001 at t = 0. */
    double q = 0.001, a = 0.25 * (1.0 + 3.0 * q) / 4.0, b = 2.25 * (3.0 + 4.0 * q) / 7.0, v = 1e-5;
    expect_close(muscle(m, 0.0, x, v), 20.0 * ((q * fi + a) / (1.0 + v / (0.010 * b)) - a), 1e-10);
    assert_true(muscle(m, 0.0, x, v) > 0.0);
    /* q leaves its floor at t = 0.001/r_act and the ramp ends at
     * t = 1/r_act: two breakpoints, as many written as fit. */
    double times[3] = {-1.0, -1.0, -1.0};
    assert_int_equal(component(TWO_PART)->breakpoints(m, times, 3), 2);
    expect_close(times[0], 0.001 / 200.0, RTOL);
    expect_close(times[1], 1.0 / 200.0, RTOL);
    assert_true(times[2] == -1.0);
    times[0] = times[1] = -1.0;
    assert_int_equal(component(TWO_PART)->breakpoints(m, times, 1), 2);
    expect_close(times[0], 0.001 / 200.0, RTOL);
    assert_true(times[1] == -1.0);
    assert_int_equal(component(TWO_PART)->breakpoints(m, times, 0), 2);
    destroy(TWO_PART, m);

    /* r_act = ∞: fully active at once, no breakpoint. */
    muscle_params instant = MUSCLE;
    instant.r_act = INFINITY;
    m = make_muscle(instant);
    expect_close(muscle(m, 0.0, x, 0.0), 20.0 * fi, 1e-12);
    expect_close(muscle(m, 1e-9, x, 0.0), 20.0 * fi, 1e-12);
    expect_close(muscle(m, INFINITY, x, 0.0), 20.0 * fi, 1e-12);
    assert_int_equal(component(TWO_PART)->breakpoints(m, times, 2), 0);
    destroy(TWO_PART, m);
}

static void test_two_part_domain_and_create(void **state)
{
    (void)state;
    lamsa_instance *m = make_muscle(MUSCLE);
    expect_nan(muscle(m, INFINITY, NAN, 0.0));
    expect_nan(muscle(m, INFINITY, INFINITY, 0.0));
    expect_nan(muscle(m, INFINITY, 0.0, NAN));
    expect_nan(muscle(m, INFINITY, 0.0, -INFINITY));
    expect_nan(muscle(m, NAN, 0.0, 0.0));
    expect_nan(muscle(m, -INFINITY, 0.0, 0.0));
    /* Never negative, even lengthening fast at a long length. */
    assert_true(muscle(m, 0.001, 0.009, 10.0) >= 0.0);
    assert_true(muscle(m, 0.001, -0.01, -10.0) >= 0.0);
    destroy(TWO_PART, m);

    /* K_PEE needs L_PEE0 < 1 + dW_des. */
    muscle_params bad = MUSCLE;
    bad.l_pee0 = 1.15;
    const named_value equal[] = {MUSCLE_SET(bad), END_VALUES};
    expect_rejected(TWO_PART, equal, "L_PEE0");
    bad.l_pee0 = 2.0;
    const named_value above[] = {MUSCLE_SET(bad), END_VALUES};
    expect_rejected(TWO_PART, above, "L_PEE0");
    bad.l_pee0 = 1.1;
    const named_value below[] = {MUSCLE_SET(bad), END_VALUES};
    destroy(TWO_PART, make(TWO_PART, below));
    /* Only the required parameters: the defaults of model.md §6.1. */
    const named_value minimal[] = {
        {"F_max", 20.0}, {"l_CEopt", 0.010}, {"L_initial", 0.010}, END_VALUES};
    m = make(TWO_PART, minimal);
    expect_close(muscle(m, 0.001, 0.0005, 0.004), ref_muscle(MUSCLE, 0.001, 0.0005, 0.004), 1e-12);
    destroy(TWO_PART, m);
}

/* ------------------------------------------------------------------ */
/* deactivating_motor (model.md §6.1)                                   */
/* ------------------------------------------------------------------ */

/* A loaded state whose host computed F_deact = holding (the closed forms
 * and the root under a law are the host's: test_friction.c). */
static lamsa_loaded_state loaded_state(double holding)
{
    return (lamsa_loaded_state){
        .struct_size = sizeof(lamsa_loaded_state),
        .y0 = -0.002,
        .spring_force = 4.45,
        .latch_slope = 1.0 / sqrt(3.0),
        .mu = 0.2,
        .effective_mass = 0.01,
        .latch_mass = 0.003,
        .holding_force = holding,
    };
}

static double deact(const lamsa_instance *m, double t)
{
    return component(DEACT)->motor->force(m, t, 1e-5, 0.1, NULL);
}

static lamsa_status prepare(int plugin, lamsa_instance *self, const lamsa_loaded_state *s)
{
    memset(&harness_last_errors, 0, sizeof harness_last_errors);
    return component(plugin)->prepare(self, s);
}

static void test_deactivating_hold(void **state)
{
    (void)state;
    const named_value set[] = {{"r_deact", 500.0}, END_VALUES};
    lamsa_instance *m = make(DEACT, set);
    /* Not prepared: the force is undefined. */
    expect_nan(deact(m, 0.0));
    expect_nan(deact(m, 1e-3));
    assert_true(component(DEACT)->motor->range(m) == INFINITY);

    /* F_hold is the host's holding force, pushing the latch in. */
    const double f_hold = -1.7;
    lamsa_loaded_state s = loaded_state(f_hold);
    assert_int_equal(prepare(DEACT, m, &s), LAMSA_STATUS_OK);
    assert_int_equal(harness_last_errors.count, 0);
    assert_true(deact(m, 0.0) == f_hold);
    /* F(t) = F_hold e^(-r_deact t). */
    const double ts[] = {1e-6, 1e-4, 1e-3, 2e-3, 0.01, 0.1};
    for (size_t i = 0; i < sizeof ts / sizeof ts[0]; i++)
        expect_close(deact(m, ts[i]), f_hold * exp(-500.0 * ts[i]), 1e-14);
    expect_close(deact(m, 1.0 / 500.0), f_hold / exp(1.0), 1e-14);
    assert_true(deact(m, INFINITY) == 0.0);       /* fully deactivated */
    expect_close(deact(m, -1e-3), f_hold, 1e-14); /* holds before t = 0 */
    expect_nan(deact(m, NAN));
    expect_nan(component(DEACT)->motor->force(m, 0.0, NAN, 0.0, NULL));
    /* The force does not depend on the latch's x, ẋ. */
    expect_close(component(DEACT)->motor->force(m, 1e-3, 1e-4, 2.0, NULL), f_hold * exp(-0.5),
                 1e-14);

    /* Re-preparing replaces F_hold. */
    s = loaded_state(-7.5);
    assert_int_equal(prepare(DEACT, m, &s), LAMSA_STATUS_OK);
    expect_close(deact(m, 0.002), -7.5 * exp(-1.0), 1e-14);
    destroy(DEACT, m);

    /* Another rate. */
    const named_value slow[] = {{"r_deact", 20.0}, END_VALUES};
    m = make(DEACT, slow);
    s = loaded_state(f_hold);
    assert_int_equal(prepare(DEACT, m, &s), LAMSA_STATUS_OK);
    expect_close(deact(m, 0.05), f_hold * exp(-1.0), 1e-14);
    destroy(DEACT, m);
}

static void test_deactivating_stuck(void **state)
{
    (void)state;
    const named_value set[] = {{"r_deact", 500.0}, END_VALUES};
    lamsa_instance *m = make(DEACT, set);
    /* F_deact ≥ 0: friction alone holds the latch; deactivating cannot
     * release it (model.md §6.1, the reference's inverted test [fix]). */
    const double alone[] = {0.0, -0.0, 1e-300, 3.0};
    for (size_t i = 0; i < sizeof alone / sizeof alone[0]; i++) {
        lamsa_loaded_state s = loaded_state(alone[i]);
        assert_int_equal(prepare(DEACT, m, &s), LAMSA_STATUS_LATCH_STUCK);
        assert_int_equal(harness_last_errors.count, 0);
    }
    /* The least push holds. */
    lamsa_loaded_state s = loaded_state(-1e-300);
    assert_int_equal(prepare(DEACT, m, &s), LAMSA_STATUS_OK);
    assert_true(deact(m, 0.0) == -1e-300);
    /* A non-finite holding force, or a host without one, is an error. */
    const double broken[] = {NAN, INFINITY, -INFINITY};
    for (size_t i = 0; i < sizeof broken / sizeof broken[0]; i++) {
        s = loaded_state(broken[i]);
        assert_int_equal(prepare(DEACT, m, &s), LAMSA_STATUS_ERROR);
        assert_true(harness_last_errors.count >= 1 && strlen(harness_last_errors.message) > 0);
        expect_nan(deact(m, 0.0));
    }
    s = loaded_state(-1.0);
    s.struct_size = offsetof(lamsa_loaded_state, holding_force);
    assert_int_equal(prepare(DEACT, m, &s), LAMSA_STATUS_ERROR);
    expect_nan(deact(m, 0.0));
    destroy(DEACT, m);
}

/* ------------------------------------------------------------------ */
/* rotating_mass (model.md §6.4, docs/rotating-mass.md)                 */
/* ------------------------------------------------------------------ */

typedef struct lever_params {
    double mass, lever_mass, l1, l2, theta0;
} lever_params;

#define LEVER_SET(p)                                                                               \
    {"mass", (p).mass}, {"lever_mass", (p).lever_mass}, {"L1", (p).l1}, {"L2", (p).l2},            \
    {                                                                                              \
        "theta0", (p).theta0                                                                       \
    }

static lamsa_instance *make_lever(lever_params p)
{
    const named_value set[] = {LEVER_SET(p), END_VALUES};
    return make(ROTATING, set);
}

/* I/L1², from I = M L2² + m (L1 + L2)²/12 + m ((L2 - L1)/2)² (Appendix C,
 * eq. B.2), not from the EMA form. */
static double ref_m_int(lever_params p)
{
    double inertia = p.mass * p.l2 * p.l2 + p.lever_mass * (p.l1 + p.l2) * (p.l1 + p.l2) / 12.0 +
                     p.lever_mass * (p.l2 - p.l1) * (p.l2 - p.l1) / 4.0;
    return inertia / (p.l1 * p.l1);
}

/* The lever angle θ at spring coordinate y: sin θ = sin θ0 + y/L1. */
static double ref_theta(lever_params p, double y) { return asin(sin(p.theta0) + y / p.l1); }

static double ref_mass(lever_params p, double y)
{
    double c = cos(ref_theta(p, y));
    return ref_m_int(p) / (c * c);
}

static const lamsa_load_api *lever_api(void) { return component(ROTATING)->load; }

static lamsa_end_kinematics end_at(const lamsa_instance *l, double y, double ydot, double yddot)
{
    lamsa_end_kinematics e = {-1.0, -1.0, -1.0};
    lever_api()->end_kinematics(l, y, ydot, yddot, &e);
    return e;
}

/* The lever geometries the tests sweep. */
static const lever_params LEVERS[] = {
    {0.01, 0.0, 0.004, 0.004, 0.0},     /* EMA 1, no rod               */
    {0.01, 0.0005, 0.004, 0.006, -0.3}, /* EMA 2/3, rod, tilted back   */
    {0.002, 0.003, 0.01, 0.0025, 0.7},  /* EMA 4, heavy rod, tilted    */
    {0.05, 0.01, 0.02, 0.1, -1.2},      /* EMA 0.2, near the edge      */
};
#define N_LEVERS (sizeof LEVERS / sizeof LEVERS[0])

/* Spring coordinates inside each lever's geometry: fractions of the room
 * L1 (1 + sin θ0) behind and L1 (1 - sin θ0) ahead of the rest angle. */
static double y_at(lever_params p, double fraction)
{
    double s0 = sin(p.theta0);
    return fraction < 0 ? fraction * p.l1 * (1.0 + s0) : fraction * p.l1 * (1.0 - s0);
}

static const double FRACTIONS[] = {-0.95, -0.6, -0.25, -1e-3, 0.0, 1e-3, 0.3, 0.8};
#define N_FRACTIONS (sizeof FRACTIONS / sizeof FRACTIONS[0])

static void test_rotating_mass_and_energy(void **state)
{
    (void)state;
    for (size_t i = 0; i < N_LEVERS; i++) {
        lever_params p = LEVERS[i];
        lamsa_instance *l = make_lever(p);
        expect_close(lever_api()->ema(l), p.l1 / p.l2, RTOL);
        /* m_int: the EMA form of Appendix C equals I/L1². */
        double g = p.l2 / p.l1;
        expect_close(p.mass * g * g +
                         p.lever_mass * ((1 + g) * (1 + g) + 3 * (g - 1) * (g - 1)) / 12.0,
                     ref_m_int(p), 1e-14);
        for (size_t k = 0; k < N_FRACTIONS; k++) {
            double y = y_at(p, FRACTIONS[k]);
            /* m(y) = m_int / cos²θ. */
            expect_close(lever_api()->effective_mass(l, y), ref_mass(p, y), 1e-12);
            /* T = ½ I θ̇² with θ̇ = ẏ/(L1 cos θ): computed through I. */
            double ydot = 0.7;
            double inertia = ref_m_int(p) * p.l1 * p.l1;
            double theta_dot = ydot / (p.l1 * cos(ref_theta(p, y)));
            expect_close(lever_api()->kinetic_energy(l, y, ydot),
                         0.5 * inertia * theta_dot * theta_dot, 1e-12);
            expect_close(lever_api()->kinetic_energy(l, y, -ydot),
                         lever_api()->kinetic_energy(l, y, ydot), RTOL);
            assert_true(lever_api()->kinetic_energy(l, y, 0.0) == 0.0);
            /* Consistent with the mass: T = ½ m(y) ẏ². */
            expect_close(lever_api()->kinetic_energy(l, y, ydot),
                         0.5 * lever_api()->effective_mass(l, y) * ydot * ydot, 1e-14);
        }
        /* At the rest angle: m(0) = m_int / cos²θ0. */
        expect_close(lever_api()->effective_mass(l, 0.0),
                     ref_m_int(p) / (cos(p.theta0) * cos(p.theta0)), 1e-13);
        destroy(ROTATING, l);
    }
}

static void test_rotating_geometric_force(void **state)
{
    (void)state;
    for (size_t i = 0; i < N_LEVERS; i++) {
        lever_params p = LEVERS[i];
        lamsa_instance *l = make_lever(p);
        for (size_t k = 0; k < N_FRACTIONS; k++) {
            double y = y_at(p, FRACTIONS[k]), ydot = 1.3;
            double th = ref_theta(p, y), s = sin(th), c = cos(th);
            /* F_geo = -m_int sin θ ẏ² / (L1 cos⁴θ). */
            double f = lever_api()->geometric_force(l, y, ydot);
            expect_near(f, -ref_m_int(p) * s * ydot * ydot / (p.l1 * pow(c, 4)),
                        1e-11 * fabs(ref_m_int(p) * ydot * ydot / (p.l1 * pow(c, 4))));
            /* = -½ m'(y) ẏ², m'(y) from central differences of the
             * kinetic energy, m(y) = 2 T(y, 1). */
            double h = 1e-6 * p.l1 * c * c;
            double dm = (2.0 * lever_api()->kinetic_energy(l, y + h, 1.0) -
                         2.0 * lever_api()->kinetic_energy(l, y - h, 1.0)) /
                        (2.0 * h);
            double scale = ref_m_int(p) / (p.l1 * pow(c, 4)) * ydot * ydot;
            expect_near(f, -0.5 * dm * ydot * ydot, 1e-6 * scale);
            /* Quadratic and even in ẏ. */
            expect_close(lever_api()->geometric_force(l, y, -2.0 * ydot), 4.0 * f, 1e-14);
            assert_true(lever_api()->geometric_force(l, y, 0.0) == 0.0);
        }
        /* At θ = 0 (y = -L1 sin θ0) the lever's inertia is stationary. */
        double y_flat = -p.l1 * sin(p.theta0);
        expect_near(lever_api()->geometric_force(l, y_flat, 2.0), 0.0,
                    1e-12 * ref_m_int(p) * 4.0 / p.l1);
        destroy(ROTATING, l);
    }
}

/* The paper's form (C.4), m_int/cos θ ÿ = F sin α - m_int sin θ ẏ²/(L1
 * cos³ θ) with sin α = cos θ, and ours, m(y) ÿ = F + F_geo, give the same
 * ÿ (docs/rotating-mass.md §3). */
static void test_rotating_matches_appendix_c(void **state)
{
    (void)state;
    for (size_t i = 0; i < N_LEVERS; i++) {
        lever_params p = LEVERS[i];
        lamsa_instance *l = make_lever(p);
        double m_int = ref_m_int(p);
        for (size_t k = 0; k < N_FRACTIONS; k++) {
            double y = y_at(p, FRACTIONS[k]), ydot = -0.9, F = 3.0;
            double th = ref_theta(p, y), s = sin(th), c = cos(th);
            double sin_alpha = sin(HALF_PI - th); /* α = π/2 - θ */
            double paper =
                (F * sin_alpha - m_int * s * ydot * ydot / (p.l1 * c * c * c)) / (m_int / c);
            double ours =
                (F + lever_api()->geometric_force(l, y, ydot)) / lever_api()->effective_mass(l, y);
            expect_close(ours, paper, 1e-11);
            /* ... and the torque balance (C.1) F sin α L1 = I θ̈ (θ̈ sums
             * two terms that nearly cancel near the edge: tolerance on
             * their size). */
            lamsa_end_kinematics e = end_at(l, y, ydot, ours);
            double inertia = m_int * p.l1 * p.l1;
            double centripetal = inertia * fabs(s) * ydot * ydot / (p.l1 * p.l1 * c * c * c);
            expect_near(e.acceleration / p.l2 * inertia, F * sin_alpha * p.l1,
                        1e-13 * (fabs(F * p.l1) + centripetal));
        }
        destroy(ROTATING, l);
    }
}

/* θ(t) of a spring trajectory y(t) = y + ẏ t + ½ ÿ t². */
static double theta_along(lever_params p, double y, double ydot, double yddot, double t)
{
    return ref_theta(p, y + ydot * t + 0.5 * yddot * t * t);
}

static void test_rotating_end_kinematics(void **state)
{
    (void)state;
    for (size_t i = 0; i < N_LEVERS; i++) {
        lever_params p = LEVERS[i];
        lamsa_instance *l = make_lever(p);
        for (size_t k = 0; k < N_FRACTIONS; k++) {
            double y = y_at(p, FRACTIONS[k]), ydot = 0.8, yddot = -250.0;
            double th = ref_theta(p, y), c = cos(th), s = sin(th);
            lamsa_end_kinematics e = end_at(l, y, ydot, yddot);
            /* Arc length L2 (θ - θ0), speed L2 ẏ/(L1 cos θ), tangential
             * acceleration L2 (ÿ/(L1 cos θ) + sin θ ẏ²/(L1² cos³θ)). */
            expect_near(e.displacement, p.l2 * (th - p.theta0),
                        2e-15 * p.l2 * (fabs(th) + fabs(p.theta0) + 1.0) / c);
            expect_close(e.velocity, p.l2 * ydot / (p.l1 * c), 1e-13);
            expect_close(e.acceleration,
                         p.l2 * (yddot / (p.l1 * c) + s * ydot * ydot / (p.l1 * p.l1 * c * c * c)),
                         1e-12);
            /* Independently: differentiate θ(t) numerically. */
            double h = 1e-4 * p.l1 * c / fabs(ydot);
            double tp = theta_along(p, y, ydot, yddot, h), tm = theta_along(p, y, ydot, yddot, -h),
                   t0 = theta_along(p, y, ydot, yddot, 0.0);
            expect_close(e.velocity, p.l2 * (tp - tm) / (2.0 * h), 1e-5);
            double scale =
                p.l2 * (fabs(yddot) / (p.l1 * c) + ydot * ydot / (p.l1 * p.l1 * c * c * c));
            expect_near(e.acceleration, p.l2 * (tp - 2.0 * t0 + tm) / (h * h), 1e-4 * scale);
        }
        /* Zero at rest; the displacement is odd about y = 0 only for
         * θ0 = 0. */
        lamsa_end_kinematics e = end_at(l, 0.0, 0.0, 0.0);
        assert_true(e.displacement == 0.0 && e.velocity == 0.0 && e.acceleration == 0.0);
        /* Loaded (y < 0): the end mass sits behind its rest position. */
        assert_true(end_at(l, y_at(p, -0.5), 0.0, 0.0).displacement < 0.0);
        /* The displacement keeps full relative precision at tiny y. */
        double tiny = 1e-12 * p.l1;
        expect_close(end_at(l, tiny, 0.0, 0.0).displacement, p.l2 * tiny / (p.l1 * cos(p.theta0)),
                     1e-9);
        destroy(ROTATING, l);
    }
}

/* θ0 = 0, |y| ≪ L1: the point_mass of the same EMA (model.md §6.4, §8). */
static void test_rotating_small_angle_limit(void **state)
{
    (void)state;
    const lever_params cases[] = {
        {0.01, 0.0, 0.004, 0.004, 0.0},
        {0.01, 0.004, 0.1, 0.05, 0.0},   /* EMA 2 */
        {0.002, 0.003, 0.025, 0.1, 0.0}, /* EMA 0.25 */
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        lever_params p = cases[i];
        double ema = p.l1 / p.l2;
        const named_value pm[] = {
            {"mass", p.mass}, {"lever_mass", p.lever_mass}, {"EMA", ema}, END_VALUES};
        lamsa_instance *point = make(POINT, pm);
        lamsa_instance *l = make_lever(p);
        double m_point = component(POINT)->load->effective_mass(point, 0.0);
        expect_close(lever_api()->ema(l), component(POINT)->load->ema(point), 1e-15);
        const double eps[] = {1e-8, 1e-6, 1e-4};
        for (size_t k = 0; k < sizeof eps / sizeof eps[0]; k++) {
            double y = -eps[k] * p.l1, ydot = 1.5, yddot = 400.0;
            double rel = 2.0 * eps[k] * eps[k] + 1e-14; /* O((y/L1)²) */
            expect_close(lever_api()->effective_mass(l, y), m_point, rel);
            expect_close(lever_api()->kinetic_energy(l, y, ydot), 0.5 * m_point * ydot * ydot, rel);
            /* F_geo → 0: relative to the inertial force m ÿ. */
            double f_geo = lever_api()->geometric_force(l, y, ydot);
            assert_true(fabs(f_geo) <= 2.0 * eps[k] * m_point * ydot * ydot / p.l1);
            lamsa_end_kinematics e = end_at(l, y, ydot, yddot);
            expect_close(e.displacement, y / ema, rel);
            expect_close(e.velocity, ydot / ema, rel);
            expect_near(e.acceleration, yddot / ema,
                        (rel + eps[k] * ydot * ydot / (p.l1 * yddot)) * fabs(yddot / ema) * 2.0);
        }
        expect_close(lever_api()->effective_mass(l, 0.0), m_point, 1e-14);
        assert_true(lever_api()->geometric_force(l, 0.0, 3.0) == 0.0);
        destroy(ROTATING, l);
        destroy(POINT, point);
    }
}

static void test_rotating_outside_geometry(void **state)
{
    (void)state;
    lever_params p = {0.01, 0.0005, 0.004, 0.006, 0.5};
    lamsa_instance *l = make_lever(p);
    double s0 = sin(0.5);
    /* |sin θ0 + y/L1| ≥ 1: the lever at or past ±90°. */
    const double outside[] = {-p.l1 * (1.0 + s0) * (1.0 + 1e-12),
                              -p.l1 * (1.0 + s0) * 1.01,
                              p.l1 * (1.0 - s0) * (1.0 + 1e-12),
                              p.l1 * (1.0 - s0) + 1e-9,
                              -1.0,
                              1.0,
                              NAN,
                              INFINITY,
                              -INFINITY};
    for (size_t k = 0; k < sizeof outside / sizeof outside[0]; k++) {
        double y = outside[k];
        expect_nan(lever_api()->effective_mass(l, y));
        expect_nan(lever_api()->geometric_force(l, y, 1.0));
        expect_nan(lever_api()->kinetic_energy(l, y, 1.0));
        lamsa_end_kinematics e = end_at(l, y, 1.0, 1.0);
        expect_nan(e.displacement);
        expect_nan(e.velocity);
        expect_nan(e.acceleration);
    }
    /* Just inside: finite (if large). */
    double y_in = nextafter(-p.l1 * (1.0 + s0), 0.0) * (1.0 - 1e-9);
    assert_true(isfinite(lever_api()->effective_mass(l, y_in)));
    /* Non-finite velocities or accelerations. */
    expect_nan(lever_api()->geometric_force(l, 0.0, NAN));
    expect_nan(lever_api()->kinetic_energy(l, 0.0, INFINITY));
    lamsa_end_kinematics e = end_at(l, 0.0, 1.0, NAN);
    expect_nan(e.acceleration);
    destroy(ROTATING, l);
}

static void test_rotating_range_and_create(void **state)
{
    (void)state;
    lever_params p = {0.01, 0.0, 0.004, 0.004, 0.0};
    lamsa_instance *l = make_lever(p);
    /* The loading search may go to the lever at -90°: |y| = L1 (1 + sin θ0). */
    expect_close(lever_api()->range(l), 0.004, 1e-15);
    expect_nan(lever_api()->effective_mass(l, -0.004)); /* the limit itself */
    assert_true(isfinite(lever_api()->effective_mass(l, -0.004 * (1 - 1e-9))));
    destroy(ROTATING, l);

    /* Tilted forward, there is more room behind. */
    p.theta0 = 0.5;
    l = make_lever(p);
    expect_close(lever_api()->range(l), 0.004 * (1 + sin(0.5)), 1e-15);
    destroy(ROTATING, l);

    /* Values each allowed, together an effective mass that overflows. */
    const named_value huge[] = {
        {"mass", 1e300}, {"L1", 1e-10}, {"L2", 1e10}, {"theta0", 0.0}, END_VALUES};
    expect_rejected(ROTATING, huge, "mass");
    /* Only the required parameters. */
    const named_value minimal[] = {
        {"mass", 0.01}, {"L1", 0.004}, {"L2", 0.002}, {"theta0", -0.2}, END_VALUES};
    l = make(ROTATING, minimal);
    lever_params q = {0.01, 0.0, 0.004, 0.002, -0.2};
    expect_close(lever_api()->effective_mass(l, -0.001), ref_mass(q, -0.001), 1e-12);
    destroy(ROTATING, l);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_two_part_isometric),
        cmocka_unit_test(test_two_part_parallel_element),
        cmocka_unit_test(test_two_part_concentric),
        cmocka_unit_test(test_two_part_eccentric),
        cmocka_unit_test(test_two_part_activation),
        cmocka_unit_test(test_two_part_domain_and_create),
        cmocka_unit_test(test_deactivating_hold),
        cmocka_unit_test(test_deactivating_stuck),
        cmocka_unit_test(test_rotating_mass_and_energy),
        cmocka_unit_test(test_rotating_geometric_force),
        cmocka_unit_test(test_rotating_matches_appendix_c),
        cmocka_unit_test(test_rotating_end_kinematics),
        cmocka_unit_test(test_rotating_small_angle_limit),
        cmocka_unit_test(test_rotating_outside_geometry),
        cmocka_unit_test(test_rotating_range_and_create),
    };
    harness_use(plugins, N_PLUGINS);
    return cmocka_run_group_tests_name("motors_loads", tests, harness_setup, harness_teardown);
}
