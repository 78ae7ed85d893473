/* mpi_launch.c — whether an MPI launcher started this process, from its
 * environment alone (sweep_mpi.h): MPI is initialised only then. */
#include <stdlib.h>

#include "sweep/sweep_mpi.h"

int lsa_mpi_launched(void)
{
    return getenv("OMPI_COMM_WORLD_SIZE") || getenv("PMIX_RANK") || getenv("PMI_RANK");
}

int lsa_mpi_env_rank(void)
{
    static const char *const names[] = {"OMPI_COMM_WORLD_RANK", "PMIX_RANK", "PMI_RANK"};
    for (size_t k = 0; k < sizeof names / sizeof *names; k++)
        if (getenv(names[k])) return atoi(getenv(names[k]));
    return 0;
}

int lsa_mpi_local_ranks(void)
{
    static const char *const names[] = {"OMPI_COMM_WORLD_LOCAL_SIZE", "MPI_LOCALNRANKS",
                                        "PMI_LOCAL_SIZE"};
    for (size_t k = 0; k < sizeof names / sizeof *names; k++) {
        const char *v = getenv(names[k]);
        int n = v ? atoi(v) : 0;
        if (n > 0) return n;
    }
    return 1;
}
