/* sweep_section.c — the optional "sweep:" section: a mapping of axes, each
 * a component parameter ("load.mass") or a free variable ("s") with its
 * values, an explicit list or {linspace: [a, b, n]} / {logspace: [a, b,
 * n]}.  Here the section's shape is checked; names and values are checked
 * against the parameters, and linspace / logspace values generated from
 * their ends (converted if written with a unit), in sweep_resolve.c, once
 * every section is read. */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "expr_syntax.h"
#include "loader.h"
#include "number.h"
#include "base/suggest.h"

#define POINTS_MAX 9007199254740992.0 /* 2^53 */
#define STRINGIFY_(x) #x
#define STRINGIFY(x) STRINGIFY_(x)

typedef struct axis_read {
    lsa_loader *ld;
    const char *name;
    lsa_pos pos;
    lsa_sweep_axis axis;
    yaml_node_t *list; /* the list of values, or linspace's [a, b, n] */
    int named;         /* the name is fine: the axis will be kept        */
} axis_read;

/* "sweep axis 'NAME': " */
static void begin(lsa_text *t, const axis_read *a)
{
    lsa_text_init(t);
    lsa_text_addf(t, "sweep axis ");
    lsa_text_quote(t, a->name, strlen(a->name));
    lsa_text_addf(t, ": ");
}

static int axis_error(const axis_read *a, lsa_pos pos, const lsa_text *t)
{
    lsa_diag_error(a->ld->diag, pos, "%s", lsa_text_str(t));
    return -1;
}

/* ---- the axis's name ---- */

static int is_section_name(const char *name)
{
    static const char *const others[] = {"solver", "sweep", "name"};
    for (int r = 0; r < LSA_ROLE_COUNT; r++)
        if (strcmp(lsa_role_name((lsa_role)r), name) == 0) return 1;
    for (size_t i = 0; i < sizeof others / sizeof others[0]; i++)
        if (strcmp(others[i], name) == 0) return 1;
    return 0;
}

static int bad_name(const axis_read *a, const char *why)
{
    lsa_text t;
    begin(&t, a);
    lsa_text_addf(&t, "%s", why);
    return axis_error(a, a->pos, &t);
}

#define NAME_FORMS                                                                                 \
    "expected SECTION.PARAMETER (e.g. load.mass) or the name "                                     \
    "of a free variable (e.g. s)"

static int check_name(const axis_read *a)
{
    const char *dot = strchr(a->name, '.');
    if (dot) return dot > a->name && dot[1] ? 0 : bad_name(a, NAME_FORMS);
    if (!lsa_expr_is_identifier(a->name))
        return bad_name(a, NAME_FORMS "; a free variable's name is letters, "
                                      "digits and '_', not starting with a digit");
    if (lsa_expr_is_keyword(a->name))
        return bad_name(a, "this is a function or constant of the "
                           "expression syntax; choose another name");
    if (is_section_name(a->name)) return bad_name(a, NAME_FORMS "; this is the name of a section");
    return 0;
}

/* ---- the number of points ---- */

/* The product of the axes' counts stays within 2^53 (reported once). */
static int check_points(axis_read *a, size_t count)
{
    lsa_loader *ld = a->ld;
    lsa_sweep *s = &ld->model->sweep;
    double limit = (double)SIZE_MAX < POINTS_MAX ? (double)SIZE_MAX : POINTS_MAX;
    double points = (double)(s->points ? s->points : 1) * (double)count;
    if (points <= limit) return 0;
    if (!ld->too_many_points) {
        lsa_text t;
        lsa_text_init(&t);
        lsa_text_addf(&t, "the sweep has too many points: ");
        for (size_t k = 0; k < s->naxes; k++) lsa_text_addf(&t, "%zu x ", s->axes[k].count);
        lsa_text_addf(&t, "%zu is more than %.0f%s", count, limit,
                      limit == POINTS_MAX ? " (2^53)" : "");
        lsa_diag_error(ld->diag, a->pos, "%s", lsa_text_str(&t));
    }
    ld->too_many_points = 1;
    return -1;
}

/* ---- an explicit list ---- */

