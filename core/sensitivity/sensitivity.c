/* sensitivity.c — elasticities by finite differences (sensitivity.h). */
#include "sensitivity/sensitivity.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base/suggest.h"
#include "system/system.h"

/* ---- names and messages ---- */

const char *lsa_sens_method_name(lsa_sens_method m)
{
    switch (m) {
    case LSA_SENS_CENTRAL: return "central";
    case LSA_SENS_FORWARD: return "forward";
    case LSA_SENS_BACKWARD: return "backward";
    case LSA_SENS_FORWARD1: return "forward_first_order";
    case LSA_SENS_BACKWARD1: return "backward_first_order";
    }
    return "?";
}

static const lamsa_param *param_of(const lsa_model *model, lsa_param_ref ref)
{
    return lsa_param_at(model->component[ref.role].desc, (uint32_t)ref.param);
}

static void param_name(const lsa_model *model, lsa_param_ref ref, char *buf, size_t size)
{
    snprintf(buf, size, "%s.%s", lsa_role_name((lsa_role)ref.role), param_of(model, ref)->name);
}

static void format_bound(char *buf, size_t n, double v)
{
    if (isinf(v))
        snprintf(buf, n, "%s", v > 0 ? "inf" : "-inf");
    else
        snprintf(buf, n, "%.6g", v);
}

/* "(0, 1]", as `lamsa describe` writes a range. */
static void format_range(const lamsa_param *p, char *buf, size_t n)
{
    char lo[32], hi[32];
    format_bound(lo, sizeof lo, p->min);
    format_bound(hi, sizeof hi, p->max);
    int lo_open = (p->flags & LAMSA_PARAM_MIN_EXCLUSIVE) || isinf(p->min);
    int hi_open = (p->flags & LAMSA_PARAM_MAX_EXCLUSIVE) ||
                  (isinf(p->max) && !(p->flags & LAMSA_PARAM_INF_OK));
    snprintf(buf, n, "%c%s, %s%c", lo_open ? '(' : '[', lo, hi, hi_open ? ')' : ']');
}

static int in_range(const lamsa_param *p, double v)
{
    if (!isfinite(v)) return 0;
    int above_min = (p->flags & LAMSA_PARAM_MIN_EXCLUSIVE) ? v > p->min : v >= p->min;
    int below_max = (p->flags & LAMSA_PARAM_MAX_EXCLUSIVE) ? v < p->max : v <= p->max;
    return above_min && below_max;
}

/* "1+h", "1-2h": the factor's label. */
static const char *factor_label(int k)
{
    static const char *const labels[] = {"1+h", "1-h", "1+2h", "1-2h"};
    return labels[k];
}

/* ---- the step ---- */

double lsa_sensitivity_default_step(double rtol)
{
    double h = cbrt(LSA_SENS_NOISE_FACTOR * (rtol > 0 ? rtol : 1e-8));
    h = h < 1e-5 ? 1e-5 : h > 1e-2 ? 1e-2 : h;
    /* two significant digits, so that --step can repeat it */
    char buf[32];
    snprintf(buf, sizeof buf, "%.2g", h);
    return strtod(buf, NULL);
}

double lsa_sensitivity_error_estimate(double step, double rtol)
{
    return step * step + LSA_SENS_NOISE_FACTOR * rtol / step;
}

int lsa_sensitivity_check_step(double step, double rtol, lsa_diag *diag)
{
    if (!(step > 0 && step <= LSA_SENS_MAX_STEP)) {
        lsa_diag_error(diag, (lsa_pos){0},
                       "--step %g: the relative step must be in (0, %g] (default for "
                       "solver.rtol = %g: %.3g)",
                       step, LSA_SENS_MAX_STEP, rtol, lsa_sensitivity_default_step(rtol));
        return -1;
    }
    double noise = LSA_SENS_NOISE_FACTOR * rtol / step, truncation = step * step;
    if (noise > 1e-3)
        lsa_diag_warning(diag, (lsa_pos){0},
                         "step h = %g is small for solver.rtol = %g: the solver's error "
                         "(~%g rtol/h = %.2g) dominates each elasticity; use a larger "
                         "--step (%.3g balances it) or a smaller solver.rtol",
                         step, rtol, LSA_SENS_NOISE_FACTOR, noise,
                         lsa_sensitivity_default_step(rtol));
    if (truncation > 1e-3)
        lsa_diag_warning(diag, (lsa_pos){0},
                         "step h = %g is large: the truncation error of the differences "
                         "(~h^2 = %.2g) dominates each elasticity; use a smaller --step "
                         "(%.3g for solver.rtol = %g)",
                         step, truncation, lsa_sensitivity_default_step(rtol), rtol);
    return 0;
}

