/* robot.c - DH robot models, the paper's arm built in. */
#include <stddef.h>
#include "swarmik/robot.h"
#include "rmath.h"

#define DEG(x) (SWARMIK_R(x) * R_PI / SWARMIK_R(180))

/* Dereli & Koker 2019, Table 1: a, alpha, d, offset, min, max. */
static const swarmik_dh paper_table[SWARMIK_PAPER_JOINTS] = {
    {SWARMIK_R(0.0),  DEG(-90), SWARMIK_R(0.5),  SWARMIK_R(0), DEG(-180), DEG(180)},
    {SWARMIK_R(0.2),  DEG(90),  SWARMIK_R(0.0),  SWARMIK_R(0), DEG(-90),  DEG(30)},
    {SWARMIK_R(0.25), DEG(-90), SWARMIK_R(0.0),  SWARMIK_R(0), DEG(-90),  DEG(120)},
    {SWARMIK_R(0.3),  DEG(90),  SWARMIK_R(0.0),  SWARMIK_R(0), DEG(-90),  DEG(90)},
    {SWARMIK_R(0.2),  DEG(-90), SWARMIK_R(0.0),  SWARMIK_R(0), DEG(-90),  DEG(90)},
    {SWARMIK_R(0.2),  DEG(0),   SWARMIK_R(0.0),  SWARMIK_R(0), DEG(-90),  DEG(90)},
    {SWARMIK_R(0.1),  DEG(0),   SWARMIK_R(0.05), SWARMIK_R(0), DEG(-30),  DEG(90)},
};

const swarmik_dh *swarmik_paper_table(void)
{
    return paper_table;
}

swarmik_real swarmik_deg2rad(swarmik_real degrees)
{
    return degrees * (R_PI / SWARMIK_R(180));
}

swarmik_real swarmik_rad2deg(swarmik_real radians)
{
    return radians * (SWARMIK_R(180) / R_PI);
}

static swarmik_status check_row(const swarmik_dh *row)
{
    if (!r_finite(row->a) || !r_finite(row->alpha) || !r_finite(row->d) ||
        !r_finite(row->theta_offset) || !r_finite(row->qmin) || !r_finite(row->qmax) ||
        !r_finite(row->qmax - row->qmin)) /* the solvers scale by the range */
        return SWARMIK_ENOTFINITE;
    if (row->qmin > row->qmax)
        return SWARMIK_EBOUNDS;
    return SWARMIK_OK;
}

/*
 * cos/sin, exact for the multiples of 90 degrees DH tables use -- but only
 * for an angle that is exactly such a multiple as the library or a robot
 * file converts degrees (the three expressions below).  An angle merely
 * near one (90.00005 degrees, a URDF's 1.570796) is not one.
 */
void swarmik_cos_sin(swarmik_real angle, swarmik_real *c, swarmik_real *s)
{
    swarmik_real quarter = angle / (R_PI / SWARMIK_R(2));
    /* Range first: casting a real beyond LONG_MAX to long is undefined behaviour. */
    if (r_fabs(quarter) < SWARMIK_R(1000)) {
        long k = (long)(quarter < 0 ? quarter - SWARMIK_R(0.5) : quarter + SWARMIK_R(0.5));
        swarmik_real deg = (swarmik_real)(90 * k);
        if (angle == deg * R_PI / SWARMIK_R(180) || angle == deg * (R_PI / SWARMIK_R(180)) ||
            angle == (swarmik_real)k * (R_PI / SWARMIK_R(2))) {
            static const signed char cs[4][2] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
            int m = (int)(((k % 4) + 4) % 4);
            *c = (swarmik_real)cs[m][0];
            *s = (swarmik_real)cs[m][1];
            return;
        }
    }
    *c = r_cos(angle);
    *s = r_sin(angle);
}

/* How far from orthonormal a given rotation may be (robot.h). */
#ifdef SWARMIK_REAL_FLOAT
#define ROT_TOL SWARMIK_R(1e-5)
#else
#define ROT_TOL SWARMIK_R(1e-9)
#endif

static const swarmik_real identity[12] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0};

