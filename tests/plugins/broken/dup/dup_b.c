/* dup_b — loader test plugin: a valid spring named duplicate_name, as is the
 * one in dup_a.c: loading both is a duplicate-name error. */
#include "minimal_spring.h"

MINIMAL_SPRING_PARAMS
MINIMAL_SPRING_API
MINIMAL_SPRING_DESCRIPTOR("duplicate_name", LAMSA_ABI_MAJOR, LAMSA_ABI_MINOR,
                          sizeof(lamsa_component), minimal_create, &minimal_spring_api)
MINIMAL_SPRING_ENTRY
