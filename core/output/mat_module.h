/* mat_module.h — the table of lamsa-mat.so (mat_module.c), the module
 * that links libmatio, which mat_file.c loads the first time a .mat file
 * is built (host/module.h: libmatio is mapped only then).  Values are
 * libmatio's variables, opaque here.  Append-only within a version. */
#ifndef LSA_OUTPUT_MAT_MODULE_H
#define LSA_OUTPUT_MAT_MODULE_H

#include <stddef.h>
#include <stdint.h>

#include "host/module.h"

#define LSA_MAT_MODULE_FILE "lamsa-mat.so"
#define LSA_MAT_MODULE_SYMBOL "lsa_mat_module_table"
#define LSA_MAT_MODULE_VERSION 1u

struct matvar_t;

typedef struct lsa_mat_module {
    lsa_module_header header; /* LSA_MAT_MODULE_VERSION, sizeof(lsa_mat_module) */
    /* rows x cols struct, fields NULL-terminated (NULL: none yet) */
    struct matvar_t *(*structure)(size_t rows, size_t cols, const char *const *fields);
    /* rows x cols double, v copied (NULL when rows * cols is 0) */
    struct matvar_t *(*doubles)(const double *v, size_t rows, size_t cols);
    /* rows x cols char of UTF-16 code units, copied */
    struct matvar_t *(*utf16)(const uint16_t *units, size_t rows, size_t cols);
    struct matvar_t *(*cell)(size_t rows, size_t cols);
    void (*cell_set)(struct matvar_t *cell, size_t i, struct matvar_t *value); /* cell takes it */
    void (*free)(struct matvar_t *v);                                          /* NULL: nothing */
    unsigned (*field_count)(struct matvar_t *s);
    const char *(*field_name)(struct matvar_t *s, unsigned k);
    int (*add_field)(struct matvar_t *s, const char *field); /* 0 or -1 */
    /* Element i's field `field` set to value (s takes it, and names it):
     * the value it replaces, or NULL. */
    struct matvar_t *(*set_field)(struct matvar_t *s, const char *field, size_t i,
                                  struct matvar_t *value);
    /* Each field of struct vars as a variable of its name, compressed,
     * into a new MAT 5 file at path with this header text.  0, or -1
     * (errno says why when the system did). */
    int (*write)(const char *path, const char *header, struct matvar_t *vars);
    /* Whether the file at path holds vars' variables, in order, each read
     * whole (decompressed): 0, or -1. */
    int (*read_back)(const char *path, struct matvar_t *vars);
} lsa_mat_module;

/* The module's one exported symbol, LSA_MAT_MODULE_SYMBOL. */
const lsa_mat_module *lsa_mat_module_table(void);

#endif
