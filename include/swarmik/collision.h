/*
 * swarmik/collision.h - the arm's volume as spheres fixed to its frames, the
 * obstacles around it, and the clearance between them.
 *
 * Spheres are the representation cuRobo and many MPC controllers use for an
 * arm: cheap, differentiable, fixed memory.  Each sphere is fixed to a frame
 * as swarmik_fk_frame_poses numbers them (0 the base B, i the frame after
 * joint i, robot->n the end effector after the tool transform), with its
 * centre in that frame.  Obstacles are in the base frame: spheres, capsules
 * (a segment and a radius) and boxes (centre, half sizes, orientation).
 *
 * The clearance of a joint vector is the least signed distance (m; negative
 * when penetrating) over
 *  - every arm sphere against every obstacle, and
 *  - with self = 1, every pair of arm spheres of frames that are not
 *    neighbours in the chain (|frame_a - frame_b| >= 2) and not ignored
 *    (swarmik_collision_ignore: pairs that can never or always touch, as an
 *    SRDF's <disable_collisions> lists them).
 * Exact for the shapes as given: sphere-sphere, sphere-capsule (distance to
 * the segment) and sphere-box (the signed distance to the box).
 *
 * Usage: swarmik_collision_init, then add spheres, obstacles and ignored
 * pairs (each checked; the tables are fixed: SWARMIK_MAX_SPHERES and
 * SWARMIK_MAX_OBSTACLES, config.h), swarmik_collision_check against the
 * robot once, then swarmik_collision_clearance per joint vector.  Size:
 * about (5 SWARMIK_MAX_SPHERES + 16 SWARMIK_MAX_OBSTACLES) reals and
 * (SWARMIK_MAX_JOINTS + 1)^2 bytes.  Work of one clearance: one FK of the
 * frames, then S x O + S^2 / 2 distances for S spheres and O obstacles.
 */
#ifndef SWARMIK_COLLISION_H
#define SWARMIK_COLLISION_H

#include "swarmik/robot.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The clearance when there is nothing to keep apart (no sphere, or no pair). */
#define SWARMIK_CLEARANCE_NONE SWARMIK_R(1e30)

/* One sphere of the arm: centre c in frame `frame`, radius r (m). */
typedef struct swarmik_collision_sphere {
    int frame;
    swarmik_real c[3];
    swarmik_real r;
} swarmik_collision_sphere;

typedef enum swarmik_obstacle_kind {
    SWARMIK_OBSTACLE_SPHERE = 0,
    SWARMIK_OBSTACLE_CAPSULE = 1,
    SWARMIK_OBSTACLE_BOX = 2
} swarmik_obstacle_kind;

/* One obstacle, base frame, metres.  Fill it with the swarmik_obstacle_* setters. */
typedef struct swarmik_obstacle {
    swarmik_obstacle_kind kind;
    swarmik_real a[3];   /* SPHERE, BOX: the centre; CAPSULE: one end of its segment */
    swarmik_real b[3];   /* CAPSULE: the other end; BOX: the half sizes (>= 0) */
    swarmik_real r;      /* SPHERE, CAPSULE: the radius (>= 0); BOX: 0 */
    swarmik_real rot[9]; /* BOX: its axes in the base frame, row-major (p = rot p_box + a) */
} swarmik_obstacle;

/* The model: caller-owned, fixed size. */
typedef struct swarmik_collision {
    int n_spheres;
    int n_obstacles;
    int self; /* 1 (default): keep non-neighbour spheres of the arm apart too */
    swarmik_collision_sphere sphere[SWARMIK_MAX_SPHERES];
    swarmik_obstacle obstacle[SWARMIK_MAX_OBSTACLES];
    unsigned char ignore[SWARMIK_MAX_JOINTS + 1][SWARMIK_MAX_JOINTS + 1];
} swarmik_collision;

/* Where the least distance was found (swarmik_collision_clearance). */
typedef struct swarmik_clearance_pair {
    int sphere;   /* index of the arm sphere; -1 when there was no pair */
    int other;    /* index of the obstacle, or of the second arm sphere */
    int obstacle; /* 1: other is an obstacle; 0: an arm sphere (self) */
} swarmik_clearance_pair;

/* An empty model: no spheres, no obstacles, self-collision on, nothing ignored. */
void swarmik_collision_init(swarmik_collision *c);

/*
 * Add a sphere of the arm: frame 0..SWARMIK_MAX_JOINTS, centre[3] in it, r >= 0.
 * SWARMIK_EINVAL for NULLs, a frame out of range or r < 0; SWARMIK_ENOTFINITE
 * for a non-finite value; SWARMIK_ETOOBIG when the table is full.
 */
swarmik_status swarmik_collision_add_sphere(swarmik_collision *c, int frame,
                                            const swarmik_real centre[3], swarmik_real r);

/*
 * Obstacles: fill *o (the setters check and normalise), then add it.
 * Setters: SWARMIK_EINVAL for NULLs, a negative radius or half size or a zero
 * quaternion; SWARMIK_ENOTFINITE for a non-finite value.  The box's quat is
 * (x, y, z, w), Hamilton, normalised here.  Add: the setters' checks again,
 * SWARMIK_ETOOBIG when the table is full.
 */
swarmik_status swarmik_obstacle_sphere(swarmik_obstacle *o, const swarmik_real centre[3],
                                       swarmik_real r);
swarmik_status swarmik_obstacle_capsule(swarmik_obstacle *o, const swarmik_real a[3],
                                        const swarmik_real b[3], swarmik_real r);
swarmik_status swarmik_obstacle_box(swarmik_obstacle *o, const swarmik_real centre[3],
                                    const swarmik_real half[3], const swarmik_real quat[4]);
swarmik_status swarmik_collision_add_obstacle(swarmik_collision *c, const swarmik_obstacle *o);

/* Never check spheres of frames fa and fb against each other (either order). */
swarmik_status swarmik_collision_ignore(swarmik_collision *c, int fa, int fb);

/*
 * The model fits robot: every sphere's frame is at most robot->n.
 * SWARMIK_OK, or SWARMIK_EINVAL (NULLs, a frame beyond the chain).
 */
swarmik_status swarmik_collision_check(const swarmik_collision *c, const swarmik_robot *robot);

/*
 * 1 when arm spheres i and j (indices into c->sphere, valid) are kept
 * apart: self is on, they differ and their frames are neither neighbours
 * nor ignored; else 0.
 */
int swarmik_collision_self_pair(const swarmik_collision *c, int i, int j);

/*
 * The signed distance (m) from a sphere (centre p, radius r) to an obstacle:
 * negative when they overlap.
 */
swarmik_real swarmik_obstacle_distance(const swarmik_obstacle *o, const swarmik_real p[3],
                                       swarmik_real r);

/*
 * The clearance of joint vector q (robot->n values, rad or m): the least
 * signed distance described above, SWARMIK_CLEARANCE_NONE when there is no
 * pair; where (may be NULL) says which pair.  The model must have passed
 * swarmik_collision_check for robot.
 */
swarmik_real swarmik_collision_clearance(const swarmik_collision *c, const swarmik_robot *robot,
                                         const swarmik_real q[], swarmik_clearance_pair *where);

#ifdef __cplusplus
}
#endif

#endif /* SWARMIK_COLLISION_H */
