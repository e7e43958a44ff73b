/* kinematics.c - forward kinematics in the standard DH convention (Eq. 1-3). */
#include "swarmik/kinematics.h"
#include <stddef.h>
#include "rmath.h"
#include "chain.h"
#include "fasttrig.h"

/*
 * The position chain of a general robot (robot->general), from the end
 * back to the base: p starts at the tool's origin E t; joint i maps it by
 * A_i (standard or modified, theta and d from q by the joint's kind) and
 * then by P_i; finally by B.  fast picks swarmik_sincos_fast over libm.
 */
static void apply_transform(const swarmik_real T[12], swarmik_real *x, swarmik_real *y, swarmik_real *z)
{
    swarmik_real px = *x, py = *y, pz = *z;
    *x = T[0] * px + T[1] * py + T[2] * pz + T[3];
    *y = T[4] * px + T[5] * py + T[6] * pz + T[7];
    *z = T[8] * px + T[9] * py + T[10] * pz + T[11];
}

/* cos, sin of joint i's angle and its d, for the joint variable qi. */
static inline void joint_values(const swarmik_robot *robot, int i, swarmik_real qi, int fast,
                                swarmik_real *c, swarmik_real *s, swarmik_real *d)
{
    const swarmik_dh *j = &robot->joint[i];
    if (robot->kind[i] & SWARMIK_JOINT_PRISMATIC) {
        *c = robot->cos_theta[i];
        *s = robot->sin_theta[i];
        *d = j->d + qi;
    } else {
        swarmik_real th = qi + j->theta_offset;
        if (fast) {
            swarmik_sincos_fast(th, s, c);
        } else {
            *c = r_cos(th);
            *s = r_sin(th);
        }
        *d = j->d;
    }
}

static void general_position(const swarmik_robot *robot, const swarmik_real q[], int fast,
                             swarmik_real p[3])
{
    swarmik_real x = robot->tool[3], y = robot->tool[7], z = robot->tool[11];
    int i;
    for (i = robot->n - 1; i >= 0; i--) {
        swarmik_real c, s, d, a = robot->joint[i].a;
        swarmik_real ca = robot->cos_alpha[i], sa = robot->sin_alpha[i];
        joint_values(robot, i, q[i], fast, &c, &s, &d);
        if (robot->kind[i] & SWARMIK_JOINT_MODIFIED) {
            /* p <- Rx(alpha) (Rz(theta) (p + (0, 0, d)) + (a, 0, 0)) */
            swarmik_real vx = c * x - s * y + a, vy = s * x + c * y, vz = z + d;
            x = vx;
            y = ca * vy - sa * vz;
            z = sa * vy + ca * vz;
        } else {
            /* p <- Rz(theta) (Rx(alpha) p + (a, 0, d)), as swarmik_chain_joint */
            swarmik_real ux = x + a, uy = ca * y - sa * z, uz = sa * y + ca * z + d;
            x = c * ux - s * uy;
            y = s * ux + c * uy;
            z = uz;
        }
        if (robot->kind[i] & SWARMIK_JOINT_PRE)
            apply_transform(robot->pre[i], &x, &y, &z);
    }
    if (robot->has_base)
        apply_transform(robot->base, &x, &y, &z);
    p[0] = x;
    p[1] = y;
    p[2] = z;
}

/*
 * Reference path: libm's cos and sin of each joint, then its chain step, in
 * one loop (joint i-1's trigonometry overlaps joint i's step).  The values
 * are those of swarmik_fk_trig and the steps those of swarmik_chain_from: same bits.
 */
void swarmik_fk_position(const swarmik_robot *robot, const swarmik_real q[], swarmik_real p[3])
{
    swarmik_real x = 0, y = 0, z = 0;
    int i;
    if (robot->general) {
        general_position(robot, q, 0, p);
        return;
    }
    for (i = robot->n - 1; i >= 0; i--) {
        swarmik_real th = q[i] + robot->joint[i].theta_offset;
        swarmik_chain_joint(robot, i, r_cos(th), r_sin(th), &x, &y, &z);
    }
    p[0] = x;
    p[1] = y;
    p[2] = z;
}

void swarmik_fk_trig(const swarmik_robot *robot, const swarmik_real q[], swarmik_real cs[])
{
    int i;
    for (i = 0; i < robot->n; i++) {
        swarmik_real th = q[i] + robot->joint[i].theta_offset;
        cs[2 * i] = r_cos(th);
        cs[2 * i + 1] = r_sin(th);
    }
}

