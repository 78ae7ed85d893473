/*
 * minimal_spring.h — a minimal valid linear spring (F = -k y) from which the
 * loader-test plugins are built, each breaking one rule of the ABI.  Not a
 * plugin itself; each .c file here is one module.
 */
#ifndef LAMSA_TEST_MINIMAL_SPRING_H
#define LAMSA_TEST_MINIMAL_SPRING_H

#include <lamsa/plugin.h>

#include <math.h>
#include <stddef.h>
#include <stdlib.h>

struct lamsa_instance {
    double k; /* N/m */
};

static inline lamsa_instance *minimal_create(const lamsa_host *host, const double *values)
{
    lamsa_instance *self = malloc(sizeof *self);
    if (!self) {
        host->error(host->context, NULL, "out of memory");
        return NULL;
    }
    self->k = values[0];
    return self;
}

static inline void minimal_destroy(lamsa_instance *self) { free(self); }

static inline double minimal_force(const lamsa_instance *self, double t, double y, double ydot,
                                   const double *state)
{
    (void)t;
    (void)ydot;
    (void)state;
    return -self->k * y; /* linear spring, model.md §6.2 */
}

static inline double minimal_mass(const lamsa_instance *self)
{
    (void)self;
    return 0.0;
}

static inline double minimal_range(const lamsa_instance *self)
{
    (void)self;
    return INFINITY;
}

#define MINIMAL_SPRING_PARAMS                                                                      \
    static const lamsa_param minimal_params[1] = {                                                 \
        {"k", "N/m", 1000.0, 0.0, INFINITY, LAMSA_PARAM_MIN_EXCLUSIVE,                             \
         "Stiffness of the test spring."},                                                         \
    };

#define MINIMAL_SPRING_API                                                                         \
    static const lamsa_spring_api minimal_spring_api = {                                           \
        .struct_size = sizeof(lamsa_spring_api),                                                   \
        .force = minimal_force,                                                                    \
        .mass = minimal_mass,                                                                      \
        .range = minimal_range,                                                                    \
    };

/* The descriptor, with the fields the test plugins vary as arguments. */
#define MINIMAL_SPRING_DESCRIPTOR(NAME, MAJOR, MINOR, SIZE, CREATE, SPRING)                        \
    static const lamsa_component descriptor = {                                                    \
        .abi_major = (MAJOR),                                                                      \
        .abi_minor = (MINOR),                                                                      \
        .struct_size = (SIZE),                                                                     \
        .kind = LAMSA_KIND_SPRING,                                                                 \
        .name = (NAME),                                                                            \
        .version = "1.0.0",                                                                        \
        .summary = "Loader test spring",                                                           \
        .citation = "none (test)",                                                                 \
        .params = minimal_params,                                                                  \
        .param_count = 1,                                                                          \
        .param_size = sizeof(lamsa_param),                                                         \
        .create = (CREATE),                                                                        \
        .destroy = minimal_destroy,                                                                \
        .spring = (SPRING),                                                                        \
    };

#define MINIMAL_SPRING_ENTRY                                                                       \
    LAMSA_EXPORT const lamsa_component *LAMSA_PLUGIN_ENTRY(uint32_t index)                         \
    {                                                                                              \
        return index == 0 ? &descriptor : NULL;                                                    \
    }

#endif /* LAMSA_TEST_MINIMAL_SPRING_H */
