/* sweep_mpi_none.c — sweep_mpi.h in a build without MPI: started by
 * mpirun, lamsa says it cannot take part. */
#include <stdlib.h>

#include "sweep/sweep_mpi.h"

int lsa_mpi_start(int *rank, int *ranks, lsa_diag *d)
{
    *rank = 0;
    *ranks = 1;
    lsa_diag_error(d, (lsa_pos){0},
                   "started by an MPI launcher, but this lamsa was built without MPI "
                   "(meson option mpi): run it without mpirun, or use --shard K/N");
    return -1;
}

void lsa_mpi_stop(void) {}

void lsa_mpi_abort(int code) { exit(code); }

int lsa_mpi_all(int ok) { return ok; }

void lsa_mpi_share(long long *value) { (void)value; }

int lsa_sweep_run_mpi(const lsa_model *m, size_t first, FILE *out, const lsa_sweep_options *o,
                      lsa_sweep_totals *totals, lsa_diag *d)
{
    lsa_sweep_sink sink = lsa_sweep_csv_sink(out);
    return lsa_sweep_run(m, first, &sink, o, totals, d);
}
