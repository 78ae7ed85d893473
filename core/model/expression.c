/* expression.c — expression parameters ("radius: = 2e-4 * s"): recorded
 * as the sections and --set options are read (a later --set replaces or
 * drops one), and, once the model is complete, evaluated at the sweep's
 * point 0 into the model's values.  Parsing and names: expr_prepare.c;
 * order and cycles: expr_order.c. */
#include <ctype.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "loader.h"
#include "point.h"

int lsa_expression_given(const lsa_value_src *src) { return src->text && src->text[0] == '='; }

void lsa_expression_where(lsa_text *t, const lsa_loader *ld, const lsa_expression *e)
{
    const lamsa_component *c = ld->model->component[e->role].desc;
    lsa_text_addf(t, "%s in ", lsa_param_at(c, (uint32_t)e->param)->name);
    lsa_role_where(t, ld, (lsa_role)e->role);
}

static lsa_expression *find(lsa_loader *ld, lsa_role role, int param)
{
    lsa_sweep *s = &ld->model->sweep;
    for (size_t i = 0; i < s->nexpressions; i++)
        if (s->expressions[i].role == (int)role && s->expressions[i].param == param)
            return &s->expressions[i];
    return NULL;
}

/* The text after "=", without surrounding white space; *skipped: the
 * bytes before it. */
static char *copy_body(const char *text, size_t *skipped)
{
    const char *body = text + 1;
    while (isspace((unsigned char)*body)) body++;
    *skipped = (size_t)(body - text);
    size_t n = strlen(body);
    while (n > 0 && isspace((unsigned char)body[n - 1])) n--;
    char *copy = malloc(n + 1);
    if (copy) {
        memcpy(copy, body, n);
        copy[n] = '\0';
    }
    return copy;
}

static lsa_expression *append(lsa_loader *ld)
{
    lsa_sweep *s = &ld->model->sweep;
    if (s->nexpressions == ld->expression_capacity) {
        size_t cap = ld->expression_capacity ? 2 * ld->expression_capacity : 4;
        lsa_expression *grown = realloc(s->expressions, cap * sizeof *grown);
        if (!grown) return NULL;
        s->expressions = grown;
        ld->expression_capacity = cap;
    }
    lsa_expression *e = &s->expressions[s->nexpressions++];
    memset(e, 0, sizeof *e);
    return e;
}

void lsa_expression_record(lsa_loader *ld, lsa_role role, int param, const lsa_value_src *src)
{
    size_t skipped = 0;
    char *text = copy_body(src->text, &skipped);
    lsa_expression *e = text ? find(ld, role, param) : NULL;
    if (!e && text) e = append(ld);
    if (!e) {
        free(text);
        lsa_diag_error(ld->diag, src->pos, "out of memory");
        return;
    }
    free(e->text);
    e->role = (int)role;
    e->param = param;
    e->text = text;
    e->pos = src->pos;
    e->text_column = src->text_column ? src->text_column + (int)skipped : 0;
}

void lsa_expression_forget(lsa_loader *ld, lsa_role role, int param)
{
    lsa_sweep *s = &ld->model->sweep;
    lsa_expression *e = find(ld, role, param);
    if (!e) return;
    free(e->text);
    size_t i = (size_t)(e - s->expressions);
    memmove(e, e + 1, (s->nexpressions - i - 1) * sizeof *e);
    s->nexpressions--;
}

/* ---- point 0 ---- */

static void report_bad_value(lsa_loader *ld, const lsa_expression *e, double v, const char *why)
{
    int swept = ld->model->sweep.naxes > 0;
    lsa_text t;
    lsa_text_init(&t);
    lsa_expression_where(&t, ld, e);
    lsa_text_addf(&t, ": the expression ");
    lsa_text_quote(&t, e->text, strlen(e->text));
    lsa_text_addf(&t, " gives ");
    lsa_text_number(&t, v);
    lsa_text_addf(&t, "%s, which %s", swept ? " at the sweep's first point" : "", why);
    if (swept) /* the sweep records such points and goes on */
        lsa_diag_warning(ld->diag, e->pos, "%s (lamsa run uses that point)", lsa_text_str(&t));
    else
        lsa_diag_error(ld->diag, e->pos, "%s", lsa_text_str(&t));
}

void lsa_expressions_evaluate(lsa_loader *ld)
{
    lsa_model *m = ld->model;
    if (m->sweep.nexpressions == 0 || !lsa_loader_clean(ld)) return;
    lsa_point_values view = {{NULL}, NULL};
    for (int r = 0; r < LSA_ROLE_COUNT; r++) view.values[r] = m->component[r].values;
    size_t failed = 0;
    lsa_diag why;
    lsa_diag_init(&why);
    if (lsa_point_expressions(m, 0, &view, &failed, &why) == 0) return;
    const lsa_expression *e = &m->sweep.expressions[failed];
    report_bad_value(ld, e, view.values[e->role][e->param], lsa_diag_last_error(&why));
    lsa_diag_free(&why);
}
