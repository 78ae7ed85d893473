/* test_model_robust.c — the loader never crashes (and, run under valgrind,
 * never leaks) on damaged input: every prefix of a good model file, and
 * the file with each byte replaced by characters that matter to YAML (and
 * to expressions).  Every failure must be reported with a position.  Two
 * files: table-a1.yaml, and sweep-flow.yaml with a sweep: section and
 * chained expressions. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "support.h"

#ifndef GOOD_MODEL_DIR
#error "GOOD_MODEL_DIR must name the directory of good model files"
#endif

#define NAME "damaged.yaml"

typedef struct fixture {
    lsa_registry *registry;
    char *text;
    size_t len;
} fixture;

static char *slurp(const char *path, size_t *len)
{
    FILE *f = fopen(path, "rb");
    if (!f) return NULL;
    char *buf = malloc(1 << 16);
    size_t n = buf ? fread(buf, 1, (1 << 16) - 1, f) : 0;
    fclose(f);
    if (buf) buf[n] = '\0';
    *len = n;
    return buf;
}

static int setup_with(void **state, const char *path)
{
    fixture *f = calloc(1, sizeof *f);
    if (!f) return -1;
    f->registry = test_registry_open();
    f->text = slurp(path, &f->len);
    *state = f;
    return f->text ? 0 : -1;
}

static int group_setup(void **state) { return setup_with(state, GOOD_MODEL_DIR "/table-a1.yaml"); }

static int group_setup_sweep(void **state)
{
    return setup_with(state, GOOD_MODEL_DIR "/sweep-flow.yaml");
}

static int group_teardown(void **state)
{
    fixture *f = *state;
    lsa_registry_close(f->registry);
    free(f->text);
    free(f);
    return 0;
}

/* Loads text[0..len); a failure must leave positioned messages and an
 * empty model; returns the status. */
static int load_damaged(const fixture *f, const char *text, size_t len, const char *const *sets,
                        size_t nsets)
{
    lsa_diag d;
    lsa_diag_init(&d);
    lsa_model m;
    int status = lsa_model_load_text(NAME, text, len, f->registry, sets, nsets, &m, &d);
    int ok = status == 0 ? d.errors == 0
                         : d.errors > 0 && test_model_is_empty(&m) &&
                               (nsets > 0 || test_diag_all_positioned(&d, NAME));
    if (!ok) {
        fprintf(stderr, "input (%zu bytes):\n%.*s\n", len, (int)len, text);
        test_diag_print(&d);
    }
    lsa_model_free(&m);
    lsa_diag_free(&d);
    assert_true(ok);
    return status;
}

static void test_prefixes(void **state)
{
    const fixture *f = *state;
    size_t loaded = 0;
    for (size_t n = 0; n <= f->len; n++) loaded += load_damaged(f, f->text, n, NULL, 0) == 0;
    assert_true(loaded >= 1); /* at least the whole file */
}

static void test_byte_replacements(void **state)
{
    const fixture *f = *state;
    static const char bytes[] = "{}[]:,-?&*!|>'\"#%@`\t\n \x01\xff=(.0";
    char *copy = malloc(f->len + 1);
    assert_non_null(copy);
    for (size_t i = 0; i < f->len; i++) {
        for (size_t b = 0; b < sizeof bytes - 1; b++) {
            memcpy(copy, f->text, f->len);
            copy[i] = bytes[b];
            load_damaged(f, copy, f->len, NULL, 0);
        }
        memcpy(copy, f->text, f->len);
        copy[i] = '\0'; /* an embedded NUL */
        load_damaged(f, copy, f->len, NULL, 0);
    }
    free(copy);
}

static void test_damaged_sets(void **state)
{
    const fixture *f = *state;
    static const char *const sets[] = {
        "",
        "=",
        ".",
        ".=",
        "=.",
        "a.b.c=1",
        "latch..mu=1",
        "latch.mu==1",
        "latch.mu=1=2",
        "solver.=1",
        "solver.samples=1e300",
        "solver.max_steps=-1",
        "latch.mu=\"0.1\"",
        "latch.mu=[0.1]",
        "spring.F_max=+.inf",
        "\xff.\xff=\xff",
        "latch.radius==",
        "latch.radius== (",
        "latch.radius==)",
        "latch.radius== load.mass",
        "load.mass== latch.radius",
        "latch.radius== latch.radius",
        "latch.radius== 1e400",
        "latch.radius== sqrt(-1)",
        "latch.radius== \xff",
        "latch.radius== s",
        "latch.radius== a.b.c",
        "latch.radius== loading_motor.plugin",
        "latch.radius== solver.rtol",
        "latch.radius===",
        "latch.radius== 2 $ 3",
    };
    for (size_t i = 0; i < sizeof sets / sizeof sets[0]; i++)
        load_damaged(f, f->text, f->len, &sets[i], 1);
    load_damaged(f, f->text, f->len, sets, sizeof sets / sizeof sets[0]);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_prefixes),
        cmocka_unit_test(test_byte_replacements),
        cmocka_unit_test(test_damaged_sets),
    };
    int failed = cmocka_run_group_tests_name("table-a1.yaml", tests, group_setup, group_teardown);
    return failed +
           cmocka_run_group_tests_name("sweep-flow.yaml", tests, group_setup_sweep, group_teardown);
}
