/* resume.c — continuing a stopped sweep: the file must hold this sweep's
 * header and rows 0..n-1 in order, every field of the form its column
 * has (a point number, the grid's coordinates, numbers or empty, status
 * names, a loading limit's name or empty).  A partial last line (the run was stopped while writing
 * it) is cut off, so the sweep ends with every point exactly once; a damaged row before it is an
 * error naming its line and column. */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "base/text.h"
#include "sweep/sweep_run.h"

#define STATUS_FIELDS 2 /* lamsa.status, direct.status */

typedef struct reader {
    FILE *f;
    const char *path;
    const lsa_model *model;
    lsa_diag *diag;
    lsa_sweep_range range; /* the points the file is to hold */
    size_t fields;         /* per row, as in the header */
    double *coord;         /* the grid's coordinates of the expected point */
    int line;              /* of the row being read, 1-based */
} reader;

static int fail(lsa_diag *d, lsa_pos pos, const char *why)
{
    lsa_diag_error(d, pos, "cannot resume: %s", why);
    return -1;
}

static size_t count_fields(const char *line)
{
    size_t n = 1;
    for (; *line && *line != '\n'; line++) n += *line == ',';
    return n;
}

/* A number as the sweep writes it (%.17g, inf, -inf), the whole field. */
static int parse_number(const char *s, size_t len, double *v)
{
    char buf[64];
    if (len == 0 || len >= sizeof buf) return -1;
    memcpy(buf, s, len);
    buf[len] = '\0';
    if (strcmp(buf, "inf") == 0 || strcmp(buf, "-inf") == 0) {
        *v = buf[0] == '-' ? -INFINITY : INFINITY;
        return 0;
    }
    char *end;
    errno = 0;
    *v = strtod(buf, &end);
    int digit_first = (buf[0] >= '0' && buf[0] <= '9') || buf[0] == '-';
    return digit_first && *end == '\0' && isfinite(*v) ? 0 : -1;
}

static int is_status(const char *s, size_t len)
{
    static const char *const extra = "bad_parameter";
    if (len == strlen(extra) && strncmp(s, extra, len) == 0) return 1;
    for (int k = LAMSA_STATUS_ERROR; k <= LAMSA_STATUS_PLUGIN_FAILED; k++) {
        const char *name = lsa_status_name((lamsa_status)k);
        if (len == strlen(name) && strncmp(s, name, len) == 0) return 1;
    }
    return 0;
}

/* A loading limit's name, or empty (LaMSA did not load, bad_parameter). */
static int is_loading_limit(const char *s, size_t len)
{
    for (int k = LSA_LIMIT_MOTOR; k <= LSA_LIMIT_FRICTION; k++) {
        const char *name = lsa_loading_limit_name((lsa_loading_limit)k);
        if (len == strlen(name) && strncmp(s, name, len) == 0) return 1;
    }
    return len == 0;
}

/* What is wrong with field k (s, len) of point `index`'s row, or NULL. */
static const char *field_problem(const reader *r, size_t k, const char *s, size_t len, size_t index)
{
    const lsa_sweep *sw = &r->model->sweep;
    size_t statuses = 1 + sw->naxes + sw->nexpressions;
    double v;
    if (k == 0) {
        char *end;
        errno = 0;
        unsigned long long got = strtoull(s, &end, 10);
        if (len == 0 || s[0] < '0' || s[0] > '9' || (size_t)(end - s) != len || errno ||
            got != index)
            return "the point number is not the next point's";
        return NULL;
    }
    if (k <= sw->naxes)
        return parse_number(s, len, &v) == 0 && v == r->coord[k - 1]
                   ? NULL
                   : "the coordinate is not this point's in the sweep's grid";
    if (k >= statuses && k < statuses + STATUS_FIELDS)
        return is_status(s, len) ? NULL : "not a status name";
    if (k == statuses + STATUS_FIELDS) /* lamsa.loading_limit */
        return is_loading_limit(s, len) ? NULL : "not a loading limit's name";
    return len == 0 || parse_number(s, len, &v) == 0 ? NULL : "not a number";
}

/* A damaged row: what is wrong (t), and what to do. */
static int damaged(const reader *r, lsa_pos pos, lsa_text *t)
{
    lsa_text_addf(t, " (the file is damaged: delete this row and those after it to "
                     "resume, or start again with --force)");
    return fail(r->diag, pos, lsa_text_str(t));
}

