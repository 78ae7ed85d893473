/* test_friction.c — friction laws (model.md §9) against closed forms and
 * invariants: a law equal to Coulomb gives rounded_latch's numbers, the
 * energy balance of §9.5, the holding force of §9.4, the finger snap of
 * §9.6, friction_jam and hostile laws.  (tests/reference/friction.json is
 * compared by test_friction_reference.py.) */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>

#include <cmocka.h>

#include "fixture.h"
#include "lamsa/sdk/friction.h"
#include "solver/motor_hold.h"

#define TABLE_A1 "models/cook2022-table-a1.yaml"
#define DEGREE (3.14159265358979323846 / 180.0)
#define TABLE_A1_SOFT "models/cook2022-table-a1-soft-latch.yaml"

/* The finger snap of model.md §9.6 (runway = -R sin 1°), without a sweep. */
static const char finger_snap[] =
    "name: finger snap\n"
    "loading_motor: {plugin: linear_motor, F_max: 70, v_max: .inf, range: 1}\n"
    "unlatching_motor: {plugin: linear_motor, F_max: 100, v_max: 0.05, range: 0.1}\n"
    "spring: {plugin: linear_spring, k: 2000, mass: 0}\n"
    "latch: {plugin: soft_friction_latch, radius: 0.1, mass: 1, mu_s: MU, n: -0.35, N0: 1,\n"
    "        runway: -0.0017452406437283513}\n"
    "load: {plugin: point_mass, mass: 1}\n"
    "solver: {rtol: 1.0e-10, atol: 1.0e-14}\n";

static void open_finger_snap(fixture *f, double mu)
{
    char text[sizeof finger_snap + 32], value[32];
    snprintf(value, sizeof value, "%.17g", mu);
    const char *at = strstr(finger_snap, "MU");
    snprintf(text, sizeof text, "%.*s%s%s", (int)(at - finger_snap), finger_snap, value, at + 2);
    fixture_open_text(f, "finger-snap", text);
}

/* ---- n = 0, mu_s = mu_k = μ is rounded_latch with mu = μ (§9.6) ---- */

/* The two paths round differently, so their adaptive step sequences part
 * at the integrator's tolerance; at rtol 1e-14 that is below 1e-12. */
static void compare_with_rounded(const char *mass, const char *mu, const char *runway)
{
    char m[64], mu_c[64], mu_s[64], rw[64];
    snprintf(m, sizeof m, "load.mass=%s", mass);
    snprintf(mu_c, sizeof mu_c, "latch.mu=%s", mu);
    snprintf(mu_s, sizeof mu_s, "latch.mu_s=%s", mu);
    snprintf(rw, sizeof rw, "latch.runway=%s", runway);
    const char *coulomb[] = {m, mu_c, rw, "solver.rtol=1e-14"};
    const char *law[] = {m, mu_s, rw, "solver.rtol=1e-14", "latch.n=0"};
    fixture a, b;
    fixture_open(&a, TABLE_A1, coulomb, 4);
    fixture_open(&b, TABLE_A1_SOFT, law, 5);
    fixture_run(&a);
    fixture_run(&b);
    assert_int_equal(a.lamsa.status, LAMSA_STATUS_OK);
    assert_int_equal(b.lamsa.status, LAMSA_STATUS_OK);
    assert_int_equal(a.lamsa.loading_limit, b.lamsa.loading_limit);
    for (int k = 0; k < LSA_METRIC_COUNT; k++)
        assert_close(b.lamsa.value[k], a.lamsa.value[k], 1e-12, lsa_metric_table[k].name);
    fixture_close(&b);
    fixture_close(&a);
}

static void coulomb_law_is_rounded_latch_shallow(void **state)
{
    (void)state;
    compare_with_rounded("0.01", "0.05", "0"); /* |y_L'| < 0.7 throughout */
    compare_with_rounded("0.01", "0.1", "-1e-5");
}

