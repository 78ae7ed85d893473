/* test_invariants.c — model.md §8 invariants and the statuses of model.md §2–§3,
 * checked against closed forms (never against lamsa's own output). */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>

#include <cmocka.h>

#include "fixture.h"

#define TABLE_A1 "models/cook2022-table-a1.yaml"

/* ½ m_eff ẏ_to² + ½ m_L ẋ(t_L)² = E_spring + W_um + ½ m_L v0² (model.md §8). */
static void check_energy_balance(const fixture *f, double rel)
{
    const lsa_result *r = &f->lamsa;
    assert_int_equal(r->status, LAMSA_STATUS_OK);
    double m_L = f->system.latch.mass, v0 = f->system.latch.v0;
    double lhs = 0.5 * r->effective_mass * r->ydot_takeoff * r->ydot_takeoff +
                 0.5 * m_L * r->xdot_unlatch * r->xdot_unlatch;
    double rhs = r->value[LSA_E_SPRING] + r->value[LSA_W_UM] + 0.5 * m_L * v0 * v0;
    assert_close(lhs, rhs, rel, "energy balance");
}

static void energy_balance_frictionless(void **state)
{
    (void)state;
    const char *masses[] = {"load.mass=1e-4", "load.mass=1e-3", "load.mass=1e-2", "load.mass=0.1",
                            "load.mass=1"};
    for (size_t i = 0; i < sizeof masses / sizeof *masses; i++) {
        const char *sets[] = {masses[i]};
        fixture f;
        fixture_open(&f, TABLE_A1, sets, 1);
        fixture_run(&f);
        check_energy_balance(&f, 1e-8);
        fixture_close(&f);
    }
}

/* With v0 > 0 the latch's initial kinetic energy enters the balance. */
static void energy_balance_with_latch_velocity(void **state)
{
    (void)state;
    const char *sets[] = {"latch.v0=0.05"};
    fixture f;
    fixture_open(&f, TABLE_A1, sets, 1);
    fixture_run(&f);
    check_energy_balance(&f, 1e-8);
    fixture_close(&f);
}

/* Near a rounded latch's vertical edge (model.md §6.3): very light loads stay
 * in contact until the load is almost at the edge (rise → R), where x is a
 * singular coordinate; the energy balance must still hold. */
static void energy_balance_up_to_the_vertical_edge(void **state)
{
    (void)state;
    const char *masses[] = {"load.mass=1e-6", "load.mass=1e-7", "load.mass=1e-8"};
    for (size_t i = 0; i < sizeof masses / sizeof *masses; i++) {
        const char *sets[] = {masses[i], "spring.mass=0"};
        fixture f;
        fixture_open(&f, TABLE_A1, sets, 2);
        fixture_run(&f);
        double rise = f.lamsa.value[LSA_Y_UNLATCH] - f.lamsa.value[LSA_Y0];
        assert_true(rise > 0.9 * 2.0e-4); /* within 10 % of R from the edge */
        check_energy_balance(&f, 1e-8);
        fixture_close(&f);
    }
}

/* Friction dissipates: the left side is strictly smaller (model.md §8). */
static void friction_dissipates(void **state)
{
    (void)state;
    const char *sets[] = {"latch.mu=0.02"};
    fixture f;
    fixture_open(&f, TABLE_A1, sets, 1);
    fixture_run(&f);
    const lsa_result *r = &f.lamsa;
    assert_int_equal(r->status, LAMSA_STATUS_OK);
    double m_L = f.system.latch.mass;
    double lhs = 0.5 * r->effective_mass * r->ydot_takeoff * r->ydot_takeoff +
                 0.5 * m_L * r->xdot_unlatch * r->xdot_unlatch;
    assert_true(lhs < r->value[LSA_E_SPRING] + r->value[LSA_W_UM] - 1e-9);
    fixture_close(&f);
}

/* Loading is quasi-static: the loading motor's v_max and r_act leave
 * every LaMSA metric unchanged (model.md §8, paper Fig. 3). */
