/* branches.h - every branch of a 6R arm's pose from one answer, exactly (private to the library). */
#ifndef SWARMIK_BRANCHES_H
#define SWARMIK_BRANCHES_H

#include "swarmik/robot.h"

/*
 * The arms whose branches follow from one answer by the chain's geometry
 * (read from the robot model, no per-arm constants): six revolute joints
 * with axes 2 and 3 parallel and not parallel to axis 1; axis 5 square to
 * axes 4 and 6 and meeting both; and either axes 4, 5 and 6 through one
 * point (a spherical wrist: most industrial arms) or axes 2, 3 and 4
 * parallel (the UR family).  A pose of such an arm has at most 8 solutions
 * modulo whole turns, one per shoulder (2) x elbow (2) x wrist (2), each
 * unique: the point where axes 5 and 6 meet is fixed by the pose; joint 1
 * sets axis 2's component along it (two angles: one a reflection of the
 * other); the wrist's sign sets axis 5's direction (square to axes 4 and 6)
 * and with it the point on axis 4 that joints 2 and 3 must reach (the two
 * intersections of two circles: the elbows); joints 4, 5 and 6 then turn
 * the axes onto axis 6's direction and the tool about it.
 */
#define SWARMIK_BRANCHES 8

/* 1 when robot is of that class (the relations hold in every configuration: checked at q = 0). */
int swarmik_branch_class(const swarmik_robot *robot);

/*
 * Branch b (0..SWARMIK_BRANCHES - 1: bit 0 the other shoulder, bit 1 and
 * bit 2 the elbow's and the wrist's side) of the pose robot has at q, into
 * out: 1 made (one of them is q itself, up to rounding and whole turns), 0
 * when the branch does not exist (the elbow cannot reach), -1 when the
 * pose is singular for it (the point on axis 1, the arm straight, axis 6
 * along axis 4: no unique branch).  Each joint within half a turn of q's,
 * not taken into the limits.  A few FK passes; *passes counts them.
 */
int swarmik_branch_map(const swarmik_robot *robot, const swarmik_real q[], int b,
                       swarmik_real out[], long *passes);

#endif /* SWARMIK_BRANCHES_H */
