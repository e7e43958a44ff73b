/* collision.c - spheres on the arm's frames, obstacles, clearance (see collision.h). */
#include <stddef.h>
#include "swarmik/collision.h"
#include "swarmik/kinematics.h"
#include "rmath.h"
#include "rotation.h"

/* The library has no string.h (freestanding targets): copies by loop. */
static void copy3(swarmik_real dst[3], const swarmik_real src[3])
{
    dst[0] = src[0], dst[1] = src[1], dst[2] = src[2];
}

void swarmik_collision_init(swarmik_collision *c)
{
    int i, j;
    if (c == NULL)
        return;
    c->n_spheres = 0;
    c->n_obstacles = 0;
    c->self = 1;
    for (i = 0; i <= SWARMIK_MAX_JOINTS; i++)
        for (j = 0; j <= SWARMIK_MAX_JOINTS; j++)
            c->ignore[i][j] = 0;
}

swarmik_status swarmik_collision_add_sphere(swarmik_collision *c, int frame,
                                            const swarmik_real centre[3], swarmik_real r)
{
    swarmik_collision_sphere *s;
    if (c == NULL || centre == NULL || frame < 0 || frame > SWARMIK_MAX_JOINTS)
        return SWARMIK_EINVAL;
    if (!r_all_finite(centre, 3) || !r_finite(r))
        return SWARMIK_ENOTFINITE;
    if (!(r >= 0))
        return SWARMIK_EINVAL;
    if (c->n_spheres >= SWARMIK_MAX_SPHERES)
        return SWARMIK_ETOOBIG;
    s = &c->sphere[c->n_spheres++];
    s->frame = frame;
    copy3(s->c, centre);
    s->r = r;
    return SWARMIK_OK;
}

static void obstacle_clear(swarmik_obstacle *o, swarmik_obstacle_kind kind)
{
    int k;
    o->kind = kind;
    o->r = 0;
    for (k = 0; k < 3; k++)
        o->a[k] = o->b[k] = 0;
    for (k = 0; k < 9; k++)
        o->rot[k] = k % 4 == 0 ? SWARMIK_R(1.0) : 0;
}

swarmik_status swarmik_obstacle_sphere(swarmik_obstacle *o, const swarmik_real centre[3],
                                       swarmik_real r)
{
    if (o == NULL || centre == NULL)
        return SWARMIK_EINVAL;
    if (!r_all_finite(centre, 3) || !r_finite(r))
        return SWARMIK_ENOTFINITE;
    if (!(r >= 0))
        return SWARMIK_EINVAL;
    obstacle_clear(o, SWARMIK_OBSTACLE_SPHERE);
    copy3(o->a, centre);
    o->r = r;
    return SWARMIK_OK;
}

swarmik_status swarmik_obstacle_capsule(swarmik_obstacle *o, const swarmik_real a[3],
                                        const swarmik_real b[3], swarmik_real r)
{
    if (o == NULL || a == NULL || b == NULL)
        return SWARMIK_EINVAL;
    if (!r_all_finite(a, 3) || !r_all_finite(b, 3) || !r_finite(r))
        return SWARMIK_ENOTFINITE;
    if (!(r >= 0))
        return SWARMIK_EINVAL;
    obstacle_clear(o, SWARMIK_OBSTACLE_CAPSULE);
    copy3(o->a, a);
    copy3(o->b, b);
    o->r = r;
    return SWARMIK_OK;
}

swarmik_status swarmik_obstacle_box(swarmik_obstacle *o, const swarmik_real centre[3],
                                    const swarmik_real half[3], const swarmik_real quat[4])
{
    swarmik_real q[4], norm;
    int i;
    if (o == NULL || centre == NULL || half == NULL || quat == NULL)
        return SWARMIK_EINVAL;
    if (!r_all_finite(centre, 3) || !r_all_finite(half, 3) || !r_all_finite(quat, 4))
        return SWARMIK_ENOTFINITE;
    if (!(half[0] >= 0 && half[1] >= 0 && half[2] >= 0))
        return SWARMIK_EINVAL;
    norm = r_sqrt(quat[0] * quat[0] + quat[1] * quat[1] + quat[2] * quat[2] + quat[3] * quat[3]);
    if (!(norm > 0) || !r_finite(norm))
        return SWARMIK_EINVAL;
    for (i = 0; i < 4; i++)
        q[i] = quat[i] / norm;
    obstacle_clear(o, SWARMIK_OBSTACLE_BOX);
    copy3(o->a, centre);
    copy3(o->b, half);
    swarmik_quat_rotation(q, o->rot);
    return SWARMIK_OK;
}

