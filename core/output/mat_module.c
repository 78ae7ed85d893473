/* mat_module.c — lamsa-mat.so, the module that links libmatio
 * (mat_module.h's table).  It exists for memory: linked into lamsa,
 * libmatio (with HDF5, curl, gnutls, ...) costs every command 7.5 MiB of
 * peak RSS, .mat or not; dlopen'd by mat_file.c when a .mat file is
 * built, it costs only those commands (host/module.h).  No lamsa code
 * and no writable data here: each function is one libmatio call or
 * loop. */
#include <stddef.h>
#include <string.h>

#include <matio.h>

#include "output/mat_module.h"

static matvar_t *structure(size_t rows, size_t cols, const char *const *fields)
{
    size_t dims[2] = {rows, cols};
    return fields ? Mat_VarCreateStruct2(NULL, 2, dims, fields)
                  : Mat_VarCreateStruct(NULL, 2, dims, NULL, 0);
}

static matvar_t *doubles(const double *v, size_t rows, size_t cols)
{
    size_t dims[2] = {rows, cols};
    return Mat_VarCreate(NULL, MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims, (void *)v, 0);
}

static matvar_t *utf16(const uint16_t *units, size_t rows, size_t cols)
{
    size_t dims[2] = {rows, cols};
    return Mat_VarCreate(NULL, MAT_C_CHAR, MAT_T_UINT16, 2, dims, (void *)units, 0);
}

static matvar_t *cell(size_t rows, size_t cols)
{
    size_t dims[2] = {rows, cols};
    return Mat_VarCreate(NULL, MAT_C_CELL, MAT_T_CELL, 2, dims, NULL, 0);
}

static void cell_set(matvar_t *c, size_t i, matvar_t *value) { Mat_VarSetCell(c, (int)i, value); }

static void free_value(matvar_t *v) { Mat_VarFree(v); }

static unsigned field_count(matvar_t *s) { return Mat_VarGetNumberOfFields(s); }

static const char *field_name(matvar_t *s, unsigned k) { return Mat_VarGetStructFieldnames(s)[k]; }

static int add_field(matvar_t *s, const char *field)
{
    return Mat_VarAddStructField(s, field) == 0 ? 0 : -1;
}

static matvar_t *set_field(matvar_t *s, const char *field, size_t i, matvar_t *value)
{
    return Mat_VarSetStructFieldByName(s, field, i, value);
}

/* libmatio's messages (a damaged file read back) are lamsa's to word. */
static void quiet(int level, char *message)
{
    (void)level;
    (void)message;
}

static int write_file(const char *path, const char *header, matvar_t *vars)
{
    Mat_LogInitFunc("lamsa", quiet);
    mat_t *mat = Mat_CreateVer(path, header, MAT_FT_MAT5);
    if (!mat) return -1;
    int rc = 0;
    for (unsigned k = 0; rc == 0 && k < Mat_VarGetNumberOfFields(vars); k++) {
        /* a field's value carries its name (Mat_VarSetStructFieldByName) */
        matvar_t *v = Mat_VarGetStructFieldByIndex(vars, k, 0);
        rc = v->name && Mat_VarWrite(mat, v, MAT_COMPRESSION_ZLIB) == 0 ? 0 : -1;
    }
    if (Mat_Close(mat) != 0) rc = -1;
    return rc;
}

static int read_back(const char *path, matvar_t *vars)
{
    Mat_LogInitFunc("lamsa", quiet);
    mat_t *mat = Mat_Open(path, MAT_ACC_RDONLY);
    if (!mat) return -1;
    int rc = 0;
    char *const *names = Mat_VarGetStructFieldnames(vars);
    for (unsigned k = 0; rc == 0 && k < Mat_VarGetNumberOfFields(vars); k++) {
        matvar_t *v = Mat_VarReadNext(mat);
        rc = v && v->name && strcmp(v->name, names[k]) == 0 ? 0 : -1;
        Mat_VarFree(v);
    }
    Mat_Close(mat);
    return rc;
}

static const lsa_mat_module table = {
    {LSA_MAT_MODULE_VERSION, sizeof(lsa_mat_module)},
    structure,
    doubles,
    utf16,
    cell,
    cell_set,
    free_value,
    field_count,
    field_name,
    add_field,
    set_field,
    write_file,
    read_back,
};

/* The one exported symbol (the module is built with hidden visibility). */
__attribute__((visibility("default"))) const lsa_mat_module *lsa_mat_module_table(void)
{
    return &table;
}
