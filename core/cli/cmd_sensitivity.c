/* cmd_sensitivity.c — `lamsa sensitivity MODEL.yaml`
 * (docs/cli.md): elasticities of every metric of both systems. */
#include <errno.h>
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli/cli_common.h"
#include "cli/commands.h"
#include "base/diag.h"
#include "host/registry.h"
#include "model/model.h"
#include "sensitivity/report.h"
#include "sensitivity/sensitivity.h"

enum {
    EXIT_RESULT = LSA_EXIT_RESULT,
    EXIT_INTERNAL = LSA_EXIT_INTERNAL,
    EXIT_BAD_INPUT = LSA_EXIT_BAD_INPUT
};

static const char usage[] =
    "usage: lamsa sensitivity MODEL.yaml [options]\n"
    "\n"
    "The elasticity (p/M) dM/dp of every metric M of both systems (LaMSA and direct\n"
    "actuation) for each numeric parameter p, by central differences, ranked by\n"
    "magnitude.  Parameters at 0 or infinity, absent derived ones, booleans and\n"
    "expression parameters are skipped (and listed).\n"
    "\n"
    "options:\n"
    "  --param ROLE.PARAM     differentiate this parameter only (repeatable, or a\n"
    "                         ','-separated list); default: every numeric parameter\n"
    "  --step H               relative step (default: cbrt(10 solver.rtol), in\n"
    "                         [1e-5, 1e-2]: 1e-3 at rtol 1e-10, 4.6e-3 at 1e-8)\n"
    "  --json                 print one JSON object instead of the table\n"
    "  --set ROLE.PARAM=VALUE override a model parameter (repeatable), also solver.rtol\n"
    "  --plugin-path DIRS     ':'-separated plugin directories searched "
    "first\n" LSA_CLI_INSECURE_HELP "  -h, --help             this text\n"
    "\n"
    "exit status: 0 a result, 2 bad input, 1 internal error\n";

typedef struct options {
    const char *model_path, *plugin_path, *step_text;
    int json, allow_insecure;
    const char **sets, **params;
    size_t nsets, nparams;
} options;

/* -1 to go on, else the exit status. */
static int parse(int argc, char **argv, options *o)
{
    static const struct option long_options[] = {{"help", no_argument, 0, 'h'},
                                                 {"json", no_argument, 0, 'j'},
                                                 {"param", required_argument, 0, 'P'},
                                                 {"step", required_argument, 0, 'H'},
                                                 {"set", required_argument, 0, 's'},
                                                 {"plugin-path", required_argument, 0, 'p'},
                                                 {"allow-insecure-plugins", no_argument, 0, 'I'},
                                                 {0, 0, 0, 0}};
    o->sets = calloc((size_t)argc + 1, sizeof *o->sets);
    o->params = calloc((size_t)argc + 1, sizeof *o->params);
    if (!o->sets || !o->params) return EXIT_INTERNAL;
    optind = 1;
    for (int opt; (opt = getopt_long(argc, argv, "h", long_options, NULL)) != -1;) {
        switch (opt) {
        case 'h': fputs(usage, lsa_cli_stdout()); return EXIT_RESULT;
        case 'j': o->json = 1; break;
        case 'P': o->params[o->nparams++] = optarg; break;
        case 'H': o->step_text = optarg; break;
        case 's': o->sets[o->nsets++] = optarg; break;
        case 'p': o->plugin_path = optarg; break;
        case 'I': o->allow_insecure = 1; break;
        default: fputs(usage, stderr); return EXIT_BAD_INPUT;
        }
    }
    if (optind < argc) o->model_path = argv[optind++];
    if (!o->model_path) {
        fputs("lamsa: sensitivity needs a model file (try 'lamsa sensitivity --help')\n", stderr);
        return EXIT_BAD_INPUT;
    }
    if (optind < argc) {
        fprintf(stderr, "lamsa: unexpected argument '%s'\n", argv[optind]);
        return EXIT_BAD_INPUT;
    }
    return -1;
}