/* The setters' rules, for an obstacle filled by hand. */
static int obstacle_valid(const swarmik_obstacle *o)
{
    if (!r_all_finite(o->a, 3) || !r_all_finite(o->b, 3) || !r_finite(o->r) ||
        !r_all_finite(o->rot, 9) || !(o->r >= 0))
        return 0;
    switch (o->kind) {
    case SWARMIK_OBSTACLE_SPHERE:
    case SWARMIK_OBSTACLE_CAPSULE:
        return 1;
    case SWARMIK_OBSTACLE_BOX:
        return o->b[0] >= 0 && o->b[1] >= 0 && o->b[2] >= 0;
    }
    return 0;
}

swarmik_status swarmik_collision_add_obstacle(swarmik_collision *c, const swarmik_obstacle *o)
{
    if (c == NULL || o == NULL || !obstacle_valid(o))
        return SWARMIK_EINVAL;
    if (c->n_obstacles >= SWARMIK_MAX_OBSTACLES)
        return SWARMIK_ETOOBIG;
    c->obstacle[c->n_obstacles++] = *o;
    return SWARMIK_OK;
}

swarmik_status swarmik_collision_ignore(swarmik_collision *c, int fa, int fb)
{
    if (c == NULL || fa < 0 || fb < 0 || fa > SWARMIK_MAX_JOINTS || fb > SWARMIK_MAX_JOINTS)
        return SWARMIK_EINVAL;
    c->ignore[fa][fb] = c->ignore[fb][fa] = 1;
    return SWARMIK_OK;
}

swarmik_status swarmik_collision_check(const swarmik_collision *c, const swarmik_robot *robot)
{
    int i;
    if (c == NULL || robot == NULL || robot->n < 1 || robot->n > SWARMIK_MAX_JOINTS ||
        c->n_spheres < 0 || c->n_spheres > SWARMIK_MAX_SPHERES || c->n_obstacles < 0 ||
        c->n_obstacles > SWARMIK_MAX_OBSTACLES)
        return SWARMIK_EINVAL;
    for (i = 0; i < c->n_spheres; i++)
        if (c->sphere[i].frame < 0 || c->sphere[i].frame > robot->n)
            return SWARMIK_EINVAL;
    return SWARMIK_OK;
}

