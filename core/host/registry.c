/* registry.c — plugin discovery, dlopen and descriptor validation.
 * See registry.h and docs/plugin-abi.md (the validation rules). */
#define _DEFAULT_SOURCE /* realpath, strdup, strtok_r */
#include "host/registry.h"
#include "host/trust.h"
#include "base/ident.h"

#include <dirent.h>
#include <errno.h>
#include <dlfcn.h>
#include <limits.h>
#include <math.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

typedef struct lsa_entry {
    const lamsa_component *desc;
    char *path;
} lsa_entry;

struct lsa_registry {
    void **handles;
    size_t nhandles;
    lsa_entry *entries;
    size_t count;
    size_t capacity;
    char **dirs; /* canonical directories searched so far */
    size_t ndirs;
    lsa_entry *rejected; /* desc unused; path + reason (rejected_reasons) */
    char **rejected_reasons;
    size_t nrejected;
    lsa_registry_options options;
};

/* Records a rejected file with its reason, and reports it to `diag` as a
 * warning (or an error) naming the file. */
static void reject(lsa_registry *r, lsa_diag *diag, int is_error, const char *path,
                   const char *format, ...) LAMSA_PRINTF(5, 6);
static void reject(lsa_registry *r, lsa_diag *diag, int is_error, const char *path,
                   const char *format, ...)
{
    char reason[1024];
    va_list ap;
    va_start(ap, format);
    vsnprintf(reason, sizeof reason, format, ap);
    va_end(ap);
    if (is_error)
        lsa_diag_error(diag, (lsa_pos){path, 0, 0}, "%s", reason);
    else
        lsa_diag_warning(diag, (lsa_pos){path, 0, 0}, "%s", reason);
    lsa_entry *grown = realloc(r->rejected, (r->nrejected + 1) * sizeof *grown);
    if (grown) r->rejected = grown;
    char **grown_reasons = realloc(r->rejected_reasons, (r->nrejected + 1) * sizeof *grown_reasons);
    if (grown_reasons) r->rejected_reasons = grown_reasons;
    if (!grown || !grown_reasons) return;
    char *p = strdup(path), *why = strdup(reason);
    if (!p || !why) {
        free(p);
        free(why);
        return;
    }
    r->rejected[r->nrejected] = (lsa_entry){NULL, p};
    r->rejected_reasons[r->nrejected++] = why;
}

/* The 1.0 descriptor ends after the `load` pointer: a plugin built against
 * 1.0 declares at least this size. */
#define DESCRIPTOR_V1_0_SIZE (offsetof(lamsa_component, load) + sizeof(void *))
#define PARAM_V1_0_SIZE (offsetof(lamsa_param, doc) + sizeof(char *))
/* Caps on what a descriptor declares, checked before anything is read
 * from its tables: a plugin that lies about a count must not make the
 * host read far past its data.  (The 1.0 lamsa_param is 48 bytes on LP64;
 * later minors append fields, never 4 KiB of them.) */
#define MAX_COMPONENTS_PER_FILE 1024u
#define MAX_PARAMS 1024
#define MAX_PARAM_SIZE 4096
#define STRINGIFY(x) #x
#define STRING_OF(x) STRINGIFY(x)

int lsa_role_accepts(lsa_role role, const lamsa_component *c)
{
    switch (role) {
    case LSA_ROLE_LOADING_MOTOR:
        return c->kind == LAMSA_KIND_MOTOR && (c->motor->roles & LAMSA_ROLE_LOADING);
    case LSA_ROLE_UNLATCHING_MOTOR:
        return c->kind == LAMSA_KIND_MOTOR && (c->motor->roles & LAMSA_ROLE_UNLATCHING);
    case LSA_ROLE_SPRING: return c->kind == LAMSA_KIND_SPRING;
    case LSA_ROLE_LATCH: return c->kind == LAMSA_KIND_LATCH;
    case LSA_ROLE_LOAD: return c->kind == LAMSA_KIND_LOAD;
    default: return 0;
    }
}

