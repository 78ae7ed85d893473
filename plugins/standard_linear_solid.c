/*
 * standard_linear_solid — a viscoelastic spring (model.md §6.2; Zener's
 * standard linear solid): a spring k1 = k_0 in series with a Kelvin–Voigt
 * unit, a spring k2 parallel to a dashpot eta, with
 *
 *   k2 = k_inf k_0 / (k_0 - k_inf),
 *
 * so that k1 k2 / (k1 + k2) = k_inf: stiffness k_0 at once, k_inf relaxed.
 * The restoring force F (model.md §1 sign: positive pushing towards y = 0) is
 * the one internal ODE state,
 *
 *   dF/dt = -[(k1 + k2) F + k1 k2 y + k1 eta ẏ] / eta,
 *
 * starting fully relaxed at the end of the quasi-static loading,
 * F(0) = -k_inf y0; at t = ∞ (loading) the force is the relaxed -k_inf y.
 */
#include <lamsa/sdk/instance.h>
#include "spring_laws.h"

#include <lamsa/plugin.h>
#include <math.h>

struct lamsa_instance {
    double k1;         /* k_0, the series spring, N/m                 */
    double k_inf;      /* relaxed stiffness k1 k2 / (k1 + k2), N/m    */
    double relax_rate; /* (k1 + k2) / eta, 1/s (0 for a frozen solid) */
    double mass;       /* kg                                          */
};

enum { P_K_0, P_K_INF, P_ETA, P_MASS, P_REST_LENGTH, P_COUNT };

static const lamsa_param params[P_COUNT] = {
    {"k_0", "N/m", NAN, 0.0, INFINITY, LAMSA_PARAM_REQUIRED | LAMSA_PARAM_MIN_EXCLUSIVE,
     "Instantaneous stiffness (the series spring k1)."},
    {"k_inf", "N/m", NAN, 0.0, INFINITY, LAMSA_PARAM_REQUIRED | LAMSA_PARAM_MIN_EXCLUSIVE,
     "Relaxed, long-time stiffness; must be below k_0."},
    {"eta", "N s/m", NAN, 0.0, INFINITY, LAMSA_PARAM_REQUIRED | LAMSA_PARAM_MIN_EXCLUSIVE,
     "Damping coefficient of the dashpot (very large: frozen during release)."},
    {"mass", "kg", 0.0, 0.0, INFINITY, 0u, "Spring mass (a third of it moves with the load)."},
    {"rest_length", "m", 0.01, 0.0, INFINITY, LAMSA_PARAM_MIN_EXCLUSIVE,
     "Stress-free length (informational; the model uses displacements)."},
};

/* k2 = k_inf k_0 / (k_0 - k_inf), model.md §6.2, written k_inf (k_0 / (k_0 -
 * k_inf)) so that it overflows only if k2 itself does (k_0 - k_inf is exact
 * when k_inf is close to k_0). */
static double voigt_stiffness(double k_0, double k_inf) { return k_inf * (k_0 / (k_0 - k_inf)); }

static lamsa_instance *create(const lamsa_host *host, const double *values)
{
    double k_0 = values[P_K_0], k_inf = values[P_K_INF], eta = values[P_ETA];
    if (!(k_inf < k_0)) {
        host->error(host->context, "k_inf",
                    "relaxed stiffness k_inf (%g N/m) must be below the "
                    "instantaneous stiffness k_0 (%g N/m)",
                    k_inf, k_0);
        return NULL;
    }
    double k2 = voigt_stiffness(k_0, k_inf);
    if (!isfinite(k_0 + k2)) {
        host->error(host->context, "k_inf",
                    "k_inf (%g N/m) is too close to k_0 (%g N/m): the "
                    "Kelvin-Voigt stiffness k_inf k_0/(k_0 - k_inf) overflows",
                    k_inf, k_0);
        return NULL;
    }
    double relax_rate = (k_0 + k2) / eta; /* 1/τ of the relaxation */
    if (!isfinite(relax_rate)) {
        host->error(host->context, "eta",
                    "eta = %g N s/m is too small: the relaxation rate "
                    "(k_0 + k2)/eta overflows",
                    eta);
        return NULL;
    }
    lamsa_instance solid = {
        .k1 = k_0,
        .k_inf = k_inf,
        .relax_rate = relax_rate,
        .mass = values[P_MASS],
    };
    return lamsa_instance_copy(host, &solid, sizeof solid);
}

/* The relaxed force -k_inf y (model.md §6.2, t = ∞): the fixed point of the
 * ODE at rest. */
static double relaxed_force(const lamsa_instance *self, double y)
{
    return linear_law_force(self->k_inf, INFINITY, y);
}

/* F_sp: the internal state F during release; relaxed at t = ∞, when the
 * host passes no state (plugin ABI §8, §9).  Without a state at a finite
 * t the force is undefined. */
static double spring_force(const lamsa_instance *self, double t, double y, double ydot,
                           const double *state)
{
    (void)ydot;
    if (state) return isfinite(y) && isfinite(state[0]) ? state[0] : NAN;
    return t == INFINITY ? relaxed_force(self, y) : NAN;
}

static double spring_mass(const lamsa_instance *self) { return self->mass; }

/* No force limit: loadable to any |y| (model.md §6.2). */
static double spring_range(const lamsa_instance *self)
{
    (void)self;
    return INFINITY;
}

static uint32_t state_count(const lamsa_instance *self)
{
    (void)self;
    return 1u; /* the restoring force F */
}

/* Fully relaxed after quasi-static loading, F(0) = -k_inf y0 (model.md §6.2);
 * 0 at the start of direct actuation (loaded = NULL), which has no spring. */
static void state_initial(const lamsa_instance *self, const lamsa_loaded_state *loaded,
                          double *state)
{
    state[0] = loaded ? relaxed_force(self, loaded->y0) : 0.0;
}

/* dF/dt = -[(k1 + k2) F + k1 k2 y + k1 eta ẏ] / eta (model.md §6.2), evaluated
 * as -k1 ẏ - (k1 + k2)/eta · (F + k_inf y), using k1 k2 = k_inf (k1 + k2):
 * the same function, exact at the fixed point F = -k_inf y, ẏ = 0, and
 * without eta·ẏ/eta for a very large eta. */
static void state_derivative(const lamsa_instance *self, double t, double y, double ydot,
                             const double *state, double *rate)
{
    (void)t;
    double lag = state[0] - relaxed_force(self, y); /* F + k_inf y */
    rate[0] = -self->k1 * ydot - self->relax_rate * lag;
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
    .name = "standard_linear_solid",
    .version = "1.0.0",
    .summary = "Viscoelastic spring: k_0 in series with k2 parallel to a "
               "dashpot eta",
    .citation = "Zener 1948 (standard linear solid); Cook et al. 2022, "
                "Integr. Org. Biol. 4:obac032; Didcock et al. 2020",
    LAMSA_PARAM_TABLE(params),
    .create = create,
    .destroy = lamsa_instance_free,
    .state_count = state_count,
    .state_initial = state_initial,
    .state_derivative = state_derivative,
    .spring = &spring_api,
};

LAMSA_PLUGIN_SINGLE(descriptor)
