/* test_dopri5.c — the dopri5 backend (core/solver/integrator_dopri5.c) on
 * closed forms: the order of the method and of its dense output (harmonic
 * oscillator), exponential decay within the tolerance, an event located
 * to a few ulps where the interpolant is exact (u = t³), event directions,
 * stop times, and the domain contract of lsa_rhs_fn. */
#include <float.h>
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>

#include <cmocka.h>

#include "solver/integrator.h"

#define PI 3.14159265358979323846

typedef struct counter {
    long calls, outside;
    double wall;  /* u[0] above it is outside the domain (rhs returns 1) */
    double level; /* the event: u[0] = level                              */
} counter;

/* x'' = -x: x = cos t, v = -sin t. */
static int oscillator(double t, const double *u, double *dudt, void *ctx)
{
    (void)t;
    ((counter *)ctx)->calls++;
    dudt[0] = u[1];
    dudt[1] = -u[0];
    return 0;
}

/* u' = -u: u = e^-t. */
static int decay(double t, const double *u, double *dudt, void *ctx)
{
    (void)t;
    ((counter *)ctx)->calls++;
    dudt[0] = -u[0];
    return 0;
}

/* u' = 3t² (u = t³), outside the domain above `wall`. */
static int cubic(double t, const double *u, double *dudt, void *ctx)
{
    counter *c = ctx;
    c->calls++;
    if (u[0] > c->wall) {
        c->outside++;
        return 1;
    }
    dudt[0] = 3 * t * t;
    return 0;
}

static int level_event(double t, const double *u, double *g, void *ctx)
{
    (void)t;
    g[0] = u[0] - ((counter *)ctx)->level;
    return 0;
}

static lsa_integrator *start(const lsa_problem *p, const double *u0, double rtol, double atol)
{
    lsa_integrator *it = lsa_integrator_new(lsa_integrator_dopri5);
    assert_non_null(it);
    assert_int_equal(lsa_integrator_start(it, p, 0.0, u0, rtol, atol), 0);
    return it;
}

/* Steps until a step is not an ordinary one (an event, the stop, a failure). */
static lsa_step_result step_past_ordinary(lsa_integrator *it, double t_stop, double *t, double *u)
{
    lsa_step_result r;
    while ((r = lsa_integrator_step(it, t_stop, t, u)) == LSA_STEP_OK) continue;
    return r;
}

/* Integrates to t_end; the largest error of the step ends and of the
 * dense output at 7 points inside each step, against cos t. */
static void oscillator_errors(double h, double *step_error, double *dense_error)
{
    counter c = {0, 0, INFINITY, 0};
    lsa_problem p = {2, oscillator, 0, NULL, NULL, &c, 1.0, NULL, NULL, 0, NULL};
    double u[2] = {1.0, 0.0}, t = 0.0;
    /* loose tolerances: the steps are the limit h throughout */
    lsa_integrator *it = start(&p, u, 1e-2, 1e-2);
    assert_int_equal(lsa_integrator_set_max_step(it, h), 0);
    *step_error = *dense_error = 0.0;
    const double t_end = 4.0;
    while (t < t_end) {
        lsa_step_result r = lsa_integrator_step(it, t_end, &t, u);
        assert_true(r == LSA_STEP_OK || r == LSA_STEP_STOP);
        *step_error = fmax(*step_error, fabs(u[0] - cos(t)));
        double t0 = lsa_integrator_step_start(it), v[2];
        for (int k = 1; k < 8; k++) {
            double s = t0 + (t - t0) * k / 8.0;
            assert_int_equal(lsa_integrator_dense(it, s, v), 0);
            *dense_error = fmax(*dense_error, fabs(v[0] - cos(s)));
        }
    }
    assert_true(t == t_end);
    lsa_integrator_free(it);
}

/* Halving the step divides the global error by ~2^5 (order 5) and the
 * dense output's by at least 2^4 (its continuous extension is of order 4,
 * HNW §II.6). */
static void order_of_accuracy(void **state)
{
    (void)state;
    double s1, d1, s2, d2;
    oscillator_errors(0.1, &s1, &d1);
    oscillator_errors(0.05, &s2, &d2);
    printf("steps: %.3g -> %.3g (ratio %.1f); dense: %.3g -> %.3g (ratio %.1f)\n", s1, s2, s1 / s2,
           d1, d2, d1 / d2);
    assert_true(s1 / s2 > 25 && s1 / s2 < 40);
    assert_true(d1 / d2 > 14);
    assert_true(s1 < 1e-6);
}