static swarmik_real dot3(const swarmik_real a[3], const swarmik_real b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/* Distance from p to the segment a..b (a point when a = b). */
static swarmik_real segment_distance(const swarmik_real a[3], const swarmik_real b[3],
                                     const swarmik_real p[3])
{
    swarmik_real ab[3], ap[3], d[3], len2, t = 0;
    int k;
    for (k = 0; k < 3; k++) {
        ab[k] = b[k] - a[k];
        ap[k] = p[k] - a[k];
    }
    len2 = dot3(ab, ab);
    if (len2 > 0) {
        t = dot3(ap, ab) / len2;
        t = t < 0 ? 0 : t > 1 ? SWARMIK_R(1.0) : t;
    }
    for (k = 0; k < 3; k++)
        d[k] = ap[k] - t * ab[k];
    return r_sqrt(dot3(d, d));
}

/* Signed distance from p to the box (outside: the Euclidean distance; inside: minus the depth). */
static swarmik_real box_distance(const swarmik_obstacle *o, const swarmik_real p[3])
{
    swarmik_real v[3], out2 = 0, in = -R_HUGE;
    int k;
    for (k = 0; k < 3; k++) {
        /* the box frame's coordinate k: column k of rot against p - centre */
        swarmik_real u = o->rot[k] * (p[0] - o->a[0]) + o->rot[3 + k] * (p[1] - o->a[1]) +
                         o->rot[6 + k] * (p[2] - o->a[2]);
        v[k] = r_fabs(u) - o->b[k];
        if (v[k] > 0)
            out2 += v[k] * v[k];
        if (v[k] > in)
            in = v[k];
    }
    return out2 > 0 ? r_sqrt(out2) : in;
}

swarmik_real swarmik_obstacle_distance(const swarmik_obstacle *o, const swarmik_real p[3],
                                       swarmik_real r)
{
    switch (o->kind) {
    case SWARMIK_OBSTACLE_SPHERE:
        return segment_distance(o->a, o->a, p) - o->r - r;
    case SWARMIK_OBSTACLE_CAPSULE:
        return segment_distance(o->a, o->b, p) - o->r - r;
    case SWARMIK_OBSTACLE_BOX:
        return box_distance(o, p) - r;
    }
    return SWARMIK_CLEARANCE_NONE;
}

/* Each arm sphere's centre in the base frame. */
static void sphere_centres(const swarmik_collision *c, const swarmik_robot *robot,
                           const swarmik_real q[], swarmik_real centre[][3])
{
    swarmik_real frames[SWARMIK_MAX_JOINTS + 1][12];
    int i, k;
    swarmik_fk_frame_poses(robot, q, frames);
    for (i = 0; i < c->n_spheres; i++) {
        const swarmik_real *T = frames[c->sphere[i].frame];
        const swarmik_real *s = c->sphere[i].c;
        for (k = 0; k < 3; k++)
            centre[i][k] = T[4 * k] * s[0] + T[4 * k + 1] * s[1] + T[4 * k + 2] * s[2] + T[4 * k + 3];
    }
}

int swarmik_collision_self_pair(const swarmik_collision *c, int i, int j)
{
    int fa = c->sphere[i].frame, fb = c->sphere[j].frame, gap = fa - fb;
    /* neighbours in the chain share a joint: they always touch */
    return c->self && i != j && (gap >= 2 || gap <= -2) && !c->ignore[fa][fb];
}

static void keep_least(swarmik_real d, int i, int j, int obstacle, swarmik_real *least,
                       swarmik_clearance_pair *where)
{
    if (d < *least) {
        *least = d;
        where->sphere = i;
        where->other = j;
        where->obstacle = obstacle;
    }
}

swarmik_real swarmik_collision_clearance(const swarmik_collision *c, const swarmik_robot *robot,
                                         const swarmik_real q[], swarmik_clearance_pair *where)
{
    swarmik_real centre[SWARMIK_MAX_SPHERES][3];
    swarmik_real least = SWARMIK_CLEARANCE_NONE;
    swarmik_clearance_pair pair = {-1, -1, 0};
    int i, j;
    if (c == NULL || robot == NULL || q == NULL || swarmik_collision_check(c, robot) != SWARMIK_OK) {
        if (where != NULL)
            *where = pair;
        return SWARMIK_CLEARANCE_NONE;
    }
    sphere_centres(c, robot, q, centre);
    for (i = 0; i < c->n_spheres; i++) {
        const swarmik_collision_sphere *si = &c->sphere[i];
        for (j = 0; j < c->n_obstacles; j++)
            keep_least(swarmik_obstacle_distance(&c->obstacle[j], centre[i], si->r), i, j, 1,
                       &least, &pair);
        for (j = i + 1; j < c->n_spheres; j++) {
            const swarmik_collision_sphere *sj = &c->sphere[j];
            swarmik_real d[3], d2, reach = least + si->r + sj->r;
            if (!swarmik_collision_self_pair(c, i, j))
                continue;
            d[0] = centre[j][0] - centre[i][0];
            d[1] = centre[j][1] - centre[i][1];
            d[2] = centre[j][2] - centre[i][2];
            d2 = dot3(d, d);
            /* farther apart than the least so far (with room for rounding): no sqrt */
            if (reach > 0 && d2 > reach * reach * SWARMIK_R(1.001))
                continue;
            keep_least(r_sqrt(d2) - si->r - sj->r, i, j, 0, &least, &pair);
        }
    }
    if (where != NULL)
        *where = pair;
    return least;
}
