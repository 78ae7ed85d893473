/* isolate.c — the worker processes of --isolate (isolate.h). */
#define _GNU_SOURCE
#include <errno.h>
#include <math.h>
#include <poll.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "solver/report.h"
#include "sweep/isolate.h"

typedef struct worker {
    pid_t pid; /* 0: none (not yet forked, or dead and reaped) */
    int fd;    /* the parent's end of its socket               */
    int busy;
    size_t job;
    double deadline; /* CLOCK_MONOTONIC seconds                      */
} worker;

struct lsa_pool {
    lsa_isolated_work work;
    worker *workers;
    int count;
    double timeout;
    void *scratch; /* the workers' reply buffer (a copy each)      */
};

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

/* ---- in a worker ---- */

/* Dies with the parent (a worker looping in a plugin must not outlive
 * it); a crash ends it (whatever handlers the parent had installed) and
 * leaves no core file. */
static void become_worker(pid_t parent)
{
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (getppid() != parent) _exit(0);
    static const int crashes[] = {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT, SIGPIPE};
    for (size_t k = 0; k < sizeof crashes / sizeof *crashes; k++) signal(crashes[k], SIG_DFL);
    struct rlimit no_core = {0, 0};
    setrlimit(RLIMIT_CORE, &no_core);
}

static _Noreturn void worker_main(const lsa_isolated_work *work, int fd, void *reply)
{
    size_t job;
    while (recv(fd, &job, sizeof job, 0) == (ssize_t)sizeof job) {
        memset(reply, 0, work->reply_size);
        work->run(work->ctx, job, reply);
        fflush(NULL);
        if (send(fd, reply, work->reply_size, MSG_NOSIGNAL) != (ssize_t)work->reply_size) break;
    }
    _exit(0); /* not exit: the parent's atexit handlers and stdio are not ours */
}

/* ---- in the parent ---- */

static int spawn(lsa_pool *p, worker *w)
{
    int sv[2];
    if (socketpair(AF_UNIX, SOCK_SEQPACKET | SOCK_CLOEXEC, 0, sv) != 0) return -1;
    /* the worker's copies of stdio buffers must be empty: a plugin calling
     * exit() there flushes them */
    fflush(NULL);
    pid_t parent = getpid(), pid = fork();
    if (pid < 0) {
        close(sv[0]);
        close(sv[1]);
        return -1;
    }
    if (pid == 0) {
        close(sv[0]);
        for (int k = 0; k < p->count; k++) /* other workers' sockets: their EOF is ours to see */
            if (p->workers[k].pid > 0) close(p->workers[k].fd);
        become_worker(parent);
        worker_main(&p->work, sv[1], p->scratch);
    }
    close(sv[1]);
    *w = (worker){pid, sv[0], 0, 0, 0};
    return 0;
}

static void describe_status(int status, char *why, size_t size)
{
    if (WIFSIGNALED(status))
        snprintf(why, size, "was killed by signal %d (%s)", WTERMSIG(status),
                 strsignal(WTERMSIG(status)));
    else if (WIFEXITED(status))
        snprintf(why, size, "exited with status %d (a plugin called exit)", WEXITSTATUS(status));
    else
        snprintf(why, size, "ended");
}

static pid_t wait_for(pid_t pid, int *status, int options)
{
    pid_t got;
    while ((got = waitpid(pid, status, options)) < 0 && errno == EINTR) continue;
    return got;
}

/* Reaps w's process: it is given 0.2 s to end by itself (it closed its
 * socket, so it is ending or misbehaving), then killed.  Its end goes
 * into why. */
static void reap(worker *w, char *why, size_t size)
{
    int status = 0;
    pid_t got = 0;
    for (int k = 0; k < 200 && (got = wait_for(w->pid, &status, WNOHANG)) == 0; k++)
        nanosleep(&(struct timespec){0, 1000000}, NULL);
    if (got == 0) {
        kill(w->pid, SIGKILL);
        got = wait_for(w->pid, &status, 0);
    }
    if (why) {
        if (got == w->pid)
            describe_status(status, why, size);
        else
            snprintf(why, size, "lost");
    }
    close(w->fd);
    *w = (worker){0, -1, 0, 0, 0};
}

static void kill_and_reap(worker *w)
{
    kill(w->pid, SIGKILL);
    int status;
    wait_for(w->pid, &status, 0);
    close(w->fd);
    *w = (worker){0, -1, 0, 0, 0};
}

lsa_pool *lsa_pool_new(const lsa_isolated_work *work, int workers, double timeout)
{
    lsa_pool *p = calloc(1, sizeof *p);
    if (!p) return NULL;
    p->work = *work;
    p->count = workers > 0 ? workers : 1;
    p->timeout = timeout;
    p->workers = calloc((size_t)p->count, sizeof *p->workers);
    p->scratch = malloc(work->reply_size ? work->reply_size : 1);
    if (!p->workers || !p->scratch) {
        lsa_pool_free(p);
        return NULL;
    }
    for (int k = 0; k < p->count; k++) p->workers[k].fd = -1;
    return p;
}