/* e^-t at t = 5 within a few rtol, for three tolerances. */
static void exponential_decay_within_tolerance(void **state)
{
    (void)state;
    const double rtols[3] = {1e-6, 1e-8, 1e-10};
    for (int k = 0; k < 3; k++) {
        counter c = {0, 0, INFINITY, 0};
        lsa_problem p = {1, decay, 0, NULL, NULL, &c, 1.0, NULL, NULL, 0, NULL};
        double u[1] = {1.0}, t = 0.0;
        lsa_integrator *it = start(&p, u, rtols[k], 1e-300);
        while (t < 5.0) assert_true(lsa_integrator_step(it, 5.0, &t, u) >= 0);
        double rel = fabs(u[0] - exp(-5.0)) / exp(-5.0);
        printf("rtol %g: relative error %.3g, %ld evaluations\n", rtols[k], rel, c.calls);
        assert_true(rel < 10 * rtols[k]);
        assert_int_equal(lsa_integrator_rhs_evals(it), c.calls);
        lsa_integrator_free(it);
    }
}

/* u = t³ is a polynomial the continuous extension reproduces, so the
 * event u = 2 lies at t = 2^(1/3) to rounding: located to a few ulps. */
static void event_located_to_full_precision(void **state)
{
    (void)state;
    counter c = {0, 0, INFINITY, 2.0};
    int up = +1;
    lsa_problem p = {1, cubic, 1, level_event, &up, &c, 1.0, NULL, NULL, 0, NULL};
    double u[1] = {0.0}, t = 0.0;
    lsa_integrator *it = start(&p, u, 1e-8, 1e-12);
    assert_int_equal(step_past_ordinary(it, 10.0, &t, u), LSA_STEP_EVENT);
    assert_int_equal(lsa_integrator_events(it)[0], +1);
    double exact = cbrt(2.0);
    printf("event at %.17g, exact %.17g (%.1f ulps)\n", t, exact,
           fabs(t - exact) / (DBL_EPSILON * exact));
    assert_true(fabs(t - exact) <= 4 * DBL_EPSILON * exact);
    assert_true(u[0] - 2.0 >= 0.0); /* reported on the far side of the root */
    lsa_integrator_free(it);
}

/* The first event of x = cos t with direction `dir`: at t_expected. */
static void first_crossing(int dir, double t_expected, int flag)
{
    counter c = {0, 0, INFINITY, 0.0};
    lsa_problem p = {2, oscillator, 1, level_event, &dir, &c, 1.0, NULL, NULL, 0, NULL};
    double u[2] = {1.0, 0.0}, t = 0.0;
    lsa_integrator *it = start(&p, u, 1e-12, 1e-14);
    assert_int_equal(step_past_ordinary(it, 10.0, &t, u), LSA_STEP_EVENT);
    assert_int_equal(lsa_integrator_events(it)[0], flag);
    assert_true(fabs(t - t_expected) < 1e-10);
    /* the rest of that step, then on */
    lsa_step_result r = lsa_integrator_step(it, 10.0, &t, u);
    assert_true(r == LSA_STEP_OK || r == LSA_STEP_EVENT);
    lsa_integrator_free(it);
}

static void event_directions(void **state)
{
    (void)state;
    first_crossing(-1, PI / 2, -1);     /* falling only: cos t at π/2    */
    first_crossing(+1, 3 * PI / 2, +1); /* rising only: the one at 3π/2 */
    first_crossing(0, PI / 2, -1);      /* either: the first            */
}

/* Quantities x = cos t (its minima) and sin t = -v (its maxima). */
static int oscillator_quantities(double t, const double *u, double *g, void *ctx)
{
    (void)t;
    (void)ctx;
    g[0] = u[0];
    g[1] = -u[1];
    return 0;
}

/* The extrema of quantities inside the steps: on [0, 10] cos t has minima
 * at π and 3π, sin t maxima at π/2 and 5π/2 (the start, a maximum of
 * cos t, is no interior extremum); each is reported once, with the value
 * of its quantity exact to the dense output's accuracy. */
static void extrema_of_quantities(void **state)
{
    (void)state;
    counter c = {0, 0, INFINITY, 0.0};
    static const int senses[2] = {-1, +1};
    lsa_problem p = {2, oscillator, 0, oscillator_quantities, NULL, &c, 1.0, NULL, NULL, 2, senses};
    double u[2] = {1.0, 0.0}, t = 0.0;
    lsa_integrator *it = start(&p, u, 1e-12, 1e-14);
    int minima = 0, maxima = 0;
    while (t < 10.0) {
        assert_true(lsa_integrator_step(it, 10.0, &t, u) >= 0);
        const double *rows;
        size_t n = lsa_integrator_extrema(it, &rows);
        for (size_t i = 0; i < n; i++) {
            const double *m = rows + 2 * i;
            if (fabs(m[0] + 1.0) < 1e-12)
                minima++;
            else if (fabs(m[1] - 1.0) < 1e-12)
                maxima++;
            else
                fail_msg("an extremum row (%.17g, %.17g) is neither", m[0], m[1]);
        }
    }
    assert_int_equal(minima, 2);
    assert_int_equal(maxima, 2);
    lsa_integrator_free(it);
}

