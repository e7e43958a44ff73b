/*
 * swarmik/fastik.h - faster evaluation of the position IK objective.
 *
 * Two independent speed-ups of swarmik_ik_objective (Eq. 13):
 *
 *  - Incremental evaluation.  ABC changes one joint per move, so the other
 *    joints' work can be reused from the source being moved.  A
 *    swarmik_incremental keeps a cache beside each point: for IK the cosine
 *    and sine of every joint and the end point expressed in every frame
 *    along the back-to-front chain (P_k = A_k ... A_{n-1} 0).  A move of
 *    joint j then costs one sine/cosine pair and the joints j..0 of the
 *    chain, not n pairs and n joints.  The arithmetic is the same, in the
 *    same order, so the results are the same bits as full evaluations and
 *    ABC's answers do not change at all (tested).
 *
 *  - swarmik_ik_objective_fast: the same objective with swarmik_sincos_fast
 *    instead of libm (error bound in kinematics.h).  swarmik_ik_init installs
 *    it; set problem.objective = swarmik_ik_objective after swarmik_ik_init
 *    for the libm reference (results differ by rounding only).
 */
#ifndef SWARMIK_FASTIK_H
#define SWARMIK_FASTIK_H

#include "swarmik/problem.h"

/* Most reals one point's cache may need: IK needs 2n + 3(n + 1). */
#define SWARMIK_INC_CACHE(dim) (5 * (dim) + 3)

typedef struct swarmik_incremental {
    /* f(x), filling x's cache. */
    swarmik_real (*full)(void *ctx, const swarmik_real x[], int dim, swarmik_real cache[]);
    /*
     * f(x) for an x that differs from the cached point only in x[j]; cache
     * is the cached point's (unchanged).  What a cache for x would hold
     * differently is written to scratch (same layout, same size).
     */
    swarmik_real (*move)(void *ctx, const swarmik_real x[], int dim, const swarmik_real cache[],
                         int j, swarmik_real scratch[]);
    /* The moved point replaces the cached one: bring cache up to date from scratch. */
    void (*accept)(void *ctx, int dim, int j, const swarmik_real scratch[], swarmik_real cache[]);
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
