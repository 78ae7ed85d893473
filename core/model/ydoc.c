/* ydoc.c — libyaml document wrapper; see ydoc.h. */
#include "ydoc.h"

#include <stdlib.h>
#include <string.h>

#include "number.h"
#include "base/text.h"
#include "ylimits.h"

/* libyaml marks are 0-based. */
static lsa_pos mark_pos(const char *file, yaml_mark_t mark)
{
    return (lsa_pos){file, (int)mark.line + 1, (int)mark.column + 1};
}

/* Reader errors carry a byte offset instead of a mark. */
static lsa_pos offset_pos(const char *file, const char *text, size_t len, size_t offset)
{
    lsa_pos pos = {file, 1, 1};
    for (size_t i = 0; i < offset && i < len; i++) {
        if (text[i] == '\n') {
            pos.line++;
            pos.column = 1;
        } else if (((unsigned char)text[i] & 0xC0u) != 0x80u) {
            pos.column++;
        }
    }
    return pos;
}

static void report_reader_error(const yaml_parser_t *p, const char *file, const char *text,
                                size_t len, lsa_diag *diag)
{
    lsa_pos pos = offset_pos(file, text, len, p->problem_offset);
    if (p->problem_value >= 0)
        lsa_diag_error(diag, pos, "invalid YAML: %s (byte 0x%02x); expected UTF-8 text", p->problem,
                       (unsigned)p->problem_value);
    else
        lsa_diag_error(diag, pos, "invalid YAML: %s; expected UTF-8 text", p->problem);
}

static void report_syntax_error(const yaml_parser_t *p, const char *file, const char *text,
                                size_t len, lsa_diag *diag)
{
    if (p->error == YAML_MEMORY_ERROR) {
        lsa_diag_error(diag, (lsa_pos){file, 0, 0}, "out of memory");
        return;
    }
    if (p->error == YAML_READER_ERROR) {
        report_reader_error(p, file, text, len, diag);
        return;
    }
    lsa_text t;
    lsa_text_init(&t);
    lsa_text_addf(&t, "invalid YAML: %s", p->problem ? p->problem : "error");
    if (p->context)
        lsa_text_addf(&t, " (%s at line %d, column %d)", p->context, (int)p->context_mark.line + 1,
                      (int)p->context_mark.column + 1);
    lsa_diag_error(diag, mark_pos(file, p->problem_mark), "%s", lsa_text_str(&t));
}

/* A second document in the stream is an error (at its start). */
static int check_single_document(yaml_parser_t *parser, const char *file, const char *text,
                                 size_t len, lsa_diag *diag)
{
    yaml_document_t next;
    if (!yaml_parser_load(parser, &next)) {
        report_syntax_error(parser, file, text, len, diag);
        return -1;
    }
    yaml_node_t *root = yaml_document_get_root_node(&next);
    int status = 0;
    if (root) {
        lsa_diag_error(diag, mark_pos(file, next.start_mark),
                       "a second YAML document; expected one model per file");
        status = -1;
    }
    yaml_document_delete(&next);
    return status;
}

int lsa_ydoc_parse(lsa_ydoc *y, const char *file, const char *text, size_t len, lsa_diag *diag)
{
    memset(y, 0, sizeof *y);
    y->file = file;
    if (lsa_ylimits_check(file, text, len, diag) != 0) return -1;
    yaml_parser_t parser;
    if (!yaml_parser_initialize(&parser)) {
        lsa_diag_error(diag, (lsa_pos){file, 0, 0}, "out of memory");
        return -1;
    }
    yaml_parser_set_input_string(&parser, (const unsigned char *)text, len);
    int status = -1;
    if (!yaml_parser_load(&parser, &y->doc)) {
        report_syntax_error(&parser, file, text, len, diag);
    } else {
        y->loaded = 1;
        status = lsa_ydoc_root(y) ? check_single_document(&parser, file, text, len, diag) : 0;
    }
    yaml_parser_delete(&parser);
    if (status != 0) lsa_ydoc_free(y);
    return status;
}

void lsa_ydoc_free(lsa_ydoc *y)
{
    if (y->loaded) yaml_document_delete(&y->doc);
    y->loaded = 0;
}

yaml_node_t *lsa_ydoc_root(lsa_ydoc *y)
{
    return y->loaded ? yaml_document_get_root_node(&y->doc) : NULL;
}

lsa_pos lsa_ydoc_pos(const lsa_ydoc *y, const yaml_node_t *node)
{
    return mark_pos(y->file, node->start_mark);
}

const char *lsa_ydoc_kind(const yaml_node_t *node)
{
    switch (node->type) {
    case YAML_MAPPING_NODE: return "a mapping";
    case YAML_SEQUENCE_NODE: return "a sequence";
    case YAML_SCALAR_NODE: return "a scalar";
    default: return "nothing";
    }
}

const char *lsa_ydoc_text(const yaml_node_t *node)
{
    if (node->type != YAML_SCALAR_NODE) return NULL;
    return (const char *)node->data.scalar.value;
}

int lsa_ydoc_quoted(const yaml_node_t *node)
{
    return node->type == YAML_SCALAR_NODE && node->data.scalar.style != YAML_PLAIN_SCALAR_STYLE;
}

/* A one-line scalar is its text as written, between quotes if it is
 * quoted (a flow scalar), when its length in the file says so. */
