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
#include "sweep/sweep_mpi.h"
#include "sweep/sweep_mat.h"
#include "sweep/sweep_run.h"

#define LSA_MAX_SHARDS 1000000

static const char usage[] =
    "usage: lamsa sweep MODEL.yaml [options]\n"
    "       lamsa sweep --merge -o FILE SHARD.csv... [--force]\n"
    "  -o, --output FILE      write the CSV to FILE (default: standard output);\n"
    "                         FILE.mat: a MATLAB/Octave file, written at the end\n"
    "  --resume               continue FILE where a killed sweep stopped (CSV only)\n"
    "  --force                overwrite FILE if it exists\n"
    "  --shard K/N            only shard K (1..N) of N of the grid's points,\n"
    "                         for --merge (batch job arrays)\n"
    "  --merge                join the shard files SHARD.csv... into FILE\n"
    "  --threads N            threads, or worker processes with --isolate\n"
    "                         (default: all cores; under mpirun, shared by\n"
    "                         the ranks on a machine)\n"
    "  --quiet                no progress line on a terminal\n"
    "  --no-direct-reuse      simulate direct actuation at every point, also\n"
    "                         where an earlier point had the same loading\n"
    "                         motor and load (the same numbers, more work)\n" LSA_CLI_ISOLATE_HELP
    "  --set ROLE.PARAM=VALUE override a parameter (repeatable)\n"
    "  --plugin-path DIRS     ':'-separated plugin directories searched "
    "first\n" LSA_CLI_INSECURE_HELP;

typedef struct sweep_cli {
    const char *model, *output, *plugin_path;
    const char **sets, **shards;
    size_t nsets, nshards;
    size_t shard, nshard; /* --shard K/N; 0: all points */
    int resume, force, quiet, threads, allow_insecure, isolate, merge, no_direct_reuse;
    int rank, ranks;      /* under mpirun (sweep_mpi.h); else 0 of 1 */
    int loaded;           /* this rank loaded the model (lsa_mpi_all) */
    double point_timeout; /* 0: not given */
} sweep_cli;

/* -o FILE.mat (any case): a .mat file (sweep_mat.h), not the CSV. */
static int is_mat(const char *path)
{
    size_t n = path ? strlen(path) : 0;
    return n > 4 && strcasecmp(path + n - 4, ".mat") == 0;
}

/* --shard K/N: 1 <= K <= N. */
static int parse_shard(const char *text, sweep_cli *c)
{
    char *end;
    errno = 0;
    unsigned long long k = strtoull(text, &end, 10), n = 0;
    int ok = text[0] >= '0' && text[0] <= '9' && *end == '/' && end[1] >= '0' && end[1] <= '9';
    if (ok) n = strtoull(end + 1, &end, 10);
    if (!ok || *end || errno || k < 1 || n > LSA_MAX_SHARDS || k > n) {
        fprintf(stderr,
                "lamsa: --shard expects K/N, this job's shard K of N (1 <= K <= N <= %d), "
                "got '%s'\n",
                LSA_MAX_SHARDS, text);
        return -1;
    }
    c->shard = (size_t)k;
    c->nshard = (size_t)n;
    return 0;
}

/* --merge -o FILE SHARD...: the shards are the arguments. */
static int merge_arguments(int argc, char **argv, sweep_cli *c)
{
    const char *clash = c->resume    ? "--resume"
                        : c->shard   ? "--shard"
                        : c->isolate ? "--isolate"
                        : c->nsets   ? "--set"
                                     : NULL;
    if (clash) {
        fprintf(stderr, "lamsa: --merge joins finished shards: it takes no %s\n", clash);
        return -1;
    }
    if (!c->output || optind == argc) {
        fputs("lamsa: --merge needs --output FILE and the shard files to join\n", stderr);
        return -1;
    }
    if (is_mat(c->output)) {
        fputs("lamsa: --merge writes the CSV: give -o FILE.csv\n", stderr);
        return -1;
    }
    c->shards = (const char **)argv + optind;
    c->nshards = (size_t)(argc - optind);
    return 0;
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
                                            {"shard", required_argument, 0, 'S'},
                                            {"merge", no_argument, 0, 'M'},
                                            {"no-direct-reuse", no_argument, 0, 'D'},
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
        case 'M': c->merge = 1; break;
        case 'D': c->no_direct_reuse = 1; break;
        case 'S':
            if (parse_shard(optarg, c) != 0) return -1;
            break;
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
    if (c->merge) return merge_arguments(argc, argv, c);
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
    if (c->shard && is_mat(c->output)) {
        fputs("lamsa: --shard writes a part of the CSV, for --merge: give -o PART.csv\n", stderr);
        return -1;
    }
    return 0;
}

