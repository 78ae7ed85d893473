/* main.c — the `lamsa` command line (docs/cli.md). */
#define _DEFAULT_SOURCE
#include <errno.h>
#include <getopt.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "lamsa_config.h"
#include "cli/cli_common.h"
#include "cli/commands.h"
#include "base/diag.h"
#include "host/registry.h"
#include "model/model.h"
#include "output/output.h"
#include "solver/simulate.h"
#include "sweep/isolate.h"
#include "system/system.h"

enum {
    EXIT_RESULT = LSA_EXIT_RESULT,
    EXIT_INTERNAL = LSA_EXIT_INTERNAL,
    EXIT_BAD_INPUT = LSA_EXIT_BAD_INPUT
};

static const char usage[] =
    "usage: lamsa run MODEL.yaml [options]   simulate a model (LaMSA and direct actuation)\n"
    "       lamsa list [--plugin-path DIRS]   list the available components\n"
    "       lamsa plugins [--json]            every component's file and ABI, and rejected files\n"
    "       lamsa describe NAME               a component's parameters, kind, version, citation\n"
    "       lamsa describe --markdown         every component, as docs/components.md\n"
    "       lamsa sweep MODEL.yaml [-o OUT.csv]  run the model's sweep: section (see --help "
    "there)\n"
    "       lamsa sensitivity MODEL.yaml      elasticities of every metric (see --help there)\n"
    "       lamsa plot DIR | SWEEP.csv        figures through gnuplot (see --help there)\n"
    "       lamsa new-plugin KIND NAME [DIR]  scaffold a plugin project (see --help there)\n"
    "       lamsa --help | --version\n"
    "\n"
    "options of run:\n"
    "  --json                 print one JSON object with both systems' statuses and metrics\n"
    "  -o, --output DIR       write timeseries-lamsa.csv, timeseries-direct.csv, metrics.json\n"
    "  --format csv|mat       with -o: those three files (csv, the default), or one\n"
    "                         MATLAB/Octave file DIR/lamsa.mat (mat)\n"
    "  --set ROLE.PARAM=VALUE override a model parameter (repeatable), e.g. --set latch.mu=0.1\n"
    "  --plugin-path DIRS     ':'-separated plugin directories searched first\n"
    "                         (then $LAMSA_PLUGIN_PATH, then the built-in directory)\n"
    "  --require-ok           exit 3 unless both systems end with status ok (for "
    "tests)\n" LSA_CLI_ISOLATE_HELP LSA_CLI_INSECURE_HELP "\n"
    "exit status: 0 a result (any physical status), 2 bad input, 1 internal error;\n"
    "             3 with --require-ok when a status is not ok\n";

typedef struct cli {
    const char *command, *model_path, *plugin_path, *output_dir, *format;
    int json, markdown, allow_insecure, require_ok, isolate;
    double point_timeout; /* 0: not given */
    const char **sets;
    size_t nsets;
} cli;

static void print_diag(const lsa_diag *d) { lsa_cli_print_diag(d); }

