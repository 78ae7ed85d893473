/* cmd_plot.c — `lamsa plot` (docs/cli.md, "plot"): figures of a
 * run's output directory or of a sweep result, drawn by gnuplot. */
#define _DEFAULT_SOURCE
#include <errno.h>
#include <getopt.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "cli/cli_common.h"
#include "cli/commands.h"
#include "plot/plot.h"

static const char usage[] =
    "usage: lamsa plot DIR [--format FMT]\n"
    "       lamsa plot SWEEP.csv [--metric NAME] [--x AXIS] [--y AXIS | --by AXIS]\n"
    "                            [--system lamsa|direct|both] [--zone] [--linear] [--format FMT]\n"
    "\n"
    "Writes a gnuplot script beside the data and runs gnuplot on it (restyle the\n"
    "script and rerun it with `gnuplot FILE.gp`).\n"
    "\n"
    "DIR, the output of `lamsa run -o DIR`: DIR/plot-run.gp and DIR/plot-run.png, the\n"
    "  positions, velocities and forces against time (after Fig. 2 of Cook et al. 2022)\n"
    "  with the end of unlatching t_L marked and direct actuation for comparison.\n"
    "SWEEP.csv, the result of `lamsa sweep -o SWEEP.csv`: SWEEP-METRIC[-zone].gp and .png\n"
    "  beside it.  The axes are those of the record SWEEP.csv.provenance.json.  Curves of\n"
    "  METRIC of LaMSA and direct actuation against the axis, log-log (after Fig. 3), one\n"
    "  per combination of the other axes' values (at most 5 each); or, with one more axis\n"
    "  of more values, a heatmap.\n"
    "\n"
    "options:\n"
    "  --metric NAME          the metric (default P_max)\n"
    "  --x AXIS               the horizontal axis (default the axis of the most values),\n"
    "                         by name (load.mass) or column ('load.mass [kg]'); or a\n"
    "                         coupled column monotone in one axis, standing for it\n"
    "  --y AXIS               the vertical axis of a heatmap (default the other axis,\n"
    "                         when it has more than 5 values)\n"
    "  --by AXIS              one curve per value of AXIS instead of a heatmap\n"
    "  --system S             lamsa, direct or both (default both for curves, lamsa for\n"
    "                         a heatmap)\n"
    "  --zone                 the LaMSA zone: the ratio LaMSA/direct (direct/LaMSA for\n"
    "                         t_to) around 1, with the ratio = 1 contour on a heatmap\n"
    "  --linear               linear axes (default log where the values allow)\n"
    "  --format FMT           png (default), svg, or png,svg\n"
    "  -h, --help             this help\n"
    "\n"
    "exit status: 0 figures written, 2 bad input, 1 internal error (e.g. no gnuplot)\n";

typedef struct plot_options {
    const char *input, *metric, *x, *y, *by, *system;
    int zone, linear, png, svg, sweep_only;
} plot_options;

static int parse_format(const char *s, plot_options *o)
{
    o->png = o->svg = 0;
    if (strcmp(s, "png") == 0)
        o->png = 1;
    else if (strcmp(s, "svg") == 0)
        o->svg = 1;
    else if (strcmp(s, "png,svg") == 0 || strcmp(s, "svg,png") == 0)
        o->png = o->svg = 1;
    else
        return -1;
    return 0;
}

