/* bench_contact.c — what the contact solve costs per evaluation of the
 * equations of motion during unlatching (docs/solver.md, "Contact under a
 * friction law"), Coulomb against a friction law, and what it does to a
 * whole LaMSA simulation (see bench/README.md).
 *
 * Cases: the Table A1 system with rounded_latch (Coulomb, eq. 2, mu 0.05)
 * and with soft_friction_latch at n = 0 (the same physics through the law
 * path), n = -0.35 with the 10 g load (B < 0: the fold and a grown bracket)
 * and n = -0.35 with a 2 g load (B > 0).  For each: ns per lsa_contact_eval
 * at a state halfway through the latch's first curve, median of several
 * repetitions, and µs and right-hand-side evaluations per simulation. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "base/diag.h"
#include "host/registry.h"
#include "model/model.h"
#include "solver/loading.h"
#include "solver/simulate.h"
#include "solver/unlatching.h"
#include "system/system.h"

#ifndef LAMSA_BENCH_SOURCE_ROOT
#define LAMSA_BENCH_SOURCE_ROOT "."
#endif

#define REPETITIONS 5
#define EVALS_PER_REPETITION 200000
#define SIMULATIONS_PER_REPETITION 20

typedef struct bench_case {
    const char *label;
    const char *model; /* relative to the source root */
    const char *sets[3];
    size_t nsets;
} bench_case;

static const bench_case cases[] = {
    {"coulomb (rounded_latch, mu 0.05)", "models/cook2022-table-a1.yaml", {"latch.mu=0.05"}, 1},
    {"law n = 0 (soft_friction_latch)",
     "models/cook2022-table-a1-soft-latch.yaml",
     {"latch.n=0"},
     1},
    {"law n = -0.35, 10 g (B < 0, fold)",
     "models/cook2022-table-a1-soft-latch.yaml",
     {"latch.n=-0.35"},
     1},
    {"law n = -0.35, 2 g (B > 0)",
     "models/cook2022-table-a1-soft-latch.yaml",
     {"latch.n=-0.35", "load.mass=0.002"},
     2},
};

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int compare_doubles(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static double median(double *v, int n)
{
    qsort(v, (size_t)n, sizeof *v, compare_doubles);
    return v[n / 2];
}

/* ns per contact evaluation at x = R/2 (on the curve), ẋ = 0.1 m/s. */
static double contact_ns(const lsa_system *sys, double y0)
{
    lsa_unlatching c;
    lsa_unlatching_init(&c, sys, y0);
    double u[LSA_MAX_DIM] = {0};
    u[LSA_U_Q] = 1.0e-4;
    u[LSA_U_QDOT] = 0.1;
    double ns[REPETITIONS], sink = 0;
    for (int r = 0; r < REPETITIONS; r++) {
        double t0 = now_s();
        for (int i = 0; i < EVALS_PER_REPETITION; i++) {
            lsa_contact q;
            u[LSA_U_QDOT] = 0.1 + 1e-9 * (i & 7); /* no loop-invariant hoisting */
            if (lsa_contact_eval(&c, 0.0, u, &q) == 0) sink += q.xddot;
        }
        ns[r] = 1e9 * (now_s() - t0) / EVALS_PER_REPETITION;
    }
    if (sink == 0.12345) puts(""); /* keep the evaluations */
    return median(ns, REPETITIONS);
}

/* µs per simulation; *evals: right-hand-side evaluations of one. */
static double simulation_us(const lsa_system *sys, const lsa_solver_settings *s, long *evals)
{
    lsa_workspace *w = lsa_workspace_new();
    lsa_result r;
    double us[REPETITIONS];
    for (int k = 0; k < REPETITIONS; k++) {
        double t0 = now_s();
        for (int i = 0; i < SIMULATIONS_PER_REPETITION; i++)
            lsa_simulate_lamsa(sys, s, w, &r, NULL);
        us[k] = 1e6 * (now_s() - t0) / SIMULATIONS_PER_REPETITION;
    }
    *evals = r.rhs_evals;
    lsa_workspace_free(w);
    return median(us, REPETITIONS);
}

static int run_case(const bench_case *bc, const lsa_registry *registry)
{
    char path[4096];
    snprintf(path, sizeof path, "%s/%s", LAMSA_BENCH_SOURCE_ROOT, bc->model);
    lsa_diag d;
    lsa_diag_init(&d);
    lsa_model model;
    lsa_system sys;
    int rc = -1;
    if (lsa_model_load(path, registry, bc->sets, bc->nsets, &model, &d) == 0) {
        if (lsa_model_system_create(&sys, &model, NULL, &d) == 0) {
            lsa_loaded loaded;
            lsa_load_spring(&sys, &loaded);
            long evals = 0;
            double ns = contact_ns(&sys, loaded.y0);
            double us = simulation_us(&sys, &model.solver, &evals);
            printf("%-36s %10.1f ns/eval %10.1f us/simulation %8ld evals\n", bc->label, ns, us,
                   evals);
            lsa_system_destroy(&sys);
            rc = 0;
        }
        lsa_model_free(&model);
    }
    for (size_t i = 0; i < d.count; i++) fprintf(stderr, "%s\n", d.messages[i]);
    lsa_diag_free(&d);
    return rc;
}

int main(void)
{
    lsa_diag d;
    lsa_diag_init(&d);
    const char *env = getenv("LAMSA_PLUGIN_PATH");
    const char *dirs[8];
    size_t n = 0;
    char *copy = env ? strdup(env) : NULL;
    for (char *save = NULL, *dir = copy ? strtok_r(copy, ":", &save) : NULL; dir && n < 8;
         dir = strtok_r(NULL, ":", &save))
        dirs[n++] = dir;
    lsa_registry *registry = lsa_registry_open(dirs, n, &d);
    int failed = registry == NULL;
    for (size_t i = 0; !failed && i < sizeof cases / sizeof *cases; i++)
        failed = run_case(&cases[i], registry) != 0;
    lsa_registry_close(registry);
    lsa_diag_free(&d);
    free(copy);
    return failed ? 1 : 0;
}
