/* cli_common.h — what every `lamsa` command shares: the plugin registry
 * from the search path, printing collected messages, loading a model. */
#ifndef LSA_CLI_COMMON_H
#define LSA_CLI_COMMON_H

#include "diag.h"
#include "host/registry.h"
#include "model/model.h"

enum { LSA_EXIT_RESULT = 0, LSA_EXIT_INTERNAL = 1, LSA_EXIT_BAD_INPUT = 2 };

/* --plugin-path DIRS (may be NULL), then $LAMSA_PLUGIN_PATH, then the
 * built-in directory. */
lsa_registry *lsa_cli_registry(const char *plugin_path, lsa_diag *d);
/* Every message on stderr, "lamsa: " first. */
void lsa_cli_print_diag(const lsa_diag *d);

#endif
