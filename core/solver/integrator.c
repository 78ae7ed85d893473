/* integrator.c — the table of integrator backends and the calls that
 * dispatch to the chosen one (integrator.h). */
#include "solver/integrator_backend.h"

#include <stdlib.h>
#include <string.h>

struct lsa_integrator {
    const lsa_integrator_type *type;
    void *state;
};

const lsa_integrator_type *const lsa_integrator_types[LSA_INTEGRATOR_TYPE_COUNT] = {
    &lsa_integrator_arkode_type, &lsa_integrator_dopri5_type};

const lsa_integrator_type *lsa_integrator_type_find(const char *name)
{
    for (int i = 0; i < LSA_INTEGRATOR_TYPE_COUNT; i++)
        if (strcmp(lsa_integrator_types[i]->name, name) == 0) return lsa_integrator_types[i];
    return NULL;
}

lsa_integrator *lsa_integrator_new(const lsa_integrator_type *type)
{
    lsa_integrator *it = malloc(sizeof *it);
    if (!it) return NULL;
    it->type = type;
    it->state = type->alloc();
    if (!it->state) {
        free(it);
        return NULL;
    }
    return it;
}

void lsa_integrator_free(lsa_integrator *it)
{
    if (!it) return;
    it->type->free(it->state);
    free(it);
}

const lsa_integrator_type *lsa_integrator_type_of(const lsa_integrator *it) { return it->type; }

int lsa_integrator_start(lsa_integrator *it, const lsa_problem *p, double t0, const double *u0,
                         double rtol, double atol)
{
    if (p->nquantities > 0 && !it->type->locates_extrema) return -1;
    return it->type->start(it->state, p, t0, u0, rtol, atol);
}

lsa_step_result lsa_integrator_step(lsa_integrator *it, double t_stop, double *t, double *u)
{
    return it->type->step(it->state, t_stop, t, u);
}

const int *lsa_integrator_events(const lsa_integrator *it) { return it->type->events(it->state); }

int lsa_integrator_set_max_step(lsa_integrator *it, double h_max)
{
    return it->type->set_max_step(it->state, h_max);
}

int lsa_integrator_dense(lsa_integrator *it, double t, double *u)
{
    return it->type->dense(it->state, t, u);
}

double lsa_integrator_step_start(const lsa_integrator *it)
{
    return it->type->step_start(it->state);
}

double lsa_integrator_last_step(const lsa_integrator *it) { return it->type->last_step(it->state); }

long lsa_integrator_rhs_evals(const lsa_integrator *it) { return it->type->rhs_evals(it->state); }

const char *lsa_integrator_error(const lsa_integrator *it) { return it->type->error(it->state); }

int lsa_integrator_left_domain(const lsa_integrator *it)
{
    return it->type->left_domain(it->state);
}

size_t lsa_integrator_extrema(const lsa_integrator *it, const double **rows)
{
    *rows = NULL;
    return it->type->extrema ? it->type->extrema(it->state, rows) : 0;
}