static int text_column(const yaml_node_t *node)
{
    if (node->type != YAML_SCALAR_NODE || node->start_mark.line != node->end_mark.line) return 0;
    size_t written = node->end_mark.index - node->start_mark.index;
    size_t n = node->data.scalar.length;
    switch (node->data.scalar.style) {
    case YAML_PLAIN_SCALAR_STYLE: return written == n ? (int)node->start_mark.column + 1 : 0;
    case YAML_SINGLE_QUOTED_SCALAR_STYLE:
    case YAML_DOUBLE_QUOTED_SCALAR_STYLE:
        return written == n + 2 ? (int)node->start_mark.column + 2 : 0;
    default: return 0;
    }
}

lsa_value_src lsa_ydoc_value(const lsa_ydoc *y, const yaml_node_t *node)
{
    return (lsa_value_src){lsa_ydoc_pos(y, node), lsa_ydoc_text(node), lsa_ydoc_kind(node),
                           lsa_ydoc_quoted(node), text_column(node)};
}

int lsa_ydoc_is_null(const yaml_node_t *node)
{
    double ignored;
    return node->type == YAML_SCALAR_NODE && !lsa_ydoc_quoted(node) &&
           lsa_scalar_classify(lsa_ydoc_text(node), &ignored) == LSA_SCALAR_NULL;
}

/* A scalar key of a mapping, for finding repeated keys by sorting. */
typedef struct key_ref {
    const char *name;
    size_t index; /* of its pair */
} key_ref;

static int key_ref_compare(const void *a, const void *b)
{
    const key_ref *x = a, *y = b;
    int c = strcmp(x->name, y->name);
    if (c != 0) return c;
    return (x->index > y->index) - (x->index < y->index);
}

/* The scalar keys of `mapping`'s n pairs, sorted by name, then position
 * (*count of them); NULL only if out of memory. */
static key_ref *sorted_keys(lsa_ydoc *y, yaml_node_pair_t *pairs, size_t n, size_t *count)
{
    key_ref *keys = malloc((n ? n : 1) * sizeof *keys);
    if (!keys) return NULL;
    *count = 0;
    for (size_t i = 0; i < n; i++) {
        yaml_node_t *key = yaml_document_get_node(&y->doc, pairs[i].key);
        const char *text = key ? lsa_ydoc_text(key) : NULL;
        if (text) keys[(*count)++] = (key_ref){text, i};
    }
    qsort(keys, *count, sizeof *keys, key_ref_compare);
    return keys;
}

/* first[i]: the pair where the key of pair i is first given (i itself
 * unless it repeats an earlier key).  Sorting keeps a mapping of many
 * keys fast (comparing each key with every earlier one would take
 * seconds for a hostile file of 50000 keys).  NULL if out of memory. */
static size_t *first_keys(lsa_ydoc *y, yaml_node_pair_t *pairs, size_t n)
{
    size_t count;
    key_ref *keys = sorted_keys(y, pairs, n, &count);
    size_t *first = keys ? malloc((n ? n : 1) * sizeof *first) : NULL;
    for (size_t i = 0; first && i < n; i++) first[i] = i;
    for (size_t k = 1; first && k < count; k++)
        if (strcmp(keys[k].name, keys[k - 1].name) == 0)
            first[keys[k].index] = first[keys[k - 1].index];
    free(keys);
    return first;
}

static void report_duplicate(lsa_ydoc *y, yaml_node_t *key, yaml_node_t *first, const char *where,
                             lsa_diag *diag)
{
    lsa_text t;
    lsa_text_init(&t);
    lsa_text_addf(&t, "duplicate key ");
    lsa_text_quote(&t, lsa_ydoc_text(key), key->data.scalar.length);
    lsa_text_addf(&t, " in %s; first given at line %d, column %d", where,
                  (int)first->start_mark.line + 1, (int)first->start_mark.column + 1);
    lsa_diag_error(diag, lsa_ydoc_pos(y, key), "%s", lsa_text_str(&t));
}

void lsa_ydoc_each_pair(lsa_ydoc *y, yaml_node_t *mapping, const char *where, lsa_diag *diag,
                        lsa_ydoc_pair_fn fn, void *context)
{
    yaml_node_pair_t *pairs = mapping->data.mapping.pairs.start;
    size_t n = (size_t)(mapping->data.mapping.pairs.top - pairs);
    size_t *first = first_keys(y, pairs, n);
    if (!first) {
        lsa_diag_error(diag, lsa_ydoc_pos(y, mapping), "out of memory");
        return;
    }
    for (size_t i = 0; i < n; i++) {
        yaml_node_t *key = yaml_document_get_node(&y->doc, pairs[i].key);
        yaml_node_t *value = yaml_document_get_node(&y->doc, pairs[i].value);
        if (!key || !value) continue;
        const char *name = lsa_ydoc_text(key);
        if (!name)
            lsa_diag_error(diag, lsa_ydoc_pos(y, key), "expected a key name in %s, got %s", where,
                           lsa_ydoc_kind(key));
        else if (first[i] != i)
            report_duplicate(y, key, yaml_document_get_node(&y->doc, pairs[first[i]].key), where,
                             diag);
        else
            fn(context, name, key, value);
    }
    free(first);
}

yaml_node_t *lsa_ydoc_lookup(lsa_ydoc *y, yaml_node_t *mapping, const char *name,
                             yaml_node_t **key_node)
{
    yaml_node_pair_t *end = mapping->data.mapping.pairs.top;
    for (yaml_node_pair_t *p = mapping->data.mapping.pairs.start; p < end; p++) {
        yaml_node_t *key = yaml_document_get_node(&y->doc, p->key);
        const char *text = key ? lsa_ydoc_text(key) : NULL;
        if (text && strcmp(text, name) == 0) {
            if (key_node) *key_node = key;
            return yaml_document_get_node(&y->doc, p->value);
        }
    }
    return NULL;
}
