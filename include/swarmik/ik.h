/*
 * swarmik/ik.h - inverse kinematics for position as a solver problem.
 *
 * Minimise |FK(q) - target| (the paper's Eq. 13, metres) over the joint
 * limits.  swarmik_ik_init fills a swarmik_problem any solver (solver.h)
 * takes, with both optional hooks set:
 *  - incremental evaluation: ABC changes one joint per move, so the cache
 *    beside each point holds the cosine and sine of every joint and the end
 *    point expressed in every frame along the back-to-front chain
 *    (P_k = A_k ... A_{n-1} 0); a move of joint j then costs one sine/cosine
 *    pair and the joints j..0, not n pairs and n joints.  Same arithmetic in
 *    the same order: the same bits as full evaluations (tested);
 *  - refinement: bounded Levenberg-Marquardt within the limits (refine.h).
 * The objective uses a fast sine/cosine within 2 ulp of libm;
 * swarmik_ik_use_libm switches a problem to libm's (results differ by
 * rounding only).
 */
#ifndef SWARMIK_IK_H
#define SWARMIK_IK_H

#include "swarmik/problem.h"
#include "swarmik/robot.h"

/* Position IK of one target.  Size: a robot pointer and 2*MAX_JOINTS+3 reals. */
typedef struct swarmik_ik {
    const swarmik_robot *robot;
    swarmik_real target[3];
    swarmik_real lo[SWARMIK_MAX_JOINTS];
    swarmik_real hi[SWARMIK_MAX_JOINTS];
} swarmik_ik;

/*
 * Set up IK of robot (kept by pointer, must outlive ik) towards target[3]
 * and fill *problem (which keeps ik by pointer).  SWARMIK_EINVAL for NULLs or
 * an empty robot, SWARMIK_ETOOBIG for more than SWARMIK_MAX_JOINTS joints,
 * SWARMIK_ENOTFINITE for a NaN or infinite target.
 */
swarmik_status swarmik_ik_init(swarmik_ik *ik, const swarmik_robot *robot,
                               const swarmik_real target[3], swarmik_problem *problem);

/* Make a problem from swarmik_ik_init evaluate with libm's sin/cos (the reference). */
void swarmik_ik_use_libm(swarmik_problem *problem);

/* The objective with libm's sin/cos (the reference) and with the fast one: ctx is a swarmik_ik. */
swarmik_real swarmik_ik_objective(void *ctx, const swarmik_real q[], int dim);
swarmik_real swarmik_ik_objective_fast(void *ctx, const swarmik_real q[], int dim);

/* What an answer means for a target; the `status` column of `swarmik solve`. */
typedef enum swarmik_ik_verdict {
    SWARMIK_IK_OK = 0,            /* error <= tol (or no tolerance given, tol = 0) */
    SWARMIK_IK_NOT_CONVERGED = 1, /* error > tol */
    SWARMIK_IK_UNREACHABLE = 2    /* the target lies beyond swarmik_robot_reach */
} swarmik_ik_verdict;

/* The verdict on an answer with this error (m) for ik's target, tol 0: no criterion. */
swarmik_ik_verdict swarmik_ik_judge(const swarmik_ik *ik, swarmik_real error, swarmik_real tol);

/* "ok", "not_converged", "unreachable". */
const char *swarmik_ik_verdict_name(swarmik_ik_verdict verdict);

#endif /* SWARMIK_IK_H */