void swarmik_fk_trig_fast(const swarmik_robot *robot, const swarmik_real q[], swarmik_real cs[])
{
    int i;
    for (i = 0; i < robot->n; i++)
        swarmik_sincos_fast(q[i] + robot->joint[i].theta_offset, &cs[2 * i + 1], &cs[2 * i]);
}

void swarmik_fk_chain(const swarmik_robot *robot, const swarmik_real cs[], int from,
                      const swarmik_real pair[2], const swarmik_real start[3], swarmik_real pts[][3])
{
    if (from < 0 || from >= robot->n)
        return;
    swarmik_chain_from(robot, cs, from, pair != NULL ? pair : &cs[2 * from], start, pts);
}

/* As swarmik_fk_position, with the fast sin/cos (fasttrig.h). */
void swarmik_fk_position_fast(const swarmik_robot *robot, const swarmik_real q[], swarmik_real p[3])
{
    swarmik_real x = 0, y = 0, z = 0, c, s;
    int i;
    if (robot->general) {
        general_position(robot, q, 1, p);
        return;
    }
    for (i = robot->n - 1; i >= 0; i--) {
        swarmik_sincos_fast(q[i] + robot->joint[i].theta_offset, &s, &c);
        swarmik_chain_joint(robot, i, c, s, &x, &y, &z);
    }
    p[0] = x;
    p[1] = y;
    p[2] = z;
}

/* The top three rows of joint i's transform A_i (Eq. 1, or Craig's form). */
static void joint_transform(const swarmik_robot *robot, int i, swarmik_real qi, int fast,
                            swarmik_real A[12])
{
    const swarmik_dh *j = &robot->joint[i];
    swarmik_real c, s, d;
    swarmik_real ca = robot->cos_alpha[i], sa = robot->sin_alpha[i];
    if (robot->kind[i] & SWARMIK_JOINT_MODIFIED) {
        joint_values(robot, i, qi, fast, &c, &s, &d);
        A[0] = c;       A[1] = -s;      A[2] = 0;    A[3] = j->a;
        A[4] = ca * s;  A[5] = ca * c;  A[6] = -sa;  A[7] = -sa * d;
        A[8] = sa * s;  A[9] = sa * c;  A[10] = ca;  A[11] = ca * d;
        return;
    }
    if ((robot->kind[i] & SWARMIK_JOINT_PRISMATIC) || fast) {
        joint_values(robot, i, qi, fast, &c, &s, &d);
    } else { /* the paper's joint: these exact steps keep its bits */
        swarmik_real th = qi + j->theta_offset;
        c = r_cos(th);
        s = r_sin(th);
        d = j->d;
    }
    A[0] = c;  A[1] = -s * ca; A[2] = s * sa;   A[3] = j->a * c;
    A[4] = s;  A[5] = c * ca;  A[6] = -c * sa;  A[7] = j->a * s;
    A[8] = 0;  A[9] = sa;      A[10] = ca;      A[11] = d;
}

/*
 * Joint i's motion axis and a point on it, from T = the chain up to and
 * with P_i: the z axis of T (standard DH), or of T Rx(alpha) Tx(a) (modified).
 */
static void joint_axis(const swarmik_robot *robot, int i, const swarmik_real T[12],
                       swarmik_real axis[3], swarmik_real point[3])
{
    int r;
    if (robot->kind[i] & SWARMIK_JOINT_MODIFIED) {
        swarmik_real ca = robot->cos_alpha[i], sa = robot->sin_alpha[i], a = robot->joint[i].a;
        for (r = 0; r < 3; r++) {
            axis[r] = -sa * T[4 * r + 1] + ca * T[4 * r + 2];
            point[r] = T[4 * r + 3] + a * T[4 * r];
        }
        return;
    }
    for (r = 0; r < 3; r++) {
        axis[r] = T[4 * r + 2];
        point[r] = T[4 * r + 3];
    }
}

/*
 * Joint i is a bare rotation about its z axis (revolute, standard DH with
 * a = d = alpha = 0: how a URDF chain's joints come, their geometry in P_i).
 */
static int bare_rz(const swarmik_robot *robot, int i)
{
    const swarmik_dh *j = &robot->joint[i];
    return !(robot->kind[i] & (SWARMIK_JOINT_PRISMATIC | SWARMIK_JOINT_MODIFIED)) && j->a == 0 &&
           j->d == 0 && robot->sin_alpha[i] == 0 && robot->cos_alpha[i] == 1;
}

