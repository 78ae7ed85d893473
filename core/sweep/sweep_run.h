/* sweep_run.h — running a model's sweep: every grid point's
 * LaMSA and direct-actuation simulation, in parallel (worker threads;
 * MPI ranks: sweep_mpi.h), streamed to a CSV in grid order whatever the
 * thread or rank count, resumable.
 * Format of the CSV: docs/sweeps.md. */
#ifndef LSA_SWEEP_RUN_H
#define LSA_SWEEP_RUN_H

#include <stdio.h>

#include "base/diag.h"
#include "model/model.h"
#include "solver/simulate.h"

typedef struct lsa_sweep_options {
    int threads;          /* 0: all cores                                 */
    size_t end;           /* the last point + 1 (--shard); 0: all points  */
    int progress;         /* print a progress line on stderr             */
    double point_timeout; /* --isolate: s per simulation (isolate.h)     */
    int no_direct_reuse;  /* --no-direct-reuse: simulate direct actuation
                             at every point (direct_reuse.h)             */
} lsa_sweep_options;

/* One point's outcome. */
typedef struct lsa_point_result {
    size_t index;
    double *coord;   /* naxes axis values (owned by the block) */
    double *coupled; /* nexpressions coupled values (ditto)    */
    int valid;       /* 0: its parameter values were rejected */
    lsa_diag why;    /* the reason when !valid (its errors;
                        free with lsa_point_result_free)      */
    lsa_result lamsa, direct;
} lsa_point_result;

/* Frees r->why (a zeroed result holds nothing to free). */
void lsa_point_result_free(lsa_point_result *r);

typedef struct lsa_sweep_totals {
    size_t done, failures; /* failures: points not ok in a system   */
} lsa_sweep_totals;

/* The columns of a sweep's result, in order (sweep_columns.c; docs/sweeps.md,
 * "The CSV"): point, the axes, the coupled parameters, the two statuses,
 * what limited LaMSA's loading, LaMSA's metrics, direct actuation's
 * compared ones, their ratios. */
typedef enum lsa_sweep_column_kind {
    LSA_COLUMN_POINT,
    LSA_COLUMN_AXIS,
    LSA_COLUMN_COUPLED,
    LSA_COLUMN_STATUS,
    LSA_COLUMN_LOADING_LIMIT,
    LSA_COLUMN_LAMSA,
    LSA_COLUMN_DIRECT,
    LSA_COLUMN_RATIO
} lsa_sweep_column_kind;
typedef struct lsa_sweep_column {
    lsa_sweep_column_kind kind;
    size_t index; /* the axis, coupled parameter, system (0: LaMSA) or metric's */
} lsa_sweep_column;
size_t lsa_sweep_column_count(const lsa_model *model);
lsa_sweep_column lsa_sweep_column_at(const lsa_model *model, size_t k);
/* The column's name ("load.mass", "lamsa.status") and SI unit (NULL for
 * none: point, the statuses, the loading limit, the ratios; "-" for a free
 * variable). */
void lsa_sweep_column_name(const lsa_model *model, lsa_sweep_column c, char *name, size_t size,
                           const char **unit);
/* Point r's cell: a word (a status, a loading limit's name, "" where the
 * spring was not loaded), or NULL with the number in *v (NaN: the metric
 * does not exist for the status, or the point is bad_parameter). */
const char *lsa_sweep_cell(lsa_sweep_column c, const lsa_point_result *r, double *v);

/* The CSV header line (with '\n') for the model's sweep; malloc'd. */
char *lsa_sweep_header(const lsa_model *model);
/* The bytes a row of the model's sweep may take (with '\n' and a NUL). */
size_t lsa_sweep_row_capacity(const lsa_model *model);
/* One row (with '\n', NUL-terminated) into buf: its length, or 0 if it
 * does not fit in `capacity` bytes. */
size_t lsa_sweep_format_row(char *buf, size_t capacity, const lsa_model *model,
                            const lsa_point_result *r);
/* A point not ok in a system (the progress line's failures). */
int lsa_point_failed(const lsa_point_result *r);

/* The points a process simulates, in order: those of [first, end) whose
 * chunk (point / chunk) is this rank's (chunk % ranks == rank).  Without
 * MPI: rank 0 of 1, every point of [first, end). */
typedef struct lsa_sweep_plan {
    size_t first, end, chunk;
    int rank, ranks;
} lsa_sweep_plan;

/* The first planned point >= p, or plan->end if there is none. */
size_t lsa_sweep_plan_next(const lsa_sweep_plan *plan, size_t p);

/* Where a sweep's rows go.  format() runs on the worker thread that
 * simulated r: its row into buf (*len bytes, handed to row() later), or
 * r's cells kept at its index (a .mat: *len = 0); 0, or -1 if the row
 * does not fit in `capacity`.  Then, one call at a time in the plan's
 * order: row() with each point's bytes (and whether it failed), idle()
 * when no row is ready (flush what was written).  Each returns 0, or -1
 * to stop the sweep. */
