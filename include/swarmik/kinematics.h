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

/* End-effector position p[3] (m).  The hot path of every IK solver. */
void swarmik_fk_position(const swarmik_robot *robot, const swarmik_real q[], swarmik_real p[3]);

/*
 * Fast paths (bench numbers in README "Performance").
 *
 * swarmik_fk_trig fills cs[2i] = cos, cs[2i+1] = sin of joint i's angle
 * (q[i] + theta offset) with libm; swarmik_fk_position_cs runs the position
 * chain from such a table.  swarmik_fk_position does the same arithmetic
 * (the same libm values, the same chain steps, in one loop), so a caller that
 * changes one joint and recomputes only its pair gets the same bits as a
 * full call (ABC's incremental evaluation does this).
 * cs must hold 2 * robot->n reals.  Only for robot->general == 0: these
 * three are the paper's chain (swarmik_problem_incremental offers them for
 * such robots only).
 */
void swarmik_fk_trig(const swarmik_robot *robot, const swarmik_real q[], swarmik_real cs[]);
void swarmik_fk_position_cs(const swarmik_robot *robot, const swarmik_real cs[], swarmik_real p[3]);
/*
 * The chain state: P_n = 0 and P_k = Rz Tz Tx Rx of joint k applied to
 * P_{k+1}, so P_0 is the end-effector position.  swarmik_fk_chain starts at
 * start = P_{from+1}, applies joint `from` with pair[] (cos, sin; NULL: cs's
 * own) and then joints from-1..0 with cs, and writes P_k to pts[k] for
 * k = from..0.  Same steps, same order as swarmik_fk_position: same bits.
 */
void swarmik_fk_chain(const swarmik_robot *robot, const swarmik_real cs[], int from,
                      const swarmik_real pair[2], const swarmik_real start[3], swarmik_real pts[][3]);

/*
 * Sine and cosine of x together, fast: a 64-entry table of sin/cos(k pi/32)
 * and short polynomials (kinematics.c), libm beyond |x| > 65536 (4096 in
 * float) and for NaN/inf.  Error bound, checked by tests/unit/test_fastfk.c
 * against libm over |x| <= 4 pi, at multiples of pi/2 and at random points
 * in [-100, 100]:
 *   |fast - libm| <= SWARMIK_FAST_TRIG_ULP * SWARMIK_REAL_EPSILON * max(|libm|, 2^-10)
 * (about 2 ulp; the 2^-10 floor judges values near a zero of sin or cos by
 * absolute error).  Measured worst: 1.27 (double), 1.40 (float).
 */
#define SWARMIK_FAST_TRIG_ULP 2
void swarmik_sincos_fast(swarmik_real x, swarmik_real *s, swarmik_real *c);

/* The same as swarmik_fk_trig / swarmik_fk_position with swarmik_sincos_fast. */
void swarmik_fk_trig_fast(const swarmik_robot *robot, const swarmik_real q[], swarmik_real cs[]);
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

#endif /* SWARMIK_KINEMATICS_H */
