/* short_struct — loader test plugin: struct_size 16, smaller than any 1.x
 * descriptor. */
#include "minimal_spring.h"

MINIMAL_SPRING_PARAMS
MINIMAL_SPRING_API
MINIMAL_SPRING_DESCRIPTOR("short_struct_spring", LAMSA_ABI_MAJOR, LAMSA_ABI_MINOR, 16u,
                          minimal_create, &minimal_spring_api)
MINIMAL_SPRING_ENTRY