static void coulomb_law_is_rounded_latch_steep(void **state)
{
    (void)state;
    compare_with_rounded("0.001", "0.05", "0"); /* past |y_L'| = 1: the steep form */
    compare_with_rounded("0.0001", "0.05", "0");
}

/* A latch built against ABI 1.1 (no friction field, abi_minor 1) is
 * Coulomb with its mu: the built-in rounded latch's numbers, bit for bit. */
static void latch_of_abi_1_1_is_coulomb(void **state)
{
    (void)state;
    const char *sets[] = {"latch.mu=0.05"};
    fixture base, old;
    fixture_open(&base, TABLE_A1, sets, 1);
    fixture_open_text(&old, "v1.1 latch",
                      "name: v1.1 latch\n"
                      "loading_motor: {plugin: hill_muscle, F_max: 20, v_max: 5, L_opt: 0.010,"
                      " L_initial: 0.010, r_act: 200}\n"
                      "unlatching_motor: {plugin: linear_motor, F_max: 0.25, v_max: 1,"
                      " range: 0.005}\n"
                      "spring: {plugin: exponential_spring, k0: 2000, l_c: 0.010, F_max: 20,"
                      " mass: 2.0e-5}\n"
                      "latch: {plugin: rounded_latch_v1_1, radius: 2.0e-4, mass: 0.003,"
                      " mu: 0.05}\n"
                      "load: {plugin: point_mass, mass: 0.01}\n"
                      "solver: {rtol: 1.0e-10, atol: 1.0e-14}\n");
    assert_int_equal(old.system.part[LSA_ROLE_LATCH].desc->abi_minor, 1);
    assert_null(old.system.friction_law);
    fixture_run(&base);
    fixture_run(&old);
    assert_int_equal(old.lamsa.status, LAMSA_STATUS_OK);
    for (int m = 0; m < LSA_METRIC_COUNT; m++)
        assert_true(old.lamsa.value[m] == base.lamsa.value[m]);
    fixture_close(&old);
    fixture_close(&base);
}

/* ---- the energy balance of §9.5 ---- */

/* ½ m_eff ẏ_to² + ½ m_L ẋ(t_L)² + W_friction = E_spring + W_um + ½ m_L v0². */
static void check_friction_energy(const char *model, const char *const *sets, size_t n)
{
    fixture f;
    fixture_open(&f, model, sets, n);
    fixture_run(&f);
    const lsa_result *r = &f.lamsa;
    assert_int_equal(r->status, LAMSA_STATUS_OK);
    double m_L = f.system.latch.mass, v0 = f.system.latch.v0;
    assert_true(r->value[LSA_W_FRICTION] > 0);
    double lhs = 0.5 * r->effective_mass * r->ydot_takeoff * r->ydot_takeoff +
                 0.5 * m_L * r->xdot_unlatch * r->xdot_unlatch + r->value[LSA_W_FRICTION];
    double rhs = r->value[LSA_E_SPRING] + r->value[LSA_W_UM] + 0.5 * m_L * v0 * v0;
    assert_close(lhs, rhs, 1e-9, "energy balance with friction");
    fixture_close(&f);
}

static void energy_balance_coulomb(void **state)
{
    (void)state;
    const char *heavy[] = {"latch.mu=0.05"};                    /* 10 g on 3 g: B < 0 */
    const char *light[] = {"latch.mu=0.05", "load.mass=0.002"}; /* B > 0 */
    const char *edge[] = {"latch.mu=0.05", "load.mass=0.0001"}; /* steep form */
    check_friction_energy(TABLE_A1, heavy, 1);
    check_friction_energy(TABLE_A1, light, 2);
    check_friction_energy(TABLE_A1, edge, 2);
}

