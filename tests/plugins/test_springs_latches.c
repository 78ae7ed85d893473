/*
 * test_springs_latches.c — unit tests of the springs and latch of the
 * complete library: linear_spring, linear_elastic_extensional,
 * exponential_elastic_extensional, standard_linear_solid, parabolic_latch.
 *
 * Each plugin is loaded as the host would load it (plugin_harness.h) and
 * every function is checked against the closed forms of model.md §6.2 and §6.3,
 * written out again here.
 */
#include "plugin_harness.h"

#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

enum { LINSPRING, LINEXT, EXPEXT, SLS, PARABOLIC, N_PLUGINS };

static harness_plugin plugins[N_PLUGINS] = {
    [LINSPRING] = {"linear_spring", NULL, NULL},
    [LINEXT] = {"linear_elastic_extensional", NULL, NULL},
    [EXPEXT] = {"exponential_elastic_extensional", NULL, NULL},
    [SLS] = {"standard_linear_solid", NULL, NULL},
    [PARABOLIC] = {"parabolic_latch", NULL, NULL},
};

#define RTOL 1e-13

/* ------------------------------------------------------------------ */
/* Springs without internal state                                       */
/* ------------------------------------------------------------------ */

/* The relaxed force, as loading asks for it. */
static double force_of(int plugin, const lamsa_instance *s, double y)
{
    return component(plugin)->spring->force(s, INFINITY, y, 0.0, NULL);
}

static double range_of(int plugin, const lamsa_instance *s)
{
    return component(plugin)->spring->range(s);
}

static double mass_of(int plugin, const lamsa_instance *s)
{
    return component(plugin)->spring->mass(s);
}

/* -k y limited to ±F_max (model.md §6.2), written out. */
static double hooke(double k, double f_max, double y)
{
    double f = -k * y;
    return f > f_max ? f_max : f < -f_max ? -f_max : f;
}

/* A linear spring of stiffness k and limit F_max must give -k y within
 * ±F_max, saturate beyond, and have range F_max/k. */
static void expect_linear_law(int plugin, const lamsa_instance *s, double k, double f_max,
                              double range)
{
    const lamsa_spring_api *api = component(plugin)->spring;
    assert_true(force_of(plugin, s, 0.0) == 0.0);
    const double fractions[] = {1e-9, 0.01, 0.3, 0.5, 0.77, 0.999};
    for (size_t i = 0; i < sizeof fractions / sizeof fractions[0]; i++) {
        double y = -fractions[i] * range;
        expect_close(force_of(plugin, s, y), k * fractions[i] * range, RTOL);
        expect_close(force_of(plugin, s, y), hooke(k, f_max, y), RTOL);
        /* Stretched past rest, y > 0: it pulls back, -k y < 0. */
        expect_close(force_of(plugin, s, -y), -hooke(k, f_max, y), RTOL);
    }
    /* Independent of t and ẏ. */
    double y = -0.4 * range;
    expect_close(api->force(s, 0.0, y, 3.0, NULL), force_of(plugin, s, y), 0.0);
    expect_close(api->force(s, 1e-3, y, -2.0, NULL), force_of(plugin, s, y), 0.0);
    /* Range edge: F_max at |y| = F_max/k, saturated beyond (±F_max). */
    expect_close(range_of(plugin, s), range, RTOL);
    expect_close(force_of(plugin, s, -range), f_max, RTOL);
    expect_close(force_of(plugin, s, range), -f_max, RTOL);
    assert_true(force_of(plugin, s, -1.5 * range) == f_max);
    assert_true(force_of(plugin, s, -1e3 * range) == f_max);
    assert_true(force_of(plugin, s, 2.0 * range) == -f_max);
    assert_true(force_of(plugin, s, -1e300) == f_max); /* k y overflows */
    assert_true(force_of(plugin, s, 1e300) == -f_max);
    expect_nan(force_of(plugin, s, NAN));
    expect_nan(force_of(plugin, s, -INFINITY));
    expect_nan(force_of(plugin, s, INFINITY));
}

/* With F_max = ∞: -k y everywhere, infinite range, NaN on overflow. */
static void expect_unlimited_linear_law(int plugin, const lamsa_instance *s, double k)
{
    assert_true(range_of(plugin, s) == INFINITY);
    const double ys[] = {-1e-6, -0.002, -0.05, -3.0, -1e3, 0.004};
    for (size_t i = 0; i < sizeof ys / sizeof ys[0]; i++)
        expect_close(force_of(plugin, s, ys[i]), -k * ys[i], RTOL);
    expect_nan(force_of(plugin, s, -1e306)); /* k y overflows: not finite */
    expect_nan(force_of(plugin, s, NAN));
}

