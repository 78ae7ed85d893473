/* bench_simulate.c — wall-time benchmark of one LaMSA and one
 * direct-actuation simulation of a model (see bench/README.md).
 *
 * Eight measurements: {lamsa, direct} × {the model file's tolerances, the
 * model.md §7 defaults} × {components dlopened as plugins, the same sources linked
 * in statically}.  Each is warmed up, then timed in several repetitions of
 * at least seconds/repetitions of wall time each, the repetitions of all
 * eight interleaved round-robin so that drift of a shared machine touches
 * each alike.  One workspace serves every run (reusing the integrator
 * memory is part of what is measured).  Reported per measurement: median
 * and min µs per simulation over the repetitions, right-hand-side
 * evaluations per simulation; and the process's peak RSS.  Two checks end
 * the run: the plugin and the static path give bit-identical results, and
 * every repeated run of a measurement equals its first (workspace reuse
 * changes nothing). */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <time.h>

#include "base/diag.h"
#include "host/registry.h"
#include "model/model.h"
#include "solver/simulate.h"
#include "system/system.h"

#ifndef LAMSA_BENCH_MODEL
#define LAMSA_BENCH_MODEL "models/cook2022-table-a1.yaml"
#endif
#ifndef LAMSA_BENCH_PLUGIN_DIR
#define LAMSA_BENCH_PLUGIN_DIR "plugins"
#endif
#ifndef LAMSA_BENCH_BUILDTYPE
#define LAMSA_BENCH_BUILDTYPE "unknown"
#endif

/* The built-in plugins' entry points, renamed at compile time with
 * -DLAMSA_PLUGIN_ENTRY=bench_entry_<name> (bench/meson.build). */
const lamsa_component *bench_entry_hill_muscle(uint32_t index);
const lamsa_component *bench_entry_linear_motor(uint32_t index);
const lamsa_component *bench_entry_exponential_spring(uint32_t index);
const lamsa_component *bench_entry_rounded_latch(uint32_t index);
const lamsa_component *bench_entry_point_mass(uint32_t index);

static const struct {
    const char *label;
    lamsa_plugin_entry_fn entry;
} static_components[] = {
    {"static:hill_muscle", bench_entry_hill_muscle},
    {"static:linear_motor", bench_entry_linear_motor},
    {"static:exponential_spring", bench_entry_exponential_spring},
    {"static:rounded_latch", bench_entry_rounded_latch},
    {"static:point_mass", bench_entry_point_mass},
};
#define N_STATIC (sizeof static_components / sizeof static_components[0])

static const char usage[] =
    "usage: bench_simulate [options]\n"
    "  --model PATH        model file (default " LAMSA_BENCH_MODEL ")\n"
    "  --seconds S         timed wall time per measurement, s (default 1)\n"
    "  --repetitions N     repetitions per measurement (default 5; >= 1)\n"
    "  --warmup S          warm-up wall time per measurement, s (default 0.1;\n"
    "                      0: only the one untimed reference run)\n"
    "  --runs N            a fixed N simulations per repetition instead of\n"
    "                      --seconds (for instruction counts, bench/README.md)\n"
    "  --loading L         only plugin or static components (default both)\n"
    "  --system S          only lamsa or direct (default both)\n"
    "  --tolerance T       only model or default (default both)\n"
    "  --method NAME       solver.method, the integrator backend (arkode or\n"
    "                      dopri5; default the model's)\n"
    "  --plugin-path DIRS  plugin directories (default $LAMSA_PLUGIN_PATH, else\n"
    "                      " LAMSA_BENCH_PLUGIN_DIR ")\n"
    "  --json              print one JSON object instead of the table\n"
    "  --help\n"
    "exit status: 0 done (and the plugin and static results agree), 1 a\n"
    "simulation failed or the results differ, 2 bad arguments or model\n";

typedef struct options {
    const char *model, *plugin_path;
    const lsa_integrator_type *method; /* NULL: the model's            */
    double seconds, warmup;
    int repetitions, json;
    long runs;                      /* > 0: fixed count per repetition */
    int loading, system, tolerance; /* index selected, -1: all         */
} options;

/* ---- one way of providing the components: plugins or static ---- */

