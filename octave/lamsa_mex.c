/* lamsa_mex.c — the parts lamsa_run and lamsa_sweep share (lamsa_mex.h). */
#include "lamsa_mex.h"

#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

static char *string_of(const mxArray *a, const char *function, const char *what)
{
    if (!mxIsChar(a)) mexErrMsgIdAndTxt("lamsa:usage", "%s: %s must be a string", function, what);
    return mxArrayToString(a);
}

/* "NAME=VALUE", the value a number (±∞ as YAML's .inf) or text as given. */
static char * override(const mxArray *name, const mxArray *value, const char *function)
{
    char *n = string_of(name, function, "an override's name");
    char text[64];
    const char *v = text;
    if (mxIsChar(value)) {
        v = mxArrayToString(value);
    } else if ((mxIsNumeric(value) || mxIsLogical(value)) && !mxIsComplex(value) &&
               mxGetNumberOfElements(value) == 1) {
        double x = mxGetScalar(value);
        if (isnan(x)) mexErrMsgIdAndTxt("lamsa:usage", "%s: %s is NaN", function, n);
        if (isinf(x))
            snprintf(text, sizeof text, "%s", x > 0 ? ".inf" : "-.inf");
        else
            snprintf(text, sizeof text, "%.17g", x);
    } else {
        mexErrMsgIdAndTxt("lamsa:usage", "%s: the value of %s must be a real scalar or a string",
                          function, n);
    }
    size_t len = strlen(n) + strlen(v) + 2;
    char *set = mxMalloc(len);
    snprintf(set, len, "%s=%s", n, v);
    return set;
}

static void options(const mxArray *o, const char *function, lamsa_mex_call *call)
{
    if (mxGetNumberOfElements(o) != 1)
        mexErrMsgIdAndTxt("lamsa:usage", "%s: the options must be a 1x1 struct", function);
    for (int k = 0; k < mxGetNumberOfFields(o); k++) {
        const char *field = mxGetFieldNameByNumber(o, k);
        const mxArray *v = mxGetFieldByNumber(o, 0, k);
        if (strcmp(field, "plugin_path") == 0) {
            call->plugin_path = string_of(v, function, "options.plugin_path");
        } else if (strcmp(field, "series") == 0) {
            if (!(mxIsNumeric(v) || mxIsLogical(v)) || mxGetNumberOfElements(v) != 1)
                mexErrMsgIdAndTxt("lamsa:usage", "%s: options.series must be true or false",
                                  function);
            call->series = mxGetScalar(v) != 0;
        } else {
            mexErrMsgIdAndTxt("lamsa:usage",
                              "%s: unknown option '%s' (expected plugin_path, series)", function,
                              field);
        }
    }
}

void lamsa_mex_parse(int nrhs, const mxArray *prhs[], const char *function, lamsa_mex_call *call)
{
    memset(call, 0, sizeof *call);
    call->series = 1;
    if (nrhs < 1)
        mexErrMsgIdAndTxt("lamsa:usage", "usage: %s(MODEL, NAME, VALUE, ..., OPTIONS)", function);
    call->model = string_of(prhs[0], function, "MODEL (a model file)");
    int pairs = nrhs - 1;
    if (pairs > 0 && mxIsStruct(prhs[nrhs - 1])) {
        options(prhs[nrhs - 1], function, call);
        pairs--;
    }
    if (pairs % 2 != 0)
        mexErrMsgIdAndTxt("lamsa:usage", "%s: overrides come in NAME, VALUE pairs", function);
    call->nsets = (size_t)pairs / 2;
    call->sets = mxMalloc((call->nsets + 1) * sizeof *call->sets);
    for (size_t i = 0; i < call->nsets; i++)
        call->sets[i] = override(prhs[1 + 2 * i], prhs[2 + 2 * i], function);
}

lamsa_context *lamsa_mex_context(const lamsa_mex_call *call)
{
    lamsa_context *ctx = lamsa_context_new(call->plugin_path);
    if (!ctx) mexErrMsgIdAndTxt("lamsa:memory", "out of memory");
    return ctx;
}

void lamsa_mex_fail(lamsa_context *ctx, const char *id)
{
    size_t len = 1;
    for (size_t i = 0; i < lamsa_message_count(ctx); i++) len += strlen(lamsa_message(ctx, i)) + 1;
    char *text = mxMalloc(len);
    text[0] = '\0';
    for (size_t i = 0; i < lamsa_message_count(ctx); i++) {
        int is_error = 0;
        lamsa_message_parts(ctx, i, &is_error, NULL, NULL, NULL);
        if (!is_error) continue;
        if (text[0]) strcat(text, "\n");
        strcat(text, lamsa_message(ctx, i));
    }
    lamsa_context_free(ctx);
    mexErrMsgIdAndTxt(id, "%s", text[0] ? text : "error: failed (no message)");
}

size_t lamsa_mex_warn(const lamsa_context *ctx, size_t first, int errors_too)
{
    size_t n = lamsa_message_count(ctx);
    for (size_t i = first; i < n; i++) {
        int is_error = 1;
        lamsa_message_parts(ctx, i, &is_error, NULL, NULL, NULL);
        if (!is_error || errors_too)
            mexWarnMsgIdAndTxt("lamsa:warning", "%s", lamsa_message(ctx, i));
    }
    return n;
}

char *lamsa_mex_field_name(const char *name)
{
    size_t n = strlen(name);
    char *field = mxMalloc(n + 2);
    char *out = field;
    if (!isalpha((unsigned char)name[0])) *out++ = 'x';
    for (size_t i = 0; i < n; i++) {
        unsigned char c = (unsigned char)name[i];
        *out++ = isalnum(c) || c == '_' ? (char)c : '_';
    }
    *out = '\0';
    return field;
}

mxArray *lamsa_mex_struct(void) { return mxCreateStructMatrix(1, 1, 0, NULL); }

/* MATLAB's longest field name (namelengthmax). */
#define FIELD_NAME_MAX 63

void lamsa_mex_put(mxArray *s, const char *name, mxArray *value)
{
    char *base = lamsa_mex_field_name(name);
    char field[FIELD_NAME_MAX + 1];
    snprintf(field, sizeof field, "%s", base);
    /* a name another one already took (a sweep variable "point") gets _2, _3, ... */
    for (int n = 2; mxGetFieldNumber(s, field) >= 0; n++) {
        char suffix[16];
        int len = snprintf(suffix, sizeof suffix, "_%d", n);
        snprintf(field, sizeof field, "%.*s%s", FIELD_NAME_MAX - len, base, suffix);
    }
    mxFree(base);
    int k = mxAddField(s, field);
    if (k < 0) mexErrMsgIdAndTxt("lamsa:memory", "out of memory");
    mxSetFieldByNumber(s, 0, k, value);
}

mxArray *lamsa_mex_metrics(const lamsa_simulation *sim, lamsa_system_kind which)
{
    mxArray *m = lamsa_mex_struct();
    for (size_t i = 0; i < lamsa_metric_count(); i++) {
        const char *name = lamsa_metric_name(i, NULL);
        double v;
        if (lamsa_simulation_metric(sim, which, name, &v) == 0)
            lamsa_mex_put(m, name, mxCreateDoubleScalar(v));
    }
    return m;
}
