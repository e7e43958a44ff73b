/* refine_fold.c - LM's FK pass on a chain with fixed frames, folded (refine_fold.h). */
#include <stddef.h>
#include "refine_fold.h"
#include "rmath.h"
#include "fasttrig.h"

static const swarmik_real identity[12] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0};

static void set_identity(swarmik_real X[12])
{
    int r;
    for (r = 0; r < 12; r++)
        X[r] = identity[r];
}

/* X <- X P_i Rx(alpha) Tx(a): what comes between the previous joint and joint i's rotation. */
static void before_rotation(const swarmik_robot *robot, int i, swarmik_real X[12])
{
    if (robot->kind[i] & SWARMIK_JOINT_PRE)
        swarmik_transform_mul(X, X, robot->pre[i]);
    if (robot->kind[i] & SWARMIK_JOINT_MODIFIED) {
        swarmik_real M[12];
        set_identity(M);
        M[3] = robot->joint[i].a;
        M[5] = robot->cos_alpha[i];
        M[6] = -robot->sin_alpha[i];
        M[9] = robot->sin_alpha[i];
        M[10] = robot->cos_alpha[i];
        swarmik_transform_mul(X, X, M);
    }
}

/*
 * X <- the fixed part after joint i's rotation: Tz(d) Tx(a) Rx(alpha), or
 * Tz(d) (modified DH).  0 when that is the identity (a URDF joint's).
 */
static int after_rotation(const swarmik_robot *robot, int i, swarmik_real X[12])
{
    set_identity(X);
    if (robot->joint[i].d == 0 && (robot->kind[i] & SWARMIK_JOINT_MODIFIED ||
                                   (robot->joint[i].a == 0 && robot->sin_alpha[i] == 0 &&
                                    robot->cos_alpha[i] == 1)))
        return 0;
    X[11] = robot->joint[i].d;
    if (!(robot->kind[i] & SWARMIK_JOINT_MODIFIED)) {
        X[3] = robot->joint[i].a;
        X[5] = robot->cos_alpha[i];
        X[6] = -robot->sin_alpha[i];
        X[9] = robot->sin_alpha[i];
        X[10] = robot->cos_alpha[i];
    }
    return 1;
}

static void set_link(swarmik_fold_link *g, const swarmik_real X[12])
{
    int r, k;
    for (r = 0; r < 3; r++) {
        g->t[r] = X[4 * r + 3];
        for (k = 0; k < 3; k++)
            g->r[3 * r + k] = X[4 * r + k];
    }
}

void swarmik_fold_build(swarmik_fold *f, const swarmik_robot *robot)
{
    swarmik_real X[12];
    int i, r;
    f->n = 0;
    for (i = 0; i < robot->n; i++)
        if (robot->kind[i] & SWARMIK_JOINT_PRISMATIC)
            return;
    for (r = 0; r < 12; r++)
        X[r] = robot->has_base ? robot->base[r] : identity[r];
    before_rotation(robot, 0, X);
    for (r = 0; r < 12; r++)
        f->g0[r] = X[r];
    for (i = 0; i < robot->n; i++) {
        int fixed = after_rotation(robot, i, X), last = i + 1 == robot->n;
        const swarmik_real *next = NULL; /* the one factor after the rotation, if it is one */
        if (!last && (robot->kind[i + 1] & (SWARMIK_JOINT_PRE | SWARMIK_JOINT_MODIFIED)) == SWARMIK_JOINT_PRE)
            next = robot->pre[i + 1];
        else if (last && robot->has_tool)
            next = robot->tool;
        if (!fixed && next != NULL) {
            set_link(&f->g[i], next); /* I P: P itself, without the product */
            continue;
        }
        if (i + 1 < robot->n)
            before_rotation(robot, i + 1, X);
        else if (robot->has_tool)
            swarmik_transform_mul(X, X, robot->tool);
        set_link(&f->g[i], X);
    }
    f->n = robot->n;
}

/*
 * The frame is kept in scalars (x, y, z axes and origin o, each a column),
 * so that the stores to axis[] and point[] do not make the compiler reload
 * it.  Joint i: its axis and point are z and o; the rotation turns x and y
 * (to u and w); G_i moves o by its translation in the turned frame and
 * maps the axes.
 */
void swarmik_fold_pass(const swarmik_fold *f, const swarmik_robot *robot, const swarmik_real q[],
                       int full, swarmik_real T[12], swarmik_real axis[][3], swarmik_real point[][3])
{
    const swarmik_real *g0 = f->g0;
    swarmik_real x0 = g0[0], x1 = g0[4], x2 = g0[8], y0 = g0[1], y1 = g0[5], y2 = g0[9];
    swarmik_real z0 = g0[2], z1 = g0[6], z2 = g0[10], o0 = g0[3], o1 = g0[7], o2 = g0[11];
    int i;
    for (i = 0; i < f->n; i++) {
        const swarmik_real *R = f->g[i].r, *t = f->g[i].t;
        swarmik_real c, s, u0, u1, u2, w0, w1, w2, a, b, e;
        swarmik_sincos_fast(q[i] + robot->joint[i].theta_offset, &s, &c);
        axis[i][0] = z0;
        axis[i][1] = z1;
        axis[i][2] = z2;
        point[i][0] = o0;
        point[i][1] = o1;
        point[i][2] = o2;
        u0 = c * x0 + s * y0;
        u1 = c * x1 + s * y1;
        u2 = c * x2 + s * y2;
        w0 = c * y0 - s * x0;
        w1 = c * y1 - s * x1;
        w2 = c * y2 - s * x2;
        a = t[0];
        b = t[1];
        e = t[2];
        o0 += a * u0 + b * w0 + e * z0;
        o1 += a * u1 + b * w1 + e * z1;
        o2 += a * u2 + b * w2 + e * z2;
        if (i == f->n - 1 && !full)
            break; /* the end point is all a position pass needs */
        a = R[0];
        b = R[3];
        e = R[6];
        x0 = a * u0 + b * w0 + e * z0;
        x1 = a * u1 + b * w1 + e * z1;
        x2 = a * u2 + b * w2 + e * z2;
        a = R[1];
        b = R[4];
        e = R[7];
        y0 = a * u0 + b * w0 + e * z0;
        y1 = a * u1 + b * w1 + e * z1;
        y2 = a * u2 + b * w2 + e * z2;
        a = R[2];
        b = R[5];
        e = R[8];
        z0 = a * u0 + b * w0 + e * z0;
        z1 = a * u1 + b * w1 + e * z1;
        z2 = a * u2 + b * w2 + e * z2;
    }
    T[3] = o0;
    T[7] = o1;
    T[11] = o2;
    if (full) {
        T[0] = x0;
        T[4] = x1;
        T[8] = x2;
        T[1] = y0;
        T[5] = y1;
        T[9] = y2;
        T[2] = z0;
        T[6] = z1;
        T[10] = z2;
    }
}
