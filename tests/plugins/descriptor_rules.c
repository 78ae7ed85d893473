/* descriptor_rules.c — see descriptor_rules.h. */
#include "descriptor_rules.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

/* The host's caps on declared counts (docs/plugin-abi.md §15). */
#define MAX_PARAMS 1024u

#define KNOWN_PARAM_FLAGS                                                                          \
    (LAMSA_PARAM_REQUIRED | LAMSA_PARAM_INF_OK | LAMSA_PARAM_BOOLEAN | LAMSA_PARAM_MIN_EXCLUSIVE | \
     LAMSA_PARAM_MAX_EXCLUSIVE | LAMSA_PARAM_DERIVED)
#define KNOWN_ROLES (LAMSA_ROLE_LOADING | LAMSA_ROLE_UNLATCHING)
#define KNOWN_MOTOR_FLAGS LAMSA_MOTOR_HOLDS_LATCH

int broken_rule(char *why, size_t size, const char *format, ...)
{
    va_list ap;
    va_start(ap, format);
    vsnprintf(why, size, format, ap);
    va_end(ap);
    return 1;
}

int param_value_allowed(const lamsa_param *p, double v)
{
    if (isnan(v)) return (p->flags & LAMSA_PARAM_DERIVED) != 0;
    if (isinf(v) && v > 0 && !(p->flags & LAMSA_PARAM_INF_OK)) return 0;
    if ((p->flags & LAMSA_PARAM_BOOLEAN) && v != 0.0 && v != 1.0) return 0;
    if ((p->flags & LAMSA_PARAM_MIN_EXCLUSIVE) ? !(v > p->min) : !(v >= p->min)) return 0;
    if ((p->flags & LAMSA_PARAM_MAX_EXCLUSIVE) ? !(v < p->max) : !(v <= p->max)) return 0;
    return 1;
}

/* ---- texts ---- */

static int is_letter(char ch)
{
    return ch == '_' || (ch >= 'A' && ch <= 'Z') || (ch >= 'a' && ch <= 'z');
}

static int is_digit(char ch) { return ch >= '0' && ch <= '9'; }

/* [A-Za-z_][A-Za-z0-9_]* */
static int is_identifier(const char *s)
{
    if (!s || !is_letter(*s)) return 0;
    while (*s && (is_letter(*s) || is_digit(*s))) s++;
    return *s == '\0';
}

/* One line of text: non-empty, no newline. */
static int is_line(const char *s) { return s && *s && !strchr(s, '\n'); }

/* MAJOR.MINOR.PATCH, each a run of digits (plugin.h: "1.0.0"). */
static int is_version(const char *s)
{
    if (!s) return 0;
    for (int part = 0; part < 3; part++) {
        if (!is_digit(*s)) return 0;
        while (is_digit(*s)) s++;
        if (*s != (part < 2 ? '.' : '\0')) return 0;
        s++;
    }
    return 1;
}

/* A parameter's doc: one sentence, ending with a full stop. */
static int is_sentence(const char *s)
{
    return is_line(s) && s[0] != ' ' && s[strlen(s) - 1] == '.';
}

/* Length of the SI symbol at s (0 if none): the longest match. */
static size_t si_symbol(const char *s)
{
    static const char *const symbols[] = {"kg", "Pa", "rad", "1", "m", "s", "N", "J", "W"};
    for (size_t i = 0; i < sizeof symbols / sizeof *symbols; i++) {
        size_t n = strlen(symbols[i]);
        if (strncmp(s, symbols[i], n) == 0 && !is_letter(s[n])) return n;
    }
    return 0;
}

int is_si_unit(const char *unit)
{
    if (!unit) return 0;
    const char *s = unit;
    while (*s) {
        size_t n = si_symbol(s);
        if (!n) return 0;
        s += n;
        if (*s == '^') {
            if (!is_digit(*++s)) return 0;
            while (is_digit(*s)) s++;
        }
        if (*s == ' ' || *s == '/') {
            if (!*++s) return 0;
        } else if (*s) {
            return 0;
        }
    }
    return 1;
}

/* ---- the descriptor's head ---- */

/* Built against this header: its major and minor, its descriptor size.
 * Nothing else is read when this fails (the layout may differ). */
