/*
 * urdf.h - a URDF's kinematic chain as a swarmik robot (expat, CLI only).
 *
 * The chain from --base LINK (default: the root link) to --tip LINK
 * (default: the only leaf below the base; with several, an error lists
 * them) becomes, exactly, the library's general model (robot.h):
 *
 *   URDF:   T = O_1 Rot(u_1, q_1) O_2 Rot(u_2, q_2) ... O_n Rot(u_n, q_n) O_tip
 *           (O_k: joint k's <origin xyz rpy> times every fixed joint's before
 *           it; u_k its unit <axis>; a prismatic joint translates along u_k)
 *   model:  T = B A_1 P_2 A_2 ... P_n A_n E, every A_k = Rz(q_k) (or Tz(q_k))
 *           with all DH parameters 0, and
 *           B = O_1 R_1,  P_k = R_{k-1}^T O_k R_k,  E = R_n^T O_tip
 *
 * where R_k is a rotation whose z column is u_k (Rot(u, q) = R Rz(q) R^T for
 * any such R; R is the identity for +z and has 0/+-1 entries for the other
 * coordinate axes).  So the frame after joint k is the child link's frame
 * turned by R_k: the URDF link frames themselves when the axes are +z.
 * continuous joints are unlimited (SWARMIK_JOINT_UNLIMITED); revolute and
 * prismatic ones take <limit lower upper> (radians, metres).
 *
 * Refused, each with FILE:LINE: not XML or truncated, no <robot>, a joint
 * naming a link that is not there, a link with two parents, a loop, no such
 * --base or --tip, a tip not below the base, floating, planar or mimic
 * joints in the chain (a fixed joint with a leftover <mimic> is fixed), a
 * revolute or prismatic joint without <limit>, lower above upper, NaN,
 * infinite or huge (beyond 1e6) numbers, an axis of length 0 (any other
 * finite axis is normalised, however small), more moving joints than
 * SWARMIK_MAX_JOINTS.  Side branches off the
 * chain, <visual>, <inertial>, <gazebo>, <transmission> and xacro leftovers
 * are ignored; so is <collision> unless parts are wanted (robotparts.h):
 * then each link's frame and its <collision> shapes (<sphere radius>, <box
 * size>, <cylinder radius length>, <capsule radius length>, <mesh>; a
 * negative or missing size is refused) covered by spheres.
 */
#ifndef SWARMIK_CLI_URDF_H
#define SWARMIK_CLI_URDF_H

#include <stdio.h>
#include "swarmik.h"
#include "robotparts.h"

/*
 * Read a URDF from fp, whose first len bytes (blanks) were already read into
 * prefix, after line0 more lines of blanks (skipped: messages count them).
 * base and tip may be NULL (the defaults).  vmax (NULL: not wanted) gets
 * each joint's <limit velocity> (rad/s, m/s), 0 where it is not stated or
 * not > 0.  parts (NULL: not wanted; else empty, robotparts.h) gets the
 * links, their frames and collision spheres.  Returns 0, or CLI_EXIT_DATAERR after a message (robot->n is then
 * 0), or CLI_EXIT_OSERR (out of memory).
 * Built with URDF=0 (no expat): always CLI_EXIT_DATAERR with a message.
 */
int cli_urdf_read(FILE *fp, const char *name, FILE *msg, const char *prefix, size_t len,
                  long line0, const char *base, const char *tip, swarmik_robot *robot,
                  swarmik_real vmax[], cli_robot_parts *parts);

#if !defined(SWARMIK_URDF) || SWARMIK_URDF
#include <expat.h>
/*
 * Feed the rest of fp (name for messages) to parser, to its end.  A read cut
 * short by a signal (the handlers do not restart reads) lets the signal end
 * the process, as a signal does in every other phase; so does one caught
 * while a long file is parsed.  0: all parsed; 1: expat refused the XML (the
 * caller reports it, with its own line); -1: a read error, reported to msg.
 */
int cli_xml_feed(XML_Parser parser, FILE *fp, FILE *msg, const char *name);
#endif

#endif
