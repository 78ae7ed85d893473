/* SPDX-License-Identifier: MIT */
/*
 * my_spring — a lamsa spring plugin (kind spring), scaffolded by
 * `lamsa new-plugin`: a spring that stiffens with displacement,
 *
 *   F_sp(y) = -k y (1 + (y/l_c)²),
 *
 * the force (N) pushing the load towards y = 0 at the spring's displacement
 * y (m; loaded y < 0, so F_sp > 0 there: lamsa's docs/model.md §1).  Replace the
 * equations with your spring's; keep the comment naming their source.
 */
#include <lamsa/plugin.h>
#include <lamsa/sdk/instance.h>
#include <math.h>

/* What create keeps of the parameter values (SI units). */
struct lamsa_instance {
    double k;    /* stiffness at rest, N/m              */
    double l_c;  /* displacement doubling it, m         */
    double mass; /* spring mass, kg                     */
};

/* The parameter table: one row per model-file key, in the order of the
 * values create receives.  The host checks every value against min/max
 * and the flags before create sees it (docs/plugin-abi.md). */
enum { P_K, P_L_C, P_MASS, P_COUNT };

static const lamsa_param params[P_COUNT] = {
    {"k", "N/m", 2000.0, 0.0, INFINITY, LAMSA_PARAM_MIN_EXCLUSIVE, "Stiffness at rest."},
    {"l_c", "m", 0.01, 0.0, INFINITY, LAMSA_PARAM_MIN_EXCLUSIVE | LAMSA_PARAM_INF_OK,
     "Displacement at which the stiffening term equals the linear one "
     "(.inf: a linear spring)."},
    {"mass", "kg", 0.0, 0.0, INFINITY, 0u, "Spring mass (a third of it moves with the load)."},
};

static lamsa_instance *create(const lamsa_host *host, const double *values)
{
    lamsa_instance spring = {
        .k = values[P_K],
        .l_c = values[P_L_C],
        .mass = values[P_MASS],
    };
    return lamsa_instance_copy(host, &spring, sizeof spring);
}

/* F_sp = -k y (1 + (y/l_c)²): Hooke's law with a cubic stiffening term. */
static double spring_force(const lamsa_instance *self, double t, double y, double ydot,
                           const double *state)
{
    (void)t;
    (void)ydot;
    (void)state;
    if (!isfinite(y)) return NAN; /* the host turns NaN into a status naming this plugin */
    double r = y / self->l_c;
    return -self->k * y * (1.0 + r * r);
}

static double spring_mass(const lamsa_instance *self) { return self->mass; }

/* The force grows without bound: the spring can be loaded any distance. */
static double spring_range(const lamsa_instance *self)
{
    (void)self;
    return INFINITY;
}

static const lamsa_spring_api spring_api = {
    .struct_size = sizeof(lamsa_spring_api),
    .force = spring_force,
    .mass = spring_mass,
    .range = spring_range,
};

static const lamsa_component descriptor = {
    LAMSA_COMPONENT_HEAD,
    .kind = LAMSA_KIND_SPRING,
    .name = "my_spring",
    .version = "0.1.0",
    .summary = "Spring stiffening with displacement (scaffold)",
    .citation = "lamsa new-plugin scaffold; cite your source here",
    LAMSA_PARAM_TABLE(params),
    .create = create,
    .destroy = lamsa_instance_free,
    .spring = &spring_api,
};

/* The one exported symbol: lamsa_plugin_descriptor(0) is this component. */
LAMSA_PLUGIN_SINGLE(descriptor)
