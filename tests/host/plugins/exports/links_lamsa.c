/* links_lamsa — exports-check test plugin: links the shared liblamsa (and
 * calls into it, so --as-needed keeps the NEEDED entry).  check_exports.sh
 * must reject it: a plugin links nothing of lamsa. */
#include "minimal_spring.h"

#include <lamsa/lamsa.h>

static lamsa_instance *linked_create(const lamsa_host *host, const double *values)
{
    if (!lamsa_version()[0]) return NULL;
    return minimal_create(host, values);
}

MINIMAL_SPRING_PARAMS
MINIMAL_SPRING_API
MINIMAL_SPRING_DESCRIPTOR("links_lamsa_spring", LAMSA_ABI_MAJOR, LAMSA_ABI_MINOR,
                          sizeof(lamsa_component), linked_create, &minimal_spring_api)
MINIMAL_SPRING_ENTRY
