/* source.c — reading a model file; see source.h. */
#define _POSIX_C_SOURCE 200809L /* fileno */
#include "source.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "ylimits.h"

#define CHUNK 65536

static int fail(const char *path, int error, lsa_diag *diag)
{
    lsa_diag_error(diag, (lsa_pos){path, 0, 0}, "cannot read model file: %s", strerror(error));
    return -1;
}

/* Grows *buf to hold at least `need` bytes; 0 on success. */
static int reserve(char **buf, size_t *cap, size_t need)
{
    if (need <= *cap) return 0;
    size_t cap2 = *cap ? *cap : CHUNK;
    while (cap2 < need) cap2 *= 2;
    char *grown = realloc(*buf, cap2);
    if (!grown) return -1;
    *buf = grown;
    *cap = cap2;
    return 0;
}

/* Too large: reported without reading (or reading on) the whole file. */
static int too_large(const char *path, lsa_diag *diag)
{
    lsa_diag_error(diag, (lsa_pos){path, 0, 0}, "model file too large (more than %zu bytes, 4 MiB)",
                   LSA_MODEL_MAX_BYTES);
    return -1;
}

/* Reads at most LSA_MODEL_MAX_BYTES + 1 bytes (one more says: too large). */
static int read_all(FILE *f, char **buf, size_t *len)
{
    size_t cap = 0;
    *buf = NULL;
    *len = 0;
    while (*len <= LSA_MODEL_MAX_BYTES) {
        if (reserve(buf, &cap, *len + CHUNK + 1) != 0) return ENOMEM;
        size_t got = fread(*buf + *len, 1, CHUNK, f);
        *len += got;
        if (got < CHUNK) break;
    }
    (*buf)[*len] = '\0';
    return ferror(f) ? (errno ? errno : EIO) : 0;
}

int lsa_source_read(const char *path, char **text, size_t *len, lsa_diag *diag)
{
    *text = NULL;
    *len = 0;
    errno = 0;
    FILE *f = fopen(path, "rb");
    if (!f) return fail(path, errno, diag);
    struct stat st;
    if (fstat(fileno(f), &st) == 0 && S_ISREG(st.st_mode) &&
        (unsigned long long)st.st_size > LSA_MODEL_MAX_BYTES) {
        fclose(f);
        return too_large(path, diag);
    }
    errno = 0;
    int error = read_all(f, text, len);
    fclose(f);
    if (error == 0 && *len > LSA_MODEL_MAX_BYTES) {
        free(*text);
        *text = NULL;
        *len = 0;
        return too_large(path, diag);
    }
    if (error == 0) return 0;
    free(*text);
    *text = NULL;
    *len = 0;
    return fail(path, error, diag);
}
