/* sweep_file.c — a sweep's output FILE and its record FILE.provenance.json
 * (docs/sweeps.md): FILE is locked against a second writer while a sweep
 * writes it, and its header and record are in place before any point
 * runs (the record before FILE is named), so that a kill at any moment
 * leaves no FILE or one that --resume continues. */
#define _DEFAULT_SOURCE
#include <errno.h>
#include <fcntl.h>
#include <stdlib.h>
#include <string.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include "output/atomic_file.h"
#include "output/output.h"
#include "sweep/sweep_run.h"

#define LOCK_TRIES 8 /* the file replaced (--force) between open and lock */

char *lsa_sweep_record_path(const char *output)
{
    size_t size = strlen(output) + sizeof ".provenance.json";
    char *path = malloc(size);
    if (path) snprintf(path, size, "%s.provenance.json", output);
    return path;
}

/* The record (lsa_json_provenance of the model: the values at point 0,
 * and the grid, lsa_json_sweep; the rows hold the axes' values) in its
 * closed, unnamed temporary. */
static int record_prepare(lsa_atomic_file *a, const char *record, const lsa_model *m, lsa_diag *d)
{
    if (lsa_atomic_open(a, NULL, record, d) != 0) return -1;
    lsa_json_provenance(a->f, m, lsa_json_sweep);
    fputc('\n', a->f);
    if (lsa_atomic_close(a, d) != 0) {
        lsa_atomic_abort(a);
        return -1;
    }
    return 0;
}

static int record_write(const char *record, const lsa_model *m, lsa_diag *d)
{
    lsa_atomic_file a;
    if (record_prepare(&a, record, m, d) != 0) return -1;
    int rc = lsa_atomic_publish(&a, 1, d);
    lsa_atomic_abort(&a);
    return rc;
}

/* On --resume: the record the sweep started with must have this run's
 * fingerprint (the same lamsa and plugin versions, solver settings,
 * values and grid; paths may differ), else the file would mix two sets of
 * settings.  A missing record (an older sweep) is written now.  0 or -1. */
static int record_check(const char *record, const lsa_model *m, lsa_diag *d)
{
    char now[17], then[17], text[4096];
    if (lsa_provenance_fingerprint(m, lsa_json_sweep, now) != 0) return -1;
    FILE *f = fopen(record, "r");
    if (!f) return record_write(record, m, d);
    size_t n = fread(text, 1, sizeof text - 1, f);
    fclose(f);
    text[n] = '\0';
    if (lsa_sweep_record_fingerprint(text, then) == 0 && strcmp(then, now) == 0) return 0;
    lsa_diag_error(d, (lsa_pos){record, 0, 0},
                   "the sweep was started with other settings (a lamsa or plugin "
                   "version, a solver setting, a parameter value, or an axis or expression "
                   "of the sweep differs from this run's, fingerprint %s): resuming would "
                   "mix them in one file; undo the change, or start again with --force",
                   now);
    return -1;
}

int lsa_sweep_record_fingerprint(const char *record, char out[17])
{
    const char *key = "\"fingerprint\": \"", *at = strstr(record, key);
    if (!at) return -1;
    at += strlen(key);
    size_t n = strcspn(at, "\"");
    if (n != 16 || at[n] != '"') return -1;
    memcpy(out, at, 16);
    out[16] = '\0';
    return 0;
}

/* The existing file `path` opened with `flags` and locked: its descriptor;
 * -1 if there is none (errno ENOENT, no message); -2 with a message (in
 * use by another sweep, unreadable). */
static int open_locked(const char *path, int flags, lsa_diag *d)
{
    for (int tries = 0; tries < LOCK_TRIES; tries++) {
        int fd = open(path, flags | O_CLOEXEC);
        if (fd < 0 && errno == ENOENT) return -1;
        if (fd < 0) {
            lsa_diag_error(d, (lsa_pos){path, 0, 0}, "cannot be opened: %s", strerror(errno));
            return -2;
        }
        if (flock(fd, LOCK_EX | LOCK_NB) != 0) {
            int e = errno;
            close(fd);
            if (e == EWOULDBLOCK)
                lsa_diag_error(d, (lsa_pos){path, 0, 0},
                               "another lamsa sweep is writing this file (it is locked); "
                               "wait for it to end, or stop it, before writing it again");
            else
                lsa_diag_error(d, (lsa_pos){path, 0, 0}, "cannot be locked: %s", strerror(e));
            return -2;
        }
        struct stat held, named;
        if (fstat(fd, &held) == 0 && stat(path, &named) == 0 && held.st_dev == named.st_dev &&
            held.st_ino == named.st_ino)
            return fd;
        close(fd); /* replaced before it was locked: open the new one */
    }
    lsa_diag_error(d, (lsa_pos){path, 0, 0}, "keeps being replaced by another program");
    return -2;
}

