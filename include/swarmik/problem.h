/*
 * swarmik/problem.h - what a solver minimises: an objective over box bounds.
 *
 * The solvers know nothing of robots.  Inverse kinematics is one problem
 * (swarmik_ik_*, the paper's Eq. 13); a caller's own function is another.
 */
#ifndef SWARMIK_PROBLEM_H
#define SWARMIK_PROBLEM_H

#include "swarmik/robot.h"

/*
 * The objective: ctx is the caller's, x holds dim variables.  It must return
 * a value >= 0 for ABC's fitness 1/(1+f) to rank correctly (PSO accepts any
 * value); a NaN is treated as +infinity (the worst).
 */
typedef swarmik_real (*swarmik_objective_fn)(void *ctx, const swarmik_real x[], int dim);

/* An objective with its bounds.  lo and hi point to dim values the caller keeps alive. */
typedef struct swarmik_problem {
    swarmik_objective_fn objective;
    void *ctx;
    int dim;                 /* 1..SWARMIK_MAX_DIM */
    const swarmik_real *lo;  /* lower bounds, dim values */
    const swarmik_real *hi;  /* upper bounds, dim values, hi[j] >= lo[j] */
} swarmik_problem;

/* Check a problem: SWARMIK_EINVAL, SWARMIK_ETOOBIG, SWARMIK_ENOTFINITE (also for a
 * range hi - lo that overflows) or SWARMIK_EBOUNDS. */
swarmik_status swarmik_problem_check(const swarmik_problem *problem);

/* Evaluate, mapping NaN to +infinity so that comparisons stay total. */
swarmik_real swarmik_problem_eval(const swarmik_problem *problem, const swarmik_real x[]);

/*
 * Inverse kinematics for position: minimise |FK(q) - target| (Eq. 13, m)
 * over the joint limits.  Size: a robot pointer and 2*MAX_JOINTS+3 reals.
 */
typedef struct swarmik_ik {
    const swarmik_robot *robot;
    swarmik_real target[3];
    swarmik_real lo[SWARMIK_MAX_JOINTS];
    swarmik_real hi[SWARMIK_MAX_JOINTS];
} swarmik_ik;

/*
 * Set up IK of robot (kept by pointer, must outlive ik) towards target[3]
 * and fill *problem to minimise it with swarmik_ik_objective_fast (fastik.h:
 * sin/cos within 2 ulp of libm); set problem->objective = swarmik_ik_objective
 * afterwards for the libm reference path.  SWARMIK_EINVAL for NULLs or an empty
 * robot, SWARMIK_ENOTFINITE for a NaN or infinite target.
 */
swarmik_status swarmik_ik_init(swarmik_ik *ik, const swarmik_robot *robot,
                               const swarmik_real target[3], swarmik_problem *problem);

/* The IK objective with libm's sin/cos, the reference: ctx is a swarmik_ik. */
swarmik_real swarmik_ik_objective(void *ctx, const swarmik_real q[], int dim);

#endif /* SWARMIK_PROBLEM_H */