static void test_linear_spring(void **state)
{
    (void)state;
    const named_value set[] = {{"k", 2000.0}, {"F_max", 20.0}, {"mass", 2.0e-5}, END_VALUES};
    lamsa_instance *s = make(LINSPRING, set);
    expect_linear_law(LINSPRING, s, 2000.0, 20.0, 20.0 / 2000.0);
    /* Spot values: k = 2000 N/m. */
    expect_close(force_of(LINSPRING, s, -0.001), 2.0, RTOL);
    expect_close(force_of(LINSPRING, s, -0.0037), 7.4, RTOL);
    expect_close(force_of(LINSPRING, s, 0.002), -4.0, RTOL);
    expect_close(range_of(LINSPRING, s), 0.01, RTOL);
    assert_true(mass_of(LINSPRING, s) == 2.0e-5);
    destroy(LINSPRING, s);

    /* Another stiffness and limit. */
    const named_value stiff[] = {{"k", 7.5e4}, {"F_max", 3.0}, END_VALUES};
    s = make(LINSPRING, stiff);
    expect_linear_law(LINSPRING, s, 7.5e4, 3.0, 4e-5);
    assert_true(mass_of(LINSPRING, s) == 0.0);
    destroy(LINSPRING, s);

    /* F_max = ∞ (the default). */
    const named_value unlimited[] = {{"k", 350.0}, END_VALUES};
    s = make(LINSPRING, unlimited);
    expect_unlimited_linear_law(LINSPRING, s, 350.0);
    destroy(LINSPRING, s);
}

/* Resilin-like bar: E = 2 MPa, A = 10 mm², L = 10 mm, rho = 1300 kg/m³,
 * sigma_f = 3 MPa. */
#define BAR_E 2.0e6
#define BAR_A 1.0e-5
#define BAR_L 0.010
#define BAR_RHO 1300.0
#define BAR_SIGMA_F 3.0e6
#define BAR_VALUES                                                                                 \
    {"E", BAR_E}, {"A", BAR_A}, {"L", BAR_L}, {"rho", BAR_RHO}, { "sigma_f", BAR_SIGMA_F }

/* The consistency checks both extensional springs share (extensional.h):
 * products of valid single values that are not valid themselves. */
static void expect_extensional_rejections(int plugin, const named_value *extra)
{
    /* extra: the plugin's own required values (at most 2), then END. */
    named_value set[8];
    static const named_value cases[][5] = {
        /* E A / L overflows, then underflows to 0 */
        {{"E", 1e300}, {"A", 1e10}, {"L", 1e-10}, END_VALUES},
        {{"E", 1e-300}, {"A", 1e-300}, {"L", 1e10}, END_VALUES},
        /* rho A L overflows */
        {{"E", 1.0}, {"A", 1e10}, {"L", 1e10}, {"rho", 1e300}, END_VALUES},
        /* sigma_f A overflows, then underflows to 0 */
        {{"E", 1.0}, {"A", 1e10}, {"L", 1e10}, {"sigma_f", 1e300}, END_VALUES},
        {{"E", 1e300}, {"A", 1e-300}, {"L", 1e-300}, {"sigma_f", 1e-300}, END_VALUES},
    };
    static const char *const rejected[] = {"E", "E", "rho", "sigma_f", "sigma_f"};
    for (size_t c = 0; c < sizeof cases / sizeof cases[0]; c++) {
        size_t n = 0;
        for (const named_value *v = cases[c]; v->name; v++) set[n++] = *v;
        for (const named_value *v = extra; v->name; v++) set[n++] = *v;
        set[n] = (named_value)END_VALUES;
        expect_rejected(plugin, set, rejected[c]);
    }
}

static void test_linear_elastic_extensional(void **state)
{
    (void)state;
    const named_value set[] = {BAR_VALUES, END_VALUES};
    lamsa_instance *s = make(LINEXT, set);
    /* k = E A / L = 2000 N/m, F_max = sigma_f A = 30 N, range
     * sigma_f L / E = 15 mm, mass rho A L = 0.13 g. */
    double k = BAR_E / BAR_L * BAR_A, f_max = BAR_SIGMA_F * BAR_A;
    expect_close(k, 2000.0, RTOL);
    expect_close(f_max, 30.0, RTOL);
    expect_linear_law(LINEXT, s, k, f_max, BAR_SIGMA_F * BAR_L / BAR_E);
    expect_close(range_of(LINEXT, s), 0.015, RTOL);
    expect_close(force_of(LINEXT, s, -0.002), 4.0, RTOL);
    expect_close(mass_of(LINEXT, s), BAR_RHO * BAR_L * BAR_A, RTOL);
    expect_close(mass_of(LINEXT, s), 1.3e-4, RTOL);
    destroy(LINEXT, s);

    /* sigma_f = ∞ and rho = 0 (the defaults): unlimited, massless. */
    const named_value steel_wire[] = {{"E", 2.0e11}, {"A", 1.0e-8}, {"L", 0.5}, END_VALUES};
    s = make(LINEXT, steel_wire);
    expect_unlimited_linear_law(LINEXT, s, 2.0e11 / 0.5 * 1.0e-8);
    expect_close(force_of(LINEXT, s, -1e-4), 0.4, RTOL);
    assert_true(mass_of(LINEXT, s) == 0.0);
    destroy(LINEXT, s);

    const named_value none[] = {END_VALUES};
    expect_extensional_rejections(LINEXT, none);
}

/* l_c k0 (e^(-y/l_c) - 1), limited to F_max (model.md §6.2), written out. */
static double exponential(double k0, double l_c, double f_max, double y)
{
    double f = l_c * k0 * (exp(-y / l_c) - 1.0);
    return f < f_max ? f : f_max;
}

