/* number.c — spelling of YAML scalars; see number.h. */
#include "number.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

static int one_of(const char *text, const char *const *spellings, size_t n)
{
    for (size_t i = 0; i < n; i++)
        if (strcmp(text, spellings[i]) == 0) return 1;
    return 0;
}

static int is_inf_word(const char *s)
{
    static const char *const words[] = {".inf", ".Inf", ".INF"};
    return one_of(s, words, 3);
}

static size_t digits(const char *s)
{
    size_t n = 0;
    while (isdigit((unsigned char)s[n])) n++;
    return n;
}

static size_t exponent(const char *s)
{
    if (*s != 'e' && *s != 'E') return 0;
    size_t n = 1;
    if (s[n] == '+' || s[n] == '-') n++;
    size_t d = digits(s + n);
    return d ? n + d : 0;
}

size_t lsa_number_prefix(const char *text)
{
    size_t n = (*text == '+' || *text == '-') ? 1 : 0;
    size_t whole = digits(text + n);
    n += whole;
    size_t fraction = 0;
    if (text[n] == '.') {
        fraction = digits(text + n + 1);
        if (whole == 0 && fraction == 0) return 0;
        n += 1 + fraction;
    } else if (whole == 0) {
        return 0;
    }
    return n + exponent(text + n);
}

int lsa_number_spells_zero(const char *text)
{
    for (; *text && *text != 'e' && *text != 'E'; text++)
        if (*text >= '1' && *text <= '9') return 0;
    return 1;
}

static lsa_scalar_kind classify_number(const char *text, double *value)
{
    errno = 0;
    char *end = NULL;
    double v = strtod(text, &end);
    if (end != text + strlen(text)) return LSA_SCALAR_OTHER;
    if (errno == ERANGE && isinf(v)) return LSA_SCALAR_OVERFLOW;
    *value = v;
    return LSA_SCALAR_NUMBER;
}

static lsa_scalar_kind with_value(double *value, double v, lsa_scalar_kind kind)
{
    *value = v;
    return kind;
}

static lsa_scalar_kind classify_word(const char *text, double *value)
{
    static const char *const nans[] = {".nan", ".NaN", ".NAN"};
    static const char *const trues[] = {"true", "True", "TRUE"};
    static const char *const falses[] = {"false", "False", "FALSE"};
    static const char *const nulls[] = {"", "~", "null", "Null", "NULL"};
    if (one_of(text, nans, 3)) return with_value(value, NAN, LSA_SCALAR_NAN);
    if (one_of(text, trues, 3)) return with_value(value, 1.0, LSA_SCALAR_TRUE);
    if (one_of(text, falses, 3)) return with_value(value, 0.0, LSA_SCALAR_FALSE);
    if (one_of(text, nulls, 5)) return LSA_SCALAR_NULL;
    return LSA_SCALAR_OTHER;
}

static lsa_scalar_kind classify_inf(const char *text, double *value)
{
    if (is_inf_word(text) || (text[0] == '+' && is_inf_word(text + 1)))
        return with_value(value, INFINITY, LSA_SCALAR_INF);
    if (text[0] == '-' && is_inf_word(text + 1))
        return with_value(value, -INFINITY, LSA_SCALAR_NEG_INF);
    return LSA_SCALAR_OTHER;
}

lsa_scalar_kind lsa_scalar_classify(const char *text, double *value)
{
    *value = NAN;
    size_t prefix = lsa_number_prefix(text);
    if (prefix > 0 && text[prefix] == '\0') return classify_number(text, value);
    lsa_scalar_kind kind = classify_inf(text, value);
    return kind != LSA_SCALAR_OTHER ? kind : classify_word(text, value);
}
