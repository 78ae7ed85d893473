/* sweep_loop.c — the sweep's pipeline: worker threads take the planned
 * points in order, simulate each and format its row into a slot of a
 * ring; the calling thread hands the rows to the sink in that order as
 * the slots fill (with one thread and one process, it does it all).  Waits sleep on condition
 * variables (no spinning at a block's end, none while the rows are written), memory is a window of
 * POINTS_PER_THREAD points per thread, and the rows are the same
 * whatever the thread count. */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <pthread.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "sweep/progress.h"
#include "sweep/sweep_point.h"

#define POINTS_PER_THREAD 32 /* the window: enough to keep every thread busy */
#define IDLE_NS 5000000L     /* the writer's longest sleep: 5 ms            */

typedef struct slot {
    size_t point, len;
    int done, failed, bad; /* bad: its row did not fit */
    char *row;
} slot;

typedef struct pipeline {
    const lsa_model *model;
    const lsa_sweep_plan *plan;
    const lsa_sweep_sink *sink;
    pthread_mutex_t lock;
    pthread_cond_t filled; /* a slot is done: the writer may go on      */
    pthread_cond_t freed;  /* a slot was written: a point may be taken  */
    slot *slots;
    char *text;
    size_t capacity, row_capacity;
    size_t taken, written; /* points handed out, rows handed on         */
    size_t finished;       /* points simulated                          */
    size_t next;           /* the next point to hand out                */
    int stop, waiting;     /* waiting: the writer sleeps for rows       */
} pipeline;

typedef struct worker_thread {
    pipeline *p;
    lsa_sweep_worker worker;
    lsa_point_result result;
    double *storage;
    pthread_t thread;
    int started;
} worker_thread;

size_t lsa_sweep_plan_next(const lsa_sweep_plan *plan, size_t p)
{
    if (p < plan->first) p = plan->first;
    size_t ranks = (size_t)plan->ranks, rank = (size_t)plan->rank;
    if (ranks > 1) {
        size_t chunk = p / plan->chunk, behind = (rank + ranks - chunk % ranks) % ranks;
        if (behind) p = (chunk + behind) * plan->chunk;
    }
    return p < plan->end ? p : plan->end;
}

lsa_sweep_range lsa_sweep_shard(const lsa_model *m, size_t k, size_t n)
{
    size_t points = m->sweep.points;
    return (lsa_sweep_range){(k - 1) * points / n, k * points / n};
}

int lsa_point_failed(const lsa_point_result *r)
{
    return !r->valid || r->lamsa.status != LAMSA_STATUS_OK || r->direct.status != LAMSA_STATUS_OK;
}

/* Takes the next point into a free slot (waiting while the window is
 * full); NULL once the plan is done or the sweep stops.  Locked. */
static slot *take(pipeline *p)
{
    while (!p->stop && p->next < p->plan->end && p->taken - p->written >= p->capacity)
        pthread_cond_wait(&p->freed, &p->lock);
    if (p->stop || p->next >= p->plan->end) return NULL;
    slot *s = &p->slots[p->taken++ % p->capacity];
    s->point = p->next;
    p->next = lsa_sweep_plan_next(p->plan, p->next + 1);
    return s;
}

/* Simulates the slot's point and formats its row into the slot (the
 * sink's format()). */
static void fill(worker_thread *w, slot *s)
{
    const lsa_sweep_sink *sink = w->p->sink;
    lsa_sweep_point(&w->worker, s->point, &w->result);
    s->bad =
        sink->format(sink->ctx, w->p->model, &w->result, s->row, w->p->row_capacity, &s->len) != 0;
    s->failed = lsa_point_failed(&w->result);
    lsa_point_result_free(&w->result);
}

static void *work(void *arg)
{
    worker_thread *w = arg;
    pipeline *p = w->p;
    pthread_mutex_lock(&p->lock);
    for (slot *s; (s = take(p));) {
        pthread_mutex_unlock(&p->lock);
        fill(w, s);
        pthread_mutex_lock(&p->lock);
        s->done = 1;
        p->finished++;
        if (p->waiting && (p->finished - p->written >= p->capacity / 2 ||
                           (p->next >= p->plan->end && p->finished == p->taken)))
            pthread_cond_signal(&p->filled); /* half the window, or the last: a batch */
    }
    pthread_mutex_unlock(&p->lock);
    return NULL;
}

/* Waits for a signal, or IDLE_NS at most (the sink's idle() then runs
 * again: MPI progresses a message in flight only in calls to it). */
