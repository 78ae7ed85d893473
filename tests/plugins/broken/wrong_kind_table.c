/* wrong_kind_table — loader test plugin: kind spring, but its spring table
 * is NULL (and no other table is set). */
#include "minimal_spring.h"

MINIMAL_SPRING_PARAMS
MINIMAL_SPRING_DESCRIPTOR("wrong_kind_table_spring", LAMSA_ABI_MAJOR, LAMSA_ABI_MINOR,
                          sizeof(lamsa_component), minimal_create, NULL)
MINIMAL_SPRING_ENTRY
