/* SPDX-License-Identifier: MIT */
/*
 * test_my_spring — checks the built my_spring module against its equations
 * (my_spring.c): F_sp = -k y (1 + (y/l_c)²), positive for the loaded y < 0.
 * Usage: test_my_spring MODULE.so.  Change the expected values with the
 * equations; derive them by hand, never from the plugin's output.
 */
#include "harness.h"

int main(int argc, char **argv)
{
    void *handle = NULL;
    const lamsa_component *c = argc == 2 ? harness_load(argv[1], &handle) : NULL;
    if (!c || c->kind != LAMSA_KIND_SPRING || !c->spring) return 1;
    CHECK(strcmp(c->name, "my_spring") == 0);

    lamsa_instance *s = harness_create(c, NULL, 0.0); /* k 2000, l_c 0.01 */
    if (!s) return harness_result();
    lamsa_force_fn force = c->spring->force;
    CHECK(force(s, 0.0, 0.0, 0.0, NULL) == 0.0);
    /* y = -l_c: the cubic term doubles Hooke's force, 2 k l_c = 40 N. */
    CHECK_CLOSE(force(s, 0.0, -0.01, 0.0, NULL), 40.0, 1e-14);
    /* y = -l_c/10: k l_c/10 (1 + 1/100) = 2.02 N, pushing towards 0. */
    CHECK_CLOSE(force(s, 0.0, -0.001, 0.0, NULL), 2.02, 1e-14);
    CHECK_CLOSE(force(s, 0.0, 0.001, 0.0, NULL), -2.02, 1e-14); /* odd */
    CHECK(isnan(force(s, 0.0, NAN, 0.0, NULL)));
    CHECK(c->spring->mass(s) == 0.0);
    CHECK(isinf(c->spring->range(s)));
    c->destroy(s);

    /* l_c = ∞: a linear spring. */
    s = harness_create(c, "l_c", INFINITY);
    if (s) {
        CHECK_CLOSE(force(s, 0.0, -0.01, 0.0, NULL), 20.0, 1e-15);
        c->destroy(s);
    }
    dlclose(handle);
    return harness_result();
}
