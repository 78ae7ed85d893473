/* report.c — the table and JSON of `lamsa sensitivity` (report.h). */
#include "sensitivity/report.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "output/output.h"

static const char *const system_key[LSA_SENS_SYSTEMS] = {"lamsa", "direct"};
static const char *const system_title[LSA_SENS_SYSTEMS] = {"LaMSA", "direct actuation"};

/* ---- table ---- */

/* Names of the parameters with no effect at all (bit-identical metric at
 * every point), wrapped after `indent` columns. */
static void write_no_effect(FILE *f, const lsa_sensitivity *s, const size_t *order, int sys,
                            lsa_metric m)
{
    int col = 0, any = 0;
    for (size_t i = 0; i < s->nparams; i++) {
        const lsa_sens_param *sp = &s->params[order[i]];
        const lsa_sens_cell *c = &sp->cell[sys][m];
        if (c->state != LSA_SENS_OK || c->elasticity != 0) continue;
        int len = (int)strlen(sp->name);
        if (!any)
            col = fprintf(f, "    %13s  ", "0 (no effect)");
        else if (col + len + 2 > 100)
            col = fprintf(f, ",\n    %13s  ", "");
        else
            col += fprintf(f, ", ");
        col += fprintf(f, "%s", sp->name);
        any = 1;
    }
    if (any) fputc('\n', f);
}

static void write_metric(FILE *f, const lsa_sensitivity *s, size_t *order, int sys, lsa_metric m)
{
    const lsa_metric_info *info = &lsa_metric_table[m];
    double m0 = s->base[sys].value[m];
    fprintf(f, "  %s = %.9g %s\n", info->name, m0, info->unit);
    if (m0 == 0) {
        fprintf(f, "    elasticity undefined (%s = 0 at the base point)\n", info->name);
        return;
    }
    lsa_sensitivity_rank(s, sys, m, order);
    for (size_t i = 0; i < s->nparams; i++) {
        const lsa_sens_param *sp = &s->params[order[i]];
        const lsa_sens_cell *c = &sp->cell[sys][m];
        if (c->state != LSA_SENS_OK || c->elasticity == 0) continue;
        fprintf(f, "    %+13.6g  %s", c->elasticity, sp->name);
        if (sp->method != LSA_SENS_CENTRAL) fprintf(f, " (%s)", lsa_sens_method_name(sp->method));
        fputc('\n', f);
    }
    write_no_effect(f, s, order, sys, m);
    for (size_t i = 0; i < s->nparams; i++) {
        const lsa_sens_param *sp = &s->params[order[i]];
        const lsa_sens_cell *c = &sp->cell[sys][m];
        if (c->state == LSA_SENS_OK) continue;
        const lsa_sens_point *pt = &sp->point[c->point];
        fprintf(f, "    %13s  %s: ", "unavailable", sp->name);
        if (c->state == LSA_SENS_STATUS) /* the reason: in "status changes" */
            fprintf(f, "status %s at %s x %.9g\n", lsa_status_name(pt->result[sys].status),
                    sp->name, pt->factor);
        else
            fprintf(f, "%s not reported at %s x %.9g\n", info->name, sp->name, pt->factor);
    }
}

/* Each perturbed point whose status differs from the base point's, once. */
static void write_status_changes(FILE *f, const lsa_sensitivity *s)
{
    int header = 0;
    for (size_t i = 0; i < s->nparams; i++) {
        const lsa_sens_param *sp = &s->params[i];
        for (size_t k = 0; k < sp->npoints; k++)
            for (int sys = 0; sys < LSA_SENS_SYSTEMS; sys++) {
                const lsa_result *r = &sp->point[k].result[sys];
                if (r->status == s->base[sys].status) continue;
                if (!header) fputs("\nstatus changes (those elasticities are unavailable):\n", f);
                header = 1;
                fprintf(f, "  %s x %.9g: %s %s (base: %s): %s\n", sp->name, sp->point[k].factor,
                        system_title[sys], lsa_status_name(r->status),
                        lsa_status_name(s->base[sys].status), r->reason);
            }
    }
}

void lsa_sensitivity_write_table(FILE *f, const lsa_model *model, const lsa_sensitivity *s)
{
    fprintf(f, "model: %s\n", model->name);
    fprintf(f,
            "elasticity (p/M) dM/dp by central differences, relative step h = %.3g "
            "(solver.rtol = %.3g)\n",
            s->step, model->solver.rtol);
    size_t *order = malloc((s->nparams ? s->nparams : 1) * sizeof *order);
    if (!order) return;
    for (int sys = 0; sys < LSA_SENS_SYSTEMS; sys++) {
        const lsa_result *b = &s->base[sys];
        fprintf(f, "\n%s: status %s\n", system_title[sys], lsa_status_name(b->status));
        if (b->status != LAMSA_STATUS_OK) fprintf(f, "  (%s)\n", b->reason);
        int any = 0;
        for (int m = 0; m < LSA_METRIC_COUNT; m++) {
            if (!lsa_sensitivity_has_metric(s, sys, (lsa_metric)m)) continue;
            write_metric(f, s, order, sys, (lsa_metric)m);
            any = 1;
        }
        if (!any) fputs("  no metrics\n", f);
    }
    free(order);
    write_status_changes(f, s);
    int header = 0;
    for (size_t i = 0; i < s->nparams; i++) {
        if (s->params[i].method == LSA_SENS_CENTRAL) continue;
        if (!header) fputs("\none-sided differences:\n", f);
        header = 1;
        fprintf(f, "  %s: %s\n", s->params[i].name, s->params[i].note);
    }
    if (s->nskipped) fputs("\nskipped:\n", f);
    for (size_t i = 0; i < s->nskipped; i++)
        fprintf(f, "  %s: %s\n", s->skipped[i].name, s->skipped[i].reason);
}

