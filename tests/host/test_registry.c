/* test_registry.c — the plugin loader over real directories of modules
 * (core/host/registry.c): a broken plugin is a warning naming its file and
 * problem and is skipped, a duplicate name is an error naming both files, the built-ins load
 * from their own files, a directory reached twice is searched once, and the
 * descriptor-size rule of the versioning scheme, and the refusal of
 * plugins other users could have written (file, directory, any parent,
 * a symlink's target) and of relative entries not named explicitly, with
 * its override.
 *
 * Directories (absolute, from tests/host/meson.build):
 *   BROKEN_PLUGIN_DIR   tests/plugins/broken: six broken modules and one
 *                       valid one (test_extra_spring)
 *   DUP_PLUGIN_DIR      two modules defining duplicate_name
 *   PLUGIN_BUILD_DIR    the built-in plugins
 *   HOST_PLUGIN_DIR     tests/host/plugins: size_exact, size_short
 *   LYING_PLUGIN_DIR    tests/host/plugins/lying: declared counts and sizes
 *                       beyond the caps, and 1000 parameters
 *   CXX_PLUGIN_DIR      a plugin written in C++ (defined only when a C++
 *                       compiler was found)
 *   SCRATCH_PARENT      where this test makes scratch directories */
#define _DEFAULT_SOURCE /* symlink, setenv, unsetenv, fchmod, clock_gettime, mkfifo */
#include "host_test.h"

#include <dirent.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

static lsa_diag diag;

static int setup(void **state)
{
    (void)state;
    lsa_diag_init(&diag);
    return 0;
}

static int teardown(void **state)
{
    (void)state;
    lsa_diag_free(&diag);
    return 0;
}

/* ---- tests/plugins/broken: each broken file named with its problem ---- */

/* Asserts the broken directory's six diagnostics, each naming its file
 * (under `dir`, which may be a scratch copy with other file names). */
static void expect_broken_diagnostics(const char *dir, const char *prefix)
{
    char name[256], detail[128], host_abi[64], newer[96], shorter[96];
#define BROKEN(file) (snprintf(name, sizeof name, "%s" file, prefix), join(dir, name))
    snprintf(host_abi, sizeof host_abi, "(host ABI %u.%u)", LAMSA_ABI_MAJOR, LAMSA_ABI_MINOR);
    snprintf(newer, sizeof newer, "plugin rejected: component 0 ('newer_minor_spring', ABI %u.%u,",
             LAMSA_ABI_MAJOR, LAMSA_ABI_MINOR + 1);
    snprintf(shorter, sizeof shorter, "component 0 ('?', ABI %u.%u, struct_size 16)",
             LAMSA_ABI_MAJOR, LAMSA_ABI_MINOR);
    expect_warning(&diag, BROKEN("no_entry.so"),
                   "not a lamsa plugin: no exported symbol 'lamsa_plugin_descriptor'");
    expect_warning(&diag, BROKEN("wrong_major.so"), "plugin rejected: component 0 ('?', ABI 99.",
                   ": ABI major version mismatch ", host_abi);
    expect_warning(&diag, BROKEN("newer_minor.so"), newer,
                   ": built against a newer ABI minor version ", host_abi);
    /* its name lies beyond its declared size: not read */
    expect_warning(&diag, BROKEN("short_struct.so"), shorter, ": descriptor struct_size too small");
    snprintf(detail, sizeof detail, "struct_size %zu)", sizeof(lamsa_component));
    expect_warning(&diag, BROKEN("null_create.so"), "component 0 ('null_create_spring'", detail,
                   ": create or destroy is NULL");
    expect_warning(&diag, BROKEN("wrong_kind_table.so"), "component 0 ('wrong_kind_table_spring'",
                   detail, ": kind spring but no spring table");
#undef BROKEN
}

