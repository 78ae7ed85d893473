/* isolate.h — `--isolate`: simulations in worker processes, so that a
 * plugin that crashes, aborts, calls exit or never returns costs the job
 * it was running (a result with status plugin_failed), not the run.
 *
 * The pool forks its workers after the plugins are loaded (each dlopen is
 * done once, in the parent).  Each worker has one socket (SOCK_SEQPACKET:
 * a reply arrives whole or not at all) on which it receives job numbers
 * and sends fixed-size replies.  A worker that closes its socket, dies, or
 * exceeds the time limit of a job is killed (SIGKILL), reaped, and
 * replaced by a new one at the next submission. */
#ifndef LSA_ISOLATE_H
#define LSA_ISOLATE_H

#include <stddef.h>

#include "base/diag.h"
#include "model/model.h"
#include "solver/simulate.h"
#include "sweep/sweep_run.h"

typedef struct lsa_isolated_work {
    /* Runs in a worker process: does job `job`, filling reply (reply_size
     * bytes, zeroed).  Its writes to stdio streams are flushed before the
     * reply is sent. */
    void (*run)(void *ctx, size_t job, void *reply);
    void *ctx; /* the worker's copy, as it was at the fork */
    size_t reply_size;
} lsa_isolated_work;

typedef struct lsa_pool lsa_pool;

/* A pool of `workers` processes (forked on first use), each job limited
 * to `timeout` seconds.  NULL when out of memory. */
lsa_pool *lsa_pool_new(const lsa_isolated_work *work, int workers, double timeout);
/* Number of workers without a job. */
int lsa_pool_idle(const lsa_pool *p);
/* Gives `job` to an idle worker.  0, or -1 (no idle worker, or no new
 * process or socket could be made: errno). */
int lsa_pool_submit(lsa_pool *p, size_t job);
/* Waits for a job to end: 1 with *job set and either the reply in `reply`
 * and failure "" or, if the job's worker died or was killed, why in
 * `failure` ("the worker process was killed by signal 11 (Segmentation
 * fault)"); 0 when no job is running; -1 on a system error (errno). */
int lsa_pool_wait(lsa_pool *p, size_t *job, void *reply, char *failure, size_t failure_size);
/* Ends every worker (killing those with a job) and reaps them. */
void lsa_pool_free(lsa_pool *p);

/* r becomes a result with status plugin_failed, the failure its reason;
 * no metrics. */
void lsa_result_plugin_failed(lsa_result *r, const char *failure);

/* `lamsa sweep --isolate` (sweep_isolated.c): lsa_sweep_run with each
 * simulation in a worker process (options->threads of them, 0: one per
 * core), at most options->point_timeout s each. */
int lsa_sweep_run_isolated(const lsa_model *model, size_t first, const lsa_sweep_sink *out,
                           const lsa_sweep_options *options, lsa_sweep_totals *totals,
                           lsa_diag *diag);

/* `lamsa run --isolate`: the model's LaMSA and direct-actuation systems,
 * each in its own worker process (at most `timeout` s), with their time
 * series into series[0], series[1] (either may be NULL).  Returns 0 with
 * both results (a crashed system: plugin_failed), or -1 (diag says why:
 * an error a component reported, as lsa_simulate_* would). */
int lsa_run_isolated(const lsa_model *model, const lsa_series *const series[2], double timeout,
                     lsa_result *lamsa, lsa_result *direct, lsa_diag *diag);

#endif
