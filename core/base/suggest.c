/* suggest.c — near-miss suggestions; see suggest.h. */
#include "suggest.h"

#include <ctype.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#define WORD_MAX 64

void lsa_names_init(lsa_names *n) { memset(n, 0, sizeof *n); }

void lsa_names_free(lsa_names *n)
{
    free(n->items);
    memset(n, 0, sizeof *n);
}

void lsa_names_add(lsa_names *n, const char *name)
{
    if (n->count == n->capacity) {
        size_t cap = n->capacity ? 2 * n->capacity : 16;
        const char **grown = realloc(n->items, cap * sizeof *grown);
        if (!grown) return;
        n->items = grown;
        n->capacity = cap;
    }
    n->items[n->count++] = name;
}

static size_t min3(size_t a, size_t b, size_t c)
{
    size_t m = a < b ? a : b;
    return m < c ? m : c;
}

/* Decodes up to WORD_MAX UTF-8 characters of s into code points, folding
 * ASCII case (a stray byte stands for itself); SIZE_MAX if s is longer. */
static size_t decode(const char *s, uint32_t *out)
{
    size_t n = 0;
    const unsigned char *p = (const unsigned char *)s;
    while (*p) {
        if (n == WORD_MAX) return SIZE_MAX;
        uint32_t c = *p++;
        if (c >= 0xC0u)
            while ((*p & 0xC0u) == 0x80u) c = (c << 6) | (*p++ & 0x3Fu);
        out[n++] = c < 0x80u ? (uint32_t)tolower((int)c) : c;
    }
    return n;
}

/* Optimal string alignment distance over a (la+1) x (lb+1) table. */
static size_t osa_distance(const uint32_t *a, size_t la, const uint32_t *b, size_t lb)
{
    size_t d[WORD_MAX + 1][WORD_MAX + 1];
    for (size_t i = 0; i <= la; i++) d[i][0] = i;
    for (size_t j = 0; j <= lb; j++) d[0][j] = j;
    for (size_t i = 1; i <= la; i++) {
        for (size_t j = 1; j <= lb; j++) {
            size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
            d[i][j] = min3(d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost);
            if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1] &&
                d[i - 2][j - 2] + 1 < d[i][j])
                d[i][j] = d[i - 2][j - 2] + 1;
        }
    }
    return d[la][lb];
}

size_t lsa_edit_distance(const char *a, const char *b)
{
    uint32_t ca[WORD_MAX], cb[WORD_MAX];
    size_t la = decode(a, ca), lb = decode(b, cb);
    if (la == SIZE_MAX || lb == SIZE_MAX) return SIZE_MAX;
    return osa_distance(ca, la, cb, lb);
}

const char *lsa_suggest(const char *word, const lsa_names *names)
{
    const char *best = NULL;
    size_t best_distance = SIZE_MAX;
    for (size_t i = 0; i < names->count; i++) {
        const char *candidate = names->items[i];
        size_t distance = lsa_edit_distance(word, candidate);
        if (distance > 2 || (distance > 0 && distance >= strlen(candidate))) continue;
        if (distance < best_distance) {
            best = candidate;
            best_distance = distance;
        }
    }
    return best;
}

void lsa_text_names(lsa_text *t, const lsa_names *names)
{
    if (names->count == 0) {
        lsa_text_addf(t, "none");
        return;
    }
    for (size_t i = 0; i < names->count; i++)
        lsa_text_addf(t, "%s%s", i ? ", " : "", names->items[i]);
}

void lsa_text_suggestion(lsa_text *t, const char *word, const lsa_names *names, const char *what)
{
    const char *near = lsa_suggest(word, names);
    if (near) {
        lsa_text_addf(t, "; did you mean '%s'?", near);
        return;
    }
    if (names->count == 0) {
        lsa_text_addf(t, "; there are no valid %s", what);
        return;
    }
    lsa_text_addf(t, "; valid %s: ", what);
    lsa_text_names(t, names);
}
