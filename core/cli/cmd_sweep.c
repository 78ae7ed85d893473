/* cmd_sweep.c — `lamsa sweep MODEL.yaml`: every point of the model's
 * sweep: section, LaMSA and direct actuation, as CSV rows in grid order
 * (docs/sweeps.md), in parallel, resumable. */
#define _DEFAULT_SOURCE
#include <errno.h>
#include <getopt.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <unistd.h>

#include "cli/cli_common.h"
#include "cli/commands.h"
#include "output/output.h"
#include "sweep/isolate.h"
#include "sweep/sweep_mat.h"
#include "sweep/sweep_run.h"

static const char usage[] =
    "usage: lamsa sweep MODEL.yaml [options]\n"
    "  -o, --output FILE      write the CSV to FILE (default: standard output);\n"
    "                         FILE.mat: a MATLAB/Octave file, written at the end\n"
    "  --resume               continue FILE where a killed sweep stopped (CSV only)\n"
    "  --force                overwrite FILE if it exists\n"
    "  --threads N            threads, or worker processes with --isolate\n"
    "                         (default: all cores)\n"
    "  --quiet                no progress line on a terminal\n" LSA_CLI_ISOLATE_HELP
    "  --set ROLE.PARAM=VALUE override a parameter (repeatable)\n"
    "  --plugin-path DIRS     ':'-separated plugin directories searched "
    "first\n" LSA_CLI_INSECURE_HELP;

typedef struct sweep_cli {
    const char *model, *output, *plugin_path;
    const char **sets;
    size_t nsets;
    int resume, force, quiet, threads, allow_insecure, isolate;
    double point_timeout; /* 0: not given */
} sweep_cli;

/* -o FILE.mat (any case): a .mat file (sweep_mat.h), not the CSV. */
static int is_mat(const char *path)
{
    size_t n = path ? strlen(path) : 0;
    return n > 4 && strcasecmp(path + n - 4, ".mat") == 0;
}

static int parse(int argc, char **argv, sweep_cli *c)
{
    static const struct option options[] = {{"output", required_argument, 0, 'o'},
                                            {"resume", no_argument, 0, 'r'},
                                            {"force", no_argument, 0, 'f'},
                                            {"threads", required_argument, 0, 't'},
                                            {"quiet", no_argument, 0, 'q'},
                                            {"set", required_argument, 0, 's'},
                                            {"plugin-path", required_argument, 0, 'p'},
                                            {"help", no_argument, 0, 'h'},
                                            {"allow-insecure-plugins", no_argument, 0, 'I'},
                                            {"isolate", no_argument, 0, 'i'},
                                            {"point-timeout", required_argument, 0, 'T'},
                                            {0, 0, 0, 0}};
    for (int opt; (opt = getopt_long(argc, argv, "o:h", options, NULL)) != -1;) {
        char *end;
        switch (opt) {
        case 'o': c->output = optarg; break;
        case 'r': c->resume = 1; break;
        case 'f': c->force = 1; break;
        case 'q': c->quiet = 1; break;
        case 's': c->sets[c->nsets++] = optarg; break;
        case 'p': c->plugin_path = optarg; break;
        case 'I': c->allow_insecure = 1; break;
        case 'i': c->isolate = 1; break;
        case 'T':
            if (lsa_cli_parse_timeout(optarg, &c->point_timeout) != 0) return -1;
            break;
        case 't':
            c->threads = (int)strtol(optarg, &end, 10);
            if (*end || c->threads < 1 || c->threads > 4096) {
                fprintf(stderr,
                        "lamsa: --threads expects a whole number from 1 to 4096, got '%s'\n",
                        optarg);
                return -1;
            }
            break;
        case 'h': fputs(usage, lsa_cli_stdout()); exit(LSA_EXIT_RESULT);
        default: fputs(usage, stderr); return -1;
        }
    }
    if (optind != argc - 1) {
        fputs(optind < argc ? "lamsa: sweep takes one model file\n" : usage, stderr);
        return -1;
    }
    c->model = argv[optind];
    if (c->point_timeout && !c->isolate) {
        fputs("lamsa: --point-timeout needs --isolate\n", stderr);
        return -1;
    }
    if (c->resume && !c->output) {
        fputs("lamsa: --resume needs --output FILE\n", stderr);
        return -1;
    }
    if (c->resume && is_mat(c->output)) {
        fprintf(stderr,
                "lamsa: --resume cannot continue %s: a .mat file is written whole when the "
                "sweep ends; sweep to a .csv file to resume after a kill\n",
                c->output);
        return -1;
    }
    return 0;
}

