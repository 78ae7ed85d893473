/* mpi_module.h — the table of lamsa-mpi.so (mpi_module.c), the module
 * that links libmpi, which sweep_mpi.c loads when an MPI launcher started
 * lamsa (lsa_mpi_launched; host/module.h: libmpi is mapped only then).
 * Every call is on MPI_COMM_WORLD, from the thread that initialised MPI.
 * A request is opaque, NULL once done.  Append-only within a version. */
#ifndef LSA_SWEEP_MPI_MODULE_H
#define LSA_SWEEP_MPI_MODULE_H

#include <stddef.h>

#include "host/module.h"

#define LSA_MPI_MODULE_FILE "lamsa-mpi.so"
#define LSA_MPI_MODULE_SYMBOL "lsa_mpi_module_table"
#define LSA_MPI_MODULE_VERSION 1u

typedef struct lsa_mpi_module {
    lsa_module_header header; /* LSA_MPI_MODULE_VERSION, sizeof(lsa_mpi_module) */
    /* MPI_Init_thread (MPI_THREAD_FUNNELED), then this rank and the
     * number of ranks: 0, or -1 */
    int (*init)(int *rank, int *ranks);
    void (*world)(int *rank, int *ranks);
    void (*finalize)(void); /* if initialised and not finalised yet */
    void (*abort)(int code);
    int (*all_min)(int value);           /* the least of every rank's value */
    void (*broadcast)(long long *value); /* rank 0's *value, on every rank */
    /* n bytes to rank `to` / at most capacity from rank `from`, under tag:
     * the pending request, or NULL (out of memory) */
    void *(*isend)(const void *bytes, size_t n, int to, int tag);
    void *(*irecv)(void *bytes, size_t capacity, int from, int tag);
    /* Whether the request is done: 1 (then freed, *bytes the length
     * received if bytes is not NULL) or 0 */
    int (*test)(void *request, size_t *bytes);
} lsa_mpi_module;

/* The module's one exported symbol, LSA_MPI_MODULE_SYMBOL. */
const lsa_mpi_module *lsa_mpi_module_table(void);

#endif