static int version_problem(const lamsa_component *c, char *why, size_t size)
{
    if (c->abi_major != LAMSA_ABI_MAJOR || c->abi_minor != LAMSA_ABI_MINOR)
        return broken_rule(why, size, "ABI %u.%u, not this header's %u.%u", c->abi_major,
                           c->abi_minor, LAMSA_ABI_MAJOR, LAMSA_ABI_MINOR);
    if (c->struct_size != sizeof(lamsa_component))
        return broken_rule(why, size, "struct_size %u, not sizeof(lamsa_component) %zu",
                           c->struct_size, sizeof(lamsa_component));
    return 0;
}

static int text_problem(const lamsa_component *c, char *why, size_t size)
{
    if (!is_identifier(c->name))
        return broken_rule(why, size, "the component's name is not an identifier");
    if (!is_version(c->version))
        return broken_rule(why, size, "%s: version is not MAJOR.MINOR.PATCH", c->name);
    if (!is_line(c->summary) || !is_line(c->citation))
        return broken_rule(why, size, "%s: summary or citation missing, empty or not one line",
                           c->name);
    return 0;
}

/* create and destroy; internal states all or none, and only for springs
 * and motors (the host integrates only theirs). */
static int function_problem(const lamsa_component *c, char *why, size_t size)
{
    if (!c->create || !c->destroy)
        return broken_rule(why, size, "%s: create or destroy is NULL", c->name);
    int states =
        (c->state_count != NULL) + (c->state_initial != NULL) + (c->state_derivative != NULL);
    if (states != 0 && states != 3)
        return broken_rule(why, size,
                           "%s: state_count, state_initial, state_derivative not all set", c->name);
    if (states && (c->kind == LAMSA_KIND_LATCH || c->kind == LAMSA_KIND_LOAD))
        return broken_rule(why, size, "%s: a latch or load declares internal states", c->name);
    return 0;
}

/* ---- the kind's table ---- */

/* The table of c's kind as the contract sees it: its declared and its
 * header's size, and whether the functions the host calls are set. */
typedef struct kind_table {
    uint32_t declared;
    size_t size;
    int complete;
    const char *required; /* the functions' names, for a message */
} kind_table;

static kind_table table_of(const lamsa_component *c)
{
    const lamsa_motor_api *m = c->motor;
    const lamsa_spring_api *s = c->spring;
    const lamsa_latch_api *l = c->latch;
    const lamsa_load_api *d = c->load;
    switch (c->kind) {
    case LAMSA_KIND_MOTOR:
        return (kind_table){m->struct_size, sizeof *m, m->force && m->range, "force, range"};
    case LAMSA_KIND_SPRING:
        return (kind_table){s->struct_size, sizeof *s, s->force && s->mass && s->range,
                            "force, mass, range"};
    case LAMSA_KIND_LATCH:
        return (kind_table){l->struct_size, sizeof *l, l->geometry && l->properties,
                            "geometry, properties"};
    default:
        return (kind_table){d->struct_size, sizeof *d, d->effective_mass && d->ema,
                            "effective_mass, ema"};
    }
}

/* A motor's roles: loading, unlatching or both; only the known flags. */
static int motor_problem(const lamsa_component *c, char *why, size_t size)
{
    const lamsa_motor_api *m = c->motor;
    if (!m->roles || (m->roles & ~KNOWN_ROLES))
        return broken_rule(why, size, "%s: motor roles 0x%x are not loading/unlatching bits",
                           c->name, m->roles);
    if (m->flags & ~KNOWN_MOTOR_FLAGS)
        return broken_rule(why, size, "%s: motor flags 0x%x has unknown bits", c->name, m->flags);
    return 0;
}

