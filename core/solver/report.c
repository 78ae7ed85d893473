/* report.c — filling an lsa_result (report.h). */
#include "solver/report.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

void lsa_result_reset(lsa_result *r)
{
    memset(r, 0, sizeof *r);
    for (int m = 0; m < LSA_METRIC_COUNT; m++) r->value[m] = NAN;
    r->t_release = r->xdot_unlatch = r->ydot_takeoff = r->effective_mass = NAN;
    r->kinetic_takeoff = NAN;
    r->loading_limit = LSA_LIMIT_NONE;
}

void lsa_result_set(lsa_result *r, lsa_metric m, double value)
{
    r->value[m] = value;
    r->present |= 1u << m;
}

void lsa_result_status(lsa_result *r, lamsa_status s, const char *format, ...)
{
    r->status = s;
    va_list ap;
    va_start(ap, format);
    vsnprintf(r->reason, sizeof r->reason, format, ap);
    va_end(ap);
}

void lsa_result_extrema(lsa_result *r, const lsa_tracker *tr, int with_f_um)
{
    lsa_result_set(r, LSA_V_MAX, tr->value[LSA_TRACK_V]);
    lsa_result_set(r, LSA_A_MAX, tr->value[LSA_TRACK_A]);
    lsa_result_set(r, LSA_KE_MAX, tr->value[LSA_TRACK_KE]);
    lsa_result_set(r, LSA_P_MAX, tr->value[LSA_TRACK_P]);
    if (with_f_um) lsa_result_set(r, LSA_F_UM_MIN, tr->value[LSA_TRACK_F_UM]);
}

void lsa_result_takeoff(lsa_result *r, const lsa_system *sys, const lsa_phase_end *end)
{
    const lsa_sample *row = &end->at_end.row;
    lamsa_end_kinematics e;
    lsa_end_kinematics(sys, row->y, row->ydot, row->yddot, &e);
    lsa_result_set(r, LSA_T_TO, end->t);
    lsa_result_set(r, LSA_V_TO, e.velocity);
    r->ydot_takeoff = row->ydot;
    r->kinetic_takeoff = lsa_load_kinetic_energy(sys, row->y, row->ydot) +
                         0.5 * (row->phase == LSA_PHASE_DIRECT ? 0.0 : sys->spring_mass / 3.0) *
                             row->ydot * row->ydot;
}

/* Why a phase ended without a take-off, with the limit that ran out. */
static const char *end_reason_text(int reason, const lsa_budget *b, char *buf, size_t n)
{
    switch (reason) {
    case LSA_END_HORIZON: return "no take-off within the integration bound";
    case LSA_END_STEPS:
        snprintf(buf, n, "step budget exhausted (%ld integrator steps, solver.max_steps)",
                 b->max_steps);
        return buf;
    case LSA_END_BUDGET:
        snprintf(buf, n,
                 "work budget exhausted (%ld evaluations of the equations of motion, "
                 "solver.max_evaluations)",
                 b->max_evaluations);
        return buf;
    case LSA_END_NONFINITE: return "the state became non-finite";
    case LSA_END_OUTSIDE: return "the phase ended at a state outside the model's domain";
    default: return "integration failed";
    }
}

/* "spring (exponential_spring)" for the role named `role`. */
static const char *component_label(const lsa_system *sys, const char *role, char *buf, size_t n)
{
    for (int k = 0; k < LSA_ROLE_COUNT; k++)
        if (strcmp(lsa_role_name((lsa_role)k), role) == 0) {
            snprintf(buf, n, "%s (%s)", role, sys->part[k].desc->name);
            return buf;
        }
    return role;
}

void lsa_result_phase_failure(lsa_result *r, const lsa_system *sys, const lsa_integrator *it,
                              const lsa_budget *budget, const lsa_phase_end *end, const char *phase,
                              const char *nan_source)
{
    const char *detail = end->reason == LSA_END_FAILED ? lsa_integrator_error(it) : "";
    char label[160], why[160];
    if (nan_source)
        lsa_result_status(r, LAMSA_STATUS_SOLVER_FAILED,
                          "%s: %s at t = %.9g s: %s returned a non-finite value; %s", phase,
                          end_reason_text(end->reason, budget, why, sizeof why), end->t,
                          component_label(sys, nan_source, label, sizeof label), detail);
    else
        lsa_result_status(r, LAMSA_STATUS_SOLVER_FAILED, "%s: %s at t = %.9g s %s", phase,
                          end_reason_text(end->reason, budget, why, sizeof why), end->t, detail);
}

double lsa_end_displacement(const lsa_system *sys, double y)
{
    lamsa_end_kinematics e;
    lsa_end_kinematics(sys, y, 0.0, 0.0, &e);
    return e.displacement;
}