static void loading_motor_dynamics_do_not_matter(void **state)
{
    (void)state;
    fixture base;
    fixture_open(&base, TABLE_A1, NULL, 0);
    fixture_run(&base);
    const char *variants[][2] = {{"loading_motor.v_max=0.5", "loading_motor.r_act=10"},
                                 {"loading_motor.v_max=.inf", "loading_motor.r_act=.inf"}};
    for (size_t v = 0; v < 2; v++) {
        fixture f;
        fixture_open(&f, TABLE_A1, variants[v], 2);
        fixture_run(&f);
        assert_int_equal(f.lamsa.status, LAMSA_STATUS_OK);
        for (int m = 0; m < LSA_METRIC_COUNT; m++)
            assert_close(f.lamsa.value[m], base.lamsa.value[m], 1e-12, lsa_metric_table[m].name);
        fixture_close(&f);
    }
    fixture_close(&base);
}

/* Constant force F over range L from rest: v = sqrt(2 F L / m),
 * t = sqrt(2 L m / F), a_max = F/m, P_max = F v (model.md §8). */
static void constant_force_direct_actuation(void **state)
{
    (void)state;
    fixture f;
    fixture_open(&f, "tests/solver/models/constant-force.yaml", NULL, 0);
    fixture_run(&f);
    const double F = 20, L = 0.003, m = 0.01;
    assert_int_equal(f.direct.status, LAMSA_STATUS_OK);
    assert_close(f.direct.value[LSA_V_TO], sqrt(2 * F * L / m), 1e-9, "v_to");
    assert_close(f.direct.value[LSA_T_TO], sqrt(2 * L * m / F), 1e-9, "t_to");
    assert_close(f.direct.value[LSA_A_MAX], F / m, 1e-12, "a_max");
    assert_close(f.direct.value[LSA_P_MAX], F * sqrt(2 * F * L / m), 1e-9, "P_max");
    assert_close(f.direct.value[LSA_KE_MAX], F * L, 1e-9, "KE_max");
    fixture_close(&f);
}

/* ∫_0^L F(y) dy for the loading motor at rest and full activation, by
 * Simpson's rule on 2^16 intervals (F smooth on [0, L]: exact to ~1e-18). */
static double motor_work(const lsa_system *sys, double L)
{
    const lsa_part *motor = lsa_loading_motor(sys);
    const int n = 1 << 16;
    double h = L / n, sum = 0.0;
    for (int i = 0; i <= n; i++) {
        double w = i == 0 || i == n ? 1.0 : i % 2 ? 4.0 : 2.0;
        sum += w * lsa_motor_force(motor, INFINITY, i * h, 0.0, NULL);
    }
    return sum * h / 3.0;
}

/* Direct actuation by a force of position only (the Table A1 muscle with
 * v_max = r_act = ∞) takes off at the end of its range, where the force
 * stops depending on y (docs/solver.md): by the work-energy theorem
 * ½ m v_to² = ∫_0^range F dy.  The step that locates the range end has
 * stages past it; dopri5 re-steps to the located end, so that v_to is a
 * step's end (2.6e-11 off at rtol 1e-10; it was 2.4e-9 from the
 * interpolant), ARKODE's is its interpolant's (5e-10). */
static void takeoff_at_range_end_by_work(void **state)
{
    (void)state;
    const char *sets[] = {"loading_motor.v_max=.inf", "loading_motor.r_act=.inf"};
    fixture f;
    fixture_open(&f, TABLE_A1, sets, 2);
    fixture_run(&f);
    assert_int_equal(f.direct.status, LAMSA_STATUS_OK);
    double range = lsa_motor_range(lsa_loading_motor(&f.system)), m = 0.01;
    double v = sqrt(2 * motor_work(&f.system, range) / m);
    int restepped = f.model.solver.method == lsa_integrator_dopri5;
    assert_close(f.direct.value[LSA_V_TO], v, restepped ? 1e-10 : 2e-9, "v_to");
    fixture_close(&f);
}

static lamsa_status lamsa_status_with(const char *const *sets, size_t n, fixture *f)
{
    fixture_open(f, TABLE_A1, sets, n);
    fixture_run(f);
    return f->lamsa.status;
}

/* model.md §3: μ F_sp(y0) ≥ F_um on a flat latch with v0 = 0 never starts. */
static void latch_stuck_by_friction(void **state)
{
    (void)state;
    const char *sets[] = {"latch.mu=0.1"}; /* 0.1 × 4.43 N > 0.25 N */
    fixture f;
    assert_int_equal(lamsa_status_with(sets, 1, &f), LAMSA_STATUS_LATCH_STUCK);
    assert_true(lsa_result_has(&f.lamsa, LSA_Y0));
    assert_false(lsa_result_has(&f.lamsa, LSA_T_TO));
    fixture_close(&f);
}

