/* scaffold.c — `lamsa new-plugin` (scaffold.h): the templates for a kind,
 * their placeholders replaced, written beside `dir` and renamed into place
 * so that nothing is half-written. */
#define _DEFAULT_SOURCE
#include "scaffold/scaffold.h"

#include <dirent.h>
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "base/ident.h"
#include "base/names.h"
#include "scaffold/templates.h"

int lsa_scaffold_kind(const char *kind) { return (int)lsa_kind_of_name(kind); }

int lsa_scaffold_name_ok(const char *name) { return lsa_is_identifier(name) && strlen(name) <= 64; }

/* One file of the project: a template and where it goes ("%s": the name). */
typedef struct scaffold_file {
    const char *template_name; /* "%s": the kind */
    const char *path;          /* "%s": the component's name */
} scaffold_file;

static const scaffold_file project_files[] = {
    {"meson.build", "meson.build"},
    {"meson_options.txt", "meson_options.txt"},
    {"README.md", "README.md"},
    {"gitignore", ".gitignore"},
    {"my_%s.c", "%s.c"},
    {"my_%s.yaml", "%s.yaml"},
    {"harness.h", "tests/harness.h"},
    {"test_my_%s.c", "tests/test_%s.c"},
};

static const lsa_scaffold_template *find_template(const char *name)
{
    for (unsigned i = 0; i < lsa_scaffold_template_count; i++)
        if (strcmp(lsa_scaffold_templates[i].name, name) == 0) return &lsa_scaffold_templates[i];
    return NULL;
}

/* The template's text with every placeholder replaced: "my_component" and
 * "my_<kind>" by the name, "@KIND@" by the kind.  Malloc'd. */
static char *instantiate(const lsa_scaffold_template *t, const char *kind, const char *name)
{
    char kind_placeholder[16];
    snprintf(kind_placeholder, sizeof kind_placeholder, "my_%s", kind);
    const char *from[] = {"my_component", kind_placeholder, "@KIND@"};
    const char *to[] = {name, name, kind};
    /* A placeholder (≥ 6 bytes) becomes ≤ 64 bytes: at most 11 times longer. */
    char *out = malloc(t->size * 12 + 1), *o = out;
    if (!out) return NULL;
    for (const char *s = t->text; *s;) {
        size_t k = 0;
        while (k < 3 && strncmp(s, from[k], strlen(from[k])) != 0) k++;
        if (k < 3) {
            o = stpcpy(o, to[k]);
            s += strlen(from[k]);
        } else
            *o++ = *s++;
    }
    *o = '\0';
    return out;
}

/* out = "a/b", or -1 if that does not fit in size bytes. */
static int path_join(char *out, size_t size, const char *a, const char *b)
{
    int n = snprintf(out, size, "%s/%s", a, b);
    return n >= 0 && (size_t)n < size ? 0 : -1;
}

static int write_text(const char *path, const char *text)
{
    FILE *f = fopen(path, "w");
    if (!f) return -1;
    size_t n = strlen(text);
    int ok = fwrite(text, 1, n, f) == n;
    return fclose(f) == 0 && ok ? 0 : -1;
}

/* One file of the project, instantiated, under root (the staging
 * directory; messages name it under dir, where it will be).  0, -1 (cannot
 * write), or LSA_SCAFFOLD_INTERNAL (no such template, out of memory). */
static int write_file(const scaffold_file *file, const char *root, const char *dir,
                      const char *kind, const char *name, lsa_diag *d)
{
    char template_name[64], relative[128], path[4096];
    snprintf(template_name, sizeof template_name, file->template_name, kind);
    snprintf(relative, sizeof relative, file->path, name);
    const lsa_scaffold_template *t = find_template(template_name);
    char *text = t ? instantiate(t, kind, name) : NULL;
    if (!text) {
        lsa_diag_error(d, (lsa_pos){0}, "%s: %s", relative,
                       t ? "out of memory" : "template missing (lamsa built wrongly)");
        return LSA_SCAFFOLD_INTERNAL;
    }
    int rc = path_join(path, sizeof path, root, relative) == 0 ? write_text(path, text) : -1;
    if (rc != 0)
        lsa_diag_error(d, (lsa_pos){0}, "cannot write %s/%s: %s", dir, relative, strerror(errno));
    free(text);
    return rc;
}

/* Remove what a project put under root: its files, tests/; and root
 * itself if remove_root. */
static void remove_project(const char *root, const char *name, int remove_root)
{
    char path[4096], relative[128];
    for (size_t i = 0; i < sizeof project_files / sizeof project_files[0]; i++) {
        snprintf(relative, sizeof relative, project_files[i].path, name);
        if (path_join(path, sizeof path, root, relative) == 0) unlink(path);
    }
    if (path_join(path, sizeof path, root, "tests") == 0) rmdir(path);
    if (remove_root) rmdir(root);
}
/* Whether the directory at dir has no entries but . and .. */
static int directory_empty(const char *dir)
{
    DIR *dp = opendir(dir);
    if (!dp) return 0;
    const struct dirent *e;
    int empty = 1;
    while (empty && (e = readdir(dp)))
        empty = strcmp(e->d_name, ".") == 0 || strcmp(e->d_name, "..") == 0;
    closedir(dp);
    return empty;
}

