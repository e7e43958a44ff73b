/*
 * swarmik/keepout.h - an IK problem that keeps out of obstacles and of the
 * arm itself: the collision model (collision.h) made part of what every
 * solver solves.
 *
 * swarmik_keepout_init wraps an IK problem (ik.h) into one whose hooks
 * honour a clearance c (m): the violation of a joint vector q is
 * v(q) = c - clearance(q) (collision.h); q is clear when v(q) <= 0.
 *  - the objective (ABC, GABC, PSO: penalize 1) is the IK objective plus,
 *    for a point that is not clear, SWARMIK_KEEPOUT_OFFSET + stop + v(q)
 *    (m): a colliding point never beats a clear one that meets the
 *    tolerance (stop, the objective value at which it does), nor one that
 *    misses the target by less than SWARMIK_KEEPOUT_OFFSET; among
 *    colliding points the smaller violation wins.  Incremental and batch
 *    forms keep the inner problem's and add the same term (the same bits
 *    as the objective).  With penalize 0 (the hybrid) the objective is the
 *    inner one unchanged: its swarm only seeds the refinement;
 *  - the refinement (the hybrid's local stage, and the solvers' refine
 *    option) is a constraint kept, never traded against accuracy: LM
 *    (the inner refine hook) converges; an answer within stop that is not
 *    clear is pushed clear on a redundant arm by null-space steps, the
 *    near pairs as active inequality rows (each step the least-norm joint
 *    move in the task's null space that opens each of the nearest
 *    SWARMIK_KEEPOUT_ROWS pairs closer than clearance + margin to that
 *    distance and holds those within two margins, to first order; then LM
 *    re-converges the target, the step halved when it cannot; at most
 *    SWARMIK_KEEPOUT_ROUNDS steps); its value is the objective's above for
 *    an answer that stays in collision, so the hybrid rejects it and
 *    restarts from other seeds (ok needs both the tolerance and the
 *    clearance);
 *  - the preference hook (null-space moves towards a start, the middle or
 *    more manipulability) is kept only when its answer stays clear.
 * The wrapped problem keeps the state by pointer (ctx); the state keeps the
 * inner problem by value, ik and the model by pointer.  Size: one
 * swarmik_problem and a few reals.
 */
#ifndef SWARMIK_KEEPOUT_H
#define SWARMIK_KEEPOUT_H

#include "swarmik/ik.h"
#include "swarmik/collision.h"

#ifdef __cplusplus
extern "C" {
#endif

/* A colliding point's penalty beyond the stop value and its violation (m). */
#define SWARMIK_KEEPOUT_OFFSET 1.0
/* Pairs within this of the clearance are active rows, pushed to clearance + margin (m). */
#define SWARMIK_KEEPOUT_MARGIN 0.005
/* Most null-space steps of one repair. */
#define SWARMIK_KEEPOUT_ROUNDS 12
/* Most active rows of one step (the nearest pairs). */
#define SWARMIK_KEEPOUT_ROWS 6

typedef struct swarmik_keepout {
    swarmik_problem inner;              /* the IK problem, hooks and all */
    const swarmik_ik *ik;               /* its target: mode, robot */
    const swarmik_collision *collision; /* the model (checked against ik's robot) */
    swarmik_real clearance;             /* m to keep, >= 0 */
    swarmik_real stop;                  /* the objective value within the tolerances */
    int penalize;                       /* 1: the objective carries the penalty */
} swarmik_keepout;

/*
 * Wrap inner (made by swarmik_ik_init, _pose or _axis for ik) into *out.
 * SWARMIK_EINVAL for NULLs, a model that does not fit ik's robot, a
 * clearance or stop that is not finite and >= 0, penalize not 0 or 1.
 */
swarmik_status swarmik_keepout_init(swarmik_keepout *k, const swarmik_problem *inner,
                                    const swarmik_ik *ik, const swarmik_collision *collision,
                                    swarmik_real clearance, swarmik_real stop, int penalize,
                                    swarmik_problem *out);

/* The objective's term for q: 0 when clear, else OFFSET + stop + violation. */
swarmik_real swarmik_keepout_penalty(const swarmik_keepout *k, const swarmik_real q[]);

#ifdef __cplusplus
}
#endif

#endif /* SWARMIK_KEEPOUT_H */
