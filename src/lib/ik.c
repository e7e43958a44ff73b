/* ik.c - position IK as a problem: objective, incremental form, refinement, verdict. */
#include <stddef.h>
#include "swarmik/ik.h"
#include "swarmik/kinematics.h"
#include "swarmik/refine.h"
#include "rmath.h"
#include "chain.h"
#include "fasttrig.h"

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

swarmik_real swarmik_ik_objective(void *ctx, const swarmik_real q[], int dim)
{
    const swarmik_ik *ik = (const swarmik_ik *)ctx;
    swarmik_real p[3];
    (void)dim;
    swarmik_fk_position(ik->robot, q, p);
    return swarmik_distance(p, ik->target);
}

/* The refine hook: bounded Levenberg-Marquardt (refine.c). */
static swarmik_status ik_refine(void *ctx, swarmik_real q[], int dim, const swarmik_refine_config *cfg,
                                swarmik_refine_result *out)
{
    const swarmik_ik *ik = (const swarmik_ik *)ctx;
    (void)dim;
    return swarmik_refine(ik->robot, ik->target, q, cfg, out);
}

swarmik_status swarmik_ik_init(swarmik_ik *ik, const swarmik_robot *robot,
                               const swarmik_real target[3], swarmik_problem *problem)
{
    int i;
    if (ik == NULL || robot == NULL || target == NULL || problem == NULL || robot->n < 1)
        return SWARMIK_EINVAL;
    if (robot->n > SWARMIK_MAX_JOINTS)
        return SWARMIK_ETOOBIG;
    for (i = 0; i < 3; i++) {
        if (!r_finite(target[i]))
            return SWARMIK_ENOTFINITE;
        ik->target[i] = target[i];
    }
    ik->robot = robot;
    for (i = 0; i < robot->n; i++) {
        ik->lo[i] = robot->joint[i].qmin;
        ik->hi[i] = robot->joint[i].qmax;
    }
    /* The fast sin/cos path: within 2 ulp of libm (fasttrig.h), and what
     * brings ABC and PSO within their time targets. */
    swarmik_problem_init(problem, swarmik_ik_objective_fast, ik, robot->n, ik->lo, ik->hi);
    /* The cached chain is the paper's (no base, tool, fixed transforms, prismatic or
     * modified joints): other robots are evaluated whole. */
    problem->incremental = robot->general ? NULL : &ik_incremental_fast;
    problem->refine = ik_refine;
    return SWARMIK_OK;
}

void swarmik_ik_use_libm(swarmik_problem *problem)
{
    if (problem == NULL)
        return;
    problem->objective = swarmik_ik_objective;
    if (problem->incremental != NULL)
        problem->incremental = &ik_incremental;
}

swarmik_ik_verdict swarmik_ik_judge(const swarmik_ik *ik, swarmik_real error, swarmik_real tol)
{
    swarmik_real center[3], radius, dx, dy, dz;
    swarmik_robot_reach(ik->robot, center, &radius);
    dx = ik->target[0] - center[0];
    dy = ik->target[1] - center[1];
    dz = ik->target[2] - center[2];
    if (dx * dx + dy * dy + dz * dz > radius * radius)
        return SWARMIK_IK_UNREACHABLE;
    if (tol > 0 && error > tol)
        return SWARMIK_IK_NOT_CONVERGED;
    return SWARMIK_IK_OK;
}

const char *swarmik_ik_verdict_name(swarmik_ik_verdict verdict)
{
    switch (verdict) {
    case SWARMIK_IK_OK: return "ok";
    case SWARMIK_IK_NOT_CONVERGED: return "not_converged";
    case SWARMIK_IK_UNREACHABLE: return "unreachable";
    }
    return "unknown";
}