static void broken_files_are_named_with_their_problem(void **state)
{
    (void)state;
    lsa_registry *r = open_one(BROKEN_PLUGIN_DIR, &diag);
    expect_broken_diagnostics(BROKEN_PLUGIN_DIR, "");
    expect_counts(&diag, 6, 0);
    expect_no_message_with(&diag, "good_extra");
    /* Only the valid component is indexed; the rejected ones are not. */
    assert_int_equal(lsa_registry_count(r), 1);
    const char *path = NULL;
    const lamsa_component *c = lsa_registry_find(r, "test_extra_spring", &path);
    assert_non_null(c);
    assert_int_equal(c->kind, LAMSA_KIND_SPRING);
    assert_string_equal(path, join(BROKEN_PLUGIN_DIR, "good_extra.so"));
    const char *rejected[] = {"no_entry_spring",    "wrong_major_spring",
                              "newer_minor_spring", "short_struct_spring",
                              "null_create_spring", "wrong_kind_table_spring"};
    for (size_t i = 0; i < sizeof rejected / sizeof *rejected; i++)
        assert_null(lsa_registry_find(r, rejected[i], NULL));
    lsa_registry_close(r);
}

/* good_extra.so sorts first in its directory; here a valid module sorts
 * after every broken one, so it loads only if loading goes on past them. */
static void loading_continues_past_broken_files(void **state)
{
    (void)state;
    char *dir = scratch_dir(SCRATCH_PARENT, "after-broken");
    const char *broken[] = {"no_entry.so",     "wrong_major.so", "newer_minor.so",
                            "short_struct.so", "null_create.so", "wrong_kind_table.so"};
    for (size_t i = 0; i < sizeof broken / sizeof *broken; i++) {
        char name[64];
        snprintf(name, sizeof name, "a_%s", broken[i]);
        assert_int_equal(symlink(join(BROKEN_PLUGIN_DIR, broken[i]), join(dir, name)), 0);
    }
    assert_int_equal(symlink(join(BROKEN_PLUGIN_DIR, "good_extra.so"), join(dir, "z_good.so")), 0);
    lsa_registry *r = open_one(dir, &diag);
    expect_broken_diagnostics(dir, "a_");
    expect_counts(&diag, 6, 0);
    const char *path = NULL;
    assert_non_null(lsa_registry_find(r, "test_extra_spring", &path));
    assert_string_equal(path, join(dir, "z_good.so"));
    lsa_registry_close(r);
    remove_scratch_dir(dir);
}

/* Files that are not plugins: a non-ELF "*.so", or a "*.so" that is no
 * regular file, is a warning naming it; hidden files and other names are
 * not looked at; a missing directory is no error, a file where a
 * directory is expected is. */
static void non_plugin_files(void **state)
{
    (void)state;
    char *dir = scratch_dir(SCRATCH_PARENT, "garbage");
    const char *files[] = {"garbage.so", ".hidden.so", "notes.txt", "lib.so.1"};
    for (size_t i = 0; i < sizeof files / sizeof *files; i++) {
        FILE *f = fopen(join(dir, files[i]), "w");
        assert_non_null(f);
        fputs("not an ELF file\n", f);
        fclose(f);
    }
    /* neither opened nor loaded: a directory, a FIFO (opening it would
     * block), a dangling symlink */
    assert_int_equal(mkdir(join(dir, "directory.so"), 0700), 0);
    assert_int_equal(mkfifo(join(dir, "fifo.so"), 0600), 0);
    assert_int_equal(symlink(join(dir, "no-such-file"), join(dir, "dangling.so")), 0);
    lsa_registry *r = open_one(dir, &diag);
    expect_warning(&diag, join(dir, "garbage.so"), "cannot load plugin: ");
    expect_warning(&diag, join(dir, "directory.so"),
                   "cannot load plugin: ", "directory.so is not a regular file");
    expect_warning(&diag, join(dir, "fifo.so"),
                   "cannot load plugin: ", "fifo.so is not a regular file");
    expect_warning(&diag, join(dir, "dangling.so"),
                   "cannot load plugin: cannot resolve its path: ");
    expect_counts(&diag, 4, 0);
    assert_int_equal(lsa_registry_count(r), 0);
    lsa_registry_close(r);
    assert_int_equal(rmdir(join(dir, "directory.so")), 0);

    lsa_diag_free(&diag);
    lsa_diag_init(&diag);
    r = open_one(join(dir, "no-such-directory"), &diag);
    expect_clean(&diag);
    assert_int_equal(lsa_registry_count(r), 0);
    lsa_registry_close(r);
    /* a file where a directory is expected */
    r = open_one(join(dir, "notes.txt"), &diag);
    expect_warning(&diag, join(dir, "notes.txt"),
                   "plugin search path entry skipped: ", "(a directory is expected)");
    expect_counts(&diag, 1, 0);
    lsa_registry_close(r);
    remove_scratch_dir(dir);
}

