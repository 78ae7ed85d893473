/* components.c — the C API's view of the plugin registry (<lamsa/lamsa.h>):
 * the components a context found, their descriptors and parameter tables
 * (plugin.h's own types), and the components of a simulation. */
#include "api/simulation.h"

API_EXPORT size_t lamsa_component_count(const lamsa_context *ctx)
{
    return lsa_registry_count(lsa_api_registry(ctx));
}

API_EXPORT const lamsa_component *lamsa_component_at(const lamsa_context *ctx, size_t index,
                                                     const char **file)
{
    const lsa_registry *r = lsa_api_registry(ctx);
    return index < lsa_registry_count(r) ? lsa_registry_at(r, index, file) : NULL;
}

API_EXPORT const lamsa_component *lamsa_component_find(const lamsa_context *ctx, const char *name,
                                                       const char **file)
{
    return lsa_registry_find(lsa_api_registry(ctx), name, file);
}

API_EXPORT const lamsa_param *lamsa_component_param(const lamsa_component *component,
                                                    uint32_t index)
{
    return index < component->param_count ? lsa_param_at(component, index) : NULL;
}

API_EXPORT const lamsa_component *lamsa_simulation_component(const lamsa_simulation *sim,
                                                             const char *role, const char **file)
{
    int r = lsa_role_of_name(role);
    if (r < 0) return NULL;
    if (file) *file = sim->file[r];
    return sim->component[r];
}
