/* trust.h — may a plugin file be loaded, and loading the very file that
 * was checked (docs/plugin-abi.md, section 17).
 *
 * Loading a plugin runs its code with the user's rights.  Like sshd's
 * StrictModes, a plugin is trusted only if no one but root and the
 * effective user could have written it: the file, its directory and
 * every directory above it up to / belong to root or the effective user
 * and are writable by neither group nor others.  A sticky directory
 * writable by others (like /tmp) fails too: anyone may add to it a
 * directory or file of their own.  Symlinks are followed first (realpath):
 * the chain checked is the target's. */
#ifndef LSA_TRUST_H
#define LSA_TRUST_H

#include "base/diag.h"

/* Checks `dir` (absolute and canonical, as realpath gives it) and every
 * directory above it.  Returns 0, or -1 with the failed check as an error
 * in `diag` (which directory, its owner's uid or its mode; no position:
 * the caller names the plugin or directory). */
int lsa_trust_directories(const char *dir, lsa_diag *diag);

/* How lsa_trust_open failed. */
typedef enum lsa_trust_failure {
    LSA_TRUST_UNREADABLE = 1, /* not resolvable, not a regular file, cannot be opened */
    LSA_TRUST_REFUSED,        /* a check of ownership or mode failed */
} lsa_trust_failure;

/* Opens the plugin file `path` for loading: resolves it (realpath),
 * checks the chain of directories holding the resolved file and the file
 * itself (skipped when !check_trust), opens it read-only and checks the
 * open file (a regular file, the one checked by path, its owner and
 * mode).  Returns the descriptor (close-on-exec) with its resolved path
 * in *real (the caller frees it), or -1 with *failure and an error in
 * `diag` saying why (no position, as above). */
int lsa_trust_open(const char *path, int check_trust, char **real, lsa_diag *diag,
                   lsa_trust_failure *failure);

/* dlopen(RTLD_NOW | RTLD_LOCAL) of the file open as `fd` (from
 * lsa_trust_open; `real` its resolved path), so that the file checked is
 * the file loaded.  The descriptor may be closed afterwards.  Returns the
 * handle, or NULL with the loader's message as an error in `diag` (no
 * position). */
void *lsa_dlopen_fd(int fd, const char *real, lsa_diag *diag);

#endif
