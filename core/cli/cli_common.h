/* cli_common.h — what every `lamsa` command shares: the plugin registry
 * from the search path, printing collected messages, loading a model. */
#ifndef LSA_CLI_COMMON_H
#define LSA_CLI_COMMON_H

#include <stdio.h>

#include "base/diag.h"
#include "host/registry.h"
#include "model/model.h"

enum {
    LSA_EXIT_RESULT = 0,
    LSA_EXIT_INTERNAL = 1,
    LSA_EXIT_BAD_INPUT = 2,
    LSA_EXIT_NOT_OK = 3 /* run --require-ok: a status other than ok */
};

/* --plugin-path DIRS (may be NULL), then $LAMSA_PLUGIN_PATH, then the
 * built-in directory.  Files and directories writable by other users, and
 * the current directory unless in DIRS, are refused with a warning unless
 * allow_insecure (--allow-insecure-plugins; docs/plugin-abi.md §17). */
lsa_registry *lsa_cli_registry(const char *plugin_path, int allow_insecure, lsa_diag *d);
/* Every message on stderr, "lamsa: " first. */
void lsa_cli_print_diag(const lsa_diag *d);

/* Opens the registry, loads `path` with `sets` and calls fn on the model;
 * prints every message at the end.  Returns fn's exit status, or
 * LSA_EXIT_BAD_INPUT when the plugins or the model do not load. */
typedef int (*lsa_model_command)(const lsa_model *model, void *ctx, lsa_diag *d);
int lsa_cli_with_model(const char *plugin_path, int allow_insecure, const char *path,
                       const char *const *sets, size_t nsets, lsa_model_command fn, void *ctx);

/* lamsa's own standard output (stdout_stream.c).  lsa_cli_stdout_claim(),
 * first thing in main, moves the real standard output to a descriptor only
 * lamsa writes to and points descriptor 1 at standard error, so that a
 * plugin's printf cannot corrupt a result (JSON, CSV) on stdout.  Every
 * write is checked: at exit, if one failed (a full disk, a closed stdout),
 * "lamsa: cannot write standard output: REASON" and exit status 1. */
void lsa_cli_stdout_claim(void);
FILE *lsa_cli_stdout(void);

/* --isolate's time limit per simulation, s, when --point-timeout is not given. */
#define LSA_CLI_POINT_TIMEOUT 300.0
/* --point-timeout SECONDS: a number > 0 into *seconds; 0, or -1 with a
 * message on stderr. */
int lsa_cli_parse_timeout(const char *arg, double *seconds);

/* The --help lines of --isolate and --point-timeout. */
#define LSA_CLI_ISOLATE_HELP                                                                       \
    "  --isolate              each simulation in a worker process: a plugin that\n"                \
    "                         crashes, exits or hangs gives status plugin_failed\n"                \
    "  --point-timeout S      with --isolate: the limit per simulation, s (default 300)\n"

/* The --help line of --allow-insecure-plugins. */
#define LSA_CLI_INSECURE_HELP                                                                      \
    "  --allow-insecure-plugins  also load plugins writable by other users, and from\n"            \
    "                         the current directory (docs/plugin-abi.md, section 17)\n"

#endif
