/* value.c — one parameter value: parse and check; see value.h. */
#include "value.h"

#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "number.h"
#include "units.h"

/* Longest number echoed whole in a message, in bytes. */
#define ECHO_MAX 48

/* "<param> in <where>: " */
static void begin(lsa_text *t, const char *where, lsa_param_rule rule)
{
    lsa_text_init(t);
    lsa_text_addf(t, "%s in %s: ", rule.param->name, where);
}

/* The unit a value of `rule` is converted to ("" if dimensionless). */
static const char *target_unit(lsa_param_rule rule)
{
    return rule.param->unit ? rule.param->unit : "";
}

/* What a value of `rule` may be written as: a bare number in the
 * parameter's SI unit, or a number and a unit of its dimension. */
static void add_accepted(lsa_text *t, lsa_param_rule rule)
{
    const char *unit = target_unit(rule);
    if ((rule.param->flags & LAMSA_PARAM_BOOLEAN) || rule.integer)
        lsa_text_expected(t, rule);
    else if (unit == lsa_unit_any)
        lsa_text_addf(t, "a number, or a number and a unit (NUMBER UNIT, "
                         "converted to SI)");
    else if (unit[0])
        lsa_text_addf(t,
                      "a number in SI units (%s), or a number and a unit "
                      "convertible to %s (NUMBER UNIT)",
                      unit, unit);
    else
        lsa_text_addf(t, "a number (dimensionless), or a number and a "
                         "dimensionless unit (e.g. 50 %%)");
}

static void add_expected_got(lsa_text *t, lsa_param_rule rule)
{
    lsa_text_addf(t, "expected ");
    lsa_text_expected(t, rule);
    lsa_text_addf(t, ", got ");
}

static void add_text(lsa_text *t, const char *s) { lsa_text_quote(t, s, strlen(s)); }

/* A number's spelling, shortened if long (the message stays whole). */
static void add_number_text(lsa_text *t, const char *s)
{
    size_t n = strlen(s);
    if (n <= ECHO_MAX)
        lsa_text_addf(t, "%s", s);
    else
        lsa_text_addf(t, "%.*s... (%zu characters)", ECHO_MAX, s, n);
}

/* A hint for a few common mistakes in a number's spelling. */
static void add_spelling_hint(lsa_text *t, const char *s)
{
    if (lsa_equal_nocase(s, "inf") || lsa_equal_nocase(s, "+inf") ||
        lsa_equal_nocase(s, "infinity"))
        lsa_text_addf(t, " (YAML spells infinity .inf)");
    else if (lsa_equal_nocase(s, "nan"))
        lsa_text_addf(t, " (and NaN is never allowed)");
}

static int report(lsa_diag *diag, const lsa_value_src *src, const lsa_text *t, double *out)
{
    lsa_diag_error(diag, src->pos, "%s", lsa_text_str(t));
    *out = NAN;
    return -1;
}

/* A scalar that is not a number: what it may be written as instead. */
static int not_a_number(lsa_diag *diag, const lsa_value_src *src, const char *where,
                        lsa_param_rule rule, double *out)
{
    lsa_text t;
    begin(&t, where, rule);
    lsa_text_addf(&t, "expected ");
    add_accepted(&t, rule);
    lsa_text_addf(&t, ", got ");
    add_text(&t, src->text);
    add_spelling_hint(&t, src->text);
    return report(diag, src, &t, out);
}

static int wrong_type(lsa_diag *diag, const lsa_value_src *src, const char *where,
                      lsa_param_rule rule, double *out)
{
    double ignored;
    if (src->text && !src->quoted && lsa_scalar_classify(src->text, &ignored) != LSA_SCALAR_NULL)
        return not_a_number(diag, src, where, rule, out);
    lsa_text t;
    begin(&t, where, rule);
    add_expected_got(&t, rule);
    if (!src->text) {
        lsa_text_addf(&t, "%s", src->kind);
    } else if (src->quoted) {
        lsa_text_addf(&t, "the string ");
        add_text(&t, src->text);
        lsa_text_addf(&t, " (numbers and booleans are written unquoted)");
    } else {
        lsa_text_addf(&t, "no value");
    }
    return report(diag, src, &t, out);
}

/* A value of a special spelling that is never or not here allowed. */
static int not_allowed(lsa_diag *diag, const lsa_value_src *src, const char *where,
                       lsa_param_rule rule, const char *why, double *out)
{
    lsa_text t;
    begin(&t, where, rule);
    add_number_text(&t, src->text);
    lsa_text_addf(&t, " is not allowed%s; expected ", why);
    lsa_text_expected(&t, rule);
    return report(diag, src, &t, out);
}

static int out_of_range(lsa_diag *diag, const lsa_value_src *src, const char *where,
                        lsa_param_rule rule, double *out)
{
    lsa_text t;
    begin(&t, where, rule);
    add_number_text(&t, src->text);
    lsa_text_addf(&t, " is out of range; expected a value ");
    lsa_text_range(&t, rule.param);
    return report(diag, src, &t, out);
}

static int not_integer(lsa_diag *diag, const lsa_value_src *src, const char *where,
                       lsa_param_rule rule, double *out)
{
    lsa_text t;
    begin(&t, where, rule);
    add_expected_got(&t, rule);
    add_text(&t, src->text);
    return report(diag, src, &t, out);
}

/* A number that is, or converted to, a subnormal or 0 without spelling
 * 0: the solver's arithmetic would lose it. */
static int subnormal(lsa_diag *diag, const lsa_value_src *src, const char *where,
                     lsa_param_rule rule, double *out)
{
    lsa_text t;
    begin(&t, where, rule);
    add_number_text(&t, src->text);
    lsa_text_addf(&t, " " LSA_SUBNORMAL, DBL_MIN);
    return report(diag, src, &t, out);
}