static void energy_balance_soft_law(void **state)
{
    (void)state;
    const char *heavy[] = {"latch.n=-0.35"}; /* the fold rule */
    const char *light[] = {"latch.n=-0.7", "load.mass=0.002"};
    const char *kinetic[] = {"latch.mu_s=0.08", "latch.mu_k=0.05", "latch.runway=-1e-5"};
    const char *edge[] = {"load.mass=0.0001"};
    check_friction_energy(TABLE_A1_SOFT, heavy, 1);
    check_friction_energy(TABLE_A1_SOFT, light, 2);
    check_friction_energy(TABLE_A1_SOFT, kinetic, 3);
    check_friction_energy(TABLE_A1_SOFT, edge, 1);
}

/* ---- the holding force of §9.4 ---- */

/* A latch that slips before the muscle stalls: F_sp(y0) = F_hold, the
 * closed form N0 (tan θ0/μ_s)^(1/n) / cos θ0, with the spring's own
 * closed form l_c k0 (e^(-y0/l_c) - 1) (model.md §6.2). */
static void holding_force_limits_loading(void **state)
{
    (void)state;
    const char *sets[] = {"latch.mu_s=0.08", "latch.runway=-1e-5"};
    fixture f;
    fixture_open(&f, TABLE_A1_SOFT, sets, 2);
    fixture_run(&f);
    assert_int_equal(f.lamsa.status, LAMSA_STATUS_OK);
    assert_int_equal(f.lamsa.loading_limit, LSA_LIMIT_FRICTION);
    double R = 2.0e-4, u = 1e-5, slope0 = u / sqrt(R * R - u * u); /* model.md §6.3 */
    double F_hold = lamsa_power_law_holding_force(0.08, -0.35, 1.0, slope0);
    double expected = 1.0 * pow(slope0 / 0.08, 1.0 / -0.35) * sqrt(1.0 + slope0 * slope0);
    assert_close(F_hold, expected, 1e-15, "F_hold closed form");
    double y0 = f.lamsa.value[LSA_Y0];
    double F_sp = 0.010 * 2000.0 * expm1(-y0 / 0.010);
    assert_close(F_sp, F_hold, 1e-12, "F_sp(y0) = F_hold");
    fixture_close(&f);
}

static void flat_latch_holds_everything(void **state)
{
    (void)state;
    const char *sets[] = {"latch.mu_s=0"}; /* θ0 = 0: F_hold = ∞ */
    fixture f;
    fixture_open(&f, TABLE_A1_SOFT, sets, 1);
    fixture_run(&f);
    assert_int_equal(f.lamsa.loading_limit, LSA_LIMIT_MOTOR);
    fixture_close(&f);
}

/* ---- the finger snap, model.md §9.6 ---- */

static void finger_snap_without_friction_fails_to_load(void **state)
{
    (void)state;
    fixture f;
    open_finger_snap(&f, 0.0);
    fixture_run(&f);
    assert_int_equal(f.lamsa.status, LAMSA_STATUS_LOADING_FAILED);
    fixture_close(&f);
}

/* Below μ_inst the latch releases at once: harmonic motion from F_hold,
 * v_to = F_hold / sqrt(k m) (model.md §8, §9.6). */
static void finger_snap_releases_instantly_below_mu_inst(void **state)
{
    (void)state;
    double slope0 = tan(DEGREE);
    double mus[] = {0.005, 0.02, 0.0212};
    for (size_t i = 0; i < sizeof mus / sizeof *mus; i++) {
        fixture f;
        open_finger_snap(&f, mus[i]);
        fixture_run(&f);
        assert_int_equal(f.lamsa.status, LAMSA_STATUS_OK);
        assert_int_equal(f.lamsa.loading_limit, LSA_LIMIT_FRICTION);
        assert_true(f.lamsa.value[LSA_T_L] == 0.0);
        double F_hold = lamsa_power_law_holding_force(mus[i], -0.35, 1.0, slope0);
        assert_close(f.lamsa.value[LSA_V_TO], F_hold / sqrt(2000.0 * 1.0), 1e-9, "v_to");
        fixture_close(&f);
    }
}

/* Just above μ_inst = tan 1° (100 sin 1°)^0.35 (the spring force at which
 * R = F_sp - tan θ0 F_um is 0 at t = 0) contact holds: v_to drops. */
