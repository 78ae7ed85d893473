/* run.c — the C API's runs (<lamsa/lamsa.h>): a simulation's LaMSA system
 * or direct actuation, its status, metrics and time series. */
#include <stdlib.h>
#include <string.h>

#include "api/simulation.h"

static int valid_kind(lamsa_system_kind which)
{
    return which == LAMSA_SYSTEM_LAMSA || which == LAMSA_SYSTEM_DIRECT;
}

/* lsa_series sink: appends a row to the run's series. */
static int keep_row(const lsa_sample *row, void *ctx)
{
    lsa_api_series *s = ctx;
    if (s->count == s->capacity) {
        size_t cap = s->capacity ? 2 * s->capacity : 256;
        lsa_sample *grown = realloc(s->rows, cap * sizeof *grown);
        if (!grown) {
            s->failed = 1;
            return -1;
        }
        s->rows = grown;
        s->capacity = cap;
    }
    s->rows[s->count++] = *row;
    return 0;
}

void lsa_api_series_free(lsa_api_series *s)
{
    free(s->rows);
    memset(s, 0, sizeof *s);
}

static int simulate(lamsa_simulation *sim, lamsa_system_kind which)
{
    lsa_result *r = &sim->result[which];
    lsa_api_series *kept = &sim->series[which];
    kept->count = 0;
    kept->failed = 0;
    lsa_series series = {sim->solver.samples, keep_row, kept};
    const lsa_series *s = sim->recording ? &series : NULL;
    int rc = which == LAMSA_SYSTEM_LAMSA
                 ? lsa_simulate_lamsa(&sim->system, &sim->solver, sim->workspace, r, s)
                 : lsa_simulate_direct(&sim->system, &sim->solver, sim->workspace, r, s);
    if (rc == 0 && kept->failed) {
        lsa_diag_error(&sim->diag, NOWHERE, "out of memory keeping the time series");
        rc = -1;
    }
    return rc;
}

static int metric_index(const char *name)
{
    for (int m = 0; m < LSA_METRIC_COUNT; m++)
        if (strcmp(lsa_metric_table[m].name, name) == 0) return m;
    return -1;
}

API_EXPORT int lamsa_simulation_run(lamsa_simulation *sim, lamsa_system_kind which,
                                    lamsa_status *status)
{
    if (!valid_kind(which)) return -1;
    sim->ran[which] = 0;
    int rc = lsa_api_instantiate(sim);
    if (rc == 0) rc = simulate(sim, which);
    lsa_api_hand_on(sim->ctx, &sim->diag); /* e.g. why a component's prepare failed */
    sim->ran[which] = rc == 0;
    if (rc == 0 && status) *status = sim->result[which].status;
    return rc == 0 ? 0 : -1;
}

API_EXPORT int lamsa_simulation_metric(const lamsa_simulation *sim, lamsa_system_kind which,
                                       const char *name, double *value)
{
    int m = metric_index(name);
    if (!valid_kind(which) || !sim->ran[which] || m < 0) return -1;
    if (!lsa_result_has(&sim->result[which], (lsa_metric)m)) return -1;
    *value = sim->result[which].value[m];
    return 0;
}

API_EXPORT int lamsa_simulation_ratio(const lamsa_simulation *sim, const char *name, double *value)
{
    int m = metric_index(name);
    if (m < 0 || !sim->ran[LAMSA_SYSTEM_LAMSA] || !sim->ran[LAMSA_SYSTEM_DIRECT]) return -1;
    return lsa_metric_ratio(&sim->result[LAMSA_SYSTEM_LAMSA], &sim->result[LAMSA_SYSTEM_DIRECT],
                            (lsa_metric)m, value);
}

API_EXPORT const char *lamsa_simulation_reason(const lamsa_simulation *sim, lamsa_system_kind which)
{
    if (!valid_kind(which) || !sim->ran[which]) return "not run";
    return sim->result[which].reason;
}

API_EXPORT const char *lamsa_simulation_loading_limit(const lamsa_simulation *sim,
                                                      lamsa_system_kind which)
{
    const char *limit = NULL;
    if (valid_kind(which) && sim->ran[which])
        limit = lsa_loading_limit_name(sim->result[which].loading_limit);
    return limit ? limit : "";
}

/* ---- metrics and time-series columns by index ---- */

API_EXPORT size_t lamsa_metric_count(void) { return LSA_METRIC_COUNT; }

API_EXPORT const char *lamsa_metric_name(size_t index, const char **unit)
{
    if (index >= LSA_METRIC_COUNT) return NULL;
    if (unit) *unit = lsa_metric_table[index].unit;
    return lsa_metric_table[index].name;
}

API_EXPORT int lamsa_metric_reported(size_t index, lamsa_system_kind which)
{
    if (index >= LSA_METRIC_COUNT || !valid_kind(which)) return 0;
    return which == LAMSA_SYSTEM_LAMSA || lsa_metric_table[index].direct;
}

API_EXPORT size_t lamsa_series_column_count(void) { return LSA_SAMPLE_COLUMNS; }

API_EXPORT const char *lamsa_series_column_name(size_t column, const char **unit)
{
    if (column >= LSA_SAMPLE_COLUMNS) return NULL;
    if (unit) *unit = lsa_sample_columns[column].unit;
    return lsa_sample_columns[column].name;
}

/* ---- the time series of a run ---- */

API_EXPORT void lamsa_simulation_record(lamsa_simulation *sim, int on)
{
    sim->recording = on != 0;
    sim->ran[0] = sim->ran[1] = 0;
}

static const lsa_api_series *series_of(const lamsa_simulation *sim, lamsa_system_kind which)
{
    return valid_kind(which) && sim->ran[which] && sim->recording ? &sim->series[which] : NULL;
}

API_EXPORT size_t lamsa_simulation_rows(const lamsa_simulation *sim, lamsa_system_kind which)
{
    const lsa_api_series *s = series_of(sim, which);
    return s ? s->count : 0;
}

API_EXPORT int lamsa_simulation_column(const lamsa_simulation *sim, lamsa_system_kind which,
                                       size_t column, double *values)
{
    const lsa_api_series *s = series_of(sim, which);
    if (!s || column >= LSA_SAMPLE_COLUMNS) return -1;
    for (size_t i = 0; i < s->count; i++) values[i] = lsa_sample_value(&s->rows[i], (int)column);
    return 0;
}

API_EXPORT const char *lamsa_simulation_phase(const lamsa_simulation *sim, lamsa_system_kind which,
                                              size_t row)
{
    const lsa_api_series *s = series_of(sim, which);
    return s && row < s->count ? lsa_phase_name(s->rows[row].phase) : NULL;
}