/* The output stream: stdout, or the file (new, replaced or resumed),
 * locked, its header and record in place (lsa_sweep_open_file); *first
 * is the point to start from. */
static FILE *open_output(const sweep_cli *c, const lsa_model *m, lsa_sweep_range range,
                         size_t *first, lsa_diag *d)
{
    *first = range.begin;
    if (!c->output) return lsa_cli_stdout();
    lsa_sweep_mode mode = c->resume ? LSA_SWEEP_RESUME : c->force ? LSA_SWEEP_FORCE : LSA_SWEEP_NEW;
    return lsa_sweep_open_file(c->output, m, range, mode, first, d);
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

/* Rank 0's output (every rank's: the point to start from, -1 if the
 * output could not be opened): open_output, and the header on stdout. */
static long long start_output(const sweep_cli *c, const lsa_model *m, lsa_sweep_range range,
                              FILE **out, lsa_diag *d)
{
    size_t begin;
    *out = c->rank == 0 ? open_output(c, m, range, &begin, d) : NULL;
    long long first = *out ? (long long)begin : -1;
    if (c->ranks > 1) lsa_mpi_share(&first); /* rank 0's file decides */
    if (first >= 0 && *out == lsa_cli_stdout()) {
        char *header = lsa_sweep_header(m);
        if (header) fputs(header, *out);
        free(header);
    }
    return first;
}

/* --threads, or under mpirun this machine's cores shared by its ranks. */
static int threads_per_rank(const sweep_cli *c)
{
    if (c->threads || c->ranks == 1) return c->threads;
    int each = lsa_sweep_threads(0) / lsa_mpi_local_ranks();
    return each > 1 ? each : 1;
}

static lsa_sweep_options options_of(const sweep_cli *c, size_t end)
{
    return (lsa_sweep_options){
        threads_per_rank(c), end, c->rank == 0 && !c->quiet && isatty(STDERR_FILENO),
        c->point_timeout ? c->point_timeout : LSA_CLI_POINT_TIMEOUT, c->no_direct_reuse};
}

/* Points [first, end) (0: every point) into `out` (the CSV's or a .mat's
 * sink), on this process. */
static int run_sweep(const sweep_cli *c, const lsa_model *m, size_t first, size_t end,
                     const lsa_sweep_sink *out, lsa_diag *d)
{
    lsa_sweep_options o = options_of(c, end);
    lsa_sweep_totals totals = {0, 0};
    return c->isolate ? lsa_sweep_run_isolated(m, first, out, &o, &totals, d)
                      : lsa_sweep_run(m, first, out, &o, &totals, d);
}

/* -o FILE.mat: every point, then the file written whole. */
static int sweep_to_mat(const sweep_cli *c, const lsa_model *m, lsa_diag *d)
{
    lsa_sweep_mat mat;
    if (c->ranks > 1) {
        lsa_diag_error(d, (lsa_pos){c->output, 0, 0},
                       "a .mat file is written by one process: under mpirun, sweep to a "
                       ".csv file");
        return LSA_EXIT_BAD_INPUT;
    }
    if (lsa_mat_load(d) != 0) return LSA_EXIT_INTERNAL; /* lamsa's install, not the input */
    if (lsa_sweep_mat_open(&mat, c->output, m, c->force, d) != 0) return LSA_EXIT_BAD_INPUT;
    lsa_sweep_sink sink = lsa_sweep_mat_sink(&mat);
    if (run_sweep(c, m, 0, 0, &sink, d) != 0) {
        lsa_sweep_mat_abort(&mat);
        return LSA_EXIT_INTERNAL;
    }
    return lsa_sweep_mat_close(&mat, c->force, d) == 0 ? LSA_EXIT_RESULT : LSA_EXIT_INTERNAL;
}

static int sweep_model(const lsa_model *m, void *ctx, lsa_diag *d)
{
    sweep_cli *c = ctx;
    c->loaded = 1;
    if (c->ranks > 1 && !lsa_mpi_all(1)) {
        lsa_diag_error(d, (lsa_pos){m->file, 0, 0},
                       "another MPI rank could not load the model or its plugins (run "
                       "`lamsa run MODEL` on its machine to see why)");
        return LSA_EXIT_BAD_INPUT;
    }
    if (m->sweep.naxes == 0) {
        lsa_diag_error(d, (lsa_pos){m->file, 0, 0}, "the model has no sweep: section");
        return LSA_EXIT_BAD_INPUT;
    }
    if (is_mat(c->output)) return sweep_to_mat(c, m, d);
    lsa_sweep_range range = {0, m->sweep.points};
    if (c->nshard) range = lsa_sweep_shard(m, c->shard, c->nshard);
    FILE *out = NULL;
    long long first = start_output(c, m, range, &out, d);
    if (first < 0) return LSA_EXIT_BAD_INPUT;
    int to_stdout = out == lsa_cli_stdout();
    lsa_sweep_options o = options_of(c, range.end);
    lsa_sweep_totals totals = {0, 0};
    lsa_sweep_sink sink = lsa_sweep_csv_sink(out);
    errno = 0;
    int rc = c->ranks > 1 ? lsa_sweep_run_mpi(m, (size_t)first, out, &o, &totals, d)
                          : run_sweep(c, m, (size_t)first, range.end, &sink, d);
    int error = errno;
    if (out && ((!to_stdout && close_output(out, c->output, error, d) != 0) ||
                (to_stdout && fflush(out) != 0)))
        rc = -1;
    if (rc != 0 && c->ranks > 1) { /* the other ranks would wait for this one */
        lsa_cli_print_diag(d);
        lsa_mpi_abort(LSA_EXIT_INTERNAL);
    }
    return rc == 0 ? LSA_EXIT_RESULT : LSA_EXIT_INTERNAL;
}

static int merge(const sweep_cli *c)
{
    lsa_diag d;
    lsa_diag_init(&d);
    int rc = lsa_sweep_merge(c->output, c->shards, c->nshards, c->force, &d);
    lsa_cli_print_diag(&d);
    lsa_diag_free(&d);
    return rc == 0 ? LSA_EXIT_RESULT : LSA_EXIT_BAD_INPUT;
}

/* Under mpirun: this rank's part.  0, or lsa_mpi_start's -1 or -2 (-1
 * for --isolate too) with a message (on rank 0). */
static int start_mpi(sweep_cli *c)
{
    lsa_diag d;
    lsa_diag_init(&d);
    int rc = lsa_mpi_start(&c->rank, &c->ranks, &d);
    if (rc == 0 && c->isolate && c->ranks > 1) {
        lsa_diag_error(&d, (lsa_pos){0},
                       "--isolate does not run under mpirun: start one lamsa per machine "
                       "(--shard K/N) or leave out --isolate");
        rc = -1;
    }
    if (c->rank == 0) lsa_cli_print_diag(&d);
    lsa_diag_free(&d);
    return rc;
}

int lsa_cmd_sweep(int argc, char **argv)
{
    sweep_cli c = {0};
    c.sets = calloc((size_t)argc, sizeof *c.sets);
    if (!c.sets) return LSA_EXIT_INTERNAL;
    int rc = LSA_EXIT_BAD_INPUT;
    c.ranks = 1;
    if (lsa_mpi_launched() && lsa_mpi_env_rank() > 0 && !freopen("/dev/null", "w", stderr))
        return LSA_EXIT_INTERNAL; /* rank 0 alone speaks */
    int parsed = parse(argc, argv, &c), mpi = parsed == 0 && !c.merge && lsa_mpi_launched();
    int started = mpi ? start_mpi(&c) : 0;
    if (started != 0) {
        lsa_mpi_stop();
        parsed = -1;
        if (started == -2) rc = LSA_EXIT_INTERNAL; /* no lamsa-mpi.so, or no MPI */
    }
    if (parsed == 0 && c.merge)
        rc = merge(&c);
    else if (parsed == 0)
        rc = lsa_cli_with_model(c.plugin_path, c.allow_insecure, c.model, c.sets, c.nsets,
                                sweep_model, &c);
    if (mpi && c.ranks > 1 && !c.loaded) lsa_mpi_all(0); /* this rank could not: tell them */
    if (mpi) lsa_mpi_stop();
    free(c.sets);
    return rc;
}