static int parse_args(int argc, char **argv, cli *c)
{
    static const struct option options[] = {{"help", no_argument, 0, 'h'},
                                            {"version", no_argument, 0, 'V'},
                                            {"json", no_argument, 0, 'j'},
                                            {"output", required_argument, 0, 'o'},
                                            {"set", required_argument, 0, 's'},
                                            {"plugin-path", required_argument, 0, 'p'},
                                            {"markdown", no_argument, 0, 'm'},
                                            {"allow-insecure-plugins", no_argument, 0, 'I'},
                                            {"require-ok", no_argument, 0, 'R'},
                                            {"isolate", no_argument, 0, 'i'},
                                            {"point-timeout", required_argument, 0, 'T'},
                                            {"format", required_argument, 0, 'F'},
                                            {0, 0, 0, 0}};
    c->sets = calloc((size_t)argc, sizeof *c->sets);
    if (!c->sets) return EXIT_INTERNAL;
    for (int opt; (opt = getopt_long(argc, argv, "ho:", options, NULL)) != -1;) {
        switch (opt) {
        case 'h': fputs(usage, lsa_cli_stdout()); exit(EXIT_RESULT);
        case 'V':
            fprintf(lsa_cli_stdout(), "lamsa %s (plugin ABI %u.%u)\n", LAMSA_VERSION,
                    LAMSA_ABI_MAJOR, LAMSA_ABI_MINOR);
            exit(EXIT_RESULT);
        case 'j': c->json = 1; break;
        case 'o': c->output_dir = optarg; break;
        case 'F': c->format = optarg; break;
        case 's': c->sets[c->nsets++] = optarg; break;
        case 'p': c->plugin_path = optarg; break;
        case 'm': c->markdown = 1; break;
        case 'I': c->allow_insecure = 1; break;
        case 'R': c->require_ok = 1; break;
        case 'i': c->isolate = 1; break;
        case 'T':
            if (lsa_cli_parse_timeout(optarg, &c->point_timeout) != 0) return EXIT_BAD_INPUT;
            break;
        default: fputs(usage, stderr); return EXIT_BAD_INPUT;
        }
    }
    if (optind < argc) c->command = argv[optind++];
    if (optind < argc) c->model_path = argv[optind++];
    if (!c->command) {
        fputs(usage, stderr);
        return EXIT_BAD_INPUT;
    }
    if (optind < argc) {
        fprintf(stderr, "lamsa: unexpected argument '%s'\n", argv[optind]);
        return EXIT_BAD_INPUT;
    }
    if (c->point_timeout && !c->isolate) {
        fputs("lamsa: --point-timeout needs --isolate\n", stderr);
        return EXIT_BAD_INPUT;
    }
    if (c->format && (!c->output_dir || (strcmp(c->format, "csv") && strcmp(c->format, "mat")))) {
        fprintf(stderr, "lamsa: %s\n",
                c->output_dir ? "--format expects csv or mat" : "--format needs -o DIR");
        return EXIT_BAD_INPUT;
    }
    return -1;
}

static lsa_registry *open_registry(const cli *c, lsa_diag *d)
{
    return lsa_cli_registry(c->plugin_path, c->allow_insecure, d);
}

static int list_components(const cli *c)
{
    lsa_diag d;
    lsa_diag_init(&d);
    lsa_registry *reg = open_registry(c, &d);
    print_diag(&d);
    for (size_t i = 0; reg && i < lsa_registry_count(reg); i++) {
        const char *path;
        const lamsa_component *cp = lsa_registry_at(reg, i, &path);
        fprintf(lsa_cli_stdout(), "%-28s %-7s %-8s %s\n", cp->name, lsa_kind_name(cp->kind),
                cp->version, cp->summary);
    }
    int rc = reg && d.errors == 0 ? EXIT_RESULT : EXIT_BAD_INPUT;
    lsa_registry_close(reg);
    lsa_diag_free(&d);
    return rc;
}

static int describe(const cli *c)
{
    lsa_diag d;
    lsa_diag_init(&d);
    lsa_registry *reg = open_registry(c, &d);
    int rc = EXIT_BAD_INPUT;
    const char *path = NULL;
    const lamsa_component *cp =
        reg && c->model_path ? lsa_registry_find(reg, c->model_path, &path) : NULL;
    if (reg && c->markdown && !c->model_path)
        rc = lsa_describe_markdown(lsa_cli_stdout(), reg) == 0 ? EXIT_RESULT : EXIT_INTERNAL;
    else if (cp) {
        lsa_describe_text(lsa_cli_stdout(), cp, path);
        rc = EXIT_RESULT;
    } else if (c->model_path)
        fprintf(stderr, "lamsa: no component named '%s' (see 'lamsa list')\n", c->model_path);
    else
        fputs("lamsa: describe needs a component name or --markdown\n", stderr);
    print_diag(&d);
    lsa_registry_close(reg);
    lsa_diag_free(&d);
    return rc;
}

/* ---- run ---- */

/* -o DIR's files: the CSV files and metrics.json (--format csv), or
 * DIR/lamsa.mat (--format mat) with each system's series kept whole. */
