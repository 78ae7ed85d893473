/* expr_order.c — the order in which expressions are evaluated: each one
 * after the expressions that compute the parameters it uses (a depth-first
 * topological sort).  A cycle among them is an error, reported once per
 * cycle with its path ("latch.radius -> load.mass -> latch.radius": the
 * expression of latch.radius uses load.mass, whose expression uses
 * latch.radius) at the expression where the search entered it.  An axis
 * over a parameter that an expression computes is an error too. */
#include <stdlib.h>
#include <string.h>

#include "loader.h"

enum { NEW, ON_PATH, DONE };

typedef struct order {
    lsa_loader *ld;
    lsa_expression *ex;
    size_t n;
    unsigned char *state;
    unsigned char *cyclic; /* in a cycle already reported */
    size_t *path, depth;
    size_t *sorted, nsorted;
} order;

/* The expression computing (role, param), or -1. */
static long producer(const lsa_sweep *s, int role, int param)
{
    for (size_t i = 0; i < s->nexpressions; i++)
        if (s->expressions[i].role == role && s->expressions[i].param == param) return (long)i;
    return -1;
}

/* " at line L, column C" or " by --set '...'" */
static void add_pos(lsa_text *t, lsa_pos pos)
{
    if (pos.line > 0)
        lsa_text_addf(t, " at line %d, column %d", pos.line, pos.column);
    else if (pos.file)
        lsa_text_addf(t, " by %s", pos.file);
}

static void check_axes(lsa_loader *ld)
{
    const lsa_sweep *s = &ld->model->sweep;
    for (size_t k = 0; k < s->naxes; k++) {
        const lsa_sweep_axis *a = &s->axes[k];
        long i = a->role >= 0 ? producer(s, a->role, a->param) : -1;
        if (i < 0) continue;
        lsa_text t;
        lsa_text_init(&t);
        lsa_text_addf(&t,
                      "sweep axis '%s': the parameter is also given by "
                      "an expression",
                      a->name);
        add_pos(&t, s->expressions[i].pos);
        lsa_text_addf(&t, "; a parameter is either swept or computed, not "
                          "both");
        lsa_diag_error(ld->diag, a->pos, "%s", lsa_text_str(&t));
    }
}

static void report_cycle(order *o, size_t from)
{
    const lsa_expression *first = &o->ex[o->path[from]];
    lsa_text t;
    lsa_text_init(&t);
    lsa_expression_where(&t, o->ld, first);
    lsa_text_addf(&t, ": the expressions depend on each other in a cycle: ");
    for (size_t d = from; d < o->depth; d++) {
        const lsa_expression *e = &o->ex[o->path[d]];
        lsa_text_ref(&t, o->ld->model, e->role, e->param);
        lsa_text_addf(&t, " -> ");
        o->cyclic[o->path[d]] = 1;
    }
    lsa_text_ref(&t, o->ld->model, first->role, first->param);
    lsa_diag_error(o->ld->diag, first->pos, "%s", lsa_text_str(&t));
}

static void back_edge(order *o, size_t k)
{
    if (o->cyclic[k]) return;
    size_t from = 0;
    while (o->path[from] != k) from++;
    report_cycle(o, from);
}

static void visit(order *o, size_t i)
{
    o->state[i] = ON_PATH;
    o->path[o->depth++] = i;
    const lsa_expression *e = &o->ex[i];
    for (size_t j = 0; e->inputs && j < e->nnames; j++) {
        const lsa_expression_input *in = &e->inputs[j];
        long k = in->role >= 0 ? producer(&o->ld->model->sweep, in->role, in->param) : -1;
        if (k < 0) continue;
        if (o->state[k] == NEW)
            visit(o, (size_t)k);
        else if (o->state[k] == ON_PATH)
            back_edge(o, (size_t)k);
    }
    o->depth--;
    o->state[i] = DONE;
    o->sorted[o->nsorted++] = i;
}

static int reorder(order *o)
{
    lsa_expression *copy = malloc(o->n * sizeof *copy);
    if (!copy) return -1;
    for (size_t k = 0; k < o->n; k++) copy[k] = o->ex[o->sorted[k]];
    memcpy(o->ex, copy, o->n * sizeof *copy);
    free(copy);
    return 0;
}

static int sort(lsa_loader *ld)
{
    lsa_sweep *s = &ld->model->sweep;
    size_t n = s->nexpressions;
    order o = {ld,
               s->expressions,
               n,
               calloc(n, 1),
               calloc(n, 1),
               calloc(n, sizeof(size_t)),
               0,
               calloc(n, sizeof(size_t)),
               0};
    int status = -1;
    if (o.state && o.cyclic && o.path && o.sorted) {
        for (size_t i = 0; i < n; i++)
            if (o.state[i] == NEW) visit(&o, i);
        status = reorder(&o);
    }
    free(o.state);
    free(o.cyclic);
    free(o.path);
    free(o.sorted);
    return status;
}

void lsa_expressions_order(lsa_loader *ld)
{
    if (ld->model->sweep.nexpressions == 0) return;
    check_axes(ld);
    if (sort(ld) != 0)
        lsa_diag_error(ld->diag, ld->model->sweep.expressions[0].pos, "out of memory");
}
