/* test_regressions.c — runs that used to hang or give wrong numbers, each
 * checked against a closed form, an invariant of model.md §8 or an independent
 * number (docs/solver.md). */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>

#include <cmocka.h>

#include "fixture.h"
#include "solver/budget.h"

#define TABLE_A1 "models/cook2022-table-a1.yaml"

static void assert_within_budget(const fixture *f, const lsa_result *r)
{
    lsa_budget b;
    lsa_budget_init(&b, &f->system, &f->model.solver);
    assert_true(r->rhs_evals <= b.max_evaluations);
}

/* A muscle of 1e-12 N: ARKODE's root search on an extremum function
 * that was DBL_MIN looped for ever.  The run ends, within its budget. */
static void tiny_muscle_force_ends(void **state)
{
    (void)state;
    const char *sets[] = {"loading_motor.F_max=1e-12"};
    fixture f;
    fixture_open(&f, "models/example-two_part_muscle.yaml", sets, 1);
    fixture_run(&f);
    assert_within_budget(&f, &f.lamsa);
    assert_within_budget(&f, &f.direct);
    assert_int_equal(f.direct.status, LAMSA_STATUS_OK);
    assert_true(f.direct.value[LSA_T_TO] > 0 && isfinite(f.direct.value[LSA_V_TO]));
    fixture_close(&f);
}

/* A slow, slowly activating muscle (v_max 1 µm/s, r_act 1e-4/s) used to
 * hang.  LaMSA does not depend on the loading motor's dynamics (model.md §8);
 * direct actuation creeps at no more than v_max to the end of the range,
 * 3 mm (model.md §5: no fixed horizon). */
static void slow_muscle_ends_at_its_range(void **state)
{
    (void)state;
    const char *slow[] = {"loading_motor.v_max=1e-6", "loading_motor.r_act=1e-4"};
    fixture f, a1;
    fixture_open(&f, TABLE_A1, slow, 2);
    fixture_open(&a1, TABLE_A1, NULL, 0);
    fixture_run(&f);
    fixture_run(&a1);
    assert_int_equal(f.lamsa.status, LAMSA_STATUS_OK);
    for (int m = 0; m < LSA_METRIC_COUNT; m++)
        assert_close(f.lamsa.value[m], a1.lamsa.value[m], 1e-9, lsa_metric_table[m].name);
    assert_int_equal(f.direct.status, LAMSA_STATUS_OK);
    double range = 0.010 - 0.7 * 0.010; /* L_initial - 0.7 L_opt, model.md §6.1 */
    assert_true(f.direct.value[LSA_T_TO] >= range / 1e-6);
    assert_true(f.direct.value[LSA_V_TO] <= 1e-6 * (1 + 1e-7));
    assert_true(f.direct.value[LSA_T_TO] < 1.01 * range / 1e-6);
    fixture_close(&a1);
    fixture_close(&f);
}

/* t with y(t) = v (t - τ (1 - e^(-t/τ))) = L, by fixed-point iteration. */
static double linear_motor_takeoff(double v, double tau, double L)
{
    double t = L / v;
    for (int i = 0; i < 100; i++) t = L / v + tau * (1 - exp(-t / tau));
    return t;
}

/* Where 1 - ẏ/v_max rounds to 0 the load used to take off (0.0265 s
 * instead of 0.0510 s): model.md §5, it takes off at the end of the range. */
static void force_velocity_zero_is_not_takeoff(void **state)
{
    (void)state;
    fixture f;
    fixture_open(&f, "tests/solver/models/linear-loading-motor.yaml", NULL, 0);
    fixture_run(&f);
    assert_int_equal(f.direct.status, LAMSA_STATUS_OK);
    double tau = 0.01 * 2.0 / 20.0;
    assert_close(f.direct.value[LSA_T_TO], linear_motor_takeoff(2.0, tau, 0.1), 1e-8, "t_to");
    assert_close(f.direct.value[LSA_V_TO], 2.0, 1e-9, "v_to");
    assert_close(f.direct.value[LSA_A_MAX], 20.0 / 0.01, 1e-9, "a_max (at t = 0)");
    fixture_close(&f);
}

/* Contact lost where a runway meets the curve: the load goes from the flat
 * (ÿ = 0) to free flight, ÿ = F_sp(y0)/m_eff (model.md §3, §4; its y is still
 * y0).  The curved side's y_L'' ẋ² (1291 m/s²) is not an acceleration the
 * load has, nor is the tensile contact force that came with it. */
static int no_tensile_contact(const lsa_sample *row, void *ctx)
{
    (void)ctx;
    if (row->phase == LSA_PHASE_UNLATCHING)
        assert_true(row->load_normal <= 0.0); /* -F_N cos θ, F_N ≥ 0 */
    return 0;
}

