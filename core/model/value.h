/* value.h — reading one parameter value and checking it against the
 * parameter's table entry (type, NaN/∞, [min, max], integer).
 *
 * Shared by model-file sections and --set, so both give the same
 * messages: "<param> in <where>: expected ..., got ...". */
#ifndef LSA_MODEL_VALUE_H
#define LSA_MODEL_VALUE_H

#include "base/diag.h"
#include "lamsa/plugin.h"
#include "base/param_check.h"
#include "base/text.h"

/* Where a value comes from: a YAML node, or the text of a --set. */
typedef struct lsa_value_src {
    lsa_pos pos;
    const char *text; /* the scalar's text; NULL for a sequence / mapping */
    const char *kind; /* "a mapping", ... (used when text is NULL)         */
    int quoted;       /* a quoted or block scalar: a string, not a number */
    int text_column;  /* the file column of text[0], on pos's line, when the
                         scalar is written on one line as read (no escape,
                         no folding); 0 if not, or not in a file          */
} lsa_value_src;

/* The length of the number in `text` if it is written "NUMBER UNIT" (a
 * decimal number, blanks, a unit), else 0. */
size_t lsa_value_unit_form(const char *text);

/* Reads src as a value of `rule`: a bare number in the parameter's unit,
 * or "NUMBER UNIT" converted to it (units.h).  Returns 0 with *out set, or -1 after
 * reporting why to `diag` at src->pos (*out is then NaN). */
int lsa_value_read(lsa_diag *diag, const lsa_value_src *src, const char *where, lsa_param_rule rule,
                   double *out);

#endif