/* ---- duplicates ---- */

static void duplicate_name_names_both_files(void **state)
{
    (void)state;
    lsa_registry *r = open_one(DUP_PLUGIN_DIR, &diag);
    char expected[8192];
    snprintf(expected, sizeof expected,
             "component 'duplicate_name' is defined twice: in %s and in %s",
             join(DUP_PLUGIN_DIR, "dup_a.so"), join(DUP_PLUGIN_DIR, "dup_b.so"));
    expect_error(&diag, join(DUP_PLUGIN_DIR, "dup_b.so"), expected);
    expect_counts(&diag, 1, 1);
    /* The first one found (name order) stays usable. */
    const char *path = NULL;
    assert_non_null(lsa_registry_find(r, "duplicate_name", &path));
    assert_string_equal(path, join(DUP_PLUGIN_DIR, "dup_a.so"));
    assert_int_equal(lsa_registry_count(r), 1);
    lsa_registry_close(r);
}

/* ---- the built-in plugins ---- */

/* How many plugin files (*.so) directory `dir` holds. */
static size_t modules_in(const char *dir)
{
    DIR *d = opendir(dir);
    assert_non_null(d);
    size_t n = 0;
    for (struct dirent *e; (e = readdir(d));) {
        size_t len = strlen(e->d_name);
        n += len > 3 && e->d_name[0] != '.' && strcmp(e->d_name + len - 3, ".so") == 0;
    }
    closedir(d);
    return n;
}

/* Every module of the built-in directory, each component from
 * <dir>/<its name>.so, exactly once.  (What each descriptor declares:
 * tests/plugins/test_descriptors.c.) */
static void expect_builtins(const lsa_registry *r, const char *dir)
{
    assert_int_equal(lsa_registry_count(r), modules_in(PLUGIN_BUILD_DIR));
    for (size_t i = 0; i < lsa_registry_count(r); i++) {
        const char *path = NULL;
        const lamsa_component *c = lsa_registry_at(r, i, &path);
        assert_non_null(c);
        char file[256];
        snprintf(file, sizeof file, "%s.so", c->name);
        assert_string_equal(path, join(dir, file));
    }
}

static void builtins_load_and_roles_follow_kinds(void **state)
{
    (void)state;
    lsa_registry *r = open_one(PLUGIN_BUILD_DIR, &diag);
    expect_clean(&diag);
    expect_builtins(r, PLUGIN_BUILD_DIR);
    /* Roles follow kinds and the motors' role bits. */
    const lamsa_component *motor = lsa_registry_find(r, "linear_motor", NULL);
    assert_true(lsa_role_accepts(LSA_ROLE_LOADING_MOTOR, motor));
    assert_true(lsa_role_accepts(LSA_ROLE_UNLATCHING_MOTOR, motor));
    assert_false(lsa_role_accepts(LSA_ROLE_SPRING, motor));
    assert_true(lsa_role_accepts(LSA_ROLE_LATCH, lsa_registry_find(r, "rounded_latch", NULL)));
    assert_null(lsa_registry_find(r, "no_such_component", NULL));
    lsa_registry_close(r);
}

/* One directory given twice, as a ':' list, with a trailing slash, with
 * "/.", and through a symlink: searched once, so no duplicate errors. */
