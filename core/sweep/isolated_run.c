/* isolated_run.c — `lamsa run --isolate` (isolate.h): the LaMSA system and
 * direct actuation, each simulated in a worker process of its own. */

#include "sweep/isolate.h"
#include "sweep/sweep_point.h"

/* A worker's reply: one system's result, and the messages of its run. */
typedef struct run_reply {
    int rc;              /* lsa_simulate_*'s, -1 also when create failed */
    char messages[3072]; /* its lsa_diag, packed (lsa_diag_pack)         */
    lsa_result result;
} run_reply;

typedef struct run_job_context {
    const lsa_model *model;
    const lsa_series *const *series;
    lsa_workspace *workspace;
} run_job_context;

/* Job LSA_SWEEP_LAMSA or LSA_SWEEP_DIRECT, in a worker. */
static void run_system(void *ctx, size_t job, void *reply)
{
    const run_job_context *c = ctx;
    run_reply *out = reply;
    lsa_diag d;
    lsa_diag_init(&d);
    lsa_system sys;
    out->rc = -1;
    if (lsa_model_system_create(&sys, c->model, NULL, &d) == 0) {
        const lsa_solver_settings *s = &c->model->solver;
        out->rc = job == LSA_SWEEP_LAMSA
                      ? lsa_simulate_lamsa(&sys, s, c->workspace, &out->result, c->series[0])
                      : lsa_simulate_direct(&sys, s, c->workspace, &out->result, c->series[1]);
        lsa_system_destroy(&sys);
    }
    lsa_diag_pack(&d, out->messages, sizeof out->messages);
    lsa_diag_free(&d);
}

/* Both workers create the same components: a message is kept once. */
static void unpack_messages(const run_reply *reply, lsa_diag *d)
{
    lsa_diag got;
    lsa_diag_init(&got);
    lsa_diag_unpack(&got, reply->messages, sizeof reply->messages);
    lsa_diag_append_new(d, &got);
    lsa_diag_free(&got);
}

/* Both jobs' ends into lamsa, direct.  0, or -1 if a run reported an error. */
static int collect(lsa_pool *pool, lsa_result *lamsa, lsa_result *direct, lsa_diag *d)
{
    run_reply reply;
    char failure[256];
    size_t job;
    int rc = 0, got;
    while ((got = lsa_pool_wait(pool, &job, &reply, failure, sizeof failure)) == 1) {
        lsa_result *r = job == LSA_SWEEP_LAMSA ? lamsa : direct;
        if (*failure) {
            lsa_result_plugin_failed(r, failure);
            continue;
        }
        *r = reply.result;
        unpack_messages(&reply, d);
        if (reply.rc != 0) rc = -1;
    }
    if (got < 0) lsa_diag_error(d, (lsa_pos){0}, "waiting for the worker processes failed");
    return got < 0 ? -1 : rc;
}

int lsa_run_isolated(const lsa_model *model, const lsa_series *const series[2], double timeout,
                     lsa_result *lamsa, lsa_result *direct, lsa_diag *d)
{
    run_job_context ctx = {model, series, lsa_workspace_new()};
    lsa_isolated_work work = {run_system, &ctx, sizeof(run_reply)};
    lsa_pool *pool = ctx.workspace ? lsa_pool_new(&work, 2, timeout) : NULL;
    int rc = -1;
    if (!pool)
        lsa_diag_error(d, (lsa_pos){0}, "out of memory");
    else if (lsa_pool_submit(pool, LSA_SWEEP_LAMSA) != 0 ||
             lsa_pool_submit(pool, LSA_SWEEP_DIRECT) != 0)
        lsa_diag_error(d, (lsa_pos){0}, "cannot start a worker process");
    else
        rc = collect(pool, lamsa, direct, d);
    lsa_pool_free(pool);
    lsa_workspace_free(ctx.workspace);
    return rc;
}
