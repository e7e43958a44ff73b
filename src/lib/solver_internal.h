/* solver_internal.h - bookkeeping shared by the solvers (private). */
#ifndef SWARMIK_SOLVER_INTERNAL_H
#define SWARMIK_SOLVER_INTERNAL_H

#include "swarmik/result.h"

/* Budgets and stop rule of one solve, resolved from a solver's config. */
typedef struct swarmik_solver_limits {
    long max_iterations;
    long max_evaluations; /* 0: none */
    swarmik_real tol;     /* 0: none */
} swarmik_solver_limits;

/* Copy hooks (or clear them for NULL) and read the start time. */
void swarmik_solver_begin(swarmik_hooks *dst, const swarmik_hooks *src, double *t0,
                  swarmik_result *res, int dim);

/* Count one evaluation of x with value f; keep it when it beats the best. */
void swarmik_solver_offer(swarmik_result *res, const swarmik_real x[], swarmik_real f);
/* The same with coordinate j at x[j * stride] (PSO's structure of arrays). */
void swarmik_solver_offer_strided(swarmik_result *res, const swarmik_real x[], int stride,
                                  swarmik_real f);

/* swarmik_solver_offer(_strided) with its common case inline: f does not
 * beat the best, so it is only counted (no call, the same result). */
static inline void swarmik_solver_offer_inline(swarmik_result *res, const swarmik_real x[],
                                               int stride, swarmik_real f)
{
    if (!(f < res->f) && res->best_evaluation != 0) {
        res->evaluations++;
        return;
    }
    swarmik_solver_offer_strided(res, x, stride, f);
}

/* Close initialisation (iteration 0): set times and any immediate stop. */
swarmik_status swarmik_solver_after_init(swarmik_result *res, const swarmik_hooks *hooks, double t0,
                                 const swarmik_solver_limits *lim);

/* Open the next iteration: evaluations from now on belong to it. */
static inline void swarmik_solver_next_iteration(swarmik_result *res)
{
    res->iterations++;
}

/* Close the iteration: time it, trace it and decide whether to stop. */
swarmik_status swarmik_solver_after_iteration(swarmik_result *res, const swarmik_hooks *hooks, double t0,
                                      const swarmik_solver_limits *lim);

/* Clamp v into [lo, hi] (Eq. 9). */
static inline swarmik_real swarmik_solver_clamp(swarmik_real v, swarmik_real lo, swarmik_real hi)
{
    return v < lo ? lo : (v > hi ? hi : v);
}

/* The text of a limit macro, for the rules of the config checks. */
#define SWARMIK_XSTR(x) SWARMIK_STR(x)
#define SWARMIK_STR(x) #x
#define SWARMIK_RULE_COUNT(lo, hi) "an integer from " #lo " to " #hi
#define SWARMIK_RULE_BUDGET "0 (no budget) or a count up to SWARMIK_MAX_EVALUATIONS"
#define SWARMIK_RULE_TOL "a finite number >= 0 (0: none)"

/* Fill *fault (when non-NULL) and return st: the config checks' one exit. */
static inline swarmik_status swarmik_fault(swarmik_config_fault *fault, const char *field,
                                           const char *rule, swarmik_status st)
{
    if (fault != NULL) {
        fault->field = field;
        fault->rule = rule;
    }
    return st;
}

/* The hybrid's name ("swarm.colony") of an ABC config field ("colony"). */
const char *swarmik_hybrid_swarm_field(const char *abc_field);

/* Check a refinement config (problem.c). */
swarmik_status swarmik_refine_config_check(const swarmik_refine_config *cfg,
                                           swarmik_config_fault *fault);

/*
 * A start and preference (problem.h) are valid: has_start 0 or 1, the first
 * dim values finite when there is a start, a known preference, NEAREST only
 * with a start.  One check for every solver.
 */
static inline swarmik_status swarmik_start_check(const swarmik_start *st, int dim,
                                                 swarmik_config_fault *fault)
{
    swarmik_real zero = 0;
    int i;
    if (st->has_start != 0 && st->has_start != 1)
        return swarmik_fault(fault, "has_start", "0 or 1", SWARMIK_EINVAL);
    for (i = 0; i < dim && st->has_start; i++)
        zero += st->q[i] - st->q[i]; /* r_all_finite's test, over dim values */
    if (!(zero == SWARMIK_R(0)))
        return swarmik_fault(fault, "start", "finite numbers", SWARMIK_ENOTFINITE);
    if (st->prefer != SWARMIK_PREFER_NONE && st->prefer != SWARMIK_PREFER_NEAREST &&
        st->prefer != SWARMIK_PREFER_CENTER && st->prefer != SWARMIK_PREFER_MANIPULABILITY)
        return swarmik_fault(fault, "prefer", "a swarmik_prefer", SWARMIK_EINVAL);
    if (st->prefer == SWARMIK_PREFER_NEAREST && !st->has_start)
        return swarmik_fault(fault, "prefer", "NEAREST only with a start (has_start 1)",
                             SWARMIK_EINVAL);
    return SWARMIK_OK;
}

#endif
