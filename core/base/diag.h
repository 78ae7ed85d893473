/* diag.h — collected diagnostics (errors and warnings) for the user.
 *
 * Every layer that can reject input (model file, --set, plugin loader,
 * trust checks, component create, a sweep point's values) reports here
 * instead of printing or filling a string; the CLI prints the collected
 * messages to stderr and picks the exit code.  Messages follow the GNU
 * convention "FILE:LINE:COLUMN: error: TEXT"; each is kept with its
 * severity, so that copying messages (lsa_diag_append) or shipping them
 * between processes (lsa_diag_pack) never re-reads it from the text. */
#ifndef LSA_DIAG_H
#define LSA_DIAG_H

#include <stddef.h>

#include "lamsa/plugin.h"

typedef enum lsa_severity { LSA_SEVERITY_ERROR, LSA_SEVERITY_WARNING } lsa_severity;

/* A position in a source file; line and column are 1-based, 0 = unknown. */
typedef struct lsa_pos {
    const char *file; /* may be NULL (e.g. the command line) */
    int line;
    int column;
} lsa_pos;

typedef struct lsa_diag {
    char **messages;        /* "[POSITION: ]SEVERITY: TEXT" each        */
    lsa_severity *severity; /* each message's                          */
    size_t *text;           /* where each message's TEXT starts        */
    lsa_pos *pos;           /* each message's position (its file copied
                               and owned by the diag)                  */
    size_t count;
    size_t capacity;
    size_t errors; /* messages of severity LSA_SEVERITY_ERROR */
} lsa_diag;

void lsa_diag_init(lsa_diag *d);
void lsa_diag_free(lsa_diag *d);

/* "FILE:LINE:COL: error: ..." (position parts omitted when unknown). */
void lsa_diag_error(lsa_diag *d, lsa_pos pos, const char *format, ...) LAMSA_PRINTF(3, 4);
void lsa_diag_warning(lsa_diag *d, lsa_pos pos, const char *format, ...) LAMSA_PRINTF(3, 4);

/* Copies src's messages, with their severities, to the end of dst's. */
void lsa_diag_append(lsa_diag *dst, const lsa_diag *src);
/* The same, leaving out a message dst already holds (the same text and
 * severity). */
void lsa_diag_append_new(lsa_diag *dst, const lsa_diag *src);

/* Message i without its position and severity: its TEXT. */
const char *lsa_diag_text(const lsa_diag *d, size_t i);
/* The TEXT of the last error recorded, or NULL if there is none — the one
 * line a CSV or JSON row gives as its reason. */
const char *lsa_diag_last_error(const lsa_diag *d);

/* The messages as bytes into out (size bytes), for a worker process's
 * reply to its parent (core/sweep/isolate.h): per message its severity,
 * its position and its TEXT, so that both travel with it.
 * A message that does not fit is left out, with every one after it. */
void lsa_diag_pack(const lsa_diag *d, char *out, size_t size);
/* Adds to d the messages lsa_diag_pack wrote into `in` (size bytes). */
void lsa_diag_unpack(lsa_diag *d, const char *in, size_t size);

/* True if a message containing `needle` was recorded (for tests). */
int lsa_diag_contains(const lsa_diag *d, const char *needle);

#endif
