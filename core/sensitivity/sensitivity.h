/* sensitivity.h — elasticities of every metric of both systems with
 * respect to a model's parameters (`lamsa sensitivity`).
 *
 * The elasticity of a metric M with respect to a parameter p is
 * E = (p/M) ∂M/∂p, the relative change of M per relative change of p
 * (M ∝ p^a has E = a).  With g(s) = M(p (1 + s)) it is g'(0)/g(0), found
 * by central differences at a relative step h:
 *     E ≈ (g(h) - g(-h)) / (2 h g(0)),
 * with an error ~h² (truncation) + ~rtol/h (the solver's error in each
 * metric, amplified by the division; solver.rtol bounds it).  Each
 * perturbed point re-evaluates the model's expression parameters, so
 * coupled parameters follow.  Where p (1 ± h) leaves the parameter's
 * range, or the plugin rejects it, the second-order one-sided difference
 * on the other side is used, (∓3 g(0) ± 4 g(±h) ∓ g(±2h)) / (2 h g(0)),
 * or the first-order one (g(±h) - g(0)) / (±h g(0)) when p (1 ± 2h) is
 * unusable too.  No I/O: report.h writes the results. */
#ifndef LSA_SENSITIVITY_H
#define LSA_SENSITIVITY_H

#include <stddef.h>

#include "base/diag.h"
#include "model/model.h"
#include "solver/simulate.h"

/* The two systems of every evaluation. */
enum { LSA_SENS_LAMSA = 0, LSA_SENS_DIRECT = 1, LSA_SENS_SYSTEMS = 2 };

/* A component parameter: role and index in its component's table. */
typedef struct lsa_param_ref {
    int role;
    int param;
} lsa_param_ref;

typedef enum lsa_sens_method {
    LSA_SENS_CENTRAL = 0, /* p(1+h), p(1-h)                        */
    LSA_SENS_FORWARD,     /* p, p(1+h), p(1+2h): second order       */
    LSA_SENS_BACKWARD,    /* p, p(1-h), p(1-2h): second order       */
    LSA_SENS_FORWARD1,    /* p, p(1+h): first order                 */
    LSA_SENS_BACKWARD1    /* p, p(1-h): first order                 */
} lsa_sens_method;

/* "central", "forward", "backward", "forward_first_order", ... */
const char *lsa_sens_method_name(lsa_sens_method m);

/* The state of one elasticity (parameter, system, metric). */
typedef enum lsa_sens_state {
    LSA_SENS_OK = 0,    /* computed                                */
    LSA_SENS_ZERO_BASE, /* M = 0 at the base point: undefined      */
    LSA_SENS_STATUS,    /* a perturbed point has another status    */
    LSA_SENS_ABSENT     /* the metric is missing (or not finite) at
                           a perturbed point                       */
} lsa_sens_state;

typedef struct lsa_sens_cell {
    lsa_sens_state state;
    double elasticity; /* when state is LSA_SENS_OK               */
    int point;         /* STATUS / ABSENT: which perturbed point  */
} lsa_sens_cell;

/* A perturbed evaluation: the parameter at value * factor. */
typedef struct lsa_sens_point {
    double factor; /* 1 + h, 1 - h, 1 ± 2h */
    lsa_result result[LSA_SENS_SYSTEMS];
} lsa_sens_point;

typedef struct lsa_sens_param {
    lsa_param_ref ref;
    char name[96]; /* "spring.k0"                            */
    double value;  /* at the base point                      */
    lsa_sens_method method;
    char note[640]; /* why one-sided; empty for central       */
    size_t npoints;
    lsa_sens_point point[2];
    /* Meaningful for the metrics the base point reports (finite). */
    lsa_sens_cell cell[LSA_SENS_SYSTEMS][LSA_METRIC_COUNT];
} lsa_sens_param;

typedef struct lsa_sens_skip {
    char name[96];
    char reason[1280];
} lsa_sens_skip;

typedef struct lsa_sensitivity {
    double step; /* relative step h       */
    lsa_result base[LSA_SENS_SYSTEMS];
    lsa_sens_param *params; /* evaluated, in order   */
    size_t nparams;
    lsa_sens_skip *skipped; /* in order of selection */
    size_t nskipped;
} lsa_sensitivity;

/* The default relative step for a model's solver.rtol: the step that
 * balances truncation (~h²) against the solver's error (~K rtol / h),
 * h = cbrt(K rtol) with K = LSA_SENS_NOISE_FACTOR, kept in [1e-5, 1e-2]
 * and rounded to two significant digits (1e-3 at rtol 1e-10, 4.6e-3 at
 * the default 1e-8).  K = 10: the measured error of the metrics is mostly
 * far below rtol, with rare excursions to ~100 rtol (a take-off located
 * on a polluted step). */
#define LSA_SENS_NOISE_FACTOR 10.0
double lsa_sensitivity_default_step(double rtol);
/* Largest step accepted (p (1 - 2h) must keep p's sign). */
#define LSA_SENS_MAX_STEP 0.25
/* Estimated error of an elasticity (of order 1) at step h:
 * h² + K rtol / h. */
double lsa_sensitivity_error_estimate(double step, double rtol);
/* Checks a step: 0 (with a warning in diag when the estimated error
 * exceeds 1e-3: h too small for rtol, or too large), or -1 with an error
 * when it is not a number in (0, LSA_SENS_MAX_STEP]. */
int lsa_sensitivity_check_step(double step, double rtol, lsa_diag *diag);

/* Resolves "role.param" against the model's components.  Returns 0, or
 * -1 with an error in diag (an unknown role or parameter, with a "did you
 * mean"). */
int lsa_sensitivity_find_param(const lsa_model *model, const char *spec, lsa_param_ref *out,
                               lsa_diag *diag);

/* Return values of lsa_sensitivity_compute. */
enum { LSA_SENS_DONE = 0, LSA_SENS_BAD_INPUT = -1, LSA_SENS_INTERNAL = -2 };

/* Computes the elasticities of every metric of both systems for the
 * parameters `refs` (nrefs of them; nrefs 0: every numeric parameter of
 * every component).  Parameters at 0, ±∞, absent (NaN, DERIVED), boolean,
 * or given by an expression are skipped with a reason, as is a parameter
 * with no usable perturbation on either side.  Returns LSA_SENS_DONE with
 * *out filled (free with lsa_sensitivity_free), LSA_SENS_BAD_INPUT when
 * the base point cannot be simulated (errors in diag), LSA_SENS_INTERNAL
 * (out of memory, or a run that failed without a reason).  *out is safe
 * to free in every case. */
int lsa_sensitivity_compute(const lsa_model *model, const lsa_param_ref *refs, size_t nrefs,
                            double step, lsa_sensitivity *out, lsa_diag *diag);
void lsa_sensitivity_free(lsa_sensitivity *s);

/* Does the base point report metric m of `system` (finite)? */
int lsa_sensitivity_has_metric(const lsa_sensitivity *s, int system, lsa_metric m);

/* Fills order[0..nparams) with parameter indices ranked for (system, m):
 * computed elasticities by decreasing magnitude (ties in selection
 * order), then the unavailable ones in selection order. */
void lsa_sensitivity_rank(const lsa_sensitivity *s, int system, lsa_metric m, size_t *order);

/* Why the elasticity of cell (param, system, m) is unavailable (empty
 * when it was computed). */
void lsa_sensitivity_cell_reason(const lsa_sensitivity *s, size_t param, int system, lsa_metric m,
                                 char *buf, size_t size);

#endif