typedef struct run_outputs {
    lsa_csv lamsa_csv, direct_csv;       /* csv */
    lsa_spool lamsa_spool, direct_spool; /* mat */
    lsa_atomic_file mat;                 /* mat: lamsa.mat's temporary */
    lsa_series lamsa_series, direct_series;
    int open, mat_format;
} run_outputs;

/* lamsa.mat's temporary (made now: an unwritable DIR fails before the
 * simulation) and the two series' spools. */
static int open_mat(const char *dir, int samples, run_outputs *o, lsa_diag *d)
{
    if (lsa_atomic_open(&o->mat, dir, "lamsa.mat", d) != 0) return -1;
    if (lsa_spool_open(&o->lamsa_spool, o->mat.path, d) != 0 ||
        lsa_spool_open(&o->direct_spool, o->mat.path, d) != 0) {
        lsa_spool_close(&o->lamsa_spool);
        lsa_atomic_abort(&o->mat);
        return -1;
    }
    o->lamsa_series = (lsa_series){samples, lsa_spool_row, &o->lamsa_spool};
    o->direct_series = (lsa_series){samples, lsa_spool_row, &o->direct_spool};
    o->open = o->mat_format = 1;
    return 0;
}

static int open_outputs(const cli *c, int samples, run_outputs *o, lsa_diag *d)
{
    const char *dir = c->output_dir;
    int mat = c->format && strcmp(c->format, "mat") == 0;
    memset(o, 0, sizeof *o);
    if (!dir) return 0;
    if (mat && lsa_mat_load(d) != 0) return -1; /* before DIR is made */
    /* another run may create it at the same time: EEXIST is fine if it is
     * a directory */
    struct stat st;
    if (mkdir(dir, 0777) != 0 && !(errno == EEXIST && stat(dir, &st) == 0 && S_ISDIR(st.st_mode))) {
        lsa_diag_error(d, (lsa_pos){dir, 0, 0}, "cannot create the output directory: %s",
                       errno == EEXIST ? "it exists and is not a directory" : strerror(errno));
        return -1;
    }
    if (mat) return open_mat(dir, samples, o, d);
    if (lsa_csv_open(&o->lamsa_csv, dir, "timeseries-lamsa.csv", d) != 0) return -1;
    if (lsa_csv_open(&o->direct_csv, dir, "timeseries-direct.csv", d) != 0) {
        lsa_atomic_abort(&o->lamsa_csv.file);
        return -1;
    }
    o->lamsa_series = (lsa_series){samples, lsa_csv_row, &o->lamsa_csv};
    o->direct_series = (lsa_series){samples, lsa_csv_row, &o->direct_csv};
    o->open = 1;
    return 0;
}

/* A system's kept rows; none when its worker process failed (--isolate:
 * what it wrote may stop mid-row). */
static int read_rows(lsa_spool *s, const char *path, const lsa_result *r, lsa_samples *rows,
                     lsa_diag *d)
{
    if (r->status != LAMSA_STATUS_PLUGIN_FAILED) return lsa_spool_read(s, path, rows, d);
    *rows = (lsa_samples){malloc(sizeof *rows->rows), 0};
    return 0;
}

/* lamsa.mat written, read back and named; on a failure (or !ok) its
 * temporary is removed. */
static void close_mat(run_outputs *o, int ok, const lsa_model *model, const lsa_result *lamsa,
                      const lsa_result *direct, lsa_diag *d, int *rc)
{
    lsa_samples a = {0}, b = {0};
    const char *path = o->mat.path;
    int bad = lsa_spool_failed(&o->lamsa_spool, path, d) != 0 ||
              lsa_spool_failed(&o->direct_spool, path, d) != 0;
    bad = bad || !ok || read_rows(&o->lamsa_spool, path, lamsa, &a, d) != 0 ||
          read_rows(&o->direct_spool, path, direct, &b, d) != 0;
    lsa_mat *vars = bad ? NULL : lsa_mat_run(model, lamsa, &a, direct, &b);
    if (!bad && !vars) {
        lsa_diag_error(d, (lsa_pos){path, 0, 0}, "cannot be written: out of memory");
        bad = 1;
    }
    bad = bad || lsa_mat_write(&o->mat, vars, d) != 0 || lsa_atomic_publish(&o->mat, 1, d) != 0;
    lsa_mat_free(vars);
    free(a.rows);
    free(b.rows);
    lsa_atomic_abort(&o->mat);
    lsa_spool_close(&o->lamsa_spool);
    lsa_spool_close(&o->direct_spool);
    if (bad && (ok || *rc == EXIT_INTERNAL)) *rc = EXIT_INTERNAL;
}

