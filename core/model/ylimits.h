/* ylimits.h — limits that keep a hostile model file from exhausting memory
 * or time (docs/model-format.md, section 8).
 *
 * Checked on libyaml's event stream before the document is built, so a
 * file over a limit is refused as soon as the limit is crossed: a "billion
 * laughs" file (aliases of aliases) is never expanded, and a file nested a
 * million levels deep is never loaded into nodes. */
#ifndef LSA_MODEL_YLIMITS_H
#define LSA_MODEL_YLIMITS_H

#include <stddef.h>

#include "base/diag.h"

/* A model file may be at most this many bytes. */
#define LSA_MODEL_MAX_BYTES ((size_t)4 << 20)
/* Mappings and sequences may be nested at most this deep (the top-level
 * mapping is level 1). */
#define LSA_MODEL_MAX_DEPTH 32
/* A document may have at most this many nodes (scalars, mappings and
 * sequences), counting each node again every time an alias repeats it. */
#define LSA_MODEL_MAX_NODES 100000
/* A document may define at most this many anchors. */
#define LSA_MODEL_MAX_ANCHORS 1000

/* Reports the first limit `text` (len bytes of YAML, named `file`) goes
 * over, and a recursive alias (one inside the node it names); returns 0 if
 * there is none, else -1.  YAML syntax errors are left to the loader (this
 * returns 0 when it meets one). */
int lsa_ylimits_check(const char *file, const char *text, size_t len, lsa_diag *diag);

#endif
