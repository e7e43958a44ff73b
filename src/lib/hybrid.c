/* hybrid.c - a small swarm, the problem's local refinement, restarts (hybrid.h). */
#include <stddef.h>
#include "swarmik/hybrid.h"
#include "solver_internal.h"
#include "rmath.h"

void swarmik_hybrid_config_default(swarmik_hybrid_config *cfg)
{
    swarmik_abc_config_default(&cfg->swarm);
    /* Measured on 1000 targets (make bench): 5 food sources and one cycle
     * find a basin LM finishes in ~1.05 attempts on average; longer swarms
     * only add time. */
    cfg->swarm.colony = 10;
    cfg->swarm.max_cycles = 1;
    swarmik_refine_config_default(&cfg->refine);
#ifdef SWARMIK_REAL_FLOAT
    cfg->tol = SWARMIK_R(1e-5);
#else
    cfg->tol = SWARMIK_R(1e-9);
#endif
    cfg->max_attempts = 200;
    cfg->max_evaluations = 0;
}

swarmik_status swarmik_hybrid_config_check(const swarmik_hybrid_config *cfg,
                                           swarmik_config_fault *fault)
{
    swarmik_status st;
    if (cfg == NULL)
        return swarmik_fault(fault, NULL, "a configuration", SWARMIK_EINVAL);
    if (cfg->max_attempts < 1)
        return swarmik_fault(fault, "max_attempts", SWARMIK_RULE_COUNT(1, SWARMIK_MAX_ITERATIONS),
                             SWARMIK_EINVAL);
    if (cfg->max_attempts > SWARMIK_MAX_ITERATIONS)
        return swarmik_fault(fault, "max_attempts", SWARMIK_RULE_COUNT(1, SWARMIK_MAX_ITERATIONS),
                             SWARMIK_ETOOBIG);
    if (cfg->max_evaluations < 0 || cfg->max_evaluations > SWARMIK_MAX_EVALUATIONS)
        return swarmik_fault(fault, "max_evaluations", SWARMIK_RULE_BUDGET,
                             cfg->max_evaluations < 0 ? SWARMIK_EINVAL : SWARMIK_ETOOBIG);
    if (!(cfg->tol >= 0) || !r_finite(cfg->tol))
        return swarmik_fault(fault, "tol", SWARMIK_RULE_TOL, SWARMIK_EINVAL);
    st = swarmik_abc_config_check(&cfg->swarm, fault);
    if (st != SWARMIK_OK) {
        if (fault != NULL)
            fault->field = swarmik_hybrid_swarm_field(fault->field);
        return st;
    }
    st = swarmik_refine_config_check(&cfg->refine, fault);
    if (st != SWARMIK_OK) {
        if (fault != NULL)
            fault->field = "refine";
        return st;
    }
    /* Without a budget the evaluation count must still fit a 32-bit long (Cortex-M):
     * per attempt at most (NP + 1) per cycle and init, plus the refinement's. */
    if (cfg->max_evaluations == 0 &&
        ((long long)cfg->swarm.colony + 1) * ((long long)cfg->swarm.max_cycles + 1) +
                cfg->refine.max_iterations + 2 > 2147483647LL / cfg->max_attempts)
        return swarmik_fault(fault, "max_attempts",
                             "small enough that the evaluation count fits a 32-bit long "
                             "(or set max_evaluations)", SWARMIK_ETOOBIG);
    return SWARMIK_OK;
}

swarmik_status swarmik_hybrid_init(swarmik_hybrid *h, const swarmik_hybrid_config *cfg,
                                   const swarmik_problem *problem, uint64_t seed,
                                   const swarmik_hooks *hooks)
{
    swarmik_status st;
    if (h == NULL)
        return SWARMIK_EINVAL;
    h->result.dim = 0;
    st = swarmik_hybrid_config_check(cfg, NULL);
    if (st != SWARMIK_OK)
        return st;
    st = swarmik_problem_check(problem);
    if (st != SWARMIK_OK)
        return st;
    if (problem->refine == NULL)
        return SWARMIK_EINVAL;
    h->cfg = *cfg;
    h->problem = *problem;
    h->seed = seed;
    swarmik_solver_begin(&h->hooks, hooks, &h->t0, &h->result, problem->dim);
    return SWARMIK_OK;
}

