/*
 * solver_hybrid.c - the `hybrid` entry of the solver table: a small ABC swarm,
 * bounded Levenberg-Marquardt refinement of its best, and restarts until the
 * tolerance (swarmik_hybrid_solve, refine.h).
 *
 *   --pop N    the swarm's colony per attempt (default 10)
 *   --iters N  the most attempts (default 200)
 *   --tol T    success: error <= T metres (default 1e-9; 1e-5 in float)
 *
 * The library runs the whole solve in one call, so step() does it all and
 * returns SWARMIK_DONE; there are no per-iteration trace rows.
 */
#include <stdio.h>
#include "solvers.h"

static swarmik_hybrid hybrid_state;
static swarmik_hybrid_config hybrid_cfg;
static const swarmik_ik *hybrid_ik;
static uint64_t hybrid_seed;
static swarmik_hooks hybrid_hooks;

int cli_hybrid_configure(const cli_solver_params *p, char *err, size_t errlen)
{
    swarmik_hybrid_config_default(&hybrid_cfg);
    if (p->given & CLI_P_POP) {
        if (p->pop < 4 || p->pop % 2 != 0 || p->pop > SWARMIK_MAX_POP) {
            snprintf(err, errlen, "--pop %ld: the hybrid's ABC colony must be even, 4..%d", p->pop,
                     SWARMIK_MAX_POP);
            return -1;
        }
        hybrid_cfg.swarm.colony = (int)p->pop;
    }
    if (p->given & CLI_P_ITERS) {
        if (p->iters < 1 || p->iters > SWARMIK_MAX_ITERATIONS) {
            snprintf(err, errlen, "--iters %ld: the hybrid needs 1..%ld attempts", p->iters,
                     (long)SWARMIK_MAX_ITERATIONS);
            return -1;
        }
        hybrid_cfg.max_attempts = p->iters;
    }
    if ((p->given & CLI_P_TOL) && p->tol > 0)
        hybrid_cfg.tol = (swarmik_real)p->tol;
    return 0;
}

/* The command line always builds position IK (swarmik_ik_init): take its robot and target. */
swarmik_status cli_hybrid_init(const swarmik_problem *problem, uint64_t seed, const swarmik_hooks *hooks)
{
    if (problem == NULL || problem->ctx == NULL ||
        (problem->objective != swarmik_ik_objective && problem->objective != swarmik_ik_objective_fast))
        return SWARMIK_EINVAL;
    hybrid_ik = (const swarmik_ik *)problem->ctx;
    hybrid_seed = seed;
    hybrid_hooks.clock = hooks != NULL ? hooks->clock : NULL;
    hybrid_hooks.clock_ctx = hooks != NULL ? hooks->clock_ctx : NULL;
    hybrid_hooks.trace = NULL;
    hybrid_hooks.trace_ctx = NULL;
    hybrid_state.result.stop = SWARMIK_STOP_NONE;
    return SWARMIK_OK;
}

swarmik_status cli_hybrid_step(void)
{
    swarmik_status st;
    if (hybrid_ik == NULL)
        return SWARMIK_EINVAL;
    st = swarmik_hybrid_solve(&hybrid_state, &hybrid_cfg, hybrid_ik->robot, hybrid_ik->target,
                              hybrid_seed, &hybrid_hooks);
    hybrid_ik = NULL;
    return st == SWARMIK_DONE ? SWARMIK_DONE : st;
}

const swarmik_result *cli_hybrid_result(void)
{
    return &hybrid_state.result;
}
