/* sweep_grid.c — a sweep's grid from its record SWEEP.csv.provenance.json
 * (its "sweep" member, docs/sweeps.md): the axes in order with their CSV
 * columns and values, and the coupled columns; see plot.h. */
#define _DEFAULT_SOURCE
#include <errno.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "plot/plot.h"

typedef struct record {
    const char *path;
    lsa_text *err;
} record;

static int bad(const record *r, const lsa_json *at, const char *what)
{
    lsa_text_addf(r->err, "%s:%d:%d: not a sweep record: %s", r->path, at->line, at->column, what);
    return LSA_PLOT_BAD_INPUT;
}

/* Member `key` of object v as a string copy. */
static int string_member(const record *r, const lsa_json *v, const char *key, char **out)
{
    const lsa_json *m = lsa_json_member(v, key);
    if (!m || m->kind != LSA_JSON_STRING) {
        lsa_text_addf(r->err, "%s:%d:%d: not a sweep record: no string \"%s\"", r->path, v->line,
                      v->column, key);
        return LSA_PLOT_BAD_INPUT;
    }
    *out = lsa_copy_string(m->string);
    return *out ? LSA_PLOT_OK : LSA_PLOT_INTERNAL;
}

/* A value as the record writes it: a number, or "inf" / "-inf". */
static int axis_value(const record *r, const lsa_json *v, double *out)
{
    if (v->kind == LSA_JSON_NUMBER)
        *out = v->number;
    else if (v->kind == LSA_JSON_STRING && strcmp(v->string, "inf") == 0)
        *out = INFINITY;
    else if (v->kind == LSA_JSON_STRING && strcmp(v->string, "-inf") == 0)
        *out = -INFINITY;
    else
        return bad(r, v, "an axis value must be a number, \"inf\" or \"-inf\"");
    return LSA_PLOT_OK;
}

static int read_axis(const record *r, const lsa_json *v, lsa_grid_axis *a)
{
    if (v->kind != LSA_JSON_OBJECT) return bad(r, v, "an axis must be an object");
    int rc = string_member(r, v, "name", &a->name);
    if (rc == LSA_PLOT_OK) rc = string_member(r, v, "column", &a->column);
    if (rc != LSA_PLOT_OK) return rc;
    const lsa_json *kind = lsa_json_member(v, "kind"), *values = lsa_json_member(v, "values");
    a->logspace = kind && kind->kind == LSA_JSON_STRING && strcmp(kind->string, "logspace") == 0;
    if (!values || values->kind != LSA_JSON_ARRAY || values->count == 0)
        return bad(r, v, "an axis needs a non-empty array \"values\"");
    a->values = malloc(values->count * sizeof *a->values);
    if (!a->values) return LSA_PLOT_INTERNAL;
    for (size_t i = 0; i < values->count && rc == LSA_PLOT_OK; i++)
        rc = axis_value(r, &values->items[i], &a->values[a->count++]);
    return rc;
}

static int read_coupled(const record *r, const lsa_json *v, lsa_grid_coupled *c)
{
    if (v->kind != LSA_JSON_OBJECT) return bad(r, v, "a coupled column must be an object");
    int rc = string_member(r, v, "name", &c->name);
    if (rc == LSA_PLOT_OK) rc = string_member(r, v, "column", &c->column);
    return rc == LSA_PLOT_OK ? string_member(r, v, "expression", &c->expression) : rc;
}

/* An array member of the sweep object: its items, or NULL after a message. */
static const lsa_json *array_member(const record *r, const lsa_json *sweep, const char *key)
{
    const lsa_json *m = lsa_json_member(sweep, key);
    if (!m || m->kind != LSA_JSON_ARRAY) {
        lsa_text_addf(r->err, "%s:%d:%d: not a sweep record: no array \"%s\"", r->path, sweep->line,
                      sweep->column, key);
        return NULL;
    }
    return m;
}

