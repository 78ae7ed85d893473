/* ylimits.c — size, depth and alias-expansion limits; see ylimits.h. */
#include "ylimits.h"

#include <stdlib.h>
#include <string.h>
#include <yaml.h>

typedef struct anchor {
    char *name;
    size_t nodes; /* expanded size of its node; 0 while the node is open */
} anchor;

typedef struct frame {
    size_t total_at_start; /* walk.total before the collection */
    int anchor;            /* index into walk.anchors, or -1 */
} frame;

typedef struct walk {
    const char *file;
    lsa_diag *diag;
    size_t total; /* nodes of the document so far, aliases expanded */
    int depth;
    frame stack[LSA_MODEL_MAX_DEPTH];
    anchor anchors[LSA_MODEL_MAX_ANCHORS];
    int nanchors;
} walk;

/* What the walk does after an event. */
enum { GO_ON = 0, STOP = 1, REFUSED = -1 };

static lsa_pos event_pos(const walk *w, const yaml_event_t *e)
{
    return (lsa_pos){w->file, (int)e->start_mark.line + 1, (int)e->start_mark.column + 1};
}

static void free_anchors(walk *w)
{
    for (int i = 0; i < w->nanchors; i++) free(w->anchors[i].name);
    w->nanchors = 0;
}

static int find_anchor(const walk *w, const char *name)
{
    for (int i = w->nanchors - 1; i >= 0; i--)
        if (strcmp(w->anchors[i].name, name) == 0) return i;
    return -1;
}

/* Registers `name` (NULL: no anchor), the anchor of the node starting at
 * event e; *index is its slot, or -1. */
static int add_anchor(walk *w, const yaml_event_t *e, const char *name, int *index)
{
    *index = -1;
    if (!name) return GO_ON;
    if (find_anchor(w, name) >= 0) return STOP; /* the loader reports the duplicate anchor */
    if (w->nanchors == LSA_MODEL_MAX_ANCHORS) {
        lsa_diag_error(w->diag, event_pos(w, e),
                       "too many YAML anchors (more than %d in one model "
                       "file)",
                       LSA_MODEL_MAX_ANCHORS);
        return REFUSED;
    }
    size_t n = strlen(name);
    char *copy = malloc(n + 1);
    if (!copy) return STOP; /* the loader runs out of memory too, and says so */
    memcpy(copy, name, n + 1);
    w->anchors[w->nanchors] = (anchor){copy, 0};
    *index = w->nanchors++;
    return GO_ON;
}

/* Adds n nodes (one node, or an alias's expansion) at event e. */
static int add_nodes(walk *w, const yaml_event_t *e, size_t n, const char *alias)
{
    w->total += n;
    if (w->total <= LSA_MODEL_MAX_NODES) return GO_ON;
    if (alias)
        lsa_diag_error(w->diag, event_pos(w, e),
                       "model file too large: alias '*%s' repeats %zu YAML "
                       "nodes, making more than %d (each alias counts every "
                       "node it repeats)",
                       alias, n, LSA_MODEL_MAX_NODES);
    else
        lsa_diag_error(w->diag, event_pos(w, e), "model file too large: more than %d YAML nodes",
                       LSA_MODEL_MAX_NODES);
    return REFUSED;
}

static int on_alias(walk *w, const yaml_event_t *e)
{
    const char *name = (const char *)e->data.alias.anchor;
    int i = find_anchor(w, name);
    if (i < 0) return STOP; /* the loader reports the undefined alias */
    if (w->anchors[i].nodes == 0) {
        lsa_diag_error(w->diag, event_pos(w, e),
                       "recursive alias '*%s' (inside the node anchored "
                       "'&%s'); a model file cannot contain itself",
                       name, name);
        return REFUSED;
    }
    return add_nodes(w, e, w->anchors[i].nodes, name);
}

static int on_scalar(walk *w, const yaml_event_t *e)
{
    int index;
    int status = add_anchor(w, e, (const char *)e->data.scalar.anchor, &index);
    if (status == GO_ON) status = add_nodes(w, e, 1, NULL);
    if (status == GO_ON && index >= 0) w->anchors[index].nodes = 1;
    return status;
}

static int on_start(walk *w, const yaml_event_t *e, const yaml_char_t *name)
{
    if (w->depth == LSA_MODEL_MAX_DEPTH) {
        lsa_diag_error(w->diag, event_pos(w, e),
                       "YAML nested too deep (more than %d levels of "
                       "mappings and sequences)",
                       LSA_MODEL_MAX_DEPTH);
        return REFUSED;
    }
    frame *f = &w->stack[w->depth];
    f->total_at_start = w->total;
    int status = add_anchor(w, e, (const char *)name, &f->anchor);
    if (status == GO_ON) status = add_nodes(w, e, 1, NULL);
    if (status == GO_ON) w->depth++;
    return status;
}

static int on_end(walk *w)
{
    if (w->depth == 0) return STOP; /* cannot happen: libyaml pairs them */
    frame *f = &w->stack[--w->depth];
    if (f->anchor >= 0) w->anchors[f->anchor].nodes = w->total - f->total_at_start;
    return GO_ON;
}

static int on_event(walk *w, const yaml_event_t *e)
{
    switch (e->type) {
    case YAML_STREAM_END_EVENT: return STOP;
    case YAML_DOCUMENT_START_EVENT:
        free_anchors(w); /* anchors and counts are per document */
        w->total = 0;
        w->depth = 0;
        return GO_ON;
    case YAML_ALIAS_EVENT: return on_alias(w, e);
    case YAML_SCALAR_EVENT: return on_scalar(w, e);
    case YAML_SEQUENCE_START_EVENT: return on_start(w, e, e->data.sequence_start.anchor);
    case YAML_MAPPING_START_EVENT: return on_start(w, e, e->data.mapping_start.anchor);
    case YAML_SEQUENCE_END_EVENT:
    case YAML_MAPPING_END_EVENT: return on_end(w);
    default: return GO_ON;
    }
}

int lsa_ylimits_check(const char *file, const char *text, size_t len, lsa_diag *diag)
{
    if (len > LSA_MODEL_MAX_BYTES) {
        lsa_diag_error(diag, (lsa_pos){file, 0, 0},
                       "model file too large (%zu bytes; the limit is %zu "
                       "bytes, 4 MiB)",
                       len, LSA_MODEL_MAX_BYTES);
        return -1;
    }
    walk *w = calloc(1, sizeof *w);
    yaml_parser_t parser;
    if (!w || !yaml_parser_initialize(&parser)) {
        free(w);
        return 0; /* the loader reports running out of memory */
    }
    w->file = file;
    w->diag = diag;
    yaml_parser_set_input_string(&parser, (const unsigned char *)text, len);
    int status = GO_ON;
    while (status == GO_ON) {
        yaml_event_t event;
        if (!yaml_parser_parse(&parser, &event)) break; /* the loader reports the syntax error */
        status = on_event(w, &event);
        yaml_event_delete(&event);
    }
    yaml_parser_delete(&parser);
    free_anchors(w);
    free(w);
    return status == REFUSED ? -1 : 0;
}
