/* host_test.c — see host_test.h. */
#define _DEFAULT_SOURCE /* mkdtemp */
#include "host_test.h"

#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

void print_diag(const lsa_diag *d)
{
    print_message("%zu message(s), %zu error(s):\n", d->count, d->errors);
    for (size_t i = 0; i < d->count; i++) print_message("  [%zu] %s\n", i, d->messages[i]);
}

const char *find_message(const lsa_diag *d, const char *file, const char *severity,
                         const char *const *parts, size_t nparts)
{
    char prefix[4096];
    snprintf(prefix, sizeof prefix, "%s: %s: ", file, severity);
    for (size_t i = 0; i < d->count; i++) {
        const char *m = d->messages[i];
        if (strncmp(m, prefix, strlen(prefix)) != 0) continue;
        size_t k = 0;
        while (k < nparts && (!parts[k] || strstr(m + strlen(prefix), parts[k]))) k++;
        if (k == nparts) return m;
    }
    return NULL;
}

void expect_message_(const lsa_diag *d, const char *file, const char *severity,
                     const char *const *parts, size_t nparts, const char *src, int line)
{
    if (find_message(d, file, severity, parts, nparts)) return;
    print_diag(d);
    print_error("%s:%d: no message \"%s: %s: ...\" containing:\n", src, line, file, severity);
    for (size_t k = 0; k < nparts; k++)
        if (parts[k]) print_error("    \"%s\"\n", parts[k]);
    fail();
}

void expect_counts(const lsa_diag *d, size_t messages, size_t errors)
{
    if (d->count == messages && d->errors == errors) return;
    print_diag(d);
    fail_msg("expected exactly %zu message(s), %zu of them error(s)", messages, errors);
}

void expect_no_message_with(const lsa_diag *d, const char *text)
{
    for (size_t i = 0; i < d->count; i++)
        if (strstr(d->messages[i], text)) {
            print_diag(d);
            fail_msg("message [%zu] mentions \"%s\"", i, text);
        }
}

const char *join(const char *dir, const char *name)
{
    static char ring[8][4096];
    static unsigned next;
    char *buf = ring[next++ % 8];
    snprintf(buf, sizeof ring[0], "%s/%s", dir, name);
    return buf;
}

char *scratch_dir(const char *parent, const char *tag)
{
    char templ[4096];
    snprintf(templ, sizeof templ, "%s/%s.XXXXXX", parent, tag);
    char *dir = mkdtemp(templ);
    if (!dir) fail_msg("mkdtemp(%s) failed", templ);
    char *copy = strdup(dir);
    assert_non_null(copy);
    return copy;
}

void remove_scratch_dir(char *dir)
{
    DIR *d = opendir(dir);
    if (d) {
        for (struct dirent *e; (e = readdir(d));) {
            if (strcmp(e->d_name, ".") == 0 || strcmp(e->d_name, "..") == 0) continue;
            unlink(join(dir, e->d_name));
        }
        closedir(d);
    }
    rmdir(dir);
    free(dir);
}

lsa_registry *open_one(const char *dir, lsa_diag *d)
{
    const char *dirs[1] = {dir};
    lsa_registry *r = lsa_registry_open(dirs, 1, d);
    assert_non_null(r);
    return r;
}
