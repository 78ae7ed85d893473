/* param_check.h — a number checked against a parameter's table entry
 * (plugin.h's lamsa_param: NaN/∞, [min, max], boolean, integer), and the
 * words messages describe parameters with.  Shared by every layer that
 * takes values: model files and --set (model/value.h), computed values
 * (sweeps, expressions) and the C API's lamsa_simulation_set. */
#ifndef LSA_BASE_PARAM_CHECK_H
#define LSA_BASE_PARAM_CHECK_H

#include "base/diag.h"
#include "base/text.h"
#include "lamsa/plugin.h"

/* A parameter as values are checked against it: a plugin's table entry,
 * or a solver setting (which may have to be an integer). */
typedef struct lsa_param_rule {
    const lamsa_param *param;
    int integer;
} lsa_param_rule;

/* Message fragments of the checks, for readers of written values too. */
#define LSA_MUST_BE_FINITE " (this parameter must be finite)"
#define LSA_SUBNORMAL                                                                              \
    "is subnormal (nonzero, but of magnitude below %.17g, the smallest "                           \
    "normal double): a value that small cannot be computed with; write 0 "                         \
    "or a normal number"

/* Outside [min, max] as the entry's EXCLUSIVE flags read them (NaN is). */
int lsa_param_below_min(const lamsa_param *p, double v);
int lsa_param_above_max(const lamsa_param *p, double v);
/* Nonzero and below the smallest normal double. */
int lsa_is_subnormal(double v);

/* Checks a value against `rule`.  Returns 0, or -1 after reporting what
 * is wrong with it as an error without a position, its text to follow the
 * value in the caller's message (lsa_diag_last_error): "is out of range;
 * expected a value > 0 m", "is not a number (NaN)", "is not allowed (this
 * parameter must be finite)", ... */
int lsa_value_check(double v, lsa_param_rule rule, lsa_diag *diag);

/* Appends v in the shortest of %.15g / %.17g that reads back as v
 * ("0.001", "inf", "nan"). */
void lsa_text_number(lsa_text *t, double v);

/* "a number in SI units (N)", "true or false", "an integer", ... */
void lsa_text_expected(lsa_text *t, lsa_param_rule rule);

/* The allowed range, e.g. "> 0 N", "in (0, 1)", ">= 2"; nothing if the
 * parameter is unbounded. */
void lsa_text_range(lsa_text *t, const lamsa_param *p);

#endif