/* ---- resolving --param ---- */

int lsa_sensitivity_find_param(const lsa_model *model, const char *spec, lsa_param_ref *out,
                               lsa_diag *diag)
{
    const char *dot = strchr(spec, '.');
    for (int r = 0; dot && r < LSA_ROLE_COUNT; r++) {
        const char *role = lsa_role_name((lsa_role)r);
        if (strlen(role) != (size_t)(dot - spec) || strncmp(role, spec, strlen(role)) != 0)
            continue;
        int i = lsa_param_index(model->component[r].desc, dot + 1);
        if (i >= 0) {
            *out = (lsa_param_ref){r, i};
            return 0;
        }
    }
    /* Not found: the nearest "role.param", or a bare parameter name that
     * exactly one component has. */
    char(*full)[96] = NULL;
    size_t total = 0, n = 0;
    for (int r = 0; r < LSA_ROLE_COUNT; r++) total += model->component[r].desc->param_count;
    full = malloc((total ? total : 1) * sizeof *full);
    lsa_names names;
    lsa_names_init(&names);
    const char *bare = NULL;
    int bare_count = 0;
    for (int r = 0; full && r < LSA_ROLE_COUNT; r++) {
        const lamsa_component *c = model->component[r].desc;
        for (uint32_t i = 0; i < c->param_count; i++, n++) {
            param_name(model, (lsa_param_ref){r, (int)i}, full[n], sizeof full[n]);
            lsa_names_add(&names, full[n]);
            if (!dot && strcmp(lsa_param_at(c, i)->name, spec) == 0) {
                bare = full[n];
                bare_count++;
            }
        }
    }
    lsa_text t;
    lsa_text_init(&t);
    lsa_text_addf(&t, "--param ");
    lsa_text_quote(&t, spec, strlen(spec));
    lsa_text_addf(&t, ": no such parameter (write ROLE.PARAM)");
    if (bare_count == 1)
        lsa_text_addf(&t, "; did you mean '%s'?", bare);
    else
        lsa_text_suggestion(&t, spec, &names, "parameters");
    lsa_diag_error(diag, (lsa_pos){0}, "%s", lsa_text_str(&t));
    lsa_names_free(&names);
    free(full);
    return -1;
}

/* ---- evaluating a point ---- */

/* Simulates both systems with `values`.  Returns 0 (results filled), 1
 * when the point cannot be simulated (a component rejected it: why), or
 * -1 (out of memory). */
static int evaluate(const lsa_model *model, const lsa_point_values *values, lsa_workspace *w,
                    lsa_result result[LSA_SENS_SYSTEMS], lsa_diag *diag, char *why, size_t why_size)
{
    lsa_system sys;
    if (lsa_model_system_create(&sys, model, values, diag) != 0) {
        const char *error = lsa_diag_last_error(diag);
        snprintf(why, why_size, "%s", error ? error : "the components could not be created");
        return 1;
    }
    memset(result, 0, LSA_SENS_SYSTEMS * sizeof *result);
    int a = lsa_simulate_lamsa(&sys, &model->solver, w, &result[LSA_SENS_LAMSA], NULL);
    int b =
        a == 0 ? lsa_simulate_direct(&sys, &model->solver, w, &result[LSA_SENS_DIRECT], NULL) : 0;
    lsa_system_destroy(&sys);
    if (a == 0 && b == 0) return 0;
    if (!diag->errors) return -1;
    snprintf(why, why_size, "%s", lsa_diag_last_error(diag));
    return 1;
}

/* ---- building the result ---- */

static int add_skip(lsa_sensitivity *s, const char *name, const char *format, ...)
    LAMSA_PRINTF(3, 4);

static int add_skip(lsa_sensitivity *s, const char *name, const char *format, ...)
{
    lsa_sens_skip *grown = realloc(s->skipped, (s->nskipped + 1) * sizeof *grown);
    if (!grown) return -1;
    s->skipped = grown;
    lsa_sens_skip *k = &s->skipped[s->nskipped++];
    snprintf(k->name, sizeof k->name, "%s", name);
    va_list ap;
    va_start(ap, format);
    vsnprintf(k->reason, sizeof k->reason, format, ap);
    va_end(ap);
    return 0;
}