typedef struct lsa_sweep_sink {
    int (*format)(void *ctx, const lsa_model *model, const lsa_point_result *r, char *buf,
                  size_t capacity, size_t *len);
    int (*row)(void *ctx, size_t point, const char *row, size_t len, int failed);
    int (*idle)(void *ctx);
    void *ctx;
} lsa_sweep_sink;
/* The CSV's rows (lsa_sweep_format_row) into `out`. */
lsa_sweep_sink lsa_sweep_csv_sink(FILE *out);

/* `threads`, or one per core (threads 0): the sweep's worker threads
 * (worker processes with --isolate). */
int lsa_sweep_threads(int threads);

/* Simulates the plan's points on `threads` worker threads (0: one per
 * core), each formatting its own rows, and hands the rows to the sink in
 * the plan's order from the calling thread.  Every wait sleeps; memory
 * is bounded (a window of points per thread).  0, or -1 (diag says why). */
int lsa_sweep_pipeline(const lsa_model *model, const lsa_sweep_plan *plan,
                       const lsa_sweep_options *options, const lsa_sweep_sink *sink,
                       lsa_diag *diag);

/* Simulates points [first, end) (options->end, or every point) and
 * gives their rows to `out` in order.  Returns 0, or -1 if writing
 * failed (diag says why). */
int lsa_sweep_run(const lsa_model *model, size_t first, const lsa_sweep_sink *out,
                  const lsa_sweep_options *options, lsa_sweep_totals *totals, lsa_diag *diag);

/* The points a file holds: [begin, end), every point of the sweep or
 * one shard's (--shard K/N: lsa_sweep_shard). */
typedef struct lsa_sweep_range {
    size_t begin, end;
} lsa_sweep_range;

/* Shard k (1..n) of n of the model's points: a contiguous part of the
 * grid, the parts in order covering it. */
lsa_sweep_range lsa_sweep_shard(const lsa_model *model, size_t k, size_t n);

/* Resuming, first: checks that f (open for reading and writing at its
 * start, named `path`) holds this sweep's header and complete rows
 * range.begin..n-1, every field of its column's form, and sets *n (the
 * point to continue at) and *keep, the
 * bytes to keep: up to the last complete row (a partial last line, from a
 * killed run, is to be cut off), or 0 for an empty file or one holding
 * only a beginning of the header (n = 0; the header is to be written).
 * The file is not changed.  Returns 0, or -1 with a message (not this
 * sweep; a damaged row: its line and column). */
int lsa_sweep_resume_check(FILE *f, const char *path, const lsa_model *model, lsa_sweep_range range,
                           const char *header, size_t *n, long *keep, lsa_diag *diag);
/* Then: cuts f to `keep` bytes (writing the header if 0) and leaves it at
 * its end.  0, or -1 with a message. */
int lsa_sweep_resume_continue(FILE *f, const char *path, const char *header, long keep,
                              lsa_diag *diag);

/* The record's "sweep" member (an lsa_json_extra): the grid's axes in
 * order, each with its CSV column, unit, kind and every value, and the
 * coupled parameters with their expressions (docs/sweeps.md). */
void lsa_json_sweep(FILE *f, const lsa_model *model);
/* An axis's kind as the model gives it: "list", "linspace" or "logspace". */
const char *lsa_sweep_axis_kind(lsa_axis_spacing spacing);

/* FILE.provenance.json, the record beside a sweep's output FILE; malloc'd
 * (NULL: out of memory). */
char *lsa_sweep_record_path(const char *output);
/* The 16 hex digits of a record's (its text's) "fingerprint" into out.
 * 0, or -1 if it has none. */
int lsa_sweep_record_fingerprint(const char *record, char out[17]);

/* How `lamsa sweep -o FILE` treats an existing FILE. */
typedef enum lsa_sweep_mode {
    LSA_SWEEP_NEW,   /* refused                                  */
    LSA_SWEEP_FORCE, /* replaced                                 */
    LSA_SWEEP_RESUME /* continued (lsa_sweep_resume_point)       */
} lsa_sweep_mode;

/* The sweep's output file `path`, locked (flock) against a second writer
 * for as long as it is open, with its header written and synced and its
 * record path.provenance.json written (new) or checked (resume, before
 * the file is changed) before any point runs; *first is the point to
 * start from.  NULL with a message (the file exists, another sweep writes
 * it, it is not this sweep's, it cannot be written). */
FILE *lsa_sweep_open_file(const char *path, const lsa_model *model, lsa_sweep_range range,
                          lsa_sweep_mode mode, size_t *first, lsa_diag *diag);

/* `lamsa sweep --merge -o path SHARD...`: the n shard files (with their
 * records) of one sweep, which must hold every point exactly once, into
 * path and its record, the file one process writes; path is replaced
 * only if `force`.  0, or -1 with a message (another sweep's shard, a
 * point missing or twice, an unfinished shard) and nothing written. */
int lsa_sweep_merge(const char *path, const char *const *shards, size_t n, int force,
                    lsa_diag *diag);

#endif
