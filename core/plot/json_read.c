/* json_read.c — reading a JSON document (RFC 8259) into a tree, for the
 * record beside a sweep result; see plot.h. */
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "plot/plot.h"

#define MAX_DEPTH 64 /* a record is 4 deep; deeper input is refused, not recursed */

typedef struct reader {
    const char *s, *end, *path;
    int line, column;
    lsa_text *err;
} reader;

static int fail(reader *r, const char *what)
{
    lsa_text_addf(r->err, "%s:%d:%d: not valid JSON: %s", r->path, r->line, r->column, what);
    return LSA_PLOT_BAD_INPUT;
}

static void advance(reader *r)
{
    if (*r->s == '\n') {
        r->line++;
        r->column = 1;
    } else if (((unsigned char)*r->s & 0xC0u) != 0x80u)
        r->column++;
    r->s++;
}

static void skip_space(reader *r)
{
    while (r->s < r->end && (*r->s == ' ' || *r->s == '\t' || *r->s == '\n' || *r->s == '\r'))
        advance(r);
}

static int at(const reader *r, char c) { return r->s < r->end && *r->s == c; }

static int hex4(const char *s, unsigned *v)
{
    *v = 0;
    for (int i = 0; i < 4; i++) {
        char c = s[i];
        int d = c >= '0' && c <= '9'   ? c - '0'
                : c >= 'a' && c <= 'f' ? c - 'a' + 10
                : c >= 'A' && c <= 'F' ? c - 'A' + 10
                                       : -1;
        if (d < 0) return -1;
        *v = *v * 16 + (unsigned)d;
    }
    return 0;
}

/* Appends code point u to w as UTF-8 (a lone surrogate as U+FFFD). */
static char *put_utf8(char *w, unsigned u)
{
    if (u >= 0xD800 && u <= 0xDFFF) u = 0xFFFD;
    if (u < 0x80)
        *w++ = (char)u;
    else if (u < 0x800) {
        *w++ = (char)(0xC0 | u >> 6);
        *w++ = (char)(0x80 | (u & 0x3F));
    } else if (u < 0x10000) {
        *w++ = (char)(0xE0 | u >> 12);
        *w++ = (char)(0x80 | (u >> 6 & 0x3F));
        *w++ = (char)(0x80 | (u & 0x3F));
    } else {
        *w++ = (char)(0xF0 | u >> 18);
        *w++ = (char)(0x80 | (u >> 12 & 0x3F));
        *w++ = (char)(0x80 | (u >> 6 & 0x3F));
        *w++ = (char)(0x80 | (u & 0x3F));
    }
    return w;
}

/* An escape after the backslash (r at it); writes it at *w. */
static int escape(reader *r, char **w)
{
    static const char from[] = "\"\\/bfnrt", to[] = "\"\\/\b\f\n\r\t";
    const char *hit = r->s < r->end && *r->s ? strchr(from, *r->s) : NULL;
    if (hit) {
        *(*w)++ = to[hit - from];
        advance(r);
        return LSA_PLOT_OK;
    }
    unsigned u, low;
    if (!at(r, 'u') || r->end - r->s < 5 || hex4(r->s + 1, &u) != 0)
        return fail(r, "a bad escape in a string");
    for (int i = 0; i < 5; i++) advance(r);
    if (u >= 0xD800 && u < 0xDC00 && r->end - r->s >= 6 && r->s[0] == '\\' && r->s[1] == 'u' &&
        hex4(r->s + 2, &low) == 0 && low >= 0xDC00 && low <= 0xDFFF) {
        u = 0x10000 + ((u - 0xD800) << 10) + (low - 0xDC00);
        for (int i = 0; i < 6; i++) advance(r);
    }
    *w = put_utf8(*w, u);
    return LSA_PLOT_OK;
}

static int read_string(reader *r, char **out)
{
    advance(r); /* the opening quote */
    const char *close = r->s;
    while (close < r->end && *close != '"') close += *close == '\\' && close + 1 < r->end ? 2 : 1;
    char *buf = malloc((size_t)(close - r->s) + 1), *w = buf; /* escapes only shrink */
    if (!buf) return LSA_PLOT_INTERNAL;
    while (!at(r, '"')) {
        int rc = LSA_PLOT_OK;
        if (r->s >= r->end || (unsigned char)*r->s < 0x20)
            rc = fail(r, r->s >= r->end ? "an unterminated string"
                                        : "a control character in a string");
        else if (*r->s == '\\') {
            advance(r);
            rc = escape(r, &w);
        } else {
            *w++ = *r->s;
            advance(r);
        }
        if (rc != LSA_PLOT_OK) {
            free(buf);
            return rc;
        }
    }
    advance(r);
    *w = '\0';
    *out = buf;
    return LSA_PLOT_OK;
}

