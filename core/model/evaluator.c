/* evaluator.c — one muParser handle per expression, each bound to its own
 * input slots; see evaluator.h. */
#include "evaluator.h"

#include <math.h>
#include <muParserDLL.h>
#include <stdlib.h>

#include "expr_syntax.h"
#include "loader.h"

typedef struct evaluator {
    muParserHandle_t parser;
    double inputs[LSA_EXPR_MAX_NAMES]; /* bound to the expression's names */
    size_t ninputs;
    int failed; /* muParser failed: the handle may not be evaluated again */
} evaluator;

struct lsa_evaluators {
    size_t n;
    evaluator e[]; /* one per expression, in the sweep's order */
};

static int bind(evaluator *ev, const lsa_expression *e)
{
    ev->parser = lsa_expr_parser_new();
    if (!ev->parser) return -1;
    ev->ninputs = e->nnames;
    for (size_t j = 0; j < e->nnames; j++) mupDefineVar(ev->parser, e->names[j], &ev->inputs[j]);
    mupSetExpr(ev->parser, e->text);
    return mupError(ev->parser) ? -1 : 0;
}

lsa_evaluators *lsa_evaluators_create(const lsa_sweep *s)
{
    lsa_evaluators *set = calloc(1, sizeof *set + s->nexpressions * sizeof set->e[0]);
    if (!set) return NULL;
    set->n = s->nexpressions;
    for (size_t i = 0; i < s->nexpressions; i++) {
        if (s->expressions[i].nnames > LSA_EXPR_MAX_NAMES ||
            bind(&set->e[i], &s->expressions[i]) != 0) {
            lsa_evaluators_destroy(set);
            return NULL;
        }
    }
    return set;
}

/* NaN if muParser fails (it cannot, for a text it parsed at load: then
 * only running out of memory while compiling it at the first call). */
double lsa_evaluators_evaluate(lsa_evaluators *set, size_t i, const double *inputs)
{
    evaluator *ev = &set->e[i];
    if (ev->failed) return NAN;
    for (size_t j = 0; j < ev->ninputs; j++) ev->inputs[j] = inputs[j];
    double v = mupEval(ev->parser);
    ev->failed = mupError(ev->parser);
    return ev->failed ? NAN : v;
}

void lsa_evaluators_destroy(lsa_evaluators *set)
{
    if (!set) return;
    for (size_t i = 0; i < set->n; i++)
        if (set->e[i].parser) mupRelease(set->e[i].parser);
    free(set);
}