const lamsa_param *lsa_param_at(const lamsa_component *c, uint32_t i)
{
    return (const lamsa_param *)(const void *)((const char *)c->params + (size_t)i * c->param_size);
}

int lsa_param_index(const lamsa_component *c, const char *name)
{
    for (uint32_t i = 0; i < c->param_count; i++)
        if (strcmp(lsa_param_at(c, i)->name, name) == 0) return (int)i;
    return -1;
}

/* ---- validation (docs/plugin-abi.md, "What the host checks") ---- */

/* Exactly the table of the descriptor's kind is set (plugin.h). */
static int other_tables_set(const lamsa_component *c)
{
    int n = (c->motor != NULL) + (c->spring != NULL) + (c->latch != NULL) + (c->load != NULL);
    return n > 1;
}

/* Checks the kind-specific table; returns a problem description or NULL. */
static const char *kind_problem(const lamsa_component *c)
{
    if (other_tables_set(c)) return "tables of more than one kind are set";
    switch (c->kind) {
    case LAMSA_KIND_MOTOR:
        if (!c->motor) return "kind motor but no motor table";
        if (c->motor->struct_size < sizeof(lamsa_motor_api)) return "motor table too short";
        if (!c->motor->force || !c->motor->range) return "motor table lacks force or range";
        if (!(c->motor->roles & (LAMSA_ROLE_LOADING | LAMSA_ROLE_UNLATCHING)))
            return "motor declares neither loading nor unlatching role";
        return NULL;
    case LAMSA_KIND_SPRING:
        if (!c->spring) return "kind spring but no spring table";
        if (c->spring->struct_size < sizeof(lamsa_spring_api)) return "spring table too short";
        if (!c->spring->force || !c->spring->mass || !c->spring->range)
            return "spring table lacks force, mass or range";
        return NULL;
    case LAMSA_KIND_LATCH:
        if (!c->latch) return "kind latch but no latch table";
        if (c->latch->struct_size < offsetof(lamsa_latch_api, position_at_rise))
            return "latch table too short";
        if (!c->latch->geometry || !c->latch->properties)
            return "latch table lacks geometry or properties";
        return NULL;
    case LAMSA_KIND_LOAD:
        if (!c->load) return "kind load but no load table";
        if (c->load->struct_size < offsetof(lamsa_load_api, geometric_force))
            return "load table too short";
        if (!c->load->effective_mass || !c->load->ema)
            return "load table lacks effective_mass or ema";
        return NULL;
    default: return "unknown component kind";
    }
}

#define KNOWN_PARAM_FLAGS                                                                          \
    (LAMSA_PARAM_REQUIRED | LAMSA_PARAM_INF_OK | LAMSA_PARAM_BOOLEAN | LAMSA_PARAM_MIN_EXCLUSIVE | \
     LAMSA_PARAM_MAX_EXCLUSIVE | LAMSA_PARAM_DERIVED)

/* Is a default inside the parameter's own declared range? */
static int default_in_range(const lamsa_param *p)
{
    double v = p->default_value;
    if (p->flags & (LAMSA_PARAM_REQUIRED | LAMSA_PARAM_DERIVED)) return 1;
    if (isinf(v) && !(p->flags & LAMSA_PARAM_INF_OK)) return 0;
    if (p->flags & LAMSA_PARAM_MIN_EXCLUSIVE ? !(v > p->min) : !(v >= p->min)) return 0;
    return p->flags & LAMSA_PARAM_MAX_EXCLUSIVE ? v < p->max : v <= p->max;
}

static const char *one_param_problem(const lamsa_component *c, uint32_t i)
{
    const lamsa_param *p = lsa_param_at(c, i);
    if (!lsa_is_identifier(p->name) || !p->unit || !p->doc)
        return "a parameter lacks a valid name, unit or doc";
    if (strcmp(p->name, "plugin") == 0) return "a parameter is named 'plugin' (reserved)";
    if (p->flags & ~KNOWN_PARAM_FLAGS) return "a parameter has unknown flag bits";
    if ((p->flags & LAMSA_PARAM_REQUIRED) && (p->flags & LAMSA_PARAM_DERIVED))
        return "a parameter is both REQUIRED and DERIVED";
    if (!(p->min <= p->max)) return "a parameter has min > max or NaN bounds";
    if ((p->flags & LAMSA_PARAM_BOOLEAN) && !(p->min == 0 && p->max == 1))
        return "a BOOLEAN parameter's bounds are not [0, 1]";
    if (!default_in_range(p)) return "a parameter's default lies outside its own range";
    return NULL;
}

