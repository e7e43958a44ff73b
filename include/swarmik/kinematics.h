/*
 * swarmik/kinematics.h - forward kinematics of a swarmik_robot.
 *
 * q[] holds robot->n joint variables: radians for revolute joints, metres
 * for prismatic ones.  None of these functions checks q against the
 * limits: forward kinematics is defined everywhere.  Every function takes
 * the whole model (robot.h: base, P_i, modified DH, prismatic joints, tool)
 * except the incremental fast paths below, which are for robots with
 * general == 0 (the paper's kind of chain) only.
 */
#ifndef SWARMIK_KINEMATICS_H
#define SWARMIK_KINEMATICS_H

#include "swarmik/robot.h"

#ifdef __cplusplus
extern "C" {
#endif

/* End-effector position p[3] (m).  The hot path of every IK solver. */
void swarmik_fk_position(const swarmik_robot *robot, const swarmik_real q[], swarmik_real p[3]);

/*
 * The same with a fast sine/cosine (within 2 ulp of libm; the bound and its
 * test are in src/lib/fasttrig.h and tests/unit/test_fastfk.c): what the IK
 * objective uses by default (ik.h).  Bench numbers in docs/performance.md.
 */
void swarmik_fk_position_fast(const swarmik_robot *robot, const swarmik_real q[], swarmik_real p[3]);

/* Full end-effector pose, the 4x4 homogeneous matrix of Eq. 2, row-major. */
void swarmik_fk_pose(const swarmik_robot *robot, const swarmik_real q[], swarmik_real pose[16]);

/*
 * The origin of every frame, base first: origin[0] is the base (0,0,0, or
 * B's origin), origin[i] the origin of frame i (after joint i),
 * origin[robot->n] the end effector (after the tool transform when there is
 * one).  origin must hold robot->n + 1 points (for drawing the arm).
 */
void swarmik_fk_frames(const swarmik_robot *robot, const swarmik_real q[], swarmik_real origin[][3]);

/* The same frames as whole transforms (robot.h's 12-real layout): frames[0] = B. */
void swarmik_fk_frame_poses(const swarmik_robot *robot, const swarmik_real q[],
                            swarmik_real frames[][12]);

/*
 * The end-effector transform pose[12] and every joint's motion axis (unit)
 * and a point on it, in the base frame (for Jacobians: a revolute joint's
 * column is axis x (p - point), a prismatic one's is axis).
 */
void swarmik_fk_axes(const swarmik_robot *robot, const swarmik_real q[], swarmik_real pose[12],
                     swarmik_real axis[][3], swarmik_real point[][3]);

/* Euclidean distance between two points, the paper's Eq. 13 (m). */
swarmik_real swarmik_distance(const swarmik_real a[3], const swarmik_real b[3]);

#ifdef __cplusplus
}
#endif

#endif /* SWARMIK_KINEMATICS_H */
