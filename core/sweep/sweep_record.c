/* sweep_record.c — the "sweep" member of a sweep's record
 * FILE.provenance.json (docs/sweeps.md, "The record"): what `lamsa plot`
 * takes the grid from, and part of the fingerprint `--resume` checks. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "output/output.h"
#include "sweep/sweep_run.h"

const char *lsa_sweep_axis_kind(lsa_axis_spacing s)
{
    return s == LSA_AXIS_LINSPACE ? "linspace" : s == LSA_AXIS_LOGSPACE ? "logspace" : "list";
}

/* {"name", "column", "unit"}'s members, without the closing brace. */
static void json_column(FILE *f, const char *name, const char *unit)
{
    fputs("{\"name\": ", f);
    lsa_json_string(f, name);
    fprintf(f, ", \"column\": ");
    size_t n = strlen(name) + strlen(unit) + 4;
    char *column = malloc(n);
    if (column) snprintf(column, n, "%s [%s]", name, unit);
    lsa_json_string(f, column ? column : name); /* out of memory: a partial record */
    free(column);
    fputs(", \"unit\": ", f);
    lsa_json_string(f, unit);
}

static void json_axis(FILE *f, const lsa_model *m, const lsa_sweep_axis *a)
{
    json_column(f, a->name, lsa_sweep_unit(m, a->role, a->param));
    fprintf(f, ", \"kind\": \"%s\", \"count\": %zu, \"values\": [", lsa_sweep_axis_kind(a->spacing),
            a->count);
    for (size_t i = 0; i < a->count; i++) {
        fputs(i ? ", " : "", f);
        lsa_json_value(f, a->values[i]);
    }
    fputs("]}", f);
}

static void json_coupled(FILE *f, const lsa_model *m, const lsa_expression *e)
{
    char name[128];
    lsa_sweep_coupled_name(m, e, name, sizeof name);
    json_column(f, name, lsa_sweep_unit(m, e->role, e->param));
    fputs(", \"expression\": ", f);
    lsa_json_string(f, e->text);
    fputc('}', f);
}

void lsa_json_sweep(FILE *f, const lsa_model *m)
{
    const lsa_sweep *s = &m->sweep;
    fprintf(f,
            ", \"sweep\": {\"grid\": \"product\", \"order\": \"row-major\", \"points\": %zu, "
            "\"axes\": [",
            s->points);
    for (size_t k = 0; k < s->naxes; k++) {
        fputs(k ? ", " : "", f);
        json_axis(f, m, &s->axes[k]);
    }
    fputs("], \"coupled\": [", f);
    for (size_t k = 0; k < s->nexpressions; k++) {
        fputs(k ? ", " : "", f);
        json_coupled(f, m, &s->expressions[k]);
    }
    fputs("]}", f);
}
