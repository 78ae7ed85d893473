/* mat_file.c — see mat_file.h. */
#define _DEFAULT_SOURCE
#include "output/mat_file.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <matio.h>

#include "lamsa_config.h"
#include "base/json_string.h"

/* MATLAB's longest variable and field name (namelengthmax). */
#define NAME_MAX_MAT 63

lsa_mat *lsa_mat_struct(void)
{
    size_t dims[2] = {1, 1};
    return Mat_VarCreateStruct(NULL, 2, dims, NULL, 0);
}

lsa_mat *lsa_mat_column(const double *v, size_t n)
{
    size_t dims[2] = {n, 1};
    return Mat_VarCreate(NULL, MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims, (void *)v, 0);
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
    size_t dims[2] = {units ? 1 : 0, units};
    lsa_mat *v = Mat_VarCreate(NULL, MAT_C_CHAR, MAT_T_UINT16, 2, dims, utf16, 0);
    free(utf16);
    return v;
}

lsa_mat *lsa_mat_strings(const char *const *texts, size_t n)
{
    size_t dims[2] = {n, 1};
    lsa_mat *cell = Mat_VarCreate(NULL, MAT_C_CELL, MAT_T_CELL, 2, dims, NULL, 0);
    for (size_t i = 0; cell && i < n; i++) {
        lsa_mat *s = lsa_mat_string(texts[i]);
        if (!s) {
            Mat_VarFree(cell);
            return NULL;
        }
        Mat_VarSetCell(cell, (int)i, s);
    }
    return cell;
}

lsa_mat *lsa_mat_struct_array(size_t n, const char *const *fields)
{
    size_t dims[2] = {1, n};
    return Mat_VarCreateStruct2(NULL, 2, dims, fields);
}

void lsa_mat_free(lsa_mat *v) { Mat_VarFree(v); }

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
    char *const *names = Mat_VarGetStructFieldnames(s);
    for (unsigned k = 0; k < Mat_VarGetNumberOfFields(s); k++)
        if (strcmp(names[k], field) == 0) return 1;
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
    if (Mat_VarAddStructField(s, field) != 0) {
        Mat_VarFree(value);
        return -1;
    }
    Mat_VarSetStructFieldByName(s, field, 0, value);
    return 0;
}

int lsa_mat_set(lsa_mat *array, size_t i, const char *field, lsa_mat *value)
{
    if (!value) return -1;
    Mat_VarFree(Mat_VarSetStructFieldByName(array, field, i, value));
    return 0;
}

/* libmatio's messages (a damaged file read back) are lamsa's to word. */
static void quiet(int level, char *message)
{
    (void)level;
    (void)message;
}

static int failed(const lsa_atomic_file *a, lsa_diag *d, const char *why)
{
    lsa_diag_error(d, (lsa_pos){a->path, 0, 0}, "cannot be written: %s", why);
    return -1;
}

/* Every field of vars as a variable, into the temporary.  0 or -1. */
static int write_variables(const lsa_atomic_file *a, lsa_mat *vars)
{
    mat_t *mat = Mat_CreateVer(a->tmp_path, "MATLAB 5.0 MAT-file, written by lamsa " LAMSA_VERSION,
                               MAT_FT_MAT5);
    if (!mat) return -1;
    int rc = 0;
    for (unsigned k = 0; rc == 0 && k < Mat_VarGetNumberOfFields(vars); k++) {
        /* a field's value carries its name (Mat_VarSetStructFieldByName) */
        lsa_mat *v = Mat_VarGetStructFieldByIndex(vars, k, 0);
        rc = v->name && Mat_VarWrite(mat, v, MAT_COMPRESSION_ZLIB) == 0 ? 0 : -1;
    }
    if (Mat_Close(mat) != 0) rc = -1;
    return rc;
}

/* The file read back: each of vars' variables, in order, decompressed. */
static int read_back(const lsa_atomic_file *a, lsa_mat *vars)
{
    mat_t *mat = Mat_Open(a->tmp_path, MAT_ACC_RDONLY);
    if (!mat) return -1;
    int rc = 0;
    char *const *names = Mat_VarGetStructFieldnames(vars);
    for (unsigned k = 0; rc == 0 && k < Mat_VarGetNumberOfFields(vars); k++) {
        lsa_mat *v = Mat_VarReadNext(mat);
        rc = v && v->name && strcmp(v->name, names[k]) == 0 ? 0 : -1;
        Mat_VarFree(v);
    }
    Mat_Close(mat);
    return rc;
}

int lsa_mat_write(lsa_atomic_file *a, lsa_mat *vars, lsa_diag *d)
{
    Mat_LogInitFunc("lamsa", quiet);
    errno = 0;
    if (write_variables(a, vars) != 0) return failed(a, d, strerror(errno ? errno : EIO));
    if (read_back(a, vars) != 0)
        return failed(a, d, "the file read back is incomplete (a full disk, a file size limit?)");
    return lsa_atomic_close(a, d);
}