static void test_exponential_elastic_extensional(void **state)
{
    (void)state;
    const named_value set[] = {BAR_VALUES, {"l_c", 0.010}, END_VALUES};
    lamsa_instance *s = make(EXPEXT, set);
    const lamsa_spring_api *api = component(EXPEXT)->spring;
    /* k0 = E A / L = 2000 N/m, l_c k0 = 20 N, F_max = sigma_f A = 30 N:
     * range l_c ln(30/20 + 1) = l_c ln 2.5. */
    double k0 = BAR_E / BAR_L * BAR_A, f_max = BAR_SIGMA_F * BAR_A;
    double range = 0.010 * log(f_max / (0.010 * k0) + 1.0);
    expect_close(range_of(EXPEXT, s), range, RTOL);
    expect_close(range_of(EXPEXT, s), 0.010 * log(2.5), RTOL);
    assert_true(force_of(EXPEXT, s, 0.0) == 0.0);
    const double ys[] = {-0.001, -0.002, -0.005, -0.009, 0.003, 0.02};
    for (size_t i = 0; i < sizeof ys / sizeof ys[0]; i++)
        expect_close(force_of(EXPEXT, s, ys[i]), exponential(k0, 0.010, f_max, ys[i]), 1e-12);
    expect_close(force_of(EXPEXT, s, -0.002), 20.0 * (exp(0.2) - 1.0), 1e-12);
    /* Stiffness k0 at rest: F ≈ k0 |y| for tiny |y| (z = 1e-7). */
    double z = 1e-9 / 0.010;
    expect_close(force_of(EXPEXT, s, -1e-9), 20.0 * (z + z * z / 2.0 + z * z * z / 6.0), 1e-14);
    /* Saturation at the range edge. */
    expect_close(force_of(EXPEXT, s, -range), 30.0, 1e-12);
    expect_close(force_of(EXPEXT, s, -0.999 * range), 20.0 * (exp(0.999 * range / 0.010) - 1.0),
                 1e-12);
    assert_true(force_of(EXPEXT, s, -1.01 * range) == f_max);
    assert_true(force_of(EXPEXT, s, -1e4) == f_max);
    /* Independent of t and ẏ. */
    expect_close(api->force(s, 0.0, -0.003, 5.0, NULL), force_of(EXPEXT, s, -0.003), 0.0);
    expect_close(mass_of(EXPEXT, s), BAR_RHO * BAR_L * BAR_A, RTOL);
    expect_nan(force_of(EXPEXT, s, NAN));
    expect_nan(force_of(EXPEXT, s, -INFINITY));
    destroy(EXPEXT, s);

    /* sigma_f = ∞, rho = 0: unlimited, infinite range, massless. */
    const named_value unlimited[] = {
        {"E", 5.0e5}, {"A", 4.0e-6}, {"L", 0.004}, {"l_c", 0.002}, END_VALUES};
    s = make(EXPEXT, unlimited);
    k0 = 5.0e5 / 0.004 * 4.0e-6; /* 500 N/m */
    assert_true(range_of(EXPEXT, s) == INFINITY);
    expect_close(force_of(EXPEXT, s, -0.01), 0.002 * k0 * (exp(5.0) - 1.0), 1e-12);
    expect_close(force_of(EXPEXT, s, -0.1), 0.002 * k0 * (exp(50.0) - 1.0), 1e-12);
    expect_nan(force_of(EXPEXT, s, -10.0)); /* e^5000 overflows */
    assert_true(mass_of(EXPEXT, s) == 0.0);
    destroy(EXPEXT, s);

    const named_value own[] = {{"l_c", 0.010}, END_VALUES};
    expect_extensional_rejections(EXPEXT, own);
}

/* ------------------------------------------------------------------ */
/* standard_linear_solid (model.md §6.2)                                */
/* ------------------------------------------------------------------ */

#define SLS_K0 4000.0
#define SLS_KINF 2000.0
#define SLS_ETA 8.0

typedef struct sls_model {
    double k1, k2, eta;
} sls_model;

/* k1 = k_0, k2 = k_inf k_0 / (k_0 - k_inf) (model.md §6.2). */
static sls_model sls_of(double k_0, double k_inf, double eta)
{
    return (sls_model){k_0, k_inf * k_0 / (k_0 - k_inf), eta};
}

/* dF/dt = -[(k1 + k2) F + k1 k2 y + k1 eta ẏ] / eta (model.md §6.2), and the
 * size of its terms (for a tolerance). */
static double sls_rate(sls_model m, double f, double y, double ydot, double *scale)
{
    double a = (m.k1 + m.k2) * f, b = m.k1 * m.k2 * y, c = m.k1 * m.eta * ydot;
    if (scale) *scale = (fabs(a) + fabs(b) + fabs(c)) / m.eta;
    return -(a + b + c) / m.eta;
}

static double plugin_rate(const lamsa_instance *s, double t, double y, double ydot, double f)
{
    double rate = NAN;
    component(SLS)->state_derivative(s, t, y, ydot, &f, &rate);
    return rate;
}

