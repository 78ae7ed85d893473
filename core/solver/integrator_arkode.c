/* integrator_arkode.c — integrator.h on SUNDIALS ARKODE ERKStep with the
 * Dormand–Prince 5(4) table, its root finding for events and its Hermite
 * dense output (degree 5). */
#include "solver/integrator_backend.h"

#include <arkode/arkode_erkstep.h>
#include <float.h>
#include <math.h>
#include <nvector/nvector_serial.h>
#include <stdio.h>
#include <stdlib.h>
#include <sundials/sundials_context.h>

typedef struct arkode_state {
    SUNContext sunctx;
    void *mem;
    N_Vector u;
    N_Vector dense;
    N_Vector abstol; /* per-component absolute tolerances */
    size_t dim;
    lsa_problem problem;
    int *events; /* directions */
    int *fired;
    size_t events_cap;
    double t_prev, t_now;
    double t_stop;   /* stop time set in ARKODE (NAN: none yet) */
    long rhs_done;   /* evaluations of freed ARKODE memories */
    int left_domain; /* the last step failed outside the domain */
    char error[160];
} arkode_state;

/* ARKODE's messages go into it->error, not to stderr. */
static void error_handler(int code, const char *module, const char *function, char *msg, void *data)
{
    arkode_state *it = data;
    snprintf(it->error, sizeof it->error, "%s %s (%d): %s", module, function, code, msg);
}

static int rhs_adapter(sunrealtype t, N_Vector u, N_Vector dudt, void *data)
{
    arkode_state *it = data;
    return it->problem.rhs(t, N_VGetArrayPointer(u), N_VGetArrayPointer(dudt), it->problem.ctx);
}

static int event_adapter(sunrealtype t, N_Vector u, sunrealtype *g, void *data)
{
    arkode_state *it = data;
    return it->problem.events(t, N_VGetArrayPointer(u), g, it->problem.ctx) < 0 ? -1 : 0;
}

static void *arkode_alloc(void)
{
    arkode_state *it = calloc(1, sizeof *it);
    if (!it) return NULL;
    if (SUNContext_Create(NULL, &it->sunctx) != 0) {
        free(it);
        return NULL;
    }
    return it;
}

static long current_rhs_evals(const arkode_state *it)
{
    long n = 0;
    if (it->mem) ERKStepGetNumRhsEvals(it->mem, &n);
    return n;
}

static void release_memory(arkode_state *it)
{
    it->rhs_done += current_rhs_evals(it);
    if (it->mem) ERKStepFree(&it->mem);
    if (it->u) N_VDestroy(it->u);
    if (it->dense) N_VDestroy(it->dense);
    if (it->abstol) N_VDestroy(it->abstol);
    it->mem = NULL;
    it->u = it->dense = it->abstol = NULL;
    it->dim = 0;
}

static void arkode_free(void *state)
{
    arkode_state *it = state;
    if (!it) return;
    release_memory(it);
    free(it->events);
    free(it->fired);
    SUNContext_Free(&it->sunctx);
    free(it);
}

static int fail(arkode_state *it, const char *what, int flag)
{
    if (!it->error[0])
        snprintf(it->error, sizeof it->error, "ARKODE %s failed (flag %d)", what, flag);
    return -1;
}

/* Create ARKODE memory for it->u, anew at every start: ERKStepReInit
 * (SUNDIALS 6.4) keeps the oldest entries of the step controller's error
 * and step histories, so a start would depend on the run before it. */
static int prepare_memory(arkode_state *it, double t0)
{
    if (it->mem) {
        it->rhs_done += current_rhs_evals(it);
        ERKStepFree(&it->mem);
    }
    it->mem = ERKStepCreate(rhs_adapter, t0, it->u, it->sunctx);
    if (!it->mem) return fail(it, "Create", -1);
    int flag = ERKStepSetTableNum(it->mem, ARKODE_DORMAND_PRINCE_7_4_5);
    if (flag == ARK_SUCCESS) flag = ERKStepSetInterpolantType(it->mem, ARK_INTERP_HERMITE);
    if (flag == ARK_SUCCESS) flag = ERKStepSetInterpolantDegree(it->mem, 5);
    return flag == ARK_SUCCESS ? 0 : fail(it, "setup", flag);
}

static int set_events(arkode_state *it, const lsa_problem *p)
{
    int flag = ERKStepRootInit(it->mem, (int)p->nevents, p->nevents ? event_adapter : NULL);
    if (flag != ARK_SUCCESS) return fail(it, "RootInit", flag);
    if (p->nevents == 0) return 0;
    if (p->nevents > it->events_cap) {
        int *grown = realloc(it->events, p->nevents * sizeof *grown);
        if (!grown) return fail(it, "events allocation", -1);
        it->events = grown;
        grown = realloc(it->fired, p->nevents * sizeof *grown);
        if (!grown) return fail(it, "events allocation", -1);
        it->fired = grown;
        it->events_cap = p->nevents;
    }
    for (size_t k = 0; k < p->nevents; k++) it->events[k] = p->directions ? p->directions[k] : 0;
    if (p->directions) {
        flag = ERKStepSetRootDirection(it->mem, it->events);
        if (flag != ARK_SUCCESS) return fail(it, "SetRootDirection", flag);
    }
    ERKStepSetNoInactiveRootWarn(it->mem);
    return 0;
}