static const lsa_expression *expression_of(const lsa_model *model, lsa_param_ref ref)
{
    for (size_t i = 0; i < model->sweep.nexpressions; i++)
        if (model->sweep.expressions[i].role == ref.role &&
            model->sweep.expressions[i].param == ref.param)
            return &model->sweep.expressions[i];
    return NULL;
}

/* Why parameter `ref` is not differentiated, or NULL. */
static const char *skip_reason(const lsa_model *model, lsa_param_ref ref, char *buf, size_t size)
{
    const lamsa_param *p = param_of(model, ref);
    double v = model->component[ref.role].values[ref.param];
    const lsa_expression *e = expression_of(model, ref);
    if (p->flags & LAMSA_PARAM_BOOLEAN)
        snprintf(buf, size, "boolean (true/false): no derivative");
    else if (e)
        snprintf(buf, size, "given by the expression '= %s': perturb the parameters it uses",
                 e->text);
    else if (isnan(v))
        snprintf(buf, size,
                 "absent: %s derives it from other parameters (set it in the "
                 "model to include it)",
                 model->component[ref.role].desc->name);
    else if (isinf(v))
        snprintf(buf, size, "at %sinf: a relative step cannot move it", v < 0 ? "-" : "");
    else if (v == 0)
        snprintf(buf, size,
                 "at 0: a relative step cannot move it (the elasticity "
                 "(p/M) dM/dp is 0 there)");
    else
        return NULL;
    return buf;
}

/* Evaluates the model with parameter `ref` at value * factor: 0 with
 * pt->result filled, 1 unusable (why), -1 out of memory. */
static int perturb(const lsa_model *model, lsa_param_ref ref, const char *name, double factor,
                   int label, lsa_point_values *values, lsa_workspace *w, lsa_sens_point *pt,
                   char *why, size_t why_size)
{
    const lamsa_param *p = param_of(model, ref);
    double base = model->component[ref.role].values[ref.param];
    double v = base * factor;
    for (int r = 0; r < LSA_ROLE_COUNT; r++)
        memcpy(values->values[r], model->component[r].values,
               model->component[r].desc->param_count * sizeof(double));
    if (!in_range(p, v)) {
        char range[80];
        format_range(p, range, sizeof range);
        snprintf(why, why_size, "%s x (%s) = %.9g is outside its range %s", name,
                 factor_label(label), v, range);
        return 1;
    }
    values->values[ref.role][ref.param] = v;
    lsa_diag scratch;
    lsa_diag_init(&scratch);
    if (lsa_model_apply_expressions(model, values, &scratch) != 0) {
        snprintf(why, why_size, "at %s x (%s): %s", name, factor_label(label),
                 lsa_diag_last_error(&scratch));
        lsa_diag_free(&scratch);
        return 1;
    }
    pt->factor = factor;
    char sim_why[1024] = "";
    int rc = evaluate(model, values, w, pt->result, &scratch, sim_why, sizeof sim_why);
    lsa_diag_free(&scratch);
    if (rc == 1) snprintf(why, why_size, "at %s x (%s): %s", name, factor_label(label), sim_why);
    return rc;
}

static int metric_ok(const lsa_result *r, int m)
{
    return lsa_result_has(r, (lsa_metric)m) && isfinite(r->value[m]);
}