static void test_sls_force(void **state)
{
    (void)state;
    const named_value set[] = {
        {"k_0", SLS_K0}, {"k_inf", SLS_KINF}, {"eta", SLS_ETA}, {"mass", 3.0e-5}, END_VALUES};
    lamsa_instance *s = make(SLS, set);
    const lamsa_component *c = component(SLS);
    assert_int_equal(c->state_count(s), 1);
    /* Relaxed (t = ∞, no state): -k_inf y. */
    const double ys[] = {-0.002, -0.0005, -0.0123, 0.001, 0.0};
    for (size_t i = 0; i < sizeof ys / sizeof ys[0]; i++)
        expect_close(force_of(SLS, s, ys[i]), -SLS_KINF * ys[i], RTOL);
    expect_nan(force_of(SLS, s, NAN));
    /* During release the force is the state, whatever y, ẏ and t. */
    double f = 3.25;
    assert_true(c->spring->force(s, 0.0, -0.002, 0.0, &f) == 3.25);
    assert_true(c->spring->force(s, 1e-3, -0.001, 0.7, &f) == 3.25);
    assert_true(c->spring->force(s, 5e-3, 0.0005, -2.0, &f) == 3.25);
    f = -0.5;
    assert_true(c->spring->force(s, 2e-3, 0.0, 0.1, &f) == -0.5);
    expect_nan(c->spring->force(s, 1e-3, NAN, 0.0, &f));
    f = NAN;
    expect_nan(c->spring->force(s, 1e-3, -0.001, 0.0, &f));
    /* No state at a finite time: undefined. */
    expect_nan(c->spring->force(s, 1e-3, -0.001, 0.0, NULL));
    /* No force limit; the mass. */
    assert_true(range_of(SLS, s) == INFINITY);
    assert_true(mass_of(SLS, s) == 3.0e-5);

    /* state_initial: fully relaxed after loading, F(0) = -k_inf y0; 0
     * without a loaded state (direct actuation). */
    const double y0s[] = {-0.002, -0.0037, -1e-6};
    for (size_t i = 0; i < sizeof y0s / sizeof y0s[0]; i++) {
        lamsa_loaded_state loaded = {.struct_size = sizeof loaded,
                                     .y0 = y0s[i],
                                     .spring_force = -SLS_KINF * y0s[i],
                                     .latch_slope = 0.0,
                                     .mu = 0.0,
                                     .effective_mass = 0.01,
                                     .latch_mass = 0.003};
        double initial = NAN;
        c->state_initial(s, &loaded, &initial);
        expect_close(initial, -SLS_KINF * y0s[i], RTOL);
    }
    double initial = NAN;
    c->state_initial(s, NULL, &initial);
    assert_true(initial == 0.0);
    destroy(SLS, s);
}

static void test_sls_derivative(void **state)
{
    (void)state;
    const named_value set[] = {{"k_0", SLS_K0}, {"k_inf", SLS_KINF}, {"eta", SLS_ETA}, END_VALUES};
    lamsa_instance *s = make(SLS, set);
    sls_model m = sls_of(SLS_K0, SLS_KINF, SLS_ETA);
    expect_close(m.k2, 4000.0, RTOL);
    /* The formula at several (F, y, ẏ), and at several times (the ODE is
     * autonomous). */
    static const double points[][3] = {
        {4.0, -0.002, 0.0},  {4.0, -0.002, 0.5},   {1.0, -0.001, -0.3},
        {-2.0, 0.0005, 1.0}, {6.0, -0.0015, 0.0},  {0.0, 0.0, 2.0},
        {0.0, -0.002, 0.0},  {12.0, -0.0004, 0.9}, {-0.3, -0.0001, -1.5},
    };
    const double times[] = {0.0, 1e-3, 0.02};
    for (size_t i = 0; i < sizeof points / sizeof points[0]; i++)
        for (size_t j = 0; j < sizeof times / sizeof times[0]; j++) {
            double scale;
            double f = points[i][0], y = points[i][1], ydot = points[i][2];
            double expected = sls_rate(m, f, y, ydot, &scale);
            expect_near(plugin_rate(s, times[j], y, ydot, f), expected, 1e-13 * scale);
        }
    /* Spot value: F = 4, y = -0.002, ẏ = 0.5: -(8000·4 - 16e6·0.002 +
     * 4000·8·0.5)/8 = -(32000 - 32000 + 16000)/8 = -2000 N/s. */
    expect_close(plugin_rate(s, 0.0, -0.002, 0.5, 4.0), -2000.0, 1e-12);
    /* Just after an instantaneous step the force follows k_0: dF/dt at
     * ẏ ≠ 0 from the relaxed state is -k_0 ẏ (the relaxation term is 0). */
    expect_close(plugin_rate(s, 0.0, -0.002, 0.25, 4.0), -SLS_K0 * 0.25, 1e-12);

    /* The fixed point: at rest, F = -k_inf y is where dF/dt = 0, since
     * k1 k2 / (k1 + k2) = k_inf. */
    expect_close(m.k1 * m.k2 / (m.k1 + m.k2), SLS_KINF, RTOL);
    const double ys[] = {-0.002, -0.0007, -0.03, 0.001};
    for (size_t i = 0; i < sizeof ys / sizeof ys[0]; i++) {
        double f = -SLS_KINF * ys[i], scale;
        expect_near(sls_rate(m, f, ys[i], 0.0, &scale), 0.0, 1e-13 * scale);
        expect_near(plugin_rate(s, 0.0, ys[i], 0.0, f), 0.0, 1e-13 * scale);
        /* Off the fixed point, the force relaxes towards it. */
        assert_true(plugin_rate(s, 0.0, ys[i], 0.0, f + 1.0) < 0.0);
        assert_true(plugin_rate(s, 0.0, ys[i], 0.0, f - 1.0) > 0.0);
    }
    double rate = 0.0, f = 1.0;
    component(SLS)->state_derivative(s, 0.0, NAN, 0.0, &f, &rate);
    expect_nan(rate);
    destroy(SLS, s);

    /* A very large eta: frozen, dF/dt = -k_0 ẏ (model.md §8). */
    const named_value frozen[] = {{"k_0", SLS_K0}, {"k_inf", SLS_KINF}, {"eta", 1e300}, END_VALUES};
    s = make(SLS, frozen);
    expect_close(plugin_rate(s, 0.0, -0.001, 0.7, 4.0), -SLS_K0 * 0.7, RTOL);
    expect_near(plugin_rate(s, 0.0, -0.001, 0.0, 4.0), 0.0, 1e-290);
    destroy(SLS, s);
}