static int compare_names(const void *a, const void *b)
{
    return strcmp(*(char *const *)a, *(char *const *)b);
}

/* Two parameters of one name?  Sorted, a repeat is a neighbour: n log n,
 * where comparing each name with every earlier one would be quadratic. */
static const char *repeated_param_name(const lamsa_component *c)
{
    if (c->param_count < 2) return NULL;
    const char **names = malloc(c->param_count * sizeof *names);
    if (!names) return "out of memory while checking the parameter names";
    for (uint32_t i = 0; i < c->param_count; i++) names[i] = lsa_param_at(c, i)->name;
    qsort(names, c->param_count, sizeof *names, compare_names);
    int repeated = 0;
    for (uint32_t i = 1; i < c->param_count && !repeated; i++)
        repeated = strcmp(names[i - 1], names[i]) == 0;
    free(names);
    return repeated ? "two parameters have the same name" : NULL;
}

static const char *param_problem(const lamsa_component *c)
{
    if (c->param_count > MAX_PARAMS)
        return "param_count exceeds " STRING_OF(MAX_PARAMS) " (the table is not read)";
    if (c->param_count && (!c->params || c->param_size < PARAM_V1_0_SIZE))
        return "parameter table missing or its entries too short";
    if (c->param_count && c->param_size > MAX_PARAM_SIZE)
        return "param_size exceeds " STRING_OF(MAX_PARAM_SIZE) " bytes (the table is not read)";
    for (uint32_t i = 0; i < c->param_count; i++) {
        const char *problem = one_param_problem(c, i);
        if (problem) return problem;
    }
    return repeated_param_name(c);
}

/* Returns a problem description, or NULL if the descriptor is usable. */
static const char *descriptor_problem(const lamsa_component *c)
{
    if (c->abi_major != LAMSA_ABI_MAJOR) return "ABI major version mismatch";
    if (c->abi_minor > LAMSA_ABI_MINOR) return "built against a newer ABI minor version";
    if (c->struct_size < DESCRIPTOR_V1_0_SIZE) return "descriptor struct_size too small";
    if (!lsa_is_identifier(c->name)) return "component name is not an identifier";
    if (!c->version || !c->summary || !c->citation) return "version, summary or citation missing";
    if (!c->create || !c->destroy) return "create or destroy is NULL";
    if (c->state_count && (!c->state_initial || !c->state_derivative))
        return "declares internal states without state_initial/state_derivative";
    if (c->state_count && c->kind == LAMSA_KIND_LATCH)
        return "a latch cannot declare internal states (state_count is set): "
               "the host integrates only springs' and motors'";
    if (c->state_count && c->kind == LAMSA_KIND_LOAD)
        return "a load cannot declare internal states (state_count is set): "
               "the host integrates only springs' and motors'";
    const char *p = param_problem(c);
    return p ? p : kind_problem(c);
}

/* ---- indexing ---- */

static int add_entry(lsa_registry *r, const lamsa_component *c, const char *path, lsa_diag *diag)
{
    for (size_t i = 0; i < r->count; i++)
        if (strcmp(r->entries[i].desc->name, c->name) == 0) {
            reject(r, diag, 1, path, "component '%s' is defined twice: in %s and in %s", c->name,
                   r->entries[i].path, path);
            return -1;
        }
    if (r->count == r->capacity) {
        size_t cap = r->capacity ? 2 * r->capacity : 16;
        lsa_entry *grown = realloc(r->entries, cap * sizeof *grown);
        if (!grown) return -1;
        r->entries = grown;
        r->capacity = cap;
    }
    char *copy = strdup(path);
    if (!copy) return -1;
    r->entries[r->count++] = (lsa_entry){c, copy};
    return 0;
}

