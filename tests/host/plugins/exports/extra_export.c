/* extra_export — exports-check test plugin: built WITHOUT hidden visibility,
 * so it exports a helper function and a writable global besides the entry
 * point.  check_exports.sh must reject it. */
#include "minimal_spring.h"

int extra_export_counter;           /* a writable global: exported (B) */
double extra_export_helper(double); /* a helper: exported (T)          */

double extra_export_helper(double x)
{
    extra_export_counter++;
    return 2.0 * x;
}

MINIMAL_SPRING_PARAMS
MINIMAL_SPRING_API
MINIMAL_SPRING_DESCRIPTOR("extra_export_spring", LAMSA_ABI_MAJOR, LAMSA_ABI_MINOR,
                          sizeof(lamsa_component), minimal_create, &minimal_spring_api)
MINIMAL_SPRING_ENTRY
