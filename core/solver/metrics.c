/* metrics.c — the metric, time-series column and phase names of model.md
 * §7, and the per-thread workspace. */
#include <stddef.h>
#include <stdlib.h>

#include "solver/integrator.h"
#include "solver/simulate.h"
#include "solver/workspace.h"

const lsa_metric_info lsa_metric_table[LSA_METRIC_COUNT] = {
    [LSA_Y0] = {"y0", "m", "loaded displacement (at the end mass)", 0},
    [LSA_T_L] = {"t_L", "s", "unlatching duration", 0},
    [LSA_Y_UNLATCH] = {"y_unlatch", "m", "displacement when contact ends (end mass)", 0},
    [LSA_T_TO] = {"t_to", "s", "take-off time", 1},
    [LSA_V_TO] = {"v_to", "m/s", "velocity at take-off (end mass)", 1},
    [LSA_V_MAX] = {"v_max", "m/s", "largest |velocity| (end mass)", 1},
    [LSA_A_MAX] = {"a_max", "m/s^2", "largest |acceleration| (end mass)", 1},
    [LSA_KE_MAX] = {"KE_max", "J", "largest kinetic energy of the load", 1},
    [LSA_P_MAX] = {"P_max", "W", "largest |power| into the load", 1},
    [LSA_F_UM_MIN] = {"F_um_min", "N", "smallest unlatching-motor force", 0},
    [LSA_W_UM] = {"W_um", "J", "work of the unlatching motor", 0},
    [LSA_E_SPRING] = {"E_spring", "J", "elastic energy stored at y0", 0},
    [LSA_W_FRICTION] = {"W_friction", "J", "work dissipated by sliding friction", 0},
};

int lsa_metric_ratio(const lsa_result *lamsa, const lsa_result *direct, lsa_metric m, double *ratio)
{
    if (!lsa_result_has(lamsa, m) || !lsa_result_has(direct, m)) return -1;
    double a = lamsa->value[m], b = direct->value[m];
    if (a == 0 || b == 0) return -1;
    *ratio = m == LSA_T_TO ? b / a : a / b;
    return 0;
}

#define COLUMN(id, member, unit)                                                                   \
    [id] = {#member, unit, #member " [" unit "]", offsetof(lsa_sample, member)}
#define COLUMN_NAMED(id, name, member, unit)                                                       \
    [id] = {name, unit, name " [" unit "]", offsetof(lsa_sample, member)}

const lsa_column_info lsa_sample_columns[LSA_SAMPLE_COLUMNS] = {
    COLUMN(LSA_COL_T, t, "s"),
    COLUMN(LSA_COL_Y, y, "m"),
    COLUMN(LSA_COL_YDOT, ydot, "m/s"),
    COLUMN(LSA_COL_YDDOT, yddot, "m/s^2"),
    COLUMN(LSA_COL_X, x, "m"),
    COLUMN(LSA_COL_XDOT, xdot, "m/s"),
    COLUMN(LSA_COL_LATCH_NORMAL, latch_normal, "N"),
    COLUMN(LSA_COL_LATCH_FRICTION, latch_friction, "N"),
    COLUMN(LSA_COL_LOAD_NORMAL, load_normal, "N"),
    COLUMN(LSA_COL_LOAD_FRICTION, load_friction, "N"),
    COLUMN_NAMED(LSA_COL_F_SP, "F_sp", spring_force, "N"),
    COLUMN_NAMED(LSA_COL_F_MOTOR, "F_motor", motor_force, "N"),
};

const char *lsa_loading_limit_name(lsa_loading_limit limit)
{
    switch (limit) {
    case LSA_LIMIT_MOTOR: return "motor";
    case LSA_LIMIT_RANGE: return "range";
    case LSA_LIMIT_MAX_LATCHING_DIST: return "max_latching_dist";
    case LSA_LIMIT_FRICTION: return "friction";
    default: return NULL;
    }
}

const char *lsa_phase_name(lsa_phase_kind phase)
{
    switch (phase) {
    case LSA_PHASE_UNLATCHING: return "unlatching";
    case LSA_PHASE_ACTUATION: return "actuation";
    case LSA_PHASE_DIRECT: return "direct";
    default: return "?";
    }
}

lsa_workspace *lsa_workspace_new(void)
{
    lsa_workspace *w = calloc(1, sizeof *w);
    if (!w) return NULL;
    for (int i = 0; i < LSA_INTEGRATOR_TYPE_COUNT; i++)
        if (!(w->integrator[i] = lsa_integrator_new(lsa_integrator_types[i]))) {
            lsa_workspace_free(w);
            return NULL;
        }
    return w;
}

void lsa_workspace_free(lsa_workspace *w)
{
    if (!w) return;
    for (int i = 0; i < LSA_INTEGRATOR_TYPE_COUNT; i++) lsa_integrator_free(w->integrator[i]);
    free(w);
}

lsa_integrator *lsa_workspace_integrator(lsa_workspace *w, const lsa_integrator_type *type)
{
    for (int i = 0; i < LSA_INTEGRATOR_TYPE_COUNT; i++)
        if (lsa_integrator_types[i] == type) return w->integrator[i];
    return w->integrator[0];
}
