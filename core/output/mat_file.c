/* mat_file.c — see mat_file.h.  libmatio is called through lamsa-mat.so
 * (mat_module.h), loaded by the first value built. */
#define _DEFAULT_SOURCE
#include "output/mat_file.h"

#include <ctype.h>
#include <errno.h>
#include <pthread.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "lamsa_config.h"
#include "base/json_string.h"
#include "output/mat_module.h"

/* MATLAB's longest variable and field name (namelengthmax). */
#define NAME_MAX_MAT 63

/* The module, loaded once: its table, or NULL and why. */
static pthread_once_t module_once = PTHREAD_ONCE_INIT;
static const lsa_mat_module *module;
static lsa_diag module_diag;

static void load_module(void)
{
    lsa_diag_init(&module_diag);
    module = lsa_module_load(LSA_MAT_MODULE_FILE, LSA_MAT_MODULE_SYMBOL, LSA_MAT_MODULE_VERSION,
                             sizeof(lsa_mat_module), &module_diag);
}

/* The module's table, or NULL (its error in module_diag). */
static const lsa_mat_module *mat(void)
{
    pthread_once(&module_once, load_module);
    return module;
}

int lsa_mat_load(lsa_diag *d)
{
    if (mat()) return 0;
    lsa_diag_append(d, &module_diag);
    return -1;
}

lsa_mat *lsa_mat_struct(void) { return mat() ? mat()->structure(1, 1, NULL) : NULL; }

lsa_mat *lsa_mat_column(const double *v, size_t n)
{
    return mat() ? mat()->doubles(v, n, 1) : NULL;
}

lsa_mat *lsa_mat_number(double v) { return lsa_mat_column(&v, 1); }

lsa_mat *lsa_mat_empty(void) { return lsa_mat_column(NULL, 0); }

/* The code point of the well-formed UTF-8 sequence of n bytes at s. */
static uint32_t code_point(const unsigned char *s, size_t n)
{
    static const unsigned char lead_bits[] = {0, 0x7F, 0x1F, 0x0F, 0x07};
    uint32_t c = s[0] & lead_bits[n];
    for (size_t i = 1; i < n; i++) c = c << 6 | (s[i] & 0x3Fu);
    return c;
}

/* Text as MATLAB keeps it, UTF-16 code units (miUINT16, which Octave
 * reads back as UTF-8; libmatio's 8-bit text is mis-sized when
 * compressed, and Octave counts miUTF8 in bytes where MATLAB counts
 * characters): a byte that does not begin a well-formed UTF-8 sequence
 * becomes U+FFFD, as in JSON (json_string.h). */
lsa_mat *lsa_mat_string(const char *text)
{
    size_t units = 0;
    uint16_t *utf16 = malloc((2 * strlen(text) + 1) * sizeof *utf16);
    for (const unsigned char *s = (const unsigned char *)text; utf16 && *s;) {
        size_t n = lsa_utf8_length(s);
        uint32_t c = n ? code_point(s, n) : 0xFFFD;
        if (c > 0xFFFF) { /* a surrogate pair (RFC 2781, section 2.1) */
            utf16[units++] = (uint16_t)(0xD800 + ((c - 0x10000) >> 10));
            c = 0xDC00 + ((c - 0x10000) & 0x3FF);
        }
        utf16[units++] = (uint16_t)c;
        s += n ? n : 1;
    }
    if (!utf16) return NULL;
    lsa_mat *v = mat() ? mat()->utf16(utf16, units ? 1 : 0, units) : NULL;
    free(utf16);
    return v;
}

lsa_mat *lsa_mat_strings(const char *const *texts, size_t n)
{
    lsa_mat *cell = mat() ? mat()->cell(n, 1) : NULL;
    for (size_t i = 0; cell && i < n; i++) {
        lsa_mat *s = lsa_mat_string(texts[i]);
        if (!s) {
            mat()->free(cell);
            return NULL;
        }
        mat()->cell_set(cell, i, s);
    }
    return cell;
}

lsa_mat *lsa_mat_struct_array(size_t n, const char *const *fields)
{
    return mat() ? mat()->structure(1, n, fields) : NULL;
}

void lsa_mat_free(lsa_mat *v)
{
    if (v) mat()->free(v); /* a value means the module is loaded */
}

/* name as a field name (mat_file.h's rule), into field. */
static void field_name(const char *name, char field[NAME_MAX_MAT + 1])
{
    size_t n = 0;
    if (!isalpha((unsigned char)name[0])) field[n++] = 'x';
    for (const char *c = name; *c && n < NAME_MAX_MAT; c++)
        field[n++] = isalnum((unsigned char)*c) || *c == '_' ? *c : '_';
    field[n] = '\0';
}

static int has_field(lsa_mat *s, const char *field)
{
    for (unsigned k = 0; k < mat()->field_count(s); k++)
        if (strcmp(mat()->field_name(s, k), field) == 0) return 1;
    return 0;
}

int lsa_mat_put(lsa_mat *s, const char *name, lsa_mat *value)
{
    if (!value) return -1;
    char base[NAME_MAX_MAT + 1], field[NAME_MAX_MAT + 1];
    field_name(name, base);
    snprintf(field, sizeof field, "%s", base);
    for (int n = 2; has_field(s, field); n++) {
        char suffix[16];
        int len = snprintf(suffix, sizeof suffix, "_%d", n);
        snprintf(field, sizeof field, "%.*s%s", NAME_MAX_MAT - len, base, suffix);
    }
    if (mat()->add_field(s, field) != 0) {
        mat()->free(value);
        return -1;
    }
    mat()->set_field(s, field, 0, value);
    return 0;
}

int lsa_mat_set(lsa_mat *array, size_t i, const char *field, lsa_mat *value)
{
    if (!value) return -1;
    lsa_mat_free(mat()->set_field(array, field, i, value));
    return 0;
}

static int failed(const lsa_atomic_file *a, lsa_diag *d, const char *why)
{
    lsa_diag_error(d, (lsa_pos){a->path, 0, 0}, "cannot be written: %s", why);
    return -1;
}

int lsa_mat_write(lsa_atomic_file *a, lsa_mat *vars, lsa_diag *d)
{
    if (lsa_mat_load(d) != 0) return -1;
    const char *header = "MATLAB 5.0 MAT-file, written by lamsa " LAMSA_VERSION;
    errno = 0;
    if (mat()->write(a->tmp_path, header, vars) != 0)
        return failed(a, d, strerror(errno ? errno : EIO));
    if (mat()->read_back(a->tmp_path, vars) != 0)
        return failed(a, d, "the file read back is incomplete (a full disk, a file size limit?)");
    return lsa_atomic_close(a, d);
}
