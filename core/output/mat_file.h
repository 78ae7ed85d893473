/* mat_file.h — MATLAB .mat files (MAT 5, zlib-compressed: what MATLAB
 * calls -v7) written through libmatio, readable by `load` in Octave and
 * MATLAB (docs/octave-matlab.md, "Loading results").  A file's content is
 * built as a tree — structs, numbers, column vectors, strings, cell arrays
 * of strings — then written whole to a temporary beside the file
 * (atomic_file.h), read back, and given its name by lsa_atomic_publish.
 * ±∞ and NaN are stored as they are; text as UTF-16, as MATLAB keeps it.
 * libmatio is lamsa-mat.so's (mat_module.h), loaded by the first call. */
#ifndef LSA_OUTPUT_MAT_FILE_H
#define LSA_OUTPUT_MAT_FILE_H

#include <stddef.h>

#include "base/diag.h"
#include "output/atomic_file.h"

/* A value: libmatio's variable. */
typedef struct matvar_t lsa_mat;

/* Loads lamsa-mat.so if not yet (once per process): 0, or -1 with a
 * message naming the module's path and why it did not load.  A command
 * writing a .mat file calls it before it makes any file; without it the
 * values below are NULL, as when out of memory. */
int lsa_mat_load(lsa_diag *d);

/* Values, each malloc'd (free with lsa_mat_free); NULL when out of memory. */
lsa_mat *lsa_mat_struct(void);                                /* 1x1, no fields yet       */
lsa_mat *lsa_mat_number(double v);                            /* 1x1 double               */
lsa_mat *lsa_mat_column(const double *v, size_t n);           /* n x 1 double, copied     */
lsa_mat *lsa_mat_string(const char *text);                    /* char, 1 x len ('' 0x0)   */
lsa_mat *lsa_mat_strings(const char *const *texts, size_t n); /* n x 1 cellstr    */
lsa_mat *lsa_mat_empty(void);                                 /* [], 0x0 double           */
/* A 1 x n struct array with fields `fields` (NULL-terminated), each
 * element's set with lsa_mat_set. */
lsa_mat *lsa_mat_struct_array(size_t n, const char *const *fields);
void lsa_mat_free(lsa_mat *v);

/* Adds field `name` to struct s with `value` (s takes it; NULL, from a
 * failed allocation, fails).  The field name is `name` with each character
 * other than a letter, digit or '_' made '_', an "x" in front unless it
 * starts with a letter, at most 63 characters, and _2, _3, ... after a
 * name s has already: the rule of the MEX functions' structs
 * (octave/lamsa_mex.c), so that a sweep's fields are lamsa_sweep's.
 * 0, or -1 (value freed). */
int lsa_mat_put(lsa_mat *s, const char *name, lsa_mat *value);
/* Element i of a struct array's field `field`, as lsa_mat_put. */
int lsa_mat_set(lsa_mat *array, size_t i, const char *field, lsa_mat *value);

/* Writes each field of struct `vars` as a variable of that name into the
 * open temporary a (lsa_atomic_open), reads the file back (every variable,
 * decompressed), syncs and closes it; a is then ready for
 * lsa_atomic_publish.  0, or -1 with a message naming a->path. */
int lsa_mat_write(lsa_atomic_file *a, lsa_mat *vars, lsa_diag *d);

#endif