/* One RK4 step of the plugin's dF/dt along y(t) = y0 + v t. */
static double rk4_step(const lamsa_instance *s, double t, double h, double f, double y0, double v)
{
    double k1 = plugin_rate(s, t, y0 + v * t, v, f);
    double k2 = plugin_rate(s, t + h / 2, y0 + v * (t + h / 2), v, f + h / 2 * k1);
    double k3 = plugin_rate(s, t + h / 2, y0 + v * (t + h / 2), v, f + h / 2 * k2);
    double k4 = plugin_rate(s, t + h, y0 + v * (t + h), v, f + h * k3);
    return f + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
}

static void test_sls_dynamics(void **state)
{
    (void)state;
    const named_value set[] = {{"k_0", SLS_K0}, {"k_inf", SLS_KINF}, {"eta", SLS_ETA}, END_VALUES};
    lamsa_instance *s = make(SLS, set);
    sls_model m = sls_of(SLS_K0, SLS_KINF, SLS_ETA);
    double a = (m.k1 + m.k2) / m.eta; /* 1/τ = 1000/s */
    const double h = 1e-6;

    /* Stress relaxation after a step to y = -2 mm: F jumps to -k_0 y and
     * decays to -k_inf y, F(t) = -k_inf y - (k_0 - k_inf) y e^(-a t). */
    double y = -0.002, f = -SLS_K0 * y, t = 0.0;
    for (int i = 1; i <= 5000; i++) {
        f = rk4_step(s, t, h, f, y, 0.0);
        t = i * h;
        if (i % 1000 == 0)
            expect_close(f, -SLS_KINF * y - (SLS_K0 - SLS_KINF) * y * exp(-a * t), 1e-10);
    }

    /* A constant-rate stretch y = v t from rest, F(0) = 0:
     * F(t) = -k_inf v t - (k_0 - k_inf) v (1 - e^(-a t)) / a — stiffness
     * k_0 at first, k_inf at long times. */
    const double v = -0.5;
    f = 0.0;
    t = 0.0;
    for (int i = 1; i <= 4000; i++) {
        f = rk4_step(s, t, h, f, 0.0, v);
        t = i * h;
        if (i % 500 == 0)
            expect_close(f, -SLS_KINF * v * t - (SLS_K0 - SLS_KINF) * v * -expm1(-a * t) / a,
                         1e-10);
    }
    destroy(SLS, s);
}

static void test_sls_create(void **state)
{
    (void)state;
    const named_value equal[] = {{"k_0", 2000.0}, {"k_inf", 2000.0}, {"eta", 1.0}, END_VALUES};
    expect_rejected(SLS, equal, "k_inf");
    const named_value above[] = {{"k_0", 1000.0}, {"k_inf", 2000.0}, {"eta", 1.0}, END_VALUES};
    expect_rejected(SLS, above, "k_inf");
    /* k_inf just below k_0: k2 overflows. */
    const named_value close[] = {
        {"k_0", 1e300}, {"k_inf", nextafter(1e300, 0.0)}, {"eta", 1.0}, END_VALUES};
    expect_rejected(SLS, close, "k_inf");
    /* eta so small that (k1 + k2)/eta overflows. */
    const named_value thin[] = {{"k_0", 4e10}, {"k_inf", 2e10}, {"eta", 1e-300}, END_VALUES};
    expect_rejected(SLS, thin, "eta");

    /* Consistent: a large stiffness pair (k2 = k_inf k_0/(k_0 - k_inf)
     * = 1e300 without overflow), a huge or tiny eta, k_inf close to k_0. */
    const named_value big[] = {{"k_0", 1e300}, {"k_inf", 5e299}, {"eta", 1.0}, END_VALUES};
    destroy(SLS, make(SLS, big));
    const named_value frozen[] = {{"k_0", 4000.0}, {"k_inf", 2000.0}, {"eta", 1e300}, END_VALUES};
    destroy(SLS, make(SLS, frozen));
    const named_value fluid[] = {{"k_0", 4000.0}, {"k_inf", 2000.0}, {"eta", 1e-9}, END_VALUES};
    destroy(SLS, make(SLS, fluid));
    const named_value nearly[] = {
        {"k_0", 4000.0}, {"k_inf", 4000.0 * (1.0 - 1e-12)}, {"eta", 8.0}, END_VALUES};
    lamsa_instance *s = make(SLS, nearly);
    /* The fixed point still holds. */
    expect_near(plugin_rate(s, 0.0, -0.001, 0.0, 4000.0 * (1.0 - 1e-12) * 0.001), 0.0, 1e-6);
    destroy(SLS, s);
}

