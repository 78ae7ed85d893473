/* results.h — what a simulation reports (model.md §7): the metrics and their
 * table, statuses by name, the result of one run, and its time-series rows
 * by phase. */
#ifndef LSA_RESULTS_H
#define LSA_RESULTS_H

#include <stddef.h>
#include <stdint.h>

#include "base/names.h"
#include "lamsa/plugin.h"

/* The integrated phases a time-series row belongs to, numbered as the
 * spec's sections: unlatching (§3), spring actuation (§4), direct
 * actuation (§5). */
typedef enum lsa_phase_kind {
    LSA_PHASE_UNLATCHING = 2,
    LSA_PHASE_ACTUATION = 3,
    LSA_PHASE_DIRECT = 5
} lsa_phase_kind;

/* "unlatching", "actuation", "direct" (the time series' phase column). */
const char *lsa_phase_name(lsa_phase_kind phase);

/* Metrics of model.md §7, as reported (end-mass quantities at the end mass). */
typedef enum lsa_metric {
    LSA_Y0 = 0,
    LSA_T_L,
    LSA_Y_UNLATCH,
    LSA_T_TO,
    LSA_V_TO,
    LSA_V_MAX,
    LSA_A_MAX,
    LSA_KE_MAX,
    LSA_P_MAX,
    LSA_F_UM_MIN,
    LSA_W_UM,
    LSA_E_SPRING,
    LSA_METRIC_COUNT
} lsa_metric;

typedef struct lsa_metric_info {
    const char *name; /* model.md §7 name, e.g. "v_max" */
    const char *unit; /* SI unit                   */
    const char *doc;
    int direct; /* reported for direct actuation too */
} lsa_metric_info;

extern const lsa_metric_info lsa_metric_table[LSA_METRIC_COUNT];

typedef struct lsa_result {
    lamsa_status status;
    double value[LSA_METRIC_COUNT];
    uint32_t present; /* bit m set: value[m] exists for this status */
    char reason[512]; /* why, for a status other than ok            */
    /* Raw quantities for invariant checks (model.md §8), in the spring's
     * coordinate: */
    double t_release;       /* when the latch started to slide, s (0 unless
                               it waited for its motor, model.md §3)         */
    double xdot_unlatch;    /* latch velocity when contact ended, m/s      */
    double ydot_takeoff;    /* load velocity at take-off, m/s              */
    double kinetic_takeoff; /* KE of load, lever and spring (m_s/3) at
                               take-off, J (model.md §8's left side, less the
                               latch's)                                  */
    double effective_mass;  /* m_eff, kg                                   */
    long rhs_evals;         /* evaluations of the equations of motion in
                               this run: integrator stages, event and
                               extremum functions (3 per call)          */
} lsa_result;

static inline int lsa_result_has(const lsa_result *r, lsa_metric m)
{
    return (r->present >> m) & 1u;
}

/* LaMSA's value of metric m over direct actuation's, for a time direct's
 * over LaMSA's (> 1: LaMSA does better; docs/sweeps.md, ratio.METRIC).
 * 0, or -1 when either result lacks the metric or either value is 0. */
int lsa_metric_ratio(const lsa_result *lamsa, const lsa_result *direct, lsa_metric m,
                     double *ratio);

/* One time-series row (model.md §7), in the spring's coordinate y. */
typedef struct lsa_sample {
    double t, y, ydot, yddot, x, xdot;
    double latch_normal, latch_friction; /* on the latch, along x, N */
    double load_normal, load_friction;   /* on the load, along y, N  */
    double spring_force, motor_force;    /* F_sp; F_um (LaMSA) or the
                                            loading motor (direct), N */
    lsa_phase_kind phase;
} lsa_sample;

/* The numeric columns of a row, in the order of the time-series files
 * (model.md §7), each once: name, SI unit, "name [unit]" as a file's
 * header writes it, and where it stands in lsa_sample.  The phase follows
 * them as the last column ("phase"). */
enum {
    LSA_COL_T,
    LSA_COL_Y,
    LSA_COL_YDOT,
    LSA_COL_YDDOT,
    LSA_COL_X,
    LSA_COL_XDOT,
    LSA_COL_LATCH_NORMAL,
    LSA_COL_LATCH_FRICTION,
    LSA_COL_LOAD_NORMAL,
    LSA_COL_LOAD_FRICTION,
    LSA_COL_F_SP,
    LSA_COL_F_MOTOR,
    LSA_SAMPLE_COLUMNS
};
typedef struct lsa_column_info {
    const char *name;
    const char *unit;
    const char *header;
    size_t offset;
} lsa_column_info;
extern const lsa_column_info lsa_sample_columns[LSA_SAMPLE_COLUMNS];
#define LSA_PHASE_COLUMN "phase"

static inline double lsa_sample_value(const lsa_sample *row, int column)
{
    return *(const double *)(const void *)((const char *)row + lsa_sample_columns[column].offset);
}

typedef int (*lsa_sample_fn)(const lsa_sample *row, void *ctx);

/* Time-series request: `samples` rows per phase, uniformly spaced, plus
 * the phase's end.  Needs the phase ends, so lsa_simulate_* run twice. */
typedef struct lsa_series {
    int samples;
    lsa_sample_fn sink;
    void *ctx;
} lsa_series;

#endif
