/* param_names.c — every "role.param" of a system's components, as the
 * candidates of a "did you mean" (registry.h). */
#include <stdlib.h>
#include <string.h>

#include "host/registry.h"

static size_t pool_size(const lamsa_component *const component[LSA_ROLE_COUNT])
{
    size_t n = 0;
    for (int r = 0; r < LSA_ROLE_COUNT; r++) {
        const lamsa_component *c = component[r];
        for (uint32_t i = 0; c && i < c->param_count; i++)
            n += strlen(lsa_role_name((lsa_role)r)) + 2 + strlen(lsa_param_at(c, i)->name);
    }
    return n;
}

static void pool_fill(lsa_param_names *p, const lamsa_component *const component[LSA_ROLE_COUNT])
{
    char *dst = p->buf;
    for (int r = 0; r < LSA_ROLE_COUNT; r++) {
        const lamsa_component *c = component[r];
        for (uint32_t i = 0; c && i < c->param_count; i++) {
            const char *role = lsa_role_name((lsa_role)r);
            const char *param = lsa_param_at(c, i)->name;
            size_t lr = strlen(role), lp = strlen(param);
            memcpy(dst, role, lr);
            dst[lr] = '.';
            memcpy(dst + lr + 1, param, lp + 1);
            lsa_names_add(&p->names, dst);
            dst += lr + lp + 2;
        }
    }
}

void lsa_param_names_init(lsa_param_names *p,
                          const lamsa_component *const component[LSA_ROLE_COUNT])
{
    lsa_names_init(&p->names);
    p->buf = malloc(pool_size(component) + 1);
    if (p->buf) pool_fill(p, component);
}

void lsa_param_names_free(lsa_param_names *p)
{
    lsa_names_free(&p->names);
    free(p->buf);
}
