/* sweep_mpi.c — the sweep on MPI ranks (sweep_mpi.h).  Chunk c of
 * CHUNK points belongs to rank c % N; each rank runs the pipeline
 * (sweep_loop.c) on its chunks.  The others send each finished chunk's
 * rows (formatted by their threads) to rank 0, whose writer puts them
 * between its own rows in grid order: the file is the one-process file,
 * byte for byte.  Only the calling thread calls MPI (MPI_THREAD_FUNNELED),
 * and every wait for a message sleeps between tests (no CPU spent in a
 * busy MPI wait).  The rows are the CSV's (lsa_sweep_csv_sink's format(),
 * which needs no context). */
#define _POSIX_C_SOURCE 200809L
#include <mpi.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "sweep/progress.h"
#include "sweep/sweep_mpi.h"
#include "sweep/sweep_point.h"

#define CHUNK 16        /* points per message (2 fill a thread's window), on every rank */
#define ROWS_TAG 1      /* a chunk's rows */
#define POLL_NS 500000L /* between tests of a pending message */
#define COUNT_BYTES sizeof(uint64_t) /* a message: its failures, then rows */

int lsa_mpi_start(int *rank, int *ranks, lsa_diag *d)
{
    int level;
    if (MPI_Init_thread(NULL, NULL, MPI_THREAD_FUNNELED, &level) != MPI_SUCCESS) {
        lsa_diag_error(d, (lsa_pos){0}, "MPI cannot be initialised");
        return -1;
    }
    MPI_Comm_rank(MPI_COMM_WORLD, rank);
    MPI_Comm_size(MPI_COMM_WORLD, ranks);
    return 0;
}

void lsa_mpi_stop(void)
{
    int started = 0, stopped = 0;
    MPI_Initialized(&started);
    MPI_Finalized(&stopped);
    if (started && !stopped) MPI_Finalize();
}

void lsa_mpi_abort(int code) { MPI_Abort(MPI_COMM_WORLD, code); }

int lsa_mpi_all(int ok)
{
    int all = 0;
    ok = ok != 0;
    MPI_Allreduce(&ok, &all, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
    return all;
}

void lsa_mpi_share(long long *value) { MPI_Bcast(value, 1, MPI_LONG_LONG, 0, MPI_COMM_WORLD); }

/* MPI_Wait, sleeping between tests. */
static void wait_for(MPI_Request *request, MPI_Status *status)
{
    const struct timespec pause = {0, POLL_NS};
    int done = 0;
    for (MPI_Test(request, &done, status); !done; MPI_Test(request, &done, status))
        nanosleep(&pause, NULL);
}

/* ---- ranks > 0: each chunk's rows to rank 0 ---- */

typedef struct sender {
    const lsa_sweep_plan *plan;
    char *buffer[2]; /* one being filled, one in flight */
    size_t length[2], capacity;
    uint64_t failures;
    MPI_Request request[2];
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
    MPI_Isend(b, (int)*n, MPI_BYTE, 0, ROWS_TAG, MPI_COMM_WORLD, &s->request[s->current]);
    s->current ^= 1;
    wait_for(&s->request[s->current], MPI_STATUS_IGNORE); /* the buffer to fill next */
    s->length[s->current] = COUNT_BYTES;
    s->failures = 0;
    return 0;
}

/* No row ready: let MPI progress the message in flight. */
static int send_idle(void *ctx)
{
    sender *s = ctx;
    int done;
    MPI_Test(&s->request[s->current ^ 1], &done, MPI_STATUS_IGNORE);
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
        int owner = (int)(r->next / chunk % (size_t)r->plan->ranks), got = 0;
        MPI_Request request;
        MPI_Status status;
        MPI_Irecv(r->buffer, (int)r->capacity, MPI_BYTE, owner, ROWS_TAG, MPI_COMM_WORLD, &request);
        wait_for(&request, &status);
        MPI_Get_count(&status, MPI_BYTE, &got);
        uint64_t failures;
        if (got < (int)COUNT_BYTES) return -1;
        memcpy(&failures, r->buffer, COUNT_BYTES);
        size_t len = (size_t)got - COUNT_BYTES;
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
    sender s = {
        plan, {NULL, NULL}, {COUNT_BYTES, COUNT_BYTES}, 0, 0, {MPI_REQUEST_NULL, MPI_REQUEST_NULL},
        0};
    s.capacity = COUNT_BYTES + plan->chunk * lsa_sweep_row_capacity(m);
    s.buffer[0] = malloc(s.capacity);
    s.buffer[1] = malloc(s.capacity);
    lsa_sweep_sink sink = {lsa_sweep_csv_sink(NULL).format, send_row, send_idle, &s};
    int rc = s.buffer[0] && s.buffer[1] ? lsa_sweep_pipeline(m, plan, o, &sink, d) : -1;
    for (int k = 0; k < 2; k++) wait_for(&s.request[k], MPI_STATUS_IGNORE);
    free(s.buffer[0]);
    free(s.buffer[1]);
    return rc;
}

int lsa_sweep_run_mpi(const lsa_model *m, size_t first, FILE *out, const lsa_sweep_options *o,
                      lsa_sweep_totals *totals, lsa_diag *d)
{
    lsa_sweep_plan plan = {first, o->end ? o->end : m->sweep.points, CHUNK, 0, 1};
    MPI_Comm_rank(MPI_COMM_WORLD, &plan.rank);
    MPI_Comm_size(MPI_COMM_WORLD, &plan.ranks);
    size_t errors = d->errors;
    int rc = plan.rank == 0 ? run_root(m, &plan, out, o, totals, d) : run_other(m, &plan, o, d);
    if (rc != 0 && d->errors == errors)
        lsa_diag_error(d, (lsa_pos){0}, "%s",
                       plan.rank == 0 ? "writing the sweep's rows failed"
                                      : "sending the sweep's rows failed");
    return rc;
}