/* Checks one complete row, of point `index`; 0 or -1 with a message. */
static int check_row(reader *r, const char *line, size_t index)
{
    lsa_pos pos = {r->path, r->line, 0};
    lsa_text t;
    lsa_text_init(&t);
    if (index >= r->range.end && r->range.begin == 0 && r->range.end == r->model->sweep.points) {
        lsa_text_addf(&t, "more rows than the sweep's %zu points", r->model->sweep.points);
        return damaged(r, pos, &t);
    }
    if (index >= r->range.end) {
        lsa_text_addf(&t, "more rows than the shard's points %zu to %zu", r->range.begin,
                      r->range.end - 1);
        return damaged(r, pos, &t);
    }
    size_t fields = count_fields(line);
    if (fields != r->fields) {
        lsa_text_addf(&t, "the row of point %zu has %zu field%s, the header %zu", index, fields,
                      fields == 1 ? "" : "s", r->fields);
        return damaged(r, pos, &t);
    }
    lsa_sweep_coordinates(&r->model->sweep, index, r->coord);
    const char *s = line;
    for (size_t k = 0; k < r->fields; k++) {
        size_t len = strcspn(s, ",\n");
        const char *why = field_problem(r, k, s, len, index);
        if (why) {
            lsa_text_addf(&t, "row of point %zu: field %zu ", index, k + 1);
            lsa_text_quote(&t, s, len);
            lsa_text_addf(&t, ": %s", why);
            pos.column = (int)(s - line) + 1;
            return damaged(r, pos, &t);
        }
        s += len + 1;
    }
    return 0;
}

/* Checks the complete rows after the header; *n is the point after the
 * last, *end the offset after it.  A partial last line is left to be cut off. */
static int check_rows(reader *r, size_t *n, long *end)
{
    char *line = NULL;
    size_t cap = 0;
    ssize_t got;
    int rc = 0;
    *n = r->range.begin;
    *end = ftell(r->f);
    while (rc == 0 && (got = getline(&line, &cap, r->f)) > 0) {
        r->line++;
        if (line[got - 1] != '\n' || (size_t)got != strlen(line)) {
            if (getc(r->f) == EOF) {
                lsa_diag_warning(r->diag, (lsa_pos){r->path, r->line, 0},
                                 "an incomplete last row (the sweep was stopped while "
                                 "writing it) is cut off and computed again");
                break;
            }
            rc = fail(r->diag, (lsa_pos){r->path, r->line, 0}, "the row holds a NUL byte");
        } else if ((rc = check_row(r, line, *n)) == 0) {
            (*n)++;
            *end = ftell(r->f);
        }
    }
    if (rc == 0 && ferror(r->f))
        rc = fail(r->diag, (lsa_pos){r->path, 0, 0}, "the file cannot be read");
    free(line);
    return rc;
}

/* Reads the header line: 0 if it is `header`; 1 if the file is empty or
 * holds only a beginning of it (stopped before its first line was
 * written); -1 with a message otherwise. */
static int read_header(reader *r, const char *header)
{
    char *line = NULL;
    size_t cap = 0;
    ssize_t got = getline(&line, &cap, r->f);
    r->line = 1;
    int rc;
    if (got <= 0)
        rc = ferror(r->f) ? -2 : 1;
    else if (strcmp(line, header) == 0)
        rc = 0;
    else if (line[got - 1] != '\n' && strncmp(line, header, (size_t)got) == 0)
        rc = 1;
    else
        rc = -1;
    free(line);
    if (rc == -2) return fail(r->diag, (lsa_pos){r->path, 0, 0}, "the file cannot be read");
    if (rc == -1)
        return fail(r->diag, (lsa_pos){r->path, 1, 0},
                    "its header is not this sweep's (another model, axes or version)");
    return rc;
}

int lsa_sweep_resume_check(FILE *f, const char *path, const lsa_model *m, lsa_sweep_range range,
                           const char *header, size_t *n, long *keep, lsa_diag *d)
{
    reader r = {f, path, m, d, range, count_fields(header), NULL, 0};
    *n = range.begin;
    *keep = 0;
    r.coord = calloc(m->sweep.naxes + 1, sizeof *r.coord);
    if (!r.coord) return fail(d, (lsa_pos){path, 0, 0}, "out of memory");
    int rc = read_header(&r, header);
    if (rc == 1)
        rc = 0; /* keep nothing: the header is written again */
    else if (rc == 0)
        rc = check_rows(&r, n, keep);
    free(r.coord);
    return rc;
}

int lsa_sweep_resume_continue(FILE *f, const char *path, const char *header, long keep, lsa_diag *d)
{
    errno = 0;
    if (ftruncate(fileno(f), keep) != 0 || fseek(f, 0, SEEK_END) != 0 ||
        (keep == 0 && (fputs(header, f) == EOF || fflush(f) != 0 || fsync(fileno(f)) != 0))) {
        lsa_diag_error(d, (lsa_pos){path, 0, 0}, "cannot be written: %s",
                       strerror(errno ? errno : EIO));
        return -1;
    }
    return 0;
}
