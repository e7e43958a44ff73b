/*
 * swarmik/robot.h - a serial chain of revolute joints in standard DH form.
 *
 * Each joint i contributes  T_i = Rz(theta_i + offset_i) Tz(d_i) Tx(a_i) Rx(alpha_i),
 * the paper's Eq. 1.  Lengths are in metres, angles in radians, inside the
 * library; the command line speaks degrees.
 */
#ifndef SWARMIK_ROBOT_H
#define SWARMIK_ROBOT_H

#include "swarmik/config.h"

/* One row of a DH table, as a caller writes it. */
typedef struct swarmik_dh {
    swarmik_real a;            /* link length, m */
    swarmik_real alpha;        /* link twist, rad */
    swarmik_real d;            /* link offset, m */
    swarmik_real theta_offset; /* added to the joint variable, rad */
    swarmik_real qmin;         /* lower joint limit, rad */
    swarmik_real qmax;         /* upper joint limit, rad */
} swarmik_dh;

/*
 * A validated robot model.  Fill it with swarmik_robot_init or
 * swarmik_robot_paper; do not write the fields directly (the cached
 * cos/sin of alpha must match).  Size: about
 * SWARMIK_MAX_JOINTS * 8 * sizeof(swarmik_real) bytes (1 KiB in double).
 */
typedef struct swarmik_robot {
    int n;                                /* number of joints, 1..MAX */
    swarmik_dh joint[SWARMIK_MAX_JOINTS]; /* the table */
    swarmik_real cos_alpha[SWARMIK_MAX_JOINTS];
    swarmik_real sin_alpha[SWARMIK_MAX_JOINTS];
} swarmik_robot;

/*
 * Build a robot from n table rows.  Fails with SWARMIK_EINVAL for n < 1 or a
 * NULL pointer, SWARMIK_ETOOBIG for n > SWARMIK_MAX_JOINTS, SWARMIK_ENOTFINITE
 * for a NaN or infinite entry (or a range qmax - qmin that overflows) and
 * SWARMIK_EBOUNDS for qmin > qmax.  On
 * failure *robot is left with n = 0.
 */
swarmik_status swarmik_robot_init(swarmik_robot *robot, int n, const swarmik_dh table[]);

/* The paper's 7-DOF arm (Dereli & Koker 2019, Table 1), compiled in. */
void swarmik_robot_paper(swarmik_robot *robot);

/* The paper's Table 1 itself, SWARMIK_PAPER_JOINTS rows, in radians. */
#define SWARMIK_PAPER_JOINTS 7
const swarmik_dh *swarmik_paper_table(void);

/* Degrees <-> radians in the build's precision. */
swarmik_real swarmik_deg2rad(swarmik_real degrees);
swarmik_real swarmik_rad2deg(swarmik_real radians);

/* 1 when every q[i] lies within [qmin, qmax] of joint i, else 0. */
int swarmik_robot_within_limits(const swarmik_robot *robot, const swarmik_real q[]);

#endif /* SWARMIK_ROBOT_H */
