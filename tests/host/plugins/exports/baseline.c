/* baseline — the smallest plugin: one descriptor, no code beyond it.  It is
 * what the toolchain alone puts into a module (crt's .init_array entry,
 * its .data/.bss objects), against which check_exports.sh compares. */
#include "minimal_spring.h"

MINIMAL_SPRING_PARAMS
MINIMAL_SPRING_API
MINIMAL_SPRING_DESCRIPTOR("baseline_spring", LAMSA_ABI_MAJOR, LAMSA_ABI_MINOR,
                          sizeof(lamsa_component), minimal_create, &minimal_spring_api)
MINIMAL_SPRING_ENTRY
