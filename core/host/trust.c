/* trust.c — may a plugin file be loaded (trust.h): the ownership and
 * mode of the file and of every directory above it, and the open file. */
#define _DEFAULT_SOURCE /* realpath, O_NOFOLLOW */
#include "host/trust.h"

#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#define WRITABLE_BY_OTHERS (S_IWGRP | S_IWOTH)

/* Could only root or the effective user have changed the file or
 * directory `st` (named `what` in the message)?  0, or -1 with an error. */
static int owner_and_mode_trusted(const struct stat *st, const char *what, lsa_diag *diag)
{
    uid_t me = geteuid();
    if (st->st_uid != 0 && st->st_uid != me) {
        lsa_diag_error(diag, (lsa_pos){0},
                       "%s is owned by uid %u, neither root nor the current user (uid %u)", what,
                       (unsigned)st->st_uid, (unsigned)me);
        return -1;
    }
    if (st->st_mode & WRITABLE_BY_OTHERS) {
        lsa_diag_error(diag, (lsa_pos){0}, "%s is writable by other users (mode %04o)", what,
                       (unsigned)(st->st_mode & 07777));
        return -1;
    }
    return 0;
}

/* Cuts an absolute path to its parent directory; 0 if it was "/". */
static int cut_to_parent(char *path)
{
    char *slash = strrchr(path, '/');
    if (!slash || path[1] == '\0') return 0;
    slash[slash == path ? 1 : 0] = '\0'; /* "/a" -> "/", "/a/b" -> "/a" */
    return 1;
}

int lsa_trust_directories(const char *dir, lsa_diag *diag)
{
    char path[PATH_MAX];
    if (snprintf(path, sizeof path, "%s", dir) >= (int)sizeof path || path[0] != '/') {
        lsa_diag_error(diag, (lsa_pos){0}, "directory %s is not an absolute path", dir);
        return -1;
    }
    do {
        struct stat st;
        char what[PATH_MAX + 16];
        snprintf(what, sizeof what, "directory %s", path);
        if (lstat(path, &st) != 0 || !S_ISDIR(st.st_mode)) {
            lsa_diag_error(diag, (lsa_pos){0}, "%s changed while it was checked", what);
            return -1;
        }
        if (owner_and_mode_trusted(&st, what, diag) != 0) return -1;
    } while (cut_to_parent(path));
    return 0;
}

/* The directory holding the resolved file `real`, and everything above. */
static int parents_trusted(const char *real, lsa_diag *diag)
{
    char dir[PATH_MAX];
    snprintf(dir, sizeof dir, "%s", real);
    cut_to_parent(dir);
    return lsa_trust_directories(dir, diag);
}

/* Fails the open: closes fd (if open), frees *real, records the failure. */
static int fail(int fd, char **real, lsa_trust_failure *failure, lsa_trust_failure kind)
{
    if (fd >= 0) close(fd);
    free(*real);
    *real = NULL;
    *failure = kind;
    return -1;
}

int lsa_trust_open(const char *path, int check_trust, char **real, lsa_diag *diag,
                   lsa_trust_failure *failure)
{
    struct stat checked, opened;
    if (!(*real = realpath(path, NULL))) {
        lsa_diag_error(diag, (lsa_pos){0}, "cannot resolve its path: %s", strerror(errno));
        return fail(-1, real, failure, LSA_TRUST_UNREADABLE);
    }
    if (lstat(*real, &checked) != 0 || !S_ISREG(checked.st_mode)) {
        lsa_diag_error(diag, (lsa_pos){0}, "%s is not a regular file", *real);
        return fail(-1, real, failure, LSA_TRUST_UNREADABLE);
    }
    if (check_trust && (parents_trusted(*real, diag) != 0 ||
                        owner_and_mode_trusted(&checked, "the file", diag) != 0))
        return fail(-1, real, failure, LSA_TRUST_REFUSED);
    /* O_NONBLOCK: a FIFO swapped in after the check must not block */
    int fd = open(*real, O_RDONLY | O_CLOEXEC | O_NOFOLLOW | O_NONBLOCK);
    if (fd < 0) {
        lsa_diag_error(diag, (lsa_pos){0}, "cannot open it: %s", strerror(errno));
        return fail(-1, real, failure, LSA_TRUST_UNREADABLE);
    }
    if (fstat(fd, &opened) != 0 || !S_ISREG(opened.st_mode) || opened.st_dev != checked.st_dev ||
        opened.st_ino != checked.st_ino) {
        lsa_diag_error(diag, (lsa_pos){0}, "the file changed while it was checked");
        return fail(fd, real, failure, LSA_TRUST_REFUSED);
    }
    if (check_trust && owner_and_mode_trusted(&opened, "the file", diag) != 0)
        return fail(fd, real, failure, LSA_TRUST_REFUSED);
    return fd;
}
