/* SPDX-License-Identifier: MIT */
/*
 * test_my_latch — checks the built my_latch module against its equations
 * (my_latch.c): y_L = x²/(2R) on 0 ≤ x ≤ width.
 * Usage: test_my_latch MODULE.so.  Change the expected values with the
 * equations; derive them by hand, never from the plugin's output.
 */
#include "harness.h"

int main(int argc, char **argv)
{
    void *handle = NULL;
    const lamsa_component *c = argc == 2 ? harness_load(argv[1], &handle) : NULL;
    if (!c || c->kind != LAMSA_KIND_LATCH || !c->latch) return 1;
    CHECK(strcmp(c->name, "my_latch") == 0);

    lamsa_instance *l = harness_create(c, "width", 4.0e-4); /* R = 2e-4 */
    if (!l) return harness_result();
    lamsa_latch_geometry g;
    CHECK(c->latch->geometry(l, 0.0, &g) == 0);
    CHECK(g.height == 0.0 && g.slope == 0.0);
    CHECK_CLOSE(g.curvature, 1.0 / 2.0e-4, 1e-15);
    /* At x = R: height R/2, slope 1 (45°). */
    CHECK(c->latch->geometry(l, 2.0e-4, &g) == 0);
    CHECK_CLOSE(g.height, 1.0e-4, 1e-15);
    CHECK_CLOSE(g.slope, 1.0, 1e-15);
    CHECK(c->latch->geometry(l, 4.1e-4, &g) != 0); /* off the surface */
    CHECK(c->latch->geometry(l, NAN, &g) != 0);

    lamsa_latch_properties p = {.struct_size = sizeof p};
    c->latch->properties(l, &p);
    CHECK_CLOSE(p.mass, 0.003, 1e-15);
    CHECK(p.mu == 0.0 && p.v0 == 0.0);
    CHECK_CLOSE(p.max_width, 4.0e-4, 1e-15);
    CHECK(isinf(p.max_latching_dist));
    c->destroy(l);
    dlclose(handle);
    return harness_result();
}
