/* test_pool.c — the worker pool of --isolate (core/sweep/isolate.c): a job
 * that crashes, exits, hangs or closes its socket ends as a failure saying
 * so, its worker is replaced, the other jobs' replies arrive, and freeing
 * the pool leaves no child process and no open descriptor; a worker's
 * messages (lsa_diag_pack) arrive with their severities. */
#define _GNU_SOURCE
#include <dirent.h>
#include <errno.h>
#include <setjmp.h>
#include <signal.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmocka.h>

#include "base/diag.h"
#include "sweep/isolate.h"

enum { GOOD, SEGFAULT, EXIT, HANG, CLOSE_AND_HANG, KINDS };

typedef struct reply {
    size_t job;
    double twice;
} reply;

static void spin(void)
{
    for (volatile unsigned long n = 0;; n++) continue;
}

/* Job j does kind j % KINDS. */
static void run_job(void *ctx, size_t job, void *out)
{
    (void)ctx;
    switch (job % KINDS) {
    case SEGFAULT: raise(SIGSEGV); break;
    case EXIT: exit(7);
    case HANG: spin(); break;
    case CLOSE_AND_HANG: /* its socket too: the parent sees the end, not a death */
        for (int fd = 3; fd < 1024; fd++) close(fd);
        spin();
        break;
    default: break;
    }
    *(reply *)out = (reply){job, 2.0 * (double)job};
}

static int open_fds(void)
{
    DIR *d = opendir("/proc/self/fd");
    int n = 0;
    for (struct dirent *e; d && (e = readdir(d));) n += e->d_name[0] != '.';
    if (d) closedir(d);
    return n;
}

static void every_failure_is_reported_and_nothing_leaks(void **state)
{
    (void)state;
    int fds_before = open_fds();
    lsa_isolated_work work = {run_job, NULL, sizeof(reply)};
    lsa_pool *pool = lsa_pool_new(&work, 2, 1.0);
    assert_non_null(pool);
    size_t next = 0, ended = 0;
    char failures[2 * KINDS][256];
    int seen[2 * KINDS] = {0};
    while (ended < 2 * KINDS) {
        while (next < 2 * KINDS && lsa_pool_idle(pool) > 0)
            assert_int_equal(lsa_pool_submit(pool, next++), 0);
        size_t job = 99;
        reply r = {0, 0};
        char failure[256];
        assert_int_equal(lsa_pool_wait(pool, &job, &r, failure, sizeof failure), 1);
        assert_true(job < 2 * KINDS);
        assert_false(seen[job]);
        seen[job] = 1;
        snprintf(failures[job], sizeof failures[job], "%s", failure);
        if (job % KINDS == GOOD) {
            assert_string_equal(failure, "");
            assert_int_equal(r.job, job);
            assert_true(r.twice == 2.0 * (double)job);
        }
        ended++;
    }
    size_t job;
    char failure[256];
    reply r;
    assert_int_equal(lsa_pool_wait(pool, &job, &r, failure, sizeof failure), 0); /* none left */
    for (size_t k = 0; k < 2; k++) {
        size_t base = k * KINDS;
        assert_non_null(strstr(failures[base + SEGFAULT], "killed by signal 11"));
        assert_non_null(strstr(failures[base + EXIT], "exited with status 7"));
        assert_non_null(strstr(failures[base + HANG], "time limit of 1 s"));
        assert_non_null(strstr(failures[base + CLOSE_AND_HANG], "was killed by signal 9"));
    }
    lsa_pool_free(pool);
    assert_int_equal(waitpid(-1, NULL, WNOHANG), -1); /* no child left, not even a zombie */
    assert_int_equal(errno, ECHILD);
    assert_int_equal(open_fds(), fds_before);
}

static void busy_workers_are_killed_at_free(void **state)
{
    (void)state;
    lsa_isolated_work work = {run_job, NULL, sizeof(reply)};
    lsa_pool *pool = lsa_pool_new(&work, 2, 3600.0);
    assert_non_null(pool);
    assert_int_equal(lsa_pool_submit(pool, HANG), 0);
    assert_int_equal(lsa_pool_submit(pool, GOOD), 0);
    assert_int_equal(lsa_pool_idle(pool), 0);
    assert_int_equal(lsa_pool_submit(pool, GOOD), -1); /* no idle worker */
    lsa_pool_free(pool);                               /* does not wait for the hour */
    assert_int_equal(waitpid(-1, NULL, WNOHANG), -1);
}

