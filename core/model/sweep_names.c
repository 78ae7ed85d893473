/* sweep_names.c — how a sweep's columns are named (docs/sweeps.md, "The
 * CSV"): an axis or coupled parameter's unit, and a coupled parameter's
 * "ROLE.PARAM". */
#include <stdio.h>

#include "base/names.h"
#include "host/registry.h"
#include "model/model.h"

const char *lsa_sweep_unit(const lsa_model *m, int role, int param)
{
    if (role < 0) return "-";
    const lamsa_param *p = lsa_param_at(m->component[role].desc, (uint32_t)param);
    return *p->unit ? p->unit : "-";
}

void lsa_sweep_coupled_name(const lsa_model *m, const lsa_expression *e, char *buf, size_t n)
{
    const lamsa_param *p = lsa_param_at(m->component[e->role].desc, (uint32_t)e->param);
    snprintf(buf, n, "%s.%s", lsa_role_name((lsa_role)e->role), p->name);
}
