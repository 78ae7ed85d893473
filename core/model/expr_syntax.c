/* expr_syntax.c — an expression's tokens, grammar and names; see
 * expr_syntax.h. */
#include "expr_syntax.h"

#include <ctype.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "number.h"
#include "suggest.h"

static const char *const functions[] = {
    "exp",   "log",   "sqrt",  "sin",   "cos",   "tan",   "cot",  "sec",
    "csc",   "asin",  "acos",  "atan",  "acot",  "asec",  "acsc", "sinh",
    "cosh",  "tanh",  "coth",  "sech",  "csch",  "asinh", "acosh", "atanh",
    "acoth", "asech", "acsch", "abs",   "step",  "delta", "nandelta", "erf",
};

static const char *const constants[] = {
    "e",  "log2e", "log10e", "ln2",      "ln10",  "pi",     "pi_2",
    "pi_4", "1_pi", "2_pi",  "2_sqrtpi", "sqrt2", "sqrt1_2",
};

#define COUNT(a) (sizeof a / sizeof a[0])

typedef enum tok_kind {
    TOK_END,
    TOK_NUMBER,
    TOK_CONSTANT,
    TOK_FUNCTION,
    TOK_NAME,
    TOK_OPERATOR, /* + - * / ^ */
    TOK_OPEN,
    TOK_CLOSE,
    TOK_BAD
} tok_kind;

typedef struct token {
    tok_kind kind;
    size_t start, len;
    int dotted; /* a NAME "role.param" */
} token;

typedef struct scanner {
    const char *text;
    size_t pos;   /* where the next token starts (after white space)     */
    token tok;    /* the current token                                   */
    lsa_expr_parse *out;
    size_t out_len, names_cap;
    lsa_text *why;
} scanner;

static int in_list(const char *word, size_t len, const char *const *list,
                   size_t n)
{
    for (size_t i = 0; i < n; i++)
        if (strlen(list[i]) == len && memcmp(list[i], word, len) == 0)
            return 1;
    return 0;
}

int lsa_expr_is_keyword(const char *word)
{
    size_t n = strlen(word);
    return in_list(word, n, functions, COUNT(functions))
           || in_list(word, n, constants, COUNT(constants));
}

static int ident_start(char c) { return isalpha((unsigned char)c) || c == '_'; }
static int ident_char(char c) { return isalnum((unsigned char)c) || c == '_'; }

static size_t ident_len(const char *s)
{
    if (!ident_start(*s))
        return 0;
    size_t n = 1;
    while (ident_char(s[n]))
        n++;
    return n;
}

int lsa_expr_is_identifier(const char *word)
{
    size_t n = ident_len(word);
    return n > 0 && word[n] == '\0';
}

/* The longest constant that starts with a digit ("2_sqrtpi") at s. */
static size_t digit_constant_len(const char *s)
{
    size_t best = 0;
    for (size_t i = 0; i < COUNT(constants); i++) {
        size_t n = strlen(constants[i]);
        if (isdigit((unsigned char)constants[i][0]) && n > best
            && strncmp(s, constants[i], n) == 0)
            best = n;
    }
    return best;
}

static token scan_digits(const char *s)
{
    size_t number = lsa_number_prefix(s), constant = digit_constant_len(s);
    if (number == 0 && constant == 0)
        return (token){TOK_BAD, 0, 1, 0};
    if (constant > number)
        return (token){TOK_CONSTANT, 0, constant, 0};
    return (token){TOK_NUMBER, 0, number, 0};
}

static token scan_word(const char *s)
{
    size_t n = ident_len(s);
    if (in_list(s, n, functions, COUNT(functions)))
        return (token){TOK_FUNCTION, 0, n, 0};
    if (in_list(s, n, constants, COUNT(constants)))
        return (token){TOK_CONSTANT, 0, n, 0};
    if (s[n] == '.' && ident_start(s[n + 1]))
        return (token){TOK_NAME, 0, n + 1 + ident_len(s + n + 1), 1};
    return (token){TOK_NAME, 0, n, 0};
}