/* The messages a worker reports (core/sweep/isolated_run.c): a warning
 * whose text reads like an error, errors with and without a position. */
static void report_messages(lsa_diag *d)
{
    lsa_diag_error(d, (lsa_pos){"m.yaml", 3, 4}, "spring: bad");
    lsa_diag_warning(d, (lsa_pos){0}, "x: error: quoted");
    lsa_diag_warning(d, (lsa_pos){"dir/m.yaml", 2, 0}, "error: in the text");
    lsa_diag_error(d, (lsa_pos){0}, "plain");
}

typedef struct message_reply {
    char packed[512];
} message_reply;

static void run_reporting_job(void *ctx, size_t job, void *out)
{
    (void)ctx;
    (void)job;
    lsa_diag d;
    lsa_diag_init(&d);
    report_messages(&d);
    lsa_diag_pack(&d, ((message_reply *)out)->packed, sizeof((message_reply *)out)->packed);
    lsa_diag_free(&d);
}

/* A worker's messages reach the parent with their severities: a warning
 * stays a warning whatever its text says, and every message reads as the
 * worker wrote it. */
static void worker_messages_keep_their_severity(void **state)
{
    (void)state;
    lsa_isolated_work work = {run_reporting_job, NULL, sizeof(message_reply)};
    lsa_pool *pool = lsa_pool_new(&work, 1, 10.0);
    assert_non_null(pool);
    assert_int_equal(lsa_pool_submit(pool, 0), 0);
    size_t job = 99;
    message_reply r;
    char failure[256];
    assert_int_equal(lsa_pool_wait(pool, &job, &r, failure, sizeof failure), 1);
    assert_string_equal(failure, "");
    lsa_pool_free(pool);
    lsa_diag sent, got;
    lsa_diag_init(&sent);
    lsa_diag_init(&got);
    report_messages(&sent);
    lsa_diag_unpack(&got, r.packed, sizeof r.packed);
    assert_int_equal(got.count, 4);
    assert_int_equal(got.errors, 2);
    static const lsa_severity severity[] = {LSA_SEVERITY_ERROR, LSA_SEVERITY_WARNING,
                                            LSA_SEVERITY_WARNING, LSA_SEVERITY_ERROR};
    static const char *const text[] = {"spring: bad", "x: error: quoted", "error: in the text",
                                       "plain"};
    for (size_t i = 0; i < got.count; i++) {
        assert_string_equal(got.messages[i], sent.messages[i]);
        assert_int_equal(got.severity[i], severity[i]);
        assert_string_equal(lsa_diag_text(&got, i), text[i]);
    }
    assert_string_equal(got.messages[2], "dir/m.yaml:2: warning: error: in the text");
    lsa_diag_free(&sent);
    lsa_diag_free(&got);
}

/* A reply too small for every message keeps the whole ones that fit. */
static void packed_messages_that_do_not_fit_are_left_out(void **state)
{
    (void)state;
    lsa_diag sent, got;
    lsa_diag_init(&sent);
    lsa_diag_init(&got);
    report_messages(&sent);
    char packed[40]; /* "e" "m.yaml:3:4: " "spring: bad": 26 bytes with the ends */
    lsa_diag_pack(&sent, packed, sizeof packed);
    lsa_diag_unpack(&got, packed, sizeof packed);
    assert_int_equal(got.count, 1);
    assert_string_equal(got.messages[0], "m.yaml:3:4: error: spring: bad");
    lsa_diag_pack(&sent, packed, 1);
    lsa_diag_unpack(&got, packed, 1);
    assert_int_equal(got.count, 1);
    lsa_diag_free(&sent);
    lsa_diag_free(&got);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(worker_messages_keep_their_severity),
        cmocka_unit_test(packed_messages_that_do_not_fit_are_left_out),
        cmocka_unit_test(every_failure_is_reported_and_nothing_leaks),
        cmocka_unit_test(busy_workers_are_killed_at_free),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