/* One attempt: a small swarm from a derived seed, then refinement of its best. */
static swarmik_status attempt(swarmik_hybrid *h, long a, swarmik_real q[], swarmik_real *err,
                              long *evals)
{
    swarmik_refine_result rr;
    swarmik_status st;
    int i;
    st = swarmik_abc_init(&h->abc, &h->cfg.swarm, &h->problem,
                          swarmik_seed_derive(h->seed, (uint64_t)a), NULL);
    if (st != SWARMIK_OK)
        return st;
    (void)swarmik_abc_run(&h->abc);
    for (i = 0; i < h->problem.dim; i++)
        q[i] = h->abc.result.x[i];
    st = h->problem.refine(h->problem.ctx, q, h->problem.dim, &h->cfg.refine, &rr);
    if (st != SWARMIK_OK)
        return st;
    *err = rr.error;
    *evals = h->abc.result.evaluations + rr.evaluations;
    return SWARMIK_OK;
}

static double clock_now(const swarmik_hybrid *h)
{
    return h->hooks.clock != NULL ? h->hooks.clock(h->hooks.clock_ctx) : -1.0;
}

swarmik_status swarmik_hybrid_step(swarmik_hybrid *h)
{
    swarmik_real q[SWARMIK_MAX_DIM], err;
    swarmik_result *res;
    swarmik_status st;
    long a, evals;
    int i;
    if (h == NULL || h->result.dim < 1)
        return SWARMIK_EINVAL;
    res = &h->result;
    if (res->stop != SWARMIK_STOP_NONE)
        return SWARMIK_DONE;
    a = res->iterations + 1;
    st = attempt(h, a, q, &err, &evals);
    if (st != SWARMIK_OK)
        return st;
    res->iterations = a;
    res->evaluations += evals;
    /* The first attempt always counts, as ABC and PSO keep their first point:
     * with an error of inf or NaN, x would otherwise stay 0, maybe off limits. */
    if (err < res->f || a == 1) {
        for (i = 0; i < h->problem.dim; i++)
            res->x[i] = q[i];
        res->f = err;
        res->best_iteration = a;
        res->best_evaluation = res->evaluations;
        if (h->t0 >= 0)
            res->solution_time_s = clock_now(h) - h->t0;
    }
    if (h->t0 >= 0)
        res->compute_time_s = clock_now(h) - h->t0;
    if (res->f <= h->cfg.tol && swarmik_problem_within_bounds(&h->problem, res->x))
        res->stop = SWARMIK_STOP_TOLERANCE;
    else if (h->cfg.max_evaluations > 0 && res->evaluations >= h->cfg.max_evaluations)
        res->stop = SWARMIK_STOP_EVALUATIONS;
    else if (a >= h->cfg.max_attempts)
        res->stop = SWARMIK_STOP_ITERATIONS;
    if (h->hooks.trace != NULL && h->hooks.trace(h->hooks.trace_ctx, res) != 0 &&
        res->stop == SWARMIK_STOP_NONE)
        res->stop = SWARMIK_STOP_CALLER;
    return res->stop == SWARMIK_STOP_NONE ? SWARMIK_OK : SWARMIK_DONE;
}

swarmik_status swarmik_hybrid_run(swarmik_hybrid *h)
{
    swarmik_status st = SWARMIK_OK;
    long guard;
    if (h == NULL || h->result.dim < 1)
        return SWARMIK_EINVAL;
    for (guard = 0; guard <= SWARMIK_MAX_ITERATIONS && st == SWARMIK_OK; guard++)
        st = swarmik_hybrid_step(h);
    return st;
}

const swarmik_result *swarmik_hybrid_result(const swarmik_hybrid *h)
{
    return &h->result;
}