static token scan_at(const char *s)
{
    if (*s == '\0')
        return (token){TOK_END, 0, 0, 0};
    if (isdigit((unsigned char)*s) || *s == '.')
        return scan_digits(s);
    if (ident_start(*s))
        return scan_word(s);
    if (strchr("+-*/^", *s))
        return (token){TOK_OPERATOR, 0, 1, 0};
    if (*s == '(')
        return (token){TOK_OPEN, 0, 1, 0};
    if (*s == ')')
        return (token){TOK_CLOSE, 0, 1, 0};
    return (token){TOK_BAD, 0, 1, 0};
}

static void advance(scanner *sc)
{
    sc->pos += sc->tok.len;
    while (isspace((unsigned char)sc->text[sc->pos]))
        sc->pos++;
    sc->tok = scan_at(sc->text + sc->pos);
    sc->tok.start = sc->pos;
}

/* ---- output: the rewritten text and the names ---- */

static void emit(scanner *sc)
{
    const token *t = &sc->tok;
    char *dst = sc->out->rewritten + sc->out_len;
    for (size_t i = 0; i < t->len; i++) {
        char c = sc->text[t->start + i];
        if (c == '.' && t->kind == TOK_NAME) {
            *dst++ = '_';
            *dst++ = '_';
        } else {
            *dst++ = c;
        }
    }
    *dst++ = ' ';
    *dst = '\0';
    sc->out_len = (size_t)(dst - sc->out->rewritten);
}

static char *symbol_of(const char *name)
{
    char *symbol = malloc(2 * strlen(name) + 1), *dst = symbol;
    if (!symbol)
        return NULL;
    for (; *name; name++) {
        if (*name == '.') {
            *dst++ = '_';
            *dst++ = '_';
        } else {
            *dst++ = *name;
        }
    }
    *dst = '\0';
    return symbol;
}

static int known_name(const lsa_expr_parse *p, const char *s, size_t len)
{
    for (size_t i = 0; i < p->nnames; i++)
        if (strlen(p->names[i]) == len && memcmp(p->names[i], s, len) == 0)
            return 1;
    return 0;
}

static int grow_names(scanner *sc)
{
    lsa_expr_parse *p = sc->out;
    if (p->nnames < sc->names_cap)
        return 0;
    size_t cap = sc->names_cap ? 2 * sc->names_cap : 8;
    char **names = realloc(p->names, cap * sizeof *names);
    if (names)
        p->names = names;
    char **symbols = names ? realloc(p->symbols, cap * sizeof *symbols) : NULL;
    if (symbols)
        p->symbols = symbols;
    if (!names || !symbols)
        return -1;
    sc->names_cap = cap;
    return 0;
}

static int fail(scanner *sc, const char *message)
{
    lsa_text_addf(sc->why, "%s", message);
    return -1;
}

static int add_name(scanner *sc)
{
    const char *s = sc->text + sc->tok.start;
    size_t len = sc->tok.len;
    lsa_expr_parse *p = sc->out;
    if (known_name(p, s, len))
        return 0;
    if (grow_names(sc) != 0)
        return fail(sc, "out of memory");
    char *name = malloc(len + 1);
    if (!name)
        return fail(sc, "out of memory");
    memcpy(name, s, len);
    name[len] = '\0';
    char *symbol = symbol_of(name);
    if (!symbol) {
        free(name);
        return fail(sc, "out of memory");
    }
    p->names[p->nnames] = name;
    p->symbols[p->nnames++] = symbol;
    return 0;
}

/* ---- the grammar ---- */

/* " at 'REST'" or " at the end". */
static void add_where(scanner *sc)
{
    const char *rest = sc->text + sc->tok.start;
    if (sc->tok.kind == TOK_END) {
        lsa_text_addf(sc->why, " at the end");
        return;
    }
    lsa_text_addf(sc->why, " at ");
    lsa_text_quote(sc->why, rest, strlen(rest));
}

static int unexpected_character(scanner *sc)
{
    const char *s = sc->text + sc->tok.start;
    size_t n = 1;
    while (((unsigned char)s[n] & 0xC0u) == 0x80u)
        n++; /* the whole UTF-8 character */
    lsa_text_addf(sc->why, "unexpected character ");
    lsa_text_quote(sc->why, s, n);
    return -1;
}

static int expected(scanner *sc, const char *what)
{
    if (sc->tok.kind == TOK_BAD)
        return unexpected_character(sc);
    lsa_text_addf(sc->why, "expected %s", what);
    add_where(sc);
    return -1;
}

#define OPERAND "a number, a name or '('"

static int parse_expression(scanner *sc);

