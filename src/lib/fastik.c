/* fastik.c - incremental and fast-trig forms of the position IK objective. */
#include <stddef.h>
#include "swarmik/fastik.h"
#include "swarmik/kinematics.h"
#include "rmath.h"
#include "chain.h"

/*
 * The IK cache of a point q of n joints:
 *   cache[2k], cache[2k+1]     cos and sin of joint k's angle (k < n)
 *   cache[2n + 3k .. +2]       P_k, the chain state after joints n-1..k (k <= n, P_n = 0)
 * A move of joint j changes the pair j and P_0..P_j only.
 */
#define PAIRS(c) (c)
#define POINTS(c, n) ((swarmik_real(*)[3])((c) + 2 * (n)))
#define CPOINTS(c, n) ((const swarmik_real(*)[3])((c) + 2 * (n)))

static inline swarmik_real distance_to_target(const swarmik_ik *ik, const swarmik_real p[3])
{
    /* swarmik_distance's arithmetic, inline */
    swarmik_real dx = p[0] - ik->target[0], dy = p[1] - ik->target[1], dz = p[2] - ik->target[2];
    swarmik_real f = r_sqrt(dx * dx + dy * dy + dz * dz);
    return f == f ? f : R_HUGE; /* as swarmik_problem_eval does */
}

swarmik_real swarmik_ik_objective_fast(void *ctx, const swarmik_real q[], int dim)
{
    const swarmik_ik *ik = (const swarmik_ik *)ctx;
    swarmik_real p[3];
    (void)dim;
    swarmik_fk_position_fast(ik->robot, q, p);
    return swarmik_distance(p, ik->target);
}

static swarmik_real chain_all(const swarmik_ik *ik, swarmik_real cache[])
{
    int n = ik->robot->n;
    swarmik_real (*pts)[3] = POINTS(cache, n);
    pts[n][0] = pts[n][1] = pts[n][2] = 0;
    swarmik_fk_chain(ik->robot, PAIRS(cache), n - 1, NULL, pts[n], pts);
    return distance_to_target(ik, pts[0]);
}

static swarmik_real ik_full(void *ctx, const swarmik_real q[], int dim, swarmik_real cache[])
{
    const swarmik_ik *ik = (const swarmik_ik *)ctx;
    (void)dim;
    swarmik_fk_trig(ik->robot, q, PAIRS(cache));
    return chain_all(ik, cache);
}

static swarmik_real ik_full_fast(void *ctx, const swarmik_real q[], int dim, swarmik_real cache[])
{
    const swarmik_ik *ik = (const swarmik_ik *)ctx;
    (void)dim;
    swarmik_fk_trig_fast(ik->robot, q, PAIRS(cache));
    return chain_all(ik, cache);
}

/* Joints j..0 from the cached P_{j+1}, with joint j's new pair (already in scratch). */
static inline swarmik_real chain_move(const swarmik_ik *ik, const swarmik_real cache[], int j,
                               swarmik_real scratch[])
{
    int n = ik->robot->n;
    swarmik_real (*pts)[3] = POINTS(scratch, n);
    swarmik_chain_from(ik->robot, PAIRS(cache), j, &scratch[2 * j], CPOINTS(cache, n)[j + 1], pts);
    return distance_to_target(ik, pts[0]);
}

static swarmik_real ik_move(void *ctx, const swarmik_real q[], int dim, const swarmik_real cache[],
                            int j, swarmik_real scratch[])
{
    const swarmik_ik *ik = (const swarmik_ik *)ctx;
    swarmik_real th = q[j] + ik->robot->joint[j].theta_offset;
    (void)dim;
    scratch[2 * j] = r_cos(th);
    scratch[2 * j + 1] = r_sin(th);
    return chain_move(ik, cache, j, scratch);
}

static swarmik_real ik_move_fast(void *ctx, const swarmik_real q[], int dim,
                                 const swarmik_real cache[], int j, swarmik_real scratch[])
{
    const swarmik_ik *ik = (const swarmik_ik *)ctx;
    (void)dim;
    swarmik_sincos_fast(q[j] + ik->robot->joint[j].theta_offset, &scratch[2 * j + 1],
                        &scratch[2 * j]);
    return chain_move(ik, cache, j, scratch);
}

static void ik_accept(void *ctx, int dim, int j, const swarmik_real scratch[], swarmik_real cache[])
{
    const swarmik_ik *ik = (const swarmik_ik *)ctx;
    int n = ik->robot->n, k;
    (void)dim;
    cache[2 * j] = scratch[2 * j];
    cache[2 * j + 1] = scratch[2 * j + 1];
    for (k = 2 * n; k < 2 * n + 3 * (j + 1); k++)
        cache[k] = scratch[k];
}

static const swarmik_incremental ik_incremental = {ik_full, ik_move, ik_accept};
static const swarmik_incremental ik_incremental_fast = {ik_full_fast, ik_move_fast, ik_accept};

const swarmik_incremental *swarmik_problem_incremental(const swarmik_problem *problem)
{
    if (problem == NULL || problem->ctx == NULL)
        return NULL;
    /* The cached chain is the paper's (no base, tool, P_i, prismatic or modified joints). */
    if ((problem->objective == swarmik_ik_objective ||
         problem->objective == swarmik_ik_objective_fast) &&
        ((const swarmik_ik *)problem->ctx)->robot->general)
        return NULL;
    if (problem->objective == swarmik_ik_objective)
        return &ik_incremental;
    if (problem->objective == swarmik_ik_objective_fast)
        return &ik_incremental_fast;
    return NULL;
}
