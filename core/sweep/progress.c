/* progress.c — see progress.h. */
#define _POSIX_C_SOURCE 200809L
#include "sweep/progress.h"

#include <stdio.h>
#include <time.h>

#define PRINT_INTERVAL 0.2 /* s between lines */

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

void lsa_progress_start(lsa_progress *p, int on, size_t first, size_t total)
{
    *p = (lsa_progress){on, first, total, now(), 0.0};
}

static void format_duration(char *buf, size_t n, double s)
{
    if (s < 0 || s != s)
        snprintf(buf, n, "?");
    else if (s < 120)
        snprintf(buf, n, "%.0f s", s);
    else if (s < 7200)
        snprintf(buf, n, "%.0f min", s / 60);
    else
        snprintf(buf, n, "%.1f h", s / 3600);
}

void lsa_progress_update(lsa_progress *p, size_t done, size_t failures)
{
    if (!p->on) return;
    double t = now();
    if (t - p->last_print < PRINT_INTERVAL && done < p->total) return;
    p->last_print = t;
    double rate = (double)(done - p->first) / (t - p->started);
    char eta[32];
    format_duration(eta, sizeof eta, rate > 0 ? (double)(p->total - done) / rate : -1);
    fprintf(stderr, "\r\033[Ksweep: %zu/%zu (%.1f%%), %.0f points/s, ETA %s, %zu failed", done,
            p->total, 100.0 * (double)done / (double)p->total, rate, eta, failures);
    fflush(stderr);
}

void lsa_progress_finish(lsa_progress *p)
{
    if (p->on) fputc('\n', stderr);
}
