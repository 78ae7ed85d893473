/* sweep_merge.c — `lamsa sweep --merge -o FILE SHARD...` (docs/sweeps.md):
 * the files of `lamsa sweep --shard K/N` into the file one process
 * writes, byte for byte.  The shards must be of one sweep (their records'
 * fingerprints and their headers equal), complete and together every
 * point exactly once; else nothing is written.  The rows are copied in
 * grid order; FILE's record is the shards' (they are one). */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <stdlib.h>
#include <string.h>

#include "output/atomic_file.h"
#include "sweep/sweep_run.h"

typedef struct shard {
    const char *path;
    FILE *f;
    char *record; /* its record's text */
    char *header;
    char *row; /* its first row (NULL: none), then the row being copied */
    size_t cap, begin;
    int line;
} shard;

static char *read_all(const char *path)
{
    FILE *f = fopen(path, "r");
    if (!f) return NULL;
    char *text = NULL;
    size_t len = 0, cap = 0, got;
    char buf[4096];
    while ((got = fread(buf, 1, sizeof buf, f)) > 0) {
        if (len + got + 1 > cap) {
            cap = 2 * (len + got + 1);
            char *bigger = realloc(text, cap);
            if (!bigger) break;
            text = bigger;
        }
        memcpy(text + len, buf, got);
        len += got;
    }
    int bad = ferror(f) || (len > 0 && !text);
    fclose(f);
    if (bad || !text) {
        free(text);
        return bad ? NULL : strdup("");
    }
    text[len] = '\0';
    return text;
}

/* The grid's number of points, from a record's "sweep" member; 0 or -1. */
static int record_points(const char *record, size_t *points)
{
    const char *key = "\"order\": \"row-major\", \"points\": ", *at = strstr(record, key);
    if (!at) return -1;
    char *end;
    errno = 0;
    unsigned long long n = strtoull(at + strlen(key), &end, 10);
    if (errno || (*end != ',' && *end != '}')) return -1;
    *points = (size_t)n;
    return 0;
}

/* A complete line into s->row: 1, 0 at the end, -1 (with a message) for a
 * partial last line or a read error. */
static int next_line(shard *s, lsa_diag *d)
{
    ssize_t got = getline(&s->row, &s->cap, s->f);
    if (got <= 0) {
        if (!ferror(s->f)) return 0;
        lsa_diag_error(d, (lsa_pos){s->path, 0, 0}, "cannot be read: %s", strerror(errno));
        return -1;
    }
    s->line++;
    if (s->row[got - 1] == '\n' && (size_t)got == strlen(s->row)) return 1;
    lsa_diag_error(d, (lsa_pos){s->path, s->line, 0},
                   "an incomplete last row: the shard was stopped; finish it first "
                   "(lamsa sweep --shard K/N -o %s --resume)",
                   s->path);
    return -1;
}

static int point_of(const char *row, size_t *point)
{
    char *end;
    errno = 0;
    unsigned long long p = strtoull(row, &end, 10);
    if (row[0] < '0' || row[0] > '9' || *end != ',' || errno) return -1;
    *point = (size_t)p;
    return 0;
}

/* Opens a shard: its record, header and first row (its first point). */
static int open_shard(shard *s, lsa_diag *d)
{
    char *record = lsa_sweep_record_path(s->path);
    if (!record) return -1;
    s->f = fopen(s->path, "r");
    if (!s->f) {
        lsa_diag_error(d, (lsa_pos){s->path, 0, 0}, "cannot be opened: %s", strerror(errno));
        free(record);
        return -1;
    }
    s->record = read_all(record);
    char fingerprint[17];
    int rc = 0;
    if (!s->record || lsa_sweep_record_fingerprint(s->record, fingerprint) != 0) {
        lsa_diag_error(d, (lsa_pos){record, 0, 0},
                       "missing or not a sweep's record: a shard of `lamsa sweep --shard K/N "
                       "-o FILE` has its record FILE.provenance.json beside it");
        rc = -1;
    }
    free(record);
    if (rc == 0 && next_line(s, d) != 1) {
        if (!d->errors) lsa_diag_error(d, (lsa_pos){s->path, 1, 0}, "empty: not a sweep's CSV");
        rc = -1;
    }
    if (rc == 0) s->header = strdup(s->row);
    if (rc == 0 && !s->header) rc = -1;
    int got = rc == 0 ? next_line(s, d) : -1;
    if (got == 0) {
        free(s->row);
        s->row = NULL;
        s->cap = 0;
    } else if (got == 1 && point_of(s->row, &s->begin) != 0) {
        lsa_diag_error(d, (lsa_pos){s->path, s->line, 1}, "not a sweep row (no point number)");
        got = -1;
    }
    return got < 0 ? -1 : 0;
}

static void close_shard(shard *s)
{
    if (s->f) fclose(s->f);
    free(s->record);
    free(s->header);
    free(s->row);
}

/* Shards with rows first, by their first point. */
static int by_begin(const void *a, const void *b)
{
    const shard *x = a, *y = b;
    if (!x->row || !y->row) return !x->row - !y->row;
    return x->begin < y->begin ? -1 : x->begin > y->begin;
}