/* Exactly the table of the descriptor's kind, complete. */
static int kind_problem(const lamsa_component *c, char *why, size_t size)
{
    static const char *const kinds[] = {"?", "motor", "spring", "latch", "load"};
    const void *tables[] = {NULL, c->motor, c->spring, c->latch, c->load};
    if (c->kind < LAMSA_KIND_MOTOR || c->kind > LAMSA_KIND_LOAD)
        return broken_rule(why, size, "%s: unknown kind %u", c->name, c->kind);
    for (uint32_t k = LAMSA_KIND_MOTOR; k <= LAMSA_KIND_LOAD; k++)
        if ((tables[k] != NULL) != (k == c->kind))
            return broken_rule(why, size, "%s: kind %s, but the %s table is %s", c->name,
                               kinds[c->kind], kinds[k], tables[k] ? "set" : "NULL");
    kind_table t = table_of(c);
    if (t.declared != t.size)
        return broken_rule(why, size, "%s: %s table size %u, not %zu", c->name, kinds[c->kind],
                           t.declared, t.size);
    if (!t.complete)
        return broken_rule(why, size, "%s: %s table lacks one of %s", c->name, kinds[c->kind],
                           t.required);
    return c->kind == LAMSA_KIND_MOTOR ? motor_problem(c, why, size) : 0;
}

/* ---- the parameter table ---- */

/* The declared count and entry size, before any entry is read. */
static int table_problem(const lamsa_component *c, char *why, size_t size)
{
    if (c->param_count > MAX_PARAMS)
        return broken_rule(why, size, "%s: param_count %u exceeds %u", c->name, c->param_count,
                           MAX_PARAMS);
    if (c->param_count && !c->params)
        return broken_rule(why, size, "%s: %u parameters but no table", c->name, c->param_count);
    if (c->param_count && c->param_size != sizeof(lamsa_param))
        return broken_rule(why, size, "%s: param_size %u, not sizeof(lamsa_param) %zu", c->name,
                           c->param_size, sizeof(lamsa_param));
    return 0;
}

/* Name, unit, doc, flags, bounds and default of one entry. */
static int entry_problem(const lamsa_component *c, const lamsa_param *p, char *why, size_t size)
{
    if (!is_identifier(p->name) || strcmp(p->name, "plugin") == 0)
        return broken_rule(why, size,
                           "%s: a parameter's name is not an identifier, or "
                           "is the reserved 'plugin'",
                           c->name);
    const char *n = p->name;
    if (!is_si_unit(p->unit))
        return broken_rule(why, size, "%s.%s: unit is not an SI unit", c->name, n);
    if (!is_sentence(p->doc))
        return broken_rule(why, size, "%s.%s: doc is not one sentence", c->name, n);
    if (p->flags & ~KNOWN_PARAM_FLAGS)
        return broken_rule(why, size, "%s.%s: unknown flag bits 0x%x", c->name, n,
                           p->flags & ~KNOWN_PARAM_FLAGS);
    if ((p->flags & LAMSA_PARAM_REQUIRED) && (p->flags & LAMSA_PARAM_DERIVED))
        return broken_rule(why, size, "%s.%s: both REQUIRED and DERIVED", c->name, n);
    if (!(p->min <= p->max))
        return broken_rule(why, size, "%s.%s: bounds [%g, %g] are empty or NaN", c->name, n, p->min,
                           p->max);
    if ((p->flags & LAMSA_PARAM_BOOLEAN) && !(p->min == 0.0 && p->max == 1.0))
        return broken_rule(why, size, "%s.%s: BOOLEAN, but bounds are not [0, 1]", c->name, n);
    if (!(p->flags & (LAMSA_PARAM_REQUIRED | LAMSA_PARAM_DERIVED)) &&
        !param_value_allowed(p, p->default_value))
        return broken_rule(why, size, "%s.%s: default %g outside its own range", c->name, n,
                           p->default_value);
    return 0;
}

static int params_problem(const lamsa_component *c, char *why, size_t size)
{
    if (table_problem(c, why, size)) return 1;
    for (uint32_t i = 0; i < c->param_count; i++) {
        if (entry_problem(c, &c->params[i], why, size)) return 1;
        for (uint32_t j = 0; j < i; j++)
            if (strcmp(c->params[i].name, c->params[j].name) == 0)
                return broken_rule(why, size, "%s: parameter %s is declared twice", c->name,
                                   c->params[i].name);
    }
    return 0;
}

int descriptor_problem(const lamsa_component *c, char *why, size_t size)
{
    return version_problem(c, why, size) || text_problem(c, why, size) ||
           function_problem(c, why, size) || kind_problem(c, why, size) ||
           params_problem(c, why, size);
}
