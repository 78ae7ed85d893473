/* sweep_mpi.c — the sweep on MPI ranks (sweep_mpi.h).  Chunk c of
 * CHUNK points belongs to rank c % N; each rank runs the pipeline
 * (sweep_loop.c) on its chunks.  The others send each finished chunk's
 * rows (formatted by their threads) to rank 0, whose writer puts them
 * between its own rows in grid order: the file is the one-process file,
 * byte for byte.  Only the calling thread calls MPI (MPI_THREAD_FUNNELED),
 * and every wait for a message sleeps between tests (no CPU spent in a
 * busy MPI wait).  The rows are the CSV's (lsa_sweep_csv_sink's format(),
 * which needs no context).  MPI is lamsa-mpi.so's (mpi_module.h), loaded
 * by lsa_mpi_start. */
#define _POSIX_C_SOURCE 200809L
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "sweep/mpi_module.h"
#include "sweep/progress.h"
#include "sweep/sweep_mpi.h"
#include "sweep/sweep_point.h"

#define CHUNK 16        /* points per message (2 fill a thread's window), on every rank */
#define ROWS_TAG 1      /* a chunk's rows */
#define POLL_NS 500000L /* between tests of a pending message */
#define COUNT_BYTES sizeof(uint64_t) /* a message: its failures, then rows */

/* The module, once lsa_mpi_start loaded it (only the thread that
 * initialised MPI calls it). */
static const lsa_mpi_module *mpi;

int lsa_mpi_start(int *rank, int *ranks, lsa_diag *d)
{
    *rank = 0;
    *ranks = 1;
    mpi = lsa_module_load(LSA_MPI_MODULE_FILE, LSA_MPI_MODULE_SYMBOL, LSA_MPI_MODULE_VERSION,
                          sizeof(lsa_mpi_module), d);
    if (!mpi) return -2;
    if (mpi->init(rank, ranks) != 0) {
        lsa_diag_error(d, (lsa_pos){0}, "MPI cannot be initialised");
        return -2;
    }
    return 0;
}

void lsa_mpi_stop(void)
{
    if (mpi) mpi->finalize();
}

void lsa_mpi_abort(int code)
{
    if (mpi) mpi->abort(code);
    exit(code);
}

int lsa_mpi_all(int ok) { return mpi->all_min(ok != 0); }

void lsa_mpi_share(long long *value) { mpi->broadcast(value); }

/* Waits for *request (NULL: none), sleeping between tests; *request is
 * then NULL, and *bytes (if bytes) the length received. */
static void wait_for(void **request, size_t *bytes)
{
    const struct timespec pause = {0, POLL_NS};
    while (*request && !mpi->test(*request, bytes)) nanosleep(&pause, NULL);
    *request = NULL;
}

/* ---- ranks > 0: each chunk's rows to rank 0 ---- */

typedef struct sender {
    const lsa_sweep_plan *plan;
    char *buffer[2]; /* one being filled, one in flight */
    size_t length[2], capacity;
    uint64_t failures;
    void *request[2]; /* NULL: none in flight */
    int current;
} sender;

static int send_row(void *ctx, size_t point, const char *row, size_t len, int failed)
{
    sender *s = ctx;
    char *b = s->buffer[s->current];
    size_t *n = &s->length[s->current];
    if (len == 0 || *n + len > s->capacity) return -1;
    memcpy(b + *n, row, len);
    *n += len;
    s->failures += failed != 0;
    if ((point + 1) % s->plan->chunk != 0 && point + 1 != s->plan->end) return 0;
    memcpy(b, &s->failures, COUNT_BYTES);
    s->request[s->current] = mpi->isend(b, *n, 0, ROWS_TAG);
    if (!s->request[s->current]) return -1;
    s->current ^= 1;
    wait_for(&s->request[s->current], NULL); /* the buffer to fill next */
    s->length[s->current] = COUNT_BYTES;
    s->failures = 0;
    return 0;
}

/* No row ready: let MPI progress the message in flight. */
static int send_idle(void *ctx)
{
    sender *s = ctx;
    void **in_flight = &s->request[s->current ^ 1];
    if (*in_flight && mpi->test(*in_flight, NULL)) *in_flight = NULL;
    return 0;
}

/* ---- rank 0: its rows and the others' in grid order ---- */