static void same_directory_twice_is_searched_once(void **state)
{
    (void)state;
    const char *twice[2] = {PLUGIN_BUILD_DIR, PLUGIN_BUILD_DIR};
    lsa_registry *r = lsa_registry_open(twice, 2, &diag);
    expect_clean(&diag);
    expect_builtins(r, PLUGIN_BUILD_DIR);
    lsa_registry_close(r);

    r = open_one(PLUGIN_BUILD_DIR ":" PLUGIN_BUILD_DIR "/:" PLUGIN_BUILD_DIR "/.", &diag);
    expect_clean(&diag);
    expect_builtins(r, PLUGIN_BUILD_DIR);
    lsa_registry_close(r);

    char *dir = scratch_dir(SCRATCH_PARENT, "symlink");
    char linkpath[4096];
    snprintf(linkpath, sizeof linkpath, "%s", join(dir, "plugins-link"));
    assert_int_equal(symlink(PLUGIN_BUILD_DIR, linkpath), 0);
    const char *via_link[3] = {linkpath, PLUGIN_BUILD_DIR "/", PLUGIN_BUILD_DIR};
    r = lsa_registry_open(via_link, 3, &diag);
    expect_clean(&diag);
    expect_builtins(r, linkpath); /* found first through the link */
    lsa_registry_close(r);
    remove_scratch_dir(dir);
}

/* The search path the CLI uses, with LAMSA_PLUGIN_PATH and the built-in
 * directory both the build's plugins/: one search, no duplicates. */
static void search_path_naming_builtin_dir_twice(void **state)
{
    (void)state;
    assert_int_equal(setenv("LAMSA_PLUGIN_PATH", PLUGIN_BUILD_DIR, 1), 0);
    assert_int_equal(setenv("LAMSA_BUILTIN_PLUGIN_DIR", PLUGIN_BUILD_DIR "/", 1), 0);
    const char *dirs[3];
    size_t n = lsa_plugin_search_path(PLUGIN_BUILD_DIR, dirs);
    assert_int_equal(n, 3);
    lsa_registry *r = lsa_registry_open(dirs, n, &diag);
    expect_clean(&diag);
    expect_builtins(r, PLUGIN_BUILD_DIR);
    lsa_registry_close(r);
    unsetenv("LAMSA_PLUGIN_PATH");
    unsetenv("LAMSA_BUILTIN_PLUGIN_DIR");
}

/* Registries open at once share the loaded modules, and a module is
 * loaded through the descriptor it was checked by (/proc/self/fd/N):
 * however the loader's names of earlier modules and the descriptor
 * numbers fall, each component comes from its own file. */
static void registries_open_together(void **state)
{
    (void)state;
    lsa_registry *first = open_one(PLUGIN_BUILD_DIR, &diag);
    lsa_registry *second = open_one(PLUGIN_BUILD_DIR, &diag);
    expect_builtins(second, PLUGIN_BUILD_DIR);
    lsa_registry_close(second);
    lsa_registry *other = open_one(HOST_PLUGIN_DIR ":" DUP_PLUGIN_DIR, &diag);
    const char *path = NULL;
    assert_non_null(lsa_registry_find(other, "size_exact_spring", &path));
    assert_string_equal(path, join(HOST_PLUGIN_DIR, "size_exact.so"));
    assert_non_null(lsa_registry_find(other, "duplicate_name", &path));
    assert_string_equal(path, join(DUP_PLUGIN_DIR, "dup_a.so"));
    assert_null(lsa_registry_find(other, "linear_motor", NULL));
    expect_builtins(first, PLUGIN_BUILD_DIR);
    lsa_registry_close(other);
    lsa_registry_close(first);
}

/* ---- the descriptor-size rule (versioning) ---- */

/* At ABI 1.0 the smallest acceptable descriptor is the whole 1.0 struct:
 * struct_size == sizeof(lamsa_component) loads, one pointer less (not
 * covering the `load` table pointer) is refused. */
static void descriptor_size_rule(void **state)
{
    (void)state;
    lsa_registry *r = open_one(HOST_PLUGIN_DIR, &diag);
    char detail[128];
    snprintf(detail, sizeof detail, "component 0 ('size_short_spring', ABI %u.%u, struct_size %zu)",
             LAMSA_ABI_MAJOR, LAMSA_ABI_MINOR, sizeof(lamsa_component) - sizeof(void *));
    expect_warning(&diag, join(HOST_PLUGIN_DIR, "size_short.so"), detail,
                   ": descriptor struct_size too small");
    expect_counts(&diag, 1, 0);
    const lamsa_component *c = lsa_registry_find(r, "size_exact_spring", NULL);
    assert_non_null(c);
    assert_int_equal(c->struct_size, sizeof(lamsa_component));
    assert_null(lsa_registry_find(r, "size_short_spring", NULL));
    assert_int_equal(lsa_registry_count(r), 1);
    lsa_registry_close(r);
}