static void finger_snap_holds_contact_above_mu_inst(void **state)
{
    (void)state;
    double slope0 = tan(DEGREE);
    double mu_inst = slope0 * pow(100.0 * sin(DEGREE), 0.35);
    fixture below, above;
    open_finger_snap(&below, mu_inst * (1 - 1e-6));
    open_finger_snap(&above, mu_inst * (1 + 1e-6));
    fixture_run(&below);
    fixture_run(&above);
    assert_true(below.lamsa.value[LSA_T_L] == 0.0);
    assert_true(above.lamsa.value[LSA_T_L] > 0.1);
    assert_true(below.lamsa.value[LSA_V_TO] > 0.039);
    assert_true(above.lamsa.value[LSA_V_TO] < 0.008);
    fixture_close(&above);
    fixture_close(&below);
}

/* The corner maximum at μ* = tan 1° (70 cos 1°)^0.35, where the motor takes
 * over from the latch: v_to = 1.059280 m/s (model.md §9.6, to its digits). */
static void finger_snap_corner_maximum(void **state)
{
    (void)state;
    double mu_star = tan(DEGREE) * pow(70.0 * cos(DEGREE), 0.35);
    fixture at, below, above;
    open_finger_snap(&at, mu_star);
    open_finger_snap(&below, mu_star * 0.99);
    open_finger_snap(&above, mu_star * 1.01);
    fixture_run(&at);
    fixture_run(&below);
    fixture_run(&above);
    assert_int_equal(at.lamsa.status, LAMSA_STATUS_OK);
    assert_true(fabs(at.lamsa.value[LSA_V_TO] - 1.059280) <= 5e-7);
    assert_int_equal(below.lamsa.loading_limit, LSA_LIMIT_FRICTION);
    assert_int_equal(above.lamsa.loading_limit, LSA_LIMIT_MOTOR);
    assert_true(below.lamsa.value[LSA_V_TO] < at.lamsa.value[LSA_V_TO]);
    assert_true(above.lamsa.value[LSA_V_TO] < at.lamsa.value[LSA_V_TO]);
    fixture_close(&above);
    fixture_close(&below);
    fixture_close(&at);
}

/* ---- no unique contact force; hostile laws ---- */

/* A heavy load on a sloped light latch with friction μ > A/|B| at the
 * start: h decreases (model.md §9.2), Coulomb or law alike. */
static void friction_jam_coulomb_and_law(void **state)
{
    (void)state;
    const char *coulomb[] = {"latch.mu=20", "latch.runway=-1e-5", "load.mass=0.1"};
    const char *law[] = {"latch.mu_s=20", "latch.n=0", "latch.runway=-1e-5", "load.mass=0.1"};
    fixture a, b;
    fixture_open(&a, TABLE_A1, coulomb, 3);
    fixture_open(&b, TABLE_A1_SOFT, law, 4);
    fixture_run(&a);
    fixture_run(&b);
    assert_int_equal(a.lamsa.status, LAMSA_STATUS_FRICTION_JAM);
    assert_int_equal(b.lamsa.status, LAMSA_STATUS_FRICTION_JAM);
    assert_non_null(strstr(b.lamsa.reason, "latch (soft_friction_latch)"));
    fixture_close(&b);
    fixture_close(&a);
}

