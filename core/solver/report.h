/* report.h — filling an lsa_result (shared by LaMSA and direct runs). */
#ifndef LSA_REPORT_H
#define LSA_REPORT_H

#include <stdarg.h>

#include "solver/phase.h"

void lsa_result_reset(lsa_result *r);
void lsa_result_set(lsa_result *r, lsa_metric m, double value);
void lsa_result_status(lsa_result *r, lamsa_status s, const char *format, ...) LAMSA_PRINTF(3, 4);
/* The extrema a tracker saw: v_max, a_max, KE_max, P_max (+ F_um_min). */
void lsa_result_extrema(lsa_result *r, const lsa_tracker *tr, int with_f_um);
/* Take-off at the end of a phase: t_to, v_to (end mass), raw ẏ. */
void lsa_result_takeoff(lsa_result *r, const lsa_system *sys, const lsa_phase_end *end);
/* solver_failed from a phase end that is not a take-off. */
void lsa_result_phase_failure(lsa_result *r, const lsa_system *sys, const lsa_integrator *it,
                              const lsa_budget *budget, const lsa_phase_end *end, const char *phase,
                              const char *nan_source);
/* The properties components report once, checked (properties.c): 0, or
 * -1 with r's status solver_failed naming the component and value. */
int lsa_check_properties(const lsa_system *sys, lsa_result *r);
int lsa_check_load_properties(const lsa_system *sys, lsa_result *r);

/* End-mass displacement of spring coordinate y. */
double lsa_end_displacement(const lsa_system *sys, double y);

#endif
