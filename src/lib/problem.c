/* problem.c - objectives over box bounds, and position IK as one of them. */
#include <stddef.h>
#include "swarmik/problem.h"
#include "swarmik/kinematics.h"
#include "swarmik/fastik.h"
#include "rmath.h"

swarmik_status swarmik_problem_check(const swarmik_problem *problem)
{
    int j;
    if (problem == NULL || problem->objective == NULL || problem->lo == NULL ||
        problem->hi == NULL || problem->dim < 1)
        return SWARMIK_EINVAL;
    if (problem->dim > SWARMIK_MAX_DIM)
        return SWARMIK_ETOOBIG;
    for (j = 0; j < problem->dim; j++) {
        /* The width too: solvers scale by hi - lo, which must not overflow. */
        if (!r_finite(problem->lo[j]) || !r_finite(problem->hi[j]) ||
            !r_finite(problem->hi[j] - problem->lo[j]))
            return SWARMIK_ENOTFINITE;
        if (problem->lo[j] > problem->hi[j])
            return SWARMIK_EBOUNDS;
    }
    return SWARMIK_OK;
}

swarmik_real swarmik_problem_eval(const swarmik_problem *problem, const swarmik_real x[])
{
    swarmik_real f = problem->objective(problem->ctx, x, problem->dim);
    return f == f ? f : R_HUGE;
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
    /* The fast sin/cos path: within 2 ulp of libm (kinematics.h), and what
     * brings ABC and PSO within their time targets. */
    problem->objective = swarmik_ik_objective_fast;
    problem->ctx = ik;
    problem->dim = robot->n;
    problem->lo = ik->lo;
    problem->hi = ik->hi;
    return SWARMIK_OK;
}

swarmik_real swarmik_ik_objective(void *ctx, const swarmik_real q[], int dim)
{
    const swarmik_ik *ik = (const swarmik_ik *)ctx;
    swarmik_real p[3];
    (void)dim;
    swarmik_fk_position(ik->robot, q, p);
    return swarmik_distance(p, ik->target);
}
