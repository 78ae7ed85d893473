/* size_short — loader test plugin: struct_size one pointer smaller than a
 * 1.0 descriptor (it does not cover the `load` table pointer); the host
 * must refuse it.  (A plugin built against an older minor declares a
 * shorter struct_size, but never shorter than 1.0's.) */
#include "minimal_spring.h"

MINIMAL_SPRING_PARAMS
MINIMAL_SPRING_API
MINIMAL_SPRING_DESCRIPTOR("size_short_spring", LAMSA_ABI_MAJOR, LAMSA_ABI_MINOR,
                          sizeof(lamsa_component) - sizeof(void *), minimal_create,
                          &minimal_spring_api)
MINIMAL_SPRING_ENTRY
