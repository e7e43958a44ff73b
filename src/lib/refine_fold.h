/* refine_fold.h - LM's FK pass on a chain with fixed frames, folded (private to the library). */
#ifndef SWARMIK_REFINE_FOLD_H
#define SWARMIK_REFINE_FOLD_H

#include "swarmik/robot.h"

/*
 * A chain T = B P_1 A_1 ... P_n A_n E of revolute joints written as
 * T = G_0 Rz(q_1 + theta_1) G_1 ... Rz(q_n + theta_n) G_n: every constant
 * factor (B, P_i, E and the fixed parts of the DH steps) multiplied out
 * once, so a pass makes one rotation about z and one fixed product a joint
 * (a URDF chain's P_i and the DH constants of its joints: 2-3 products a
 * joint on the general walk), with the frame in registers.
 */
typedef struct swarmik_fold_link {
    swarmik_real r[9]; /* rotation, row-major */
    swarmik_real t[3]; /* translation */
} swarmik_fold_link;

typedef struct swarmik_fold {
    int n;                                  /* joints; 0: not folded (a prismatic joint) */
    swarmik_real g0[12];                    /* G_0, row-major 3 x 4: joint 1's frame */
    swarmik_fold_link g[SWARMIK_MAX_JOINTS]; /* G_i: after joint i's rotation to joint i+1's frame (G_n: to E) */
} swarmik_fold;

/* Fold robot (n = 0 when it has a prismatic joint: the general walk serves it). */
void swarmik_fold_build(swarmik_fold *f, const swarmik_robot *robot);

/*
 * One pass with the fast sine and cosine: axis[i] and point[i] of every
 * joint, and the end point (full = 0) or the whole end transform T
 * (full = 1; row-major 3 x 4, as swarmik_fk_axes).
 */
void swarmik_fold_pass(const swarmik_fold *f, const swarmik_robot *robot, const swarmik_real q[],
                       int full, swarmik_real T[12], swarmik_real axis[][3], swarmik_real point[][3]);

#endif