/* ---- JSON ---- */

/* The shortest of %.15g, %.16g, %.17g that reads back as v (JSON has no
 * NaN or infinity: null). */
static void json_number(FILE *f, double v)
{
    if (!isfinite(v)) {
        fputs("null", f);
        return;
    }
    char buf[40];
    for (int digits = 15; digits <= 17; digits++) {
        snprintf(buf, sizeof buf, "%.*g", digits, v);
        if (strtod(buf, NULL) == v) break;
    }
    fputs(buf, f);
}

static void json_metric(FILE *f, const lsa_sensitivity *s, size_t *order, int sys, lsa_metric m)
{
    lsa_sensitivity_rank(s, sys, m, order);
    fputc('[', f);
    for (size_t i = 0; i < s->nparams; i++) {
        const lsa_sens_param *sp = &s->params[order[i]];
        const lsa_sens_cell *c = &sp->cell[sys][m];
        fprintf(f, "%s{\"parameter\": ", i ? ", " : "");
        lsa_json_string(f, sp->name);
        if (c->state == LSA_SENS_OK) {
            fputs(", \"elasticity\": ", f);
            json_number(f, c->elasticity);
            fputs(", \"method\": ", f);
            lsa_json_string(f, lsa_sens_method_name(sp->method));
        } else {
            char why[1024];
            lsa_sensitivity_cell_reason(s, order[i], sys, m, why, sizeof why);
            fputs(", \"elasticity\": null, \"reason\": ", f);
            lsa_json_string(f, why);
        }
        fputc('}', f);
    }
    fputc(']', f);
}

void lsa_sensitivity_write_json(FILE *f, const lsa_model *model, const lsa_sensitivity *s)
{
    fputs("{\"model\": ", f);
    lsa_json_string(f, model->name);
    fputs(", \"step\": ", f);
    json_number(f, s->step);
    fputs(", \"rtol\": ", f);
    json_number(f, model->solver.rtol);
    fputs(", \"integrator\": ", f);
    lsa_json_string(f, model->solver.method->name);
    fputs(",\n \"base\": {", f);
    for (int sys = 0; sys < LSA_SENS_SYSTEMS; sys++) {
        fprintf(f, "%s\"%s\": ", sys ? ", " : "", system_key[sys]);
        lsa_json_result(f, &s->base[sys]);
    }
    fputs("},\n \"parameters\": [", f);
    for (size_t i = 0; i < s->nparams; i++) {
        const lsa_sens_param *sp = &s->params[i];
        fprintf(f, "%s{\"parameter\": ", i ? ", " : "");
        lsa_json_string(f, sp->name);
        fputs(", \"value\": ", f);
        json_number(f, sp->value);
        fputs(", \"method\": ", f);
        lsa_json_string(f, lsa_sens_method_name(sp->method));
        if (sp->note[0]) {
            fputs(", \"note\": ", f);
            lsa_json_string(f, sp->note);
        }
        fputc('}', f);
    }
    fputs("],\n \"elasticities\": {", f);
    size_t *order = malloc((s->nparams ? s->nparams : 1) * sizeof *order);
    for (int sys = 0; order && sys < LSA_SENS_SYSTEMS; sys++) {
        fprintf(f, "%s\n  \"%s\": {", sys ? "," : "", system_key[sys]);
        const char *sep = "";
        for (int m = 0; m < LSA_METRIC_COUNT; m++) {
            if (!lsa_sensitivity_has_metric(s, sys, (lsa_metric)m)) continue;
            fprintf(f, "%s\n   \"%s\": ", sep, lsa_metric_table[m].name);
            json_metric(f, s, order, sys, (lsa_metric)m);
            sep = ",";
        }
        fputc('}', f);
    }
    free(order);
    fputs("},\n \"skipped\": [", f);
    for (size_t i = 0; i < s->nskipped; i++) {
        fprintf(f, "%s{\"parameter\": ", i ? ", " : "");
        lsa_json_string(f, s->skipped[i].name);
        fputs(", \"reason\": ", f);
        lsa_json_string(f, s->skipped[i].reason);
        fputc('}', f);
    }
    fputs("]}\n", f);
}
