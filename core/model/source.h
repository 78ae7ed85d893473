/* source.h — reading a model file into memory. */
#ifndef LSA_MODEL_SOURCE_H
#define LSA_MODEL_SOURCE_H

#include <stddef.h>

#include "base/diag.h"

/* Reads all of `path` into a malloc'd *text (NUL-terminated, *len bytes
 * without the NUL).  Returns 0, or -1 after reporting why at `path`. */
int lsa_source_read(const char *path, char **text, size_t *len, lsa_diag *diag);

#endif
