/* rotation.c - orientation errors of pose targets (rotation.h). */
#include <stddef.h>
#include "rotation.h"
#include "rmath.h"

void swarmik_quat_rotation(const swarmik_real q[4], swarmik_real R[9])
{
    swarmik_real x = q[0], y = q[1], z = q[2], w = q[3];
    R[0] = 1 - 2 * (y * y + z * z);
    R[1] = 2 * (x * y - z * w);
    R[2] = 2 * (x * z + y * w);
    R[3] = 2 * (x * y + z * w);
    R[4] = 1 - 2 * (x * x + z * z);
    R[5] = 2 * (y * z - x * w);
    R[6] = 2 * (x * z - y * w);
    R[7] = 2 * (y * z + x * w);
    R[8] = 1 - 2 * (x * x + y * y);
}

static swarmik_real norm3(const swarmik_real v[3])
{
    return r_sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
}

/* The axis of a rotation E by an angle near pi, from (E + I) / 2 = a a^T; sign of v. */
static void axis_near_pi(const swarmik_real E[3][3], const swarmik_real v[3], swarmik_real a[3])
{
    swarmik_real B[3][3], len, dot;
    int i, j, k = 0;
    for (i = 0; i < 3; i++)
        for (j = 0; j < 3; j++)
            B[i][j] = (E[i][j] + E[j][i]) / 4 + (i == j ? SWARMIK_R(0.5) : SWARMIK_R(0));
    for (i = 1; i < 3; i++)
        if (B[i][i] > B[k][k])
            k = i;
    a[k] = r_sqrt(B[k][k] > 0 ? B[k][k] : 0);
    for (j = 0; j < 3; j++)
        if (j != k)
            a[j] = a[k] > 0 ? B[j][k] / a[k] : 0;
    len = norm3(a);
    dot = a[0] * v[0] + a[1] * v[1] + a[2] * v[2];
    for (j = 0; j < 3; j++)
        a[j] = len > 0 ? (dot < 0 ? -a[j] : a[j]) / len : (j == 2 ? SWARMIK_R(1) : SWARMIK_R(0));
}

swarmik_real swarmik_rotation_error(const swarmik_real R[9], const swarmik_real T[12], swarmik_real w[3])
{
    swarmik_real E[3][3], v[3], s, c, angle, a[3];
    int i, j, k;
    /* E = R T_R^T: the rotation still to do, in the base frame */
    for (i = 0; i < 3; i++)
        for (j = 0; j < 3; j++) {
            E[i][j] = 0;
            for (k = 0; k < 3; k++)
                E[i][j] += R[3 * i + k] * T[4 * j + k];
        }
    v[0] = (E[2][1] - E[1][2]) / 2;
    v[1] = (E[0][2] - E[2][0]) / 2;
    v[2] = (E[1][0] - E[0][1]) / 2;
    s = norm3(v);
    c = (E[0][0] + E[1][1] + E[2][2] - 1) / 2;
    angle = r_atan2(s, c);
    if (w == NULL)
        return angle;
    if (c > SWARMIK_R(-0.9)) { /* angle < ~154 degrees: v = sin(angle) axis is well conditioned */
        swarmik_real f = s > 0 ? angle / s : SWARMIK_R(1);
        for (i = 0; i < 3; i++)
            w[i] = f * v[i];
    } else {
        axis_near_pi((const swarmik_real(*)[3])E, v, a);
        for (i = 0; i < 3; i++)
            w[i] = angle * a[i];
    }
    return angle;
}

swarmik_real swarmik_axis_error(const swarmik_real a[3], const swarmik_real T[12], swarmik_real w[3])
{
    const swarmik_real z[3] = {T[2], T[6], T[10]};
    swarmik_real v[3], s, c, angle;
    int i;
    v[0] = z[1] * a[2] - z[2] * a[1];
    v[1] = z[2] * a[0] - z[0] * a[2];
    v[2] = z[0] * a[1] - z[1] * a[0];
    s = norm3(v);
    c = z[0] * a[0] + z[1] * a[1] + z[2] * a[2];
    angle = r_atan2(s, c);
    if (w == NULL)
        return angle;
    if (s > SWARMIK_REAL_EPSILON * SWARMIK_R(16)) {
        for (i = 0; i < 3; i++)
            w[i] = angle * v[i] / s;
    } else if (c > 0) {
        for (i = 0; i < 3; i++)
            w[i] = v[i]; /* aligned: first order */
    } else {
        /* opposite: turn about any axis perpendicular to z */
        swarmik_real p[3] = {z[1] - z[2], z[2] - z[0], z[0] - z[1]}, len;
        if (norm3(p) < SWARMIK_R(0.1)) {
            p[0] = -z[1], p[1] = z[0], p[2] = 0;
        }
        /* make p perpendicular to z, unit */
        s = p[0] * z[0] + p[1] * z[1] + p[2] * z[2];
        for (i = 0; i < 3; i++)
            p[i] -= s * z[i];
        len = norm3(p);
        for (i = 0; i < 3; i++)
            w[i] = len > 0 ? angle * p[i] / len : 0;
    }
    return angle;
}
