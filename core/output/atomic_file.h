/* atomic_file.h — an output file written under a unique temporary name in
 * its target directory and renamed into place, so that no half-written
 * file is ever left under its final name, no file or symlink planted at
 * the temporary name is followed, and two writers into one directory do
 * not mix their files.  Every failure is a message naming the file. */
#ifndef LSA_OUTPUT_ATOMIC_FILE_H
#define LSA_OUTPUT_ATOMIC_FILE_H

#include <stdio.h>

#include "base/diag.h"

typedef struct lsa_atomic_file {
    FILE *f;        /* the temporary, open for writing; NULL once closed */
    char *path;     /* the final name                                    */
    char *tmp_path; /* DIR/.tmp-NAME.XXXXXX beside it                    */
} lsa_atomic_file;

/* A new file named `tmp` beside `path` (its directory, a hidden name made
 * unique by mkstemp: created with O_EXCL, so never an existing file or a
 * symlink), mode 0666 less the umask.  Returns its descriptor and sets
 * *tmp (malloc'd), or -1 with errno set. */
int lsa_temp_beside(const char *path, char **tmp);

/* Opens a temporary for dir/name (dir NULL: name is the whole path).
 * 0, or -1 with a message. */
int lsa_atomic_open(lsa_atomic_file *a, const char *dir, const char *name, lsa_diag *d);
/* Flushes the written text to the disk (fflush, fsync), keeping the file
 * open.  0, or -1 with a message. */
int lsa_atomic_sync(lsa_atomic_file *a, lsa_diag *d);
/* Syncs and closes the temporary.  0, or -1 with a message. */
int lsa_atomic_close(lsa_atomic_file *a, lsa_diag *d);
/* Gives the temporary its final name: replacing a file there (rename), or
 * only if there is none (link; EEXIST when there is).  The temporary name
 * is removed either way.  0, or -1 with errno set and, unless the file
 * exists and !replace, a message. */
int lsa_atomic_publish(lsa_atomic_file *a, int replace, lsa_diag *d);
/* Closes and removes the temporary (if any) and frees the names. */
void lsa_atomic_abort(lsa_atomic_file *a);
/* Frees the names; the stream (if open) is the caller's now. */
FILE *lsa_atomic_release(lsa_atomic_file *a);

/* Locks directory `dir` (flock, waiting) for giving a set of files their
 * names, so that two writers of the same set into one directory leave
 * one's whole set, not a mix.  The descriptor to close (unlocking), or -1
 * with a message. */
int lsa_dir_lock(const char *dir, lsa_diag *d);

#endif
