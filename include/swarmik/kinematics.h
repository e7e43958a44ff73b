/*
 * swarmik/kinematics.h - forward kinematics of a swarmik_robot.
 *
 * q[] holds robot->n joint variables in radians.  None of these functions
 * checks q against the limits: forward kinematics is defined everywhere.
 */
#ifndef SWARMIK_KINEMATICS_H
#define SWARMIK_KINEMATICS_H

#include "swarmik/robot.h"

/* End-effector position p[3] (m).  The hot path of every IK solver. */
void swarmik_fk_position(const swarmik_robot *robot, const swarmik_real q[], swarmik_real p[3]);

/* Full end-effector pose, the 4x4 homogeneous matrix of Eq. 2, row-major. */
void swarmik_fk_pose(const swarmik_robot *robot, const swarmik_real q[], swarmik_real pose[16]);

/*
 * The origin of every frame, base first: origin[0] is the base (0,0,0),
 * origin[i] the origin of frame i, origin[robot->n] the end effector.
 * origin must hold robot->n + 1 points (for drawing the arm).
 */
void swarmik_fk_frames(const swarmik_robot *robot, const swarmik_real q[], swarmik_real origin[][3]);

/* Euclidean distance between two points, the paper's Eq. 13 (m). */
swarmik_real swarmik_distance(const swarmik_real a[3], const swarmik_real b[3]);

#endif /* SWARMIK_KINEMATICS_H */