static int set_tolerances(arkode_state *it, const lsa_problem *p, double rtol, double atol)
{
    if (!p->atol_factor) return ERKStepSStolerances(it->mem, rtol, atol);
    double *a = N_VGetArrayPointer(it->abstol);
    for (size_t i = 0; i < p->dim; i++) a[i] = atol * p->atol_factor[i];
    return ERKStepSVtolerances(it->mem, rtol, it->abstol);
}

static int arkode_start(void *state, const lsa_problem *p, double t0, const double *u0, double rtol,
                        double atol)
{
    arkode_state *it = state;
    it->problem = *p;
    it->error[0] = '\0';
    if (it->dim != p->dim) release_memory(it);
    if (!it->u) {
        it->u = N_VNew_Serial((sunindextype)p->dim, it->sunctx);
        it->dense = N_VNew_Serial((sunindextype)p->dim, it->sunctx);
        it->abstol = N_VNew_Serial((sunindextype)p->dim, it->sunctx);
        if (!it->u || !it->dense || !it->abstol) return fail(it, "N_VNew", -1);
        it->dim = p->dim;
    }
    double *u = N_VGetArrayPointer(it->u);
    for (size_t i = 0; i < p->dim; i++) u[i] = u0[i];
    if (prepare_memory(it, t0) != 0) return -1;
    int flag = set_tolerances(it, p, rtol, atol);
    if (flag == ARK_SUCCESS) flag = ERKStepSetUserData(it->mem, it);
    if (flag == ARK_SUCCESS) flag = ERKStepSetErrHandlerFn(it->mem, error_handler, it);
    if (flag == ARK_SUCCESS) flag = ERKStepSetMaxNumSteps(it->mem, -1);
    if (flag == ARK_SUCCESS) flag = ERKStepSetMaxStep(it->mem, 0.0);
    if (flag != ARK_SUCCESS) return fail(it, "options", flag);
    it->t_prev = it->t_now = t0;
    it->t_stop = NAN;
    return set_events(it, p);
}

static lsa_step_result arkode_step(void *state, double t_stop, double *t, double *u)
{
    arkode_state *it = state;
    double target = isfinite(t_stop) ? t_stop : DBL_MAX / 4;
    if (target != it->t_stop) {
        if (ERKStepSetStopTime(it->mem, target) != ARK_SUCCESS) {
            fail(it, "SetStopTime", -1);
            return LSA_STEP_FAILED;
        }
        it->t_stop = target;
    }
    sunrealtype tret = it->t_now;
    /* In one-step mode tout only sets the scale of the first step. */
    double tout = fmin(target, it->t_now + it->problem.time_scale);
    int flag = ERKStepEvolve(it->mem, tout, it->u, &tret, ARK_ONE_STEP);
    it->left_domain = flag == ARK_UNREC_RHSFUNC_ERR || flag == ARK_REPTD_RHSFUNC_ERR;
    if (flag < 0) {
        fail(it, "step", flag);
        return LSA_STEP_FAILED;
    }
    /* The reported piece [t_prev, t_now] lies inside ARKODE's last internal
     * step, where the dense output is valid. */
    it->t_prev = it->t_now;
    it->t_now = tret;
    *t = tret;
    const double *src = N_VGetArrayPointer(it->u);
    for (size_t i = 0; i < it->dim; i++) u[i] = src[i];
    if (flag == ARK_ROOT_RETURN) {
        ERKStepGetRootInfo(it->mem, it->fired);
        return LSA_STEP_EVENT;
    }
    return flag == ARK_TSTOP_RETURN ? LSA_STEP_STOP : LSA_STEP_OK;
}

static int arkode_set_max_step(void *state, double h_max)
{
    arkode_state *it = state;
    return ERKStepSetMaxStep(it->mem, h_max) == ARK_SUCCESS ? 0 : fail(it, "SetMaxStep", -1);
}

static const int *arkode_events(const void *state)
{
    const arkode_state *it = state;
    return it->fired;
}

static int arkode_dense(void *state, double t, double *u)
{
    arkode_state *it = state;
    if (ERKStepGetDky(it->mem, t, 0, it->dense) != ARK_SUCCESS) return -1;
    const double *src = N_VGetArrayPointer(it->dense);
    for (size_t i = 0; i < it->dim; i++) u[i] = src[i];
    return 0;
}

static double arkode_step_start(const void *state)
{
    const arkode_state *it = state;
    return it->t_prev;
}

static double arkode_last_step(const void *state)
{
    const arkode_state *it = state;
    double h = 0;
    if (it->mem) ERKStepGetLastStep(it->mem, &h);
    return h;
}

static long arkode_rhs_evals(const void *state)
{
    const arkode_state *it = state;
    return it->rhs_done + current_rhs_evals(it);
}

static const char *arkode_error(const void *state)
{
    const arkode_state *it = state;
    return it->error;
}

static int arkode_left_domain(const void *state)
{
    const arkode_state *it = state;
    return it->left_domain;
}

const lsa_integrator_type lsa_integrator_arkode_type = {
    .name = "arkode",
    .alloc = arkode_alloc,
    .free = arkode_free,
    .start = arkode_start,
    .step = arkode_step,
    .events = arkode_events,
    .set_max_step = arkode_set_max_step,
    .dense = arkode_dense,
    .step_start = arkode_step_start,
    .last_step = arkode_last_step,
    .rhs_evals = arkode_rhs_evals,
    .error = arkode_error,
    .left_domain = arkode_left_domain,
};
const lsa_integrator_type *const lsa_integrator_arkode = &lsa_integrator_arkode_type;
