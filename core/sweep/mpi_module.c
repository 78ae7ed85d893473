/* mpi_module.c — lamsa-mpi.so, the module that links libmpi (mpi_module.h's
 * table).  It exists for memory: linked into lamsa, libmpi costs every
 * command about 2 MiB of peak RSS, mpirun or not; dlopen'd by sweep_mpi.c
 * when a launcher started lamsa, it costs only those runs
 * (host/module.h).  No lamsa code and no writable data here: each
 * function is one or two MPI calls. */
#include <limits.h>
#include <stdlib.h>

#include <mpi.h>

#include "sweep/mpi_module.h"

/* A pending message: its request and status. */
typedef struct pending {
    MPI_Request request;
    MPI_Status status;
} pending;

static void world(int *rank, int *ranks)
{
    MPI_Comm_rank(MPI_COMM_WORLD, rank);
    MPI_Comm_size(MPI_COMM_WORLD, ranks);
}

static int init(int *rank, int *ranks)
{
    int level;
    if (MPI_Init_thread(NULL, NULL, MPI_THREAD_FUNNELED, &level) != MPI_SUCCESS) return -1;
    world(rank, ranks);
    return 0;
}

static void finalize(void)
{
    int started = 0, stopped = 0;
    MPI_Initialized(&started);
    MPI_Finalized(&stopped);
    if (started && !stopped) MPI_Finalize();
}

static void abort_all(int code) { MPI_Abort(MPI_COMM_WORLD, code); }

static int all_min(int value)
{
    int least = 0;
    MPI_Allreduce(&value, &least, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
    return least;
}

static void broadcast(long long *value) { MPI_Bcast(value, 1, MPI_LONG_LONG, 0, MPI_COMM_WORLD); }

static void *isend(const void *bytes, size_t n, int to, int tag)
{
    pending *p = n <= INT_MAX ? malloc(sizeof *p) : NULL;
    if (p) MPI_Isend(bytes, (int)n, MPI_BYTE, to, tag, MPI_COMM_WORLD, &p->request);
    return p;
}

static void *irecv(void *bytes, size_t capacity, int from, int tag)
{
    pending *p = capacity <= INT_MAX ? malloc(sizeof *p) : NULL;
    if (p) MPI_Irecv(bytes, (int)capacity, MPI_BYTE, from, tag, MPI_COMM_WORLD, &p->request);
    return p;
}

static int test(void *request, size_t *bytes)
{
    pending *p = request;
    int done = 0, got = 0;
    MPI_Test(&p->request, &done, &p->status);
    if (!done) return 0;
    if (bytes) {
        MPI_Get_count(&p->status, MPI_BYTE, &got);
        *bytes = got > 0 ? (size_t)got : 0;
    }
    free(p);
    return 1;
}

static const lsa_mpi_module table = {
    {LSA_MPI_MODULE_VERSION, sizeof(lsa_mpi_module)},
    init,
    world,
    finalize,
    abort_all,
    all_min,
    broadcast,
    isend,
    irecv,
    test,
};

/* The one exported symbol (the module is built with hidden visibility). */
__attribute__((visibility("default"))) const lsa_mpi_module *lsa_mpi_module_table(void)
{
    return &table;
}
