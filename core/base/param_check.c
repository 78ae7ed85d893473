/* param_check.c — a number against a parameter's table entry; see
 * param_check.h. */
#include "base/param_check.h"

#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

void lsa_text_expected(lsa_text *t, lsa_param_rule rule)
{
    const lamsa_param *p = rule.param;
    if (p->flags & LAMSA_PARAM_BOOLEAN)
        lsa_text_addf(t, "true or false (or 1 or 0)");
    else if (rule.integer)
        lsa_text_addf(t, "an integer");
    else if (p->unit && p->unit[0])
        lsa_text_addf(t, "a number in SI units (%s)", p->unit);
    else
        lsa_text_addf(t, "a number (dimensionless)");
}

static void add_unit(lsa_text *t, const lamsa_param *p)
{
    if (p->unit && p->unit[0]) lsa_text_addf(t, " %s", p->unit);
}

void lsa_text_range(lsa_text *t, const lamsa_param *p)
{
    int has_min = p->min > -INFINITY, has_max = p->max < INFINITY;
    int min_open = (p->flags & LAMSA_PARAM_MIN_EXCLUSIVE) != 0;
    int max_open = (p->flags & LAMSA_PARAM_MAX_EXCLUSIVE) != 0;
    if (has_min && has_max)
        lsa_text_addf(t, "in %c%.15g, %.15g%c", min_open ? '(' : '[', p->min, p->max,
                      max_open ? ')' : ']');
    else if (has_min)
        lsa_text_addf(t, "%s %.15g", min_open ? ">" : ">=", p->min);
    else if (has_max)
        lsa_text_addf(t, "%s %.15g", max_open ? "<" : "<=", p->max);
    else
        return;
    add_unit(t, p);
}

int lsa_param_below_min(const lamsa_param *p, double v)
{
    return (p->flags & LAMSA_PARAM_MIN_EXCLUSIVE) ? !(v > p->min) : !(v >= p->min);
}

int lsa_param_above_max(const lamsa_param *p, double v)
{
    return (p->flags & LAMSA_PARAM_MAX_EXCLUSIVE) ? !(v < p->max) : !(v <= p->max);
}

int lsa_is_subnormal(double v) { return v != 0 && fabs(v) < DBL_MIN; }

void lsa_text_number(lsa_text *t, double v)
{
    if (isnan(v)) {
        lsa_text_addf(t, "nan"); /* not "-nan" */
        return;
    }
    char buf[32];
    snprintf(buf, sizeof buf, "%.15g", v);
    if (isfinite(v) && strtod(buf, NULL) != v) snprintf(buf, sizeof buf, "%.17g", v);
    lsa_text_addf(t, "%s", buf);
}

static int check_failed(lsa_text *why, const char *format, const char *arg)
{
    lsa_text_addf(why, format, arg);
    return -1;
}

static int check_boolean(double v, lsa_text *why)
{
    if (v == 0.0 || v == 1.0) return 0;
    return check_failed(why, "%s",
                        "is neither 0 nor 1 (this parameter is "
                        "false or true)");
}

static int check(double v, lsa_param_rule rule, lsa_text *why)
{
    const lamsa_param *p = rule.param;
    if (isnan(v)) return check_failed(why, "%s", "is not a number (NaN)");
    if (p->flags & LAMSA_PARAM_BOOLEAN) return check_boolean(v, why);
    if (isinf(v) && (v < 0 || !(p->flags & LAMSA_PARAM_INF_OK)))
        return check_failed(why, "is not allowed%s",
                            (p->flags & LAMSA_PARAM_INF_OK) ? " (only +inf is)"
                                                            : LSA_MUST_BE_FINITE);
    if (isinf(v)) return 0;
    if (lsa_is_subnormal(v)) {
        lsa_text_addf(why, LSA_SUBNORMAL, DBL_MIN);
        return -1;
    }
    if (lsa_param_below_min(p, v) || lsa_param_above_max(p, v)) {
        lsa_text_addf(why, "is out of range; expected a value ");
        lsa_text_range(why, p);
        return -1;
    }
    if (rule.integer && floor(v) != v) return check_failed(why, "%s", "is not an integer");
    return 0;
}

int lsa_value_check(double v, lsa_param_rule rule, lsa_diag *diag)
{
    lsa_text why;
    lsa_text_init(&why);
    if (check(v, rule, &why) == 0) return 0;
    lsa_diag_error(diag, (lsa_pos){0}, "%s", lsa_text_str(&why));
    return -1;
}
