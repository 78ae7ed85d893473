/* cli_common.c — see cli_common.h. */
#include "cli/cli_common.h"

#include <stdio.h>

lsa_registry *lsa_cli_registry(const char *plugin_path, lsa_diag *d)
{
    const char *dirs[3];
    size_t n = lsa_plugin_search_path(plugin_path, dirs);
    return lsa_registry_open(dirs, n, d);
}

void lsa_cli_print_diag(const lsa_diag *d)
{
    for (size_t i = 0; i < d->count; i++) fprintf(stderr, "lamsa: %s\n", d->messages[i]);
}
