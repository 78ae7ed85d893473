/*
 * lamsa/lamsa.h — the public C API of liblamsa, the engine: make a system
 * of components (plugins) with parameter values, run the LaMSA system and
 * its direct-actuation comparison, read metrics.  Model files (YAML) are
 * read by liblamsa-model, <lamsa/model.h>, built on this.
 *
 * Handles are opaque.  A context holds the plugin registry and the
 * messages (errors, warnings) of everything done through it; a simulation
 * is one system of five components with their parameter values, solver
 * settings and plugin instances.  A simulation belongs to one
 * thread at a time; separate simulations (even of one context) may run on
 * separate threads concurrently (each hands its messages to the context
 * under a lock), but the context's messages must then be read only after
 * they are done.  liblamsa checks GSL's statuses itself and turns GSL's
 * aborting error handler off for the process (gsl_set_error_handler_off).
 *
 * Statuses are those of <lamsa/plugin.h> (lamsa_status); metric names are
 * those of docs/model.md §7 ("t_to", "v_max", ...).
 */
#ifndef LAMSA_LAMSA_H
#define LAMSA_LAMSA_H

#include <stddef.h>

#include "lamsa/plugin.h"

#ifdef __cplusplus
extern "C" {
#endif

/* "MAJOR.MINOR.PATCH" of the library. */
const char *lamsa_version(void);

typedef struct lamsa_context lamsa_context;
typedef struct lamsa_simulation lamsa_simulation;

/* Which of the two systems of a model. */
typedef enum lamsa_system_kind {
    LAMSA_SYSTEM_LAMSA = 0, /* loading, unlatching, spring actuation */
    LAMSA_SYSTEM_DIRECT = 1 /* the loading motor drives the load      */
} lamsa_system_kind;

/* Opens the plugin registry: `plugin_path` (':'-separated, may be NULL),
 * then $LAMSA_PLUGIN_PATH, then the installed plugin directory.  NULL only
 * when out of memory; plugin problems become messages. */
lamsa_context *lamsa_context_new(const char *plugin_path);
void lamsa_context_free(lamsa_context *ctx);

/* Messages so far ("FILE:LINE:COL: error: ...").  Valid until the next
 * call that takes the context. */
size_t lamsa_message_count(const lamsa_context *ctx);
const char *lamsa_message(const lamsa_context *ctx, size_t index);
/* The same message in parts: returns its TEXT (without position and
 * severity), and sets those out-parameters that are non-NULL: *is_error
 * (1: an error, 0: a warning), *file (NULL if none), *line and *column
 * (1-based; 0 if unknown).  NULL past the end. */
const char *lamsa_message_parts(const lamsa_context *ctx, size_t index, int *is_error,
                                const char **file, int *line, int *column);

/* The components of a system, by name (`lamsa plugins` lists them). */
typedef struct lamsa_components {
    const char *loading_motor;    /* a motor that can load the spring */
    const char *unlatching_motor; /* a motor that can unlatch          */
    const char *spring;
    const char *latch;
    const char *load;
} lamsa_components;

/* A simulation of these components, each parameter at its default and the
 * solver at its defaults (docs/solver.md); lamsa_simulation_set changes
 * them.  NULL on bad input (an unknown component, one that cannot fill its
 * role, a create that failed); the reasons are messages of ctx. */
lamsa_simulation *lamsa_simulation_new(lamsa_context *ctx, const lamsa_components *components);
void lamsa_simulation_free(lamsa_simulation *sim);

/* Sets "ROLE.PARAMETER" (e.g. "latch.mu", in its SI unit) or
 * "solver.SETTING" ("solver.rtol"), checked against its range, for the
 * runs that follow (they create the plugin instances anew).  A parameter
 * marked required in `lamsa describe` has no default: set it before the
 * first run.  A simulation of a model file takes its component parameters
 * from the file, so there only solver settings can be set.  Returns 0, or
 * -1 (a message of the context says why; nothing changed). */
int lamsa_simulation_set(lamsa_simulation *sim, const char *name, double value);
/* The current value of such a name (NaN: not set, no default).  0 or -1. */
int lamsa_simulation_get(lamsa_simulation *sim, const char *name, double *value);
/* Sets a solver setting whose value is a name, not a number:
 * "solver.method" to "dopri5" or "arkode" (docs/solver.md).  0, or -1 (a
 * message of the context says why; nothing changed). */
int lamsa_simulation_set_name(lamsa_simulation *sim, const char *name, const char *value);
/* The current value of such a setting ("dopri5"), or NULL (a message says
 * why: an unknown name, or one that takes a number). */
const char *lamsa_simulation_get_name(lamsa_simulation *sim, const char *name);

/* Runs one system.  Returns 0 with *status set (any physical status is a
 * result), -1 on an error (a message says why). */
int lamsa_simulation_run(lamsa_simulation *sim, lamsa_system_kind which, lamsa_status *status);

/* After a run: the value of metric `name` for that system.  Returns 0, or
 * -1 if the metric is unknown or does not exist for the run's status. */
int lamsa_simulation_metric(const lamsa_simulation *sim, lamsa_system_kind which, const char *name,
                            double *value);

/* After a run: why its status is not ok ("" if it is). */
const char *lamsa_simulation_reason(const lamsa_simulation *sim, lamsa_system_kind which);

/* After a run: what set the loaded displacement y0 (docs/model.md §7
 * loading_limit): "motor", "range", "max_latching_dist" or "friction";
 * "" if the spring was not loaded (a loading failure, direct actuation,
 * not run) — the sweep CSV's lamsa.loading_limit column. */
const char *lamsa_simulation_loading_limit(const lamsa_simulation *sim, lamsa_system_kind which);

/* After runs of both systems: LaMSA's value of metric `name` over direct
 * actuation's, for t_to direct's over LaMSA's (> 1: LaMSA does better; the
 * sweep CSV's ratio.* columns).  0, or -1 if either run lacks the metric
 * or either value is 0. */
int lamsa_simulation_ratio(const lamsa_simulation *sim, const char *name, double *value);

/* Name of a status ("ok", "latch_stuck", ...). */
const char *lamsa_status_name(lamsa_status status);

/* The metrics of docs/model.md §7 by index (0 .. count-1): name ("v_to")
 * and, if unit is non-NULL, *unit its SI unit ("m/s").  NULL past the end. */
size_t lamsa_metric_count(void);
const char *lamsa_metric_name(size_t index, const char **unit);

/* 1 if system `which` reports metric `index` (direct actuation reports
 * the take-off and extremum metrics alone: the sweep CSV's direct.* and
 * ratio.* columns), 0 if not or past the end. */
int lamsa_metric_reported(size_t index, lamsa_system_kind which);

/* ---- time series (docs/model.md §7) ---- */

/* Keep the time series of the runs that follow (`solver.samples` rows per
 * phase, uniform in time, and each phase's end; the solver then integrates
 * each system twice, as `lamsa run -o` does), or (on = 0) not. */
void lamsa_simulation_record(lamsa_simulation *sim, int on);
/* The numeric columns, by index: name ("t", "y", "F_sp", ...) and SI unit,
 * as the time-series files' headers write them.  NULL past the end. */
size_t lamsa_series_column_count(void);
const char *lamsa_series_column_name(size_t column, const char **unit);
/* After a recorded run: its number of rows (0 if not recorded). */
size_t lamsa_simulation_rows(const lamsa_simulation *sim, lamsa_system_kind which);
/* Copies column `column` of the run's rows into values (rows of them).
 * Returns 0, or -1 if the run was not recorded or there is no such column. */
int lamsa_simulation_column(const lamsa_simulation *sim, lamsa_system_kind which, size_t column,
                            double *values);
/* The phase of row `row` ("unlatching", "actuation", "direct"); NULL past
 * the end. */
const char *lamsa_simulation_phase(const lamsa_simulation *sim, lamsa_system_kind which,
                                   size_t row);

/* ---- components (the plugin registry) ---- */

/* The components the context found, in `lamsa list` order, as their
 * plugins describe them (<lamsa/plugin.h>: name, kind, version, citation,
 * parameter table); *file (if non-NULL) receives the plugin's file.  NULL
 * past the end or for an unknown name.  Valid while the context lives. */
size_t lamsa_component_count(const lamsa_context *ctx);
const lamsa_component *lamsa_component_at(const lamsa_context *ctx, size_t index,
                                          const char **file);
const lamsa_component *lamsa_component_find(const lamsa_context *ctx, const char *name,
                                            const char **file);
/* Parameter `index` of a component's table (use this, not params[index]:
 * a plugin built against another ABI minor may have another stride);
 * NULL past the end. */
const lamsa_param *lamsa_component_param(const lamsa_component *component, uint32_t index);
/* The component filling `role` ("loading_motor", ..., "load") in sim;
 * NULL for an unknown role. */
const lamsa_component *lamsa_simulation_component(const lamsa_simulation *sim, const char *role,
                                                  const char **file);

#ifdef __cplusplus
}
#endif

#endif /* LAMSA_LAMSA_H */
