/* sweep_mat.h — a sweep's result as a .mat file (sweep_mat.c;
 * docs/sweeps.md, "A .mat file"): collected in memory through a sink,
 * written whole at the end. */
#ifndef LSA_SWEEP_MAT_H
#define LSA_SWEEP_MAT_H

#include "output/atomic_file.h"
#include "sweep/sweep_run.h"

typedef struct lsa_sweep_mat {
    const lsa_model *model;
    size_t points, columns;
    double *numbers;    /* column k's cells at numbers + k * points      */
    const char **words; /* and its words (statuses; NULL for a number)   */
    lsa_atomic_file file;
} lsa_sweep_mat;

/* Ready for the sweep's rows: FILE's temporary beside it (an unwritable
 * directory fails here, before any point runs) and memory for every
 * cell.  An existing FILE is refused unless `replace`.  0, or -1 with a
 * message. */
int lsa_sweep_mat_open(lsa_sweep_mat *s, const char *path, const lsa_model *model, int replace,
                       lsa_diag *d);
/* The sink that keeps the rows (each point's at its index). */
lsa_sweep_sink lsa_sweep_mat_sink(lsa_sweep_mat *s);
/* Writes the file, reads it back and names it (replacing a file there
 * only if `replace`); frees s.  0, or -1 with a message (and no FILE). */
int lsa_sweep_mat_close(lsa_sweep_mat *s, int replace, lsa_diag *d);
/* Frees s, removing the temporary. */
void lsa_sweep_mat_abort(lsa_sweep_mat *s);

#endif