int lsa_pool_idle(const lsa_pool *p)
{
    int idle = 0;
    for (int k = 0; k < p->count; k++) idle += !p->workers[k].busy;
    return idle;
}

int lsa_pool_submit(lsa_pool *p, size_t job)
{
    worker *w = NULL;
    for (int k = 0; k < p->count && !w; k++)
        if (!p->workers[k].busy) w = &p->workers[k];
    if (!w) {
        errno = EBUSY;
        return -1;
    }
    /* a worker that died while idle is replaced: a second try */
    for (int attempt = 0; attempt < 2; attempt++) {
        if (w->pid == 0 && spawn(p, w) != 0) return -1;
        if (send(w->fd, &job, sizeof job, MSG_NOSIGNAL) == (ssize_t)sizeof job) {
            w->busy = 1;
            w->job = job;
            w->deadline = now() + p->timeout;
            return 0;
        }
        reap(w, NULL, 0);
    }
    return -1;
}

/* w's reply, or why there is none. 1 when its job has ended. */
static int receive(lsa_pool *p, worker *w, void *reply, char *failure, size_t size)
{
    ssize_t got = recv(w->fd, reply, p->work.reply_size, MSG_DONTWAIT | MSG_TRUNC);
    if (got < 0 && (errno == EAGAIN || errno == EINTR)) return 0;
    w->busy = 0;
    if (got == (ssize_t)p->work.reply_size) {
        failure[0] = '\0';
        return 1;
    }
    char end[160];
    int sent_garbage = got > 0;
    reap(w, end, sizeof end);
    snprintf(failure, size,
             sent_garbage ? "the worker process sent a malformed reply and %s"
                          : "the worker process %s",
             end);
    return 1;
}

/* The busy worker whose deadline comes first, or NULL. */
static worker *next_deadline(lsa_pool *p)
{
    worker *first = NULL;
    for (int k = 0; k < p->count; k++) {
        worker *w = &p->workers[k];
        if (w->busy && (!first || w->deadline < first->deadline)) first = w;
    }
    return first;
}

static int expire(lsa_pool *p, worker *w, size_t *job, char *failure, size_t size)
{
    *job = w->job;
    kill_and_reap(w);
    snprintf(failure, size,
             "no result within the time limit of %g s (--point-timeout): the "
             "worker process was killed",
             p->timeout);
    return 1;
}

int lsa_pool_wait(lsa_pool *p, size_t *job, void *reply, char *failure, size_t size)
{
    struct pollfd *fds = calloc((size_t)p->count, sizeof *fds);
    int *which = calloc((size_t)p->count, sizeof *which);
    int rc = fds && which ? 0 : -1;
    while (rc == 0) {
        worker *soonest = next_deadline(p);
        if (!soonest) break;
        nfds_t n = 0;
        for (int k = 0; k < p->count; k++)
            if (p->workers[k].busy) {
                fds[n] = (struct pollfd){p->workers[k].fd, POLLIN, 0};
                which[n++] = k;
            }
        double left = soonest->deadline - now();
        int ms = left <= 0 ? 0 : left > 3.6e6 ? 3600000 : (int)ceil(left * 1e3);
        int ready = poll(fds, n, ms);
        if (ready < 0 && errno != EINTR) rc = -1;
        for (nfds_t i = 0; ready > 0 && i < n && rc == 0; i++) {
            worker *w = &p->workers[which[i]];
            size_t its_job = w->job;
            if (fds[i].revents && receive(p, w, reply, failure, size)) {
                *job = its_job;
                rc = 1;
            }
        }
        if (rc == 0 && soonest->deadline <= now()) /* even while others keep replying */
            rc = expire(p, soonest, job, failure, size);
    }
    free(fds);
    free(which);
    return rc;
}

void lsa_pool_free(lsa_pool *p)
{
    if (!p) return;
    for (int k = 0; p->workers && k < p->count; k++) {
        worker *w = &p->workers[k];
        if (w->pid > 0 && w->busy)
            kill_and_reap(w);
        else if (w->pid > 0) { /* an idle worker ends at the end of its socket */
            shutdown(w->fd, SHUT_RDWR);
            reap(w, NULL, 0);
        }
    }
    free(p->workers);
    free(p->scratch);
    free(p);
}

void lsa_result_plugin_failed(lsa_result *r, const char *failure)
{
    lsa_result_reset(r);
    lsa_result_status(r, LAMSA_STATUS_PLUGIN_FAILED, "%s", failure);
}
