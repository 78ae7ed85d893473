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
    for (size_t i = 0; i < d->count; i++)
        free(d->messages[i]);
    free(d->messages);
    free(d->severity);
    free(d->text);
    memset(d, 0, sizeof *d);
}

static int format_position(char *buf, size_t size, lsa_pos pos)
{
    if (pos.file && pos.line > 0 && pos.column > 0)
        return snprintf(buf, size, "%s:%d:%d: ", pos.file, pos.line, pos.column);
    if (pos.file && pos.line > 0)
        return snprintf(buf, size, "%s:%d: ", pos.file, pos.line);
    if (pos.file)
        return snprintf(buf, size, "%s: ", pos.file);
    return snprintf(buf, size, "%s", "");
}

/* Room for one more message; 0, or -1 (out of memory). */
static int reserve(lsa_diag *d)
{
    if (d->count < d->capacity)
        return 0;
    size_t cap = d->capacity ? 2 * d->capacity : 8;
    char **messages = realloc(d->messages, cap * sizeof *messages);
    if (messages)
        d->messages = messages;
    lsa_severity *severity = realloc(d->severity, cap * sizeof *severity);
    if (severity)
        d->severity = severity;
    size_t *text = realloc(d->text, cap * sizeof *text);
    if (text)
        d->text = text;
    if (!messages || !severity || !text)
        return -1;
    d->capacity = cap;
    return 0;
}

/* Appends msg (malloc'd; freed if it cannot be kept), TEXT at msg + text. */
static void store(lsa_diag *d, char *msg, lsa_severity severity, size_t text)
{
    if (!msg || reserve(d) != 0) {
        free(msg);
        return;
    }
    d->messages[d->count] = msg;
    d->severity[d->count] = severity;
    d->text[d->count++] = text;
    if (severity == LSA_SEVERITY_ERROR)
        d->errors++;
}

/* A message of `severity` made of its position part `head` ("" when none)
 * and its `text`: "HEAD" "SEVERITY: " "TEXT". */
static void add(lsa_diag *d, lsa_severity severity, const char *head, const char *text)
{
    const char *name = severity_name[severity];
    size_t prefix = strlen(head) + strlen(name) + 2;
    size_t n = prefix + strlen(text) + 1;
    char *msg = malloc(n);
    if (msg)
        snprintf(msg, n, "%s%s: %s", head, name, text);
    store(d, msg, severity, prefix);
}

static void push(lsa_diag *d, lsa_pos pos, lsa_severity severity,
                 const char *format, va_list ap)
{
    char head[1024], body[2048];
    format_position(head, sizeof head, pos);
    vsnprintf(body, sizeof body, format, ap);
    add(d, severity, head, body);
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
    if (msg)
        memcpy(msg, src->messages[i], n);
    store(dst, msg, src->severity[i], src->text[i]);
}

void lsa_diag_append(lsa_diag *dst, const lsa_diag *src)
{
    size_t count = src->count; /* dst may be src */
    for (size_t i = 0; i < count; i++)
        copy_message(dst, src, i);
}

static int holds(const lsa_diag *d, const char *message, lsa_severity severity)
{
    for (size_t i = 0; i < d->count; i++)
        if (d->severity[i] == severity && strcmp(d->messages[i], message) == 0)
            return 1;
    return 0;
}

void lsa_diag_append_new(lsa_diag *dst, const lsa_diag *src)
{
    for (size_t i = 0; i < src->count; i++)
        if (!holds(dst, src->messages[i], src->severity[i]))
            copy_message(dst, src, i);
}

const char *lsa_diag_text(const lsa_diag *d, size_t i)
{
    return d->messages[i] + d->text[i];
}

const char *lsa_diag_last_error(const lsa_diag *d)
{
    for (size_t i = d->count; i-- > 0;)
        if (d->severity[i] == LSA_SEVERITY_ERROR)
            return lsa_diag_text(d, i);
    return NULL;
}

int lsa_diag_contains(const lsa_diag *d, const char *needle)
{
    for (size_t i = 0; i < d->count; i++)
        if (strstr(d->messages[i], needle))
            return 1;
    return 0;
}

/* A packed message: its severity's code, then its position part and its
 * TEXT, each ended by '\0'; the messages end with a '\0' code. */
static const char severity_code[] = {'e', 'w'};

static size_t pack_one(const lsa_diag *d, size_t i, char *out, size_t size)
{
    size_t head = d->text[i] - strlen(severity_name[d->severity[i]]) - 2;
    size_t text = strlen(lsa_diag_text(d, i));
    size_t n = 1 + head + 1 + text + 1;
    if (n >= size) /* keeps a byte for the end */
        return 0;
    out[0] = severity_code[d->severity[i]];
    memcpy(out + 1, d->messages[i], head);
    out[1 + head] = '\0';
    memcpy(out + 2 + head, lsa_diag_text(d, i), text + 1);
    return n;
}

void lsa_diag_pack(const lsa_diag *d, char *out, size_t size)
{
    size_t used = 0;
    for (size_t i = 0, n = 1; i < d->count && n; i++) {
        n = pack_one(d, i, out + used, size - used);
        used += n;
    }
    if (used < size)
        out[used] = '\0';
}

void lsa_diag_unpack(lsa_diag *d, const char *in, size_t size)
{
    const char *end = in + size;
    while (in < end && (*in == severity_code[0] || *in == severity_code[1])) {
        lsa_severity severity = *in == severity_code[0] ? LSA_SEVERITY_ERROR
                                                        : LSA_SEVERITY_WARNING;
        const char *head = in + 1;
        const char *head_end = memchr(head, '\0', (size_t)(end - head));
        const char *text = head_end ? head_end + 1 : end;
        const char *text_end = text < end ? memchr(text, '\0', (size_t)(end - text)) : NULL;
        if (!text_end)
            return;
        add(d, severity, head, text);
        in = text_end + 1;
    }
}
