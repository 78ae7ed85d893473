/* sweep_isolated.c — `lamsa sweep --isolate`: each point's LaMSA and
 * direct-actuation simulations are two jobs of a worker pool (isolate.h).
 * Rows are written in grid order as soon as every point before them is
 * done, so the file is the one the sweep writes without --isolate, except
 * that a simulation whose process crashed, exited or timed out has status
 * plugin_failed (and a warning names the point and why). */
#include <errno.h>
#include <stdlib.h>
#include <string.h>

#include "sweep/isolate.h"
#include "sweep/progress.h"
#include "sweep/sweep_point.h"

#define POINTS_PER_WORKER 16 /* points in flight or waiting to be written */

/* A worker's reply: one system of one point. */
typedef struct system_reply {
    int valid;
    char why[1024]; /* the point's lsa_point_result.why, packed */
    lsa_result result;
} system_reply;

/* What a worker inherits at its fork: a sweep worker (integrator
 * workspace, parameter buffers) and storage for a point's values. */
typedef struct sweep_job_context {
    lsa_sweep_worker worker;
    double *coord, *coupled;
} sweep_job_context;

typedef struct slot {
    lsa_point_result r;
    int pending; /* jobs submitted and not yet ended */
} slot;

typedef struct isolated_sweep {
    const lsa_model *model;
    sweep_job_context job;
    lsa_pool *pool;
    slot *slots;
    double *storage;
    char *row; /* a row being written */
    size_t row_capacity;
    size_t capacity, next_point, next_write, total;
    int next_system; /* of next_point: the next job to submit */
} isolated_sweep;

/* Job 2 i + s: system s (LSA_SWEEP_LAMSA, LSA_SWEEP_DIRECT) of point i. */
static void simulate_system(void *ctx, size_t job, void *reply)
{
    sweep_job_context *c = ctx;
    system_reply *out = reply;
    int system = (int)(job % 2);
    lsa_point_result r = {.coord = c->coord, .coupled = c->coupled};
    if (lsa_sweep_point_values(&c->worker, job / 2, &r) == 0)
        lsa_sweep_point_simulate(&c->worker, 1u << system, NULL, &r);
    out->valid = r.valid;
    lsa_diag_pack(&r.why, out->why, sizeof out->why);
    lsa_point_result_free(&r);
    out->result = system == LSA_SWEEP_LAMSA ? r.lamsa : r.direct;
}

static int setup(isolated_sweep *s, const lsa_model *m, size_t first, const lsa_sweep_options *o)
{
    memset(s, 0, sizeof *s);
    s->model = m;
    s->total = o->end ? o->end : m->sweep.points;
    s->next_point = s->next_write = first;
    int workers = lsa_sweep_threads(o->threads);
    s->capacity = (size_t)workers * POINTS_PER_WORKER;
    size_t per_point = m->sweep.naxes + m->sweep.nexpressions + 2;
    s->slots = calloc(s->capacity, sizeof *s->slots);
    s->row_capacity = lsa_sweep_row_capacity(m);
    s->row = malloc(s->row_capacity);
    s->storage = calloc((s->capacity + 1) * per_point, sizeof *s->storage);
    if (!s->slots || !s->storage || !s->row || lsa_sweep_worker_init(&s->job.worker, m) != 0)
        return -1;
    for (size_t k = 0; k <= s->capacity; k++) {
        double *coord = s->storage + k * per_point;
        double *coupled = coord + m->sweep.naxes + 1;
        if (k == s->capacity)
            s->job.coord = coord, s->job.coupled = coupled;
        else
            s->slots[k].r.coord = coord, s->slots[k].r.coupled = coupled;
    }
    lsa_isolated_work work = {simulate_system, &s->job, sizeof(system_reply)};
    s->pool = lsa_pool_new(&work, workers, o->point_timeout);
    return s->pool ? 0 : -1;
}

static void teardown(isolated_sweep *s)
{
    lsa_pool_free(s->pool);
    if (s->job.worker.model) lsa_sweep_worker_free(&s->job.worker);
    for (size_t k = 0; s->slots && k < s->capacity; k++) lsa_point_result_free(&s->slots[k].r);
    free(s->slots);
    free(s->storage);
    free(s->row);
}