/* Counts and sizes a plugin declares are capped before its tables are
 * read: a lying param_count or param_size is refused (reading the table
 * it claims would run far past the real one); 1000 distinct parameters
 * load, in well under a second (names checked by sorting); the same with
 * a name repeated are refused. */
static void declared_sizes_are_capped(void **state)
{
    (void)state;
    struct timespec start, end;
    clock_gettime(CLOCK_MONOTONIC, &start);
    lsa_registry *r = open_one(LYING_PLUGIN_DIR, &diag);
    clock_gettime(CLOCK_MONOTONIC, &end);
    expect_warning(&diag, join(LYING_PLUGIN_DIR, "huge_count.so"), "'huge_count_spring'",
                   ": param_count exceeds 1024 (the table is not read)");
    expect_warning(&diag, join(LYING_PLUGIN_DIR, "huge_stride.so"), "'huge_stride_spring'",
                   ": param_size exceeds 4096 bytes (the table is not read)");
    expect_warning(&diag, join(LYING_PLUGIN_DIR, "many_params_repeated.so"),
                   "'many_params_repeated_spring'", ": two parameters have the same name");
    expect_counts(&diag, 3, 0);
    const lamsa_component *c = lsa_registry_find(r, "many_params_spring", NULL);
    assert_non_null(c);
    assert_int_equal(c->param_count, 1000);
    assert_int_equal(lsa_registry_count(r), 1);
    double seconds =
        (double)(end.tv_sec - start.tv_sec) + 1e-9 * (double)(end.tv_nsec - start.tv_nsec);
    if (seconds > 1.0) fail_msg("loading took %.3f s", seconds);
    lsa_registry_close(r);
}

#ifdef CXX_PLUGIN_DIR
/* A plugin written in C++ loads like any other (the entry point has C
 * linkage through the header's extern "C"). */
static void cxx_plugin_loads(void **state)
{
    (void)state;
    lsa_registry *r = open_one(CXX_PLUGIN_DIR, &diag);
    expect_clean(&diag);
    const char *path = NULL;
    const lamsa_component *c = lsa_registry_find(r, "cxx_spring", &path);
    assert_non_null(c);
    assert_int_equal(c->kind, LAMSA_KIND_SPRING);
    assert_string_equal(path, join(CXX_PLUGIN_DIR, "cxx_spring.so"));
    assert_int_equal(c->param_count, 1);
    assert_string_equal(lsa_param_at(c, 0)->name, "k");
    lsa_registry_close(r);
}
#endif

/* ---- who may have written a plugin (docs/plugin-abi.md, section 17) ---- */

/* A copy (not a link) of a built plugin, mode `mode`, at dir/name. */
static void copy_plugin(const char *from, const char *dir, const char *name, mode_t mode)
{
    FILE *in = fopen(from, "rb");
    assert_non_null(in);
    FILE *out = fopen(join(dir, name), "wb");
    assert_non_null(out);
    char buf[8192];
    for (size_t n; (n = fread(buf, 1, sizeof buf, in)) > 0;)
        assert_int_equal(fwrite(buf, 1, n, out), n);
    fclose(in);
    assert_int_equal(fclose(out), 0);
    assert_int_equal(chmod(join(dir, name), mode), 0); /* whatever the umask */
}

static lsa_registry *open_with(const char *dir, int allow_insecure, size_t nexplicit)
{
    const char *dirs[1] = {dir};
    lsa_registry_options options = {allow_insecure, nexplicit};
    lsa_registry *r = lsa_registry_open_with(dirs, 1, &options, &diag);
    assert_non_null(r);
    return r;
}

