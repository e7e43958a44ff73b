/*
 * collfile.h - the collision model of the command line (swarmik/collision.h)
 * from its files: the arm's spheres, the obstacles, the pairs to ignore.
 *
 *   --collision FILE  rows  FRAME,x,y,z,r   a sphere: FRAME a URDF link name
 *                                           or a frame number as fk --frames
 *                                           numbers them (0 the base), its
 *                                           centre x,y,z in that frame (m),
 *                                           radius r >= 0 (m)
 *                           ignore,FRAME,FRAME  never check these two frames
 *                                           against each other
 *                     an optional header frame,x,y,z,r; '#' comments.  It
 *                     replaces the spheres a URDF's <collision> shapes give.
 *   --obstacles FILE  rows  sphere,x,y,z,r
 *                           capsule,x1,y1,z1,x2,y2,z2,r
 *                           box,x,y,z,hx,hy,hz,qx,qy,qz,qw  (centre, half
 *                           sizes, a unit quaternion: |q| within 1e-6 of 1)
 *                     in the base frame, metres; at least one.
 *   --srdf FILE       MoveIt's <disable_collisions link1 link2 reason/>: the
 *                     two links' frames are never checked against each other
 *                     (links off the chain are passed over; a name that is
 *                     no link of the URDF is an error).
 *
 * Without --collision the spheres are the URDF's (robotparts.h), and a link
 * of the chain whose <collision> is a mesh is an error per link that asks for
 * a --collision file.  Every error is "FILE:LINE: what is wrong" and exit 65
 * (64 when the file cannot be used at all with this robot).
 */
#ifndef SWARMIK_CLI_COLLFILE_H
#define SWARMIK_CLI_COLLFILE_H

#include <stdio.h>
#include "swarmik.h"
#include "robotparts.h"

/* A quaternion is unit when its length is within this of 1. */
#define CLI_QUAT_UNIT_TOL 1e-6

typedef struct cli_collision_files {
    const char *spheres;   /* --collision, or NULL */
    const char *obstacles; /* --obstacles, or NULL */
    const char *srdf;      /* --srdf, or NULL */
} cli_collision_files;

/*
 * The model for robot (read with parts) into *c, checked
 * (swarmik_collision_check); 0, or an exit code after messages to msg.
 */
int cli_collision_load(FILE *msg, const cli_collision_files *files, const swarmik_robot *robot,
                       const cli_robot_parts *parts, swarmik_collision *c);

/* The readers on open streams (name for messages), adding to *c: 0, or CLI_EXIT_DATAERR. */
int cli_spheres_read(FILE *fp, const char *name, FILE *msg, const swarmik_robot *robot,
                     const cli_robot_parts *parts, swarmik_collision *c);
int cli_obstacles_read(FILE *fp, const char *name, FILE *msg, swarmik_collision *c);
int cli_srdf_read(FILE *fp, const char *name, FILE *msg, const cli_robot_parts *parts,
                  swarmik_collision *c);

#endif
