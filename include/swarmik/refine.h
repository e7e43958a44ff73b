/*
 * swarmik/refine.h - exact local refinement of a position IK answer.
 *
 * swarmik_refine polishes a joint vector q towards a position target with a
 * bounded Levenberg-Marquardt (damped least squares) on the position error:
 * each iteration solves (J W J^T + lambda I) y = e, dq = W J^T y, where J is
 * the 3 x n position Jacobian, e the error vector and W masks the joints
 * that sit on a limit and would be pushed past it; the step is clamped to
 * the limits, kept only when it lowers |e| (lambda shrinks) and otherwise
 * retried with more damping.  No step turns a joint by more than 1 rad (a
 * longer one is scaled down), and a revolute joint whose range spans a full
 * turn that would step past an end takes the same angle a turn back.  q never leaves [qmin, qmax].  Stack only,
 * no heap; at most cfg->max_iterations iterations, each one FK pass.
 * It is the refine hook of the IK problem (ik.h) that the hybrid solver
 * (hybrid.h) and the solvers' refine option (solver.h) call.
 */
#ifndef SWARMIK_REFINE_H
#define SWARMIK_REFINE_H

#include "swarmik/problem.h"
#include "swarmik/robot.h"
#include "swarmik/ik.h"

#ifdef __cplusplus
extern "C" {
#endif

/*
 * Refine q[robot->n] (radians; clamped into the limits first) towards
 * target[3].  q is overwritten with the best point found; out->error is
 * |FK(q) - target| (m) by swarmik_fk_position.  SWARMIK_EINVAL for NULLs or
 * a bad config, SWARMIK_ENOTFINITE for a NaN target or q.  out may be NULL.
 */
swarmik_status swarmik_refine(const swarmik_robot *robot, const swarmik_real target[3],
                              swarmik_real q[], const swarmik_refine_config *cfg,
                              swarmik_refine_result *out);

/*
 * The same for a pose (6-D) or tool-axis (5-D) target of ik (ik.h): LM on
 * the residual (p* - p, w r), r the rotation vector from the tool's
 * orientation to the target's (for an axis target: the rotation turning the
 * tool's z axis onto the axis, with the Jacobian's rotation rows projected
 * off the z axis, so the free rotation about it costs nothing), w = ik's
 * rot_weight.  The same active set and limits as swarmik_refine; a failed
 * step raises the damping 20x, and the refinement also ends when |e| has not
 * fallen to 0.7 of itself in 4 iterations while above 1e-3 of the arm's reach (stalled in a
 * local minimum: a restart elsewhere costs less than the rest of the
 * budget; below that, slow progress is the approach to a near-singular
 * answer); steps capped and wrapped as there.  J J^T is formed once per
 * Jacobian and reused by every damping and active-set round.  out->error is
 * the objective |p* - p| + w angle by the reference FK; the stop rule is
 * out->error <= cfg->tol.  A position target of ik is passed to
 * swarmik_refine.
 */
swarmik_status swarmik_refine_pose(const swarmik_ik *ik, swarmik_real q[],
                                   const swarmik_refine_config *cfg, swarmik_refine_result *out);

/*
 * Redundancy: move a q[robot->n] that reaches target[3] towards ref[]
 * (smaller h(q) = sum ((q_j - ref_j) / scale_j)^2, every scale_j > 0) without
 * losing accuracy.  Each round takes the step to the point nearest ref on
 * the tangent space of the solutions, the null-space projection
 * dq = -S (I - Js^+ Js) S^-1 (q - ref) with Js = J S and S = diag(scale),
 * then swarmik_refine re-converges the position; the round is kept only if
 * h fell and the error stays at most max(the starting error, cfg->tol),
 * else the step is halved (at most 3 times).  At most
 * SWARMIK_REFINE_TOWARD_ROUNDS rounds, stopping after a round that brought
 * q less than 1e-3 of its scaled distance nearer (a crawl), or when a step changes no
 * joint by more than sqrt(epsilon) (relative) or would shorten the scaled
 * distance sqrt(h) by no more than sqrt(epsilon) (a converged LM answer
 * from a nearby start is already nearest to first order: its null-space
 * part is second order, and so is what a round could gain).  The step's
 * direction comes from a chain product with the fast sine and cosine (the
 * re-convergence by swarmik_refine judges every answer).  q stays within
 * the limits; out->error is |FK(q) - target| by swarmik_fk_position when a
 * round moved q; when none did, q is returned as given (clamped into the
 * limits) and out->error is the first round's estimate of it (within a few
 * ulp).  The errors of swarmik_refine, SWARMIK_EINVAL for a NULL ref or
 * scale or a scale that is not > 0, SWARMIK_ENOTFINITE for a NaN or
 * infinite value in ref or scale.
 */
#define SWARMIK_REFINE_TOWARD_ROUNDS 8
swarmik_status swarmik_refine_toward(const swarmik_robot *robot, const swarmik_real target[3],
                                     swarmik_real q[], const swarmik_real ref[],
                                     const swarmik_real scale[], const swarmik_refine_config *cfg,
                                     swarmik_refine_result *out);

#ifdef __cplusplus
}
#endif

#endif /* SWARMIK_REFINE_H */