/* Steps never pass a stop time, reach it exactly, and go on after it. */
static void stop_times(void **state)
{
    (void)state;
    counter c = {0, 0, INFINITY, 0};
    lsa_problem p = {1, decay, 0, NULL, NULL, &c, 1.0, NULL, NULL, 0, NULL};
    double u[1] = {1.0}, t = 0.0;
    lsa_integrator *it = start(&p, u, 1e-10, 1e-14);
    const double stops[3] = {0.3, 0.30000000000000004, 2.0};
    for (int k = 0; k < 3; k++) {
        lsa_step_result r;
        do {
            r = lsa_integrator_step(it, stops[k], &t, u);
            if (r < 0) print_error("%s\n", lsa_integrator_error(it));
            assert_true(t <= stops[k]);
        } while (r == LSA_STEP_OK);
        assert_int_equal(r, LSA_STEP_STOP);
        assert_true(t == stops[k]);
        assert_true(fabs(u[0] - exp(-t)) < 1e-9);
    }
    lsa_integrator_free(it);
}

/* A stage outside the domain shortens the step: the event below the wall
 * is found; a wall with no event before it ends as left_domain. */
static void domain_retry(void **state)
{
    (void)state;
    counter c = {0, 0, 1.05, 1.0};
    int up = +1;
    lsa_problem p = {1, cubic, 1, level_event, &up, &c, 10.0, NULL, NULL, 0, NULL};
    double u[1] = {0.0}, t = 0.0;
    lsa_integrator *it = start(&p, u, 1e-8, 1e-12);
    assert_int_equal(step_past_ordinary(it, 10.0, &t, u), LSA_STEP_EVENT);
    assert_true(fabs(t - 1.0) <= 4 * DBL_EPSILON);
    assert_true(c.outside > 0); /* some stage did cross the wall */

    counter wall = {0, 0, 1.0, 5.0};
    lsa_problem q = {1, cubic, 1, level_event, &up, &wall, 10.0, NULL, NULL, 0, NULL};
    u[0] = 0.0;
    t = 0.0;
    assert_int_equal(lsa_integrator_start(it, &q, 0.0, u, 1e-8, 1e-12), 0);
    lsa_step_result r;
    while ((r = lsa_integrator_step(it, 10.0, &t, u)) == LSA_STEP_OK) assert_true(u[0] <= 1.0);
    assert_int_equal(r, LSA_STEP_FAILED);
    assert_true(lsa_integrator_left_domain(it));
    assert_true(lsa_integrator_error(it)[0] != '\0');
    lsa_integrator_free(it);
}

/* Dense output only inside the last step. */
static void dense_output_bounds(void **state)
{
    (void)state;
    counter c = {0, 0, INFINITY, 0};
    lsa_problem p = {1, decay, 0, NULL, NULL, &c, 1.0, NULL, NULL, 0, NULL};
    double u[1] = {1.0}, t = 0.0, v[1];
    lsa_integrator *it = start(&p, u, 1e-8, 1e-12);
    assert_int_equal(lsa_integrator_step(it, 1.0, &t, u), LSA_STEP_OK);
    double t0 = lsa_integrator_step_start(it), h = lsa_integrator_last_step(it);
    assert_true(t0 == 0.0 && h > 0 && t == t0 + h);
    assert_int_equal(lsa_integrator_dense(it, 0.5 * t, v), 0);
    assert_true(fabs(v[0] - exp(-0.5 * t)) < 1e-9);
    assert_int_equal(lsa_integrator_dense(it, 2.0 * t, v), -1);
    assert_int_equal(lsa_integrator_dense(it, -t, v), -1);
    lsa_integrator_free(it);
}

static void lookup_by_name(void **state)
{
    (void)state;
    assert_ptr_equal(lsa_integrator_type_find("dopri5"), lsa_integrator_dopri5);
    assert_ptr_equal(lsa_integrator_type_find("arkode"), lsa_integrator_arkode);
    assert_null(lsa_integrator_type_find("rk4"));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(order_of_accuracy),
        cmocka_unit_test(exponential_decay_within_tolerance),
        cmocka_unit_test(event_located_to_full_precision),
        cmocka_unit_test(event_directions),
        cmocka_unit_test(extrema_of_quantities),
        cmocka_unit_test(stop_times),
        cmocka_unit_test(domain_retry),
        cmocka_unit_test(dense_output_bounds),
        cmocka_unit_test(lookup_by_name),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