void swarmik_transform_mul(swarmik_real C[12], const swarmik_real A[12], const swarmik_real B[12])
{
    swarmik_real R[12];
    int r, c;
    for (r = 0; r < 3; r++) {
        const swarmik_real *a = &A[4 * r];
        for (c = 0; c < 4; c++)
            R[4 * r + c] = a[0] * B[c] + a[1] * B[4 + c] + a[2] * B[8 + c];
        R[4 * r + 3] += a[3];
    }
    for (r = 0; r < 12; r++)
        C[r] = R[r];
}

void swarmik_transform_rpy(swarmik_real T[12], const swarmik_real xyz[3], const swarmik_real rpy[3])
{
    swarmik_real cr, sr, cp, sp, cy, sy;
    swarmik_cos_sin(rpy[0], &cr, &sr);
    swarmik_cos_sin(rpy[1], &cp, &sp);
    swarmik_cos_sin(rpy[2], &cy, &sy);
    /* Rz(yaw) Ry(pitch) Rx(roll) written out */
    T[0] = cy * cp;  T[1] = cy * sp * sr - sy * cr;  T[2] = cy * sp * cr + sy * sr;  T[3] = xyz[0];
    T[4] = sy * cp;  T[5] = sy * sp * sr + cy * cr;  T[6] = sy * sp * cr - cy * sr;  T[7] = xyz[1];
    T[8] = -sp;      T[9] = cp * sr;                 T[10] = cp * cr;                T[11] = xyz[2];
}

void swarmik_transform_quat(const swarmik_real T[12], swarmik_real quat[4])
{
    swarmik_real m00 = T[0], m11 = T[5], m22 = T[10], tr = m00 + m11 + m22, s, x, y, z, w, len;
    if (tr >= m00 && tr >= m11 && tr >= m22) {
        s = r_sqrt(SWARMIK_R(1) + tr) * SWARMIK_R(2); /* 4w */
        w = SWARMIK_R(0.25) * s;
        x = (T[9] - T[6]) / s;
        y = (T[2] - T[8]) / s;
        z = (T[4] - T[1]) / s;
    } else if (m00 >= m11 && m00 >= m22) {
        s = r_sqrt(SWARMIK_R(1) + m00 - m11 - m22) * SWARMIK_R(2); /* 4x */
        w = (T[9] - T[6]) / s;
        x = SWARMIK_R(0.25) * s;
        y = (T[1] + T[4]) / s;
        z = (T[2] + T[8]) / s;
    } else if (m11 >= m22) {
        s = r_sqrt(SWARMIK_R(1) + m11 - m00 - m22) * SWARMIK_R(2); /* 4y */
        w = (T[2] - T[8]) / s;
        x = (T[1] + T[4]) / s;
        y = SWARMIK_R(0.25) * s;
        z = (T[6] + T[9]) / s;
    } else {
        s = r_sqrt(SWARMIK_R(1) + m22 - m00 - m11) * SWARMIK_R(2); /* 4z */
        w = (T[4] - T[1]) / s;
        x = (T[2] + T[8]) / s;
        y = (T[6] + T[9]) / s;
        z = SWARMIK_R(0.25) * s;
    }
    if (w < 0) { /* q and -q are the same rotation: the one with w >= 0 */
        x = -x;
        y = -y;
        z = -z;
        w = -w;
    }
    len = r_sqrt(x * x + y * y + z * z + w * w);
    quat[0] = x / len;
    quat[1] = y / len;
    quat[2] = z / len;
    quat[3] = w / len;
}

/* SWARMIK_OK, or why T is not a rigid transform. */
static swarmik_status check_transform(const swarmik_real T[12])
{
    const swarmik_real tol = ROT_TOL;
    int r, c;
    for (r = 0; r < 12; r++)
        if (!r_finite(T[r]))
            return SWARMIK_ENOTFINITE;
    for (r = 0; r < 3; r++)
        for (c = 0; c < 3; c++) {
            swarmik_real dot = T[4 * r] * T[4 * c] + T[4 * r + 1] * T[4 * c + 1] +
                               T[4 * r + 2] * T[4 * c + 2];
            if (!(r_fabs(dot - (r == c ? SWARMIK_R(1) : SWARMIK_R(0))) <= tol))
                return SWARMIK_EINVAL;
        }
    /* rows orthonormal: det is +-1; a reflection is not a rigid motion */
    if (!(T[0] * (T[5] * T[10] - T[6] * T[9]) - T[1] * (T[4] * T[10] - T[6] * T[8]) +
              T[2] * (T[4] * T[9] - T[5] * T[8]) > 0))
        return SWARMIK_EINVAL;
    return SWARMIK_OK;
}

