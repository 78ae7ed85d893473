/* mat_result.c — the content of .mat results (docs/cli.md, "run";
 * docs/octave-matlab.md, "Loading results"): a system's status, reason,
 * loading limit, metrics and time series as `lamsa run -o` writes them,
 * the provenance of `lamsa run --json` as structs, and the units of it
 * all (output is SI). */
#include <math.h>
#include <stdlib.h>

#include "lamsa_config.h"
#include "output/mat_file.h"
#include "output/output.h"

/* {NAME: value} of every metric the status has (model.md §7); ±∞ as Inf. */
static lsa_mat *metrics(const lsa_result *r)
{
    lsa_mat *s = lsa_mat_struct();
    for (int m = 0; s && m < LSA_METRIC_COUNT; m++)
        if (lsa_result_has(r, (lsa_metric)m) &&
            lsa_mat_put(s, lsa_metric_table[m].name, lsa_mat_number(r->value[m])) != 0) {
            lsa_mat_free(s);
            return NULL;
        }
    return s;
}

/* The time-series file's columns (model.md §7), each a column vector
 * named as the CSV's header without its unit, and phase as a cellstr. */
static lsa_mat *series(const lsa_sample *rows, size_t n)
{
    lsa_mat *s = lsa_mat_struct();
    double *column = malloc((n ? n : 1) * sizeof *column);
    const char **phases = malloc((n ? n : 1) * sizeof *phases);
    int bad = !s || !column || !phases;
    for (int j = 0; !bad && j < LSA_SAMPLE_COLUMNS; j++) {
        for (size_t i = 0; i < n; i++) column[i] = lsa_sample_value(&rows[i], j);
        bad = lsa_mat_put(s, lsa_sample_columns[j].name, lsa_mat_column(column, n)) != 0;
    }
    for (size_t i = 0; !bad && i < n; i++) phases[i] = lsa_phase_name(rows[i].phase);
    if (!bad) bad = lsa_mat_put(s, LSA_PHASE_COLUMN, lsa_mat_strings(phases, n)) != 0;
    free(column);
    free(phases);
    if (bad) lsa_mat_free(s);
    return bad ? NULL : s;
}

static lsa_mat *system_result(const lsa_result *r, const lsa_sample *rows, size_t n)
{
    const char *limit = lsa_loading_limit_name(r->loading_limit);
    lsa_mat *s = lsa_mat_struct();
    int bad = !s || lsa_mat_put(s, "status", lsa_mat_string(lsa_status_name(r->status))) != 0 ||
              lsa_mat_put(s, "reason",
                          lsa_mat_string(r->status != LAMSA_STATUS_OK ? r->reason : "")) != 0 ||
              lsa_mat_put(s, "loading_limit", lsa_mat_string(limit ? limit : "")) != 0 ||
              lsa_mat_put(s, "metrics", metrics(r)) != 0 ||
              lsa_mat_put(s, "series", series(rows, n)) != 0;
    if (bad) lsa_mat_free(s);
    return bad ? NULL : s;
}

/* A component: plugin, version, abi, file, parameters (NaN: a derived
 * value the plugin computed itself). */
static lsa_mat *component(const lsa_model_component *c)
{
    char abi[32];
    snprintf(abi, sizeof abi, "%u.%u", c->desc->abi_major, c->desc->abi_minor);
    lsa_mat *s = lsa_mat_struct(), *params = lsa_mat_struct();
    int bad = !s || !params;
    for (uint32_t i = 0; !bad && i < c->desc->param_count; i++)
        bad = lsa_mat_put(params, lsa_param_at(c->desc, i)->name, lsa_mat_number(c->values[i]));
    bad = bad || lsa_mat_put(s, "plugin", lsa_mat_string(c->desc->name)) != 0 ||
          lsa_mat_put(s, "version", lsa_mat_string(c->desc->version)) != 0 ||
          lsa_mat_put(s, "abi", lsa_mat_string(abi)) != 0 ||
          lsa_mat_put(s, "file", lsa_mat_string(c->plugin_path ? c->plugin_path : "")) != 0;
    if (!bad) {
        bad = lsa_mat_put(s, "parameters", params) != 0;
        params = NULL;
    }
    lsa_mat_free(params);
    if (bad) lsa_mat_free(s);
    return bad ? NULL : s;
}

static lsa_mat *solver(const lsa_solver_settings *set)
{
    lsa_mat *s = lsa_mat_struct();
    int bad = !s || lsa_mat_put(s, "method", lsa_mat_string(set->method->name)) != 0 ||
              lsa_mat_put(s, "rtol", lsa_mat_number(set->rtol)) != 0 ||
              lsa_mat_put(s, "atol", lsa_mat_number(set->atol)) != 0 ||
              lsa_mat_put(s, "max_steps", lsa_mat_number((double)set->max_steps)) != 0 ||
              lsa_mat_put(s, "max_evaluations", lsa_mat_number((double)set->max_evaluations));
    if (bad) lsa_mat_free(s);
    return bad ? NULL : s;
}

