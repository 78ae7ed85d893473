/* expr_syntax.c — an expression parsed by muParser, the checks muParser
 * does not make, and its errors in lamsa's words; see expr_syntax.h. */
#include "expr_syntax.h"

#include <ctype.h>
#include <muParserDLL.h>
#include <stdlib.h>
#include <string.h>

#include "loader.h"
#include "number.h"

typedef struct parse {
    const char *text;
    lsa_expr_parse *out;
    size_t cap;
    double slots[LSA_EXPR_MAX_NAMES + 1]; /* the last: every name beyond */
    int out_of_memory;
    lsa_text *why;
    size_t *where;
} parse;

static int name_char(char c) { return isalnum((unsigned char)c) || c == '_' || c == '.'; }

/* " at 'REST'" or " at the end", and *where. */
static int at(parse *p, size_t offset)
{
    const char *rest = p->text + offset;
    *p->where = offset;
    if (*rest == '\0') {
        lsa_text_addf(p->why, " at the end");
    } else {
        lsa_text_addf(p->why, " at ");
        lsa_text_quote(p->why, rest, strlen(rest));
    }
    return -1;
}

static int unexpected_character(parse *p, size_t offset)
{
    const char *s = p->text + offset;
    size_t n = 1;
    while (((unsigned char)s[n] & 0xC0u) == 0x80u) n++; /* the whole UTF-8 character */
    lsa_text_addf(p->why, "unexpected character ");
    lsa_text_quote(p->why, s, n);
    *p->where = offset;
    return -1;
}

/* ---- before muParser: characters, a^b^c ---- */

static int syntax_char(char c)
{
    return name_char(c) || isspace((unsigned char)c) || strchr("+-*/^()", c);
}

static int power_chain(parse *p, size_t offset)
{
    lsa_text_addf(p->why, "a^b^c needs parentheses: write (a^b)^c or a^(b^c)");
    return at(p, offset);
}

/* chain[d]: a "^" at parenthesis depth d with no other binary operator
 * after it; operand: the last token ends an operand (so a "-" is binary). */
static int check_characters(parse *p)
{
    unsigned char chain[LSA_EXPR_MAX_LEN + 1] = {0};
    size_t depth = 0;
    int operand = 0;
    for (size_t i = 0; p->text[i]; i++) {
        char c = p->text[i];
        size_t number = i == 0 || !name_char(p->text[i - 1]) ? lsa_number_prefix(p->text + i) : 0;
        if (!syntax_char(c)) return unexpected_character(p, i);
        if (number > 0 && c != '-' && c != '+') {
            i += number - 1; /* its exponent's sign is no operator */
            operand = 1;
        } else if (c == '(') {
            chain[++depth] = 0;
            operand = 0;
        } else if (c == ')') {
            depth -= depth > 0;
            operand = 1;
        } else if (c == '^') {
            if (chain[depth]) return power_chain(p, i);
            chain[depth] = 1;
            operand = 0;
        } else if (strchr("+-*/", c)) {
            chain[depth] &= (unsigned char)!operand;
            operand = 0;
        } else if (!isspace((unsigned char)c)) {
            operand = 1;
        }
    }
    return 0;
}

/* ---- the names muParser finds ---- */

/* muParser's variable factory: called once per name, in order. */
static double *new_name(const char *name, void *data)
{
    parse *p = data;
    lsa_expr_parse *o = p->out;
    double *overflow = &p->slots[LSA_EXPR_MAX_NAMES];
    if (o->nnames == p->cap) {
        size_t cap = p->cap ? 2 * p->cap : 8;
        char **grown = realloc(o->names, cap * sizeof *grown);
        if (!grown) {
            p->out_of_memory = 1;
            return overflow;
        }
        o->names = grown;
        p->cap = cap;
    }
    size_t n = strlen(name) + 1;
    char *copy = malloc(n);
    if (!copy) {
        p->out_of_memory = 1;
        return overflow;
    }
    memcpy(copy, name, n);
    size_t k = o->nnames++;
    o->names[k] = copy;
    return k < LSA_EXPR_MAX_NAMES ? &p->slots[k] : overflow;
}

