/* point.c — the parameter values of one sweep point: the axes' values at
 * the point, then the expressions evaluated in order (model.h), each set
 * of values with its own evaluators (evaluator.h). */
#include "point.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "evaluator.h"
#include "loader.h"
#include "value.h"

/* Index into axis k's values of point `index` (the last axis fastest). */
static size_t axis_index(const lsa_sweep *s, size_t index, size_t k)
{
    for (size_t j = s->naxes; j-- > k + 1;) index /= s->axes[j].count;
    return index % s->axes[k].count;
}

void lsa_sweep_coordinates(const lsa_sweep *s, size_t index, double *coord)
{
    for (size_t k = s->naxes; k-- > 0;) {
        const lsa_sweep_axis *a = &s->axes[k];
        coord[k] = a->values[index % a->count];
        index /= a->count;
    }
}

static lsa_param_rule rule_of(const lsa_model *m, int role, int param)
{
    const lamsa_component *c = m->component[role].desc;
    return (lsa_param_rule){lsa_param_at(c, (uint32_t)param), 0};
}

static double input_value(const lsa_model *m, const lsa_expression *e, size_t j, size_t index,
                          const lsa_point_values *v)
{
    const lsa_expression_input *in = &e->inputs[j];
    if (in->axis >= 0) {
        const lsa_sweep_axis *a = &m->sweep.axes[in->axis];
        return a->values[axis_index(&m->sweep, index, (size_t)in->axis)];
    }
    return v->values[in->role][in->param];
}

static double evaluate(const lsa_model *m, lsa_evaluators *set, size_t i, size_t index,
                       const lsa_point_values *v)
{
    const lsa_expression *e = &m->sweep.expressions[i];
    double inputs[LSA_EXPR_MAX_NAMES];
    for (size_t j = 0; j < e->nnames && j < LSA_EXPR_MAX_NAMES; j++)
        inputs[j] = input_value(m, e, j, index, v);
    return lsa_evaluators_evaluate(set, i, inputs);
}

static int unusable(const lsa_model *m, lsa_point_values *v, size_t i, size_t *failed,
                    lsa_diag *diag, const char *problem)
{
    const lsa_expression *e = &m->sweep.expressions[i];
    v->values[e->role][e->param] = NAN;
    *failed = i;
    lsa_diag_error(diag, (lsa_pos){0}, "%s", problem);
    return -1;
}

static int evaluate_all(const lsa_model *m, lsa_evaluators *set, size_t index, lsa_point_values *v,
                        size_t *failed, lsa_diag *diag)
{
    for (size_t i = 0; i < m->sweep.nexpressions; i++) {
        const lsa_expression *e = &m->sweep.expressions[i];
        double *slot = &v->values[e->role][e->param];
        if (!e->parsed) return unusable(m, v, i, failed, diag, "has no usable expression");
        *slot = evaluate(m, set, i, index, v);
        if (lsa_value_check(*slot, rule_of(m, e->role, e->param), diag) != 0) {
            *failed = i;
            return -1;
        }
    }
    return 0;
}

static int all_parsed(const lsa_sweep *s)
{
    for (size_t i = 0; i < s->nexpressions; i++)
        if (!s->expressions[i].parsed) return 0;
    return 1;
}

int lsa_point_expressions(const lsa_model *m, size_t index, lsa_point_values *v, size_t *failed,
                          lsa_diag *diag)
{
    if (m->sweep.nexpressions == 0) return 0;
    lsa_evaluators *own = NULL, *set = v->evaluators;
    if (!set && all_parsed(&m->sweep)) set = own = lsa_evaluators_create(&m->sweep);
    int status = set ? evaluate_all(m, set, index, v, failed, diag)
                     : unusable(m, v, 0, failed, diag,
                                all_parsed(&m->sweep) ? "cannot be evaluated (out of memory)"
                                                      : "has no usable expression");
    lsa_evaluators_destroy(own);
    return status;
}