/* metrics.json's temporary, written and closed; 0 or -1 with a message. */
static int write_metrics(lsa_atomic_file *a, const char *dir, const lsa_model *model,
                         const lsa_result *lamsa, const lsa_result *direct, lsa_diag *d)
{
    if (lsa_atomic_open(a, dir, "metrics.json", d) != 0) return -1;
    lsa_write_json(a->f, model, lamsa, direct);
    return lsa_atomic_close(a, d);
}

/* The three files closed, then named, the directory locked meanwhile (two
 * runs into one directory leave one run's files): the series first,
 * metrics.json last (metrics.json in place means its series are).  On a
 * failure (a write, or !ok: the simulation failed) every temporary is
 * removed. */
static void close_outputs(run_outputs *o, int ok, const char *dir, const lsa_model *model,
                          const lsa_result *lamsa, const lsa_result *direct, lsa_diag *d, int *rc)
{
    if (!o->open) return;
    if (o->mat_format) {
        close_mat(o, ok, model, lamsa, direct, d, rc);
        return;
    }
    lsa_atomic_file metrics = {0};
    int bad = lsa_csv_close(&o->lamsa_csv, d) != 0;
    bad |= lsa_csv_close(&o->direct_csv, d) != 0;
    if (ok && !bad) bad = write_metrics(&metrics, dir, model, lamsa, direct, d) != 0;
    int lock = ok && !bad ? lsa_dir_lock(dir, d) : -1;
    if (lock >= 0) {
        bad = lsa_atomic_publish(&o->lamsa_csv.file, 1, d) != 0 ||
              lsa_atomic_publish(&o->direct_csv.file, 1, d) != 0 ||
              lsa_atomic_publish(&metrics, 1, d) != 0;
        close(lock);
    } else {
        bad = 1;
    }
    lsa_atomic_abort(&o->lamsa_csv.file);
    lsa_atomic_abort(&o->direct_csv.file);
    lsa_atomic_abort(&metrics);
    if (bad && ok) *rc = EXIT_INTERNAL;
}

/* A system whose worker process failed (--isolate) may have left part of
 * its time series: its file restarts empty (its header only). */
static int restart_failed_series(const char *dir, run_outputs *o, const lsa_result *lamsa,
                                 const lsa_result *direct, lsa_diag *d)
{
    int rc = 0;
    if (lamsa->status == LAMSA_STATUS_PLUGIN_FAILED) {
        lsa_atomic_abort(&o->lamsa_csv.file);
        rc |= lsa_csv_open(&o->lamsa_csv, dir, "timeseries-lamsa.csv", d);
    }
    if (direct->status == LAMSA_STATUS_PLUGIN_FAILED) {
        lsa_atomic_abort(&o->direct_csv.file);
        rc |= lsa_csv_open(&o->direct_csv, dir, "timeseries-direct.csv", d);
    }
    return rc;
}

static int simulate_isolated(const cli *c, const lsa_model *model, lsa_diag *d, run_outputs *out,
                             lsa_result *lamsa, lsa_result *direct)
{
    const lsa_series *series[2] = {out->open ? &out->lamsa_series : NULL,
                                   out->open ? &out->direct_series : NULL};
    double timeout = c->point_timeout ? c->point_timeout : LSA_CLI_POINT_TIMEOUT;
    if (lsa_run_isolated(model, series, timeout, lamsa, direct, d) != 0)
        return d->errors ? EXIT_BAD_INPUT : EXIT_INTERNAL;
    if (out->open && !out->mat_format &&
        restart_failed_series(c->output_dir, out, lamsa, direct, d) != 0)
        return EXIT_INTERNAL;
    return EXIT_RESULT;
}