static void loading_failed_below_min_latching_dist(void **state)
{
    (void)state;
    const char *sets[] = {"latch.min_latching_dist=0.0025"}; /* |y0| ≈ 2.01 mm */
    fixture f;
    assert_int_equal(lamsa_status_with(sets, 1, &f), LAMSA_STATUS_LOADING_FAILED);
    fixture_close(&f);
}

/* A latch sloped at x = 0 (negative runway) steeper than μ cannot hold. */
static void loading_failed_latch_too_steep(void **state)
{
    (void)state;
    const char *sets[] = {"latch.runway=-1e-4", "latch.mu=0.5"}; /* slope 1/√3 > 0.5 */
    fixture f;
    assert_int_equal(lamsa_status_with(sets, 2, &f), LAMSA_STATUS_LOADING_FAILED);
    fixture_close(&f);
}

/* max_latching_dist clips y0 (model.md §2 check 3), and E_spring follows the
 * closed form ∫ l_c k0 (e^(-y/l_c) - 1) dy. */
static void max_latching_dist_clips_y0(void **state)
{
    (void)state;
    const char *sets[] = {"latch.max_latching_dist=0.001"};
    fixture f;
    assert_int_equal(lamsa_status_with(sets, 1, &f), LAMSA_STATUS_OK);
    assert_close(f.lamsa.value[LSA_Y0], -0.001, 1e-15, "y0");
    const double lc = 0.010, k0 = 2000, y0 = -0.001;
    double E = lc * k0 * (lc * (exp(-y0 / lc) - 1) + y0); /* ∫_{y0}^0 */
    assert_close(f.lamsa.value[LSA_E_SPRING], E, 1e-12, "E_spring");
    fixture_close(&f);
}

/* Painlevé: den = m_L(1 + μ s) + m s (s - μ) ≤ 0 at x = 0 (model.md §3). */
static void friction_jam_at_start(void **state)
{
    (void)state;
    const char *sets[] = {"latch.runway=-1.9e-4", "latch.mu=5", "load.mass=1"};
    fixture f;
    assert_int_equal(lamsa_status_with(sets, 3, &f), LAMSA_STATUS_FRICTION_JAM);
    fixture_close(&f);
}

/* A fast latch (v0² ≥ F_sp(y0) R / m_eff) unlatches instantaneously. */
static void instantaneous_unlatching(void **state)
{
    (void)state;
    const char *sets[] = {"latch.v0=5"};
    fixture f;
    assert_int_equal(lamsa_status_with(sets, 1, &f), LAMSA_STATUS_OK);
    assert_true(f.lamsa.value[LSA_T_L] == 0.0);
    /* from rest at y0: all stored energy into m_eff */
    double m = f.lamsa.effective_mass;
    assert_close(0.5 * m * f.lamsa.ydot_takeoff * f.lamsa.ydot_takeoff, f.lamsa.value[LSA_E_SPRING],
                 1e-8, "energy");
    fixture_close(&f);
}

/* Reusing a workspace (integrator memory) gives bit-identical results, so
 * numbers never depend on what ran before (sweeps, -o's second pass). */
static void workspace_reuse_is_exact(void **state)
{
    (void)state;
    fixture f;
    fixture_open(&f, TABLE_A1, NULL, 0);
    fixture_run(&f);
    lsa_result lamsa = f.lamsa, direct = f.direct;
    fixture_run(&f); /* again, same workspace, in the same order */
    lsa_result again_direct;
    assert_int_equal(
        lsa_simulate_direct(&f.system, &f.model.solver, f.workspace, &again_direct, NULL),
        0); /* direct after direct */
    for (int m = 0; m < LSA_METRIC_COUNT; m++) {
        if (lsa_result_has(&lamsa, (lsa_metric)m)) assert_true(f.lamsa.value[m] == lamsa.value[m]);
        if (lsa_result_has(&direct, (lsa_metric)m)) {
            assert_true(f.direct.value[m] == direct.value[m]);
            assert_true(again_direct.value[m] == direct.value[m]);
        }
    }
    fixture_close(&f);
}