/* 0 if dir is absent, 1 if it is an empty directory; else -1 with the
 * reason. */
static int check_target(const char *dir, lsa_diag *d)
{
    struct stat st;
    if (stat(dir, &st) != 0) {
        if (errno == ENOENT) return 0;
        lsa_diag_error(d, (lsa_pos){0}, "%s: %s", dir, strerror(errno));
        return -1;
    }
    if (S_ISDIR(st.st_mode) && directory_empty(dir)) return 1;
    lsa_diag_error(d, (lsa_pos){0},
                   "%s already exists and is not an empty directory; "
                   "choose another DIR",
                   dir);
    return -1;
}

static int write_project(const char *root, const char *dir, const char *kind, const char *name,
                         lsa_diag *d)
{
    char tests[4096];
    if (path_join(tests, sizeof tests, root, "tests") != 0 || mkdir(tests, 0777) != 0) {
        lsa_diag_error(d, (lsa_pos){0}, "cannot create %s/tests: %s", dir, strerror(errno));
        return -1;
    }
    for (size_t i = 0; i < sizeof project_files / sizeof project_files[0]; i++) {
        int rc = write_file(&project_files[i], root, dir, kind, name, d);
        if (rc != 0) return rc;
    }
    return 0;
}

/* Moves the project's top-level entries (its files outside tests/, and
 * tests/) from staging into the existing empty dir.  0, or -1 (what was
 * moved is removed again). */
static int move_into(const char *staging, const char *dir, const char *name, lsa_diag *d)
{
    char relative[128], from[4096], to[4096];
    size_t n = sizeof project_files / sizeof project_files[0];
    for (size_t i = 0; i <= n; i++) {
        if (i < n && strchr(project_files[i].path, '/'))
            continue; /* inside tests/, moved with it */
        if (i < n)
            snprintf(relative, sizeof relative, project_files[i].path, name);
        else
            snprintf(relative, sizeof relative, "tests");
        if (path_join(from, sizeof from, staging, relative) != 0 ||
            path_join(to, sizeof to, dir, relative) != 0 || rename(from, to) != 0) {
            lsa_diag_error(d, (lsa_pos){0}, "cannot create %s/%s: %s", dir, relative,
                           strerror(errno));
            remove_project(dir, name, 0);
            return -1;
        }
    }
    return 0;
}

/* dir without trailing slashes ("/" stays), in out; -1 if too long. */
static int normalise_dir(const char *dir, char *out, size_t size)
{
    size_t n = strlen(dir);
    while (n > 1 && dir[n - 1] == '/') n--;
    if (n == 0 || n >= size) return -1;
    memcpy(out, dir, n);
    out[n] = '\0';
    return 0;
}

int lsa_scaffold(const char *kind, const char *name, const char *dir_arg, lsa_diag *d)
{
    if (!lsa_scaffold_kind(kind)) {
        lsa_diag_error(d, (lsa_pos){0}, "unknown kind '%s': motor, spring, latch or load",
                       kind ? kind : "");
        return -1;
    }
    if (!lsa_scaffold_name_ok(name)) {
        lsa_diag_error(d, (lsa_pos){0},
                       "'%s' cannot name a component: use letters, digits "
                       "and _, not starting with a digit, at most 64",
                       name ? name : "");
        return -1;
    }
    char dir[3000], staging[4096];
    if (normalise_dir(dir_arg, dir, sizeof dir) != 0) {
        lsa_diag_error(d, (lsa_pos){0}, "'%s': not a usable directory name", dir_arg);
        return -1;
    }
    int exists = check_target(dir, d);
    if (exists < 0) return -1;
    /* A new dir is staged beside it and renamed into place; an existing
     * empty one (".", say) is staged inside it, the entries moved up. */
    snprintf(staging, sizeof staging, exists ? "%s/.new-XXXXXX" : "%s.new-XXXXXX", dir);
    mode_t mask = umask(0);
    umask(mask);
    if (!mkdtemp(staging) || chmod(staging, 0777 & ~mask) != 0) {
        lsa_diag_error(d, (lsa_pos){0}, "cannot create a directory %s %s: %s",
                       exists ? "in" : "beside", dir, strerror(errno));
        return -1;
    }
    int rc = write_project(staging, dir, kind, name, d);
    if (rc == 0 && (exists ? move_into(staging, dir, name, d) : rename(staging, dir)) != 0) {
        if (!exists) lsa_diag_error(d, (lsa_pos){0}, "cannot create %s: %s", dir, strerror(errno));
        rc = -1;
    }
    remove_project(staging, name, 1); /* empty after success */
    return rc;
}