static void wait_a_while(pthread_cond_t *c, pthread_mutex_t *lock)
{
    struct timespec until;
    clock_gettime(CLOCK_REALTIME, &until);
    until.tv_nsec += IDLE_NS;
    if (until.tv_nsec >= 1000000000L) {
        until.tv_sec++;
        until.tv_nsec -= 1000000000L;
    }
    pthread_cond_timedwait(c, lock, &until);
}

/* Hands the rows to the sink in order until every planned point is
 * written or the sink refuses one.  The calling thread; it sleeps until
 * half the window is done (or the last point), so that it wakes once a
 * batch, not once a point, and frees the slots it wrote when it sleeps. */
static int write_rows(pipeline *p, const lsa_sweep_sink *sink)
{
    int rc = 0;
    pthread_mutex_lock(&p->lock);
    while (rc == 0 && !(p->next >= p->plan->end && p->written == p->taken)) {
        slot *s = &p->slots[p->written % p->capacity];
        if (!s->done) {
            pthread_cond_broadcast(&p->freed); /* the slots written so far */
            pthread_mutex_unlock(&p->lock);
            rc = sink->idle(sink->ctx);
            pthread_mutex_lock(&p->lock);
            p->waiting = 1;
            if (!s->done) wait_a_while(&p->filled, &p->lock);
            p->waiting = 0;
            continue;
        }
        pthread_mutex_unlock(&p->lock);
        rc = s->bad ? -1 : sink->row(sink->ctx, s->point, s->row, s->len, s->failed);
        pthread_mutex_lock(&p->lock);
        s->done = 0;
        p->written++;
    }
    p->stop = 1;
    pthread_cond_broadcast(&p->freed);
    pthread_mutex_unlock(&p->lock);
    return rc == 0 ? sink->idle(sink->ctx) : rc;
}

/* One thread: the calling thread simulates each point and hands its row
 * on, flushing once per window (no second thread, so that malloc keeps
 * its single-threaded path). */
static int run_inline(pipeline *p, worker_thread *w, const lsa_sweep_sink *sink)
{
    int rc = 0;
    for (size_t k = 1; rc == 0 && p->next < p->plan->end; k++) {
        slot *s = &p->slots[0];
        s->point = p->next;
        p->next = lsa_sweep_plan_next(p->plan, p->next + 1);
        fill(w, s);
        rc = s->bad ? -1 : sink->row(sink->ctx, s->point, s->row, s->len, s->failed);
        if (rc == 0 && k % p->capacity == 0) rc = sink->idle(sink->ctx);
    }
    return rc == 0 ? sink->idle(sink->ctx) : rc;
}

static int setup(pipeline *p, const lsa_model *m, const lsa_sweep_plan *plan,
                 const lsa_sweep_sink *sink, int threads)
{
    memset(p, 0, sizeof *p);
    p->model = m;
    p->plan = plan;
    p->sink = sink;
    p->capacity = (size_t)threads * POINTS_PER_THREAD;
    p->row_capacity = lsa_sweep_row_capacity(m);
    p->next = lsa_sweep_plan_next(plan, plan->first);
    pthread_mutex_init(&p->lock, NULL);
    pthread_cond_init(&p->filled, NULL);
    pthread_cond_init(&p->freed, NULL);
    p->slots = calloc(p->capacity, sizeof *p->slots);
    p->text = malloc(p->capacity * p->row_capacity);
    if (!p->slots || !p->text) return -1;
    for (size_t k = 0; k < p->capacity; k++) p->slots[k].row = p->text + k * p->row_capacity;
    return 0;
}

/* A worker sharing `reuse` (may be NULL): its thread started if `spawn`. */
static int start_worker(worker_thread *w, pipeline *p, int spawn, lsa_direct_reuse *reuse)
{
    const lsa_sweep *s = &p->model->sweep;
    w->p = p;
    w->storage = calloc(s->naxes + s->nexpressions + 2, sizeof *w->storage);
    if (!w->storage || lsa_sweep_worker_init(&w->worker, p->model) != 0) return -1;
    w->worker.direct_reuse = reuse;
    w->result.coord = w->storage;
    w->result.coupled = w->storage + s->naxes + 1;
    if (!spawn) return 0;
    w->started = pthread_create(&w->thread, NULL, work, w) == 0;
    return w->started ? 0 : -1;
}

