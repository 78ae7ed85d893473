/* good_extra — loader test plugin: a valid spring, test_extra_spring, loaded
 * beside the broken ones. */
#include "minimal_spring.h"

MINIMAL_SPRING_PARAMS
MINIMAL_SPRING_API
MINIMAL_SPRING_DESCRIPTOR("test_extra_spring", LAMSA_ABI_MAJOR, LAMSA_ABI_MINOR,
                          sizeof(lamsa_component), minimal_create, &minimal_spring_api)
MINIMAL_SPRING_ENTRY
