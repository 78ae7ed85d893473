/* module.c — loading lamsa's own modules (module.h), checked as plugins
 * are (trust.h: no one but root and the user could have written them)
 * and loaded from the very file checked. */
#define _DEFAULT_SOURCE /* PATH_MAX */
#include "host/module.h"

#include <dlfcn.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <unistd.h>

#include "host/trust.h"

/* The module at path, loaded: its handle, or NULL with a message. */
static void *open_module(const char *path, lsa_diag *d)
{
    lsa_diag why;
    lsa_diag_init(&why);
    char *real = NULL;
    lsa_trust_failure failure;
    void *handle = NULL;
    int fd = lsa_trust_open(path, 1, &real, &why, &failure);
    if (fd >= 0) handle = lsa_dlopen_fd(fd, real, &why);
    lsa_pos at = {path, 0, 0};
    if (fd < 0 && failure == LSA_TRUST_REFUSED)
        lsa_diag_error(d, at, "lamsa's module refused: %s", lsa_diag_last_error(&why));
    else if (!handle)
        lsa_diag_error(d, at, "lamsa's module cannot be loaded: %s (reinstall lamsa?)",
                       lsa_diag_last_error(&why));
    if (fd >= 0) close(fd);
    free(real);
    lsa_diag_free(&why);
    return handle;
}

const void *lsa_module_load(const char *file, const char *symbol, uint32_t version, size_t size,
                            lsa_diag *d)
{
    char path[PATH_MAX];
    snprintf(path, sizeof path, "%s/%s", lsa_module_dir(), file);
    void *handle = open_module(path, d);
    if (!handle) return NULL;
    lsa_pos at = {path, 0, 0};
    const lsa_module_header *(*table)(void) = NULL;
    *(void **)&table = dlsym(handle, symbol); /* a function from a void * (POSIX dlsym) */
    const lsa_module_header *h = table ? table() : NULL;
    if (!h) {
        lsa_diag_error(d, at, "not lamsa's module: it has no %s", symbol);
    } else if (h->version != version || h->size < size) {
        lsa_diag_error(d, at,
                       "lamsa's module of another build (table version %u, %u bytes; "
                       "this lamsa needs version %u, %zu bytes): reinstall lamsa",
                       (unsigned)h->version, (unsigned)h->size, (unsigned)version, size);
        h = NULL;
    }
    if (!h) dlclose(handle);
    return h;
}
