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

#ifdef __cplusplus
extern "C" {
#endif

/* What a target asks for. */
typedef enum swarmik_ik_mode {
    SWARMIK_IK_POSITION = 0, /* the tool's position (3-D), the paper's */
    SWARMIK_IK_POSE = 1,     /* position and orientation (6-D) */
    SWARMIK_IK_AXIS = 2      /* position and the tool's z axis (5-D): rotation about it free */
} swarmik_ik_mode;

/*
 * The default weight of orientation in the swarm solvers' pose objective
 * f = |p - p*| + w angle (m per rad): an angle error of 1 mrad costs what
 * 0.2 mm of position costs, the displacement of a point 0.2 m out along the
 * tool (a typical gripper or flange-to-TCP length), so neither error can
 * hide behind the other on an arm of about a metre.
 */
#define SWARMIK_IK_ROT_WEIGHT 0.2

/* IK of one target.  Size: a robot pointer and 2*MAX_JOINTS+16 reals. */
typedef struct swarmik_ik {
    const swarmik_robot *robot;
    swarmik_real target[3];
    swarmik_real lo[SWARMIK_MAX_JOINTS];
    swarmik_real hi[SWARMIK_MAX_JOINTS];
    swarmik_ik_mode mode;
    swarmik_real rot[9];      /* POSE: the target rotation, row-major */
    swarmik_real axis[3];     /* AXIS: the unit vector the tool's z axis must point along */
    swarmik_real rot_weight;  /* POSE, AXIS: w of the objective, m per rad */
} swarmik_ik;

/*
 * Set up IK of robot (kept by pointer, must outlive ik) towards target[3]
 * and fill *problem (which keeps ik by pointer).  SWARMIK_EINVAL for NULLs or
 * an empty robot, SWARMIK_ETOOBIG for more than SWARMIK_MAX_JOINTS joints,
 * SWARMIK_ENOTFINITE for a NaN or infinite target.
 */
swarmik_status swarmik_ik_init(swarmik_ik *ik, const swarmik_robot *robot,
                               const swarmik_real target[3], swarmik_problem *problem);

/*
 * Pose (6-D) IK: position[3] and orientation quat[4] = (x, y, z, w), a unit
 * quaternion in Hamilton's convention (the ROS and TUM order); it is
 * normalised here.  The objective is |p - p*| + rot_weight * (geodesic angle
 * between the tool's rotation and the target's), with libm; the refine hook
 * is Levenberg-Marquardt on the 6-D residual (refine.h).  No incremental
 * hook.  The errors of swarmik_ik_init, SWARMIK_ENOTFINITE also for a NaN or
 * infinite component of quat, SWARMIK_EINVAL for a NULL or zero quat (or
 * one whose length overflows) and for a rot_weight that is not finite and
 * > 0.
 */
swarmik_status swarmik_ik_init_pose(swarmik_ik *ik, const swarmik_robot *robot,
                                    const swarmik_real position[3], const swarmik_real quat[4],
                                    swarmik_real rot_weight, swarmik_problem *problem);

/*
 * Tool-axis (5-D) IK: the tool's z axis must point along axis[3] (normalised
 * here), the rotation about it is free.  As swarmik_ik_init_pose (the same
 * errors, for axis), with the angle between the axes.
 */
swarmik_status swarmik_ik_init_axis(swarmik_ik *ik, const swarmik_robot *robot,
                                    const swarmik_real position[3], const swarmik_real axis[3],
                                    swarmik_real rot_weight, swarmik_problem *problem);

/*
 * The errors of an answer q by the reference FK: *position (m) and *rotation
 * (rad; the geodesic angle for POSE, the angle between the axes for AXIS, 0
 * for POSITION).
 */
void swarmik_ik_errors(const swarmik_ik *ik, const swarmik_real q[], swarmik_real *position,
                       swarmik_real *rotation);

/*
 * The objective value at or below which both tolerances hold: tol for
 * position IK, min(tol, rot_weight * tol_rot) for pose and axis targets
 * (their objective is the position error plus rot_weight times the angle).
 * The stop tolerance to give a solver for "stop once the answer is ok".
 */
swarmik_real swarmik_ik_objective_tol(const swarmik_ik *ik, swarmik_real tol, swarmik_real tol_rot);

/* Make a problem from swarmik_ik_init evaluate with libm's sin/cos (the reference). */
void swarmik_ik_use_libm(swarmik_problem *problem);

/* The objective with libm's sin/cos (the reference) and with the fast one: ctx is a swarmik_ik. */
swarmik_real swarmik_ik_objective(void *ctx, const swarmik_real q[], int dim);
swarmik_real swarmik_ik_objective_fast(void *ctx, const swarmik_real q[], int dim);

/* What an answer means for a target; the `status` column of `swarmik solve`. */
typedef enum swarmik_ik_verdict {
    SWARMIK_IK_OK = 0,            /* error <= tol (or no tolerance given, tol = 0) */
    SWARMIK_IK_NOT_CONVERGED = 1, /* error > tol */
    SWARMIK_IK_UNREACHABLE = 2,   /* the target lies beyond swarmik_robot_reach */
    SWARMIK_IK_JUMP = 3,          /* ok, but a joint moved farther than the request's
                                     max_step from its start (session.h) */
    SWARMIK_IK_TOO_FAST = 4,      /* ok, but a joint moved farther than its velocity
                                     limit times the request's dt (session.h) */
    SWARMIK_IK_COLLISION = 5      /* within the tolerances, but closer to an obstacle or
                                     to the arm itself than the request's clearance
                                     (session.h, collision.h) */
} swarmik_ik_verdict;

/* The verdict on an answer with this error (m) for ik's target, tol 0: no criterion. */
swarmik_ik_verdict swarmik_ik_judge(const swarmik_ik *ik, swarmik_real error, swarmik_real tol);

/*
 * The verdict on an answer q with objective value f, for any mode: *position
 * and *rotation are its errors (for position IK: f itself, the objective's
 * own value, and 0; otherwise swarmik_ik_errors); ok only when position <=
 * tol and rotation <= tol_rot (0: no criterion for that error).
 */
swarmik_ik_verdict swarmik_ik_assess(const swarmik_ik *ik, const swarmik_real q[], swarmik_real f,
                                     swarmik_real tol, swarmik_real tol_rot,
                                     swarmik_real *position, swarmik_real *rotation);

/* "ok", "not_converged", "unreachable", "jump", "too_fast", "collision"; "unknown" for
 * any other value. */
const char *swarmik_ik_verdict_name(swarmik_ik_verdict verdict);

#ifdef __cplusplus
}
#endif

#endif /* SWARMIK_IK_H */
