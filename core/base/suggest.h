/* suggest.h — "did you mean 'X'?" for misspelt names.
 *
 * A candidate is a near miss of a word if they are equal ignoring case, or
 * if their case-insensitive edit distance (Levenshtein plus adjacent
 * transpositions) is at most 2 and smaller than the candidate's length (so
 * that "x" does not suggest "mu"). */
#ifndef LSA_BASE_SUGGEST_H
#define LSA_BASE_SUGGEST_H

#include <stddef.h>

#include "text.h"

/* A growable list of borrowed names (the candidates of one lookup). */
typedef struct lsa_names {
    const char **items;
    size_t count;
    size_t capacity;
} lsa_names;

void lsa_names_init(lsa_names *n);
void lsa_names_free(lsa_names *n);
void lsa_names_add(lsa_names *n, const char *name); /* drops it on ENOMEM */

/* Edit distance between UTF-8 words, ignoring ASCII case; words longer
 * than 64 characters are "far" (SIZE_MAX) from everything. */
size_t lsa_edit_distance(const char *a, const char *b);

/* The nearest near miss of `word` among `names`, or NULL. */
const char *lsa_suggest(const char *word, const lsa_names *names);

/* Appends "; did you mean 'X'?" when there is a near miss, else
 * "; valid <what>: a, b, c" (or "; there are no valid <what>"). */
void lsa_text_suggestion(lsa_text *t, const char *word, const lsa_names *names, const char *what);

/* Appends "a, b, c" (or "none"). */
void lsa_text_names(lsa_text *t, const lsa_names *names);

#endif
