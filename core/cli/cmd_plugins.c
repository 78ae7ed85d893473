/* cmd_plugins.c — `lamsa plugins [--json] [--plugin-path DIRS]`: every
 * component found on the search path with its kind, version, ABI version
 * and file, and every file that was rejected with why (docs/cli.md). */
#define _DEFAULT_SOURCE
#include <getopt.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli/cli_common.h"
#include "cli/commands.h"
#include "output/output.h"

static const char usage[] =
    "usage: lamsa plugins [options]\n"
    "\n"
    "Every component found on the plugin search path (kind, name, version, the ABI\n"
    "version it was built against, its file), then every file that was rejected\n"
    "and why.  Rejected files do not change the exit status.\n"
    "\n"
    "options:\n"
    "  --json                 print one JSON object {\"components\": [...], \"rejected\": [...]}\n"
    "  --plugin-path DIRS     ':'-separated plugin directories searched first\n"
    "                         (then $LAMSA_PLUGIN_PATH, then the built-in "
    "directory)\n" LSA_CLI_INSECURE_HELP "  -h, --help             this text\n"
    "\n"
    "exit status: 0 a result, 2 bad options, 1 internal error\n";

typedef struct plugins_cli {
    const char *plugin_path;
    int json, allow_insecure;
} plugins_cli;

/* -1 to go on, else the exit status. */
static int parse(int argc, char **argv, plugins_cli *c)
{
    static const struct option options[] = {{"help", no_argument, 0, 'h'},
                                            {"json", no_argument, 0, 'j'},
                                            {"plugin-path", required_argument, 0, 'p'},
                                            {"allow-insecure-plugins", no_argument, 0, 'I'},
                                            {0, 0, 0, 0}};
    optind = 1;
    for (int opt; (opt = getopt_long(argc, argv, "h", options, NULL)) != -1;) {
        switch (opt) {
        case 'h': fputs(usage, lsa_cli_stdout()); return LSA_EXIT_RESULT;
        case 'j': c->json = 1; break;
        case 'p': c->plugin_path = optarg; break;
        case 'I': c->allow_insecure = 1; break;
        default: fputs(usage, stderr); return LSA_EXIT_BAD_INPUT;
        }
    }
    if (optind < argc) {
        fprintf(stderr, "lamsa: unexpected argument '%s'\n", argv[optind]);
        return LSA_EXIT_BAD_INPUT;
    }
    return -1;
}

static void print_json(FILE *out, const lsa_registry *reg)
{
    fputs("{\"components\": [", out);
    for (size_t i = 0; i < lsa_registry_count(reg); i++) {
        const char *path;
        const lamsa_component *c = lsa_registry_at(reg, i, &path);
        fputs(i ? ",\n  {\"name\": " : "\n  {\"name\": ", out);
        lsa_json_string(out, c->name);
        fputs(", \"kind\": ", out);
        lsa_json_string(out, lsa_kind_name(c->kind));
        fputs(", \"version\": ", out);
        lsa_json_string(out, c->version);
        fprintf(out, ", \"abi\": \"%u.%u\", \"file\": ", c->abi_major, c->abi_minor);
        lsa_json_string(out, path);
        fputs("}", out);
    }
    fputs(lsa_registry_count(reg) ? "\n ],\n \"rejected\": [" : "],\n \"rejected\": [", out);
    for (size_t i = 0; i < lsa_registry_rejected_count(reg); i++) {
        const char *reason;
        const char *file = lsa_registry_rejected_at(reg, i, &reason);
        fputs(i ? ",\n  {\"file\": " : "\n  {\"file\": ", out);
        lsa_json_string(out, file);
        fputs(", \"reason\": ", out);
        lsa_json_string(out, reason);
        fputs("}", out);
    }
    fputs(lsa_registry_rejected_count(reg) ? "\n ]}\n" : "]}\n", out);
}

static void print_text(FILE *out, const lsa_registry *reg)
{
    size_t n = lsa_registry_count(reg), nrejected = lsa_registry_rejected_count(reg);
    int name_width = 4, version_width = 7; /* the headings' */
    for (size_t i = 0; i < n; i++) {
        const lamsa_component *c = lsa_registry_at(reg, i, NULL);
        if ((int)strlen(c->name) > name_width) name_width = (int)strlen(c->name);
        if ((int)strlen(c->version) > version_width) version_width = (int)strlen(c->version);
    }
    fprintf(out, "%zu component%s:\n", n, n == 1 ? "" : "s");
    fprintf(out, "  %-7s %-*s %-*s %-5s %s\n", "kind", name_width, "name", version_width, "version",
            "abi", "file");
    for (size_t i = 0; i < n; i++) {
        const char *path;
        const lamsa_component *c = lsa_registry_at(reg, i, &path);
        char abi[24];
        snprintf(abi, sizeof abi, "%u.%u", c->abi_major, c->abi_minor);
        fprintf(out, "  %-7s %-*s %-*s %-5s %s\n", lsa_kind_name(c->kind), name_width, c->name,
                version_width, c->version, abi, path);
    }
    fprintf(out, "%zu rejected:\n", nrejected);
    for (size_t i = 0; i < nrejected; i++) {
        const char *reason;
        const char *file = lsa_registry_rejected_at(reg, i, &reason);
        fprintf(out, "  %s: %s\n", file, reason);
    }
}

int lsa_cmd_plugins(int argc, char **argv)
{
    plugins_cli c = {0};
    int rc = parse(argc, argv, &c);
    if (rc >= 0) return rc;
    lsa_diag d;
    lsa_diag_init(&d);
    lsa_registry *reg = lsa_cli_registry(c.plugin_path, c.allow_insecure, &d);
    if (!reg) {
        lsa_diag_free(&d);
        fputs("lamsa: out of memory\n", stderr);
        return LSA_EXIT_INTERNAL;
    }
    /* The rejected files are this command's result (on stdout); messages
     * not about a file (none at present) still go to stderr. */
    if (c.json)
        print_json(lsa_cli_stdout(), reg);
    else
        print_text(lsa_cli_stdout(), reg);
    if (lsa_registry_rejected_count(reg) != d.count) lsa_cli_print_diag(&d);
    lsa_registry_close(reg);
    lsa_diag_free(&d);
    return fflush(lsa_cli_stdout()) == 0 ? LSA_EXIT_RESULT : LSA_EXIT_INTERNAL;
}