static int read_sweep(const record *r, const lsa_json *sweep, lsa_sweep_grid *g)
{
    const lsa_json *kind = lsa_json_member(sweep, "grid");
    if (!kind || kind->kind != LSA_JSON_STRING || strcmp(kind->string, "product") != 0)
        return bad(r, kind ? kind : sweep,
                   "lamsa plot draws a product grid (\"grid\": \"product\")");
    const lsa_json *axes = array_member(r, sweep, "axes"),
                   *coupled = array_member(r, sweep, "coupled");
    if (!axes || !coupled) return LSA_PLOT_BAD_INPUT;
    if (axes->count == 0) return bad(r, axes, "no axes");
    g->axes = calloc(axes->count, sizeof *g->axes);
    g->coupled = calloc(coupled->count + 1, sizeof *g->coupled);
    if (!g->axes || !g->coupled) return LSA_PLOT_INTERNAL;
    int rc = LSA_PLOT_OK;
    double points = 1;
    for (size_t k = 0; k < axes->count && rc == LSA_PLOT_OK; k++) {
        rc = read_axis(r, &axes->items[k], &g->axes[g->naxes++]);
        points *= (double)g->axes[k].count;
    }
    for (size_t k = 0; k < coupled->count && rc == LSA_PLOT_OK; k++)
        rc = read_coupled(r, &coupled->items[k], &g->coupled[g->ncoupled++]);
    if (rc == LSA_PLOT_OK && points > (double)SIZE_MAX) rc = bad(r, axes, "too many points");
    g->points = rc == LSA_PLOT_OK ? (size_t)points : 0;
    return rc;
}

static char *read_file(const char *path, size_t *len, int *error)
{
    FILE *f = fopen(path, "r");
    char *buf = NULL;
    size_t cap = 0;
    ssize_t n = f ? getdelim(&buf, &cap, '\0', f) : -1;
    *error = f ? (ferror(f) ? errno : 0) : errno;
    if (f) fclose(f);
    if (n < 0) {
        free(buf);
        return *error == 0 && f ? lsa_copy_string("") : NULL;
    }
    *len = (size_t)n;
    return buf;
}

static int parse_record(const record *r, const char *text, size_t len, lsa_sweep_grid *g)
{
    lsa_json doc;
    int rc = lsa_json_parse(&doc, text, len, r->path, r->err);
    if (rc != LSA_PLOT_OK) return rc;
    const lsa_json *sweep = lsa_json_member(&doc, "sweep");
    if (!sweep || sweep->kind != LSA_JSON_OBJECT) {
        lsa_text_addf(r->err,
                      "%s: no \"sweep\" member naming the axes (a record of an older "
                      "lamsa?): run the sweep again with this lamsa",
                      r->path);
        rc = LSA_PLOT_BAD_INPUT;
    } else
        rc = read_sweep(r, sweep, g);
    lsa_json_free(&doc);
    return rc;
}

int lsa_sweep_grid_read(lsa_sweep_grid *g, const char *csv, lsa_text *err)
{
    memset(g, 0, sizeof *g);
    size_t n = strlen(csv) + sizeof ".provenance.json", len = 0;
    char *path = malloc(n);
    if (!path) return LSA_PLOT_INTERNAL;
    snprintf(path, n, "%s.provenance.json", csv);
    record r = {path, err};
    int error, rc;
    char *text = read_file(path, &len, &error);
    if (!text && error == ENOENT) {
        lsa_text_addf(err,
                      "%s: no record %s beside it: lamsa plot takes the sweep's axes from "
                      "the record `lamsa sweep -o FILE` writes (a sweep written to standard "
                      "output has none); run the sweep with -o",
                      csv, path);
        rc = LSA_PLOT_BAD_INPUT;
    } else if (!text) {
        lsa_text_addf(err, "cannot read '%s': %s", path, strerror(error));
        rc = error == ENOMEM ? LSA_PLOT_INTERNAL : LSA_PLOT_BAD_INPUT;
    } else
        rc = parse_record(&r, text, len, g);
    if (rc == LSA_PLOT_INTERNAL && err->len == 0)
        lsa_text_addf(err, "out of memory reading '%s'", path);
    free(text);
    free(path);
    if (rc != LSA_PLOT_OK) lsa_sweep_grid_free(g);
    return rc;
}

void lsa_sweep_grid_free(lsa_sweep_grid *g)
{
    for (size_t k = 0; k < g->naxes; k++) {
        free(g->axes[k].name);
        free(g->axes[k].column);
        free(g->axes[k].values);
    }
    for (size_t k = 0; k < g->ncoupled; k++) {
        free(g->coupled[k].name);
        free(g->coupled[k].column);
        free(g->coupled[k].expression);
    }
    free(g->axes);
    free(g->coupled);
    memset(g, 0, sizeof *g);
}