static int parse(int argc, char **argv, plot_options *o)
{
    enum { O_METRIC = 256, O_X, O_Y, O_BY, O_SYSTEM, O_ZONE, O_LINEAR, O_FORMAT };
    static const struct option options[] = {{"help", no_argument, 0, 'h'},
                                            {"metric", required_argument, 0, O_METRIC},
                                            {"x", required_argument, 0, O_X},
                                            {"y", required_argument, 0, O_Y},
                                            {"by", required_argument, 0, O_BY},
                                            {"system", required_argument, 0, O_SYSTEM},
                                            {"zone", no_argument, 0, O_ZONE},
                                            {"linear", no_argument, 0, O_LINEAR},
                                            {"format", required_argument, 0, O_FORMAT},
                                            {0, 0, 0, 0}};
    memset(o, 0, sizeof *o);
    o->png = 1;
    optind = 1;
    for (int opt; (opt = getopt_long(argc, argv, "h", options, NULL)) != -1;) {
        switch (opt) {
        case 'h': fputs(usage, lsa_cli_stdout()); return 0;
        case O_METRIC: o->metric = optarg; break;
        case O_X: o->x = optarg; break;
        case O_Y: o->y = optarg; break;
        case O_BY: o->by = optarg; break;
        case O_SYSTEM: o->system = optarg; break;
        case O_ZONE: o->zone = 1; break;
        case O_LINEAR: o->linear = 1; break;
        case O_FORMAT:
            if (parse_format(optarg, o) != 0) {
                fprintf(stderr, "lamsa: plot: --format '%s': use png, svg or png,svg\n", optarg);
                return LSA_PLOT_BAD_INPUT;
            }
            break;
        default: fputs(usage, stderr); return LSA_PLOT_BAD_INPUT;
        }
        if (opt != O_FORMAT && opt != 'h') o->sweep_only = 1;
    }
    if (optind >= argc) {
        fputs("lamsa: plot needs a run directory or a sweep CSV (try 'lamsa plot --help')\n",
              stderr);
        return LSA_PLOT_BAD_INPUT;
    }
    o->input = argv[optind++];
    if (optind < argc) {
        fprintf(stderr, "lamsa: plot: unexpected argument '%s'\n", argv[optind]);
        return LSA_PLOT_BAD_INPUT;
    }
    if (o->y && o->by) {
        fputs("lamsa: plot: --y (a heatmap) and --by (curves) exclude each other\n", stderr);
        return LSA_PLOT_BAD_INPUT;
    }
    if (o->system && strcmp(o->system, "lamsa") != 0 && strcmp(o->system, "direct") != 0 &&
        strcmp(o->system, "both") != 0) {
        fprintf(stderr, "lamsa: plot: --system '%s': use lamsa, direct or both\n", o->system);
        return LSA_PLOT_BAD_INPUT;
    }
    if (o->zone && o->system) {
        fputs("lamsa: plot: --zone compares both systems: leave out --system\n", stderr);
        return LSA_PLOT_BAD_INPUT;
    }
    return -1;
}

/* Renders a script written into memory (`text` is freed). */
static int render(const char *dir, const char *stem, char *text, size_t len, int rc,
                  const plot_options *o, lsa_text *err)
{
    if (rc == LSA_PLOT_OK)
        rc = lsa_gnuplot_render(dir, stem, text, len, o->png, o->svg, lsa_cli_stdout(), err);
    free(text);
    return rc;
}

static int plot_run(const plot_options *o, lsa_text *err)
{
    if (o->sweep_only) {
        lsa_text_addf(err,
                      "%s is a run directory: only --format applies (the other options "
                      "are for a sweep CSV)",
                      o->input);
        return LSA_PLOT_BAD_INPUT;
    }
    char *text = NULL;
    size_t len = 0;
    FILE *mem = open_memstream(&text, &len);
    if (!mem) return LSA_PLOT_INTERNAL;
    int rc = lsa_plot_run_script(mem, o->input, err);
    if (fclose(mem) != 0 && rc == LSA_PLOT_OK) rc = LSA_PLOT_INTERNAL;
    return render(o->input, "plot-run", text, len, rc, o, err);
}

/* dir and file name of a path ("." when there is no '/'). */
static void split_path(const char *path, char **dir, const char **name)
{
    const char *slash = strrchr(path, '/');
    *name = slash ? slash + 1 : path;
    size_t n = slash ? (size_t)(slash - path) : 0;
    if (slash && n == 0) n = 1; /* "/x.csv" */
    *dir = malloc(n + 2);
    if (!*dir) return;
    if (slash) {
        memcpy(*dir, path, n);
        (*dir)[n] = '\0';
    } else
        strcpy(*dir, ".");
}

static int check_metric(const plot_options *o, const lsa_table *t, const char *metric,
                        int *has_direct, lsa_text *err)
{
    if (!lsa_plot_metric_doc(metric, has_direct)) {
        lsa_text_addf(err, "%s: ", t->path);
        lsa_plot_unknown_metric(err, metric, 0);
        return LSA_PLOT_BAD_INPUT;
    }
    if (o->zone && !*has_direct) {
        lsa_text_addf(err, "%s: ", t->path);
        lsa_plot_unknown_metric(err, metric, 1);
        return LSA_PLOT_BAD_INPUT;
    }
    if (o->system && strcmp(o->system, "direct") == 0 && !*has_direct) {
        lsa_text_addf(err, "%s: direct actuation has no %s", t->path, metric);
        return LSA_PLOT_BAD_INPUT;
    }
    return LSA_PLOT_OK;
}