/* The component's name for a message, read only where the descriptor's
 * declared size and major version say the field is there. */
static const char *name_if_present(const lamsa_component *c)
{
    if (c->abi_major != LAMSA_ABI_MAJOR ||
        c->struct_size < offsetof(lamsa_component, name) + sizeof(char *) || !c->name)
        return "?";
    return c->name;
}

/* Adds every valid descriptor an entry function enumerates; returns how
 * many were added. */
static size_t add_entry_fn(lsa_registry *r, lamsa_plugin_entry_fn entry, const char *path,
                           lsa_diag *diag)
{
    size_t added = 0;
    const lamsa_component *first = NULL;
    uint32_t i;
    for (i = 0; i < MAX_COMPONENTS_PER_FILE; i++) {
        const lamsa_component *c = entry(i);
        if (!c) break;
        if (c == first) { /* an entry point that ignores its index */
            reject(r, diag, 0, path,
                   "plugin's entry point returns its first descriptor again for "
                   "index %u: it must return NULL past the last",
                   i);
            break;
        }
        if (!first) first = c;
        const char *problem = descriptor_problem(c);
        if (problem) {
            reject(r, diag, 0, path,
                   "plugin rejected: component %u ('%s', ABI %u.%u, "
                   "struct_size %u): %s (host ABI %u.%u)",
                   i, name_if_present(c), c->abi_major, c->abi_minor, c->struct_size, problem,
                   LAMSA_ABI_MAJOR, LAMSA_ABI_MINOR);
            continue;
        }
        if (add_entry(r, c, path, diag) == 0) added++;
    }
    if (i == MAX_COMPONENTS_PER_FILE && entry(i))
        reject(r, diag, 0, path,
               "plugin's entry point enumerates more than %u descriptors: the rest are ignored",
               MAX_COMPONENTS_PER_FILE);
    return added;
}

int lsa_registry_add(lsa_registry *r, lamsa_plugin_entry_fn entry, const char *label,
                     lsa_diag *diag)
{
    return add_entry_fn(r, entry, label, diag) > 0 ? 0 : -1;
}

static int keep_handle(lsa_registry *r, void *handle)
{
    void **grown = realloc(r->handles, (r->nhandles + 1) * sizeof *grown);
    if (!grown) return -1;
    r->handles = grown;
    r->handles[r->nhandles++] = handle;
    return 0;
}

#define OVERRIDE_FILE "(--allow-insecure-plugins loads it anyway)"
#define OVERRIDE_DIR "(--allow-insecure-plugins searches it anyway)"

/* Opens, checks (unless allow_insecure) and dlopens one plugin file;
 * NULL after reporting why not. */
static void *open_plugin(lsa_registry *r, const char *path, lsa_diag *diag)
{
    char *real = NULL;
    lsa_diag why; /* the check's or the loader's error, for the rejection */
    lsa_diag_init(&why);
    lsa_trust_failure failure;
    void *handle = NULL;
    int fd = lsa_trust_open(path, !r->options.allow_insecure, &real, &why, &failure);
    if (fd < 0 && failure == LSA_TRUST_REFUSED)
        reject(r, diag, 0, path, "plugin refused: %s " OVERRIDE_FILE, lsa_diag_last_error(&why));
    else if (fd < 0)
        reject(r, diag, 0, path, "cannot load plugin: %s", lsa_diag_last_error(&why));
    else if (!(handle = lsa_dlopen_fd(fd, real, &why)))
        reject(r, diag, 0, path, "cannot load plugin: %s", lsa_diag_last_error(&why));
    if (fd >= 0) close(fd);
    free(real);
    lsa_diag_free(&why);
    return handle;
}

