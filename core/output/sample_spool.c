/* sample_spool.c — a system's time series kept whole for a .mat file
 * (output.h): its rows appended to an unnamed temporary file, which a
 * worker process of `run --isolate` writes as well as lamsa itself. */
#include <errno.h>
#include <stdlib.h>
#include <string.h>

#include "output/output.h"

int lsa_spool_open(lsa_spool *s, lsa_diag *d)
{
    memset(s, 0, sizeof *s);
    s->f = tmpfile();
    if (s->f) return 0;
    lsa_diag_error(d, (lsa_pos){0}, "cannot make a temporary file for the time series: %s",
                   strerror(errno));
    return -1;
}

int lsa_spool_row(const lsa_sample *row, void *spool)
{
    lsa_spool *s = spool;
    if (!s->error && fwrite(row, sizeof *row, 1, s->f) != 1) s->error = errno ? errno : EIO;
    return s->error ? -1 : 0;
}

int lsa_spool_read(lsa_spool *s, lsa_samples *out, lsa_diag *d)
{
    memset(out, 0, sizeof *out);
    long size = s->error || fseek(s->f, 0, SEEK_END) != 0 ? -1 : ftell(s->f);
    size_t n = size > 0 ? (size_t)size / sizeof *out->rows : 0;
    out->rows = size >= 0 ? malloc((n ? n : 1) * sizeof *out->rows) : NULL;
    if (out->rows && fseek(s->f, 0, SEEK_SET) == 0 &&
        fread(out->rows, sizeof *out->rows, n, s->f) == n) {
        out->n = n;
        return 0;
    }
    int e = s->error ? s->error : errno ? errno : EIO;
    lsa_diag_error(d, (lsa_pos){0}, "the time series' temporary file failed: %s", strerror(e));
    free(out->rows);
    out->rows = NULL;
    return -1;
}

void lsa_spool_close(lsa_spool *s)
{
    if (s->f) fclose(s->f);
    s->f = NULL;
}
