/* declaring.c — test plugins that declare as many internal states and
 * breakpoints as their parameters say: declaring_spring (F = -k y) and
 * declaring_motor (a constant pull F_max over `range`).  The host must
 * refuse counts it has no room for with an error naming the component,
 * and never integrate or cut them silently.  The states do nothing (zero
 * rates); the breakpoints are at 1, 2, 3, ... ms. */
#include <math.h>
#include <stdlib.h>

#include "lamsa/plugin.h"

struct lamsa_instance {
    double stiffness_or_force; /* k (N/m) of the spring, F_max (N) of the motor */
    uint32_t states;
    uint32_t breakpoints;
};

/* The counts are doubles in the parameter table: up to UINT32_MAX. */
#define DECLARED_COUNTS                                                                            \
    {"states", "", 0.0, 0.0, 4294967295.0, 0, "how many internal states it declares"},             \
    {                                                                                              \
        "breakpoints", "", 0.0, 0.0, 4294967295.0, 0, "how many breakpoints it reports"            \
    }

static const lamsa_param spring_params[] = {
    {"k", "N/m", 2000.0, 0.0, INFINITY, LAMSA_PARAM_MIN_EXCLUSIVE, "stiffness"},
    DECLARED_COUNTS,
};
static const lamsa_param motor_params[] = {
    {"F_max", "N", 0.25, 0.0, INFINITY, LAMSA_PARAM_MIN_EXCLUSIVE, "the constant pull"},
    DECLARED_COUNTS,
};

static lamsa_instance *create(const lamsa_host *host, const double *values)
{
    (void)host;
    lamsa_instance *self = malloc(sizeof *self);
    if (!self) return NULL;
    *self = (lamsa_instance){values[0], (uint32_t)values[1], (uint32_t)values[2]};
    return self;
}

static void destroy(lamsa_instance *self) { free(self); }

static uint32_t state_count(const lamsa_instance *self) { return self->states; }

static void state_initial(const lamsa_instance *self, const lamsa_loaded_state *loaded,
                          double *state)
{
    (void)loaded;
    for (uint32_t i = 0; i < self->states; i++) state[i] = 0.0;
}

static void state_derivative(const lamsa_instance *self, double t, double q, double qdot,
                             const double *state, double *rate)
{
    (void)t, (void)q, (void)qdot, (void)state;
    for (uint32_t i = 0; i < self->states; i++) rate[i] = 0.0;
}

static uint32_t breakpoints(const lamsa_instance *self, double *times, uint32_t capacity)
{
    for (uint32_t i = 0; i < self->breakpoints && i < capacity; i++) times[i] = 1e-3 * (i + 1);
    return self->breakpoints;
}

static double spring_force(const lamsa_instance *self, double t, double y, double ydot,
                           const double *state)
{
    (void)t, (void)ydot, (void)state;
    return -self->stiffness_or_force * y; /* Hooke's law */
}

static double motor_force(const lamsa_instance *self, double t, double x, double xdot,
                          const double *state)
{
    (void)t, (void)xdot, (void)state;
    return x < 0.005 ? self->stiffness_or_force : 0.0; /* constant pull over its range */
}

static double no_mass(const lamsa_instance *self)
{
    (void)self;
    return 0.0;
}
static double unbounded(const lamsa_instance *self)
{
    (void)self;
    return INFINITY;
}
static double motor_range(const lamsa_instance *self)
{
    (void)self;
    return 0.005;
}

static const lamsa_spring_api spring = {sizeof(lamsa_spring_api), spring_force, no_mass, unbounded};
static const lamsa_motor_api motor = {sizeof(lamsa_motor_api),
                                      LAMSA_ROLE_LOADING | LAMSA_ROLE_UNLATCHING, 0u, motor_force,
                                      motor_range};

#define DECLARING(component_kind, component_name, table)                                           \
    LAMSA_COMPONENT_HEAD, .kind = component_kind, .name = component_name, .version = "1.0.0",      \
                          .summary = "test: declares states and breakpoints",                      \
                          .citation = "lamsa test suite", LAMSA_PARAM_TABLE(table),                \
                          .create = create, .destroy = destroy, .state_count = state_count,        \
                          .state_initial = state_initial, .state_derivative = state_derivative,    \
                          .breakpoints = breakpoints

static const lamsa_component declaring_spring = {
    DECLARING(LAMSA_KIND_SPRING, "declaring_spring", spring_params), .spring = &spring};
static const lamsa_component declaring_motor = {
    DECLARING(LAMSA_KIND_MOTOR, "declaring_motor", motor_params), .motor = &motor};

LAMSA_EXPORT const lamsa_component *LAMSA_PLUGIN_ENTRY(uint32_t index)
{
    return index == 0 ? &declaring_spring : index == 1 ? &declaring_motor : NULL;
}