static int is_identity(const swarmik_real T[12])
{
    int r;
    for (r = 0; r < 12; r++)
        if (T[r] != identity[r])
            return 0;
    return 1;
}

static void cache_reach(swarmik_robot *robot);

static void copy_transform(swarmik_real D[12], const swarmik_real S[12])
{
    int r;
    for (r = 0; r < 12; r++)
        D[r] = S[r];
}

static swarmik_status check_joint_def(const swarmik_joint_def *j)
{
    const unsigned known = SWARMIK_JOINT_PRISMATIC | SWARMIK_JOINT_MODIFIED |
                           SWARMIK_JOINT_UNLIMITED | SWARMIK_JOINT_PRE;
    swarmik_dh row = j->dh;
    swarmik_status st;
    if ((j->kind & ~known) != 0 ||
        /* a prismatic joint has a finite travel */
        ((j->kind & SWARMIK_JOINT_UNLIMITED) && (j->kind & SWARMIK_JOINT_PRISMATIC)))
        return SWARMIK_EINVAL;
    if (j->kind & SWARMIK_JOINT_UNLIMITED) {
        row.qmin = -R_PI;
        row.qmax = R_PI;
    }
    st = check_row(&row);
    if (st == SWARMIK_OK && (j->kind & SWARMIK_JOINT_PRE))
        st = check_transform(j->pre);
    return st;
}

static swarmik_status check_def(const swarmik_robot_def *def)
{
    swarmik_status st = SWARMIK_OK;
    int i;
    if (def->n < 1)
        return SWARMIK_EINVAL;
    if (def->n > SWARMIK_MAX_JOINTS)
        return SWARMIK_ETOOBIG;
    for (i = 0; i < def->n && st == SWARMIK_OK; i++)
        st = check_joint_def(&def->joint[i]);
    if (st == SWARMIK_OK && def->has_base)
        st = check_transform(def->base);
    if (st == SWARMIK_OK && def->has_tool)
        st = check_transform(def->tool);
    return st;
}

/* Joint i from a checked row and kind (PRE set only with a non-identity pre). */
static void set_joint(swarmik_robot *robot, int i, const swarmik_dh *row, unsigned kind,
                      const swarmik_real pre[12])
{
    robot->joint[i] = *row;
    if (kind & SWARMIK_JOINT_UNLIMITED) {
        robot->joint[i].qmin = -R_PI;
        robot->joint[i].qmax = R_PI;
    }
    robot->kind[i] = kind;
    copy_transform(robot->pre[i], (kind & SWARMIK_JOINT_PRE) ? pre : identity);
    swarmik_cos_sin(row->alpha, &robot->cos_alpha[i], &robot->sin_alpha[i]);
    swarmik_cos_sin(row->theta_offset, &robot->cos_theta[i], &robot->sin_theta[i]);
    if (kind & (SWARMIK_JOINT_PRISMATIC | SWARMIK_JOINT_MODIFIED | SWARMIK_JOINT_PRE))
        robot->general = 1;
}

swarmik_status swarmik_robot_build(swarmik_robot *robot, const swarmik_robot_def *def)
{
    swarmik_status st;
    int i;
    if (robot == NULL)
        return SWARMIK_EINVAL;
    robot->n = 0;
    if (def == NULL)
        return SWARMIK_EINVAL;
    st = check_def(def);
    if (st != SWARMIK_OK)
        return st;
    robot->has_base = def->has_base && !is_identity(def->base);
    robot->has_tool = def->has_tool && !is_identity(def->tool);
    robot->general = robot->has_base || robot->has_tool;
    copy_transform(robot->base, robot->has_base ? def->base : identity);
    copy_transform(robot->tool, robot->has_tool ? def->tool : identity);
    for (i = 0; i < def->n; i++) {
        const swarmik_joint_def *j = &def->joint[i];
        unsigned kind = j->kind;
        if ((kind & SWARMIK_JOINT_PRE) && is_identity(j->pre))
            kind &= ~SWARMIK_JOINT_PRE;
        set_joint(robot, i, &j->dh, kind, j->pre);
    }
    robot->n = def->n;
    cache_reach(robot);
    return SWARMIK_OK;
}

