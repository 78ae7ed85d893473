/* constructor — exports-check test plugin: exports only the entry point but
 * has a constructor and a writable static.  check_exports.sh must reject
 * it: a plugin has no constructors, destructors or writable globals. */
#include "minimal_spring.h"

static volatile int loaded_count; /* volatile: kept by any optimiser */

__attribute__((constructor)) static void on_load(void) { loaded_count++; }

static lamsa_instance *counting_create(const lamsa_host *host, const double *values)
{
    if (loaded_count < 0) return NULL;
    return minimal_create(host, values);
}

MINIMAL_SPRING_PARAMS
MINIMAL_SPRING_API
MINIMAL_SPRING_DESCRIPTOR("constructor_spring", LAMSA_ABI_MAJOR, LAMSA_ABI_MINOR,
                          sizeof(lamsa_component), counting_create, &minimal_spring_api)
MINIMAL_SPRING_ENTRY
