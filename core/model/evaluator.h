/* evaluator.h — libmatheval behind one process-wide lock.
 *
 * libmatheval is not thread-safe: evaluator_create parses through global
 * variables (flex and bison state), and evaluator_evaluate stores the
 * variables' values in the evaluator's own symbol table before it walks
 * the expression tree, so two threads evaluating one evaluator race.
 * Every call goes through these wrappers, which hold a mutex for the call:
 * an evaluation is a few hundred nanoseconds, against milliseconds for a
 * simulation, and nothing is allocated per call. */
#ifndef LSA_MODEL_EVALUATOR_H
#define LSA_MODEL_EVALUATOR_H

/* An evaluator of `text` (which lsa_expr_parse_text accepted), or NULL if
 * libmatheval rejects it or runs out of memory. */
void *lsa_evaluator_create(const char *text);

/* The value with names[i] = values[i] (n of them). */
double lsa_evaluator_evaluate(void *evaluator, int n, char **names,
                              double *values);

void lsa_evaluator_destroy(void *evaluator); /* NULL is ignored */

#endif
