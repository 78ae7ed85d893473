/* text.c — bounded string builder; see text.h. */
#include "text.h"

#include <ctype.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Longest user text echoed in a message, in bytes. */
#define QUOTE_MAX 48

void lsa_text_init(lsa_text *t)
{
    t->buf[0] = '\0';
    t->len = 0;
}

static void mark_truncated(lsa_text *t)
{
    t->len = LSA_TEXT_CAPACITY - 1;
    memcpy(t->buf + t->len - 3, "...", 4);
}

void lsa_text_addf(lsa_text *t, const char *format, ...)
{
    size_t room = LSA_TEXT_CAPACITY - t->len;
    va_list ap;
    va_start(ap, format);
    int n = vsnprintf(t->buf + t->len, room, format, ap);
    va_end(ap);
    if (n < 0) return;
    if ((size_t)n >= room)
        mark_truncated(t);
    else
        t->len += (size_t)n;
}

/* Length of a prefix of s of at most `max` bytes ending on a UTF-8
 * character boundary. */
static size_t utf8_prefix(const char *s, size_t len, size_t max)
{
    if (len <= max) return len;
    size_t n = max;
    while (n > 0 && ((unsigned char)s[n] & 0xC0u) == 0x80u) n--;
    return n;
}

static void add_char(lsa_text *t, unsigned char c)
{
    if (c == '\n')
        lsa_text_addf(t, "\\n");
    else if (c == '\t')
        lsa_text_addf(t, "\\t");
    else if (c < 0x20 || c == 0x7F)
        lsa_text_addf(t, "\\x%02x", c);
    else
        lsa_text_addf(t, "%c", c);
}

void lsa_text_quote(lsa_text *t, const char *s, size_t len)
{
    size_t n = utf8_prefix(s, len, QUOTE_MAX);
    lsa_text_addf(t, "'");
    for (size_t i = 0; i < n; i++) add_char(t, (unsigned char)s[i]);
    lsa_text_addf(t, n < len ? "...'" : "'");
}

const char *lsa_text_str(const lsa_text *t) { return t->buf; }

char *lsa_copy_string(const char *s)
{
    size_t n = strlen(s) + 1;
    char *copy = malloc(n);
    if (copy) memcpy(copy, s, n);
    return copy;
}

int lsa_equal_nocase(const char *a, const char *b)
{
    for (; *a && *b; a++, b++)
        if (tolower((unsigned char)*a) != tolower((unsigned char)*b)) return 0;
    return *a == *b;
}