static void fill_cells(lsa_sensitivity *s, lsa_sens_param *sp)
{
    double h = s->step;
    for (int sys = 0; sys < LSA_SENS_SYSTEMS; sys++) {
        const lsa_result *b = &s->base[sys];
        for (int m = 0; m < LSA_METRIC_COUNT; m++) {
            lsa_sens_cell *c = &sp->cell[sys][m];
            *c = (lsa_sens_cell){LSA_SENS_OK, 0.0, -1};
            if (!metric_ok(b, m)) continue;
            double m0 = b->value[m];
            if (m0 == 0) {
                c->state = LSA_SENS_ZERO_BASE;
                continue;
            }
            double g[2] = {0, 0};
            for (size_t k = 0; k < sp->npoints; k++) {
                const lsa_result *r = &sp->point[k].result[sys];
                if (r->status != b->status) {
                    *c = (lsa_sens_cell){LSA_SENS_STATUS, 0.0, (int)k};
                    break;
                }
                if (!metric_ok(r, m)) {
                    *c = (lsa_sens_cell){LSA_SENS_ABSENT, 0.0, (int)k};
                    break;
                }
                g[k] = r->value[m];
            }
            if (c->state != LSA_SENS_OK) continue;
            double d; /* g'(0), the derivative in the relative step */
            switch (sp->method) {
            case LSA_SENS_CENTRAL: d = (g[0] - g[1]) / (2 * h); break;
            /* differences from M0 first: bit-identical values give 0 */
            case LSA_SENS_FORWARD: d = (4 * (g[0] - m0) - (g[1] - m0)) / (2 * h); break;
            case LSA_SENS_BACKWARD: d = (-4 * (g[0] - m0) + (g[1] - m0)) / (2 * h); break;
            case LSA_SENS_FORWARD1: d = (g[0] - m0) / h; break;
            default: d = (m0 - g[0]) / h; break;
            }
            c->elasticity = d / m0;
        }
    }
}

/* Differentiates one parameter: 0 (added to s->params or s->skipped),
 * -1 out of memory. */
static int differentiate(const lsa_model *model, lsa_param_ref ref, lsa_sensitivity *s,
                         lsa_point_values *values, lsa_workspace *w)
{
    lsa_sens_param *sp = calloc(1, sizeof *sp);
    if (!sp) return -1;
    sp->ref = ref;
    param_name(model, ref, sp->name, sizeof sp->name);
    sp->value = model->component[ref.role].values[ref.param];
    double h = s->step;
    /* point k: factor 1+h, 1-h, 1+2h, 1-2h */
    const double factor[4] = {1 + h, 1 - h, 1 + 2 * h, 1 - 2 * h};
    lsa_sens_point pts[4];
    char why[4][1280];
    int rc[4];
    for (int k = 0; k < 2; k++) {
        rc[k] =
            perturb(model, ref, sp->name, factor[k], k, values, w, &pts[k], why[k], sizeof why[k]);
        if (rc[k] < 0) goto oom;
    }
    if (rc[0] == 0 && rc[1] == 0) {
        sp->method = LSA_SENS_CENTRAL;
        sp->npoints = 2;
        sp->point[0] = pts[0];
        sp->point[1] = pts[1];
    } else if (rc[0] != 0 && rc[1] != 0) {
        int r = add_skip(s, sp->name, "no usable perturbation: %s; %s", why[0], why[1]);
        free(sp);
        return r;
    } else {
        int near = rc[0] == 0 ? 0 : 1, far = near + 2, bad = 1 - near;
        rc[far] = perturb(model, ref, sp->name, factor[far], far, values, w, &pts[far], why[far],
                          sizeof why[far]);
        if (rc[far] < 0) goto oom;
        sp->point[0] = pts[near];
        if (rc[far] == 0) {
            sp->method = near == 0 ? LSA_SENS_FORWARD : LSA_SENS_BACKWARD;
            sp->npoints = 2;
            sp->point[1] = pts[far];
            snprintf(sp->note, sizeof sp->note, "%s differences: %s",
                     near == 0 ? "forward" : "backward", why[bad]);
        } else {
            sp->method = near == 0 ? LSA_SENS_FORWARD1 : LSA_SENS_BACKWARD1;
            sp->npoints = 1;
            snprintf(sp->note, sizeof sp->note, "%s first-order differences: %s; %s",
                     near == 0 ? "forward" : "backward", why[bad], why[far]);
        }
    }
    fill_cells(s, sp);
    lsa_sens_param *grown = realloc(s->params, (s->nparams + 1) * sizeof *grown);
    if (!grown) goto oom;
    s->params = grown;
    s->params[s->nparams++] = *sp;
    free(sp);
    return 0;
oom:
    free(sp);
    return -1;
}

static int select_param(const lsa_model *model, lsa_param_ref ref, lsa_sensitivity *s,
                        lsa_point_values *values, lsa_workspace *w)
{
    char name[96], reason[512];
    param_name(model, ref, name, sizeof name);
    for (size_t i = 0; i < s->nparams; i++) /* a repeated --param */
        if (s->params[i].ref.role == ref.role && s->params[i].ref.param == ref.param) return 0;
    for (size_t i = 0; i < s->nskipped; i++)
        if (strcmp(s->skipped[i].name, name) == 0) return 0;
    if (skip_reason(model, ref, reason, sizeof reason)) return add_skip(s, name, "%s", reason);
    return differentiate(model, ref, s, values, w);
}

