/* cmd_new_plugin.c — `lamsa new-plugin KIND NAME [DIR]`: scaffold a
 * standalone meson project for one new component (docs/cli.md,
 * docs/writing-plugins.md). */
#define _DEFAULT_SOURCE
#include <getopt.h>
#include <stdio.h>
#include <string.h>

#include "cli/cli_common.h"
#include "cli/commands.h"
#include "scaffold/scaffold.h"

static const char usage[] =
    "usage: lamsa new-plugin KIND NAME [DIR]\n"
    "\n"
    "Create DIR (default ./NAME; it must not exist or be empty) holding a meson\n"
    "project for a new component: NAME.c with its parameter table and equations\n"
    "filled in for a working example of KIND (motor, spring, latch or load),\n"
    "NAME.yaml, a model that uses it, and tests/test_NAME.c, which checks the\n"
    "equations.  The project builds against an installed lamsa through\n"
    "`pkg-config lamsa-plugin` only (docs/writing-plugins.md).\n"
    "\n"
    "options:\n"
    "  --plugin-path DIRS     also refuse a NAME used by a plugin in DIRS\n"
    "  -h, --help             this text\n"
    "\n"
    "exit status: 0 created, 2 bad arguments or DIR not writable, 1 internal error\n";

/* Refuses a name that a component on the search path already has: the
 * registry would reject the new plugin as a duplicate. */
static int name_taken(const char *name, const char *plugin_path)
{
    lsa_diag d;
    lsa_diag_init(&d);
    lsa_registry *reg = lsa_cli_registry(plugin_path, 0, &d);
    const char *path = NULL;
    int taken = reg && lsa_registry_find(reg, name, &path) != NULL;
    if (taken)
        fprintf(stderr,
                "lamsa: a component named '%s' exists already (%s); choose "
                "another NAME\n",
                name, path);
    lsa_registry_close(reg);
    lsa_diag_free(&d);
    return taken;
}

static void print_next_steps(const char *name, const char *dir)
{
    fprintf(lsa_cli_stdout(),
            "created %s: %s.c, %s.yaml, tests/test_%s.c, meson.build\n"
            "next:\n"
            "  cd %s && meson setup build && meson test -C build\n"
            "  lamsa run --plugin-path build %s.yaml\n",
            dir, name, name, name, dir, name);
}

int lsa_cmd_new_plugin(int argc, char **argv)
{
    static const struct option options[] = {
        {"help", no_argument, 0, 'h'}, {"plugin-path", required_argument, 0, 'p'}, {0, 0, 0, 0}};
    const char *plugin_path = NULL;
    optind = 1;
    for (int opt; (opt = getopt_long(argc, argv, "h", options, NULL)) != -1;) {
        switch (opt) {
        case 'h': fputs(usage, lsa_cli_stdout()); return LSA_EXIT_RESULT;
        case 'p': plugin_path = optarg; break;
        default: fputs(usage, stderr); return LSA_EXIT_BAD_INPUT;
        }
    }
    int npos = argc - optind;
    if (npos < 2 || npos > 3) {
        fputs(usage, stderr);
        return LSA_EXIT_BAD_INPUT;
    }
    const char *kind = argv[optind], *name = argv[optind + 1];
    const char *dir = npos == 3 ? argv[optind + 2] : name;
    if (lsa_scaffold_kind(kind) && lsa_scaffold_name_ok(name) && name_taken(name, plugin_path))
        return LSA_EXIT_BAD_INPUT;
    lsa_diag d;
    lsa_diag_init(&d);
    int made = lsa_scaffold(kind, name, dir, &d);
    int rc = made == 0                       ? LSA_EXIT_RESULT
             : made == LSA_SCAFFOLD_INTERNAL ? LSA_EXIT_INTERNAL
                                             : LSA_EXIT_BAD_INPUT;
    lsa_cli_print_diag(&d);
    lsa_diag_free(&d);
    if (rc == LSA_EXIT_RESULT) print_next_steps(name, dir);
    return rc;
}
