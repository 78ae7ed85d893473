/* no_entry — loader test plugin: a valid descriptor, but exported under a
 * misspelt name, so the module has no LAMSA_PLUGIN_ENTRY symbol. */
#include "minimal_spring.h"

MINIMAL_SPRING_PARAMS
MINIMAL_SPRING_API
MINIMAL_SPRING_DESCRIPTOR("no_entry_spring", LAMSA_ABI_MAJOR, LAMSA_ABI_MINOR,
                          sizeof(lamsa_component), minimal_create, &minimal_spring_api)

LAMSA_EXPORT const lamsa_component *lamsa_plugin_descriptors(uint32_t index)
{
    return index == 0 ? &descriptor : NULL;
}