typedef struct receiver {
    const lsa_sweep_plan *plan;
    FILE *out;
    lsa_sweep_totals *totals;
    lsa_progress progress;
    char *buffer;
    size_t capacity, next; /* next: the point to write next */
} receiver;

/* Writes the other ranks' chunks from `next` up to point `until`. */
static int receive_until(receiver *r, size_t until)
{
    size_t chunk = r->plan->chunk;
    while (r->next < until) {
        size_t end = (r->next / chunk + 1) * chunk;
        if (end > r->plan->end) end = r->plan->end;
        int owner = (int)(r->next / chunk % (size_t)r->plan->ranks);
        size_t got = 0;
        void *request = mpi->irecv(r->buffer, r->capacity, owner, ROWS_TAG);
        if (!request) return -1;
        wait_for(&request, &got);
        uint64_t failures;
        if (got < COUNT_BYTES) return -1;
        memcpy(&failures, r->buffer, COUNT_BYTES);
        size_t len = got - COUNT_BYTES;
        if (fwrite(r->buffer + COUNT_BYTES, 1, len, r->out) != len) return -1;
        r->totals->done += end - r->next;
        r->totals->failures += failures;
        r->next = end;
        lsa_progress_update(&r->progress, end, r->totals->failures);
    }
    return 0;
}

static int receive_row(void *ctx, size_t point, const char *row, size_t len, int failed)
{
    receiver *r = ctx;
    if (receive_until(r, point) != 0 || fwrite(row, 1, len, r->out) != len) return -1;
    r->totals->done++;
    r->totals->failures += failed != 0;
    r->next = point + 1;
    lsa_progress_update(&r->progress, r->next, r->totals->failures);
    return 0;
}

static int receive_idle(void *ctx)
{
    receiver *r = ctx;
    return fflush(r->out) == 0 ? 0 : -1;
}

static int run_root(const lsa_model *m, const lsa_sweep_plan *plan, FILE *out,
                    const lsa_sweep_options *o, lsa_sweep_totals *totals, lsa_diag *d)
{
    receiver r = {plan, out, totals, {0}, NULL, 0, plan->first};
    r.capacity = COUNT_BYTES + plan->chunk * lsa_sweep_row_capacity(m);
    r.buffer = malloc(r.capacity);
    lsa_progress_start(&r.progress, o->progress, plan->first, plan->end);
    lsa_sweep_sink sink = {lsa_sweep_csv_sink(out).format, receive_row, receive_idle, &r};
    int rc = r.buffer ? lsa_sweep_pipeline(m, plan, o, &sink, d) : -1;
    if (rc == 0) rc = receive_until(&r, plan->end);
    if (rc == 0) rc = receive_idle(&r);
    lsa_progress_finish(&r.progress);
    free(r.buffer);
    return rc;
}

static int run_other(const lsa_model *m, const lsa_sweep_plan *plan, const lsa_sweep_options *o,
                     lsa_diag *d)
{
    sender s = {plan, {NULL, NULL}, {COUNT_BYTES, COUNT_BYTES}, 0, 0, {NULL, NULL}, 0};
    s.capacity = COUNT_BYTES + plan->chunk * lsa_sweep_row_capacity(m);
    s.buffer[0] = malloc(s.capacity);
    s.buffer[1] = malloc(s.capacity);
    lsa_sweep_sink sink = {lsa_sweep_csv_sink(NULL).format, send_row, send_idle, &s};
    int rc = s.buffer[0] && s.buffer[1] ? lsa_sweep_pipeline(m, plan, o, &sink, d) : -1;
    for (int k = 0; k < 2; k++) wait_for(&s.request[k], NULL);
    free(s.buffer[0]);
    free(s.buffer[1]);
    return rc;
}

int lsa_sweep_run_mpi(const lsa_model *m, size_t first, FILE *out, const lsa_sweep_options *o,
                      lsa_sweep_totals *totals, lsa_diag *d)
{
    lsa_sweep_plan plan = {first, o->end ? o->end : m->sweep.points, CHUNK, 0, 1};
    mpi->world(&plan.rank, &plan.ranks);
    size_t errors = d->errors;
    int rc = plan.rank == 0 ? run_root(m, &plan, out, o, totals, d) : run_other(m, &plan, o, d);
    if (rc != 0 && d->errors == errors)
        lsa_diag_error(d, (lsa_pos){0}, "%s",
                       plan.rank == 0 ? "writing the sweep's rows failed"
                                      : "sending the sweep's rows failed");
    return rc;
}
