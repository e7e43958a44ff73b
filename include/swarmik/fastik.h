/*
 * swarmik/fastik.h - faster evaluation of the position IK objective.
 *
 * Two independent speed-ups of swarmik_ik_objective (Eq. 13):
 *
 *  - Incremental evaluation.  ABC changes one joint per move, so the cosines
 *    and sines of the other joints are those of the source being moved.  A
 *    swarmik_incremental keeps a per-variable cache (slot j depends on x[j]
 *    only) beside each point and re-evaluates a one-variable move with one
 *    sine/cosine pair instead of n.  The IK one gives the same bits as the
 *    full objective, so ABC's results do not change at all (tested).
 *
 *  - swarmik_ik_objective_fast: the same objective with swarmik_sincos_fast
 *    instead of libm (error bound in kinematics.h).  Opt in by setting
 *    problem.objective to it after swarmik_ik_init; results then differ from
 *    the reference path by rounding.
 */
#ifndef SWARMIK_FASTIK_H
#define SWARMIK_FASTIK_H

#include "swarmik/problem.h"

/* Reals cached per variable (cos and sin of a joint angle). */
#define SWARMIK_INC_SLOT 2

typedef struct swarmik_incremental {
    /* f(x), and cache[SLOT*j .. SLOT*j+SLOT-1] for every j. */
    swarmik_real (*full)(void *ctx, const swarmik_real x[], int dim, swarmik_real cache[]);
    /*
     * f(x) for an x that differs from the cached point only in x[j]; cache
     * is the cached point's, and x[j]'s own slot is written to slot[].
     */
    swarmik_real (*move)(void *ctx, const swarmik_real x[], int dim, const swarmik_real cache[],
                         int j, swarmik_real slot[]);
} swarmik_incremental;

/*
 * The incremental form of problem's objective, or NULL when it has none
 * (every caller objective: they are evaluated exactly as before).  Known:
 * swarmik_ik_objective and swarmik_ik_objective_fast.
 */
const swarmik_incremental *swarmik_problem_incremental(const swarmik_problem *problem);

/* swarmik_ik_objective with swarmik_sincos_fast; ctx is a swarmik_ik. */
swarmik_real swarmik_ik_objective_fast(void *ctx, const swarmik_real q[], int dim);

#endif /* SWARMIK_FASTIK_H */
