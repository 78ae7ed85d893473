/* null_create — loader test plugin: no create function. */
#include "minimal_spring.h"

MINIMAL_SPRING_PARAMS
MINIMAL_SPRING_API
MINIMAL_SPRING_DESCRIPTOR("null_create_spring", LAMSA_ABI_MAJOR, LAMSA_ABI_MINOR,
                          sizeof(lamsa_component), NULL, &minimal_spring_api)
MINIMAL_SPRING_ENTRY
