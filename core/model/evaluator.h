/* evaluator.h — the expressions of a model evaluated with muParser, one
 * set of muParser handles per set of point values (model.h), so that
 * threads evaluating their own points share no state and take no lock.
 *
 * A muParser handle is independent of every other: mupEval reads and
 * writes only the handle (its bytecode, its stack) and the variables bound
 * to it — here the set's own input slots.  (muParser's C API keeps static
 * buffers only for names and messages it returns, which the evaluation
 * does not use: expr_syntax.c reads names through a variable factory, and
 * errors by code and position.) */
#ifndef LSA_MODEL_EVALUATOR_H
#define LSA_MODEL_EVALUATOR_H

#include <stddef.h>

#include "sweep.h"

typedef struct lsa_evaluators lsa_evaluators;

/* A handle for each expression of `s` (every one parsed and its names
 * resolved), or NULL (out of memory). */
lsa_evaluators *lsa_evaluators_create(const lsa_sweep *s);

/* The value of expression i of the sweep the set was made for, with its
 * names[j] = inputs[j]. */
double lsa_evaluators_evaluate(lsa_evaluators *set, size_t i, const double *inputs);

void lsa_evaluators_destroy(lsa_evaluators *set); /* NULL is ignored */

#endif
