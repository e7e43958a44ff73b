/* fastik.c - incremental and fast-trig forms of the position IK objective. */
#include <stddef.h>
#include "swarmik/fastik.h"
#include "swarmik/kinematics.h"
#include "rmath.h"

static swarmik_real distance_to_target(const swarmik_ik *ik, const swarmik_real p[3])
{
    swarmik_real f = swarmik_distance(p, ik->target);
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

static swarmik_real ik_full(void *ctx, const swarmik_real q[], int dim, swarmik_real cache[])
{
    const swarmik_ik *ik = (const swarmik_ik *)ctx;
    swarmik_real p[3];
    (void)dim;
    swarmik_fk_trig(ik->robot, q, cache);
    swarmik_fk_position_cs(ik->robot, cache, p);
    return distance_to_target(ik, p);
}

static swarmik_real ik_full_fast(void *ctx, const swarmik_real q[], int dim, swarmik_real cache[])
{
    const swarmik_ik *ik = (const swarmik_ik *)ctx;
    swarmik_real p[3];
    (void)dim;
    swarmik_fk_trig_fast(ik->robot, q, cache);
    swarmik_fk_position_cs(ik->robot, cache, p);
    return distance_to_target(ik, p);
}

/* Same arithmetic as ik_full, with joint j's pair recomputed. */
static swarmik_real ik_move(void *ctx, const swarmik_real q[], int dim, const swarmik_real cache[],
                            int j, swarmik_real slot[])
{
    const swarmik_ik *ik = (const swarmik_ik *)ctx;
    swarmik_real th = q[j] + ik->robot->joint[j].theta_offset, p[3];
    (void)dim;
    slot[0] = r_cos(th);
    slot[1] = r_sin(th);
    swarmik_fk_position_cs1(ik->robot, cache, j, slot, p);
    return distance_to_target(ik, p);
}

static swarmik_real ik_move_fast(void *ctx, const swarmik_real q[], int dim,
                                 const swarmik_real cache[], int j, swarmik_real slot[])
{
    const swarmik_ik *ik = (const swarmik_ik *)ctx;
    swarmik_real p[3];
    (void)dim;
    swarmik_sincos_fast(q[j] + ik->robot->joint[j].theta_offset, &slot[1], &slot[0]);
    swarmik_fk_position_cs1(ik->robot, cache, j, slot, p);
    return distance_to_target(ik, p);
}

static const swarmik_incremental ik_incremental = {ik_full, ik_move};
static const swarmik_incremental ik_incremental_fast = {ik_full_fast, ik_move_fast};

const swarmik_incremental *swarmik_problem_incremental(const swarmik_problem *problem)
{
    if (problem == NULL || problem->ctx == NULL)
        return NULL;
    if (problem->objective == swarmik_ik_objective)
        return &ik_incremental;
    if (problem->objective == swarmik_ik_objective_fast)
        return &ik_incremental_fast;
    return NULL;
}
