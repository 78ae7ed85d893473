/* stdout_stream.c — lamsa's own standard output, apart from descriptor 1
 * (which plugins may write to); see cli_common.h. */
#define _GNU_SOURCE
#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/types.h>
#include <unistd.h>

#include "cli/cli_common.h"

static FILE *stream;
static int real_fd = -1; /* the real standard output; -1: it was closed */
static int first_errno;  /* why the first failed write failed           */
static pid_t owner;      /* the process that claimed it (not a worker)  */

static ssize_t write_real(void *cookie, const char *buf, size_t size)
{
    (void)cookie;
    for (size_t done = 0; done < size;) {
        ssize_t n = real_fd >= 0 ? write(real_fd, buf + done, size - done) : (errno = EBADF, -1);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) {
            if (!first_errno) first_errno = n < 0 ? errno : EIO;
            return 0; /* fopencookie: 0 is an error */
        }
        done += (size_t)n;
    }
    return (ssize_t)size;
}

static int close_real(void *cookie)
{
    (void)cookie;
    int rc = real_fd >= 0 ? close(real_fd) : 0;
    if (rc != 0 && !first_errno) first_errno = errno;
    real_fd = -1;
    return rc;
}

/* atexit: the final flush, and the verdict on every write. */
static void check_at_exit(void)
{
    if (!stream || getpid() != owner) return;
    int bad = fflush(stream) != 0 || ferror(stream);
    bad |= fclose(stream) != 0;
    stream = NULL;
    if (!bad) return;
    fprintf(stderr, "lamsa: cannot write standard output: %s\n",
            strerror(first_errno ? first_errno : EIO));
    _exit(LSA_EXIT_INTERNAL);
}

void lsa_cli_stdout_claim(void)
{
    owner = getpid();
    real_fd = fcntl(STDOUT_FILENO, F_DUPFD_CLOEXEC, 3);
    if (dup2(STDERR_FILENO, STDOUT_FILENO) < 0) { /* no stderr either: discard */
        int null_fd = open("/dev/null", O_WRONLY);
        if (null_fd > STDOUT_FILENO) {
            dup2(null_fd, STDOUT_FILENO);
            close(null_fd);
        }
    }
    setvbuf(stdout, NULL, _IOLBF, 0); /* a plugin's lines interleave with lamsa's messages */
    stream = fopencookie(NULL, "w", (cookie_io_functions_t){NULL, write_real, NULL, close_real});
    if (!stream) {
        fputs("lamsa: out of memory\n", stderr);
        exit(LSA_EXIT_INTERNAL);
    }
    if (real_fd >= 0 && isatty(real_fd)) setvbuf(stream, NULL, _IOLBF, 0);
    atexit(check_at_exit);
}

FILE *lsa_cli_stdout(void) { return stream; }
