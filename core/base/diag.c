/* diag.c — collected diagnostics; see diag.h. */
#include "diag.h"

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char *const severity_name[] = {"error", "warning"};

void lsa_diag_init(lsa_diag *d) { memset(d, 0, sizeof *d); }

void lsa_diag_free(lsa_diag *d)
{
    for (size_t i = 0; i < d->count; i++) {
        free(d->messages[i]);
        free((char *)d->pos[i].file);
    }
    free(d->messages);
    free(d->severity);
    free(d->text);
    free(d->pos);
    memset(d, 0, sizeof *d);
}

static int format_position(char *buf, size_t size, lsa_pos pos)
{
    if (pos.file && pos.line > 0 && pos.column > 0)
        return snprintf(buf, size, "%s:%d:%d: ", pos.file, pos.line, pos.column);
    if (pos.file && pos.line > 0) return snprintf(buf, size, "%s:%d: ", pos.file, pos.line);
    if (pos.file) return snprintf(buf, size, "%s: ", pos.file);
    return snprintf(buf, size, "%s", "");
}

/* Room for one more message; 0, or -1 (out of memory). */
static int reserve(lsa_diag *d)
{
    if (d->count < d->capacity) return 0;
    size_t cap = d->capacity ? 2 * d->capacity : 8;
    char **messages = realloc(d->messages, cap * sizeof *messages);
    if (messages) d->messages = messages;
    lsa_severity *severity = realloc(d->severity, cap * sizeof *severity);
    if (severity) d->severity = severity;
    size_t *text = realloc(d->text, cap * sizeof *text);
    if (text) d->text = text;
    lsa_pos *pos = realloc(d->pos, cap * sizeof *pos);
    if (pos) d->pos = pos;
    if (!messages || !severity || !text || !pos) return -1;
    d->capacity = cap;
    return 0;
}

/* A malloc'd copy of s, or NULL (for NULL too). */
static char *copy(const char *s)
{
    size_t n = s ? strlen(s) + 1 : 0;
    char *c = n ? malloc(n) : NULL;
    if (c) memcpy(c, s, n);
    return c;
}

/* Appends msg (malloc'd; freed if it cannot be kept), TEXT at msg + text,
 * made at pos. */
static void store(lsa_diag *d, char *msg, lsa_severity severity, size_t text, lsa_pos pos)
{
    char *file = copy(pos.file);
    if (!msg || (pos.file && !file) || reserve(d) != 0) {
        free(msg);
        free(file);
        return;
    }
    d->messages[d->count] = msg;
    d->severity[d->count] = severity;
    d->pos[d->count] = (lsa_pos){file, pos.line, pos.column};
    d->text[d->count++] = text;
    if (severity == LSA_SEVERITY_ERROR) d->errors++;
}

/* A message of `severity` made at `pos` of its `text`: "POSITION: "
 * "SEVERITY: " "TEXT". */
static void add(lsa_diag *d, lsa_severity severity, lsa_pos pos, const char *text)
{
    char head[1024];
    format_position(head, sizeof head, pos);
    const char *name = severity_name[severity];
    size_t prefix = strlen(head) + strlen(name) + 2;
    size_t n = prefix + strlen(text) + 1;
    char *msg = malloc(n);
    if (msg) snprintf(msg, n, "%s%s: %s", head, name, text);
    store(d, msg, severity, prefix, pos);
}

static void push(lsa_diag *d, lsa_pos pos, lsa_severity severity, const char *format, va_list ap)
{
    char body[2048];
    vsnprintf(body, sizeof body, format, ap);
    add(d, severity, pos, body);
}

void lsa_diag_error(lsa_diag *d, lsa_pos pos, const char *format, ...)
{
    va_list ap;
    va_start(ap, format);
    push(d, pos, LSA_SEVERITY_ERROR, format, ap);
    va_end(ap);
}

void lsa_diag_warning(lsa_diag *d, lsa_pos pos, const char *format, ...)
{
    va_list ap;
    va_start(ap, format);
    push(d, pos, LSA_SEVERITY_WARNING, format, ap);
    va_end(ap);
}

static void copy_message(lsa_diag *dst, const lsa_diag *src, size_t i)
{
    size_t n = strlen(src->messages[i]) + 1;
    char *msg = malloc(n);
    if (msg) memcpy(msg, src->messages[i], n);
    store(dst, msg, src->severity[i], src->text[i], src->pos[i]);
}

void lsa_diag_append(lsa_diag *dst, const lsa_diag *src)
{
    size_t count = src->count; /* dst may be src */
    for (size_t i = 0; i < count; i++) copy_message(dst, src, i);
}

static int holds(const lsa_diag *d, const char *message, lsa_severity severity)
{
    for (size_t i = 0; i < d->count; i++)
        if (d->severity[i] == severity && strcmp(d->messages[i], message) == 0) return 1;
    return 0;
}

void lsa_diag_append_new(lsa_diag *dst, const lsa_diag *src)
{
    for (size_t i = 0; i < src->count; i++)
        if (!holds(dst, src->messages[i], src->severity[i])) copy_message(dst, src, i);
}

const char *lsa_diag_text(const lsa_diag *d, size_t i) { return d->messages[i] + d->text[i]; }

const char *lsa_diag_last_error(const lsa_diag *d)
{
    for (size_t i = d->count; i-- > 0;)
        if (d->severity[i] == LSA_SEVERITY_ERROR) return lsa_diag_text(d, i);
    return NULL;
}

int lsa_diag_contains(const lsa_diag *d, const char *needle)
{
    for (size_t i = 0; i < d->count; i++)
        if (strstr(d->messages[i], needle)) return 1;
    return 0;
}

/* A packed message: its severity's code, then its file ("" for none),
 * line, column and TEXT, each ended by '\0'; the messages end with a '\0'
 * code. */
static const char severity_code[] = {'e', 'w'};

static size_t pack_one(const lsa_diag *d, size_t i, char *out, size_t size)
{
    const lsa_pos *pos = &d->pos[i];
    int n = snprintf(out, size, "%c%s%c%d%c%d%c%s%c", severity_code[d->severity[i]],
                     pos->file ? pos->file : "", '\0', pos->line, '\0', pos->column, '\0',
                     lsa_diag_text(d, i), '\0');
    return n > 0 && (size_t)n < size ? (size_t)n : 0; /* keeps a byte for the end */
}

void lsa_diag_pack(const lsa_diag *d, char *out, size_t size)
{
    size_t used = 0;
    for (size_t i = 0, n = 1; i < d->count && n; i++) {
        n = pack_one(d, i, out + used, size - used);
        used += n;
    }
    if (used < size) out[used] = '\0';
}

/* The '\0'-ended field at *in (before end), moving *in past it; NULL if
 * it is not ended. */
static const char *field(const char **in, const char *end)
{
    const char *start = *in;
    const char *stop = start < end ? memchr(start, '\0', (size_t)(end - start)) : NULL;
    if (stop) *in = stop + 1;
    return stop ? start : NULL;
}

void lsa_diag_unpack(lsa_diag *d, const char *in, size_t size)
{
    const char *end = in + size;
    while (in < end && (*in == severity_code[0] || *in == severity_code[1])) {
        lsa_severity severity = *in == severity_code[0] ? LSA_SEVERITY_ERROR : LSA_SEVERITY_WARNING;
        in++;
        const char *file = field(&in, end), *line = field(&in, end);
        const char *column = field(&in, end), *text = field(&in, end);
        if (!text) return;
        lsa_pos pos = {*file ? file : NULL, atoi(line), atoi(column)};
        add(d, severity, pos, text);
    }
}
