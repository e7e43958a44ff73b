/* chain.h - the position chain of DH joints, inline (private to the library). */
#ifndef SWARMIK_CHAIN_H
#define SWARMIK_CHAIN_H

#include "swarmik/robot.h"

/*
 * One joint of the position chain: p <- Rz(theta) (Rx(alpha) p + (a, 0, d)),
 * given cos and sin of theta.  Every FK path (full, fast, incremental)
 * goes through this one function, so equal inputs give equal bits.
 */
static inline void swarmik_chain_joint(const swarmik_robot *robot, int i, swarmik_real c,
                                       swarmik_real s, swarmik_real *x, swarmik_real *y,
                                       swarmik_real *z)
{
    const swarmik_dh *j = &robot->joint[i];
    swarmik_real ca = robot->cos_alpha[i], sa = robot->sin_alpha[i];
    swarmik_real ux = *x + j->a;
    swarmik_real uy = ca * *y - sa * *z;
    swarmik_real uz = sa * *y + ca * *z + j->d;
    *x = c * ux - s * uy;
    *y = s * ux + c * uy;
    *z = uz;
}

/*
 * Joint `from` with pair (cos, sin), then joints from-1..0 with cs, starting
 * at the chain state P_{from+1} = start; P_k is written to pts[k].
 */
static inline void swarmik_chain_from(const swarmik_robot *robot, const swarmik_real cs[], int from,
                                      const swarmik_real pair[2], const swarmik_real start[3],
                                      swarmik_real pts[][3])
{
    swarmik_real x = start[0], y = start[1], z = start[2];
    int i;
    swarmik_chain_joint(robot, from, pair[0], pair[1], &x, &y, &z);
    pts[from][0] = x;
    pts[from][1] = y;
    pts[from][2] = z;
    for (i = from - 1; i >= 0; i--) {
        swarmik_chain_joint(robot, i, cs[2 * i], cs[2 * i + 1], &x, &y, &z);
        pts[i][0] = x;
        pts[i][1] = y;
        pts[i][2] = z;
    }
}

/*
 * Cached trigonometry (the incremental IK evaluation, ik.c; only for robots
 * with general == 0, the paper's chain): swarmik_fk_trig
 * fills cs[2i] = cos, cs[2i+1] = sin of joint i's angle (q[i] + theta
 * offset) with libm, swarmik_fk_trig_fast with the fast sin/cos (fasttrig.h).
 * cs must hold 2 * robot->n reals.  swarmik_fk_position does the same
 * arithmetic (the same libm values, the same chain steps), so a caller that
 * changes one joint and recomputes only its pair gets the same bits.
 */
void swarmik_fk_trig(const swarmik_robot *robot, const swarmik_real q[], swarmik_real cs[]);
void swarmik_fk_trig_fast(const swarmik_robot *robot, const swarmik_real q[], swarmik_real cs[]);
/*
 * The chain state: P_n = 0 and P_k = Rz Tz Tx Rx of joint k applied to
 * P_{k+1}, so P_0 is the end-effector position.  swarmik_fk_chain starts at
 * start = P_{from+1}, applies joint `from` with pair[] (cos, sin; NULL: cs's
 * own) and then joints from-1..0 with cs, and writes P_k to pts[k] for
 * k = from..0.  Same steps, same order as swarmik_fk_position: same bits.
 */
void swarmik_fk_chain(const swarmik_robot *robot, const swarmik_real cs[], int from,
                      const swarmik_real pair[2], const swarmik_real start[3], swarmik_real pts[][3]);

/*
 * swarmik_fk_axes (kinematics.h) with the fast sine and cosine (fasttrig.h:
 * within about 2 ulp of libm's): for LM's passes, whose answers the
 * reference FK judges at the end (refine.c).
 */
void swarmik_fk_axes_fast(const swarmik_robot *robot, const swarmik_real q[], swarmik_real pose[12],
                          swarmik_real axis[][3], swarmik_real point[][3]);

#endif
