/* sample_spool.c — a system's time series kept whole for a .mat file
 * (output.h): its rows appended to an unnamed temporary file beside the
 * output, which a worker process of `run --isolate` writes as well as
 * lamsa itself. */
#define _DEFAULT_SOURCE
#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "output/output.h"

int lsa_spool_open(lsa_spool *s, const char *beside, lsa_diag *d)
{
    memset(s, 0, sizeof *s);
    char *tmp;
    int fd = lsa_temp_beside(beside, &tmp);
    if (fd >= 0) {
        unlink(tmp); /* unnamed: nothing to remove on any exit */
        free(tmp);
        s->f = fdopen(fd, "w+");
        if (!s->f) close(fd);
    }
    if (s->f) return 0;
    lsa_diag_error(d, (lsa_pos){beside, 0, 0}, "cannot be written: %s", strerror(errno));
    return -1;
}

int lsa_spool_row(const lsa_sample *row, void *spool)
{
    lsa_spool *s = spool;
    if (!s->error && fwrite(row, sizeof *row, 1, s->f) != 1) s->error = errno ? errno : EIO;
    return s->error ? -1 : 0;
}

int lsa_spool_failed(const lsa_spool *s, const char *path, lsa_diag *d)
{
    if (!s->error) return 0;
    lsa_diag_error(d, (lsa_pos){path, 0, 0}, "cannot be written: %s", strerror(s->error));
    return -1;
}

int lsa_spool_read(lsa_spool *s, const char *path, lsa_samples *out, lsa_diag *d)
{
    if (lsa_spool_failed(s, path, d) != 0) return -1;
    memset(out, 0, sizeof *out);
    errno = 0;
    long size = fseek(s->f, 0, SEEK_END) != 0 ? -1 : ftell(s->f);
    size_t n = size > 0 ? (size_t)size / sizeof *out->rows : 0;
    out->rows = size >= 0 ? malloc((n ? n : 1) * sizeof *out->rows) : NULL;
    if (out->rows && fseek(s->f, 0, SEEK_SET) == 0 &&
        fread(out->rows, sizeof *out->rows, n, s->f) == n) {
        out->n = n;
        return 0;
    }
    lsa_diag_error(d, (lsa_pos){path, 0, 0}, "cannot be written: its time series: %s",
                   strerror(errno ? errno : EIO));
    free(out->rows);
    out->rows = NULL;
    return -1;
}

void lsa_spool_close(lsa_spool *s)
{
    if (s->f) fclose(s->f);
    s->f = NULL;
}