/* The shards are of one sweep: fingerprints and headers equal. */
static int same_sweep(shard *s, size_t n, lsa_diag *d)
{
    char first[17], other[17];
    lsa_sweep_record_fingerprint(s[0].record, first); /* open_shard: each has one */
    for (size_t k = 1; k < n; k++) {
        lsa_sweep_record_fingerprint(s[k].record, other);
        if (strcmp(first, other) != 0) {
            lsa_diag_error(d, (lsa_pos){s[k].path, 0, 0},
                           "a shard of another sweep than %s (its record's fingerprint is %s, "
                           "%s's %s: another model, grid, setting or version)",
                           s[0].path, other, s[0].path, first);
            return -1;
        }
        if (strcmp(s[0].header, s[k].header) != 0) {
            lsa_diag_error(d, (lsa_pos){s[k].path, 1, 0},
                           "its header is not %s's: a shard of another sweep", s[0].path);
            return -1;
        }
    }
    return 0;
}

static void missing(size_t from, size_t to, lsa_diag *d)
{
    lsa_diag_error(d, (lsa_pos){0},
                   "cannot merge: points %zu to %zu are in none of the shards given: a shard "
                   "is missing or was not finished (finish it with --resume)",
                   from, to - 1);
}

/* Copies shard s's rows into out, checking they are points *next, ... */
static int copy_rows(shard *s, FILE *out, size_t *next, lsa_diag *d)
{
    if (s->begin > *next) {
        missing(*next, s->begin, d);
        return -1;
    }
    int got = 1;
    for (size_t point; got == 1; got = next_line(s, d)) {
        if (point_of(s->row, &point) != 0) {
            lsa_diag_error(d, (lsa_pos){s->path, s->line, 1}, "not a sweep row (no point number)");
            return -1;
        }
        if (point != *next) {
            lsa_diag_error(d, (lsa_pos){s->path, s->line, 1},
                           "row of point %zu where point %zu belongs: the shards overlap, or "
                           "this one is damaged",
                           point, *next);
            return -1;
        }
        if (fputs(s->row, out) == EOF) return -1;
        (*next)++;
    }
    return got;
}

static int merge_rows(shard *s, size_t n, FILE *out, size_t points, lsa_diag *d)
{
    size_t next = 0;
    if (fputs(s[0].header, out) == EOF) return -1;
    for (size_t k = 0; k < n && s[k].row; k++)
        if (copy_rows(&s[k], out, &next, d) != 0) return -1;
    if (next < points) {
        missing(next, points, d);
        return -1;
    }
    return 0;
}

/* FILE's record and FILE, named only once both are whole. */
static int publish(const char *path, const shard *s, size_t n, size_t points, int force,
                   lsa_diag *d)
{
    char *record = lsa_sweep_record_path(path);
    if (!record) return -1;
    lsa_atomic_file csv, prov;
    int rc = lsa_atomic_open(&prov, NULL, record, d);
    free(record);
    if (rc != 0) return -1;
    if (fputs(s[0].record, prov.f) == EOF || lsa_atomic_close(&prov, d) != 0 ||
        lsa_atomic_open(&csv, NULL, path, d) != 0) {
        lsa_atomic_abort(&prov);
        return -1;
    }
    size_t errors = d->errors;
    rc = merge_rows((shard *)s, n, csv.f, points, d);
    if (rc != 0 && d->errors == errors)
        lsa_diag_error(d, (lsa_pos){path, 0, 0}, "cannot be written: %s", strerror(errno));
    if (rc == 0) rc = lsa_atomic_close(&csv, d);
    if (rc == 0) rc = lsa_atomic_publish(&prov, force, d);
    if (rc == 0 && lsa_atomic_publish(&csv, force, d) != 0) rc = -1;
    if (rc != 0 && errno == EEXIST)
        lsa_diag_error(d, (lsa_pos){path, 0, 0}, "exists: --force overwrites it");
    lsa_atomic_abort(&prov);
    lsa_atomic_abort(&csv);
    return rc;
}

int lsa_sweep_merge(const char *path, const char *const *paths, size_t n, int force, lsa_diag *d)
{
    shard *s = calloc(n, sizeof *s);
    if (!s) return -1;
    int rc = 0;
    for (size_t k = 0; k < n && rc == 0; k++) {
        s[k].path = paths[k];
        rc = open_shard(&s[k], d);
    }
    size_t points = 0;
    if (rc == 0) rc = same_sweep(s, n, d);
    if (rc == 0 && record_points(s[0].record, &points) != 0) {
        lsa_diag_error(d, (lsa_pos){s[0].path, 0, 0}, "its record names no sweep grid");
        rc = -1;
    }
    if (rc == 0) {
        qsort(s, n, sizeof *s, by_begin);
        rc = publish(path, s, n, points, force, d);
    }
    for (size_t k = 0; k < n; k++) close_shard(&s[k]);
    free(s);
    return rc;
}
