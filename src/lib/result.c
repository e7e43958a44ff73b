/* result.c - best-so-far bookkeeping, budgets, clock and trace hooks (solver_internal.h). */
#include <stddef.h>
#include "solver_internal.h"
#include "rmath.h"

static double now(const swarmik_hooks *hooks)
{
    return hooks->clock != NULL ? hooks->clock(hooks->clock_ctx) : -1.0;
}

void swarmik_solver_begin(swarmik_hooks *dst, const swarmik_hooks *src, double *t0,
                  swarmik_result *res, int dim)
{
    int j;
    if (src != NULL) {
        *dst = *src;
    } else {
        dst->clock = NULL;
        dst->clock_ctx = NULL;
        dst->trace = NULL;
        dst->trace_ctx = NULL;
    }
    *t0 = now(dst);
    res->dim = dim;
    for (j = 0; j < SWARMIK_MAX_DIM; j++)
        res->x[j] = 0;
    res->f = R_HUGE;
    res->iterations = 0;
    res->best_iteration = 0;
    res->evaluations = 0;
    res->best_evaluation = 0;
    res->solution_time_s = -1.0;
    res->compute_time_s = -1.0;
    res->stop = SWARMIK_STOP_NONE;
}

void swarmik_solver_offer(swarmik_result *res, const swarmik_real x[], swarmik_real f)
{
    swarmik_solver_offer_strided(res, x, 1, f);
}

void swarmik_solver_offer_strided(swarmik_result *res, const swarmik_real x[], int stride,
                                  swarmik_real f)
{
    int j;
    res->evaluations++;
    if (!(f < res->f) && res->best_evaluation != 0)
        return;
    for (j = 0; j < res->dim; j++)
        res->x[j] = x[(long)j * stride];
    res->f = f;
    res->best_iteration = res->iterations;
    res->best_evaluation = res->evaluations;
}

static swarmik_stop stop_reason(const swarmik_result *res, const swarmik_solver_limits *lim)
{
    if (lim->tol > 0 && res->f <= lim->tol)
        return SWARMIK_STOP_TOLERANCE;
    if (lim->max_evaluations > 0 && res->evaluations >= lim->max_evaluations)
        return SWARMIK_STOP_EVALUATIONS;
    if (res->iterations >= lim->max_iterations)
        return SWARMIK_STOP_ITERATIONS;
    return SWARMIK_STOP_NONE;
}

/* The times of an iteration that just ended; the best's if it was found in it. */
static void stamp(swarmik_result *res, const swarmik_hooks *hooks, double t0)
{
    double t = now(hooks);
    if (t < 0 || t0 < 0)
        return;
    res->compute_time_s = t - t0;
    if (res->best_iteration == res->iterations)
        res->solution_time_s = t - t0;
}

static swarmik_status finish(swarmik_result *res, const swarmik_hooks *hooks, double t0,
                             const swarmik_solver_limits *lim)
{
    stamp(res, hooks, t0);
    res->stop = stop_reason(res, lim);
    if (hooks->trace != NULL && hooks->trace(hooks->trace_ctx, res) != 0 &&
        res->stop == SWARMIK_STOP_NONE)
        res->stop = SWARMIK_STOP_CALLER;
    return res->stop == SWARMIK_STOP_NONE ? SWARMIK_OK : SWARMIK_DONE;
}

swarmik_status swarmik_solver_after_init(swarmik_result *res, const swarmik_hooks *hooks, double t0,
                                 const swarmik_solver_limits *lim)
{
    return finish(res, hooks, t0, lim);
}

swarmik_status swarmik_solver_after_iteration(swarmik_result *res, const swarmik_hooks *hooks, double t0,
                                      const swarmik_solver_limits *lim)
{
    return finish(res, hooks, t0, lim);
}