typedef struct provider {
    const char *name; /* "plugin", "static" */
    lsa_registry *registry;
    lsa_model model;
    lsa_system system;
    lsa_diag diag; /* outlives the system: its components report here */
    int model_loaded, system_created;
    double setup_us; /* registry + model load + system create, one shot */
} provider;

enum { SYS_LAMSA, SYS_DIRECT, SYS_COUNT };
enum { TOL_MODEL, TOL_DEFAULT, TOL_COUNT };
enum { PROV_PLUGIN, PROV_STATIC, PROV_COUNT };

static const char *const system_names[SYS_COUNT] = {"lamsa", "direct"};
static const char *const tol_names[TOL_COUNT] = {"model", "default"};
static const char *const prov_names[PROV_COUNT] = {"plugin", "static"};

typedef struct measurement {
    provider *prov;
    int sys, tol;
    lsa_solver_settings settings;
    lsa_result reference; /* the warm-up's first result        */
    double *us_per_sim;   /* per repetition                      */
    long sims;            /* timed simulations, all repetitions  */
    double timed_s;       /* timed wall time, all repetitions    */
    double median, min;
    int active;    /* selected by --loading/--system/--tolerance */
    int mismatch;  /* a later run differed from reference */
    char why[512]; /* how (the first time)                 */
} measurement;

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* Peak resident set size, KiB: getrusage's ru_maxrss, and Linux's VmHWM
 * (-1 where /proc is absent).  ru_maxrss survives execve, so under a
 * launcher that forks from a big process (meson test is Python) it reports
 * the launcher's peak; VmHWM is this program image's own. */
typedef struct rss {
    long maxrss, hwm;
} rss;

static rss peak_rss(void)
{
    rss r = {-1, -1};
    struct rusage ru;
    if (getrusage(RUSAGE_SELF, &ru) == 0) r.maxrss = ru.ru_maxrss; /* KiB on Linux */
    FILE *f = fopen("/proc/self/status", "r");
    if (f) {
        char line[256];
        while (fgets(line, sizeof line, f))
            if (strncmp(line, "VmHWM:", 6) == 0) r.hwm = strtol(line + 6, NULL, 10);
        fclose(f);
    }
    return r;
}

static void print_diag(const lsa_diag *d)
{
    for (size_t i = 0; i < d->count; i++) fprintf(stderr, "bench_simulate: %s\n", d->messages[i]);
}

static lsa_registry *open_static_registry(lsa_diag *d)
{
    lsa_registry *r = lsa_registry_new();
    if (!r) return NULL;
    for (size_t i = 0; i < N_STATIC; i++)
        if (lsa_registry_add(r, static_components[i].entry, static_components[i].label, d) != 0)
            lsa_diag_error(d, (lsa_pos){static_components[i].label, 0, 0}, "no component added");
    return r;
}

static lsa_registry *open_plugin_registry(const options *o, lsa_diag *d)
{
    const char *dir = o->plugin_path;
    if (!dir || !*dir) dir = getenv("LAMSA_PLUGIN_PATH");
    if (!dir || !*dir) dir = LAMSA_BENCH_PLUGIN_DIR;
    const char *dirs[1] = {dir};
    return lsa_registry_open(dirs, 1, d);
}

static void provider_close(provider *p)
{
    if (p->system_created) lsa_system_destroy(&p->system);
    if (p->model_loaded) lsa_model_free(&p->model);
    lsa_registry_close(p->registry);
    lsa_diag_free(&p->diag);
    p->system_created = p->model_loaded = 0;
    p->registry = NULL;
}

static int provider_open(provider *p, const char *name, const options *o)
{
    memset(p, 0, sizeof *p);
    p->name = name;
    lsa_diag *d = &p->diag;
    lsa_diag_init(d);
    double t0 = now_s();
    p->registry =
        strcmp(name, "static") == 0 ? open_static_registry(d) : open_plugin_registry(o, d);
    if (p->registry && d->errors == 0 &&
        lsa_model_load(o->model, p->registry, NULL, 0, &p->model, d) == 0) {
        p->model_loaded = 1;
        if (lsa_model_system_create(&p->system, &p->model, NULL, d) == 0) p->system_created = 1;
    }
    p->setup_us = 1e6 * (now_s() - t0);
    if (p->registry && p->system_created && d->errors == 0) return 0;
    print_diag(d);
    fprintf(stderr, "bench_simulate: setting up the %s components failed\n", name);
    provider_close(p);
    return -1;
}

