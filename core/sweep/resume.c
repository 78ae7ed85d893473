/* resume.c — continuing a killed sweep (issue 4): the file must hold this
 * sweep's header and rows 0..n-1 in order; a partial last line (the run
 * was killed while writing it) is cut off, so the sweep ends with every
 * point exactly once. */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "sweep/sweep_run.h"

static int fail(lsa_diag *d, const char *path, const char *why)
{
    lsa_diag_error(d, (lsa_pos){path, 0, 0}, "cannot resume: %s", why);
    return -1;
}

/* Reads the header line; 0 if it equals `header`. */
static int same_header(FILE *f, const char *header)
{
    size_t len = strlen(header);
    char *line = malloc(len + 2);
    if (!line) return -1;
    int same = fgets(line, (int)len + 2, f) && strcmp(line, header) == 0;
    free(line);
    return same ? 0 : -1;
}

/* Counts complete rows, checks each begins with its index; *end is the
 * offset after the last complete row. */
static int count_rows(FILE *f, size_t *n, long *end)
{
    char *line = NULL;
    size_t cap = 0;
    ssize_t got;
    *n = 0;
    *end = ftell(f);
    while ((got = getline(&line, &cap, f)) > 0) {
        if (line[got - 1] != '\n') break; /* the partial last line */
        char *stop;
        unsigned long long index = strtoull(line, &stop, 10);
        if (stop == line || *stop != ',' || index != *n) {
            free(line);
            return -1;
        }
        (*n)++;
        *end = ftell(f);
    }
    free(line);
    return 0;
}

int lsa_sweep_resume_point(const char *path, const char *header, size_t *n, lsa_diag *d)
{
    FILE *f = fopen(path, "r");
    if (!f) return fail(d, path, "the file cannot be read");
    long end = 0;
    int rc = 0;
    if (same_header(f, header) != 0)
        rc = fail(d, path, "its header is not this sweep's (another model, axes or version)");
    else if (count_rows(f, n, &end) != 0)
        rc = fail(d, path, "its rows are not the sweep's points in order");
    fclose(f);
    if (rc == 0 && truncate(path, end) != 0) rc = fail(d, path, "cutting off the partial row failed");
    return rc;
}
