/* expr_syntax.h — the syntax of an expression parameter ("= 2e-4 * s"),
 * parsed by muParser (its C API, muParserDLL.h) set up as lamsa's
 * expression language, and the names it uses.
 *
 * muParser does the tokens, the grammar and the positions of errors; it is
 * configured here with lamsa's functions and constants (those of
 * docs/model-format.md 9.3, no others), its numbers, and names that may
 * contain a dot ("load.mass").  lamsa adds what muParser does not check:
 * only the characters of the syntax (muParser also knows comparisons,
 * "?:", "=", ","), no unparenthesised chain a^b^c (muParser reads it as
 * a^(b^c); the syntax has always been (a^b)^c, so it is refused rather
 * than changing meaning), and names that are IDENT or IDENT.IDENT. */
#ifndef LSA_MODEL_EXPR_SYNTAX_H
#define LSA_MODEL_EXPR_SYNTAX_H

#include <stddef.h>

#include "base/diag.h"
#include "base/suggest.h"

/* Longest expression text, in bytes (muParser's error messages and names
 * pass through its 1024- and 2048-byte buffers). */
#define LSA_EXPR_MAX_LEN 1000

typedef struct lsa_expr_parse {
    char **names; /* malloc'd: each distinct name, in order of appearance */
    size_t nnames;
} lsa_expr_parse;

/* Parses `text`.  Returns 0, or -1 with an error in `diag` telling what
 * is wrong (e.g. "expected ')' at the end", "unexpected character '$'",
 * "out of memory"; no position: the caller's message places it) and
 * *where the byte offset in `text` of the problem (strlen(text): at the
 * end); `out` is then empty. */
int lsa_expr_parse_text(const char *text, lsa_expr_parse *out, lsa_diag *diag, size_t *where);
void lsa_expr_parse_free(lsa_expr_parse *p);

/* The byte offset in `text` of the first occurrence of the name `name`
 * (as a whole name), 0 if none. */
size_t lsa_expr_name_offset(const char *text, const char *name);

/* A muParser handle set up with lamsa's syntax and no variables, or NULL
 * (out of memory).  Release it with mupRelease. */
void *lsa_expr_parser_new(void);

/* Is `word` one of the syntax's functions (sin, exp, ...) or constants
 * (e, pi, ...)?  A function? */
int lsa_expr_is_keyword(const char *word);
int lsa_expr_is_function(const char *word);
void lsa_expr_function_names(lsa_names *out); /* appended to out */

/* Is `word` a NAME without a dot ([_A-Za-z][_A-Za-z0-9]*)? */
int lsa_expr_is_identifier(const char *word);

#endif
