/* newer_minor — loader test plugin: abi_minor newer than the host's, which
 * it refuses. */
#include "minimal_spring.h"

MINIMAL_SPRING_PARAMS
MINIMAL_SPRING_API
MINIMAL_SPRING_DESCRIPTOR("newer_minor_spring", LAMSA_ABI_MAJOR, LAMSA_ABI_MINOR + 1u,
                          sizeof(lamsa_component), minimal_create, &minimal_spring_api)
MINIMAL_SPRING_ENTRY
