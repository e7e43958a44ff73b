/*
 * swarmik/orient.h - a deterministic set of tool orientations, spread evenly.
 *
 * Reachability maps ask, at each point, which tool orientations the arm can
 * take.  The set here is the same on every machine and for every caller:
 *  - directions: a Fibonacci (golden-angle) sphere of n points, direction i
 *    at height z_i = 1 - (2i + 1)/n and azimuth i * pi (3 - sqrt 5), so that
 *    every direction stands for the same area (4 pi / n), and no two fall on
 *    a pole or on each other;
 *  - rolls: each direction taken with r = 0..rolls-1 turns of 2 pi r / rolls
 *    about itself.
 * Orientation k of n * rolls is direction k / rolls with roll k % rolls:
 * the rotation that turns z onto the direction along the shortest arc,
 * after the turn about z (R = R_arc Rz(2 pi r / rolls)), so the tool's z
 * axis points along the direction.  No state, no tables: O(1) per call.
 */
#ifndef SWARMIK_ORIENT_H
#define SWARMIK_ORIENT_H

#include "swarmik/config.h"

#ifdef __cplusplus
extern "C" {
#endif

/*
 * Direction i (0..n-1) of the n-point Fibonacci sphere, a unit vector in d[3].
 * SWARMIK_EINVAL for NULL, n < 1, n > SWARMIK_MAX_ORIENTATIONS or i outside 0..n-1.
 */
#define SWARMIK_MAX_ORIENTATIONS 1000000000L
swarmik_status swarmik_sphere_direction(long i, long n, swarmik_real d[3]);

/*
 * Orientation k (0..n*rolls-1) of n directions times rolls rolls, as a unit
 * quaternion q[4] = (x, y, z, w), Hamilton, w >= 0.  SWARMIK_EINVAL for NULL,
 * n or rolls < 1, n * rolls > SWARMIK_MAX_ORIENTATIONS or k outside the set.
 */
swarmik_status swarmik_orientation(long k, long n, long rolls, swarmik_real q[4]);

#ifdef __cplusplus
}
#endif

#endif /* SWARMIK_ORIENT_H */