static void exists(const char *path, lsa_diag *d)
{
    lsa_diag_error(d, (lsa_pos){path, 0, 0},
                   "exists: --resume continues it, --force overwrites it");
}

/* A new file with the header, locked, synced, named `path` (replacing an
 * existing one only if `replace`) after its record beside it, so that a
 * file of that name always has its record.  The directory is locked. */
static FILE *start_locked(const char *path, const char *record, const char *header,
                          const lsa_model *m, int replace, lsa_diag *d)
{
    lsa_atomic_file csv, prov;
    if (record_prepare(&prov, record, m, d) != 0) return NULL;
    if (lsa_atomic_open(&csv, NULL, path, d) != 0) {
        lsa_atomic_abort(&prov);
        return NULL;
    }
    int rc = flock(fileno(csv.f), LOCK_EX | LOCK_NB) == 0 ? 0 : -1;
    if (rc != 0) lsa_diag_error(d, (lsa_pos){path, 0, 0}, "cannot be locked: %s", strerror(errno));
    if (rc == 0 && (fputs(header, csv.f) == EOF || lsa_atomic_sync(&csv, d) != 0)) rc = -1;
    if (rc == 0) rc = lsa_atomic_publish(&prov, 1, d);
    if (rc == 0 && lsa_atomic_publish(&csv, replace, d) != 0) {
        if (!replace && errno == EEXIST) exists(path, d); /* made by another program */
        rc = -1;
    }
    lsa_atomic_abort(&prov);
    if (rc != 0) {
        lsa_atomic_abort(&csv);
        return NULL;
    }
    return lsa_atomic_release(&csv);
}

/* start_locked with path's directory locked (lsa_dir_lock): two sweeps
 * starting one file at once are one sweep and one "exists", and neither
 * replaces the other's record. */
static FILE *start(const char *path, const char *record, const char *header, const lsa_model *m,
                   int replace, lsa_diag *d)
{
    const char *slash = strrchr(path, '/');
    int dir_len = slash ? (int)(slash - path) + (slash == path) : 1;
    char *dir = malloc((size_t)dir_len + 1);
    if (!dir) {
        lsa_diag_error(d, (lsa_pos){path, 0, 0}, "out of memory");
        return NULL;
    }
    snprintf(dir, (size_t)dir_len + 1, "%.*s", dir_len, slash ? path : ".");
    int lock = lsa_dir_lock(dir, d);
    free(dir);
    if (lock < 0) return NULL;
    FILE *f = NULL;
    struct stat st;
    if (!replace && lstat(path, &st) == 0)
        exists(path, d);
    else
        f = start_locked(path, record, header, m, replace, d);
    close(lock);
    return f;
}

/* The locked existing file: checked and continued at its end. */
static FILE *resume(int fd, const char *path, const char *record, const char *header,
                    const lsa_model *m, lsa_sweep_range range, size_t *first, lsa_diag *d)
{
    FILE *f = fdopen(fd, "r+");
    if (!f) {
        lsa_diag_error(d, (lsa_pos){path, 0, 0}, "cannot be opened: %s", strerror(errno));
        close(fd);
        return NULL;
    }
    long keep;
    if (lsa_sweep_resume_check(f, path, m, range, header, first, &keep, d) != 0 ||
        record_check(record, m, d) != 0 ||
        lsa_sweep_resume_continue(f, path, header, keep, d) != 0) {
        fclose(f);
        return NULL;
    }
    return f;
}

FILE *lsa_sweep_open_file(const char *path, const lsa_model *m, lsa_sweep_range range,
                          lsa_sweep_mode mode, size_t *first, lsa_diag *d)
{
    *first = range.begin;
    char *header = lsa_sweep_header(m), *record = lsa_sweep_record_path(path);
    FILE *f = NULL;
    if (!header || !record) {
        lsa_diag_error(d, (lsa_pos){0}, "out of memory");
    } else if (mode == LSA_SWEEP_NEW) {
        f = start(path, record, header, m, 0, d);
    } else {
        int fd = open_locked(path, mode == LSA_SWEEP_RESUME ? O_RDWR : O_RDONLY, d);
        if (fd >= 0 && mode == LSA_SWEEP_RESUME) {
            f = resume(fd, path, record, header, m, range, first, d);
        } else if (fd != -2) {
            f = start(path, record, header, m, fd >= 0, d);
            if (fd >= 0) close(fd); /* the replaced file's lock */
        }
    }
    free(header);
    free(record);
    return f;
}
