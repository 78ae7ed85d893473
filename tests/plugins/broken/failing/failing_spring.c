/* failing_spring.c — test plugins for `--isolate` and for lamsa's stdout:
 * a linear spring (F = -k y, model.md §6.2) that, when its parameter `crash`
 * is 1, fails in force once the motion starts (t finite) in the way
 * FAILURE names — so a sweep over `crash` has good rows and failing ones.
 * Built once per FAILURE (meson.build), each a component of its own:
 *   segfault_spring  writes through a null pointer
 *   abort_spring     abort()
 *   exit_spring      exit(3)
 *   hang_spring      never returns
 *   print_spring     printf()s in create and in force (crash 1 or not):
 *                    that must never reach lamsa's stdout
 *   warn_spring      logs a warning in create (crash 1 or not), which
 *                    must stay a warning when a worker process reports
 *                    it (--isolate). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "lamsa/plugin.h"

#define SEGFAULT 1
#define ABORT 2
#define EXIT 3
#define HANG 4
#define PRINT 5
#define WARN 6

#ifndef FAILURE
#error "FAILURE must be defined"
#endif

struct lamsa_instance {
    double k;
    int crash;
    unsigned *prints; /* print_spring: force calls printed (the first 3) */
};

static const lamsa_param params[] = {
    {"k", "N/m", 2000.0, 0.0, INFINITY, LAMSA_PARAM_MIN_EXCLUSIVE, "stiffness"},
    {"crash", "-", 0.0, 0.0, 1.0, 0, "1: fail in force once the motion starts"},
};

static int *volatile nowhere; /* NULL */

static lamsa_instance *create(const lamsa_host *host, const double *values)
{
    lamsa_instance *self = malloc(sizeof *self);
    if (!self) return NULL;
    self->k = values[0];
    self->crash = values[1] == 1.0;
    self->prints = calloc(1, sizeof *self->prints);
    if (!self->prints) {
        free(self);
        return NULL;
    }
    if (FAILURE == PRINT) printf("%s: create, k = %g\n", COMPONENT, self->k);
    if (FAILURE == WARN)
        host->log(host->context, LAMSA_LOG_WARNING, "error: not really, k = %g", self->k);
    return self;
}

static void destroy(lamsa_instance *self)
{
    free(self->prints);
    free(self);
}

static void fail(void)
{
    switch (FAILURE) {
    case SEGFAULT: *nowhere = 1; break;
    case ABORT: abort();
    case EXIT: exit(3);
    case HANG:
        for (volatile unsigned long spin = 0;; spin++) continue;
    default: break;
    }
}

static double force(const lamsa_instance *self, double t, double y, double ydot,
                    const double *state)
{
    (void)ydot, (void)state;
    if (FAILURE == PRINT && (*self->prints)++ < 3) printf("%s: force at y = %g\n", COMPONENT, y);
    if (self->crash && isfinite(t)) fail();
    return -self->k * y;
}

static double mass(const lamsa_instance *self)
{
    (void)self;
    return 0.0;
}
static double range(const lamsa_instance *self)
{
    (void)self;
    return INFINITY;
}

static const lamsa_spring_api spring = {sizeof(lamsa_spring_api), force, mass, range};

static const lamsa_component descriptor = {
    .abi_major = LAMSA_ABI_MAJOR,
    .abi_minor = LAMSA_ABI_MINOR,
    .struct_size = sizeof(lamsa_component),
    .kind = LAMSA_KIND_SPRING,
    .name = COMPONENT,
    .version = "1.0.0",
    .summary = "test: fails when crash = 1",
    .citation = "lamsa test suite",
    .params = params,
    .param_count = 2,
    .param_size = sizeof(lamsa_param),
    .create = create,
    .destroy = destroy,
    .spring = &spring,
};

LAMSA_EXPORT const lamsa_component *LAMSA_PLUGIN_ENTRY(uint32_t index)
{
    return index == 0 ? &descriptor : NULL;
}
