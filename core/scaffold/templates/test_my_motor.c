/* SPDX-License-Identifier: MIT */
/*
 * test_my_motor — checks the built my_motor module against its equations
 * (my_motor.c): F = max(0, F_max (1 - ẋ/v_max)) for 0 ≤ x ≤ range.
 * Usage: test_my_motor MODULE.so.  Change the expected values with the
 * equations; derive them by hand, never from the plugin's output.
 */
#include "harness.h"

int main(int argc, char **argv)
{
    void *handle = NULL;
    const lamsa_component *c = argc == 2 ? harness_load(argv[1], &handle) : NULL;
    if (!c || c->kind != LAMSA_KIND_MOTOR || !c->motor) return 1;
    CHECK(strcmp(c->name, "my_motor") == 0);
    CHECK(c->motor->roles & LAMSA_ROLE_LOADING);

    lamsa_instance *m = harness_create(c, "F_max", 3.0); /* v_max 5, range 0.005 */
    if (!m) return harness_result();
    lamsa_force_fn force = c->motor->force;
    CHECK_CLOSE(force(m, 0.0, 0.001, 0.0, NULL), 3.0, 1e-15);       /* stall */
    CHECK_CLOSE(force(m, 0.1, 0.001, 2.5, NULL), 3.0 * 0.5, 1e-15); /* v_max/2 */
    CHECK(force(m, 0.0, 0.001, 6.0, NULL) == 0.0);                  /* faster than v_max */
    CHECK(force(m, 0.0, 0.006, 0.0, NULL) == 0.0);                  /* beyond its range */
    CHECK(isnan(force(m, 0.0, NAN, 0.0, NULL)));
    CHECK_CLOSE(c->motor->range(m), 0.005, 1e-15);
    c->destroy(m);

    dlclose(handle);
    return harness_result();
}