static void stop_workers(pipeline *p, worker_thread *w, int threads)
{
    pthread_mutex_lock(&p->lock);
    p->stop = 1;
    pthread_cond_broadcast(&p->freed);
    pthread_mutex_unlock(&p->lock);
    for (int i = 0; i < threads; i++) {
        if (w[i].started) pthread_join(w[i].thread, NULL);
        if (w[i].worker.model) lsa_sweep_worker_free(&w[i].worker);
        lsa_point_result_free(&w[i].result);
        free(w[i].storage);
    }
}

int lsa_sweep_threads(int threads)
{
    long cores = sysconf(_SC_NPROCESSORS_ONLN);
    return threads > 0 ? threads : cores > 0 ? (int)cores : 1;
}

int lsa_sweep_pipeline(const lsa_model *m, const lsa_sweep_plan *plan, const lsa_sweep_options *o,
                       const lsa_sweep_sink *sink, lsa_diag *diag)
{
    int threads = lsa_sweep_threads(o->threads);
    pipeline p;
    worker_thread *w = calloc((size_t)threads, sizeof *w);
    int spawn = threads > 1 || plan->ranks > 1; /* MPI: the writer waits apart */
    lsa_direct_reuse *reuse = o->no_direct_reuse ? NULL : lsa_direct_reuse_new();
    int rc = w && setup(&p, m, plan, sink, threads) == 0 ? 0 : -1;
    for (int i = 0; rc == 0 && i < threads; i++) rc = start_worker(&w[i], &p, spawn, reuse);
    if (rc != 0)
        lsa_diag_error(diag, (lsa_pos){0}, "cannot start the sweep's threads: %s",
                       strerror(errno ? errno : ENOMEM));
    if (rc == 0) rc = spawn ? write_rows(&p, sink) : run_inline(&p, w, sink);
    if (w) { /* setup ran: the lock exists */
        stop_workers(&p, w, threads);
        pthread_cond_destroy(&p.filled);
        pthread_cond_destroy(&p.freed);
        pthread_mutex_destroy(&p.lock);
        free(p.slots);
        free(p.text);
    }
    free(w);
    lsa_direct_reuse_free(reuse);
    return rc;
}

/* ---- one process: the rows counted, then to the sweep's sink ---- */

int lsa_sweep_emit(const lsa_sweep_sink *out, const lsa_model *m, const lsa_point_result *r,
                   char *buf, size_t capacity, lsa_sweep_totals *t)
{
    size_t len;
    if (out->format(out->ctx, m, r, buf, capacity, &len) != 0 ||
        out->row(out->ctx, r->index, buf, len, lsa_point_failed(r)) != 0)
        return -1;
    t->done++;
    t->failures += lsa_point_failed(r) != 0;
    return 0;
}

typedef struct counting_sink {
    const lsa_sweep_sink *out;
    lsa_sweep_totals *totals;
    lsa_progress progress;
} counting_sink;

static int count_format(void *ctx, const lsa_model *m, const lsa_point_result *r, char *buf,
                        size_t capacity, size_t *len)
{
    const counting_sink *c = ctx;
    return c->out->format(c->out->ctx, m, r, buf, capacity, len);
}

static int count_row(void *ctx, size_t point, const char *row, size_t len, int failed)
{
    counting_sink *c = ctx;
    if (c->out->row(c->out->ctx, point, row, len, failed) != 0) return -1;
    c->totals->done++;
    c->totals->failures += failed != 0;
    lsa_progress_update(&c->progress, point + 1, c->totals->failures);
    return 0;
}

static int count_idle(void *ctx)
{
    counting_sink *c = ctx;
    return c->out->idle(c->out->ctx);
}

int lsa_sweep_run(const lsa_model *m, size_t first, const lsa_sweep_sink *out,
                  const lsa_sweep_options *o, lsa_sweep_totals *totals, lsa_diag *diag)
{
    lsa_sweep_plan plan = {first, o->end ? o->end : m->sweep.points, 1, 0, 1};
    counting_sink c = {out, totals, {0}};
    lsa_progress_start(&c.progress, o->progress, first, plan.end);
    lsa_sweep_sink sink = {count_format, count_row, count_idle, &c};
    size_t errors = diag->errors;
    int rc = lsa_sweep_pipeline(m, &plan, o, &sink, diag);
    if (rc != 0 && diag->errors == errors)
        lsa_diag_error(diag, (lsa_pos){0}, "writing the sweep's rows failed");
    lsa_progress_finish(&c.progress);
    return rc;
}