/* The output stream: stdout, or the file (new, replaced or resumed),
 * locked, its header and record in place (lsa_sweep_open_file); *first
 * is the point to start from. */
static FILE *open_output(const sweep_cli *c, const lsa_model *m, size_t *first, lsa_diag *d)
{
    *first = 0;
    if (!c->output) return lsa_cli_stdout();
    lsa_sweep_mode mode = c->resume ? LSA_SWEEP_RESUME : c->force ? LSA_SWEEP_FORCE : LSA_SWEEP_NEW;
    return lsa_sweep_open_file(c->output, m, mode, first, d);
}

/* Flushes and closes the file, with a message naming it if a row (errno
 * `error` then), the flush, the sync or the close failed.  0 or -1. */
static int close_output(FILE *out, const char *path, int error, lsa_diag *d)
{
    int bad = ferror(out), e = error ? error : EIO;
    errno = 0;
    if (!bad && (fflush(out) != 0 || fsync(fileno(out)) != 0)) {
        bad = 1;
        e = errno;
    }
    if (fclose(out) != 0 && !bad) {
        bad = 1;
        e = errno;
    }
    if (bad) lsa_diag_error(d, (lsa_pos){path, 0, 0}, "cannot be written: %s", strerror(e));
    return bad ? -1 : 0;
}

static lsa_sweep_options options_of(const sweep_cli *c)
{
    return (lsa_sweep_options){c->threads, 0, !c->quiet && isatty(STDERR_FILENO),
                               c->point_timeout ? c->point_timeout : LSA_CLI_POINT_TIMEOUT};
}

static int run_sweep(const sweep_cli *c, const lsa_model *m, size_t first,
                     const lsa_sweep_sink *out, lsa_diag *d)
{
    lsa_sweep_options o = options_of(c);
    lsa_sweep_totals totals = {0, 0};
    return c->isolate ? lsa_sweep_run_isolated(m, first, out, &o, &totals, d)
                      : lsa_sweep_run(m, first, out, &o, &totals, d);
}

/* -o FILE.mat: every point, then the file written whole. */
static int sweep_to_mat(const sweep_cli *c, const lsa_model *m, lsa_diag *d)
{
    lsa_sweep_mat mat;
    if (lsa_sweep_mat_open(&mat, c->output, m, c->force, d) != 0) return LSA_EXIT_BAD_INPUT;
    lsa_sweep_sink sink = lsa_sweep_mat_sink(&mat);
    if (run_sweep(c, m, 0, &sink, d) != 0) {
        lsa_sweep_mat_abort(&mat);
        return LSA_EXIT_INTERNAL;
    }
    return lsa_sweep_mat_close(&mat, c->force, d) == 0 ? LSA_EXIT_RESULT : LSA_EXIT_INTERNAL;
}

static int sweep_model(const lsa_model *m, void *ctx, lsa_diag *d)
{
    const sweep_cli *c = ctx;
    if (m->sweep.naxes == 0) {
        lsa_diag_error(d, (lsa_pos){m->file, 0, 0}, "the model has no sweep: section");
        return LSA_EXIT_BAD_INPUT;
    }
    if (is_mat(c->output)) return sweep_to_mat(c, m, d);
    size_t first;
    FILE *out = open_output(c, m, &first, d);
    if (!out) return LSA_EXIT_BAD_INPUT;
    int to_stdout = out == lsa_cli_stdout();
    if (to_stdout) {
        char *header = lsa_sweep_header(m);
        if (header) fputs(header, out);
        free(header);
    }
    lsa_sweep_sink sink = lsa_sweep_csv_sink(out);
    errno = 0;
    int rc = run_sweep(c, m, first, &sink, d);
    int error = errno;
    if ((!to_stdout && close_output(out, c->output, error, d) != 0) ||
        (to_stdout && fflush(out) != 0))
        rc = -1;
    return rc == 0 ? LSA_EXIT_RESULT : LSA_EXIT_INTERNAL;
}

int lsa_cmd_sweep(int argc, char **argv)
{
    sweep_cli c = {0};
    c.sets = calloc((size_t)argc, sizeof *c.sets);
    if (!c.sets) return LSA_EXIT_INTERNAL;
    int rc = LSA_EXIT_BAD_INPUT;
    if (parse(argc, argv, &c) == 0)
        rc = lsa_cli_with_model(c.plugin_path, c.allow_insecure, c.model, c.sets, c.nsets,
                                sweep_model, &c);
    free(c.sets);
    return rc;
}