/* ---- comparing results bit for bit ---- */

static int same_bits(double a, double b) { return memcmp(&a, &b, sizeof a) == 0; }

/* 1 if identical; otherwise 0 with what differs in why. */
static int results_identical(const lsa_result *a, const lsa_result *b, char *why, size_t n)
{
    if (a->status != b->status) {
        snprintf(why, n, "status %s vs %s", lsa_status_name(a->status), lsa_status_name(b->status));
        return 0;
    }
    if (a->present != b->present) {
        snprintf(why, n, "metric sets differ (0x%x vs 0x%x)", (unsigned)a->present,
                 (unsigned)b->present);
        return 0;
    }
    for (int m = 0; m < LSA_METRIC_COUNT; m++)
        if (lsa_result_has(a, (lsa_metric)m) && !same_bits(a->value[m], b->value[m])) {
            snprintf(why, n, "%s %.17g vs %.17g", lsa_metric_table[m].name, a->value[m],
                     b->value[m]);
            return 0;
        }
    if (a->rhs_evals != b->rhs_evals) {
        snprintf(why, n, "rhs_evals %ld vs %ld", a->rhs_evals, b->rhs_evals);
        return 0;
    }
    if (!same_bits(a->xdot_unlatch, b->xdot_unlatch) ||
        !same_bits(a->ydot_takeoff, b->ydot_takeoff) ||
        !same_bits(a->effective_mass, b->effective_mass)) {
        snprintf(why, n, "raw quantities (xdot_unlatch, ydot_takeoff, m_eff) differ");
        return 0;
    }
    if (strcmp(a->reason, b->reason) != 0) {
        snprintf(why, n, "reasons differ");
        return 0;
    }
    return 1;
}

/* ---- running ---- */

static int simulate(measurement *m, lsa_workspace *w, lsa_result *r)
{
    const lsa_system *sys = &m->prov->system;
    return m->sys == SYS_LAMSA ? lsa_simulate_lamsa(sys, &m->settings, w, r, NULL)
                               : lsa_simulate_direct(sys, &m->settings, w, r, NULL);
}

static void describe(const measurement *m, char *buf, size_t n)
{
    snprintf(buf, n, "%s %s at %s tolerance (rtol %g, atol %g)", m->prov->name,
             system_names[m->sys], tol_names[m->tol], m->settings.rtol, m->settings.atol);
}

static int report_failure(const measurement *m)
{
    char what[160];
    describe(m, what, sizeof what);
    fprintf(stderr, "bench_simulate: %s: simulation returned an error\n", what);
    print_diag(&m->prov->diag);
    return -1;
}

static void check_repeat(measurement *m, const lsa_result *r, const char *which)
{
    char why[200];
    if (m->mismatch || results_identical(&m->reference, r, why, sizeof why)) return;
    char what[160];
    describe(m, what, sizeof what);
    snprintf(m->why, sizeof m->why, "%s: %s run differs from the first: %s", what, which, why);
    m->mismatch = 1;
}

/* The reference run, then (warm-up > 0) runs until `seconds` have passed,
 * at least three in all. */
static int warm_up(measurement *m, lsa_workspace *w, double seconds)
{
    lsa_result r = {0};
    if (simulate(m, w, &m->reference) != 0) return report_failure(m);
    if (seconds <= 0) return 0;
    double t0 = now_s();
    for (int n = 1; n < 3 || now_s() - t0 < seconds; n++) {
        if (simulate(m, w, &r) != 0) return report_failure(m);
        check_repeat(m, &r, "a warm-up");
    }
    return 0;
}

/* One repetition: simulate until `seconds` of wall time have passed, or
 * exactly `runs` times if runs > 0. */