/* "<csv base>-<metric>[-<system>][-zone]": the system when --system is not
 * the default of the figure's kind. */
static char *sweep_stem(const char *name, const char *metric, const plot_options *o, int map)
{
    size_t base = strlen(name);
    if (base > 4 && strcmp(name + base - 4, ".csv") == 0) base -= 4;
    int suffix = o->system && strcmp(o->system, map ? "lamsa" : "both") != 0;
    size_t n = base + strlen(metric) + (suffix ? strlen(o->system) : 0) + 16;
    char *stem = malloc(n);
    if (stem)
        snprintf(stem, n, "%.*s-%s%s%s%s", (int)base, name, metric, suffix ? "-" : "",
                 suffix ? o->system : "", o->zone ? "-zone" : "");
    return stem;
}

static int plot_sweep(const plot_options *o, lsa_text *err)
{
    const char *metric = o->metric ? o->metric : "P_max";
    lsa_table t;
    int rc = lsa_table_read(&t, o->input, err);
    if (rc != LSA_PLOT_OK) return rc;
    lsa_sweep_layout layout;
    lsa_layout_request req = {o->x, o->y, o->by, o->linear};
    int has_direct = 0;
    rc = check_metric(o, &t, metric, &has_direct, err);
    if (rc == LSA_PLOT_OK) rc = lsa_sweep_layout_make(&layout, &t, &req, err);
    if (rc != LSA_PLOT_OK) {
        lsa_table_free(&t);
        return rc;
    }
    int map = layout.kind == LSA_LAYOUT_MAP;
    const char *system = o->system ? o->system : map ? "lamsa" : "both";
    if (map && !o->zone && strcmp(system, "both") == 0) {
        lsa_text_addf(err, "%s: a heatmap shows one system: --system lamsa or direct", t.path);
        rc = LSA_PLOT_BAD_INPUT;
    }
    char *dir = NULL, *stem = NULL, *text = NULL;
    const char *name;
    size_t len = 0;
    split_path(o->input, &dir, &name);
    stem = sweep_stem(name, metric, o, map);
    FILE *mem = NULL;
    if (rc == LSA_PLOT_OK && (!dir || !stem || !(mem = open_memstream(&text, &len))))
        rc = LSA_PLOT_INTERNAL;
    if (mem) {
        lsa_sweep_plot p = {.table = &t,
                            .layout = &layout,
                            .csv_name = name,
                            .metric = metric,
                            .lamsa = strcmp(system, "direct") != 0,
                            .direct = strcmp(system, "lamsa") != 0 && has_direct,
                            .zone = o->zone,
                            .linear = o->linear,
                            .stem = stem};
        rc = map ? lsa_plot_map_script(mem, &p, err) : lsa_plot_lines_script(mem, &p, err);
        if (fclose(mem) != 0 && rc == LSA_PLOT_OK) rc = LSA_PLOT_INTERNAL;
    }
    rc = render(dir, stem, text, len, rc, o, err);
    free(dir);
    free(stem);
    lsa_sweep_layout_free(&layout);
    lsa_table_free(&t);
    return rc;
}

int lsa_cmd_plot(int argc, char **argv)
{
    plot_options o;
    int rc = parse(argc, argv, &o);
    if (rc >= 0) return rc;
    lsa_text err;
    lsa_text_init(&err);
    struct stat st;
    if (stat(o.input, &st) != 0) {
        lsa_text_addf(&err, "cannot read '%s': %s", o.input, strerror(errno));
        rc = LSA_PLOT_BAD_INPUT;
    } else if (S_ISDIR(st.st_mode))
        rc = plot_run(&o, &err);
    else
        rc = plot_sweep(&o, &err);
    if (rc != LSA_PLOT_OK) {
        const char *msg = err.len ? lsa_text_str(&err) : "plot failed (out of memory?)";
        /* "lamsa plot needs gnuplot: ..." already says who speaks */
        fprintf(stderr, "%s%s\n", strncmp(msg, "lamsa ", 6) == 0 ? "" : "lamsa: ", msg);
    }
    return rc;
}
