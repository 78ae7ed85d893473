/* ydoc.h — one YAML document read with libyaml, and positions in it.
 *
 * Wraps libyaml's document API: syntax errors become diagnostics at
 * libyaml's mark (1-based line:column), a stream with more than one
 * document is an error, a document over the limits of ylimits.h (size,
 * depth, nodes with aliases expanded) is refused before it is built, and
 * mappings are walked pair by pair with non-scalar and duplicate keys
 * reported. */
#ifndef LSA_MODEL_YDOC_H
#define LSA_MODEL_YDOC_H

#include <stddef.h>
#include <yaml.h>

#include "base/diag.h"
#include "value.h"

typedef struct lsa_ydoc {
    yaml_document_t doc;
    int loaded;       /* doc needs yaml_document_delete */
    const char *file; /* borrowed; names positions */
} lsa_ydoc;

/* Parses `text` (len bytes) as YAML.  Returns 0, or -1 after reporting the
 * syntax error or the limit exceeded (the ydoc is then empty, still safe to free). */
int lsa_ydoc_parse(lsa_ydoc *y, const char *file, const char *text, size_t len, lsa_diag *diag);
void lsa_ydoc_free(lsa_ydoc *y);

yaml_node_t *lsa_ydoc_root(lsa_ydoc *y); /* NULL: empty stream */
lsa_pos lsa_ydoc_pos(const lsa_ydoc *y, const yaml_node_t *node);

/* "a mapping", "a sequence", "a scalar". */
const char *lsa_ydoc_kind(const yaml_node_t *node);

/* A scalar's text, or NULL if the node is not a scalar. */
const char *lsa_ydoc_text(const yaml_node_t *node);
int lsa_ydoc_quoted(const yaml_node_t *node); /* quoted / block scalar */
/* A plain null scalar: empty, ~, null, Null, NULL. */
int lsa_ydoc_is_null(const yaml_node_t *node);

/* A node as the source of a parameter value. */
lsa_value_src lsa_ydoc_value(const lsa_ydoc *y, const yaml_node_t *node);

/* Called for each pair of a mapping whose key is a scalar seen for the
 * first time in it. */
typedef void (*lsa_ydoc_pair_fn)(void *context, const char *key, yaml_node_t *key_node,
                                 yaml_node_t *value);

/* Walks `mapping`; reports (as in "... in <where>") keys that are not
 * scalars and keys given twice, skipping those pairs. */
void lsa_ydoc_each_pair(lsa_ydoc *y, yaml_node_t *mapping, const char *where, lsa_diag *diag,
                        lsa_ydoc_pair_fn fn, void *context);

/* The value of key `name` in `mapping`, or NULL (first occurrence). */
yaml_node_t *lsa_ydoc_lookup(lsa_ydoc *y, yaml_node_t *mapping, const char *name,
                             yaml_node_t **key_node);

#endif