/* ------------------------------------------------------------------ */
/* parabolic_latch (model.md §6.3)                                      */
/* ------------------------------------------------------------------ */

/* Dyadic values, so that runway offsets are exact: c = 2500 1/m,
 * w = 2^-12 m ≈ 0.244 mm, runway 2^-13 m. */
#define PAR_C 2500.0
#define PAR_W 0.000244140625
#define PAR_RUNWAY 0.0001220703125
#define PAR_VALUES                                                                                 \
    {"coefficient", PAR_C}, {"width", PAR_W}, { "mass", 0.003 }

/* y_L = c u², y_L' = 2 c u, y_L'' = 2 c (model.md §6.3). */
static lamsa_latch_geometry parabola_at(double c, double u)
{
    return (lamsa_latch_geometry){c * u * u, 2.0 * c * u, 2.0 * c};
}

/* The latch's geometry at x, on the surface. */
static void expect_parabola(const lamsa_instance *l, double x, lamsa_latch_geometry p, double rtol)
{
    expect_geometry(PARABOLIC, l, x, p, rtol);
}

static double max_width_of(const lamsa_instance *l)
{
    return latch_properties(PARABOLIC, l).max_width;
}

static void test_parabolic_latch_geometry(void **state)
{
    (void)state;
    const named_value set[] = {PAR_VALUES, END_VALUES};
    lamsa_instance *l = make(PARABOLIC, set);
    /* The start: flat, curvature 2c. */
    expect_parabola(l, 0.0, (lamsa_latch_geometry){0.0, 0.0, 2.0 * PAR_C}, 0.0);
    const double fractions[] = {1e-6, 0.1, 0.25, 0.5, 0.8, 0.95};
    for (size_t i = 0; i < sizeof fractions / sizeof fractions[0]; i++)
        expect_parabola(l, fractions[i] * PAR_W, parabola_at(PAR_C, fractions[i] * PAR_W), RTOL);
    /* Spot values at u = w/2 = 2^-13: y_L = 2500·2^-26, slope 2500·2^-12. */
    expect_parabola(l, 0.5 * PAR_W,
                    (lamsa_latch_geometry){2500.0 / 67108864.0, 2500.0 / 4096.0, 5000.0}, RTOL);
    /* The edge u = w is on the surface (finite slope 2 c w), the width's
     * end is max_width; just beyond it, off. */
    expect_close(max_width_of(l), PAR_W, 0.0);
    expect_parabola(l, PAR_W, parabola_at(PAR_C, PAR_W), RTOL);
    expect_parabola(l, PAR_W, (lamsa_latch_geometry){2500.0 / 16777216.0, 5000.0 / 4096.0, 5000.0},
                    RTOL);
    expect_parabola(l, nextafter(PAR_W, 0.0), parabola_at(PAR_C, nextafter(PAR_W, 0.0)), RTOL);
    expect_off_surface(PARABOLIC, l, nextafter(PAR_W, 1.0));
    expect_off_surface(PARABOLIC, l, 1.5 * PAR_W);
    expect_off_surface(PARABOLIC, l, 1.0);
    expect_off_surface(PARABOLIC, l, NAN);
    expect_off_surface(PARABOLIC, l, INFINITY);
    expect_off_surface(PARABOLIC, l, -INFINITY);
    /* Behind the curve (x < runway = 0): flat. */
    expect_flat(PARABOLIC, l, -1e-3);
    expect_flat(PARABOLIC, l, nextafter(0.0, -1.0));
    destroy(PARABOLIC, l);

    /* Another coefficient, a non-dyadic width. */
    const named_value other[] = {
        {"coefficient", 12.5}, {"width", 0.03}, {"mass", 0.02}, END_VALUES};
    l = make(PARABOLIC, other);
    expect_parabola(l, 0.01, (lamsa_latch_geometry){12.5e-4, 0.25, 25.0}, 1e-12);
    expect_parabola(l, 0.03, (lamsa_latch_geometry){12.5 * 9e-4, 0.75, 25.0}, 1e-12);
    expect_off_surface(PARABOLIC, l, 0.0300001);
    expect_close(max_width_of(l), 0.03, 0.0);
    destroy(PARABOLIC, l);
}