static int repetition(measurement *m, lsa_workspace *w, double seconds, long runs, int rep)
{
    lsa_result r = {0};
    long n = 0;
    double t0 = now_s(), t;
    do {
        if (simulate(m, w, &r) != 0) return report_failure(m);
        n++;
        t = now_s();
    } while (runs > 0 ? n < runs : t - t0 < seconds);
    m->us_per_sim[rep] = 1e6 * (t - t0) / (double)n;
    m->sims += n;
    m->timed_s += t - t0;
    check_repeat(m, &r, "a timed");
    return 0;
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static void summarise(measurement *m, int reps)
{
    double *sorted = malloc((size_t)reps * sizeof *sorted);
    if (!sorted) {
        m->median = m->min = NAN;
        return;
    }
    memcpy(sorted, m->us_per_sim, (size_t)reps * sizeof *sorted);
    qsort(sorted, (size_t)reps, sizeof *sorted, cmp_double);
    m->min = sorted[0];
    m->median = reps % 2 ? sorted[reps / 2] : 0.5 * (sorted[reps / 2 - 1] + sorted[reps / 2]);
    free(sorted);
}

/* ---- output ---- */

static void json_string(FILE *f, const char *s)
{
    fputc('"', f);
    for (; s && *s; s++) {
        unsigned char c = (unsigned char)*s;
        if (c == '"' || c == '\\')
            fprintf(f, "\\%c", c);
        else if (c < 0x20)
            fprintf(f, "\\u%04x", c);
        else
            fputc(c, f);
    }
    fputc('"', f);
}

typedef struct summary {
    const options *opt;
    const provider *prov; /* [PROV_COUNT] */
    const measurement *m; /* [PROV_COUNT][SYS_COUNT][TOL_COUNT] */
    const char *model_name;
    rss rss_setup, rss_warm, rss_end; /* KiB */
    int pairs;                        /* plugin/static pairs compared */
    int pairs_identical;              /* 1: all compared pairs agree  */
    char pair_why[300];
    int repeatable; /* 1: every run equal to its first */
    char repeat_why[600];
} summary;

static const measurement *at(const summary *s, int p, int sys, int tol)
{
    return &s->m[(p * SYS_COUNT + sys) * TOL_COUNT + tol];
}

/* The integrator of the measurements (one for all: --method or the model's). */
static const char *integrator_name(const summary *s)
{
    for (int i = 0; i < PROV_COUNT * SYS_COUNT * TOL_COUNT; i++)
        if (s->m[i].active) return s->m[i].settings.method->name;
    return "";
}

static void print_table(const summary *s)
{
    const options *o = s->opt;
    printf("lamsa simulation benchmark: %s (%s), integrator %s\n", s->model_name, o->model,
           integrator_name(s));
    if (o->runs > 0)
        printf("build: %s, %s; %d repetitions of %ld simulations per measurement, "
               "warm-up %.3g s; CLOCK_MONOTONIC\n",
               LAMSA_BENCH_BUILDTYPE, __VERSION__, o->repetitions, o->runs, o->warmup);
    else
        printf("build: %s, %s; %d repetitions of >= %.3g s per measurement "
               "(>= %.3g s timed), warm-up %.3g s; CLOCK_MONOTONIC\n",
               LAMSA_BENCH_BUILDTYPE, __VERSION__, o->repetitions, o->seconds / o->repetitions,
               o->seconds, o->warmup);
    printf("\n%-7s %-7s %-8s %-13s %11s %11s %10s %8s  %s\n", "loading", "system", "tol",
           "rtol/atol", "median us", "min us", "rhs evals", "sims", "status");
    for (int p = 0; p < PROV_COUNT; p++)
        for (int sys = 0; sys < SYS_COUNT; sys++)
            for (int tol = 0; tol < TOL_COUNT; tol++) {
                const measurement *m = at(s, p, sys, tol);
                if (!m->active) continue;
                char tols[32];
                snprintf(tols, sizeof tols, "%.0e/%.0e", m->settings.rtol, m->settings.atol);
                printf("%-7s %-7s %-8s %-13s %11.1f %11.1f %10ld %8ld  %s\n", prov_names[p],
                       system_names[sys], tol_names[tol], tols, m->median, m->min,
                       m->reference.rhs_evals, m->sims, lsa_status_name(m->reference.status));
            }
    if (s->pairs) {
        printf("\nstatic / plugin (median):");
        for (int sys = 0; sys < SYS_COUNT; sys++)
            for (int tol = 0; tol < TOL_COUNT; tol++)
                if (at(s, PROV_PLUGIN, sys, tol)->active && at(s, PROV_STATIC, sys, tol)->active)
                    printf("  %s/%s %.3f", system_names[sys], tol_names[tol],
                           at(s, PROV_STATIC, sys, tol)->median /
                               at(s, PROV_PLUGIN, sys, tol)->median);
        printf("\n");
    } else {
        printf("\n");
    }
    printf("setup (registry + model load + system create, one shot):");
    for (int p = 0; p < PROV_COUNT; p++)
        if (s->prov[p].registry) printf(" %s %.0f us", prov_names[p], s->prov[p].setup_us);
    printf("\npeak RSS (VmHWM): %ld KiB after setup, %ld after warm-up, %ld at the end; "
           "getrusage ru_maxrss at the end: %ld KiB\n",
           s->rss_setup.hwm, s->rss_warm.hwm, s->rss_end.hwm, s->rss_end.maxrss);
    if (!s->pairs)
        printf("check plugin vs static: skipped (needs both loadings)\n");
    else if (s->pairs_identical)
        printf("check plugin vs static: identical in %d of %d pairs (status, %d metrics, "
               "rhs_evals, raw quantities; bit for bit): OK\n",
               s->pairs, s->pairs, LSA_METRIC_COUNT);
    else
        printf("check plugin vs static: FAILED: %s\n", s->pair_why);
    if (s->repeatable)
        printf("check repeated runs: every run equal to its measurement's first: OK\n");
    else
        printf("check repeated runs: FAILED: %s\n", s->repeat_why);
}

static void print_json(const summary *s)
{
    const options *o = s->opt;
    printf("{\n  \"model\": ");
    json_string(stdout, s->model_name);
    printf(",\n  \"file\": ");
    json_string(stdout, o->model);
    printf(",\n  \"integrator\": ");
    json_string(stdout, integrator_name(s));
    printf(",\n  \"buildtype\": ");
    json_string(stdout, LAMSA_BENCH_BUILDTYPE);
    printf(",\n  \"compiler\": ");
    json_string(stdout, __VERSION__);
    printf(",\n  \"seconds\": %.6g,\n  \"runs\": %ld,\n  \"repetitions\": %d,\n"
           "  \"warmup_seconds\": %.6g,\n",
           o->runs > 0 ? 0.0 : o->seconds, o->runs > 0 ? o->runs : 0, o->repetitions, o->warmup);
    printf("  \"measurements\": [\n");
    int first = 1;
    for (int p = 0; p < PROV_COUNT; p++)
        for (int sys = 0; sys < SYS_COUNT; sys++)
            for (int tol = 0; tol < TOL_COUNT; tol++) {
                const measurement *m = at(s, p, sys, tol);
                if (!m->active) continue;
                printf("%s    {\"loading\": \"%s\", \"system\": \"%s\", \"tolerance\": \"%s\", "
                       "\"rtol\": %.6g, \"atol\": %.6g, \"status\": \"%s\", "
                       "\"rhs_evals\": %ld, \"us_per_sim_median\": %.6g, "
                       "\"us_per_sim_min\": %.6g, \"sims\": %ld, \"timed_seconds\": %.6g, "
                       "\"us_per_sim\": [",
                       first ? "" : ",\n", prov_names[p], system_names[sys], tol_names[tol],
                       m->settings.rtol, m->settings.atol, lsa_status_name(m->reference.status),
                       m->reference.rhs_evals, m->median, m->min, m->sims, m->timed_s);
                for (int r = 0; r < o->repetitions; r++)
                    printf("%s%.6g", r ? ", " : "", m->us_per_sim[r]);
                printf("]}");
                first = 0;
            }
    printf("\n  ],\n  \"setup_us\": {");
    first = 1;
    for (int p = 0; p < PROV_COUNT; p++)
        if (s->prov[p].registry) {
            printf("%s\"%s\": %.6g", first ? "" : ", ", prov_names[p], s->prov[p].setup_us);
            first = 0;
        }
    printf("},\n  \"peak_rss_kib\": {\"vmhwm_after_setup\": %ld, \"vmhwm_after_warmup\": %ld, "
           "\"vmhwm_end\": %ld, \"ru_maxrss_end\": %ld},\n",
           s->rss_setup.hwm, s->rss_warm.hwm, s->rss_end.hwm, s->rss_end.maxrss);
    printf("  \"plugin_vs_static\": {\"pairs\": %d, \"identical\": %s", s->pairs,
           !s->pairs            ? "null"
           : s->pairs_identical ? "true"
                                : "false");
    if (s->pairs && !s->pairs_identical) {
        printf(", \"difference\": ");
        json_string(stdout, s->pair_why);
    }
    printf("},\n  \"repeatable\": {\"identical\": %s", s->repeatable ? "true" : "false");
    if (!s->repeatable) {
        printf(", \"difference\": ");
        json_string(stdout, s->repeat_why);
    }
    printf("}\n}\n");
}

/* ---- arguments ---- */

static int parse_double(const char *opt, const char *s, double *out, double lo)
{
    char *end;
    errno = 0;
    double v = strtod(s, &end);
    if (errno || end == s || *end || !(v >= lo) || !isfinite(v)) {
        fprintf(stderr, "bench_simulate: %s wants a number >= %g, not '%s'\n", opt, lo, s);
        return -1;
    }
    *out = v;
    return 0;
}

static int pick(const char *opt, const char *v, const char *const *names, int n)
{
    for (int i = 0; i < n; i++)
        if (strcmp(v, names[i]) == 0) return i;
    fprintf(stderr, "bench_simulate: %s wants %s or %s, not '%s'\n", opt, names[0], names[1], v);
    return -1;
}

static int parse_args(int argc, char **argv, options *o)
{
    *o = (options){LAMSA_BENCH_MODEL, NULL, NULL, 1.0, 0.1, 5, 0, 0, -1, -1, -1};
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        const char *v = i + 1 < argc ? argv[i + 1] : NULL;
        int takes = strcmp(a, "--model") == 0 || strcmp(a, "--seconds") == 0 ||
                    strcmp(a, "--repetitions") == 0 || strcmp(a, "--warmup") == 0 ||
                    strcmp(a, "--plugin-path") == 0 || strcmp(a, "--runs") == 0 ||
                    strcmp(a, "--loading") == 0 || strcmp(a, "--system") == 0 ||
                    strcmp(a, "--tolerance") == 0 || strcmp(a, "--method") == 0;
        if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) {
            fputs(usage, stdout);
            exit(0);
        } else if (strcmp(a, "--json") == 0) {
            o->json = 1;
            continue;
        } else if (!takes) {
            fprintf(stderr, "bench_simulate: unknown argument '%s'\n%s", a, usage);
            return -1;
        }
        if (!v) {
            fprintf(stderr, "bench_simulate: %s needs a value\n", a);
            return -1;
        }
        i++;
        if (strcmp(a, "--model") == 0)
            o->model = v;
        else if (strcmp(a, "--plugin-path") == 0)
            o->plugin_path = v;
        else if (strcmp(a, "--method") == 0) {
            if (!(o->method = lsa_integrator_type_find(v))) {
                fprintf(stderr, "bench_simulate: --method wants arkode or dopri5, not '%s'\n", v);
                return -1;
            }
        } else if (strcmp(a, "--seconds") == 0) {
            if (parse_double(a, v, &o->seconds, 1e-6) != 0) return -1;
        } else if (strcmp(a, "--warmup") == 0) {
            if (parse_double(a, v, &o->warmup, 0.0) != 0) return -1;
        } else if (strcmp(a, "--loading") == 0) {
            if ((o->loading = pick(a, v, prov_names, PROV_COUNT)) < 0) return -1;
        } else if (strcmp(a, "--system") == 0) {
            if ((o->system = pick(a, v, system_names, SYS_COUNT)) < 0) return -1;
        } else if (strcmp(a, "--tolerance") == 0) {
            if ((o->tolerance = pick(a, v, tol_names, TOL_COUNT)) < 0) return -1;
        } else if (strcmp(a, "--runs") == 0) {
            double r;
            if (parse_double(a, v, &r, 1.0) != 0 || r != floor(r) || r > 1e9) {
                fprintf(stderr, "bench_simulate: --runs wants an integer 1..1e9\n");
                return -1;
            }
            o->runs = (long)r;
        } else {
            double r;
            if (parse_double(a, v, &r, 1.0) != 0 || r != floor(r) || r > 1000) {
                fprintf(stderr, "bench_simulate: --repetitions wants an integer 1..1000\n");
                return -1;
            }
            o->repetitions = (int)r;
        }
    }
    return 0;
}

