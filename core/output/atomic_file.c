/* atomic_file.c — see atomic_file.h. */
#define _DEFAULT_SOURCE
#include "output/atomic_file.h"

#include <errno.h>
#include <fcntl.h>
#include <stdlib.h>
#include <string.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

/* Bytes of the final name kept in the temporary's, so that ".tmp-" and
 * ".XXXXXX" still fit in NAME_MAX (255). */
#define NAME_KEPT 200

static char *join(const char *dir, const char *name)
{
    size_t n = (dir ? strlen(dir) + 1 : 0) + strlen(name) + 1;
    char *p = malloc(n);
    if (p) snprintf(p, n, "%s%s%s", dir ? dir : "", dir ? "/" : "", name);
    return p;
}

/* The process's umask, read without changing it for long. */
static mode_t current_umask(void)
{
    mode_t mask = umask(022);
    umask(mask);
    return mask;
}

int lsa_temp_beside(const char *path, char **tmp)
{
    const char *slash = strrchr(path, '/');
    const char *base = slash ? slash + 1 : path;
    int dir_len = slash ? (int)(slash - path) + 1 : 0;
    size_t base_len = strlen(base) < NAME_KEPT ? strlen(base) : NAME_KEPT;
    size_t n = (size_t)dir_len + base_len + sizeof ".tmp-.XXXXXX";
    *tmp = malloc(n);
    if (!*tmp) {
        errno = ENOMEM;
        return -1;
    }
    snprintf(*tmp, n, "%.*s.tmp-%.*s.XXXXXX", dir_len, path, (int)base_len, base);
    int fd = mkstemp(*tmp);
    if (fd < 0 || fchmod(fd, 0666 & ~current_umask()) != 0) {
        int e = errno;
        if (fd >= 0) {
            close(fd);
            unlink(*tmp);
        }
        free(*tmp);
        *tmp = NULL;
        errno = e;
        return -1;
    }
    return fd;
}

static int failed(lsa_atomic_file *a, lsa_diag *d, int error)
{
    lsa_diag_error(d, (lsa_pos){a->path, 0, 0}, "cannot be written: %s", strerror(error));
    return -1;
}

static void free_names(lsa_atomic_file *a)
{
    free(a->path);
    free(a->tmp_path);
    a->path = a->tmp_path = NULL;
}

int lsa_atomic_open(lsa_atomic_file *a, const char *dir, const char *name, lsa_diag *d)
{
    memset(a, 0, sizeof *a);
    a->path = join(dir, name);
    if (!a->path) return failed(a, d, ENOMEM);
    int fd = lsa_temp_beside(a->path, &a->tmp_path);
    if (fd >= 0 && !(a->f = fdopen(fd, "w"))) {
        int e = errno;
        close(fd);
        errno = e;
        fd = -1;
    }
    if (fd < 0) {
        failed(a, d, errno);
        lsa_atomic_abort(a);
        return -1;
    }
    return 0;
}

int lsa_atomic_sync(lsa_atomic_file *a, lsa_diag *d)
{
    errno = 0;
    if (fflush(a->f) != 0 || ferror(a->f) || fsync(fileno(a->f)) != 0)
        return failed(a, d, errno ? errno : EIO);
    return 0;
}

int lsa_atomic_close(lsa_atomic_file *a, lsa_diag *d)
{
    int rc = lsa_atomic_sync(a, d);
    if (fclose(a->f) != 0 && rc == 0) rc = failed(a, d, errno);
    a->f = NULL;
    return rc;
}

int lsa_atomic_publish(lsa_atomic_file *a, int replace, lsa_diag *d)
{
    int rc = replace ? rename(a->tmp_path, a->path) : link(a->tmp_path, a->path);
    int e = errno;
    if (rc != 0 || !replace) unlink(a->tmp_path);
    free(a->tmp_path);
    a->tmp_path = NULL;
    if (rc != 0 && (replace || e != EEXIST)) failed(a, d, e);
    errno = e;
    return rc == 0 ? 0 : -1;
}

void lsa_atomic_abort(lsa_atomic_file *a)
{
    if (a->f) fclose(a->f);
    a->f = NULL;
    if (a->tmp_path) unlink(a->tmp_path);
    free_names(a);
}

FILE *lsa_atomic_release(lsa_atomic_file *a)
{
    FILE *f = a->f;
    a->f = NULL;
    free_names(a);
    return f;
}

int lsa_dir_lock(const char *dir, lsa_diag *d)
{
    int fd = open(dir, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    int rc;
    while (fd >= 0 && (rc = flock(fd, LOCK_EX)) != 0 && errno == EINTR) continue;
    if (fd >= 0 && rc != 0) {
        int e = errno;
        close(fd);
        fd = -1;
        errno = e;
    }
    if (fd < 0) lsa_diag_error(d, (lsa_pos){dir, 0, 0}, "cannot be locked: %s", strerror(errno));
    return fd;
}