static void test_parabolic_latch_runway(void **state)
{
    (void)state;
    /* A flat runway: u = x - runway, the edge at w + runway. */
    const named_value flat[] = {PAR_VALUES, {"runway", PAR_RUNWAY}, END_VALUES};
    lamsa_instance *l = make(PARABOLIC, flat);
    expect_flat(PARABOLIC, l, 0.0);
    expect_flat(PARABOLIC, l, 0.5 * PAR_RUNWAY);
    expect_flat(PARABOLIC, l, nextafter(PAR_RUNWAY, 0.0));
    expect_parabola(l, PAR_RUNWAY, (lamsa_latch_geometry){0.0, 0.0, 2.0 * PAR_C}, 0.0);
    expect_parabola(l, PAR_RUNWAY + 0.5 * PAR_W, parabola_at(PAR_C, 0.5 * PAR_W), RTOL);
    expect_close(max_width_of(l), PAR_W + PAR_RUNWAY, 0.0);
    expect_parabola(l, PAR_W + PAR_RUNWAY, parabola_at(PAR_C, PAR_W), RTOL);
    expect_off_surface(PARABOLIC, l, nextafter(PAR_W + PAR_RUNWAY, 1.0));
    destroy(PARABOLIC, l);

    /* A negative runway starts on the curve: u = x + w/2, so y_L(0) =
     * c w²/4 and y_L'(0) = c w; the edge at x = w/2. */
    const named_value steep[] = {PAR_VALUES, {"runway", -0.5 * PAR_W}, END_VALUES};
    l = make(PARABOLIC, steep);
    expect_parabola(l, 0.0, parabola_at(PAR_C, 0.5 * PAR_W), RTOL);
    lamsa_latch_geometry g = latch_at(PARABOLIC, l, 0.0, 0);
    expect_close(g.slope, PAR_C * PAR_W, RTOL);
    expect_close(g.height, PAR_C * PAR_W * PAR_W / 4.0, RTOL);
    expect_parabola(l, 0.25 * PAR_W, parabola_at(PAR_C, 0.75 * PAR_W), RTOL);
    expect_parabola(l, -0.25 * PAR_W, parabola_at(PAR_C, 0.25 * PAR_W), RTOL);
    /* Flat behind the start of the curve, x < -w/2. */
    expect_flat(PARABOLIC, l, -0.6 * PAR_W);
    expect_close(max_width_of(l), 0.5 * PAR_W, 0.0);
    expect_parabola(l, 0.5 * PAR_W, parabola_at(PAR_C, PAR_W), RTOL);
    expect_off_surface(PARABOLIC, l, 0.5 * PAR_W * (1.0 + 1e-12));
    destroy(PARABOLIC, l);
}

static void test_parabolic_latch_properties(void **state)
{
    (void)state;
    const named_value set[] = {PAR_VALUES,
                               {"mu", 0.2},
                               {"v0", 0.5},
                               {"min_latching_dist", 1e-4},
                               {"max_latching_dist", 2e-3},
                               {"runway", -0.25 * PAR_W},
                               END_VALUES};
    lamsa_instance *l = make(PARABOLIC, set);
    lamsa_latch_properties p = latch_properties(PARABOLIC, l);
    assert_int_equal(p.struct_size, sizeof p);
    expect_latch_values(&p, 0.003, 0.2, 0.5, 1e-4, 2e-3);
    expect_close(p.max_width, 0.75 * PAR_W, RTOL); /* w + runway */

    /* A host with a shorter struct: only what fits is written. */
    lamsa_latch_properties q;
    memset(&q, 0, sizeof q);
    q.max_width = -7.0;
    q.struct_size = (uint32_t)offsetof(lamsa_latch_properties, max_width);
    component(PARABOLIC)->latch->properties(l, &q);
    assert_true(q.mass == 0.003 && q.mu == 0.2 && q.v0 == 0.5);
    assert_true(q.max_latching_dist == 2e-3);
    assert_true(q.max_width == -7.0);
    destroy(PARABOLIC, l);

    /* Defaults: frictionless, at rest, latching anywhere, max_width = w. */
    const named_value plain[] = {PAR_VALUES, END_VALUES};
    l = make(PARABOLIC, plain);
    p = latch_properties(PARABOLIC, l);
    assert_true(p.mu == 0.0 && p.v0 == 0.0 && p.min_latching_dist == 0.0);
    assert_true(p.max_latching_dist == INFINITY);
    expect_close(p.max_width, PAR_W, 0.0);
    destroy(PARABOLIC, l);
}