static int read_number(reader *r, lsa_json *v)
{
    const char *p = r->s;
    if (*p == '-') p++;
    if (p >= r->end || *p < '0' || *p > '9') return fail(r, "expected a value");
    char *stop;
    errno = 0;
    v->number = strtod(r->s, &stop);
    if (stop > r->end || !isfinite(v->number)) return fail(r, "a number out of range");
    v->kind = LSA_JSON_NUMBER;
    while (r->s < stop) advance(r);
    return LSA_PLOT_OK;
}

static int read_word(reader *r, lsa_json *v)
{
    static const char *const words[] = {"null", "false", "true"};
    for (int i = 0; i < 3; i++) {
        size_t n = strlen(words[i]);
        if ((size_t)(r->end - r->s) >= n && strncmp(r->s, words[i], n) == 0) {
            v->kind = i == 0 ? LSA_JSON_NULL : LSA_JSON_BOOL;
            v->number = i == 2;
            for (size_t k = 0; k < n; k++) advance(r);
            return LSA_PLOT_OK;
        }
    }
    return read_number(r, v);
}

static int read_value(reader *r, lsa_json *v, int depth);

/* The items of an array or members of an object, after the bracket. */
static int read_items(reader *r, lsa_json *v, int object, int depth)
{
    char close = object ? '}' : ']';
    size_t cap = 0;
    skip_space(r);
    if (at(r, close)) {
        advance(r);
        return LSA_PLOT_OK;
    }
    for (;;) {
        if (v->count == cap) {
            cap = cap ? 2 * cap : 8;
            lsa_json *items = realloc(v->items, cap * sizeof *items);
            char **keys = object ? realloc(v->keys, cap * sizeof *keys) : NULL;
            if (items) v->items = items;
            if (keys) v->keys = keys;
            if (!items || (object && !keys)) return LSA_PLOT_INTERNAL;
        }
        skip_space(r);
        lsa_json *item = &v->items[v->count];
        memset(item, 0, sizeof *item);
        if (object) {
            if (!at(r, '"')) return fail(r, "expected a member name in quotes");
            int rc = read_string(r, &v->keys[v->count]);
            if (rc != LSA_PLOT_OK) return rc;
            v->count++;
            skip_space(r);
            if (!at(r, ':')) return fail(r, "expected ':' after a member name");
            advance(r);
        } else
            v->count++;
        int rc = read_value(r, item, depth + 1);
        if (rc != LSA_PLOT_OK) return rc;
        skip_space(r);
        if (at(r, close)) {
            advance(r);
            return LSA_PLOT_OK;
        }
        if (!at(r, ',')) return fail(r, object ? "expected ',' or '}'" : "expected ',' or ']'");
        advance(r);
    }
}

static int read_value(reader *r, lsa_json *v, int depth)
{
    skip_space(r);
    v->line = r->line;
    v->column = r->column;
    if (depth > MAX_DEPTH) return fail(r, "nested too deeply");
    if (r->s >= r->end) return fail(r, "expected a value");
    if (*r->s == '"') {
        v->kind = LSA_JSON_STRING;
        return read_string(r, &v->string);
    }
    if (*r->s == '[' || *r->s == '{') {
        v->kind = *r->s == '[' ? LSA_JSON_ARRAY : LSA_JSON_OBJECT;
        advance(r);
        return read_items(r, v, v->kind == LSA_JSON_OBJECT, depth);
    }
    return read_word(r, v);
}

int lsa_json_parse(lsa_json *v, const char *text, size_t len, const char *path, lsa_text *err)
{
    reader r = {text, text + len, path, 1, 1, err};
    memset(v, 0, sizeof *v);
    int rc = memchr(text, '\0', len) ? fail(&r, "a NUL byte") : read_value(&r, v, 0);
    if (rc == LSA_PLOT_OK) {
        skip_space(&r);
        if (r.s < r.end) rc = fail(&r, "text after the value");
    }
    if (rc == LSA_PLOT_INTERNAL) lsa_text_addf(err, "out of memory reading '%s'", path);
    if (rc != LSA_PLOT_OK) lsa_json_free(v);
    return rc;
}

void lsa_json_free(lsa_json *v)
{
    for (size_t i = 0; i < v->count; i++) {
        lsa_json_free(&v->items[i]);
        if (v->keys) free(v->keys[i]);
    }
    free(v->items);
    free(v->keys);
    free(v->string);
    memset(v, 0, sizeof *v);
}

const lsa_json *lsa_json_member(const lsa_json *v, const char *key)
{
    if (v->kind != LSA_JSON_OBJECT) return NULL;
    for (size_t i = 0; i < v->count; i++)
        if (strcmp(v->keys[i], key) == 0) return &v->items[i];
    return NULL;
}
