/* SPDX-License-Identifier: MIT */
/*
 * test_my_load — checks the built my_load module against its equations
 * (my_load.c): m_load = m (1 + C_a), mechanical advantage 1.
 * Usage: test_my_load MODULE.so.  Change the expected values with the
 * equations; derive them by hand, never from the plugin's output.
 */
#include "harness.h"

int main(int argc, char **argv)
{
    void *handle = NULL;
    const lamsa_component *c = argc == 2 ? harness_load(argv[1], &handle) : NULL;
    if (!c || c->kind != LAMSA_KIND_LOAD || !c->load) return 1;
    CHECK(strcmp(c->name, "my_load") == 0);

    lamsa_instance *in_air = harness_create(c, NULL, 0.0); /* 10 g, C_a 0 */
    lamsa_instance *in_water = harness_create(c, "added_mass_coefficient", 0.5);
    if (in_air && in_water) {
        CHECK_CLOSE(c->load->effective_mass(in_air, -0.001), 0.01, 1e-15);
        /* a sphere in water: half its own mass added, 15 g */
        CHECK_CLOSE(c->load->effective_mass(in_water, -0.001), 0.015, 1e-15);
        CHECK(c->load->ema(in_water) == 1.0);
    }
    if (in_air) c->destroy(in_air);
    if (in_water) c->destroy(in_water);
    dlclose(handle);
    return harness_result();
}