static void test_parabolic_latch_position_at_rise(void **state)
{
    (void)state;
    double (*at_rise)(const lamsa_instance *, double) =
        component(PARABOLIC)->latch->position_at_rise;
    const named_value plain[] = {PAR_VALUES, END_VALUES};
    lamsa_instance *l = make(PARABOLIC, plain);
    /* c u² = h ⇔ u = sqrt(h/c). */
    const double edge = PAR_C * PAR_W * PAR_W; /* c w² */
    expect_close(at_rise(l, 0.0), 0.0, 0.0);
    expect_close(at_rise(l, edge / 4.0), 0.5 * PAR_W, RTOL);
    expect_close(at_rise(l, 0.36 * edge), 0.6 * PAR_W, 1e-12);
    expect_close(at_rise(l, 1e-12 * edge), 1e-6 * PAR_W, 1e-12);
    expect_close(at_rise(l, edge), PAR_W, RTOL); /* the edge */
    /* Round trips, both ways. */
    const double rises[] = {1e-9 * edge, 0.1 * edge, 0.5 * edge, 0.999 * edge};
    for (size_t i = 0; i < sizeof rises / sizeof rises[0]; i++)
        expect_close(rise_at(PARABOLIC, l, at_rise(l, rises[i])), rises[i], 1e-12);
    const double xs[] = {1e-3 * PAR_W, 0.3 * PAR_W, 0.7 * PAR_W, PAR_W};
    for (size_t i = 0; i < sizeof xs / sizeof xs[0]; i++)
        expect_close(at_rise(l, rise_at(PARABOLIC, l, xs[i])), xs[i], 1e-12);
    expect_nan(at_rise(l, -1e-12));
    expect_nan(at_rise(l, 1.01 * edge));
    expect_nan(at_rise(l, NAN));
    expect_nan(at_rise(l, INFINITY));
    destroy(PARABOLIC, l);

    /* Positive runway: the rise starts at its end. */
    const named_value flat[] = {PAR_VALUES, {"runway", PAR_RUNWAY}, END_VALUES};
    l = make(PARABOLIC, flat);
    expect_close(at_rise(l, 0.0), PAR_RUNWAY, 0.0);
    expect_close(at_rise(l, edge / 4.0), PAR_RUNWAY + 0.5 * PAR_W, RTOL);
    expect_close(at_rise(l, edge), PAR_RUNWAY + PAR_W, RTOL);
    expect_close(rise_at(PARABOLIC, l, at_rise(l, 0.3 * edge)), 0.3 * edge, 1e-12);
    expect_nan(at_rise(l, 1.01 * edge));
    destroy(PARABOLIC, l);

    /* Negative runway -w/2: y_L(0) = c w²/4 already; a further rise h
     * reaches u = sqrt(w²/4 + h/c), x = u - w/2; the edge is 3/4 c w² up. */
    const named_value steep[] = {PAR_VALUES, {"runway", -0.5 * PAR_W}, END_VALUES};
    l = make(PARABOLIC, steep);
    assert_true(fabs(at_rise(l, 0.0)) < 1e-18);
    expect_close(at_rise(l, 0.12 * edge),
                 sqrt(0.25 * PAR_W * PAR_W + 0.12 * PAR_W * PAR_W) - 0.5 * PAR_W, 1e-12);
    expect_close(at_rise(l, 0.75 * edge), 0.5 * PAR_W, 1e-12);
    expect_close(rise_at(PARABOLIC, l, at_rise(l, 0.5 * edge)), 0.5 * edge, 1e-12);
    expect_nan(at_rise(l, 0.76 * edge));
    destroy(PARABOLIC, l);
}

static void test_parabolic_latch_create(void **state)
{
    (void)state;
    /* A negative runway must start contact before the edge: -runway < w. */
    const named_value at_edge[] = {PAR_VALUES, {"runway", -PAR_W}, END_VALUES};
    expect_rejected(PARABOLIC, at_edge, "runway");
    const named_value far_off[] = {PAR_VALUES, {"runway", -3.0 * PAR_W}, END_VALUES};
    expect_rejected(PARABOLIC, far_off, "runway");
    const named_value crossed[] = {
        PAR_VALUES, {"min_latching_dist", 2e-3}, {"max_latching_dist", 1e-3}, END_VALUES};
    expect_rejected(PARABOLIC, crossed, "min_latching_dist");

    /* Just inside the edge, a long flat runway, equal distances. */
    const named_value nearly[] = {PAR_VALUES, {"runway", -0.999 * PAR_W}, END_VALUES};
    destroy(PARABOLIC, make(PARABOLIC, nearly));
    const named_value long_runway[] = {PAR_VALUES, {"runway", 5.0 * PAR_W}, END_VALUES};
    destroy(PARABOLIC, make(PARABOLIC, long_runway));
    const named_value equal[] = {
        PAR_VALUES, {"min_latching_dist", 1e-3}, {"max_latching_dist", 1e-3}, END_VALUES};
    destroy(PARABOLIC, make(PARABOLIC, equal));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_linear_spring),
        cmocka_unit_test(test_linear_elastic_extensional),
        cmocka_unit_test(test_exponential_elastic_extensional),
        cmocka_unit_test(test_sls_force),
        cmocka_unit_test(test_sls_derivative),
        cmocka_unit_test(test_sls_dynamics),
        cmocka_unit_test(test_sls_create),
        cmocka_unit_test(test_parabolic_latch_geometry),
        cmocka_unit_test(test_parabolic_latch_runway),
        cmocka_unit_test(test_parabolic_latch_properties),
        cmocka_unit_test(test_parabolic_latch_position_at_rise),
        cmocka_unit_test(test_parabolic_latch_create),
    };
    harness_use(plugins, N_PLUGINS);
    return cmocka_run_group_tests_name("springs_latches", tests, harness_setup, harness_teardown);
}
