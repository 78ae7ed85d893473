/* output.h — writing results: the readable table, JSON, and time-series
 * CSV files (model.md §7; docs/cli.md). */
#ifndef LSA_OUTPUT_H
#define LSA_OUTPUT_H

#include <stdio.h>

#include "base/json_string.h"
#include "host/registry.h"
#include "model/model.h"
#include "output/atomic_file.h"
#include "output/mat_file.h"
#include "solver/simulate.h"

/* {"status": S, "metrics": {...}[, "message": M]}: the metrics that exist
 * for the status, finite numbers only. */
void lsa_json_result(FILE *f, const lsa_result *r);
/* A parameter value in JSON: a number (%.17g); null for NaN (an absent
 * DERIVED value); the strings "inf"/"-inf" (JSON has no infinity). */
void lsa_json_value(FILE *f, double v);
/* Writes `, "KEY": VALUE...` members of the provenance object (no paths). */
typedef void lsa_json_extra(FILE *f, const lsa_model *model);
/* {"lamsa": VERSION, "abi", "fingerprint", "model_file", "solver": {...},
 * "components": {ROLE: {"plugin", "version", "abi", "file", "parameters":
 * {...}}...}, and extra's members (NULL: none)}: what produced a result
 * (provenance.c). */
void lsa_json_provenance(FILE *f, const lsa_model *model, lsa_json_extra *extra);
/* 16 hex digits hashing everything of the provenance (with extra's
 * members) but its paths (the model file, plugin files): equal for runs
 * of the same lamsa and plugin versions, solver settings and parameter
 * values.  0, or -1. */
int lsa_provenance_fingerprint(const lsa_model *model, lsa_json_extra *extra, char out[17]);
/* {"model": ..., "lamsa": {...}, "direct": {...}, "provenance": {...}}
 * and a newline. */
void lsa_write_json(FILE *f, const lsa_model *model, const lsa_result *lamsa,
                    const lsa_result *direct);
/* The readable table of both systems. */
void lsa_write_table(FILE *f, const char *model, const lsa_result *lamsa, const lsa_result *direct);

/* `lamsa describe NAME`: kind, version, citation, file, parameters. */
void lsa_describe_text(FILE *f, const lamsa_component *c, const char *path);
/* `lamsa describe --markdown`: docs/components.md for every component. */
int lsa_describe_markdown(FILE *f, const lsa_registry *r);

/* A time-series CSV file written through a temporary beside it
 * (atomic_file.h), given its name by lsa_atomic_publish. */
typedef struct lsa_csv {
    lsa_atomic_file file;
    int error; /* errno of the first row that could not be written */
} lsa_csv;

/* Opens dir/name's temporary and writes the header; 0, or -1 with a
 * message. */
int lsa_csv_open(lsa_csv *c, const char *dir, const char *name, lsa_diag *d);
int lsa_csv_row(const lsa_sample *row, void *csv); /* an lsa_sample_fn */
/* Closes the temporary (still unnamed); 0, or -1 with a message naming
 * the file (a row, the flush or the sync failed). */
int lsa_csv_close(lsa_csv *c, lsa_diag *d);

/* A time series kept whole (for a .mat file, sample_spool.c): rows
 * appended to an unnamed temporary file, which a worker process (`run
 * --isolate`) inherits and writes too. */
typedef struct lsa_spool {
    FILE *f;
    int error; /* errno of the first row that could not be written */
} lsa_spool;
typedef struct lsa_samples {
    lsa_sample *rows; /* malloc'd */
    size_t n;
} lsa_samples;
/* The temporary beside the output file `beside`.  0, or -1 with a message. */
int lsa_spool_open(lsa_spool *s, const char *beside, lsa_diag *d);
int lsa_spool_row(const lsa_sample *row, void *spool); /* an lsa_sample_fn */
/* If a row could not be written: -1 with a message naming `path`, the
 * output file; else 0. */
int lsa_spool_failed(const lsa_spool *s, const char *path, lsa_diag *d);
/* Every row written, into *out (free out->rows).  0, or -1 with a message
 * naming `path`. */
int lsa_spool_read(lsa_spool *s, const char *path, lsa_samples *out, lsa_diag *d);
void lsa_spool_close(lsa_spool *s);

/* The content of .mat results (mat_result.c, mat_file.h): NULL when out
 * of memory.  The provenance as a struct (lsa_json_provenance's members;
 * extra's only in the fingerprint). */
lsa_mat *lsa_mat_provenance(const lsa_model *model, lsa_json_extra *extra);
/* `lamsa run -o DIR --format mat`'s variables: model, lamsa, direct,
 * provenance and units (docs/cli.md). */
lsa_mat *lsa_mat_run(const lsa_model *model, const lsa_result *lamsa, const lsa_samples *lamsa_rows,
                     const lsa_result *direct, const lsa_samples *direct_rows);

#endif