static void no_phantom_acceleration_at_the_runway_end(void **state)
{
    (void)state;
    const char *sets[] = {"latch.runway=1e-4", "latch.v0=0.5"};
    fixture f;
    fixture_open(&f, TABLE_A1, sets, 2);
    lsa_series series = {50, no_tensile_contact, NULL};
    assert_int_equal(lsa_simulate_lamsa(&f.system, &f.model.solver, f.workspace, &f.lamsa, &series),
                     0);
    assert_int_equal(f.lamsa.status, LAMSA_STATUS_OK);
    double y0 = f.lamsa.value[LSA_Y0];
    assert_close(f.lamsa.value[LSA_Y_UNLATCH], y0, 1e-12, "y_unlatch (flat runway)");
    double F0 = lsa_spring_force(&f.system, INFINITY, y0, 0.0, NULL);
    assert_close(f.lamsa.value[LSA_A_MAX], F0 / f.lamsa.effective_mass, 1e-9, "a_max");
    assert_close(f.lamsa.value[LSA_A_MAX], 444.79, 1e-5, "a_max (independent)");
    fixture_close(&f);
}

/* A deactivating motor lets a steep rounded latch reach its vertical edge
 * in contact: ARKODE failed (-11) where x - runway rounded onto the edge. */
static void steep_latch_reaches_its_edge(void **state)
{
    (void)state;
    fixture f;
    fixture_open(&f, "tests/solver/models/steep-deactivating.yaml", NULL, 0);
    fixture_run(&f);
    assert_int_equal(f.lamsa.status, LAMSA_STATUS_OK);
    assert_close(f.lamsa.value[LSA_T_L], 3.44558e-3, 2e-6, "t_L (independent)");
    assert_close(f.lamsa.value[LSA_V_TO], 0.323872, 2e-6, "v_to (independent)");
    fixture_close(&f);
}

/* ẋ = v0 e^(-t/τ) never reaches 0: latch_stuck where it falls below 1e-9
 * of v0 (model.md §3), at t = τ ln 1e9 — not solver_failed at the step limit. */
static void creeping_latch_is_stuck(void **state)
{
    (void)state;
    fixture f;
    fixture_open(&f, "tests/solver/models/braking-creep.yaml", NULL, 0);
    fixture_run(&f);
    assert_int_equal(f.lamsa.status, LAMSA_STATUS_LATCH_STUCK);
    double t = NAN;
    const char *at = strstr(f.lamsa.reason, "at t = ");
    assert_non_null(at);
    assert_int_equal(sscanf(at, "at t = %lf", &t), 1);
    double tau = 0.001 * 0.01 / 0.5;
    assert_close(t, tau * log(1e9), 1e-6, "time the latch is at rest");
    assert_true(f.lamsa.rhs_evals < 100000);
    fixture_close(&f);
}

/* The two-part muscle's activation has a floor, q = max(min(r_act t, 1),
 * 0.001) (model.md §6.1): continuous at t = 0, so a muscle whose parallel
 * element is slack and that activates slowly pulls on from t = 0 (it took
 * off at ~1e-51 s, where q had jumped from 0.001 to r_act t). */
static void two_part_muscle_pulls_from_rest(void **state)
{
    (void)state;
    const char *sets[] = {"loading_motor.L_initial=0.0089", "loading_motor.r_act=1"};
    fixture f;
    fixture_open(&f, "models/example-two_part_muscle.yaml", sets, 2);
    fixture_run(&f);
    assert_int_equal(f.direct.status, LAMSA_STATUS_OK);
    /* q = 0.001 until t = 1 ms: the force at rest is 0.001 F_max F_isom, and
     * the load needs at least sqrt(2 m d / F) to move by d. */
    assert_true(f.direct.value[LSA_T_TO] > 1e-6);
    fixture_close(&f);
}

/* A lever shorter than the stroke turns to -90° before the motor stalls:
 * loading_failed naming the load, not NaN at θ = -π/2 (solver_failed). */
static void lever_at_its_limit_fails_loading(void **state)
{
    (void)state;
    const char *sets[] = {"load.L1=0.0015"};
    fixture f;
    fixture_open(&f, "models/example-rotating_mass.yaml", sets, 1);
    fixture_run(&f);
    assert_int_equal(f.lamsa.status, LAMSA_STATUS_LOADING_FAILED);
    assert_non_null(strstr(f.lamsa.reason, "rotating_mass"));
    fixture_close(&f);
}

/* A muscle starting below 0.7 L_opt has no range to move the load in:
 * no_force (it took off at ~1e-48 s, or ran to t = 1e307 s). */
