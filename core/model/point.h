/* point.h — internal: evaluating a model's expressions, shared by
 * lsa_model_point / lsa_model_apply_expressions (point.c) and the loader's
 * evaluation at point 0 (expression.c). */
#ifndef LSA_MODEL_POINT_H
#define LSA_MODEL_POINT_H

#include <stddef.h>

#include "model.h"

/* Evaluates every expression of m in order into v, the free variables
 * taking their values at sweep point `index`, and checks each result.
 * Returns 0, or -1 with *failed the index of the expression whose value
 * (left in v) is bad and what is wrong with it as an error in `diag`
 * without a position, to follow the value in the caller's message ("is out
 * of range; expected a value > 0 m"). */
int lsa_point_expressions(const lsa_model *m, size_t index, lsa_point_values *v, size_t *failed,
                          lsa_diag *diag);

#endif
