/*
 * solver_hybrid.c - the `hybrid` entry of the solver table: a small ABC swarm,
 * bounded Levenberg-Marquardt refinement of its best, and restarts until the
 * tolerance (swarmik_hybrid_solve, refine.h).
 *
 *   --pop N    the swarm's colony per attempt (default 10)
 *   --iters N  the most attempts (default 200)
 *   --tol T    success: error <= T metres (default 1e-9; 1e-5 in float);
 *              a row above it is not_converged
 *
 * The library runs the whole solve in one call, so step() does it all and
 * returns SWARMIK_DONE; there are no per-iteration trace rows.  Its solve in
 * progress lives in the caller's cli_solver_ctx (state.hybrid).
 */
#include <stdio.h>
#include "solvers.h"

int cli_hybrid_configure(cli_solver_config *out, const cli_solver_params *p, char *err, size_t errlen)
{
    swarmik_hybrid_config *cfg = &out->u.hybrid;
    swarmik_hybrid_config_default(cfg);
    if (p->given & CLI_P_POP) {
        if (p->pop < 4 || p->pop % 2 != 0 || p->pop > SWARMIK_MAX_POP) {
            snprintf(err, errlen, "--pop %ld: the hybrid's ABC colony must be even, 4..%d", p->pop,
                     SWARMIK_MAX_POP);
            return -1;
        }
        cfg->swarm.colony = (int)p->pop;
    }
    if (p->given & CLI_P_ITERS) {
        if (p->iters < 1 || p->iters > SWARMIK_MAX_ITERATIONS) {
            snprintf(err, errlen, "--iters %ld: the hybrid needs 1..%ld attempts", p->iters,
                     (long)SWARMIK_MAX_ITERATIONS);
            return -1;
        }
        cfg->max_attempts = p->iters;
    }
    /* The hybrid always stops at a tolerance, its own default without --tol:
     * that tolerance is what `ok` means for its rows. */
    if ((p->given & CLI_P_TOL) && p->tol > 0) {
        cfg->tol = (swarmik_real)p->tol;
        out->success_tol = p->tol;
    } else
        out->success_tol = (double)cfg->tol;
    return 0;
}

/* The command line always builds position IK (swarmik_ik_init): take its robot and target. */
swarmik_status cli_hybrid_init(cli_solver_ctx *ctx, const cli_solver_config *cfg,
                               const swarmik_problem *problem, uint64_t seed, const swarmik_hooks *hooks)
{
    cli_hybrid_run *run = &ctx->state.hybrid;
    if (problem == NULL || problem->ctx == NULL ||
        (problem->objective != swarmik_ik_objective && problem->objective != swarmik_ik_objective_fast))
        return SWARMIK_EINVAL;
    ctx->cfg = cfg;
    run->ik = (const swarmik_ik *)problem->ctx;
    run->seed = seed;
    run->hooks.clock = hooks != NULL ? hooks->clock : NULL;
    run->hooks.clock_ctx = hooks != NULL ? hooks->clock_ctx : NULL;
    run->hooks.trace = NULL;
    run->hooks.trace_ctx = NULL;
    run->state.result.stop = SWARMIK_STOP_NONE;
    return SWARMIK_OK;
}

swarmik_status cli_hybrid_step(cli_solver_ctx *ctx)
{
    cli_hybrid_run *run = &ctx->state.hybrid;
    swarmik_status st;
    if (run->ik == NULL || ctx->cfg == NULL)
        return SWARMIK_EINVAL;
    st = swarmik_hybrid_solve(&run->state, &ctx->cfg->u.hybrid, run->ik->robot, run->ik->target,
                              run->seed, &run->hooks);
    run->ik = NULL;
    return st == SWARMIK_DONE ? SWARMIK_DONE : st;
}

const swarmik_result *cli_hybrid_result(const cli_solver_ctx *ctx)
{
    return &ctx->state.hybrid.state.result;
}
