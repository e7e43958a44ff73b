/*
 * swarmik/refine.h - exact local refinement, and a swarm + refinement solver.
 *
 * swarmik_refine polishes a joint vector q towards a position target with a
 * bounded Levenberg-Marquardt (damped least squares) on the position error:
 * each iteration solves (J W J^T + lambda I) y = e, dq = W J^T y, where J is
 * the 3 x n position Jacobian, e the error vector and W masks the joints
 * that sit on a limit and would be pushed past it; the step is clamped to
 * the limits, kept only when it lowers |e| (lambda shrinks) and otherwise
 * retried with more damping.  q never leaves [qmin, qmax].  Stack only,
 * no heap; at most max_iterations iterations, each one FK pass.
 *
 * swarmik_hybrid is the combined mode: a small ABC swarm finds a basin,
 * swarmik_refine finishes it, and fresh swarms (new derived seeds) restart
 * until the error is at most tol within the limits or the budget is spent.
 */
#ifndef SWARMIK_REFINE_H
#define SWARMIK_REFINE_H

#include "swarmik/abc.h"

typedef struct swarmik_refine_config {
    long max_iterations;  /* LM iterations (accepted or not); default 60 */
    swarmik_real tol;     /* stop at |e| <= tol (m); default 1e-12 (double), 1e-6 (float) */
    swarmik_real lambda0; /* initial damping relative to trace(J J^T)/3; default 1e-3 */
} swarmik_refine_config;

typedef struct swarmik_refine_result {
    swarmik_real error;   /* final |FK(q) - target| (m), by swarmik_fk_position */
    long iterations;      /* LM iterations done */
    long evaluations;     /* FK passes done */
    int converged;        /* 1 when error <= tol */
} swarmik_refine_result;

void swarmik_refine_config_default(swarmik_refine_config *cfg);

/*
 * Refine q[robot->n] (radians; clamped into the limits first) towards
 * target[3].  q is overwritten with the best point found.  SWARMIK_EINVAL
 * for NULLs or a bad config, SWARMIK_ENOTFINITE for a NaN target or q.
 * out may be NULL.
 */
swarmik_status swarmik_refine(const swarmik_robot *robot, const swarmik_real target[3],
                              swarmik_real q[], const swarmik_refine_config *cfg,
                              swarmik_refine_result *out);

typedef struct swarmik_hybrid_config {
    swarmik_abc_config swarm;     /* per attempt; default colony 10, 1 cycle */
    swarmik_refine_config refine; /* default as swarmik_refine_config_default */
    swarmik_real tol;             /* success: error <= tol (m); default 1e-9 (1e-5 in float) */
    long max_attempts;            /* swarm + refine rounds; default 200 */
    long max_evaluations;         /* objective calls + FK passes; 0 = none (default) */
} swarmik_hybrid_config;

void swarmik_hybrid_config_default(swarmik_hybrid_config *cfg);

/*
 * State of the combined solver, caller-owned (it holds one swarmik_abc; sizeof
 * tells).  result is a swarmik_result: x the best joints, f its error,
 * iterations = attempts made, best_iteration = the attempt that found x,
 * evaluations = objective calls plus refinement FK passes, stop =
 * SWARMIK_STOP_TOLERANCE on success, else ITERATIONS or EVALUATIONS.
 */
typedef struct swarmik_hybrid {
    swarmik_abc abc;
    swarmik_ik ik;
    swarmik_problem problem;
    swarmik_result result;
} swarmik_hybrid;

/*
 * Solve IK of robot (kept by pointer) towards target with the combined mode.
 * Deterministic in seed.  hooks: only the clock is used (for the times in
 * result); may be NULL.  Returns SWARMIK_DONE (see result.stop), or
 * SWARMIK_EINVAL / SWARMIK_ETOOBIG for a bad config and the errors of
 * swarmik_ik_init for a bad robot or target.
 */
swarmik_status swarmik_hybrid_solve(swarmik_hybrid *h, const swarmik_hybrid_config *cfg,
                                    const swarmik_robot *robot, const swarmik_real target[3],
                                    uint64_t seed, const swarmik_hooks *hooks);

#endif /* SWARMIK_REFINE_H */
