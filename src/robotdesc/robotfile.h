/*
 * robotfile.h - robots for --robot: a robot file (CSV rows) or a URDF.
 *
 * A robot file, one row per line:
 *
 *   # comments, blank lines, and a '#' comment after a row are allowed
 *   a,alpha,d,theta,min,max        <- optional header, columns in any order
 *   0,-90,0.5,0,-180,180           <- a standard-DH revolute joint: a and d in
 *                                     metres, alpha, theta (offset), min, max in degrees
 *   revolute,0,-90,0.5,0,-180,180  <- the same, said
 *   prismatic,0,0,0.1,0,0,0.3      <- prismatic: the joint value (m) adds to d;
 *                                     min and max in metres
 *   continuous,0,90,0.3,0          <- revolute without limits (-180..180 for
 *                                     sampling and solving); or six fields
 *                                     with min and max empty
 *   0,-90,0.5,0,-180,180,90        <- a seventh field: the joint's velocity limit
 *                                     vmax, degrees/s (m/s for a prismatic joint),
 *                                     > 0; empty or absent: none stated (a header
 *                                     names it vmax)
 *   dh,modified                    <- joint rows below are Craig's modified DH,
 *                                     Rx(alpha) Tx(a) Rz(theta) Tz(d); dh,standard
 *                                     goes back to Eq. 1, Rz(theta) Tz(d) Tx(a) Rx(alpha)
 *   frame,x,y,z,roll,pitch,yaw     <- a fixed transform at this point of the chain,
 *                                     Trans(x,y,z) Rz(yaw) Ry(pitch) Rx(roll) (URDF's
 *                                     origin; metres, degrees); or
 *   frame,x,y,z,qx,qy,qz,qw        <- the same with a unit quaternion (normalised)
 *   ignore,2,4                     <- frames 2 and 4 (fk --frames' numbers, 0 the
 *                                     base) are never checked against each other
 *                                     for self-collision (robotparts.h)
 *
 * Frame rows before the first joint are the base transform, between two
 * joints a fixed transform before the next one, after the last joint the
 * tool transform; several in a row multiply in order.  Without a header the
 * six joint columns are in the order above.  Angles are converted exactly
 * as the library converts its built-in table, so data/paper_arm.csv gives
 * bit for bit the built-in arm, and a twist or rpy angle that is exactly a
 * multiple of 90 has exact cosines (swarmik_cos_sin).
 *
 * A file whose first non-blank byte is '<' is a URDF (urdf.h), with
 * --base LINK and --tip LINK choosing the chain.
 */
#ifndef SWARMIK_CLI_ROBOTFILE_H
#define SWARMIK_CLI_ROBOTFILE_H

#include <stdio.h>
#include "swarmik.h"
#include "robotparts.h"

/*
 * Read a robot file from fp (name is for messages, which go to msg; NULL: none).
 * Returns 0, or CLI_EXIT_DATAERR after one message per bad line (robot->n
 * is then 0).
 */
int cli_robot_read(FILE *fp, const char *name, FILE *msg, swarmik_robot *robot);

/*
 * --robot PATH (a robot file or a URDF, told apart by content) with --base
 * and --tip (NULL: the defaults; only for a URDF), or the paper's arm for
 * PATH NULL; returns 0 or an exit code (messages to msg).
 */
int cli_robot_load_chain(FILE *msg, const char *path, const char *base, const char *tip,
                         swarmik_robot *robot);

/*
 * cli_robot_load_chain, and each joint's velocity limit as the file states
 * it into vmax[SWARMIK_MAX_JOINTS] (NULL: not wanted): rad/s (m/s for a
 * prismatic joint), 0 where none is stated (the paper's arm states none).
 */
int cli_robot_load_speeds(FILE *msg, const char *path, const char *base, const char *tip,
                          swarmik_robot *robot, swarmik_real vmax[]);

/* The same on an open stream fp (name for messages): what the loader does after opening. */
int cli_robot_read_any(FILE *fp, const char *name, FILE *msg, const char *base, const char *tip,
                       swarmik_robot *robot, swarmik_real vmax[]);

/*
 * cli_robot_load_speeds, and what the description says beside the chain
 * into parts (NULL: not wanted; else from cli_robot_parts_init, freed by the
 * caller): the URDF's links and collision spheres, the robot file's ignore
 * rows.  The paper's arm has none.
 */
int cli_robot_load_parts(FILE *msg, const char *path, const char *base, const char *tip,
                         swarmik_robot *robot, swarmik_real vmax[], cli_robot_parts *parts);
int cli_robot_read_parts(FILE *fp, const char *name, FILE *msg, const char *base, const char *tip,
                         swarmik_robot *robot, swarmik_real vmax[], cli_robot_parts *parts);

/* cli_robot_load_chain without --base and --tip. */
int cli_robot_load(FILE *msg, const char *path, swarmik_robot *robot);

/* Degrees as a robot file converts them (the library's Table 1 expression). */
swarmik_real cli_table_deg2rad(double degrees);

/*
 * A frame row's values: 6 (x,y,z m, roll,pitch,yaw degrees) or 7 (x,y,z,
 * qx,qy,qz,qw) into a transform; -1 for a quaternion of length 0.
 */
int cli_frame_from_values(const double v[], int nv, swarmik_real T[12]);

/* The unit of revolute joint values at the interface (--units): degrees or radians. */
typedef enum cli_units { CLI_UNITS_DEG = 0, CLI_UNITS_RAD = 1 } cli_units;

/* --units' word, "deg" or "rad": 0, or -1 for anything else. */
int cli_parse_units(const char *word, cli_units *u);

/* Joint values at the interface: degrees (radians with CLI_UNITS_RAD) for
 * revolute joints, metres for prismatic ones.  Radians are the library's own
 * values, so a printed answer reads back as exactly what was solved. */
int cli_joint_is_prismatic(const swarmik_robot *robot, int j);
double cli_joint_to_user(const swarmik_robot *robot, int j, swarmik_real q, cli_units u);
swarmik_real cli_joint_from_user(const swarmik_robot *robot, int j, double v, cli_units u);

#endif
