/* expr_language.c — muParser set up as lamsa's expression language: the
 * functions and constants of docs/model-format.md 9.3 (libmatheval's, which
 * the syntax started with) in place of muParser's own, its decimal numbers
 * and names with a dot; see expr_syntax.h. */
#include <ctype.h>
#include <math.h>
#include <muParserDLL.h>
#include <stdlib.h>
#include <string.h>

#include "expr_syntax.h"
#include "number.h"
#include "base/suggest.h"

/* The functions muParser has no equivalent of, defined as libmatheval 1.1
 * defines them (lib/xmath.c). */
static double cot(double x) { return 1 / tan(x); }
static double sec(double x) { return 1 / cos(x); }
static double csc(double x) { return 1 / sin(x); }
static double acot(double x) { return atan(1 / x); }
static double asec(double x) { return acos(1 / x); }
static double acsc(double x) { return asin(1 / x); }
static double coth(double x) { return 1 / tanh(x); }
static double sech(double x) { return 1 / cosh(x); }
static double csch(double x) { return 1 / sinh(x); }
static double acoth(double x) { return 0.5 * log((x + 1) / (x - 1)); }
static double asech(double x) { return acosh(1 / x); }
static double acsch(double x) { return asinh(1 / x); }
static double step(double x) { return x < 0 ? 0 : 1; }
static double delta(double x) { return x == 0 ? INFINITY : 0; }
static double nandelta(double x) { return x == 0 ? NAN : 0; }

typedef struct function {
    const char *name;
    muFun1_t f;
} function;

static const function functions[] = {
    {"exp", exp},           {"log", log},     {"sqrt", sqrt},   {"sin", sin},     {"cos", cos},
    {"tan", tan},           {"cot", cot},     {"sec", sec},     {"csc", csc},     {"asin", asin},
    {"acos", acos},         {"atan", atan},   {"acot", acot},   {"asec", asec},   {"acsc", acsc},
    {"sinh", sinh},         {"cosh", cosh},   {"tanh", tanh},   {"coth", coth},   {"sech", sech},
    {"csch", csch},         {"asinh", asinh}, {"acosh", acosh}, {"atanh", atanh}, {"acoth", acoth},
    {"asech", asech},       {"acsch", acsch}, {"abs", fabs},    {"step", step},   {"delta", delta},
    {"nandelta", nandelta}, {"erf", erf},
};

typedef struct constant {
    const char *name;
    double value;
} constant;

/* As C's M_E, M_LOG2E, ... (glibc math.h). */
static const constant constants[] = {
    {"e", 2.718281828459045235360287471352662498},
    {"log2e", 1.442695040888963407359924681001892137},
    {"log10e", 0.434294481903251827651128918916605082},
    {"ln2", 0.693147180559945309417232121458176568},
    {"ln10", 2.302585092994045684017991454684364208},
    {"pi", 3.141592653589793238462643383279502884},
    {"pi_2", 1.570796326794896619231321691639751442},
    {"pi_4", 0.785398163397448309615660845819875721},
    {"1_pi", 0.318309886183790671537767526745028724},
    {"2_pi", 0.636619772367581343075535053490057448},
    {"2_sqrtpi", 1.128379167095512573896158903121545172},
    {"sqrt2", 1.414213562373095048801688724209698079},
    {"sqrt1_2", 0.707106781186547524400844362104849039},
};

#define COUNT(a) (sizeof a / sizeof a[0])

/* Names: letters, digits, "_" and "." (checked further in expr_syntax.c). */
static const char name_chars[] = "0123456789_.abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ";

static int name_char(char c) { return c && strchr(name_chars, c) != NULL; }

/* A constant starting with a digit ("2_pi", which muParser cannot name),
 * else a decimal number (number.h; "1e400" is inf, where muParser would
 * take it for a name): muParser's value reader, called at each token that
 * may be a value. */
static int read_value(const char *s, int *pos, double *value)
{
    for (size_t i = 0; i < COUNT(constants); i++) {
        size_t n = strlen(constants[i].name);
        if (isdigit((unsigned char)constants[i].name[0]) && strncmp(s, constants[i].name, n) == 0 &&
            !name_char(s[n])) {
            *value = constants[i].value;
            *pos += (int)n;
            return 1;
        }
    }
    size_t n = lsa_number_prefix(s);
    if (n == 0 || s[0] == '-' || s[0] == '+') return 0; /* a sign is an operator */
    *value = strtod(s, NULL);
    *pos += (int)n;
    return 1;
}

void *lsa_expr_parser_new(void)
{
    muParserHandle_t h = mupCreate(muBASETYPE_FLOAT);
    if (!h) return NULL;
    mupDefineNameChars(h, name_chars);
    mupClearFun(h);
    mupClearConst(h);
    for (size_t i = 0; i < COUNT(functions); i++)
        mupDefineFun1(h, functions[i].name, functions[i].f, 1);
    for (size_t i = 0; i < COUNT(constants); i++)
        if (!isdigit((unsigned char)constants[i].name[0]))
            mupDefineConst(h, constants[i].name, constants[i].value);
    mupAddValIdent(h, read_value);
    if (mupError(h)) { /* out of memory */
        mupRelease(h);
        return NULL;
    }
    return h;
}

int lsa_expr_is_function(const char *word)
{
    for (size_t i = 0; i < COUNT(functions); i++)
        if (strcmp(functions[i].name, word) == 0) return 1;
    return 0;
}

int lsa_expr_is_keyword(const char *word)
{
    for (size_t i = 0; i < COUNT(constants); i++)
        if (strcmp(constants[i].name, word) == 0) return 1;
    return lsa_expr_is_function(word);
}

void lsa_expr_function_names(lsa_names *out)
{
    for (size_t i = 0; i < COUNT(functions); i++) lsa_names_add(out, functions[i].name);
}

int lsa_expr_is_identifier(const char *word)
{
    if (!isalpha((unsigned char)*word) && *word != '_') return 0;
    while (isalnum((unsigned char)*word) || *word == '_') word++;
    return *word == '\0';
}
