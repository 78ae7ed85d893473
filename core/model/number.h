/* number.h — what a plain YAML scalar spells: a number, ±.inf, .nan, a
 * boolean, null, or something else.
 *
 * Numbers are decimal, YAML 1.2 core schema style: [-+]? (digits [. digits*]
 * | . digits) ([eE] [-+]? digits)?, converted with strtod, which must
 * consume the whole scalar.  Infinity and NaN are spelt as in YAML 1.1/1.2:
 * [-+]?.inf|.Inf|.INF and .nan|.NaN|.NAN.  Booleans: true|True|TRUE,
 * false|False|FALSE.  Null: empty, ~, null|Null|NULL. */
#ifndef LSA_MODEL_NUMBER_H
#define LSA_MODEL_NUMBER_H

#include <stddef.h>

typedef enum lsa_scalar_kind {
    LSA_SCALAR_NUMBER,  /* a finite number                            */
    LSA_SCALAR_INF,     /* .inf, +.inf                                */
    LSA_SCALAR_NEG_INF, /* -.inf                                      */
    LSA_SCALAR_NAN,     /* .nan                                       */
    LSA_SCALAR_TRUE,
    LSA_SCALAR_FALSE,
    LSA_SCALAR_NULL,
    LSA_SCALAR_OVERFLOW, /* a decimal number beyond the double range   */
    LSA_SCALAR_OTHER     /* anything else: a string                    */
} lsa_scalar_kind;

/* Classifies `text`; *value receives the number (±INFINITY, NAN, 1, 0
 * where that makes sense). */
lsa_scalar_kind lsa_scalar_classify(const char *text, double *value);

/* Length of the longest prefix of `text` that is a decimal number (0 if
 * none), e.g. 2 for "20 N". */
size_t lsa_number_prefix(const char *text);

/* True if the decimal number `text` spells zero (no digit 1-9 before its
 * exponent): a number that is not, yet converts to 0, underflowed. */
int lsa_number_spells_zero(const char *text);

#endif