/* A finite number, or +inf where allowed. */
static int check_number(lsa_diag *diag, const lsa_value_src *src, const char *where,
                        lsa_param_rule rule, double v, double *out)
{
    const lamsa_param *p = rule.param;
    if (isinf(v) && (p->flags & LAMSA_PARAM_INF_OK)) {
        *out = v;
        return 0;
    }
    if (lsa_is_subnormal(v) || (v == 0 && !lsa_number_spells_zero(src->text)))
        return subnormal(diag, src, where, rule, out);
    if (lsa_param_below_min(p, v) || lsa_param_above_max(p, v))
        return out_of_range(diag, src, where, rule, out);
    if (rule.integer && floor(v) != v) return not_integer(diag, src, where, rule, out);
    *out = v;
    return 0;
}

static int read_boolean(lsa_diag *diag, const lsa_value_src *src, const char *where,
                        lsa_param_rule rule, lsa_scalar_kind kind, double v, double *out)
{
    int ok = kind == LSA_SCALAR_TRUE || kind == LSA_SCALAR_FALSE ||
             (kind == LSA_SCALAR_NUMBER && (v == 0.0 || v == 1.0));
    if (!ok) return wrong_type(diag, src, where, rule, out);
    *out = v;
    return 0;
}

/* ---- a number and a unit ---- */

size_t lsa_value_unit_form(const char *s)
{
    size_t prefix = lsa_number_prefix(s);
    size_t blanks = strspn(s + prefix, " \t");
    return prefix > 0 && blanks > 0 && s[prefix + blanks] ? prefix : 0;
}

/* "<param> in <where>: " then the unit's problem, then the accepted forms. */
static int unit_error(lsa_diag *diag, const lsa_value_src *src, const char *where,
                      lsa_param_rule rule, lsa_unit_status status, const char *unit, double *out)
{
    lsa_text t;
    begin(&t, where, rule);
    const char *to = target_unit(rule);
    if (status == LSA_UNIT_NO_SYSTEM) {
        lsa_text_addf(&t, "cannot convert ");
        add_number_text(&t, src->text);
        lsa_text_addf(&t, ": UDUNITS-2's unit database cannot be read "
                          "(UDUNITS2_XML_PATH names its udunits2.xml)");
        return report(diag, src, &t, out);
    }
    if (status == LSA_UNIT_UNKNOWN) {
        lsa_text_addf(&t, "unknown unit ");
        add_text(&t, unit);
    } else if (status == LSA_UNIT_SCALED) {
        lsa_text_addf(&t, "a unit is written without a number or an "
                          "offset ('@'), got ");
        add_text(&t, unit);
    } else {
        lsa_text_addf(&t, "cannot convert ");
        add_text(&t, unit);
        lsa_text_addf(&t, " to %s", to[0] ? to : "a dimensionless number");
    }
    lsa_text_addf(&t, " (in ");
    add_text(&t, src->text);
    lsa_text_addf(&t, ")");
    lsa_text_addf(&t, "; expected ");
    add_accepted(&t, rule);
    return report(diag, src, &t, out);
}

/* "NUMBER UNIT", converted to the parameter's unit, then checked as a bare
 * number would be. */
static int read_with_unit(lsa_diag *diag, const lsa_value_src *src, const char *where,
                          lsa_param_rule rule, size_t prefix, double *out)
{
    const char *text = src->text;
    const char *unit = text + prefix + strspn(text + prefix, " \t");
    double written = strtod(text, NULL); /* stops at the blank */
    double v = NAN;
    lsa_unit_status status =
        isfinite(written) ? lsa_unit_convert(written, unit, target_unit(rule), &v) : LSA_UNIT_OK;
    if (status != LSA_UNIT_OK) return unit_error(diag, src, where, rule, status, unit, out);
    if (!isfinite(v))
        return not_allowed(diag, src, where, rule, " (beyond the range of a double)", out);
    return check_number(diag, src, where, rule, v, out);
}

int lsa_value_read(lsa_diag *diag, const lsa_value_src *src, const char *where, lsa_param_rule rule,
                   double *out)
{
    if (!src->text || src->quoted) return wrong_type(diag, src, where, rule, out);
    double v;
    lsa_scalar_kind kind = lsa_scalar_classify(src->text, &v);
    if (rule.param->flags & LAMSA_PARAM_BOOLEAN)
        return read_boolean(diag, src, where, rule, kind, v, out);
    switch (kind) {
    case LSA_SCALAR_NUMBER: return check_number(diag, src, where, rule, v, out);
    case LSA_SCALAR_INF:
        if (!(rule.param->flags & LAMSA_PARAM_INF_OK))
            return not_allowed(diag, src, where, rule, LSA_MUST_BE_FINITE, out);
        return check_number(diag, src, where, rule, v, out);
    case LSA_SCALAR_NEG_INF:
        return not_allowed(diag, src, where, rule,
                           (rule.param->flags & LAMSA_PARAM_INF_OK) ? " (only +.inf is)"
                                                                    : LSA_MUST_BE_FINITE,
                           out);
    case LSA_SCALAR_NAN: return not_allowed(diag, src, where, rule, "", out);
    case LSA_SCALAR_OVERFLOW:
        return not_allowed(diag, src, where, rule, " (beyond the range of a double)", out);
    default:
        if (lsa_value_unit_form(src->text) > 0)
            return read_with_unit(diag, src, where, rule, lsa_value_unit_form(src->text), out);
        return wrong_type(diag, src, where, rule, out);
    }
}