static void load_file(lsa_registry *r, const char *path, lsa_diag *diag)
{
    void *handle = open_plugin(r, path, diag);
    if (!handle) return;
    void *sym = dlsym(handle, LAMSA_PLUGIN_ENTRY_NAME);
    if (!sym) {
        reject(r, diag, 0, path, "not a lamsa plugin: no exported symbol '%s'",
               LAMSA_PLUGIN_ENTRY_NAME);
        dlclose(handle);
        return;
    }
    lamsa_plugin_entry_fn entry;
    memcpy(&entry, &sym, sizeof entry); /* object → function pointer (POSIX) */
    if (keep_handle(r, handle) != 0) {  /* before any descriptor points into it */
        dlclose(handle);
        return;
    }
    if (add_entry_fn(r, entry, path, diag) == 0) {
        r->nhandles--;
        dlclose(handle);
    }
}

static int is_plugin_file(const char *name)
{
    size_t n = strlen(name);
    return n > 3 && strcmp(name + n - 3, ".so") == 0 && name[0] != '.';
}

/* The plugin file names of a directory, sorted (deterministic order);
 * *n of them.  NULL (and *n 0) when there are none or it cannot be read,
 * which is reported unless it does not exist. */
static char **plugin_names(lsa_registry *r, const char *dir, size_t *n, lsa_diag *diag)
{
    *n = 0;
    DIR *d = opendir(dir);
    if (!d) { /* a search path entry that does not exist is not a problem */
        if (errno != ENOENT)
            reject(r, diag, 0, dir,
                   "plugin search path entry skipped: %s (a directory is expected)",
                   strerror(errno));
        return NULL;
    }
    char **names = NULL;
    for (struct dirent *e; (e = readdir(d));) {
        if (!is_plugin_file(e->d_name)) continue;
        char **grown = realloc(names, (*n + 1) * sizeof *grown);
        if (!grown) break;
        names = grown;
        if (!(names[*n] = strdup(e->d_name))) break;
        (*n)++;
    }
    closedir(d);
    if (names) qsort(names, *n, sizeof *names, compare_names);
    return names;
}

/* Loads dir/name. */
static void load_named(lsa_registry *r, const char *dir, const char *name, lsa_diag *diag)
{
    size_t len = strlen(dir) + strlen(name) + 2;
    char *path = malloc(len);
    if (!path) return;
    snprintf(path, len, "%s/%s", dir, name);
    load_file(r, path, diag);
    free(path);
}

/* Loads the plugins of one directory (`canonical` its resolved path), in
 * name order, if only root or the user could have put files there (a
 * directory without plugins is not looked at further). */
static void load_dir(lsa_registry *r, const char *dir, const char *canonical, lsa_diag *diag)
{
    size_t n;
    char **names = plugin_names(r, dir, &n, diag);
    lsa_diag why;
    lsa_diag_init(&why);
    int refused = n && !r->options.allow_insecure && lsa_trust_directories(canonical, &why) != 0;
    if (refused)
        reject(r, diag, 0, dir, "plugin directory refused: %s " OVERRIDE_DIR,
               lsa_diag_last_error(&why));
    lsa_diag_free(&why);
    for (size_t i = 0; i < n; i++) {
        if (!refused) load_named(r, dir, names[i], diag);
        free(names[i]);
    }
    free(names);
}

/* Has this directory (by its canonical path) been searched already?  The
 * same directory reached twice (e.g. LAMSA_PLUGIN_PATH naming the built-in
 * one) must not make every component a duplicate.  A missing one counts
 * as searched (there is nothing to load). */
static int searched_already(const lsa_registry *r, const char *canonical)
{
    if (!canonical) return 1;
    for (size_t i = 0; i < r->ndirs; i++)
        if (strcmp(r->dirs[i], canonical) == 0) return 1;
    return 0;
}

/* Records `dir` as searched; returns its canonical path, or NULL if it
 * was searched already (or is missing). */
static const char *mark_searched(lsa_registry *r, const char *dir)
{
    char *canonical = realpath(dir, NULL);
    char **grown = NULL;
    if (searched_already(r, canonical) ||
        !(grown = realloc(r->dirs, (r->ndirs + 1) * sizeof *grown))) {
        free(canonical);
        return NULL;
    }
    r->dirs = grown;
    return r->dirs[r->ndirs++] = canonical;
}