/* {ROLE: component, [] for an absent role}. */
static lsa_mat *components(const lsa_model *model)
{
    lsa_mat *s = lsa_mat_struct();
    for (int r = 0; s && r < LSA_ROLE_COUNT; r++) {
        const lsa_model_component *c = &model->component[r];
        if (lsa_mat_put(s, lsa_role_name((lsa_role)r), c->desc ? component(c) : lsa_mat_empty())) {
            lsa_mat_free(s);
            return NULL;
        }
    }
    return s;
}

lsa_mat *lsa_mat_provenance(const lsa_model *model, lsa_json_extra *extra)
{
    char fingerprint[17], abi[32];
    if (lsa_provenance_fingerprint(model, extra, fingerprint) != 0) fingerprint[0] = '\0';
    snprintf(abi, sizeof abi, "%u.%u", LAMSA_ABI_MAJOR, LAMSA_ABI_MINOR);
    lsa_mat *s = lsa_mat_struct();
    int bad = !s || lsa_mat_put(s, "lamsa", lsa_mat_string(LAMSA_VERSION)) != 0 ||
              lsa_mat_put(s, "abi", lsa_mat_string(abi)) != 0 ||
              lsa_mat_put(s, "fingerprint", lsa_mat_string(fingerprint)) != 0 ||
              lsa_mat_put(s, "model_file", lsa_mat_string(model->file ? model->file : "")) != 0 ||
              lsa_mat_put(s, "solver", solver(&model->solver)) != 0 ||
              lsa_mat_put(s, "components", components(model)) != 0;
    if (bad) lsa_mat_free(s);
    return bad ? NULL : s;
}

/* {ROLE: {PARAM: unit}} of the model's components. */
static lsa_mat *parameter_units(const lsa_model *model)
{
    lsa_mat *s = lsa_mat_struct();
    for (int r = 0; s && r < LSA_ROLE_COUNT; r++) {
        const lamsa_component *desc = model->component[r].desc;
        lsa_mat *role = desc ? lsa_mat_struct() : lsa_mat_empty();
        for (uint32_t i = 0; desc && role && i < desc->param_count; i++)
            if (lsa_mat_put(role, lsa_param_at(desc, i)->name,
                            lsa_mat_string(lsa_param_at(desc, i)->unit)) != 0) {
                lsa_mat_free(role);
                role = NULL;
            }
        if (lsa_mat_put(s, lsa_role_name((lsa_role)r), role) != 0) {
            lsa_mat_free(s);
            return NULL;
        }
    }
    return s;
}

/* units.metrics, units.series, units.parameters: every number's SI unit. */
static lsa_mat *units(const lsa_model *model)
{
    lsa_mat *s = lsa_mat_struct(), *m = lsa_mat_struct(), *t = lsa_mat_struct();
    int bad = !s || !m || !t;
    for (int k = 0; !bad && k < LSA_METRIC_COUNT; k++)
        bad = lsa_mat_put(m, lsa_metric_table[k].name, lsa_mat_string(lsa_metric_table[k].unit));
    for (int j = 0; !bad && j < LSA_SAMPLE_COLUMNS; j++)
        bad =
            lsa_mat_put(t, lsa_sample_columns[j].name, lsa_mat_string(lsa_sample_columns[j].unit));
    if (!bad) bad = lsa_mat_put(t, LSA_PHASE_COLUMN, lsa_mat_string(""));
    if (!bad) {
        bad = lsa_mat_put(s, "metrics", m) != 0;
        bad = lsa_mat_put(s, "series", t) != 0 || bad;
        m = t = NULL;
    }
    if (!bad) bad = lsa_mat_put(s, "parameters", parameter_units(model)) != 0;
    lsa_mat_free(m);
    lsa_mat_free(t);
    if (bad) lsa_mat_free(s);
    return bad ? NULL : s;
}

lsa_mat *lsa_mat_run(const lsa_model *model, const lsa_result *lamsa, const lsa_samples *lamsa_rows,
                     const lsa_result *direct, const lsa_samples *direct_rows)
{
    lsa_mat *vars = lsa_mat_struct();
    int bad =
        !vars || lsa_mat_put(vars, "model", lsa_mat_string(model->name)) != 0 ||
        lsa_mat_put(vars, "lamsa", system_result(lamsa, lamsa_rows->rows, lamsa_rows->n)) != 0 ||
        lsa_mat_put(vars, "direct", system_result(direct, direct_rows->rows, direct_rows->n)) !=
            0 ||
        lsa_mat_put(vars, "provenance", lsa_mat_provenance(model, NULL)) != 0 ||
        lsa_mat_put(vars, "units", units(model)) != 0;
    if (bad) lsa_mat_free(vars);
    return bad ? NULL : vars;
}
