/*
 * swarmik/robot.h - a serial chain of revolute and prismatic joints in DH form.
 *
 * The paper's chain: each joint i contributes
 *   A_i = Rz(theta_i + offset_i) Tz(d_i) Tx(a_i) Rx(alpha_i)     (standard DH, Eq. 1)
 * Beyond the paper (swarmik_robot_build), a joint may instead be
 *   A_i = Rx(alpha_i) Tx(a_i) Rz(theta_i + offset_i) Tz(d_i)     (modified DH, Craig)
 * and prismatic (the joint variable adds to d_i, theta_i = offset_i fixed),
 * and the whole chain is
 *   T(q) = B  P_1 A_1(q_1)  P_2 A_2(q_2) ... P_n A_n(q_n)  E
 * with B the base transform, E the tool transform and P_i an optional fixed
 * transform before joint i (all rigid, identity when not given).  Any
 * serial chain of revolute and prismatic joints is exactly of this form with
 * all DH parameters 0: P_i carries the fixed geometry from joint i-1's axis
 * frame to joint i's (e.g. a URDF's origins and axes), A_i = Rz(q_i) or
 * Tz(q_i).  Lengths are in metres, angles in radians, prismatic values in
 * metres, inside the library; the command line speaks degrees.
 *
 * A transform is 12 reals, the top three rows of the 4x4 matrix, row-major:
 * [r00 r01 r02 tx; r10 r11 r12 ty; r20 r21 r22 tz].
 */
#ifndef SWARMIK_ROBOT_H
#define SWARMIK_ROBOT_H

#include "swarmik/config.h"

