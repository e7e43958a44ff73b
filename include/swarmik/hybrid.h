/*
 * swarmik/hybrid.h - a small swarm, then local refinement, with restarts.
 *
 * Each attempt runs a small ABC swarm from a fresh derived seed to find a
 * basin, then the problem's refine hook (for IK: bounded Levenberg-Marquardt,
 * refine.h) finishes it; attempts repeat until the best value is at most
 * tol within the bounds, or the budget is spent.  The problem must have a
 * refine hook (swarmik_ik_init sets one).
 *
 * Usage as for ABC and PSO: swarmik_hybrid_config_default, adjust,
 * swarmik_hybrid_init, then swarmik_hybrid_step until SWARMIK_DONE (one
 * attempt per call: at most (colony/2 + colony/2 + 1) * (swarm.max_cycles + 1)
 * objective calls plus refine.max_iterations + 2 FK passes) or
 * swarmik_hybrid_run; the answer is swarmik_hybrid_result().
 *
 * Paths: with a start (start->has_start) the first attempt refines the
 * start itself (no swarm: a warm start costs a few FK passes).  With
 * max_step, an answer within the
 * tolerance but farther than max_step from start (in any variable) is kept
 * only until a nearer one is found: attempts 2..1+step_retries start from
 * start's neighbourhood, and if none is near, the solve ends with the
 * smallest such jump (stop TOLERANCE; swarmik_max_change tells; with
 * max_steps, per variable: the smallest largest share of its bound).  A
 * preference (prefer) moves the converged answer along the solutions
 * (problem.h's prefer hook) in the step that converges, never to a larger
 * error nor to a jump.
 */
#ifndef SWARMIK_HYBRID_H
#define SWARMIK_HYBRID_H

#include "swarmik/abc.h"

#ifdef __cplusplus
extern "C" {
#endif

/*
 * The default budget: at most SWARMIK_HYBRID_BUDGET FK passes, then the
 * attempt under way finishes (so a solve costs at most the budget plus one
 * attempt's bound above: 20,000 + 209 passes for a 6-D target at the
 * command line's settings), and at most SWARMIK_HYBRID_MAX_ATTEMPTS
 * attempts (the pass budget binds first for attempts of 3 passes or more).
 */
#define SWARMIK_HYBRID_BUDGET 20000L
#define SWARMIK_HYBRID_MAX_ATTEMPTS 10000L

typedef struct swarmik_hybrid_config {
    swarmik_abc_config swarm;     /* per attempt; default colony 6, 0 cycles (its initial
                                     population alone) */
    swarmik_refine_config refine; /* default as swarmik_refine_config_default */
    swarmik_real tol;             /* success: f <= tol; default SWARMIK_DEFAULT_TOL (config.h) */
    long max_attempts;            /* swarm + refine rounds (its iterations); default
                                     SWARMIK_HYBRID_MAX_ATTEMPTS */
    long max_evaluations;         /* the budget in FK passes: objective calls + refinement
                                     evaluations (0 = none); default SWARMIK_HYBRID_BUDGET */
    /* Paths (a start where the arm is, a preference, continuity): */
    const swarmik_start *start;          /* NULL (default): no start, no preference; else
                                            read by pointer during the whole solve (keep it
                                            alive): with start->has_start attempt 1 refines
                                            from start->q, start->prefer once converged
                                            (problem.h).  swarmik_solver sets it to its
                                            config's start */
    swarmik_real max_step;               /* > 0 (needs a start): an answer that moves a
                                            variable farther than this from start is a jump;
                                            default 0: no such rule */
    const swarmik_real *max_steps;       /* NULL (default): max_step bounds every variable;
                                            else (with max_step > 0) variable j's bound is
                                            max_steps[j] > 0 (dim values, read by pointer
                                            during the solve, checked at init): variables
                                            in different units (rad, m) */
    long step_retries;                   /* with max_step: attempts 2..1+step_retries refine
                                            from start + uniform noise within +-max_step before
                                            swarm attempts; default 8 */
    swarmik_real warm_lambda0;           /* > 0: refine.lambda0 for the attempts from the start
                                            (a swarm's best is far and wants refine.lambda0's
                                            damping; a start near the answer takes nearly
                                            Gauss-Newton steps, and a failing step raises the
                                            damping 4x as always); default 1e-4 */
} swarmik_hybrid_config;

void swarmik_hybrid_config_default(swarmik_hybrid_config *cfg);

/*
 * Check a configuration: SWARMIK_OK, SWARMIK_EINVAL or SWARMIK_ETOOBIG; with
 * fault non-NULL, the offending field (e.g. "swarm.colony") and its rule.
 */
swarmik_status swarmik_hybrid_config_check(const swarmik_hybrid_config *cfg,
                                           swarmik_config_fault *fault);

/*
 * State of the combined solver, caller-owned (it holds one swarmik_abc;
 * sizeof tells).  Its result: x the best point, f its value, iterations =
 * attempts made, best_iteration = the attempt that found x, evaluations =
 * objective calls plus refinement evaluations, stop = SWARMIK_STOP_TOLERANCE
 * on success, else ITERATIONS, EVALUATIONS or CALLER (the trace hook).
 */
typedef struct swarmik_hybrid {
    swarmik_hybrid_config cfg;
    swarmik_problem problem;
    swarmik_hooks hooks;
    uint64_t seed;
    double t0;
    int timed; /* t0 >= 0 (a clock hook): an int, as a Cortex-M4F has no double compare */
    swarmik_abc abc;
    swarmik_result result;
} swarmik_hybrid;

/*
 * Start a solve; no attempt is made yet.  The problem is copied (its bounds
 * and context kept by pointer).  Deterministic in seed.  hooks may be NULL;
 * the trace hook is called after every attempt.  SWARMIK_EINVAL for a
 * problem without a refine hook, or the errors of the config and problem
 * checks.
 */
swarmik_status swarmik_hybrid_init(swarmik_hybrid *h, const swarmik_hybrid_config *cfg,
                                   const swarmik_problem *problem, uint64_t seed,
                                   const swarmik_hooks *hooks);

/* One attempt.  SWARMIK_OK: more to do; SWARMIK_DONE: finished (see result.stop). */
swarmik_status swarmik_hybrid_step(swarmik_hybrid *h);

/* Attempts until done; returns SWARMIK_DONE, or an error for an uninitialised state. */
swarmik_status swarmik_hybrid_run(swarmik_hybrid *h);

/* The answer so far (h->result); NULL for a NULL state. */
const swarmik_result *swarmik_hybrid_result(const swarmik_hybrid *h);

#ifdef __cplusplus
}
#endif

#endif /* SWARMIK_HYBRID_H */