static int read_list(axis_read *a, yaml_node_t *list)
{
    size_t n = (size_t)(list->data.sequence.items.top - list->data.sequence.items.start);
    lsa_text t;
    begin(&t, a);
    if (n == 0) {
        lsa_text_addf(&t, "an empty list; expected at least one value");
        return axis_error(a, lsa_ydoc_pos(a->ld->ydoc, list), &t);
    }
    if (n > LSA_SWEEP_AXIS_MAX) {
        lsa_text_addf(&t, "%zu values; an axis has at most %d", n, LSA_SWEEP_AXIS_MAX);
        return axis_error(a, lsa_ydoc_pos(a->ld->ydoc, list), &t);
    }
    if (check_points(a, n) != 0) return -1;
    a->axis.values = calloc(n, sizeof *a->axis.values); /* read later */
    if (!a->axis.values) {
        lsa_text_addf(&t, "out of memory");
        return axis_error(a, a->pos, &t);
    }
    a->axis.count = n;
    a->axis.spacing = LSA_AXIS_LIST;
    a->list = list;
    return 0;
}

/* ---- linspace / logspace ---- */

typedef struct spaced {
    const char *kind; /* "linspace" or "logspace" */
    yaml_node_t *item[3];
    double first, last, count;
} spaced;

static const char *const spacings[] = {"linspace", "logspace"};

static yaml_node_t *item(lsa_ydoc *y, yaml_node_t *list, size_t i)
{
    return yaml_document_get_node(&y->doc, list->data.sequence.items.start[i]);
}

int lsa_sweep_spaced_error(lsa_loader *ld, const char *axis, int logarithmic, yaml_node_t *item,
                           int i, const char *expected)
{
    static const char *const part[] = {"first", "last", "count"};
    const char *text = lsa_ydoc_text(item);
    lsa_text t;
    lsa_text_init(&t);
    lsa_text_addf(&t, "sweep axis ");
    lsa_text_quote(&t, axis, strlen(axis));
    lsa_text_addf(&t, ": %s [first, last, count]: %s must be %s, got ", spacings[logarithmic],
                  part[i], expected);
    if (text)
        lsa_text_quote(&t, text, strlen(text));
    else
        lsa_text_addf(&t, "%s", lsa_ydoc_kind(item));
    lsa_diag_error(ld->diag, lsa_ydoc_pos(ld->ydoc, item), "%s", lsa_text_str(&t));
    return -1;
}

/* Reports that item i of [first, last, count] must be `expected`. */
static int spaced_error(const axis_read *a, const spaced *s, int i, const char *expected)
{
    return lsa_sweep_spaced_error(a->ld, a->name, s->kind == spacings[1], s->item[i], i, expected);
}

/* Item i as a number: 0, or -1 after reporting that it must be
 * `expected`.  An end with a unit ("0.01 g") is NaN here: the parameter's
 * unit is not known yet (lsa_sweep_values_read converts it). */
static int spaced_number(const axis_read *a, const spaced *s, int i, const char *expected,
                         double *out)
{
    const char *text = lsa_ydoc_text(s->item[i]);
    int quoted = lsa_ydoc_quoted(s->item[i]);
    if (text && !quoted && i < 2 && lsa_value_unit_form(text) > 0) {
        *out = NAN;
        return 0;
    }
    if (!text || quoted || lsa_scalar_classify(text, out) != LSA_SCALAR_NUMBER)
        return spaced_error(a, s, i, expected);
    return 0;
}

static int check_count(const axis_read *a, spaced *s)
{
    static const char expected[] = "an integer from 1 to " STRINGIFY(LSA_SWEEP_AXIS_MAX);
    if (spaced_number(a, s, 2, expected, &s->count) != 0) return -1;
    if (s->count < 1 || s->count > LSA_SWEEP_AXIS_MAX || floor(s->count) != s->count)
        return spaced_error(a, s, 2, expected);
    return 0;
}

static int check_ends(const axis_read *a, spaced *s, int logarithmic)
{
    const char *expected = logarithmic ? "a number > 0" : "a finite number";
    int status = spaced_number(a, s, 0, expected, &s->first);
    if (spaced_number(a, s, 1, expected, &s->last) != 0) status = -1;
    if (status != 0 || !logarithmic) return status;
    if (!(s->first > 0) && !isnan(s->first)) status = spaced_error(a, s, 0, expected);
    if (!(s->last > 0) && !isnan(s->last)) status = spaced_error(a, s, 1, expected);
    return status;
}