size_t lsa_expr_name_offset(const char *text, const char *name)
{
    size_t n = strlen(name);
    for (const char *s = strstr(text, name); s; s = strstr(s + 1, name))
        if ((s == text || !name_char(s[-1])) && !name_char(s[n])) return (size_t)(s - text);
    return 0;
}

/* IDENT or IDENT.IDENT */
static int well_formed(const char *name)
{
    const char *dot = strchr(name, '.');
    if (!dot) return lsa_expr_is_identifier(name);
    char head[LSA_EXPR_MAX_LEN + 1];
    size_t n = (size_t)(dot - name);
    memcpy(head, name, n);
    head[n] = '\0';
    return lsa_expr_is_identifier(head) && lsa_expr_is_identifier(dot + 1);
}

static int check_names(parse *p)
{
    for (size_t i = 0; i < p->out->nnames; i++) {
        const char *name = p->out->names[i];
        size_t offset = lsa_expr_name_offset(p->text, name);
        if (lsa_expr_is_function(name)) {
            lsa_text_addf(p->why,
                          "expected '(' after the function '%s' "
                          "(write %s(x))",
                          name, name);
            *p->where = offset + strlen(name);
            return -1;
        }
        if (!well_formed(name)) {
            lsa_text_addf(p->why, "invalid name ");
            lsa_text_quote(p->why, name, strlen(name));
            lsa_text_addf(p->why, " (a name is a free variable of the sweep or "
                                  "SECTION.PARAMETER)");
            *p->where = offset;
            return -1;
        }
    }
    return 0;
}

/* ---- muParser's errors ---- */

/* Codes of muParser's errors (mu::EErrorCodes in muParserDef.h, which is
 * C++ only; stable since muParser 2.2). */
enum {
    ecUNEXPECTED_OPERATOR = 0,
    ecUNASSIGNABLE_TOKEN = 1,
    ecUNEXPECTED_EOF = 2,
    ecUNEXPECTED_VAL = 5,
    ecUNEXPECTED_VAR = 6,
    ecUNEXPECTED_PARENS = 7,
    ecMISSING_PARENS = 11,
    ecUNEXPECTED_FUN = 12,
    ecEMPTY_EXPRESSION = 25,
    ecINVALID_CHARACTERS_FOUND = 38
};

#define OPERAND "a number, a name or '('"
#define OPERATOR "an operator (+ - * / ^)"

static int unknown_function(parse *p, size_t start, size_t len)
{
    char word[LSA_EXPR_MAX_LEN + 1];
    memcpy(word, p->text + start, len);
    word[len] = '\0';
    lsa_names names;
    lsa_names_init(&names);
    lsa_expr_function_names(&names);
    lsa_text_addf(p->why, "unknown function ");
    lsa_text_quote(p->why, word, len);
    lsa_text_suggestion(p->why, word, &names, "functions");
    lsa_names_free(&names);
    *p->where = start;
    return -1;
}

/* A "(" or ")" muParser did not expect at `offset`. */
static int parenthesis(parse *p, size_t offset)
{
    size_t end = offset; /* of what comes before it */
    while (end > 0 && isspace((unsigned char)p->text[end - 1])) end--;
    int after_operand = end > 0 && (name_char(p->text[end - 1]) || p->text[end - 1] == ')');
    if (p->text[offset] == ')') {
        if (after_operand)
            lsa_text_addf(p->why, "unmatched ')'");
        else
            lsa_text_addf(p->why, "expected %s", OPERAND);
        return at(p, offset);
    }
    size_t start = end;
    while (start > 0 && name_char(p->text[start - 1])) start--;
    if (start < end && !isdigit((unsigned char)p->text[start]) && p->text[start] != '.')
        return unknown_function(p, start, end - start);
    lsa_text_addf(p->why, "expected %s", OPERATOR);
    return at(p, offset);
}

/* A name right after a number ("10 g"): a unit, which expressions do not
 * take (they compute in SI units). */
static int unit_after_number(const char *text, size_t offset)
{
    size_t end = offset;
    while (end > 0 && isspace((unsigned char)text[end - 1])) end--;
    return end < offset && isalpha((unsigned char)text[offset]) &&
           isdigit((unsigned char)text[end - 1]);
}