/* Exactly one rejected file, `file`, its reason containing `why`. */
static void expect_one_rejected(const lsa_registry *r, const char *file, const char *why)
{
    assert_int_equal(lsa_registry_rejected_count(r), 1);
    const char *reason = NULL;
    assert_string_equal(lsa_registry_rejected_at(r, 0, &reason), file);
    assert_non_null(strstr(reason, why));
    assert_null(lsa_registry_rejected_at(r, 1, NULL));
}

/* A search directory writable by group or others, sticky (like /tmp) or
 * not, is refused as a whole with a warning naming it, the check that
 * failed and its mode; --allow-insecure-plugins searches it. */
static void writable_directory_is_refused(void **state)
{
    (void)state;
    char *dir = scratch_dir(SCRATCH_PARENT, "world-writable");
    copy_plugin(join(BROKEN_PLUGIN_DIR, "good_extra.so"), dir, "copy.so", 0755);
    const mode_t modes[] = {0777, 0770, 01777, 01770};
    for (size_t i = 0; i < sizeof modes / sizeof *modes; i++) {
        assert_int_equal(chmod(dir, modes[i]), 0);
        char why[4200];
        snprintf(why, sizeof why,
                 "plugin directory refused: directory %s is writable by other "
                 "users (mode %04o)",
                 dir, (unsigned)modes[i]);
        lsa_registry *r = open_one(dir, &diag);
        expect_warning(&diag, dir, why, "--allow-insecure-plugins");
        expect_counts(&diag, 1, 0);
        assert_int_equal(lsa_registry_count(r), 0);
        expect_one_rejected(r, dir, why + strlen("plugin directory refused: "));
        lsa_registry_close(r);
        lsa_diag_free(&diag);
        lsa_diag_init(&diag);

        r = open_with(dir, 1, 1);
        expect_clean(&diag);
        const char *path = NULL;
        assert_non_null(lsa_registry_find(r, "test_extra_spring", &path));
        assert_string_equal(path, join(dir, "copy.so"));
        assert_int_equal(lsa_registry_rejected_count(r), 0);
        lsa_registry_close(r);
    }
    /* without plugins in it, there is nothing to refuse */
    assert_int_equal(unlink(join(dir, "copy.so")), 0);
    lsa_registry *r = open_one(dir, &diag);
    expect_clean(&diag);
    lsa_registry_close(r);
    assert_int_equal(chmod(dir, 0700), 0);
    remove_scratch_dir(dir);
}

/* Every directory above a plugin counts, not only its own: a private
 * directory inside a world-writable one (whose entry anyone could swap
 * for another directory) is refused, naming the parent. */
static void writable_parent_is_refused(void **state)
{
    (void)state;
    char *parent = scratch_dir(SCRATCH_PARENT, "writable-parent");
    char *dir = scratch_dir(parent, "private");
    copy_plugin(join(BROKEN_PLUGIN_DIR, "good_extra.so"), dir, "copy.so", 0755);
    assert_int_equal(chmod(parent, 0777), 0);
    char why[4200];
    snprintf(why, sizeof why, "directory %s is writable by other users (mode 0777)",
             parent ? parent : "?"); /* never NULL: gcc's -fsanitize build cannot tell */
    lsa_registry *r = open_one(dir, &diag);
    expect_warning(&diag, dir, "plugin directory refused: ", why);
    expect_counts(&diag, 1, 0);
    assert_int_equal(lsa_registry_count(r), 0);
    lsa_registry_close(r);
    assert_int_equal(chmod(parent, 0755), 0);
    lsa_diag_free(&diag);
    lsa_diag_init(&diag);
    r = open_one(dir, &diag);
    expect_clean(&diag);
    assert_non_null(lsa_registry_find(r, "test_extra_spring", NULL));
    lsa_registry_close(r);
    remove_scratch_dir(dir);
    remove_scratch_dir(parent);
}

/* A symlink is checked where it leads: a link in a private directory to
 * a plugin in a sticky world-writable one is refused naming that
 * directory; a link to a plugin in a private one loads. */