/* Value k of n from first to last (both included): evenly spaced, or
 * evenly spaced in log (first * (last / first)^(k / (n - 1))). */
static double spaced_value(double first, double last, size_t n, int logarithmic, size_t k)
{
    if (k == 0 || n == 1) return first;
    if (k == n - 1) return last;
    double t = (double)k / (double)(n - 1);
    if (!logarithmic) return (1 - t) * first + t * last;
    double ratio = last / first;
    if (isfinite(ratio) && ratio > 0) return first * pow(ratio, t);
    return exp((1 - t) * log(first) + t * log(last)); /* ratio beyond a
                                                        double */
}

void lsa_sweep_spaced_fill(lsa_sweep_axis *axis, double first, double last)
{
    int logarithmic = axis->spacing == LSA_AXIS_LOGSPACE;
    for (size_t k = 0; k < axis->count; k++)
        axis->values[k] = spaced_value(first, last, axis->count, logarithmic, k);
}

/* Room for the values, generated once the ends are read as the
 * parameter's values (lsa_sweep_values_read). */
static int allocate(axis_read *a, const spaced *s, int logarithmic)
{
    size_t n = (size_t)s->count;
    a->axis.values = calloc(n, sizeof *a->axis.values); /* 0 until filled */
    if (!a->axis.values) {
        lsa_text t;
        begin(&t, a);
        lsa_text_addf(&t, "out of memory");
        return axis_error(a, a->pos, &t);
    }
    a->axis.count = n;
    a->axis.spacing = logarithmic ? LSA_AXIS_LOGSPACE : LSA_AXIS_LINSPACE;
    return 0;
}

static int read_spaced_list(axis_read *a, spaced *s, yaml_node_t *list, int logarithmic)
{
    lsa_text t;
    begin(&t, a);
    lsa_text_addf(&t, "%s takes [first, last, count], got ", s->kind);
    if (list->type != YAML_SEQUENCE_NODE) {
        lsa_text_addf(&t, "%s", lsa_ydoc_is_null(list) ? "no value" : lsa_ydoc_kind(list));
        return axis_error(a, lsa_ydoc_pos(a->ld->ydoc, list), &t);
    }
    size_t n = (size_t)(list->data.sequence.items.top - list->data.sequence.items.start);
    if (n != 3) {
        lsa_text_addf(&t, "%zu value%s", n, n == 1 ? "" : "s");
        return axis_error(a, lsa_ydoc_pos(a->ld->ydoc, list), &t);
    }
    for (size_t i = 0; i < 3; i++) s->item[i] = item(a->ld->ydoc, list, i);
    int ends = check_ends(a, s, logarithmic);
    if (check_count(a, s) != 0 || ends != 0) return -1;
    a->list = list;
    if (check_points(a, (size_t)s->count) != 0) return -1;
    /* A misnamed axis is checked but not allocated: its values would only
     * be freed, and a hostile file could repeat (alias) a million-value
     * axis under thousands of bad names. */
    return a->named ? allocate(a, s, logarithmic) : 0;
}

static int unknown_spacing(const axis_read *a, const char *kind, yaml_node_t *key)
{
    lsa_names names;
    lsa_names_init(&names);
    for (size_t i = 0; i < 2; i++) lsa_names_add(&names, spacings[i]);
    lsa_text t;
    begin(&t, a);
    lsa_text_addf(&t, "unknown spacing ");
    lsa_text_quote(&t, kind, strlen(kind));
    lsa_text_suggestion(&t, kind, &names, "spacings");
    lsa_names_free(&names);
    return axis_error(a, lsa_ydoc_pos(a->ld->ydoc, key), &t);
}