#ifdef __cplusplus
extern "C" {
#endif

/* One row of a DH table, as a caller writes it. */
typedef struct swarmik_dh {
    swarmik_real a;            /* link length, m */
    swarmik_real alpha;        /* link twist, rad */
    swarmik_real d;            /* link offset, m */
    swarmik_real theta_offset; /* added to the joint variable, rad */
    swarmik_real qmin;         /* lower joint limit, rad (m for a prismatic joint) */
    swarmik_real qmax;         /* upper joint limit, rad (m for a prismatic joint) */
} swarmik_dh;

/* swarmik_joint_def.kind and swarmik_robot.kind: bit flags. */
#define SWARMIK_JOINT_PRISMATIC 1u /* q (m) adds to d; else revolute, q (rad) adds to theta */
#define SWARMIK_JOINT_MODIFIED 2u  /* Craig's modified DH: Rx(alpha) Tx(a) Rz(theta) Tz(d) */
#define SWARMIK_JOINT_UNLIMITED 4u /* revolute without limits (continuous): qmin, qmax ignored,
                                    * -pi..pi used by sampling and solving */
#define SWARMIK_JOINT_PRE 8u       /* pre (P_i) is applied before the joint */

/* One joint of a swarmik_robot_def. */
typedef struct swarmik_joint_def {
    swarmik_dh dh;
    unsigned kind;        /* SWARMIK_JOINT_* flags, 0: the paper's standard revolute joint */
    swarmik_real pre[12]; /* P_i, read when kind has SWARMIK_JOINT_PRE */
} swarmik_joint_def;

/*
 * A whole robot as a caller writes it (a C initializer of this struct is what
 * `swarmik robot --format c` prints).  base and tool are read only when
 * has_base / has_tool are set.
 */
typedef struct swarmik_robot_def {
    int n;
    int has_base, has_tool;
    swarmik_real base[12]; /* B */
    swarmik_real tool[12]; /* E */
    swarmik_joint_def joint[SWARMIK_MAX_JOINTS];
} swarmik_robot_def;

/*
 * A validated robot model.  Fill it with swarmik_robot_init,
 * swarmik_robot_build or swarmik_robot_paper; do not write the fields
 * directly (the cached cos/sin must match).  A robot whose joints are all
 * standard revolute ones with no base, tool or P_i (general == 0) takes the
 * paper's fast paths.  Size: about SWARMIK_MAX_JOINTS * 24 * sizeof(swarmik_real)
 * bytes (3 KiB in double).
 */
typedef struct swarmik_robot {
    int n;                                /* number of joints, 1..MAX */
    swarmik_dh joint[SWARMIK_MAX_JOINTS]; /* the table (limits of unlimited joints: -pi, pi) */
    swarmik_real cos_alpha[SWARMIK_MAX_JOINTS];
    swarmik_real sin_alpha[SWARMIK_MAX_JOINTS];
    int general;                          /* 1: something beyond the paper's chain is used */
    int has_base, has_tool;               /* base / tool not the identity */
    unsigned kind[SWARMIK_MAX_JOINTS];    /* SWARMIK_JOINT_* (PRE only when P_i is not identity) */
    swarmik_real cos_theta[SWARMIK_MAX_JOINTS]; /* of theta_offset: prismatic joints' fixed angle */
    swarmik_real sin_theta[SWARMIK_MAX_JOINTS];
    swarmik_real pre[SWARMIK_MAX_JOINTS][12];
    swarmik_real base[12], tool[12];      /* identity when unused */
    swarmik_real reach_center[3], reach_radius; /* swarmik_robot_reach's bound */
} swarmik_robot;

/*
 * Build a robot from n standard-DH revolute rows.  Fails with SWARMIK_EINVAL
 * for n < 1 or a NULL pointer, SWARMIK_ETOOBIG for n > SWARMIK_MAX_JOINTS,
 * SWARMIK_ENOTFINITE for a NaN or infinite entry (or a range qmax - qmin
 * that overflows) and SWARMIK_EBOUNDS for qmin > qmax.  On failure *robot is
 * left with n = 0.
 */
swarmik_status swarmik_robot_init(swarmik_robot *robot, int n, const swarmik_dh table[]);

/*
 * Build a robot from a full description.  The errors of swarmik_robot_init,
 * and SWARMIK_EINVAL for an unknown kind bit or a base, tool or P_i whose
 * 3x3 part is not a rotation (|R R^T - I| above 1e-9, 1e-5 in float),
 * SWARMIK_ENOTFINITE for a NaN or infinite entry in one.  Transforms equal to
 * the identity are dropped (so they cost nothing).
 */
swarmik_status swarmik_robot_build(swarmik_robot *robot, const swarmik_robot_def *def);

/* The paper's 7-DOF arm (Dereli & Koker 2019, Table 1), compiled in. */
void swarmik_robot_paper(swarmik_robot *robot);

/* The paper's Table 1 itself, SWARMIK_PAPER_JOINTS rows, in radians. */
#define SWARMIK_PAPER_JOINTS 7
const swarmik_dh *swarmik_paper_table(void);

/* Degrees <-> radians in the build's precision. */
swarmik_real swarmik_deg2rad(swarmik_real degrees);
swarmik_real swarmik_rad2deg(swarmik_real radians);

/*
 * cos and sin of an angle, exact (0, +-1) when the angle is exactly a
 * multiple k of 90 degrees as the library or a robot file converts it
 * (k * 90 * pi / 180, k * 90 * (pi / 180) or k * (pi / 2) in the build's
 * precision, |k| < 1000); libm otherwise, so 90.00005 degrees is not 90.
 */
void swarmik_cos_sin(swarmik_real angle, swarmik_real *c, swarmik_real *s);

/*
 * The transform of a translation xyz (m) and fixed-axis roll, pitch, yaw
 * (rad): Trans(xyz) Rz(yaw) Ry(pitch) Rx(roll), URDF's <origin xyz rpy>.
 * Trigonometry by swarmik_cos_sin.
 */
void swarmik_transform_rpy(swarmik_real T[12], const swarmik_real xyz[3], const swarmik_real rpy[3]);

/* C <- A B for transforms (C may be A or B). */
void swarmik_transform_mul(swarmik_real C[12], const swarmik_real A[12], const swarmik_real B[12]);

/*
 * The unit quaternion (x, y, z, w; Hamilton convention, w >= 0) of T's
 * rotation part, by Shepperd's method (the largest of the four pivots, so
 * accurate to rounding for every rotation).
 */
void swarmik_transform_quat(const swarmik_real T[12], swarmik_real quat[4]);

/* 1 when every q[i] lies within [qmin, qmax] of joint i, else 0. */
int swarmik_robot_within_limits(const swarmik_robot *robot, const swarmik_real q[]);

/*
 * A sound bound on the reach: every end-effector position lies within
 * *radius of center.  For the paper's kind of chain (general == 0) center
 * is on the first joint's axis at height d1 and
 * radius = |a1| + sum over the other joints of sqrt(a^2 + d^2);
 * otherwise center is where B P_1 put joint 1's frame, moved along joint
 * 1's axis by the part of the fixed translation after its rotation (its own
 * a, d and P_2's) that lies along that axis (for a revolute joint 1), and
 * radius the sum of the lengths of every later translation: the rest of
 * that one, each later P_i's, each joint's (a, d; a prismatic joint at its
 * longest) and the tool's (rotations keep lengths; joint limits are
 * otherwise ignored, so this is an outer bound, widened by a few ulps per
 * term so that rounding never shrinks it).  A target beyond it is
 * unreachable (ik.h: swarmik_ik_judge).  Computed once, when the robot is
 * built: this returns the stored bound.
 */
void swarmik_robot_reach(const swarmik_robot *robot, swarmik_real center[3], swarmik_real *radius);

/* 1 when point p[3] lies beyond that bound (no pose reaches it), else 0. */
int swarmik_robot_beyond_reach(const swarmik_robot *robot, const swarmik_real p[3]);

#ifdef __cplusplus
}
#endif

#endif /* SWARMIK_ROBOT_H */