swarmik_status swarmik_robot_init(swarmik_robot *robot, int n, const swarmik_dh table[])
{
    int i;
    if (robot == NULL)
        return SWARMIK_EINVAL;
    robot->n = 0;
    if (table == NULL || n < 1)
        return SWARMIK_EINVAL;
    if (n > SWARMIK_MAX_JOINTS)
        return SWARMIK_ETOOBIG;
    for (i = 0; i < n; i++) {
        swarmik_status st = check_row(&table[i]);
        if (st != SWARMIK_OK)
            return st;
    }
    robot->general = robot->has_base = robot->has_tool = 0;
    copy_transform(robot->base, identity);
    copy_transform(robot->tool, identity);
    for (i = 0; i < n; i++)
        set_joint(robot, i, &table[i], 0, identity);
    robot->n = n;
    cache_reach(robot);
    return SWARMIK_OK;
}

void swarmik_robot_paper(swarmik_robot *robot)
{
    (void)swarmik_robot_init(robot, SWARMIK_PAPER_JOINTS, paper_table);
}

int swarmik_robot_within_limits(const swarmik_robot *robot, const swarmik_real q[])
{
    int i;
    for (i = 0; i < robot->n; i++)
        if (!(q[i] >= robot->joint[i].qmin && q[i] <= robot->joint[i].qmax))
            return 0;
    return 1;
}

static swarmik_real norm3(swarmik_real x, swarmik_real y, swarmik_real z)
{
    return r_sqrt(x * x + y * y + z * z);
}

/* p <- T p for a rigid transform T (12 reals, robot.h). */
static void transform_point(const swarmik_real T[12], swarmik_real p[3])
{
    swarmik_real x = p[0], y = p[1], z = p[2];
    p[0] = T[0] * x + T[1] * y + T[2] * z + T[3];
    p[1] = T[4] * x + T[5] * y + T[6] * z + T[7];
    p[2] = T[8] * x + T[9] * y + T[10] * z + T[11];
}

/* The largest translation joint i's own A_i makes: sqrt(a^2 + d^2), a prismatic d at its longest. */
static swarmik_real joint_length(const swarmik_robot *robot, int i)
{
    const swarmik_dh *j = &robot->joint[i];
    swarmik_real d = r_fabs(j->d);
    if (robot->kind[i] & SWARMIK_JOINT_PRISMATIC) {
        swarmik_real lo = r_fabs(j->d + j->qmin), hi = r_fabs(j->d + j->qmax);
        d = lo > hi ? lo : hi;
    }
    return r_sqrt(j->a * j->a + d * d);
}

/*
 * The general bound of swarmik_robot_reach.  B and P_1 are fixed, so the
 * center is where they put joint 1's frame; when joint 1 is revolute, the
 * fixed translation t between its rotation and joint 2 (its own a, d, and
 * P_2's) keeps its component along the rotation axis: that moves the
 * center, and only the rest of t counts.  Every later rigid step moves the
 * end point by at most its translation (rotations keep lengths).
 */