static int read_spaced(axis_read *a, yaml_node_t *mapping)
{
    yaml_node_pair_t *p = mapping->data.mapping.pairs.start;
    size_t n = (size_t)(mapping->data.mapping.pairs.top - p);
    if (n != 1) {
        lsa_text t;
        begin(&t, a);
        lsa_text_addf(&t,
                      "expected one of {linspace: [first, last, count]} "
                      "or {logspace: [first, last, count]}, got %zu keys",
                      n);
        return axis_error(a, lsa_ydoc_pos(a->ld->ydoc, mapping), &t);
    }
    yaml_node_t *key = yaml_document_get_node(&a->ld->ydoc->doc, p->key);
    yaml_node_t *value = yaml_document_get_node(&a->ld->ydoc->doc, p->value);
    const char *kind = key ? lsa_ydoc_text(key) : NULL;
    if (!kind || !value) return unknown_spacing(a, key ? lsa_ydoc_kind(key) : "?", mapping);
    for (int i = 0; i < 2; i++) {
        if (strcmp(kind, spacings[i]) == 0) {
            spaced s = {spacings[i], {NULL, NULL, NULL}, 0, 0, 0};
            return read_spaced_list(a, &s, value, i == 1);
        }
    }
    return unknown_spacing(a, kind, key);
}

/* ---- the axis ---- */

static int read_values(axis_read *a, yaml_node_t *value)
{
    if (value->type == YAML_SEQUENCE_NODE) return read_list(a, value);
    if (value->type == YAML_MAPPING_NODE) return read_spaced(a, value);
    lsa_text t;
    begin(&t, a);
    lsa_text_addf(&t,
                  "expected a list of values [v1, v2, ...], {linspace: "
                  "[first, last, count]} or {logspace: [first, last, "
                  "count]}, got %s",
                  lsa_ydoc_is_null(value) ? "no value" : lsa_ydoc_kind(value));
    return axis_error(a, lsa_ydoc_pos(a->ld->ydoc, value), &t);
}

static int append(axis_read *a)
{
    lsa_loader *ld = a->ld;
    lsa_sweep *s = &ld->model->sweep;
    if (s->naxes == ld->axis_capacity) {
        size_t cap = ld->axis_capacity ? 2 * ld->axis_capacity : 4;
        lsa_sweep_axis *axes = realloc(s->axes, cap * sizeof *axes);
        if (axes) s->axes = axes;
        yaml_node_t **lists = axes ? realloc(ld->axis_lists, cap * sizeof *lists) : NULL;
        if (lists) ld->axis_lists = lists;
        if (!axes || !lists) return -1;
        ld->axis_capacity = cap;
    }
    a->axis.name = lsa_copy_string(a->name);
    if (!a->axis.name) return -1;
    s->points = (s->points ? s->points : 1) * a->axis.count;
    ld->axis_lists[s->naxes] = a->list;
    s->axes[s->naxes++] = a->axis;
    return 0;
}

static void read_axis(void *context, const char *name, yaml_node_t *key, yaml_node_t *value)
{
    lsa_loader *ld = context;
    axis_read a = {ld,
                   name,
                   lsa_ydoc_pos(ld->ydoc, key),
                   {NULL, -1, -1, NULL, 0, {NULL, 0, 0}, LSA_AXIS_LIST},
                   NULL,
                   0};
    a.axis.pos = a.pos;
    a.named = check_name(&a) == 0;
    if (read_values(&a, value) == 0 && a.named) {
        if (append(&a) == 0) return;
        lsa_diag_error(ld->diag, a.pos, "out of memory");
    }
    free(a.axis.values);
}

void lsa_sweep_section_read(lsa_loader *ld, int unused, yaml_node_t *key, yaml_node_t *value)
{
    (void)unused;
    (void)key;
    if (value->type == YAML_MAPPING_NODE) {
        lsa_ydoc_each_pair(ld->ydoc, value, "sweep", ld->diag, read_axis, ld);
        return;
    }
    if (lsa_ydoc_is_null(value)) return; /* "sweep:" with nothing in it: no axes */
    lsa_diag_error(ld->diag, lsa_ydoc_pos(ld->ydoc, value),
                   "section 'sweep' must be a mapping ({PARAMETER: VALUES, "
                   "...}, e.g. {load.mass: [0.01, 0.02]}), got %s",
                   lsa_ydoc_kind(value));
}