static int ignore_row(const lsa_sample *row, void *ctx)
{
    (void)row;
    (*(int *)ctx)++;
    return 0;
}

/* Asking for time-series rows does not change a single metric. */
static void series_do_not_change_results(void **state)
{
    (void)state;
    fixture f;
    fixture_open(&f, TABLE_A1, NULL, 0);
    fixture_run(&f);
    int rows = 0;
    lsa_series series = {50, ignore_row, &rows};
    lsa_result lamsa, direct;
    assert_int_equal(lsa_simulate_lamsa(&f.system, &f.model.solver, f.workspace, &lamsa, &series),
                     0);
    assert_int_equal(lsa_simulate_direct(&f.system, &f.model.solver, f.workspace, &direct, &series),
                     0);
    assert_int_equal(rows, 3 * 50); /* two LaMSA phases and direct actuation */
    for (int m = 0; m < LSA_METRIC_COUNT; m++) {
        if (lsa_result_has(&lamsa, (lsa_metric)m)) assert_true(f.lamsa.value[m] == lamsa.value[m]);
        if (lsa_result_has(&direct, (lsa_metric)m))
            assert_true(f.direct.value[m] == direct.value[m]);
    }
    fixture_close(&f);
}

/* A component that returns NaN mid-run: a status naming it, no NaN metric. */
static void faulty_component_is_a_status(void **state)
{
    (void)state;
    fixture f;
    fixture_open(&f, "tests/solver/models/faulty-spring.yaml", NULL, 0);
    fixture_run(&f);
    assert_int_equal(f.lamsa.status, LAMSA_STATUS_SOLVER_FAILED);
    assert_non_null(strstr(f.lamsa.reason, "spring (faulty_spring) returned a non-finite value"));
    assert_false(lsa_result_has(&f.lamsa, LSA_V_MAX));
    assert_int_equal(f.direct.status, LAMSA_STATUS_OK); /* the spring plays no part */
    fixture_close(&f);
}

/* An unlatching motor with an activation ramp: the latch waits at rest
 * until μ F_sp(y0) = F_um(t) = F_max r_act t (model.md §3), then slides. */
static void latch_waits_for_ramping_motor(void **state)
{
    (void)state;
    fixture f;
    fixture_open(&f, "tests/solver/models/muscle-unlatching.yaml", NULL, 0);
    fixture_run(&f);
    assert_int_equal(f.lamsa.status, LAMSA_STATUS_OK);
    const double lc = 0.010, k0 = 2000, y0 = f.lamsa.value[LSA_Y0];
    double F_sp = lc * k0 * (exp(-y0 / lc) - 1); /* exponential spring, model.md §6.2 */
    double t_star = 0.1 * F_sp / (1.0 * 100.0);
    assert_close(f.lamsa.t_release, t_star, 1e-9, "release time");
    assert_true(f.lamsa.value[LSA_T_L] > t_star);
    fixture_close(&f);
}

/* A latch thrown with v0 against friction and no pull comes to rest while
 * still in contact: latch_stuck (model.md §3, the case the reference misses). */
static void sliding_latch_comes_to_rest(void **state)
{
    (void)state;
    const char *sets[] = {"latch.mu=0.1", "latch.v0=0.01", "unlatching_motor.F_max=1e-3"};
    fixture f;
    assert_int_equal(lamsa_status_with(sets, 3, &f), LAMSA_STATUS_LATCH_STUCK);
    assert_non_null(strstr(f.lamsa.reason, "came to rest"));
    fixture_close(&f);
}

/* Heavy load, light latch and strong friction on a latch flat at x = 0:
 * eq. (2)'s denominator m_L(1 + μ s) + m s (s - μ) turns negative just past
 * s ≈ m_L/(m μ), but contact is lost first (model.md §3), so the run is never a
 * friction_jam — trial stages past contact loss must not count. */
static void no_jam_from_trial_stages(void **state)
{
    (void)state;
    const char *masses[] = {"load.mass=1", "load.mass=0.1"};
    for (int i = 0; i < 2; i++) {
        const char *sets[] = {masses[i], "latch.mu=0.2", "unlatching_motor.F_max=5",
                              "latch.mass=1e-5"};
        fixture f;
        lamsa_status s = lamsa_status_with(sets, 4, &f);
        assert_true(s == LAMSA_STATUS_OK || s == LAMSA_STATUS_LATCH_STUCK);
        fixture_close(&f);
    }
}

