/*
 * rotation.h - orientation errors of pose targets (private to the library).
 *
 * Rotations are 3x3 row-major (9 reals); a transform T is robot.h's 12
 * reals, its rotation T[0..2], T[4..6], T[8..10].
 */
#ifndef SWARMIK_ROTATION_H
#define SWARMIK_ROTATION_H

#include "swarmik/config.h"

/* R from a unit quaternion (x, y, z, w), Hamilton convention. */
void swarmik_quat_rotation(const swarmik_real quat[4], swarmik_real R[9]);

/*
 * The rotation from T's orientation to the target R: w with R = exp([w]x) Rt,
 * |w| the geodesic angle (0..pi).  Returns |w|.  w may be NULL.
 */
swarmik_real swarmik_rotation_error(const swarmik_real R[9], const swarmik_real T[12], swarmik_real w[3]);

/*
 * The rotation that turns T's z axis onto the unit axis a: w = angle * unit(z x a)
 * (any unit vector perpendicular to z when the axes are opposite).  Returns the
 * angle between the axes (0..pi).  w may be NULL.
 */
swarmik_real swarmik_axis_error(const swarmik_real a[3], const swarmik_real T[12], swarmik_real w[3]);

#endif
