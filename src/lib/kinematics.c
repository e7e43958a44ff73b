/* kinematics.c - forward kinematics in the standard DH convention (Eq. 1-3). */
#include "swarmik/kinematics.h"
#include "rmath.h"

/*
 * Position only: carry the end point back to the base one joint at a time,
 * p <- Rz(theta) (Rx(alpha) p + (a, 0, d)), which needs no 4x4 products.
 */
void swarmik_fk_position(const swarmik_robot *robot, const swarmik_real q[], swarmik_real p[3])
{
    swarmik_real x = 0, y = 0, z = 0;
    int i;
    for (i = robot->n - 1; i >= 0; i--) {
        const swarmik_dh *j = &robot->joint[i];
        swarmik_real th = q[i] + j->theta_offset;
        swarmik_real c = r_cos(th), s = r_sin(th);
        swarmik_real ca = robot->cos_alpha[i], sa = robot->sin_alpha[i];
        swarmik_real ux = x + j->a;
        swarmik_real uy = ca * y - sa * z;
        swarmik_real uz = sa * y + ca * z + j->d;
        x = c * ux - s * uy;
        y = s * ux + c * uy;
        z = uz;
    }
    p[0] = x;
    p[1] = y;
    p[2] = z;
}

/* The top three rows of joint i's transform, Eq. 1. */
static void joint_transform(const swarmik_robot *robot, int i, swarmik_real qi, swarmik_real A[12])
{
    const swarmik_dh *j = &robot->joint[i];
    swarmik_real th = qi + j->theta_offset;
    swarmik_real c = r_cos(th), s = r_sin(th);
    swarmik_real ca = robot->cos_alpha[i], sa = robot->sin_alpha[i];
    A[0] = c;  A[1] = -s * ca; A[2] = s * sa;   A[3] = j->a * c;
    A[4] = s;  A[5] = c * ca;  A[6] = -c * sa;  A[7] = j->a * s;
    A[8] = 0;  A[9] = sa;      A[10] = ca;      A[11] = j->d;
}

/* T <- T * A for affine 3x4 matrices (the last row 0 0 0 1 implied). */
static void affine_mul(swarmik_real T[12], const swarmik_real A[12])
{
    swarmik_real R[12];
    int r, c;
    for (r = 0; r < 3; r++) {
        const swarmik_real *t = &T[4 * r];
        for (c = 0; c < 4; c++)
            R[4 * r + c] = t[0] * A[c] + t[1] * A[4 + c] + t[2] * A[8 + c];
        R[4 * r + 3] += t[3];
    }
    for (r = 0; r < 12; r++)
        T[r] = R[r];
}

static void affine_identity(swarmik_real T[12])
{
    int r;
    for (r = 0; r < 12; r++)
        T[r] = (r % 5 == 0) ? SWARMIK_R(1) : SWARMIK_R(0);
}

void swarmik_fk_pose(const swarmik_robot *robot, const swarmik_real q[], swarmik_real pose[16])
{
    swarmik_real T[12], A[12];
    int i;
    affine_identity(T);
    for (i = 0; i < robot->n; i++) {
        joint_transform(robot, i, q[i], A);
        affine_mul(T, A);
    }
    for (i = 0; i < 12; i++)
        pose[i] = T[i];
    pose[12] = 0;
    pose[13] = 0;
    pose[14] = 0;
    pose[15] = 1;
}

void swarmik_fk_frames(const swarmik_robot *robot, const swarmik_real q[], swarmik_real origin[][3])
{
    swarmik_real T[12], A[12];
    int i;
    affine_identity(T);
    origin[0][0] = origin[0][1] = origin[0][2] = 0;
    for (i = 0; i < robot->n; i++) {
        joint_transform(robot, i, q[i], A);
        affine_mul(T, A);
        origin[i + 1][0] = T[3];
        origin[i + 1][1] = T[7];
        origin[i + 1][2] = T[11];
    }
}

swarmik_real swarmik_distance(const swarmik_real a[3], const swarmik_real b[3])
{
    swarmik_real dx = a[0] - b[0], dy = a[1] - b[1], dz = a[2] - b[2];
    return r_sqrt(dx * dx + dy * dy + dz * dz);
}
