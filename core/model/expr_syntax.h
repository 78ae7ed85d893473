/* expr_syntax.h — the text of an expression parameter ("= 2e-4 * s"):
 * checked against libmatheval's grammar, its names found, and rewritten
 * for libmatheval ("load.mass" -> "load__mass").
 *
 * The check is lamsa's own, so that libmatheval only ever sees text it
 * accepts: its scanner echoes characters it does not know to stdout, and
 * its parser leaks memory on a syntax error.  The grammar (libmatheval
 * 1.1, its scanner.l and parser.y):
 *   expression := {"-"} operand {("+" | "-" | "*" | "/" | "^") {"-"} operand}
 *   operand    := NUMBER | CONSTANT | NAME | FUNCTION "(" expression ")"
 *               | "(" expression ")"
 * NUMBER: (digits | digits "." digits* | digits* "." digits) ([eE] [+-]?
 * digits)?; CONSTANT and FUNCTION: the words of lsa_expr_is_keyword; NAME:
 * [_A-Za-z][_A-Za-z0-9]*, or two of those joined by "." (a component
 * parameter, "role.param"); spaces and tabs separate tokens (other white
 * space counts as a space).  Tokens are matched longest first, as flex
 * does ("sqrt2" is a constant, "sinx" a name). */
#ifndef LSA_MODEL_EXPR_SYNTAX_H
#define LSA_MODEL_EXPR_SYNTAX_H

#include <stddef.h>

#include "text.h"

/* Longest expression text, in bytes: it bounds the depth of libmatheval's
 * (recursive) parse tree. */
#define LSA_EXPR_MAX_LEN 2000

typedef struct lsa_expr_parse {
    char *rewritten; /* malloc'd: the text for libmatheval                 */
    char **names;    /* malloc'd: each distinct name, as written, in order  */
    char **symbols;  /* malloc'd: the same names as libmatheval sees them   */
    size_t nnames;
} lsa_expr_parse;

/* Parses `text`.  Returns 0, or -1 with `why` telling what is wrong (e.g.
 * "missing ')' at the end", "unexpected character '$'", "out of memory");
 * `out` is then empty. */
int lsa_expr_parse_text(const char *text, lsa_expr_parse *out, lsa_text *why);
void lsa_expr_parse_free(lsa_expr_parse *p);

/* Is `word` one of libmatheval's functions (sin, exp, ...) or constants
 * (e, pi, ...)? */
int lsa_expr_is_keyword(const char *word);

/* Is `word` a NAME without a dot ([_A-Za-z][_A-Za-z0-9]*)? */
int lsa_expr_is_identifier(const char *word);

#endif