int lsa_sensitivity_compute(const lsa_model *model, const lsa_param_ref *refs, size_t nrefs,
                            double step, lsa_sensitivity *out, lsa_diag *diag)
{
    memset(out, 0, sizeof *out);
    out->step = step;
    lsa_point_values values;
    if (lsa_point_values_alloc(model, &values) != 0) return LSA_SENS_INTERNAL;
    lsa_workspace *w = lsa_workspace_new();
    int rc = LSA_SENS_INTERNAL;
    char why[1024];
    if (!w) goto done;
    /* The base point: the model's own values (expressions evaluated). */
    int b = evaluate(model, &values, w, out->base, diag, why, sizeof why);
    if (b != 0) {
        rc = b > 0 ? LSA_SENS_BAD_INPUT : LSA_SENS_INTERNAL;
        goto done;
    }
    if (nrefs) {
        for (size_t i = 0; i < nrefs; i++)
            if (select_param(model, refs[i], out, &values, w) != 0) goto done;
    } else {
        for (int r = 0; r < LSA_ROLE_COUNT; r++)
            for (uint32_t i = 0; i < model->component[r].desc->param_count; i++)
                if (select_param(model, (lsa_param_ref){r, (int)i}, out, &values, w) != 0)
                    goto done;
    }
    rc = LSA_SENS_DONE;
done:
    if (rc == LSA_SENS_INTERNAL && !diag->errors)
        lsa_diag_error(diag, (lsa_pos){0},
                       "sensitivity: out of memory or a simulation "
                       "failed without a reason");
    lsa_workspace_free(w);
    lsa_point_values_free(&values);
    return rc;
}

void lsa_sensitivity_free(lsa_sensitivity *s)
{
    free(s->params);
    free(s->skipped);
    memset(s, 0, sizeof *s);
}

int lsa_sensitivity_has_metric(const lsa_sensitivity *s, int system, lsa_metric m)
{
    return metric_ok(&s->base[system], (int)m);
}

/* ---- ranking ---- */

typedef struct rank_key {
    size_t index;
    int ok;
    double magnitude;
} rank_key;

static int rank_before(const rank_key *a, const rank_key *b)
{
    if (a->ok != b->ok) return a->ok;
    if (a->ok && a->magnitude != b->magnitude) return a->magnitude > b->magnitude;
    return a->index < b->index;
}

void lsa_sensitivity_rank(const lsa_sensitivity *s, int system, lsa_metric m, size_t *order)
{
    /* Insertion sort: a few dozen parameters, and stable. */
    for (size_t i = 0; i < s->nparams; i++) {
        const lsa_sens_cell *c = &s->params[i].cell[system][m];
        rank_key key = {i, c->state == LSA_SENS_OK, fabs(c->elasticity)};
        size_t j = i;
        while (j > 0) {
            const lsa_sens_cell *o = &s->params[order[j - 1]].cell[system][m];
            rank_key other = {order[j - 1], o->state == LSA_SENS_OK, fabs(o->elasticity)};
            if (!rank_before(&key, &other)) break;
            order[j] = order[j - 1];
            j--;
        }
        order[j] = i;
    }
}

void lsa_sensitivity_cell_reason(const lsa_sensitivity *s, size_t param, int system, lsa_metric m,
                                 char *buf, size_t size)
{
    const lsa_sens_param *sp = &s->params[param];
    const lsa_sens_cell *c = &sp->cell[system][m];
    const lsa_sens_point *pt = c->point >= 0 ? &sp->point[c->point] : NULL;
    const char *name = lsa_metric_table[m].name;
    buf[0] = '\0';
    switch (c->state) {
    case LSA_SENS_OK: break;
    case LSA_SENS_ZERO_BASE:
        snprintf(buf, size, "%s = 0 at the base point: elasticity undefined", name);
        break;
    case LSA_SENS_STATUS:
        snprintf(buf, size, "status %s at %s x %.9g (base: %s): %s",
                 lsa_status_name(pt->result[system].status), sp->name, pt->factor,
                 lsa_status_name(s->base[system].status), pt->result[system].reason);
        break;
    case LSA_SENS_ABSENT:
        snprintf(buf, size, "%s not reported at %s x %.9g", name, sp->name, pt->factor);
        break;
    }
}
