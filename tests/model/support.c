/* support.c — shared helpers of the model-loader tests; see support.h. */
#include "support.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

lsa_registry *test_registry_open(void)
{
    const char *dir = getenv("LAMSA_PLUGIN_PATH");
    if (!dir) {
        fprintf(stderr, "LAMSA_PLUGIN_PATH is not set\n");
        exit(1);
    }
    lsa_diag d;
    lsa_diag_init(&d);
    lsa_registry *r = lsa_registry_open(&dir, 1, &d);
    if (!r || d.errors || lsa_registry_count(r) == 0) {
        fprintf(stderr, "cannot open the plugin registry at %s\n", dir);
        test_diag_print(&d);
        exit(1);
    }
    lsa_diag_free(&d);
    return r;
}

void test_diag_print(const lsa_diag *d)
{
    for (size_t i = 0; i < d->count; i++)
        fprintf(stderr, "  | %s\n", d->messages[i]);
}

static int positioned(const char *msg, const char *file)
{
    size_t n = strlen(file);
    if (strncmp(msg, file, n) != 0 || msg[n] != ':')
        return 0;
    int line = 0, column = 0, used = 0;
    if (sscanf(msg + n, ":%d:%d: error: %n", &line, &column, &used) != 2)
        return 0;
    return used > 0 && line > 0 && column > 0;
}

int test_diag_all_positioned(const lsa_diag *d, const char *file)
{
    for (size_t i = 0; i < d->count; i++)
        if (!positioned(d->messages[i], file))
            return 0;
    return 1;
}

int test_model_is_empty(const lsa_model *m)
{
    static const lsa_model zero;
    return memcmp(m, &zero, sizeof zero) == 0;
}

int test_load_text(const lsa_registry *r, const char *file, const char *text,
                   const char *const *sets, size_t nsets, lsa_model *m,
                   lsa_diag *d)
{
    return lsa_model_load_text(file, text, strlen(text), r, sets, nsets, m, d);
}