int main(int argc, char **argv)
{
    options o;
    if (parse_args(argc, argv, &o) != 0) return 2;

    provider prov[PROV_COUNT];
    memset(prov, 0, sizeof prov);
    const char *model_name = NULL;
    for (int p = 0; p < PROV_COUNT; p++) {
        if (o.loading >= 0 && o.loading != p) continue;
        if (provider_open(&prov[p], prov_names[p], &o) != 0) {
            for (int q = 0; q < p; q++) provider_close(&prov[q]);
            return 2;
        }
        model_name = prov[p].model.name;
    }

    enum { NM = PROV_COUNT * SYS_COUNT * TOL_COUNT };
    measurement m[NM];
    memset(m, 0, sizeof m);
    int rc = 0;
    lsa_workspace *w = lsa_workspace_new(); /* one for every run */
    if (!w) rc = 1;
    for (int i = 0; i < NM && rc == 0; i++) {
        int p = i / (SYS_COUNT * TOL_COUNT);
        m[i].prov = &prov[p];
        m[i].sys = (i / TOL_COUNT) % SYS_COUNT;
        m[i].tol = i % TOL_COUNT;
        m[i].active = (o.loading < 0 || o.loading == p) && (o.system < 0 || o.system == m[i].sys) &&
                      (o.tolerance < 0 || o.tolerance == m[i].tol);
        if (!m[i].active) continue;
        /* The model file's settings; "default" replaces its tolerances by
         * the model.md §7 defaults (max_steps, samples stay the model's). */
        m[i].settings = m[i].prov->model.solver;
        if (m[i].tol == TOL_DEFAULT) {
            lsa_solver_settings d;
            lsa_solver_settings_default(&d);
            m[i].settings.rtol = d.rtol;
            m[i].settings.atol = d.atol;
        }
        if (o.method) m[i].settings.method = o.method;
        m[i].us_per_sim = calloc((size_t)o.repetitions, sizeof *m[i].us_per_sim);
        if (!m[i].us_per_sim) rc = 1;
    }

    summary s = {&o, prov, m, model_name, peak_rss(), {-1, -1}, {-1, -1}, 0, 0, "", 1, ""};

    for (int i = 0; i < NM && rc == 0; i++)
        if (m[i].active && warm_up(&m[i], w, o.warmup) != 0) rc = 1;
    s.rss_warm = peak_rss();
    /* Round-robin: repetition r of every measurement before repetition r+1,
     * so that a slow spell of the machine touches every measurement alike. */
    for (int r = 0; r < o.repetitions && rc == 0; r++)
        for (int i = 0; i < NM && rc == 0; i++)
            if (m[i].active && repetition(&m[i], w, o.seconds / o.repetitions, o.runs, r) != 0)
                rc = 1;

    if (rc == 0) {
        s.rss_end = peak_rss();
        for (int i = 0; i < NM; i++) {
            if (!m[i].active) continue;
            summarise(&m[i], o.repetitions);
            if (m[i].mismatch && s.repeatable) {
                s.repeatable = 0;
                snprintf(s.repeat_why, sizeof s.repeat_why, "%s", m[i].why);
            }
        }
        s.pairs_identical = 1;
        for (int sys = 0; sys < SYS_COUNT; sys++)
            for (int tol = 0; tol < TOL_COUNT; tol++) {
                const measurement *a = at(&s, PROV_PLUGIN, sys, tol);
                const measurement *b = at(&s, PROV_STATIC, sys, tol);
                if (!a->active || !b->active) continue;
                s.pairs++;
                char why[200];
                if (s.pairs_identical &&
                    !results_identical(&a->reference, &b->reference, why, sizeof why)) {
                    s.pairs_identical = 0;
                    snprintf(s.pair_why, sizeof s.pair_why, "%s at %s tolerance: %s",
                             system_names[sys], tol_names[tol], why);
                }
            }
        if (o.json)
            print_json(&s);
        else
            print_table(&s);
        if (!s.pairs_identical || !s.repeatable) rc = 1;
    }

    for (int i = 0; i < NM; i++) free(m[i].us_per_sim);
    lsa_workspace_free(w);
    for (int p = PROV_COUNT - 1; p >= 0; p--)
        if (prov[p].registry) provider_close(&prov[p]);
    return rc;
}