/*
 * T <- T Rz(theta): the product of swarmik_transform_mul without its terms
 * that are zero (so the same values), a quarter of its arithmetic.
 */
static void rotate_z(swarmik_real T[12], swarmik_real theta, int fast)
{
    swarmik_real c, s;
    int r;
    if (fast) {
        swarmik_sincos_fast(theta, &s, &c);
    } else {
        c = r_cos(theta);
        s = r_sin(theta);
    }
    for (r = 0; r < 3; r++) {
        swarmik_real x = T[4 * r], y = T[4 * r + 1];
        T[4 * r] = x * c + y * s;
        T[4 * r + 1] = x * -s + y * c;
    }
}

static void affine_identity(swarmik_real T[12])
{
    int r;
    for (r = 0; r < 12; r++)
        T[r] = (r % 5 == 0) ? SWARMIK_R(1) : SWARMIK_R(0);
}

/*
 * The chain from the base forwards: T = B P_1 A_1 ... P_n A_n E.  Optional
 * outputs: frames[k] the transform after joint k (frames[0] = B, frames[n]
 * the end effector, with E); axis[i] and point[i] joint i's motion axis and
 * a point on it, in the base frame.  Identity B, P_i, E are skipped, so a
 * plain robot runs the paper's products exactly.  fast: the fast sine and
 * cosine (fasttrig.h) instead of libm's.
 */
static void walk(const swarmik_robot *robot, const swarmik_real q[], int fast, swarmik_real T[12],
                 swarmik_real frames[][12], swarmik_real axis[][3], swarmik_real point[][3])
{
    swarmik_real A[12];
    int i, r;
    if (robot->has_base) /* I B: B itself */
        for (r = 0; r < 12; r++)
            T[r] = robot->base[r];
    else
        affine_identity(T);
    if (frames != NULL)
        for (r = 0; r < 12; r++)
            frames[0][r] = T[r];
    for (i = 0; i < robot->n; i++) {
        if (robot->kind[i] & SWARMIK_JOINT_PRE)
            swarmik_transform_mul(T, T, robot->pre[i]);
        if (axis != NULL)
            joint_axis(robot, i, T, axis[i], point[i]);
        if (bare_rz(robot, i)) {
            rotate_z(T, q[i] + robot->joint[i].theta_offset, fast);
        } else {
            joint_transform(robot, i, q[i], fast, A);
            swarmik_transform_mul(T, T, A);
        }
        if (i == robot->n - 1 && robot->has_tool)
            swarmik_transform_mul(T, T, robot->tool);
        if (frames != NULL)
            for (r = 0; r < 12; r++)
                frames[i + 1][r] = T[r];
    }
}

void swarmik_fk_pose(const swarmik_robot *robot, const swarmik_real q[], swarmik_real pose[16])
{
    swarmik_real T[12];
    int i;
    walk(robot, q, 0, T, NULL, NULL, NULL);
    for (i = 0; i < 12; i++)
        pose[i] = T[i];
    pose[12] = 0;
    pose[13] = 0;
    pose[14] = 0;
    pose[15] = 1;
}

void swarmik_fk_frame_poses(const swarmik_robot *robot, const swarmik_real q[], swarmik_real frames[][12])
{
    swarmik_real T[12];
    walk(robot, q, 0, T, frames, NULL, NULL);
}

void swarmik_fk_frames(const swarmik_robot *robot, const swarmik_real q[], swarmik_real origin[][3])
{
    swarmik_real F[SWARMIK_MAX_JOINTS + 1][12];
    int i;
    swarmik_fk_frame_poses(robot, q, F);
    for (i = 0; i <= robot->n; i++) {
        origin[i][0] = F[i][3];
        origin[i][1] = F[i][7];
        origin[i][2] = F[i][11];
    }
}

void swarmik_fk_axes(const swarmik_robot *robot, const swarmik_real q[], swarmik_real pose[12],
                     swarmik_real axis[][3], swarmik_real point[][3])
{
    walk(robot, q, 0, pose, NULL, axis, point);
}

void swarmik_fk_axes_fast(const swarmik_robot *robot, const swarmik_real q[], swarmik_real pose[12],
                          swarmik_real axis[][3], swarmik_real point[][3])
{
    walk(robot, q, 1, pose, NULL, axis, point);
}

swarmik_real swarmik_distance(const swarmik_real a[3], const swarmik_real b[3])
{
    swarmik_real dx = a[0] - b[0], dy = a[1] - b[1], dz = a[2] - b[2];
    return r_sqrt(dx * dx + dy * dy + dz * dz);
}