/* Submits jobs while a worker is idle and the window has room.  The
 * point's values are checked here first: an invalid point needs no job. */
static int submit(isolated_sweep *s, lsa_diag *d)
{
    while (lsa_pool_idle(s->pool) > 0 && s->next_point < s->total &&
           s->next_point < s->next_write + s->capacity) {
        slot *sl = &s->slots[s->next_point % s->capacity];
        if (s->next_system == 0) {
            sl->pending = 0;
            if (lsa_sweep_point_values(&s->job.worker, s->next_point, &sl->r) != 0) {
                s->next_point++;
                continue;
            }
        }
        if (lsa_pool_submit(s->pool, 2 * s->next_point + (size_t)s->next_system) != 0) {
            lsa_diag_error(d, (lsa_pos){0}, "cannot start a worker process: %s", strerror(errno));
            return -1;
        }
        sl->pending++;
        if (++s->next_system == 2) {
            s->next_system = 0;
            s->next_point++;
        }
    }
    return 0;
}

/* Writes the points done from next_write on.  0, or -1 if writing failed. */
static int write_done(isolated_sweep *s, const lsa_sweep_sink *out, lsa_sweep_totals *t,
                      lsa_progress *progress)
{
    size_t before = s->next_write;
    while (s->next_write < s->next_point && s->slots[s->next_write % s->capacity].pending == 0) {
        const lsa_point_result *r = &s->slots[s->next_write % s->capacity].r;
        if (lsa_sweep_emit(out, s->model, r, s->row, s->row_capacity, t) != 0) return -1;
        s->next_write++;
    }
    if (s->next_write == before) return 0;
    lsa_progress_update(progress, s->next_write, t->failures);
    return out->idle(out->ctx);
}

/* One job's end into its point's slot. */
static void record(isolated_sweep *s, size_t job, const system_reply *reply, const char *failure,
                   lsa_diag *d)
{
    slot *sl = &s->slots[(job / 2) % s->capacity];
    int system = (int)(job % 2);
    lsa_result *r = system == LSA_SWEEP_LAMSA ? &sl->r.lamsa : &sl->r.direct;
    sl->pending--;
    if (*failure) {
        lsa_result_plugin_failed(r, failure);
        lsa_diag_warning(d, (lsa_pos){s->model->file, 0, 0}, "point %zu, %s: plugin_failed: %s",
                         job / 2, system == LSA_SWEEP_LAMSA ? "LaMSA" : "direct actuation",
                         r->reason);
    } else if (!reply->valid) {
        sl->r.valid = 0;
        lsa_point_result_free(&sl->r); /* the other system's, if it was refused too */
        lsa_diag_unpack(&sl->r.why, reply->why, sizeof reply->why);
    } else {
        *r = reply->result;
    }
}

int lsa_sweep_run_isolated(const lsa_model *m, size_t first, const lsa_sweep_sink *out,
                           const lsa_sweep_options *o, lsa_sweep_totals *totals, lsa_diag *d)
{
    isolated_sweep s;
    int rc = setup(&s, m, first, o);
    if (rc != 0) lsa_diag_error(d, (lsa_pos){0}, "out of memory for the sweep");
    lsa_progress progress;
    lsa_progress_start(&progress, o->progress, first, s.total);
    system_reply reply;
    char failure[256];
    while (rc == 0 && (rc = submit(&s, d)) == 0) {
        if (write_done(&s, out, totals, &progress) != 0) {
            lsa_diag_error(d, (lsa_pos){0}, "writing the sweep's rows failed");
            rc = -1;
        } else if (s.next_write == s.total) {
            break;
        } else {
            size_t job;
            int got = lsa_pool_wait(s.pool, &job, &reply, failure, sizeof failure);
            if (got == 1)
                record(&s, job, &reply, failure, d);
            else { /* 0: nothing running with points left would be a bug here */
                lsa_diag_error(d, (lsa_pos){0}, "waiting for the worker processes failed: %s",
                               got < 0 ? strerror(errno) : "no job running");
                rc = -1;
            }
        }
    }
    lsa_progress_finish(&progress);
    teardown(&s);
    return rc;
}