static int simulate_both(const cli *c, const lsa_model *model, lsa_diag *d, run_outputs *out,
                         lsa_result *lamsa, lsa_result *direct)
{
    if (c->isolate) return simulate_isolated(c, model, d, out, lamsa, direct);
    lsa_system sys;
    if (lsa_model_system_create(&sys, model, NULL, d) != 0) return EXIT_BAD_INPUT;
    lsa_workspace *w = lsa_workspace_new();
    int rc = EXIT_INTERNAL;
    if (w) {
        int a = lsa_simulate_lamsa(&sys, &model->solver, w, lamsa,
                                   out->open ? &out->lamsa_series : NULL);
        int b = lsa_simulate_direct(&sys, &model->solver, w, direct,
                                    out->open ? &out->direct_series : NULL);
        rc = a == 0 && b == 0 ? EXIT_RESULT : (d->errors ? EXIT_BAD_INPUT : EXIT_INTERNAL);
    }
    lsa_workspace_free(w);
    lsa_system_destroy(&sys);
    return rc;
}

/* With coupled parameters, the values `run` simulates (the sweep's point 0)
 * are checked against their ranges like any value in the file. */
static int point_zero_invalid(const lsa_model *model, lsa_diag *d)
{
    if (!model->sweep.nexpressions) return 0;
    lsa_point_values v;
    if (lsa_point_values_alloc(model, &v) != 0) return 1;
    int bad = lsa_model_point(model, 0, &v, d) != 0;
    lsa_point_values_free(&v);
    return bad;
}

static int run_loaded(const lsa_model *model, void *ctx, lsa_diag *d)
{
    const cli *c = ctx;
    if (point_zero_invalid(model, d)) return EXIT_BAD_INPUT;
    lsa_result lamsa = {0}, direct = {0};
    run_outputs out = {0};
    int rc = open_outputs(c, model->solver.samples, &out, d) == 0
                 ? simulate_both(c, model, d, &out, &lamsa, &direct)
                 : EXIT_INTERNAL;
    close_outputs(&out, rc == EXIT_RESULT, c->output_dir, model, &lamsa, &direct, d, &rc);
    if (rc == EXIT_RESULT) {
        if (c->json)
            lsa_write_json(lsa_cli_stdout(), model, &lamsa, &direct);
        else
            lsa_write_table(lsa_cli_stdout(), model->name, &lamsa, &direct);
        if (c->require_ok && (lamsa.status != LAMSA_STATUS_OK || direct.status != LAMSA_STATUS_OK))
            rc = LSA_EXIT_NOT_OK;
    }
    return rc;
}

static int run_model(const cli *c)
{
    if (!c->model_path) {
        fputs("lamsa: run needs a model file\n", stderr);
        return EXIT_BAD_INPUT;
    }
    return lsa_cli_with_model(c->plugin_path, c->allow_insecure, c->model_path, c->sets, c->nsets,
                              run_loaded, (void *)(uintptr_t)c);
}

/* Subcommands with options of their own (commands.h). */
static const struct {
    const char *name;
    int (*run)(int argc, char **argv);
} subcommands[] = {
    {"sweep", lsa_cmd_sweep},     {"sensitivity", lsa_cmd_sensitivity}, {"plot", lsa_cmd_plot},
    {"plugins", lsa_cmd_plugins}, {"new-plugin", lsa_cmd_new_plugin},
};

int main(int argc, char **argv)
{
    lsa_cli_stdout_claim();
    for (size_t i = 0; argc > 1 && i < sizeof subcommands / sizeof *subcommands; i++)
        if (strcmp(argv[1], subcommands[i].name) == 0)
            return subcommands[i].run(argc - 1, argv + 1);
    cli c = {0};
    int rc = parse_args(argc, argv, &c);
    if (rc < 0) {
        if (strcmp(c.command, "run") == 0)
            rc = run_model(&c);
        else if (strcmp(c.command, "list") == 0)
            rc = list_components(&c);
        else if (strcmp(c.command, "describe") == 0)
            rc = describe(&c);
        else {
            fprintf(stderr, "lamsa: unknown command '%s' (try 'lamsa --help')\n", c.command);
            rc = EXIT_BAD_INPUT;
        }
    }
    free(c.sets);
    return rc;
}