/* For the Table A1 system, friction μ from 0 to 0.05: take-off kinetic
 * energy falls and the unlatching time rises monotonically. */
static void friction_monotonic(void **state)
{
    (void)state;
    double prev_ke = INFINITY, prev_tl = 0;
    for (int i = 0; i <= 10; i++) {
        char mu[64];
        snprintf(mu, sizeof mu, "latch.mu=%g", 0.005 * i);
        const char *sets[] = {mu};
        fixture f;
        assert_int_equal(lamsa_status_with(sets, 1, &f), LAMSA_STATUS_OK);
        double ke = 0.5 * f.model.component[LSA_ROLE_LOAD].values[0] * f.lamsa.value[LSA_V_TO] *
                    f.lamsa.value[LSA_V_TO];
        assert_true(ke < prev_ke);
        assert_true(f.lamsa.value[LSA_T_L] > prev_tl);
        prev_ke = ke;
        prev_tl = f.lamsa.value[LSA_T_L];
        fixture_close(&f);
    }
}

/* A plugin built against ABI 1.0 (shorter load table, abi_minor 0) loads
 * in a newer host and gives the same physics as the built-in point mass. */
static void plugin_of_older_minor_runs(void **state)
{
    (void)state;
    fixture base, old;
    fixture_open(&base, TABLE_A1, NULL, 0);
    fixture_run(&base);
    fixture_open(&old, "tests/solver/models/point-mass-v1-0.yaml", NULL, 0);
    assert_int_equal(old.system.part[LSA_ROLE_LOAD].desc->abi_minor, 0);
    fixture_run(&old);
    assert_int_equal(old.lamsa.status, LAMSA_STATUS_OK);
    for (int m = 0; m < LSA_METRIC_COUNT; m++) {
        assert_true(old.lamsa.value[m] == base.lamsa.value[m]);
        if (lsa_result_has(&base.direct, (lsa_metric)m))
            assert_true(old.direct.value[m] == base.direct.value[m]);
    }
    fixture_close(&old);
    fixture_close(&base);
}

/* A component reporting a negative mass: a status naming it and the
 * value, not a simulation with nonsense. */
static void invalid_property_is_a_status(void **state)
{
    (void)state;
    const char *sets[] = {"spring.reported_mass=-1"};
    fixture f;
    fixture_open(&f, "tests/solver/models/faulty-spring.yaml", sets, 1);
    fixture_run(&f);
    assert_int_equal(f.lamsa.status, LAMSA_STATUS_SOLVER_FAILED);
    assert_non_null(strstr(f.lamsa.reason, "spring (faulty_spring) reports mass = -1"));
    assert_int_equal(f.lamsa.present, 0);
    assert_int_equal(f.direct.status, LAMSA_STATUS_OK);
    fixture_close(&f);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(energy_balance_frictionless),
        cmocka_unit_test(energy_balance_with_latch_velocity),
        cmocka_unit_test(energy_balance_up_to_the_vertical_edge),
        cmocka_unit_test(friction_dissipates),
        cmocka_unit_test(loading_motor_dynamics_do_not_matter),
        cmocka_unit_test(constant_force_direct_actuation),
        cmocka_unit_test(takeoff_at_range_end_by_work),
        cmocka_unit_test(latch_stuck_by_friction),
        cmocka_unit_test(loading_failed_below_min_latching_dist),
        cmocka_unit_test(loading_failed_latch_too_steep),
        cmocka_unit_test(max_latching_dist_clips_y0),
        cmocka_unit_test(friction_jam_at_start),
        cmocka_unit_test(instantaneous_unlatching),
        cmocka_unit_test(workspace_reuse_is_exact),
        cmocka_unit_test(series_do_not_change_results),
        cmocka_unit_test(faulty_component_is_a_status),
        cmocka_unit_test(invalid_property_is_a_status),
        cmocka_unit_test(latch_waits_for_ramping_motor),
        cmocka_unit_test(sliding_latch_comes_to_rest),
        cmocka_unit_test(no_jam_from_trial_stages),
        cmocka_unit_test(friction_monotonic),
        cmocka_unit_test(plugin_of_older_minor_runs),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