/* A relative entry is refused unless named explicitly: one from
 * $LAMSA_PLUGIN_PATH would be searched under whatever directory the user
 * happens to be in (docs/plugin-abi.md, section 17).  Once that directory
 * has been searched (named in --plugin-path too) it is merely skipped. */
static int relative_refused(lsa_registry *r, const char *dir, int is_explicit, lsa_diag *diag)
{
    if (dir[0] == '/' || is_explicit || r->options.allow_insecure) return 0;
    char *canonical = realpath(dir, NULL);
    int searched = canonical && searched_already(r, canonical);
    free(canonical);
    if (!searched)
        reject(r, diag, 0, dir,
               "plugin search path entry refused: '%s' is relative, so it would be searched "
               "under the current directory; give an absolute path (or name it in "
               "--plugin-path) " OVERRIDE_DIR,
               dir);
    return 1;
}

/* `spec` is a ':'-separated list of directories. */
static void load_path_list(lsa_registry *r, const char *spec, int is_explicit, lsa_diag *diag)
{
    char *copy = strdup(spec);
    if (!copy) return;
    char *save = NULL;
    for (char *dir = strtok_r(copy, ":", &save); dir; dir = strtok_r(NULL, ":", &save)) {
        if (relative_refused(r, dir, is_explicit, diag)) continue;
        const char *canonical = mark_searched(r, dir);
        if (canonical) load_dir(r, dir, canonical, diag);
    }
    free(copy);
}

lsa_registry *lsa_registry_new(void) { return calloc(1, sizeof(lsa_registry)); }

lsa_registry *lsa_registry_open_with(const char *const *dirs, size_t ndirs,
                                     const lsa_registry_options *options, lsa_diag *diag)
{
    lsa_registry *r = lsa_registry_new();
    if (!r) return NULL;
    if (options)
        r->options = *options;
    else
        r->options.nexplicit = ndirs;
    for (size_t i = 0; i < ndirs; i++)
        if (dirs[i] && *dirs[i]) load_path_list(r, dirs[i], i < r->options.nexplicit, diag);
    return r;
}

lsa_registry *lsa_registry_open(const char *const *dirs, size_t ndirs, lsa_diag *diag)
{
    return lsa_registry_open_with(dirs, ndirs, NULL, diag);
}

void lsa_registry_close(lsa_registry *r)
{
    if (!r) return;
    for (size_t i = 0; i < r->count; i++) free(r->entries[i].path);
    free(r->entries);
    for (size_t i = 0; i < r->nhandles; i++) dlclose(r->handles[i]);
    free(r->handles);
    for (size_t i = 0; i < r->ndirs; i++) free(r->dirs[i]);
    free(r->dirs);
    for (size_t i = 0; i < r->nrejected; i++) {
        free(r->rejected[i].path);
        free(r->rejected_reasons[i]);
    }
    free(r->rejected);
    free(r->rejected_reasons);
    free(r);
}

const lamsa_component *lsa_registry_find(const lsa_registry *r, const char *name, const char **path)
{
    for (size_t i = 0; i < r->count; i++)
        if (strcmp(r->entries[i].desc->name, name) == 0) {
            if (path) *path = r->entries[i].path;
            return r->entries[i].desc;
        }
    return NULL;
}

size_t lsa_registry_count(const lsa_registry *r) { return r->count; }

const lamsa_component *lsa_registry_at(const lsa_registry *r, size_t i, const char **path)
{
    if (i >= r->count) return NULL;
    if (path) *path = r->entries[i].path;
    return r->entries[i].desc;
}

size_t lsa_registry_rejected_count(const lsa_registry *r) { return r->nrejected; }

const char *lsa_registry_rejected_at(const lsa_registry *r, size_t i, const char **reason)
{
    if (i >= r->nrejected) return NULL;
    if (reason) *reason = r->rejected_reasons[i];
    return r->rejected[i].path;
}
