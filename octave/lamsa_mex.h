/* lamsa_mex.h — what lamsa_run and lamsa_sweep share (lamsa_mex.c): their
 * arguments, the context, errors raised with the context's messages, and
 * the structs of metrics and names.  MEX API only (mex.h), so that
 * MATLAB's `mex` builds the same files as Octave's `mkoctfile --mex`. */
#ifndef LAMSA_MEX_H
#define LAMSA_MEX_H

#include <stddef.h>

#include "mex.h"
#include <lamsa/model.h>

/* A call: lamsa_run(MODEL, NAME, VALUE, ..., OPTIONS). */
typedef struct lamsa_mex_call {
    char *model; /* the model file                                  */
    char **sets; /* "NAME=VALUE" overrides, as `lamsa run --set`    */
    size_t nsets;
    char *plugin_path; /* options.plugin_path, or NULL                    */
    int series;        /* options.series: keep the time series (default 1) */
} lamsa_mex_call;

/* Reads the arguments (mxMalloc'd, freed with the call); raises
 * lamsa:usage naming `function` on bad ones. */
void lamsa_mex_parse(int nrhs, const mxArray *prhs[], const char *function, lamsa_mex_call *call);

/* The context of a call (its plugin path); raises lamsa:memory if none. */
lamsa_context *lamsa_mex_context(const lamsa_mex_call *call);

/* Raises error `id` with the context's error messages, one a line
 * ("FILE:LINE:COL: error: TEXT"), after freeing the context (free
 * everything else of lamsa's first). */
void lamsa_mex_fail(lamsa_context *ctx, const char *id);

/* Warnings (id lamsa:warning) for the context's warnings from message
 * `first` on, and (with errors_too) its errors; returns the count of
 * messages, to pass as `first` next time. */
size_t lamsa_mex_warn(const lamsa_context *ctx, size_t first, int errors_too);

/* A valid struct field name for a lamsa name: each character other than a
 * letter, digit or '_' becomes '_' ("load.mass" -> "load_mass"), and one
 * that does not start with a letter gets an "x" in front.  mxMalloc'd. */
char *lamsa_mex_field_name(const char *name);

/* A 1x1 struct with no fields yet; lamsa_mex_put adds field `name`
 * (turned into a field name, at most 63 characters, with _2, _3, ...
 * after one the struct has already) with `value`. */
mxArray *lamsa_mex_struct(void);
void lamsa_mex_put(mxArray *s, const char *name, mxArray *value);

/* The metrics a run of `which` has, as a struct of doubles (∞ as Inf). */
mxArray *lamsa_mex_metrics(const lamsa_simulation *sim, lamsa_system_kind which);

#endif