static void muscle_without_range_has_no_force(void **state)
{
    (void)state;
    const char *sets[] = {"loading_motor.L_initial=0.006"};
    fixture f;
    fixture_open(&f, "models/example-two_part_muscle.yaml", sets, 1);
    fixture_run(&f);
    assert_int_equal(f.direct.status, LAMSA_STATUS_NO_FORCE);
    fixture_close(&f);
}

/* A budget that runs out ends the run as solver_failed, naming the phase
 * and the limit. */
static void exhausted_budget_is_a_status(void **state)
{
    (void)state;
    const char *sets[] = {"solver.max_evaluations=500"};
    fixture f;
    fixture_open(&f, TABLE_A1, sets, 1);
    fixture_run(&f);
    assert_int_equal(f.lamsa.status, LAMSA_STATUS_SOLVER_FAILED);
    assert_non_null(strstr(f.lamsa.reason, "work budget exhausted"));
    assert_non_null(strstr(f.lamsa.reason, "solver.max_evaluations"));
    assert_true(f.lamsa.rhs_evals <= 500);
    assert_int_equal(f.direct.status, LAMSA_STATUS_SOLVER_FAILED);
    assert_non_null(strstr(f.direct.reason, "direct actuation: work budget exhausted"));
    fixture_close(&f);
    const char *steps[] = {"solver.max_steps=20"};
    fixture_open(&f, TABLE_A1, steps, 1);
    fixture_run(&f);
    assert_int_equal(f.lamsa.status, LAMSA_STATUS_SOLVER_FAILED);
    assert_non_null(strstr(f.lamsa.reason, "step budget exhausted"));
    fixture_close(&f);
}

/* A prepare that returns what no component may decide (the host's
 * solver_failed, plugin_failed, or no status at all) is solver_failed
 * naming the component; latch_stuck passes. */
static void prepare_cannot_decide_host_statuses(void **state)
{
    (void)state;
    const char *bogus[] = {"spring.prepare_status=6"}, *stuck[] = {"spring.prepare_status=2"};
    fixture f;
    fixture_open(&f, "tests/solver/models/faulty-spring.yaml", bogus, 1);
    fixture_run(&f);
    assert_int_equal(f.lamsa.status, LAMSA_STATUS_SOLVER_FAILED);
    assert_non_null(strstr(f.lamsa.reason, "spring (faulty_spring): prepare returned 6"));
    fixture_close(&f);
    fixture_open(&f, "tests/solver/models/faulty-spring.yaml", stuck, 1);
    fixture_run(&f);
    assert_int_equal(f.lamsa.status, LAMSA_STATUS_LATCH_STUCK);
    fixture_close(&f);
}

/* The same model at a loose and a tight tolerance: both ok, agreeing to
 * the loose one's accuracy (a convergence check). */
static void converges(const char *model, double rel)
{
    const char *loose[] = {"solver.rtol=1e-6"}, *tight[] = {"solver.rtol=1e-11"};
    fixture a, b;
    fixture_open(&a, model, loose, 1);
    fixture_open(&b, model, tight, 1);
    fixture_run(&a);
    fixture_run(&b);
    assert_int_equal(a.lamsa.status, LAMSA_STATUS_OK);
    assert_int_equal(b.lamsa.status, LAMSA_STATUS_OK);
    for (int m = 0; m < LSA_METRIC_COUNT; m++)
        assert_close(a.lamsa.value[m], b.lamsa.value[m], rel, lsa_metric_table[m].name);
    fixture_close(&b);
    fixture_close(&a);
}

/* A step that ends past the end of contact is retried smaller (it was
 * ARKODE's -11, solver_failed). */
static void step_past_contact_end_is_retried(void **state)
{
    (void)state;
    converges("tests/solver/models/heavy-load-jam-edge.yaml", 1e-4);
}

/* Contact lost exactly at the latch's edge: the end state is evaluated on
 * the edge (outside the surface it was zeroed, and no take-off followed). */
static void contact_lost_at_the_edge(void **state)
{
    (void)state;
    converges("tests/solver/models/contact-ends-at-edge.yaml", 1e-4);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(tiny_muscle_force_ends),
        cmocka_unit_test(slow_muscle_ends_at_its_range),
        cmocka_unit_test(force_velocity_zero_is_not_takeoff),
        cmocka_unit_test(no_phantom_acceleration_at_the_runway_end),
        cmocka_unit_test(steep_latch_reaches_its_edge),
        cmocka_unit_test(creeping_latch_is_stuck),
        cmocka_unit_test(two_part_muscle_pulls_from_rest),
        cmocka_unit_test(lever_at_its_limit_fails_loading),
        cmocka_unit_test(muscle_without_range_has_no_force),
        cmocka_unit_test(exhausted_budget_is_a_status),
        cmocka_unit_test(step_past_contact_end_is_retried),
        cmocka_unit_test(contact_lost_at_the_edge),
        cmocka_unit_test(prepare_cannot_decide_host_statuses),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