static void hostile_law_is_a_status(void **state)
{
    (void)state;
    const char *why[] = {"is not a finite force >= 0: nan", "is not a finite force >= 0: -",
                         "has a slope that is not finite and >= 0", "is undefined"};
    for (int mode = 0; mode < 4; mode++) {
        char text[512];
        snprintf(text, sizeof text,
                 "name: hostile\n"
                 "loading_motor: {plugin: hill_muscle, F_max: 20, v_max: 5, L_opt: 0.010,"
                 " L_initial: 0.010, r_act: 200}\n"
                 "unlatching_motor: {plugin: linear_motor, F_max: 0.25, v_max: 1, range: 0.005}\n"
                 "spring: {plugin: exponential_spring, k0: 2000, l_c: 0.010, F_max: 20}\n"
                 "latch: {plugin: hostile_latch, mode: %d}\n"
                 "load: {plugin: point_mass, mass: 0.01}\n",
                 mode);
        fixture f;
        fixture_open_text(&f, "hostile", text);
        fixture_run(&f);
        assert_int_equal(f.lamsa.status, LAMSA_STATUS_SOLVER_FAILED);
        assert_non_null(strstr(f.lamsa.reason, "latch (hostile_latch): friction law"));
        if (!strstr(f.lamsa.reason, why[mode])) fail_msg("mode %d: %s", mode, f.lamsa.reason);
        assert_int_equal(f.lamsa.present & ~(1u << LSA_Y0 | 1u << LSA_E_SPRING), 0);
        fixture_close(&f);
    }
}

/* ---- the deactivating motor's holding force F_deact (§6.1, §9.4) ---- */

/* Table A1 with a soft latch held by unlatching motor `motor`. */
static void open_deactivating(fixture *f, const char *motor, double mu_s, double n)
{
    char text[1024];
    snprintf(text, sizeof text,
             "name: deactivating\n"
             "loading_motor: {plugin: hill_muscle, F_max: 20, v_max: 5, L_opt: 0.010,"
             " L_initial: 0.010, r_act: 200}\n"
             "unlatching_motor: {plugin: %s, r_deact: 500}\n"
             "spring: {plugin: exponential_spring, k0: 2000, l_c: 0.010, F_max: 20,"
             " mass: 2.0e-5}\n"
             "latch: {plugin: soft_friction_latch, radius: 2.0e-4, runway: -1.0e-4,"
             " mu_s: %.17g, n: %.17g, N0: 1, mass: 0.003}\n"
             "load: {plugin: point_mass, mass: 0.01}\n"
             "solver: {rtol: 1.0e-10, atol: 1.0e-14}\n",
             motor, mu_s, n);
    fixture_open_text(f, "deactivating", text);
}

static double holding_force(const lsa_system *sys, double F, double slope)
{
    double force = NAN;
    lsa_law_error err = {{0}, 0};
    int rc = lsa_motor_holding_force(sys, F, slope, &force, &err);
    if (rc != 0) fail_msg("F_deact(%g N, slope %g): %s", F, slope, err.text);
    assert_false(err.set);
    return force;
}

/* Coulomb: F_deact = F (μ cos θ0 - sin θ0)/(cos θ0 + μ sin θ0), which
 * balances eq. (2) at rest, F_um (1 + μ y') + F (y' - μ) = 0. */
static void coulomb_holding_force(void **state)
{
    (void)state;
    fixture f;
    fixture_open(&f, "tests/solver/models/steep-deactivating.yaml", NULL, 0);
    lsa_system *sys = &f.system;
    /* θ0 = 30° (a rounded latch entered at u = R/2), μ = 0.2. */
    sys->latch.mu = 0.2;
    double c = sqrt(3.0) / 2.0, sn = 0.5, F = 4.45;
    double hold = holding_force(sys, F, 1.0 / sqrt(3.0));
    assert_close(hold, F * (0.2 * c - sn) / (c + 0.2 * sn), 1e-14, "F_deact at 30 degrees");
    assert_true(hold < 0); /* pushing the latch in */
    /* Frictionless 3-4-5 latch: -F tan θ0; a very steep one, → -F/μ. */
    sys->latch.mu = 0.0;
    assert_close(holding_force(sys, 10.0, 0.75), -7.5, 1e-14, "frictionless F_deact");
    sys->latch.mu = 0.5;
    c = 1.0 / sqrt(1.0 + 1e4);
    sn = 100.0 * c;
    assert_close(holding_force(sys, 2.0, 100.0), 2.0 * (0.5 * c - sn) / (c + 0.5 * sn), 1e-13,
                 "steep F_deact");
    /* y_L'(0) ≤ μ: friction alone holds (≥ 0); just steeper: a tiny push. */
    sys->latch.mu = 0.2;
    assert_true(holding_force(sys, F, 0.1) > 0);
    assert_true(holding_force(sys, F, 0.2) >= 0);
    double tiny = holding_force(sys, F, nextafter(0.2, 1.0));
    assert_true(tiny < 0 && tiny > -1e-12);
    fixture_close(&f);
}

