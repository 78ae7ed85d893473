/* dlopen_fd.c — loading the file that was checked (trust.h): dlopen of
 * /proc/self/fd/N, the open descriptor, instead of the path again. */
#define _GNU_SOURCE /* dl_iterate_phdr, RTLD_NOLOAD, F_DUPFD_CLOEXEC */
#include "host/trust.h"

#include <dlfcn.h>
#include <fcntl.h>
#include <link.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#define FD_NAME_FORMAT "/proc/self/fd/%d"

/* What the loaded objects' names say about a name /proc/self/fd/N. */
typedef struct fd_names {
    const char *wanted; /* the name about to be used */
    int taken;          /* a loaded object bears it already */
    int highest;        /* the highest N among loaded objects' names */
} fd_names;

static int scan_name(struct dl_phdr_info *info, size_t size, void *data)
{
    (void)size;
    fd_names *names = data;
    int n;
    char after;
    if (!info->dlpi_name) return 0;
    if (sscanf(info->dlpi_name, FD_NAME_FORMAT "%c", &n, &after) == 1 && n > names->highest)
        names->highest = n;
    if (strcmp(info->dlpi_name, names->wanted) == 0) names->taken = 1;
    return 0;
}

/* The loader's message without the name it gives the file (meaningless
 * to the user, whose message names the plugin's path). */
static void copy_error(const char *name, lsa_diag *diag)
{
    const char *text = dlerror();
    if (!text) text = "unknown error";
    size_t n = strlen(name);
    if (strncmp(text, name, n) == 0 && strncmp(text + n, ": ", 2) == 0) text += n + 2;
    lsa_diag_error(diag, (lsa_pos){0}, "%s", text);
}

void *lsa_dlopen_fd(int fd, const char *real, lsa_diag *diag)
{
    /* Already loaded (another registry, or the same file by another name):
     * that object, nothing new runs.  Loading it by a descriptor's name
     * would add that name to it, where it would outlive the descriptor. */
    void *handle = dlopen(real, RTLD_NOW | RTLD_LOCAL | RTLD_NOLOAD);
    if (handle) return handle;
    dlerror(); /* NOLOAD's "not loaded" is no error */
    /* The dynamic loader takes a name it knows for the object it names:
     * an object loaded by an earlier descriptor of this number (now
     * closed) would be returned instead of this file.  Then a number
     * above every such name is used. */
    char name[64];
    snprintf(name, sizeof name, FD_NAME_FORMAT, fd);
    fd_names names = {name, 0, -1};
    dl_iterate_phdr(scan_name, &names);
    int fresh = -1;
    if (names.taken) {
        if ((fresh = fcntl(fd, F_DUPFD_CLOEXEC, names.highest + 1)) < 0) {
            lsa_diag_error(diag, (lsa_pos){0}, "no file descriptor free to load it by");
            return NULL;
        }
        snprintf(name, sizeof name, FD_NAME_FORMAT, fresh);
    }
    handle = dlopen(name, RTLD_NOW | RTLD_LOCAL);
    if (!handle) copy_error(name, diag);
    if (fresh >= 0) close(fresh);
    return handle;
}