static int muparser_error(parse *p, int code, int pos)
{
    size_t len = strlen(p->text);
    size_t offset = pos < 0 || (size_t)pos > len ? len : (size_t)pos;
    switch (code) {
    case ecMISSING_PARENS: lsa_text_addf(p->why, "expected ')'"); return at(p, len);
    case ecUNEXPECTED_EOF: lsa_text_addf(p->why, "expected %s", OPERAND); return at(p, len);
    case ecEMPTY_EXPRESSION:
        lsa_text_addf(p->why, "the expression is empty");
        *p->where = 0;
        return -1;
    case ecUNEXPECTED_PARENS: return parenthesis(p, offset);
    case ecUNEXPECTED_VAL:
    case ecUNEXPECTED_VAR:
    case ecUNEXPECTED_FUN:
        lsa_text_addf(p->why, "expected %s", OPERATOR);
        at(p, offset);
        if (unit_after_number(p->text, offset))
            lsa_text_addf(p->why, " (a product is written with '*'; an "
                                  "expression takes no units: it computes "
                                  "in SI units)");
        return -1;
    case ecUNEXPECTED_OPERATOR: /* an infix one's position is after it */
        if (offset > 0 && !strchr("+-*/^", p->text[offset]) && strchr("+-*/^", p->text[offset - 1]))
            offset--;
        lsa_text_addf(p->why, "expected %s", OPERAND);
        return at(p, offset);
    case ecUNASSIGNABLE_TOKEN:
    case ecINVALID_CHARACTERS_FOUND: return unexpected_character(p, offset);
    default:
        lsa_text_addf(p->why, "muParser cannot read it (its error %d)", code);
        return at(p, offset);
    }
}

/* muParser parses (and evaluates, the names at 0) the text, calling
 * new_name for each name. */
static int run_muparser(parse *p, int *code, int *pos)
{
    muParserHandle_t h = lsa_expr_parser_new();
    if (!h) return -1;
    mupSetVarFactory(h, new_name, p);
    mupSetExpr(h, p->text);
    int failed = mupError(h);
    if (!failed) {
        (void)mupEval(h);
        failed = mupError(h);
    }
    *code = failed ? mupGetErrorCode(h) : -1;
    *pos = failed ? mupGetErrorPos(h) : -1;
    mupRelease(h);
    return 0;
}

void lsa_expr_parse_free(lsa_expr_parse *p)
{
    for (size_t i = 0; i < p->nnames; i++) free(p->names[i]);
    free(p->names);
    memset(p, 0, sizeof *p);
}

static int parse_all(parse *p)
{
    if (check_characters(p) != 0) return -1;
    int code = -1, pos = -1;
    if (run_muparser(p, &code, &pos) != 0 || p->out_of_memory) {
        lsa_text_addf(p->why, "out of memory");
        *p->where = 0;
        return -1;
    }
    if (check_names(p) != 0) return -1;
    return code < 0 ? 0 : muparser_error(p, code, pos);
}

static int parse_within_limits(const char *text, lsa_expr_parse *out, lsa_text *why, size_t *where)
{
    if (strlen(text) > LSA_EXPR_MAX_LEN) {
        lsa_text_addf(why, "the expression is longer than %d characters", LSA_EXPR_MAX_LEN);
        return -1;
    }
    parse *p = calloc(1, sizeof *p);
    if (!p) {
        lsa_text_addf(why, "out of memory");
        return -1;
    }
    *p = (parse){text, out, 0, {0}, 0, why, where};
    int status = parse_all(p);
    free(p);
    return status;
}

int lsa_expr_parse_text(const char *text, lsa_expr_parse *out, lsa_diag *diag, size_t *where)
{
    memset(out, 0, sizeof *out);
    *where = 0;
    lsa_text why;
    lsa_text_init(&why);
    if (parse_within_limits(text, out, &why, where) == 0) return 0;
    lsa_expr_parse_free(out);
    lsa_diag_error(diag, (lsa_pos){0}, "%s", lsa_text_str(&why));
    return -1;
}
