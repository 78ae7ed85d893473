/* search_path.c — where plugins are looked for: --plugin-path, then
 * $LAMSA_PLUGIN_PATH, then the built-in directory (registry.h); and
 * where lamsa's own modules are (module.h). */
#define _DEFAULT_SOURCE
#include <limits.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "lamsa_config.h"
#include "host/module.h"
#include "host/registry.h"

/* True when the running executable sits in this build's core/ directory:
 * then the build tree's plugins (and modules) are the built-in ones, so
 * `lamsa` works from the build tree without installing. */
static int running_from_build_tree(void)
{
    char exe[PATH_MAX];
    ssize_t n = readlink("/proc/self/exe", exe, sizeof exe - 1);
    if (n <= 0) return 0;
    exe[n] = '\0';
    char *slash = strrchr(exe, '/');
    if (!slash) return 0;
    *slash = '\0';
    char real_core[PATH_MAX];
    if (!realpath(LAMSA_BUILD_CORE_DIR, real_core)) return 0;
    return strcmp(exe, real_core) == 0;
}

size_t lsa_plugin_search_path(const char *cli_path, const char *dirs[3])
{
    size_t n = 0;
    if (cli_path && *cli_path) dirs[n++] = cli_path;
    const char *env = getenv("LAMSA_PLUGIN_PATH");
    if (env && *env) dirs[n++] = env;
    /* LAMSA_BUILTIN_PLUGIN_DIR overrides the built-in directory; set empty,
     * it blanks it (the test suite does, so an installed copy never leaks
     * into a test). */
    const char *builtin = getenv("LAMSA_BUILTIN_PLUGIN_DIR");
    if (!builtin)
        builtin = running_from_build_tree() ? LAMSA_PLUGIN_BUILD_DIR : LAMSA_PLUGIN_INSTALL_DIR;
    if (*builtin) dirs[n++] = builtin;
    return n;
}

const char *lsa_module_dir(void)
{
    const char *dir = getenv("LAMSA_MODULE_DIR");
    if (dir) return dir;
    return running_from_build_tree() ? LAMSA_MODULE_BUILD_DIR : LAMSA_MODULE_INSTALL_DIR;
}