/* Under the soft law the holding force solves
 *   F cos θ0 + F_sp sin θ0 = μ_s N (N/N0)^n,  N = F_sp cos θ0 - F sin θ0
 * in [-F_sp tan θ0, 0] (§9.4); n = 0 is Coulomb's closed form with μ_s. */
static void soft_law_holding_force(void **state)
{
    (void)state;
    const double F_sp = 4.45;
    fixture f;
    open_deactivating(&f, "deactivating_motor", 0.05, -0.35);
    lamsa_latch_geometry g;
    assert_int_equal(lsa_latch_geometry(&f.system, 0.0, &g), 0);
    double slope = g.slope, cos0 = 1.0 / sqrt(1.0 + slope * slope), sin0 = slope * cos0;
    assert_true(slope > 0.3 && slope < 1.0);
    double hold = holding_force(&f.system, F_sp, slope);
    double normal = F_sp * cos0 - hold * sin0;
    assert_true(hold < 0 && hold > -F_sp * slope);
    assert_close(hold * cos0 + F_sp * sin0, 0.05 * normal * pow(normal, -0.35), 1e-12,
                 "soft-law F_deact balance");
    fixture_close(&f);
    const double mu_s[] = {0.0, 0.05, 0.2, 0.6};
    for (size_t i = 0; i < sizeof mu_s / sizeof mu_s[0]; i++) {
        open_deactivating(&f, "deactivating_motor", mu_s[i], 0.0);
        double coulomb = F_sp * (mu_s[i] - slope) / (1.0 + mu_s[i] * slope);
        hold = holding_force(&f.system, F_sp, slope);
        if (coulomb >= 0) /* friction alone holds */
            assert_true(hold == 0.0);
        else
            assert_close(hold, coulomb, 1e-13, "n = 0 F_deact is Coulomb's");
        fixture_close(&f);
    }
}

/* The motor releases a soft latch: the run conserves energy (§9.5) with
 * W_um < 0 (the motor pushed in while it held), and a latch whose static
 * friction alone holds (n = 0, μ_s > y_L'(0)) is latch_stuck. */
static void deactivating_motor_releases_a_soft_latch(void **state)
{
    (void)state;
    fixture f;
    open_deactivating(&f, "deactivating_motor", 0.05, -0.35);
    fixture_run(&f);
    const lsa_result *r = &f.lamsa;
    assert_int_equal(r->status, LAMSA_STATUS_OK);
    assert_true(r->value[LSA_W_UM] < 0 && r->value[LSA_W_FRICTION] > 0);
    double m_L = f.system.latch.mass;
    double lhs = 0.5 * r->effective_mass * r->ydot_takeoff * r->ydot_takeoff +
                 0.5 * m_L * r->xdot_unlatch * r->xdot_unlatch + r->value[LSA_W_FRICTION];
    assert_close(lhs, r->value[LSA_E_SPRING] + r->value[LSA_W_UM], 1e-9, "energy balance");
    fixture_close(&f);
    open_deactivating(&f, "deactivating_motor", 0.9, 0.0);
    fixture_run(&f);
    assert_int_equal(f.lamsa.status, LAMSA_STATUS_LATCH_STUCK);
    assert_non_null(strstr(f.lamsa.reason, "deactivating_motor"));
    fixture_close(&f);
}

/* A holding motor built against ABI 1.1 computes a Coulomb holding force
 * from the loaded state's mu: with a law it is refused, naming both. */
