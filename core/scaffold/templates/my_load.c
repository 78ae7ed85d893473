/* SPDX-License-Identifier: MIT */
/*
 * my_load — a lamsa load plugin (kind load), scaffolded by
 * `lamsa new-plugin`: a body accelerated through a fluid, which drags the
 * fluid's added mass along with it,
 *
 *   m_load = m (1 + C_a),
 *
 * the mass (kg) the spring accelerates along its displacement y (lamsa's
 * model.md §6.4), C_a being the added-mass coefficient (0.5 for a sphere).
 * Replace the equations with your load's; keep the comment naming their
 * source.
 */
#include <lamsa/plugin.h>
#include <lamsa/sdk/instance.h>
#include <math.h>

/* What create keeps of the parameter values (SI units). */
struct lamsa_instance {
    double m_load; /* mass along y, body and added fluid, kg */
};

/* The parameter table: one row per model-file key, in the order of the
 * values create receives.  The host checks every value against min/max
 * and the flags before create sees it (docs/plugin-abi.md). */
enum { P_MASS, P_ADDED_MASS_COEFFICIENT, P_COUNT };

static const lamsa_param params[P_COUNT] = {
    {"mass", "kg", 0.01, 0.0, INFINITY, LAMSA_PARAM_MIN_EXCLUSIVE, "Mass of the body."},
    {"added_mass_coefficient", "", 0.0, 0.0, INFINITY, 0u,
     "Added mass of the surrounding fluid over the body's mass, C_a "
     "(0: in air; 0.5: a sphere in water)."},
};

/* m (1 + C_a): the body plus the fluid it must set moving (added mass,
 * e.g. Vogel 1994, Life in Moving Fluids, ch. 16). */
static lamsa_instance *create(const lamsa_host *host, const double *values)
{
    lamsa_instance load = {
        .m_load = values[P_MASS] * (1.0 + values[P_ADDED_MASS_COEFFICIENT]),
    };
    return lamsa_instance_copy(host, &load, sizeof load);
}

/* Constant: y is unused. */
static double effective_mass(const lamsa_instance *self, double y)
{
    (void)y;
    return self->m_load;
}

/* The body moves with the spring's end: mechanical advantage 1. */
static double load_ema(const lamsa_instance *self)
{
    (void)self;
    return 1.0;
}

static const lamsa_load_api load_api = {
    .struct_size = sizeof(lamsa_load_api), .effective_mass = effective_mass, .ema = load_ema,
    /* Optional members (geometric_force, end_kinematics, kinetic_energy,
     * range) left NULL take the host's defaults: docs/plugin-abi.md. */
};

static const lamsa_component descriptor = {
    LAMSA_COMPONENT_HEAD,
    .kind = LAMSA_KIND_LOAD,
    .name = "my_load",
    .version = "0.1.0",
    .summary = "Body in a fluid, with its added mass (scaffold)",
    .citation = "lamsa new-plugin scaffold; cite your source here",
    LAMSA_PARAM_TABLE(params),
    .create = create,
    .destroy = lamsa_instance_free,
    .load = &load_api,
};

/* The one exported symbol: lamsa_plugin_descriptor(0) is this component. */
LAMSA_PLUGIN_SINGLE(descriptor)
