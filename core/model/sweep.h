/* sweep.h — parameter sweeps and coupled parameters in a model.
 *
 * A model may carry
 *  - a `sweep:` section: axes, each a component parameter ("load.mass") or
 *    a free variable (an identifier without a dot), with its values
 *    (linspace, logspace or an explicit list);
 *  - expression parameters: a parameter whose value in the file is a string
 *    "= EXPR" (parsed and evaluated by muParser), of swept variables and
 *    of other components' parameters, written `role.param` in the
 *    expression.
 * The grid's points are numbered in row-major order: the LAST axis varies
 * fastest.  Format and rules: docs/model-format.md, "Sweeps". */
#ifndef LSA_SWEEP_H
#define LSA_SWEEP_H

#include <stddef.h>

#include "base/diag.h"

/* How an axis's values were given (set by the loader). */
typedef enum lsa_axis_spacing {
    LSA_AXIS_LIST,     /* an explicit list                  */
    LSA_AXIS_LINSPACE, /* {linspace: [a, b, n]}             */
    LSA_AXIS_LOGSPACE  /* {logspace: [a, b, n]}             */
} lsa_axis_spacing;

typedef struct lsa_sweep_axis {
    char *name;     /* as written: "load.mass" or a free variable "s"       */
    int role;       /* lsa_role of the parameter, or -1 for a free variable */
    int param;      /* index in that component's parameter table, or -1     */
    double *values; /* count values, in the order written / generated       */
    size_t count;
    lsa_pos pos;
    lsa_axis_spacing spacing;
} lsa_sweep_axis;

/* Where one name of an expression takes its value from (set by the
 * loader): a component parameter, or a free variable's axis. */
typedef struct lsa_expression_input {
    int role, param; /* the parameter, or -1, -1 for a free variable         */
    int axis;        /* the free variable's axis, or -1                      */
} lsa_expression_input;

typedef struct lsa_expression {
    int role, param; /* the parameter whose value it gives                   */
    char *text;      /* as written, without the leading "=" (and without
                        surrounding white space)                          */
    int parsed;      /* its syntax and names are fine: it can be evaluated   */
    char **names;    /* the names it uses, as written ("load.mass", "s")     */
    size_t nnames;
    lsa_pos pos;
    /* Set by the loader: */
    int text_column;              /* the file column of text[0] on pos's
                                     line, 0 if unknown (a --set, or a
                                     scalar not written as read)         */
    lsa_expression_input *inputs; /* where each name's value comes from    */
} lsa_expression;

typedef struct lsa_sweep {
    lsa_sweep_axis *axes;
    size_t naxes;
    lsa_expression *expressions; /* in an order where each expression's
                                    inputs come before it (cycles are a
                                    load error)                          */
    size_t nexpressions;
    size_t points; /* product of the axes' counts; 1 if none */
} lsa_sweep;

/* Coordinates of point `index`: coord[k] = axes[k].values[i_k]. */
void lsa_sweep_coordinates(const lsa_sweep *s, size_t index, double *coord);

#endif
