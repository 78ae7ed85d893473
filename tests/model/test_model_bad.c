/* test_model_bad.c — every file of the bad-model corpus (bad/ (*.yaml)) must
 * fail to load with exactly one error, positioned (file:line:column), whose
 * message contains the file's "# expect: " first line; the model must be
 * left empty.  One cmocka test per file. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "support.h"

#ifndef BAD_MODEL_DIR
#error "BAD_MODEL_DIR must name the corpus directory"
#endif

#define MIN_CORPUS 25
#define PATH_CAP 1024
#define EXPECT_CAP 512

typedef struct corpus_case {
    char name[256];
    char path[PATH_CAP];
    const lsa_registry *registry;
} corpus_case;

static int is_yaml(const char *name)
{
    size_t n = strlen(name);
    return n > 5 && strcmp(name + n - 5, ".yaml") == 0;
}

/* The text after "# expect: " on the first line, trimmed. */
static int read_expect(const char *path, char *expect, size_t cap)
{
    FILE *f = fopen(path, "rb");
    if (!f) return -1;
    char line[EXPECT_CAP + 16];
    int ok = fgets(line, sizeof line, f) != NULL;
    fclose(f);
    static const char prefix[] = "# expect: ";
    if (!ok || strncmp(line, prefix, sizeof prefix - 1) != 0) return -1;
    const char *text = line + sizeof prefix - 1;
    size_t n = strcspn(text, "\r\n");
    while (n > 0 && text[n - 1] == ' ') n--;
    if (n == 0 || n >= cap) return -1;
    memcpy(expect, text, n);
    expect[n] = '\0';
    return 0;
}

/* The expectation pins the position: ":LINE:COLUMN: error: ...". */
static int expect_has_position(const char *expect)
{
    int line = 0, column = 0, used = 0;
    return sscanf(expect, ":%d:%d: error: %n", &line, &column, &used) == 2 && used > 0 &&
           line > 0 && column > 0;
}

static void test_bad_file(void **state)
{
    const corpus_case *c = *state;
    char expect[EXPECT_CAP];
    assert_int_equal(read_expect(c->path, expect, sizeof expect), 0);
    assert_true(expect_has_position(expect));

    lsa_diag d;
    lsa_diag_init(&d);
    lsa_model m;
    int status = lsa_model_load(c->path, c->registry, NULL, 0, &m, &d);
    int found = lsa_diag_contains(&d, expect);
    if (status != -1 || !found || d.errors != 1 || !test_diag_all_positioned(&d, c->path)) {
        fprintf(stderr,
                "%s: status %d, %zu error(s); expected one with\n"
                "  %s\ngot:\n",
                c->name, status, d.errors, expect);
        test_diag_print(&d);
    }
    assert_int_equal(status, -1);
    assert_true(found);
    assert_int_equal(d.errors, 1);
    assert_true(test_diag_all_positioned(&d, c->path));
    assert_true(test_model_is_empty(&m));
    lsa_model_free(&m);
    lsa_diag_free(&d);
}

static int by_name(const void *a, const void *b)
{
    return strcmp(((const corpus_case *)a)->name, ((const corpus_case *)b)->name);
}

/* Lists the corpus into a malloc'd array, sorted by name. */
static corpus_case *list_corpus(const lsa_registry *r, size_t *count)
{
    DIR *dir = opendir(BAD_MODEL_DIR);
    if (!dir) return NULL;
    corpus_case *cases = NULL;
    size_t n = 0, cap = 0;
    struct dirent *e;
    while ((e = readdir(dir)) != NULL) {
        if (!is_yaml(e->d_name) || strlen(e->d_name) >= 256) continue;
        if (n == cap) {
            cap = cap ? 2 * cap : 64;
            corpus_case *grown = realloc(cases, cap * sizeof *grown);
            if (!grown) break;
            cases = grown;
        }
        corpus_case *c = &cases[n++];
        snprintf(c->name, sizeof c->name, "%s", e->d_name);
        snprintf(c->path, sizeof c->path, "%s/%s", BAD_MODEL_DIR, e->d_name);
        c->registry = r;
    }
    closedir(dir);
    if (cases) qsort(cases, n, sizeof *cases, by_name);
    *count = n;
    return cases;
}

int main(void)
{
    lsa_registry *r = test_registry_open();
    size_t n = 0;
    corpus_case *cases = list_corpus(r, &n);
    if (!cases || n < MIN_CORPUS) {
        fprintf(stderr, "corpus %s: %zu files, want at least %d\n", BAD_MODEL_DIR, n, MIN_CORPUS);
        free(cases);
        lsa_registry_close(r);
        return 1;
    }
    struct CMUnitTest *tests = calloc(n, sizeof *tests);
    if (!tests) return 1;
    for (size_t i = 0; i < n; i++) {
        tests[i].name = cases[i].name;
        tests[i].test_func = test_bad_file;
        tests[i].initial_state = &cases[i];
    }
    int failed = _cmocka_run_group_tests("bad_model_corpus", tests, n, NULL, NULL);
    free(tests);
    free(cases);
    lsa_registry_close(r);
    return failed;
}
