/*
 * robotparts.h - what a robot description says beside its chain: the frame
 * each named link is fixed to, the spheres covering its <collision>
 * geometry, and frame pairs never checked against each other.
 *
 * Frames are numbered as swarmik_fk_frame_poses numbers them (and fk
 * --frames prints them): 0 the base B, i the frame after joint i, n the end
 * effector after the tool transform.  A URDF link is fixed to frame k when
 * only fixed joints lie between it and the child of the chain's joint k
 * (frame 0: the base link and what is fixed to it; frame n: the last moving
 * joint's child, the tip and what is fixed to them).  Links hanging off the
 * chain behind a moving joint are fixed to no frame (-1).
 *
 * Collision geometry, each shape in its link's <collision><origin>, becomes
 * spheres fixed to the link's frame (see cli_cover_shape): its union holds
 * the shape, and `overshoot` is the exact largest distance from a point of
 * the union to the shape.
 */
#ifndef SWARMIK_CLI_ROBOTPARTS_H
#define SWARMIK_CLI_ROBOTPARTS_H

#include "swarmik.h"

/* ignore rows of one robot file */
#define CLI_MAX_IGNORE 256
/* spheres covering one shape (a cylinder or capsule: along its axis; a box: a grid) */
#define CLI_COVER_MAX 64

typedef enum cli_shape_kind {
    CLI_SHAPE_SPHERE = 0,  /* dims: radius */
    CLI_SHAPE_BOX,         /* dims: the full sizes x, y, z (URDF's size) */
    CLI_SHAPE_CYLINDER,    /* dims: radius, length (along z) */
    CLI_SHAPE_CAPSULE,     /* dims: radius, length of the segment between the caps' centres (z) */
    CLI_SHAPE_MESH         /* no spheres: a --collision file gives them */
} cli_shape_kind;

typedef struct cli_link {
    char *name;
    int frame;          /* the frame it is fixed to, or -1 */
    swarmik_real T[12]; /* its pose in that frame */
    long line;
} cli_link;

typedef struct cli_shape {
    int link;            /* index into links */
    long line;           /* its <collision> element */
    cli_shape_kind kind;
    double dims[3];
    int first, count;    /* its spheres: sphere[first .. first + count - 1] */
    double overshoot;    /* m, see above */
} cli_shape;

typedef struct cli_part_sphere {
    int frame;
    swarmik_real c[3]; /* in the frame */
    swarmik_real r;
} cli_part_sphere;

typedef struct cli_ignore_row {
    int fa, fb;
    long line;
} cli_ignore_row;

typedef struct cli_robot_parts {
    char *name;                    /* the robot file, for messages */
    int nlinks, nshapes, nspheres; /* heap arrays below, cli_robot_parts_free */
    cli_link *link;
    cli_shape *shape;
    cli_part_sphere *sphere;
    int nignore;
    cli_ignore_row ignore[CLI_MAX_IGNORE];
} cli_robot_parts;

/* Empty parts. */
void cli_robot_parts_init(cli_robot_parts *p);
void cli_robot_parts_free(cli_robot_parts *p);

/* Index of the link called name, or -1. */
int cli_robot_parts_link(const cli_robot_parts *p, const char *name);

/*
 * The spheres covering a shape of kind with dims (as cli_shape), centred on
 * the origin of pose T (the shape's axis z is T's z column): at most
 * CLI_COVER_MAX of them into s[] (frame left as it is), their number, and
 * the exact overshoot into *overshoot:
 *   sphere:   itself, overshoot 0;
 *   capsule:  k >= 2 spheres with centres evenly spaced over the segment
 *             (ends included, spacing h <= r unless that needs more than
 *             CLI_COVER_MAX), radius sqrt(r^2 + h^2/4): overshoot
 *             sqrt(r^2 + h^2/4) - r, at most 0.118 r;
 *   cylinder: k slabs of length h = L/k <= r (likewise), a sphere at each
 *             slab's centre of radius sqrt(r^2 + h^2/4) (it holds the
 *             slab): overshoot sqrt(r^2 + h^2/4) - min(r, h/2), beyond
 *             the end faces, below r;
 *   box:      a grid of near-cubic cells (side at least the least size and
 *             a quarter of the largest), a sphere through each cell's
 *             corners: overshoot (cell half-diagonal) - (its least half side).
 * A mesh gives 0 spheres.
 */
int cli_cover_shape(cli_shape_kind kind, const double dims[3], const swarmik_real T[12],
                    cli_part_sphere s[], double *overshoot);

#endif
