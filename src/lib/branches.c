/* branches.c - every branch of a 6R arm's pose from one answer, exactly (branches.h). */
#include "branches.h"
#include "swarmik/kinematics.h"
#include "rmath.h"

/* Directions: |sin| below this is parallel, |cos| below it square. */
#define ANGLE_TOL SWARMIK_R(1e-6)
/* Lengths (m): lines nearer than this meet; the singular cases' margin. */
#ifdef SWARMIK_REAL_FLOAT
#define LEN_TOL SWARMIK_R(1e-4)
#else
#define LEN_TOL SWARMIK_R(1e-8)
#endif

static swarmik_real dot(const swarmik_real a[3], const swarmik_real b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

static void cross(const swarmik_real a[3], const swarmik_real b[3], swarmik_real c[3])
{
    c[0] = a[1] * b[2] - a[2] * b[1];
    c[1] = a[2] * b[0] - a[0] * b[2];
    c[2] = a[0] * b[1] - a[1] * b[0];
}

/* v less its component along unit a, into out; its length. */
static swarmik_real square_to(const swarmik_real v[3], const swarmik_real a[3], swarmik_real out[3])
{
    swarmik_real t = dot(v, a);
    int i;
    for (i = 0; i < 3; i++)
        out[i] = v[i] - t * a[i];
    return r_sqrt(dot(out, out));
}

/* The angle that turns u onto v about unit axis a (both square to a, any length). */
static swarmik_real turn(const swarmik_real u[3], const swarmik_real v[3], const swarmik_real a[3])
{
    swarmik_real c[3];
    cross(u, v, c);
    return r_atan2(dot(c, a), dot(u, v));
}

/* v turned by angle t about unit axis a (Rodrigues), into out. */
static void rotate(const swarmik_real v[3], const swarmik_real a[3], swarmik_real t,
                   swarmik_real out[3])
{
    swarmik_real c = r_cos(t), s = r_sin(t), k = dot(a, v) * (1 - c), x[3];
    int i;
    cross(a, v, x);
    for (i = 0; i < 3; i++)
        out[i] = v[i] * c + x[i] * s + a[i] * k;
}

static int parallel(const swarmik_real a[3], const swarmik_real b[3])
{
    swarmik_real c[3];
    cross(a, b, c);
    return dot(c, c) < ANGLE_TOL * ANGLE_TOL;
}

/*
 * The point of line (p, a) nearest line (r, b) (unit directions, not
 * parallel) into x; 1 when the lines meet there.
 */
static int meet(const swarmik_real p[3], const swarmik_real a[3], const swarmik_real r[3],
                const swarmik_real b[3], swarmik_real x[3])
{
    swarmik_real w[3], c = dot(a, b), s, t, d[3];
    int i;
    for (i = 0; i < 3; i++)
        w[i] = p[i] - r[i];
    s = (c * dot(w, b) - dot(w, a)) / (1 - c * c);
    t = dot(w, b) + s * c;
    for (i = 0; i < 3; i++) {
        x[i] = p[i] + s * a[i];
        d[i] = x[i] - (r[i] + t * b[i]);
    }
    return dot(d, d) < LEN_TOL * LEN_TOL;
}

int swarmik_branch_class(const swarmik_robot *robot)
{
    swarmik_real q[SWARMIK_MAX_JOINTS], pose[12], ax[SWARMIK_MAX_JOINTS][3],
        pt[SWARMIK_MAX_JOINTS][3], x[3], y[3], d[3];
    int j;
    if (robot->n != 6)
        return 0;
    for (j = 0; j < 6; j++) {
        if (robot->kind[j] & SWARMIK_JOINT_PRISMATIC)
            return 0;
        q[j] = 0;
    }
    swarmik_fk_axes(robot, q, pose, ax, pt);
    if (!parallel(ax[1], ax[2]) || parallel(ax[0], ax[1]) || parallel(ax[3], ax[4]) ||
        parallel(ax[4], ax[5]) || r_fabs(dot(ax[3], ax[4])) > ANGLE_TOL ||
        r_fabs(dot(ax[4], ax[5])) > ANGLE_TOL)
        return 0;
    if (!meet(pt[4], ax[4], pt[5], ax[5], x) || !meet(pt[3], ax[3], pt[4], ax[4], y))
        return 0;
    for (j = 0; j < 3; j++)
        d[j] = x[j] - y[j];
    return parallel(ax[2], ax[3]) || dot(d, d) < LEN_TOL * LEN_TOL;
}

/* The FK pass the steps read: the tool's transform, each joint's axis and a point on it. */
typedef struct frame {
    swarmik_real pose[12], ax[SWARMIK_MAX_JOINTS][3], pt[SWARMIK_MAX_JOINTS][3];
} frame;

static void pass(const swarmik_robot *robot, const swarmik_real q[], frame *f, long *passes)
{
    swarmik_fk_axes(robot, q, f->pose, f->ax, f->pt);
    ++*passes;
}

/*
 * The shoulder's other side: joint 1 turned so that axis 2's component
 * along the point x (where axes 5 and 6 meet, fixed by the pose) is kept:
 * axis 2's part square to axis 1 reflected across x's (seen from axis 1).
 * 0 when x lies on axis 1 (every angle serves: singular).
 */
static int shoulder(const frame *f, const swarmik_real x[3], swarmik_real q[])
{
    swarmik_real v[3], c[3], a[3], r[3], t;
    int i;
    for (i = 0; i < 3; i++)
        v[i] = x[i] - f->pt[0][i];
    if (square_to(v, f->ax[0], c) < LEN_TOL || square_to(f->ax[1], f->ax[0], a) < ANGLE_TOL)
        return 0;
    t = 2 * dot(a, c) / dot(c, c);
    for (i = 0; i < 3; i++)
        r[i] = t * c[i] - a[i];
    q[0] += turn(a, r, f->ax[0]);
    return 1;
}

/*
 * Joints 2 and 3 (parallel axes a) moving the point y (on axis 4, where
 * axis 5 meets it) onto target: in the plane square to a, the elbow on side
 * e (+1 or -1) of the two circles' intersections.  1 done, 0 out of reach,
 * -1 the arm straight or folded onto axis 2 (no unique elbow).
 */
static int elbow(const frame *f, const swarmik_real y[3], const swarmik_real target[3], int e,
                 swarmik_real q[])
{
    const swarmik_real *a = f->ax[1];
    swarmik_real v[3], e1[3], e2[3], dv[3], n[3], p[3], w[3], r1, r2, d, x, h2, t1;
    int i;
    for (i = 0; i < 3; i++)
        v[i] = f->pt[2][i] - f->pt[1][i];
    r1 = square_to(v, a, e1);
    for (i = 0; i < 3; i++)
        v[i] = y[i] - f->pt[2][i];
    r2 = square_to(v, a, e2);
    for (i = 0; i < 3; i++)
        v[i] = target[i] - f->pt[1][i];
    d = square_to(v, a, dv);
    if (d < LEN_TOL || r1 < LEN_TOL || r2 < LEN_TOL)
        return -1;
    x = (d * d + r1 * r1 - r2 * r2) / (2 * d);
    h2 = r1 * r1 - x * x;
    if (h2 < -LEN_TOL * (r1 + r2))
        return 0;
    if (h2 < LEN_TOL * (r1 + r2))
        return -1;
    cross(a, dv, n);
    for (i = 0; i < 3; i++) {
        p[i] = (x * dv[i] + (swarmik_real)e * r_sqrt(h2) * n[i]) / d; /* the new e1 */
        w[i] = dv[i] - p[i];                                         /* the new e2 */
    }
    t1 = turn(e1, p, a);
    q[1] += t1;
    /* joint 3 turns about its own axis: a or -a */
    q[2] += (turn(e2, w, a) - t1) * (dot(f->ax[2], a) > 0 ? SWARMIK_R(1) : SWARMIK_R(-1));
    return 1;
}

/* The angle of the rotation m (3 x 3, row-major) about unit axis a, its axis. */
static swarmik_real angle_about(const swarmik_real m[9], const swarmik_real a[3])
{
    swarmik_real v[3];
    v[0] = m[7] - m[5];
    v[1] = m[2] - m[6];
    v[2] = m[3] - m[1];
    return r_atan2(dot(v, a) / 2, (m[0] + m[4] + m[8] - 1) / 2);
}

/*
 * Joints 4, 5 and 6: axis 5 onto w5 (square to axes 4 and 6), axis 6 onto
 * t, then the tool about t onto the orientation rt (3 x 3, row-major).
 */
static void wrist(const swarmik_robot *robot, frame *f, const swarmik_real w5[3],
                  const swarmik_real t[3], const swarmik_real rt[9], swarmik_real q[],
                  long *passes)
{
    swarmik_real a, b, r[3], e[9];
    int i, k;
    a = turn(f->ax[4], w5, f->ax[3]);
    q[3] += a;
    rotate(f->ax[5], f->ax[3], a, r);
    b = turn(r, t, w5);
    q[4] += b;
    pass(robot, q, f, passes);
    for (i = 0; i < 3; i++) /* e = rt R^T: the turn left, about t */
        for (k = 0; k < 3; k++)
            e[3 * i + k] = rt[3 * i] * f->pose[4 * k] + rt[3 * i + 1] * f->pose[4 * k + 1] +
                           rt[3 * i + 2] * f->pose[4 * k + 2];
    q[5] += angle_about(e, t);
}

/* Axis 5's direction for axis 4 as f has it and axis 6 along t: square to both, on
 * branch b's wrist side; 0 when axes 4 and 6 are parallel (singular). */
static int wrist_axis(const frame *f, const swarmik_real t[3], int b, swarmik_real w5[3])
{
    swarmik_real len;
    int i;
    cross(f->ax[3], t, w5);
    len = r_sqrt(dot(w5, w5));
    if (len < ANGLE_TOL)
        return 0;
    for (i = 0; i < 3; i++)
        w5[i] *= ((b & 4) != 0 ? SWARMIK_R(-1) : SWARMIK_R(1)) / len;
    return 1;
}

int swarmik_branch_map(const swarmik_robot *robot, const swarmik_real q[], int b,
                       swarmik_real out[], long *passes)
{
    frame f;
    swarmik_real x[3], y[3], target[3], t[3], rt[9], w5[3], off;
    int i, k, st;
    for (i = 0; i < 6; i++)
        out[i] = q[i];
    pass(robot, q, &f, passes);
    /* what the pose fixes: axis 6's direction t, the tool's orientation, the point x on
     * axis 6 where axis 5 meets it; and the chain's offset from y (on axis 4) to x */
    for (i = 0; i < 3; i++) {
        t[i] = f.ax[5][i];
        for (k = 0; k < 3; k++)
            rt[3 * i + k] = f.pose[4 * i + k];
    }
    (void)meet(f.pt[4], f.ax[4], f.pt[5], f.ax[5], x);
    (void)meet(f.pt[3], f.ax[3], f.pt[4], f.ax[4], y);
    for (i = 0; i < 3; i++)
        y[i] = x[i] - y[i];
    off = dot(y, f.ax[4]);
    if ((b & 1) != 0) {
        if (!shoulder(&f, x, out))
            return -1;
        pass(robot, out, &f, passes);
    }
    /* axis 5 square to axes 4 and 6, on the wrist's side: where the elbow leaves axis 4
     * (along axis 2 when off is not 0: the same before and after; through x else) */
    if (!wrist_axis(&f, t, b, w5))
        return -1;
    for (i = 0; i < 3; i++)
        target[i] = x[i] - off * w5[i];
    (void)meet(f.pt[3], f.ax[3], f.pt[4], f.ax[4], y);
    st = elbow(&f, y, target, (b & 2) != 0 ? -1 : 1, out);
    if (st != 1)
        return st;
    pass(robot, out, &f, passes);
    if (!wrist_axis(&f, t, b, w5))
        return -1;
    wrist(robot, &f, w5, t, rt, out, passes);
    for (i = 0; i < 6; i++) { /* the turn nearest q's: no step turned a joint by more than 2 pi */
        swarmik_real d = out[i] - q[i];
        swarmik_real w = d > 3 * R_PI    ? SWARMIK_R(2)
                         : d > R_PI      ? SWARMIK_R(1)
                         : d < -3 * R_PI ? SWARMIK_R(-2)
                         : d < -R_PI     ? SWARMIK_R(-1)
                                         : 0;
        out[i] -= 2 * R_PI * w;
    }
    return 1;
}
