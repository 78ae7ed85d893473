/* module.h — lamsa's own loadable modules: the libraries a command needs
 * seldom (libmatio for .mat files, output/mat_module.c; libmpi under
 * mpirun, sweep/mpi_module.c), each linked into a small shared module of
 * ours that is loaded on first use, so that a lamsa that does not use
 * them never maps them (libmatio alone brings HDF5, curl and gnutls:
 * 7.5 MiB of peak RSS, docs/cli.md "Where lamsa's files are").  A module
 * exports one function, its table's symbol, returning a const table of
 * plain C functions whose first member is an lsa_module_header; it links
 * no lamsa code. */
#ifndef LSA_HOST_MODULE_H
#define LSA_HOST_MODULE_H

#include <stddef.h>
#include <stdint.h>

#include "base/diag.h"

typedef struct lsa_module_header {
    uint32_t version; /* the table's layout: the module's build          */
    uint32_t size;    /* sizeof the table at the module's build          */
} lsa_module_header;

/* The directory of the modules: $LAMSA_MODULE_DIR if set, else the build
 * tree's when the running lamsa is the build tree's (as the built-in
 * plugins, registry.h), else the installed one (<libdir>/lamsa/modules). */
const char *lsa_module_dir(void);

/* The table of module `file` (in lsa_module_dir()): the file checked as
 * a plugin is (trust.h, always), dlopen'd (RTLD_NOW | RTLD_LOCAL, never
 * closed; the caller loads it once), `symbol` called; its header must say
 * `version` and at least `size` bytes.  NULL with a message naming the
 * module's path and why (the check's or the loader's) otherwise. */
const void *lsa_module_load(const char *file, const char *symbol, uint32_t version, size_t size,
                            lsa_diag *d);

#endif