/* "MODEL: error: latch.radius = -0.001 is out of range; expected a value
 * > 0 m" */
static void bad_value(const lsa_model *m, int role, int param, double v, const char *problem,
                      lsa_diag *diag)
{
    lsa_text t;
    lsa_text_init(&t);
    lsa_text_ref(&t, m, role, param);
    lsa_text_addf(&t, " = ");
    lsa_text_number(&t, v);
    lsa_text_addf(&t, " %s", problem);
    lsa_diag_error(diag, (lsa_pos){m->file, 0, 0}, "%s", lsa_text_str(&t));
}

static int apply_axes(const lsa_model *m, size_t index, lsa_point_values *v, lsa_diag *diag)
{
    const lsa_sweep *s = &m->sweep;
    for (size_t k = 0; k < s->naxes; k++) {
        const lsa_sweep_axis *a = &s->axes[k];
        if (a->role < 0) continue;
        double x = a->values[axis_index(s, index, k)];
        v->values[a->role][a->param] = x;
        lsa_diag problem;
        lsa_diag_init(&problem);
        if (lsa_value_check(x, rule_of(m, a->role, a->param), &problem) != 0) {
            bad_value(m, a->role, a->param, x, lsa_diag_last_error(&problem), diag);
            lsa_diag_free(&problem);
            return -1;
        }
    }
    return 0;
}

static int expressions_at(const lsa_model *m, size_t index, lsa_point_values *v, lsa_diag *diag)
{
    size_t failed = 0;
    lsa_diag problem;
    lsa_diag_init(&problem);
    if (lsa_point_expressions(m, index, v, &failed, &problem) == 0) return 0;
    const lsa_expression *e = &m->sweep.expressions[failed];
    bad_value(m, e->role, e->param, v->values[e->role][e->param], lsa_diag_last_error(&problem),
              diag);
    lsa_diag_free(&problem);
    return -1;
}

static void copy_values(const lsa_model *m, lsa_point_values *out)
{
    for (int r = 0; r < LSA_ROLE_COUNT; r++) {
        const lsa_model_component *mc = &m->component[r];
        if (mc->desc && mc->desc->param_count)
            memcpy(out->values[r], mc->values, mc->desc->param_count * sizeof *mc->values);
    }
}

int lsa_model_point(const lsa_model *model, size_t index, lsa_point_values *out, lsa_diag *diag)
{
    size_t points = model->sweep.points ? model->sweep.points : 1;
    if (index >= points) {
        lsa_diag_error(diag, (lsa_pos){model->file, 0, 0},
                       "point %zu is beyond the sweep's %zu points", index, points);
        return -1;
    }
    copy_values(model, out);
    if (apply_axes(model, index, out, diag) != 0) return -1;
    return expressions_at(model, index, out, diag);
}

int lsa_model_apply_expressions(const lsa_model *model, lsa_point_values *values, lsa_diag *diag)
{
    return expressions_at(model, 0, values, diag);
}

int lsa_point_values_alloc(const lsa_model *model, lsa_point_values *out)
{
    memset(out, 0, sizeof *out);
    for (int r = 0; r < LSA_ROLE_COUNT; r++) {
        const lamsa_component *c = model->component[r].desc;
        size_t n = c && c->param_count ? c->param_count : 1;
        out->values[r] = calloc(n, sizeof *out->values[r]);
        if (!c || !out->values[r]) {
            lsa_point_values_free(out);
            return -1;
        }
    }
    copy_values(model, out);
    if (model->sweep.nexpressions > 0 && all_parsed(&model->sweep)) {
        out->evaluators = lsa_evaluators_create(&model->sweep);
        if (!out->evaluators) {
            lsa_point_values_free(out);
            return -1;
        }
    }
    return 0;
}

void lsa_point_values_free(lsa_point_values *v)
{
    for (int r = 0; r < LSA_ROLE_COUNT; r++) free(v->values[r]);
    lsa_evaluators_destroy(v->evaluators);
    memset(v, 0, sizeof *v);
}