static void symlink_is_checked_at_its_target(void **state)
{
    (void)state;
    char *dir = scratch_dir(SCRATCH_PARENT, "links");
    char *sticky = scratch_dir(SCRATCH_PARENT, "sticky");
    copy_plugin(join(BROKEN_PLUGIN_DIR, "good_extra.so"), sticky, "planted.so", 0755);
    assert_int_equal(chmod(sticky, 01777), 0);
    assert_int_equal(symlink(join(sticky, "planted.so"), join(dir, "a_planted.so")), 0);
    assert_int_equal(symlink(join(PLUGIN_BUILD_DIR, "point_mass.so"), join(dir, "b_mass.so")), 0);
    char why[4200];
    snprintf(why, sizeof why,
             "plugin refused: directory %s is writable by other users "
             "(mode 1777)",
             sticky);
    lsa_registry *r = open_one(dir, &diag);
    expect_warning(&diag, join(dir, "a_planted.so"), why, "--allow-insecure-plugins");
    expect_counts(&diag, 1, 0);
    assert_null(lsa_registry_find(r, "test_extra_spring", NULL));
    assert_non_null(lsa_registry_find(r, "point_mass", NULL));
    lsa_registry_close(r);
    assert_int_equal(chmod(sticky, 0700), 0);
    remove_scratch_dir(sticky);
    remove_scratch_dir(dir);
}

/* A plugin file writable by its group or by everyone is refused, in a
 * private directory too; the override loads it. */
static void writable_file_is_refused(void **state)
{
    (void)state;
    char *dir = scratch_dir(SCRATCH_PARENT, "writable-file");
    copy_plugin(join(BROKEN_PLUGIN_DIR, "good_extra.so"), dir, "a_group.so", 0775);
    copy_plugin(join(PLUGIN_BUILD_DIR, "linear_spring.so"), dir, "b_world.so", 0666);
    copy_plugin(join(PLUGIN_BUILD_DIR, "point_mass.so"), dir, "c_private.so", 0700);
    lsa_registry *r = open_one(dir, &diag);
    expect_warning(&diag, join(dir, "a_group.so"),
                   "plugin refused: the file is writable by other users (mode 0775)");
    expect_warning(&diag, join(dir, "b_world.so"),
                   "plugin refused: the file is writable by other users (mode 0666)");
    expect_counts(&diag, 2, 0);
    assert_int_equal(lsa_registry_count(r), 1);
    assert_non_null(lsa_registry_find(r, "point_mass", NULL));
    assert_int_equal(lsa_registry_rejected_count(r), 2);
    lsa_registry_close(r);
    lsa_diag_free(&diag);
    lsa_diag_init(&diag);
    r = open_with(dir, 1, 0);
    expect_clean(&diag);
    assert_int_equal(lsa_registry_count(r), 3);
    lsa_registry_close(r);
    remove_scratch_dir(dir);
}

/* A relative entry not named explicitly (from $LAMSA_PLUGIN_PATH: not one
 * of the first nexplicit) is refused naming it, as it would be searched
 * under the current directory; named explicitly (--plugin-path), or with
 * the override, it is searched; lsa_registry_open treats all its entries
 * as explicit.  An absolute entry is searched wherever the user is, the
 * current directory too. */
