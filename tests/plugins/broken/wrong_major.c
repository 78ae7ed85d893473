/* wrong_major — loader test plugin: abi_major = 99, which every 1.x host
 * refuses. */
#include "minimal_spring.h"

MINIMAL_SPRING_PARAMS
MINIMAL_SPRING_API
MINIMAL_SPRING_DESCRIPTOR("wrong_major_spring", 99u, LAMSA_ABI_MINOR, sizeof(lamsa_component),
                          minimal_create, &minimal_spring_api)
MINIMAL_SPRING_ENTRY
