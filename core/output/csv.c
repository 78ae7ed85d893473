/* csv.c — time-series CSV files (model.md §7 columns), written through a
 * temporary (atomic_file.h) so that no half-written file is ever left
 * under its final name. */
#include <errno.h>
#include <string.h>

#include "output/output.h"

int lsa_csv_open(lsa_csv *c, const char *dir, const char *name, lsa_diag *d)
{
    memset(c, 0, sizeof *c);
    if (lsa_atomic_open(&c->file, dir, name, d) != 0) return -1;
    for (int j = 0; j < LSA_SAMPLE_COLUMNS; j++)
        fprintf(c->file.f, "%s,", lsa_sample_columns[j].header);
    fputs(LSA_PHASE_COLUMN "\n", c->file.f);
    return 0;
}

int lsa_csv_row(const lsa_sample *r, void *csv)
{
    lsa_csv *c = csv;
    int failed = 0;
    for (int j = 0; j < LSA_SAMPLE_COLUMNS; j++)
        failed |= fprintf(c->file.f, "%.17g,", lsa_sample_value(r, j)) < 0;
    failed |= fprintf(c->file.f, "%s\n", lsa_phase_name(r->phase)) < 0;
    if (failed && !c->error) c->error = errno ? errno : EIO;
    return c->error ? -1 : 0;
}

int lsa_csv_close(lsa_csv *c, lsa_diag *d)
{
    if (c->error) {
        lsa_diag_error(d, (lsa_pos){c->file.path, 0, 0}, "cannot be written: %s",
                       strerror(c->error));
        fclose(c->file.f);
        c->file.f = NULL;
        return -1;
    }
    return lsa_atomic_close(&c->file, d);
}
