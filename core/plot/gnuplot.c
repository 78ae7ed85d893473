/* gnuplot.c — running gnuplot on a script and committing its outputs; see
 * plot.h.  gnuplot is found on PATH and started without a shell. */
#define _DEFAULT_SOURCE
#include <errno.h>
#include <fcntl.h>
#include <spawn.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "output/atomic_file.h"
#include "plot/plot.h"

extern char **environ;

static char *path_of(const char *dir, const char *stem, const char *ext)
{
    size_t n = strlen(dir) + strlen(stem) + strlen(ext) + 4;
    char *p = malloc(n);
    if (p) snprintf(p, n, "%s/%s.%s", dir, stem, ext);
    return p;
}

/* "fmt='png'; out='DIR/.tmp-STEM.png.XXXXXX'" with quotes doubled. */
static char *assignments(const char *fmt, const char *out)
{
    char *text = NULL;
    size_t len = 0;
    FILE *f = open_memstream(&text, &len);
    if (!f) return NULL;
    fputs("fmt = ", f);
    lsa_gp_quote(f, fmt);
    fputs("; out = ", f);
    lsa_gp_quote(f, out);
    if (fclose(f) != 0) {
        free(text);
        return NULL;
    }
    return text;
}

/* Runs `gnuplot -e ASSIGNMENTS SCRIPT` with stdin from /dev/null. */
static int run_gnuplot(const char *script, const char *fmt, const char *out, lsa_text *err)
{
    char *e = assignments(fmt, out);
    if (!e) {
        lsa_text_addf(err, "out of memory");
        return LSA_PLOT_INTERNAL;
    }
    char *argv[] = {"gnuplot", "-e", e, (char *)script, NULL};
    posix_spawn_file_actions_t actions;
    pid_t pid;
    int rc = LSA_PLOT_INTERNAL, spawned = -1;
    if (posix_spawn_file_actions_init(&actions) == 0) {
        if (posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0) == 0)
            spawned = posix_spawnp(&pid, "gnuplot", &actions, NULL, argv, environ);
        posix_spawn_file_actions_destroy(&actions);
    }
    if (spawned == ENOENT)
        lsa_text_addf(err, "lamsa plot needs gnuplot: apt-get install gnuplot-nox");
    else if (spawned != 0)
        lsa_text_addf(err, "cannot run gnuplot: %s", strerror(spawned > 0 ? spawned : errno));
    else {
        int status;
        pid_t w;
        while ((w = waitpid(pid, &status, 0)) < 0 && errno == EINTR) continue;
        struct stat st;
        if (w < 0)
            lsa_text_addf(err, "waiting for gnuplot: %s", strerror(errno));
        else if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
            lsa_text_addf(err, "gnuplot failed on %s (%s %d)", script,
                          WIFEXITED(status) ? "exit status" : "signal",
                          WIFEXITED(status) ? WEXITSTATUS(status) : WTERMSIG(status));
        else if (stat(out, &st) != 0 || st.st_size == 0)
            lsa_text_addf(err, "gnuplot wrote no %s output for %s", fmt, script);
        else
            rc = LSA_PLOT_OK;
    }
    free(e);
    return rc;
}

/* Writes the text into the new file fd and closes it; 0, or -1 with
 * errno set. */
static int write_all(int fd, const char *text, size_t len)
{
    FILE *f = fdopen(fd, "w");
    if (!f) {
        close(fd);
        return -1;
    }
    int bad = fwrite(text, 1, len, f) != len;
    bad = bad || fflush(f) != 0 || fsync(fileno(f)) != 0;
    int e = errno;
    if (fclose(f) != 0 && !bad) return -1;
    errno = e;
    return bad ? -1 : 0;
}

/* The script's temporary (k = 0) with the script in it, or an output's
 * (created empty: gnuplot writes it); both unique, beside their final
 * names (lsa_temp_beside).  0, or -1 with a message. */
static int make_temporary(const char *final, char **tmp, const char *script, size_t len,
                          int is_script, lsa_text *err)
{
    int fd = lsa_temp_beside(final, tmp);
    int rc = fd < 0 ? -1 : is_script ? write_all(fd, script, len) : close(fd);
    if (rc != 0) lsa_text_addf(err, "cannot write '%s': %s", final, strerror(errno));
    return rc;
}

int lsa_gnuplot_render(const char *dir, const char *stem, const char *script, size_t len, int png,
                       int svg, FILE *listing, lsa_text *err)
{
    const char *formats[2];
    size_t nf = 0;
    if (png) formats[nf++] = "png";
    if (svg) formats[nf++] = "svg";
    /* [0] the script, then one output per format; temporaries and finals */
    char *tmp[3] = {0}, *final[3] = {0};
    size_t n = nf + 1;
    int rc = LSA_PLOT_OK;
    for (size_t k = 0; k < n; k++) {
        final[k] = path_of(dir, stem, k == 0 ? "gp" : formats[k - 1]);
        if (!final[k]) rc = LSA_PLOT_INTERNAL;
    }
    if (rc != LSA_PLOT_OK) lsa_text_addf(err, "out of memory");
    for (size_t k = 0; k < n && rc == LSA_PLOT_OK; k++)
        if (make_temporary(final[k], &tmp[k], script, len, k == 0, err) != 0)
            rc = LSA_PLOT_INTERNAL;
    for (size_t k = 1; k < n && rc == LSA_PLOT_OK; k++)
        rc = run_gnuplot(tmp[0], formats[k - 1], tmp[k], err);
    /* outputs first, the script last: a script in place means its figures are */
    for (size_t k = n; k-- > 0 && rc == LSA_PLOT_OK;)
        if (rename(tmp[k], final[k]) != 0) {
            lsa_text_addf(err, "cannot rename '%s' to '%s': %s", tmp[k], final[k], strerror(errno));
            rc = LSA_PLOT_INTERNAL;
        }
    for (size_t k = 0; k < n; k++) {
        if (rc != LSA_PLOT_OK && tmp[k]) unlink(tmp[k]);
        if (rc == LSA_PLOT_OK) fprintf(listing, "%s\n", final[k]);
        free(tmp[k]);
        free(final[k]);
    }
    return rc;
}