/* "(" expression ")", the "(" being the current token. */
static int parse_parenthesised(scanner *sc)
{
    emit(sc);
    advance(sc);
    if (parse_expression(sc) != 0)
        return -1;
    if (sc->tok.kind != TOK_CLOSE)
        return expected(sc, "')'");
    emit(sc);
    advance(sc);
    return 0;
}

static int parse_function(scanner *sc)
{
    size_t start = sc->tok.start, len = sc->tok.len;
    emit(sc);
    advance(sc);
    if (sc->tok.kind == TOK_OPEN)
        return parse_parenthesised(sc);
    lsa_text_addf(sc->why, "expected '(' after the function '%.*s' (write "
                           "%.*s(x))",
                  (int)len, sc->text + start, (int)len, sc->text + start);
    return -1;
}

/* A name followed by "(": not one of libmatheval's functions. */
static int unknown_function(scanner *sc, size_t start, size_t len)
{
    char word[64];
    snprintf(word, sizeof word, "%.*s", (int)len, sc->text + start);
    lsa_names names;
    lsa_names_init(&names);
    for (size_t i = 0; i < COUNT(functions); i++)
        lsa_names_add(&names, functions[i]);
    lsa_text_addf(sc->why, "unknown function ");
    lsa_text_quote(sc->why, sc->text + start, len);
    lsa_text_suggestion(sc->why, word, &names, "functions");
    lsa_names_free(&names);
    return -1;
}

static int parse_name(scanner *sc)
{
    size_t start = sc->tok.start, len = sc->tok.len;
    if (add_name(sc) != 0)
        return -1;
    emit(sc);
    advance(sc);
    return sc->tok.kind == TOK_OPEN ? unknown_function(sc, start, len) : 0;
}

static int parse_operand(scanner *sc)
{
    switch (sc->tok.kind) {
    case TOK_NAME:
        return parse_name(sc);
    case TOK_NUMBER:
    case TOK_CONSTANT:
        emit(sc);
        advance(sc);
        return 0;
    case TOK_FUNCTION:
        return parse_function(sc);
    case TOK_OPEN:
        return parse_parenthesised(sc);
    default:
        return expected(sc, OPERAND);
    }
}

static int is_minus(const scanner *sc)
{
    return sc->tok.kind == TOK_OPERATOR && sc->text[sc->tok.start] == '-';
}

static int parse_expression(scanner *sc)
{
    for (;;) {
        while (is_minus(sc)) {
            emit(sc);
            advance(sc);
        }
        if (parse_operand(sc) != 0)
            return -1;
        if (sc->tok.kind != TOK_OPERATOR)
            break;
        emit(sc);
        advance(sc);
    }
    if (sc->tok.kind == TOK_END || sc->tok.kind == TOK_CLOSE)
        return 0;
    return expected(sc, "an operator (+ - * / ^)");
}

static int parse_all(scanner *sc)
{
    if (sc->tok.kind == TOK_END)
        return fail(sc, "the expression is empty");
    if (parse_expression(sc) != 0)
        return -1;
    if (sc->tok.kind == TOK_CLOSE) {
        lsa_text_addf(sc->why, "unmatched ')'");
        add_where(sc);
        return -1;
    }
    return 0;
}

void lsa_expr_parse_free(lsa_expr_parse *p)
{
    for (size_t i = 0; i < p->nnames; i++) {
        free(p->names[i]);
        free(p->symbols[i]);
    }
    free(p->names);
    free(p->symbols);
    free(p->rewritten);
    memset(p, 0, sizeof *p);
}

int lsa_expr_parse_text(const char *text, lsa_expr_parse *out, lsa_text *why)
{
    memset(out, 0, sizeof *out);
    size_t len = strlen(text);
    if (len > LSA_EXPR_MAX_LEN) {
        lsa_text_addf(why, "the expression is longer than %d characters",
                      LSA_EXPR_MAX_LEN);
        return -1;
    }
    out->rewritten = malloc(2 * len + 2);
    if (!out->rewritten) {
        lsa_text_addf(why, "out of memory");
        return -1;
    }
    out->rewritten[0] = '\0';
    scanner sc = {text, 0, {TOK_END, 0, 0, 0}, out, 0, 0, why};
    advance(&sc);
    if (parse_all(&sc) == 0)
        return 0;
    lsa_expr_parse_free(out);
    return -1;
}