static int parse_step(const char *text, double *step, lsa_diag *d)
{
    char *end;
    errno = 0;
    double v = strtod(text, &end);
    if (end == text || *end != '\0' || errno == ERANGE || !isfinite(v)) {
        lsa_diag_error(d, (lsa_pos){0}, "--step '%s' is not a number", text);
        return -1;
    }
    *step = v;
    return 0;
}

/* Resolves every --param (each may be a ','-separated list). */
static int resolve_params(const lsa_model *model, const options *o, lsa_param_ref **refs,
                          size_t *nrefs, lsa_diag *d)
{
    size_t cap = 0;
    for (size_t i = 0; i < o->nparams; i++) {
        cap++;
        for (const char *c = o->params[i]; *c; c++) cap += *c == ',';
    }
    *refs = calloc(cap ? cap : 1, sizeof **refs);
    *nrefs = 0;
    if (!*refs) return EXIT_INTERNAL;
    int rc = -1;
    for (size_t i = 0; i < o->nparams; i++) {
        for (const char *tok = o->params[i]; *tok;) {
            size_t len = strcspn(tok, ",");
            char name[256];
            while (len && *tok == ' ') tok++, len--;
            while (len && tok[len - 1] == ' ') len--;
            if (len >= sizeof name) len = sizeof name - 1;
            memcpy(name, tok, len);
            name[len] = '\0';
            if (len && lsa_sensitivity_find_param(model, name, &(*refs)[*nrefs], d) == 0)
                (*nrefs)++;
            else if (len)
                rc = EXIT_BAD_INPUT;
            tok += strcspn(tok, ",");
            if (*tok == ',') tok++;
        }
    }
    if (o->nparams && *nrefs == 0 && rc < 0) {
        lsa_diag_error(d, (lsa_pos){0}, "--param: no parameter given");
        rc = EXIT_BAD_INPUT;
    }
    return rc;
}

static int analyse(const lsa_model *model, void *ctx, lsa_diag *d)
{
    const options *o = ctx;
    double step = lsa_sensitivity_default_step(model->solver.rtol);
    if (o->step_text && parse_step(o->step_text, &step, d) != 0) return EXIT_BAD_INPUT;
    if (lsa_sensitivity_check_step(step, model->solver.rtol, d) != 0) return EXIT_BAD_INPUT;
    if (model->sweep.naxes)
        lsa_diag_warning(d, (lsa_pos){0},
                         "%s: the sweep: section is not run; the elasticities are at its "
                         "first point (every axis at its first value)",
                         model->file);
    lsa_param_ref *refs = NULL;
    size_t nrefs = 0;
    int rc = resolve_params(model, o, &refs, &nrefs, d);
    if (rc >= 0) {
        free(refs);
        return rc;
    }
    lsa_sensitivity s;
    int r = lsa_sensitivity_compute(model, refs, nrefs, step, &s, d);
    free(refs);
    if (r == LSA_SENS_DONE) {
        FILE *out = lsa_cli_stdout();
        if (o->json)
            lsa_sensitivity_write_json(out, model, &s);
        else
            lsa_sensitivity_write_table(out, model, &s);
        rc = fflush(out) == 0 && !ferror(out) ? EXIT_RESULT : EXIT_INTERNAL;
    } else {
        rc = r == LSA_SENS_BAD_INPUT ? EXIT_BAD_INPUT : EXIT_INTERNAL;
    }
    lsa_sensitivity_free(&s);
    return rc;
}

int lsa_cmd_sensitivity(int argc, char **argv)
{
    options o = {0};
    int rc = parse(argc, argv, &o);
    if (rc < 0)
        rc = lsa_cli_with_model(o.plugin_path, o.allow_insecure, o.model_path, o.sets, o.nsets,
                                analyse, &o);
    free(o.sets);
    free(o.params);
    return rc;
}
