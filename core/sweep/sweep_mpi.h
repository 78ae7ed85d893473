/* sweep_mpi.h — `lamsa sweep` under MPI (`mpirun -n N lamsa sweep ...`,
 * docs/sweeps.md): the ranks split the grid's points chunk by chunk, and
 * rank 0 writes every row in grid order, the file one process writes.
 * Without MPI in the build (meson option mpi) the functions say so. */
#ifndef LSA_SWEEP_MPI_H
#define LSA_SWEEP_MPI_H

#include "sweep/sweep_run.h"

/* Whether an MPI launcher started this process (its environment names a
 * rank: OMPI_COMM_WORLD_SIZE, PMIX_RANK, PMI_RANK).  Otherwise MPI is
 * never initialised. */
int lsa_mpi_launched(void);
/* This process's rank as the launcher's environment names it (0 if it
 * does not), known before MPI is initialised. */
int lsa_mpi_env_rank(void);
/* The ranks on this machine (OMPI_COMM_WORLD_LOCAL_SIZE, ...; 1 if not
 * told), to share its cores between them. */
int lsa_mpi_local_ranks(void);

/* Initialises MPI (loading lamsa-mpi.so, mpi_module.h): this rank and
 * the number of ranks.  0; -1 with a message when this lamsa was built
 * without MPI; -2 with one when the module does not load or MPI does not
 * initialise (lamsa's installation, not the input). */
int lsa_mpi_start(int *rank, int *ranks, lsa_diag *diag);
void lsa_mpi_stop(void);
/* Ends every rank at once with `code` (a rank failed: the others would
 * wait for it). */
void lsa_mpi_abort(int code);
/* Whether every rank passes ok != 0 (each rank calls it once, at the
 * same step). */
int lsa_mpi_all(int ok);
/* Rank 0's *value, on every rank. */
void lsa_mpi_share(long long *value);

/* lsa_sweep_run on every rank: points [first, end) split by chunks
 * between the ranks (each on options->threads threads), the rows in grid
 * order into `out` on rank 0 (NULL on the others).  0, or -1 (diag). */
int lsa_sweep_run_mpi(const lsa_model *model, size_t first, FILE *out,
                      const lsa_sweep_options *options, lsa_sweep_totals *totals, lsa_diag *diag);

#endif