static void general_reach(const swarmik_robot *robot, swarmik_real center[3], swarmik_real *radius)
{
    const swarmik_dh *j0 = &robot->joint[0];
    swarmik_real c[3] = {0, 0, 0}, t[3] = {0, 0, 0}, fixed = 0;
    swarmik_real r = norm3(robot->tool[3], robot->tool[7], robot->tool[11]);
    int i, first = 0, modified = (robot->kind[0] & SWARMIK_JOINT_MODIFIED) != 0;
    if (!(robot->kind[0] & SWARMIK_JOINT_PRISMATIC)) {
        if (robot->n > 1 && (robot->kind[1] & SWARMIK_JOINT_PRE)) {
            t[0] = robot->pre[1][3];
            t[1] = robot->pre[1][7];
            t[2] = robot->pre[1][11];
        }
        if (modified) { /* Rx(alpha) Tx(a) are before Rz(theta): into the center; Tz(d) after it */
            t[2] += j0->d;
        } else { /* Rz(theta) Tz(d) Tx(a) Rx(alpha) P_2: t = (a, 0, d) + Rx(alpha) t_P2 */
            swarmik_real ty = robot->cos_alpha[0] * t[1] - robot->sin_alpha[0] * t[2];
            swarmik_real tz = robot->sin_alpha[0] * t[1] + robot->cos_alpha[0] * t[2];
            t[0] += j0->a;
            t[1] = ty;
            t[2] = tz + j0->d;
        }
        c[2] = t[2];
        fixed = r_fabs(t[2]);
        r += r_sqrt(t[0] * t[0] + t[1] * t[1]);
        if (modified) { /* c <- Rx(alpha) (c + (a, 0, 0)) */
            fixed += r_fabs(j0->a);
            c[0] = j0->a;
            c[1] = -robot->sin_alpha[0] * t[2];
            c[2] = robot->cos_alpha[0] * t[2];
        }
        first = 1;
    } else {
        r += joint_length(robot, 0);
    }
    for (i = first; i < robot->n; i++) {
        if (i > 0)
            r += joint_length(robot, i);
        if (i > first && (robot->kind[i] & SWARMIK_JOINT_PRE))
            r += norm3(robot->pre[i][3], robot->pre[i][7], robot->pre[i][11]);
    }
    if (robot->kind[0] & SWARMIK_JOINT_PRE) {
        fixed += norm3(robot->pre[0][3], robot->pre[0][7], robot->pre[0][11]);
        transform_point(robot->pre[0], c);
    }
    if (robot->has_base) {
        fixed += norm3(robot->base[3], robot->base[7], robot->base[11]);
        transform_point(robot->base, c);
    }
    center[0] = c[0];
    center[1] = c[1];
    center[2] = c[2];
    /* 2n + 1 terms, each within a few ulps, and each of the n + 2 rotations may
     * stretch a length by up to ROT_TOL (what swarmik_robot_build accepts); the
     * center's own rounding and stretch, from the lengths it was made of */
    *radius = r * (SWARMIK_R(1) + SWARMIK_R(8 * robot->n + 8) * SWARMIK_REAL_EPSILON +
                   SWARMIK_R(robot->n + 2) * ROT_TOL) +
              fixed * (SWARMIK_R(16) * SWARMIK_REAL_EPSILON + SWARMIK_R(4) * ROT_TOL);
}

static void compute_reach(const swarmik_robot *robot, swarmik_real center[3], swarmik_real *radius)
{
    swarmik_real r = r_fabs(robot->joint[0].a);
    int i;
    if (robot->general) {
        general_reach(robot, center, radius);
        return;
    }
    for (i = 1; i < robot->n; i++) {
        swarmik_real a = robot->joint[i].a, d = robot->joint[i].d;
        r += r_sqrt(a * a + d * d);
    }
    center[0] = 0;
    center[1] = 0;
    center[2] = robot->joint[0].d;
    /* Each of the n roundings above is within half an ulp: outwards by n + 1 ulps. */
    *radius = r * (SWARMIK_R(1) + SWARMIK_R(robot->n + 1) * SWARMIK_REAL_EPSILON);
}

/* Computed once by the constructors: every solved row's verdict reads it
 * (six square roots for the paper's arm, more for a URDF chain). */
static void cache_reach(swarmik_robot *robot)
{
    compute_reach(robot, robot->reach_center, &robot->reach_radius);
}

void swarmik_robot_reach(const swarmik_robot *robot, swarmik_real center[3], swarmik_real *radius)
{
    int i;
    for (i = 0; i < 3; i++)
        center[i] = robot->reach_center[i];
    *radius = robot->reach_radius;
}

int swarmik_robot_beyond_reach(const swarmik_robot *robot, const swarmik_real p[3])
{
    swarmik_real dx = p[0] - robot->reach_center[0], dy = p[1] - robot->reach_center[1];
    swarmik_real dz = p[2] - robot->reach_center[2], r = robot->reach_radius;
    return dx * dx + dy * dy + dz * dz > r * r;
}