static void holding_motor_of_abi_1_1_with_a_law_is_refused(void **state)
{
    (void)state;
    fixture f;
    open_deactivating(&f, "deactivating_motor_v1_1", 0.05, -0.35);
    fixture_run(&f);
    assert_int_equal(f.lamsa.status, LAMSA_STATUS_SOLVER_FAILED);
    assert_non_null(strstr(f.lamsa.reason, "deactivating_motor_v1_1, ABI 1.1"));
    assert_non_null(strstr(f.lamsa.reason, "soft_friction_latch"));
    fixture_close(&f);
}

/* Two starts that used to fail (a random model each): a weak power law
 * (n = -0.05) on a heavy load puts the fold, N0 (A/((1+n) μ_k |B|))^(1/n),
 * below every double where the latch leaves its flat start (B ≈ 0); and
 * a friction-limited latch starting on its steep part, where rounding of
 * y = y0 + y_L(0) - y_L(0) put the start a few ulps below rise 0. */
static void fold_below_every_double(void **state)
{
    (void)state;
    const char *sets[] = {"latch.n=-0.05"};
    check_friction_energy(TABLE_A1_SOFT, sets, 1);
}

static void friction_limited_start_on_the_steep_part(void **state)
{
    (void)state;
    fixture f;
    fixture_open_text(&f, "steep start",
                      "name: steep start\n"
                      "loading_motor: {plugin: linear_motor, F_max: 23.2512, range: 0.00148369,"
                      " v_max: 4.03114}\n"
                      "unlatching_motor: {plugin: hill_muscle, F_max: 0.0735272, v_max: 0.276801,"
                      " L_opt: 0.00908294, r_act: 928.923}\n"
                      "spring: {plugin: standard_linear_solid, k_0: 3376.88, k_inf: 995.58,"
                      " eta: 0.129989, mass: 5.06884e-05}\n"
                      "latch: {plugin: soft_friction_latch, radius: 0.000242942, mu_s: 0.0311514,"
                      " mu_k: 0.019385, n: -0.777312, N0: 0.287249, mass: 0.00879368,"
                      " runway: -0.000215666}\n"
                      "load: {plugin: point_mass, mass: 0.000180801, EMA: 1.6411,"
                      " lever_mass: 0.00120952}\n"
                      "solver: {rtol: 1e-08, atol: 1e-14}\n");
    fixture_run(&f);
    assert_int_equal(f.lamsa.status, LAMSA_STATUS_OK);
    assert_int_equal(f.lamsa.loading_limit, LSA_LIMIT_FRICTION);
    assert_true(f.lamsa.value[LSA_T_L] > 0);
    fixture_close(&f);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(coulomb_law_is_rounded_latch_shallow),
        cmocka_unit_test(coulomb_law_is_rounded_latch_steep),
        cmocka_unit_test(latch_of_abi_1_1_is_coulomb),
        cmocka_unit_test(energy_balance_coulomb),
        cmocka_unit_test(energy_balance_soft_law),
        cmocka_unit_test(holding_force_limits_loading),
        cmocka_unit_test(flat_latch_holds_everything),
        cmocka_unit_test(finger_snap_without_friction_fails_to_load),
        cmocka_unit_test(finger_snap_releases_instantly_below_mu_inst),
        cmocka_unit_test(finger_snap_holds_contact_above_mu_inst),
        cmocka_unit_test(finger_snap_corner_maximum),
        cmocka_unit_test(friction_jam_coulomb_and_law),
        cmocka_unit_test(hostile_law_is_a_status),
        cmocka_unit_test(coulomb_holding_force),
        cmocka_unit_test(soft_law_holding_force),
        cmocka_unit_test(deactivating_motor_releases_a_soft_latch),
        cmocka_unit_test(holding_motor_of_abi_1_1_with_a_law_is_refused),
        cmocka_unit_test(fold_below_every_double),
        cmocka_unit_test(friction_limited_start_on_the_steep_part),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