static void relative_entry_only_when_explicit(void **state)
{
    (void)state;
    char cwd[PATH_MAX];
    assert_non_null(getcwd(cwd, sizeof cwd));
    char *dir = scratch_dir(SCRATCH_PARENT, "cwd");
    char *sub = scratch_dir(dir, "sub");
    copy_plugin(join(BROKEN_PLUGIN_DIR, "good_extra.so"), dir, "copy.so", 0755);
    copy_plugin(join(PLUGIN_BUILD_DIR, "point_mass.so"), sub, "mass.so", 0755);
    assert_int_equal(chdir(dir), 0);
    const char *relative[] = {".", strrchr(sub, '/') + 1};
    for (size_t i = 0; i < 2; i++) {
        lsa_registry *r = open_with(relative[i], 0, 0);
        char why[256];
        snprintf(why, sizeof why, "plugin search path entry refused: '%s' is relative",
                 relative[i]);
        expect_warning(&diag, relative[i], why, "give an absolute path");
        expect_counts(&diag, 1, 0);
        assert_int_equal(lsa_registry_count(r), 0);
        expect_one_rejected(r, relative[i], "is relative");
        lsa_registry_close(r);
        lsa_diag_free(&diag);
        lsa_diag_init(&diag);
    }
    lsa_registry *r = open_with(dir, 0, 0); /* absolute: the current directory is no matter */
    expect_clean(&diag);
    assert_non_null(lsa_registry_find(r, "test_extra_spring", NULL));
    lsa_registry_close(r);
    r = open_with(".", 0, 1);
    expect_clean(&diag);
    assert_non_null(lsa_registry_find(r, "test_extra_spring", NULL));
    lsa_registry_close(r);
    r = open_with(".", 1, 0);
    expect_clean(&diag);
    assert_non_null(lsa_registry_find(r, "test_extra_spring", NULL));
    lsa_registry_close(r);
    r = open_one(relative[1], &diag);
    expect_clean(&diag);
    assert_non_null(lsa_registry_find(r, "point_mass", NULL));
    lsa_registry_close(r);
    assert_int_equal(chdir(cwd), 0);
    remove_scratch_dir(sub);
    remove_scratch_dir(dir);
}

/* With the current directory the built-in one, the CLI's search path (no
 * --plugin-path: nothing explicit) loads every built-in. */
static void builtins_load_from_inside_their_directory(void **state)
{
    (void)state;
    char cwd[PATH_MAX];
    assert_non_null(getcwd(cwd, sizeof cwd));
    assert_int_equal(chdir(PLUGIN_BUILD_DIR), 0);
    unsetenv("LAMSA_PLUGIN_PATH");
    assert_int_equal(setenv("LAMSA_BUILTIN_PLUGIN_DIR", PLUGIN_BUILD_DIR, 1), 0);
    const char *dirs[3];
    size_t n = lsa_plugin_search_path(NULL, dirs);
    assert_int_equal(n, 1);
    lsa_registry_options options = {0, 0};
    lsa_registry *r = lsa_registry_open_with(dirs, n, &options, &diag);
    expect_clean(&diag);
    expect_builtins(r, PLUGIN_BUILD_DIR);
    lsa_registry_close(r);
    unsetenv("LAMSA_BUILTIN_PLUGIN_DIR");
    assert_int_equal(chdir(cwd), 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test_setup_teardown(broken_files_are_named_with_their_problem, setup, teardown),
        cmocka_unit_test_setup_teardown(loading_continues_past_broken_files, setup, teardown),
        cmocka_unit_test_setup_teardown(non_plugin_files, setup, teardown),
        cmocka_unit_test_setup_teardown(duplicate_name_names_both_files, setup, teardown),
        cmocka_unit_test_setup_teardown(builtins_load_and_roles_follow_kinds, setup, teardown),
        cmocka_unit_test_setup_teardown(same_directory_twice_is_searched_once, setup, teardown),
        cmocka_unit_test_setup_teardown(search_path_naming_builtin_dir_twice, setup, teardown),
        cmocka_unit_test_setup_teardown(registries_open_together, setup, teardown),
        cmocka_unit_test_setup_teardown(descriptor_size_rule, setup, teardown),
        cmocka_unit_test_setup_teardown(declared_sizes_are_capped, setup, teardown),
        cmocka_unit_test_setup_teardown(writable_directory_is_refused, setup, teardown),
        cmocka_unit_test_setup_teardown(writable_parent_is_refused, setup, teardown),
        cmocka_unit_test_setup_teardown(symlink_is_checked_at_its_target, setup, teardown),
        cmocka_unit_test_setup_teardown(writable_file_is_refused, setup, teardown),
        cmocka_unit_test_setup_teardown(relative_entry_only_when_explicit, setup, teardown),
        cmocka_unit_test_setup_teardown(builtins_load_from_inside_their_directory, setup, teardown),
#ifdef CXX_PLUGIN_DIR
        cmocka_unit_test_setup_teardown(cxx_plugin_loads, setup, teardown),
#endif
    };
    return cmocka_run_group_tests_name("host registry", tests, NULL, NULL);
}
