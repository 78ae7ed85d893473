/* sweep_loop.c — the sweep's block loop: a block of points simulated in
 * parallel (OpenMP, one worker per thread), then written in grid order, so
 * the file is the same whatever the thread count and memory does not grow
 * with the number of points. */
#include <omp.h>
#include <stdlib.h>
#include <string.h>

#include "sweep/progress.h"
#include "sweep/sweep_point.h"

#define POINTS_PER_THREAD 32 /* a block: enough work to balance threads */

typedef struct block {
    lsa_point_result *results;
    double *coord, *coupled;
    size_t capacity;
} block;

static int block_alloc(block *b, const lsa_model *m, size_t capacity)
{
    b->capacity = capacity;
    b->results = calloc(capacity, sizeof *b->results);
    b->coord = calloc(capacity * (m->sweep.naxes + 1), sizeof *b->coord);
    b->coupled = calloc(capacity * (m->sweep.nexpressions + 1), sizeof *b->coupled);
    if (!b->results || !b->coord || !b->coupled) return -1;
    for (size_t i = 0; i < capacity; i++) {
        b->results[i].coord = b->coord + i * (m->sweep.naxes + 1);
        b->results[i].coupled = b->coupled + i * (m->sweep.nexpressions + 1);
    }
    return 0;
}

static void block_free(block *b)
{
    for (size_t i = 0; b->results && i < b->capacity; i++) lsa_point_result_free(&b->results[i]);
    free(b->results);
    free(b->coord);
    free(b->coupled);
}

static int thread_count(const lsa_sweep_options *o)
{
    return o->threads > 0 ? o->threads : omp_get_num_procs();
}

/* Simulates points first..first+n-1 into b->results[0..n-1]. */
static int simulate_block(lsa_sweep_worker *workers, block *b, size_t first, size_t n, int threads)
{
    int failed = 0;
#pragma omp parallel for num_threads(threads) schedule(dynamic, 1) reduction(| : failed)
    for (size_t i = 0; i < n; i++) {
        lsa_sweep_worker *w = &workers[omp_get_thread_num()];
        if (!w->workspace) {
            failed |= 1;
            continue;
        }
        lsa_sweep_point(w, first + i, &b->results[i]);
    }
    return failed ? -1 : 0;
}

int lsa_sweep_emit(const lsa_sweep_sink *out, const lsa_model *m, const lsa_point_result *r,
                   lsa_sweep_totals *t)
{
    if (out->row(out->ctx, m, r) != 0) return -1;
    t->done++;
    if (!r->valid || r->lamsa.status != LAMSA_STATUS_OK || r->direct.status != LAMSA_STATUS_OK)
        t->failures++;
    return 0;
}

static int write_block(const lsa_sweep_sink *out, const lsa_model *m, const block *b, size_t n,
                       lsa_sweep_totals *t)
{
    for (size_t i = 0; i < n; i++)
        if (lsa_sweep_emit(out, m, &b->results[i], t) != 0) return -1;
    return out->flush(out->ctx);
}

static void free_workers(lsa_sweep_worker *workers, int threads)
{
    for (int i = 0; workers && i < threads; i++) lsa_sweep_worker_free(&workers[i]);
    free(workers);
}

static lsa_sweep_worker *make_workers(const lsa_model *m, int threads)
{
    lsa_sweep_worker *workers = calloc((size_t)threads, sizeof *workers);
    for (int i = 0; workers && i < threads; i++)
        if (lsa_sweep_worker_init(&workers[i], m) != 0) {
            free_workers(workers, threads);
            return NULL;
        }
    return workers;
}

int lsa_sweep_run(const lsa_model *m, size_t first, const lsa_sweep_sink *out,
                  const lsa_sweep_options *o, lsa_sweep_totals *totals, lsa_diag *diag)
{
    int threads = thread_count(o);
    size_t total = m->sweep.points;
    size_t capacity = o->block ? o->block : (size_t)threads * POINTS_PER_THREAD;
    block b;
    lsa_sweep_worker *workers = make_workers(m, threads);
    int rc = workers && block_alloc(&b, m, capacity) == 0 ? 0 : -1;
    if (rc != 0) lsa_diag_error(diag, (lsa_pos){0}, "out of memory for the sweep");
    lsa_progress progress;
    lsa_progress_start(&progress, o->progress, first, total);
    for (size_t next = first; rc == 0 && next < total;) {
        size_t n = total - next < capacity ? total - next : capacity;
        if (simulate_block(workers, &b, next, n, threads) != 0 ||
            write_block(out, m, &b, n, totals) != 0) {
            lsa_diag_error(diag, (lsa_pos){0}, "writing the sweep's rows failed");
            rc = -1;
        }
        next += n;
        lsa_progress_update(&progress, next, totals->failures);
    }
    lsa_progress_finish(&progress);
    if (workers) block_free(&b);
    free_workers(workers, threads);
    return rc;
}
