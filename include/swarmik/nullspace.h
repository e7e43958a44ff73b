/*
 * swarmik/nullspace.h - preferences among exact IK answers: null-space steps.
 *
 * A target of m task rows (3 for a position, 6 for a pose, 5 for a tool
 * axis: the position and the rotations about the tool's x and y axes; the
 * rotation about its z axis is free) leaves an arm of n > m joints a family
 * of exact answers.  A preference picks one, never at the cost of accuracy:
 * once the solver converged, each round of swarmik_nullspace_prefer
 *  - takes the task Jacobian J (m x n, rotation rows in rad) at q,
 *  - moves q within the tangent space of the answers: for NEAREST and
 *    CENTER to the point of it nearest ref in scaled units,
 *    dq = -S (I - Js^+ Js) S^-1 (q - ref) with Js = J S, S = diag(scale)
 *    (the exact minimiser of h(q) = sum ((q_j - ref_j) / scale_j)^2 there);
 *    for MANIPULABILITY along the projection (I - J^+ J) g of the
 *    gradient g of w(q) = sqrt(det(J J^T)) (Yoshikawa's measure; forward
 *    differences, one Jacobian a joint), its largest joint change
 *    SWARMIK_NULLSPACE_STEP rad,
 *  - keeps the joints within their limits (clamped) and re-converges with
 *    the target's Levenberg-Marquardt (refine.h),
 *  - keeps the round only when the preference improved (h fell, w rose)
 *    and the objective stays at most max(its value at the given q,
 *    cfg->tol); else halves the step (at most 3 times) and otherwise stops.
 * At most SWARMIK_NULLSPACE_ROUNDS rounds; the rounds stop early once one
 * gains less than 1e-3 of the preference's value (a crawl), or when a step
 * changes no joint by more than sqrt(epsilon) (relative).  Stack only,
 * bounded: a round costs one Jacobian (n + 1 for MANIPULABILITY) and at most
 * 4 refinements of cfg->max_iterations.  An arm with no null space (n <= m)
 * has nothing to move: q comes back as given.
 * This is the prefer hook of pose and axis problems, and of position
 * problems for MANIPULABILITY (ik.h; position NEAREST and CENTER use
 * swarmik_refine_toward, refine.h, the same steps with a 3-row Jacobian).
 */
#ifndef SWARMIK_NULLSPACE_H
#define SWARMIK_NULLSPACE_H

#include "swarmik/ik.h"
#include "swarmik/problem.h"

#ifdef __cplusplus
extern "C" {
#endif

#define SWARMIK_NULLSPACE_ROUNDS 8
#define SWARMIK_NULLSPACE_STEP 0.2 /* rad: the largest joint change of a manipulability step */

/*
 * The rows of ik's task (3, 5 or 6) and its Jacobian at q: J[i][r] is row r
 * of joint i's column (metres per rad, or per m for a prismatic joint, in
 * the position rows; rad per rad in the rotation rows), by the reference
 * FK.  For an axis target the rotation rows are the tool's x and y axes
 * dotted with the joint's axis.  Returns m.
 */
int swarmik_task_jacobian(const swarmik_ik *ik, const swarmik_real q[], swarmik_real J[][6]);

/*
 * An orthonormal basis of the null space of ik's task Jacobian at q: the
 * directions in which the joints move without moving the task to first
 * order (the tangent space of the family of answers through q).
 * basis[k][0..n-1], k < the returned count: unit vectors (the longest
 * columns of the projector I - J^+ J first, made orthogonal), at most
 * n - m of them for m task rows (3, 5 or 6).  0 for an arm of n <= m
 * joints, for NULLs, a non-finite q or a vanishing Jacobian.  One
 * Jacobian by the reference FK and n projections.
 */
int swarmik_nullspace_basis(const swarmik_ik *ik, const swarmik_real q[],
                            swarmik_real basis[][SWARMIK_MAX_JOINTS]);

/*
 * Yoshikawa's manipulability sqrt(det(J J^T)) of ik's task at q (the task
 * Jacobian above: position rows only for a position target).  0 at a
 * singularity, and for an arm of fewer joints than task rows.
 */
swarmik_real swarmik_ik_manipulability(const swarmik_ik *ik, const swarmik_real q[]);

/*
 * A preference's value of an answer q: NEAREST the distance to start,
 * sqrt(sum (q_j - start_j)^2) (rad, m for a prismatic joint); CENTER the
 * distance to the middle of the limits in units of each range,
 * sqrt(sum ((q_j - mid_j) / (qmax_j - qmin_j))^2) (0 for a joint of zero
 * range); MANIPULABILITY swarmik_ik_manipulability.  NEAREST is lower the
 * better, and so is CENTER; MANIPULABILITY higher.  0 for NONE, and for
 * NEAREST without a start (start NULL).
 */
swarmik_real swarmik_preference_value(const swarmik_ik *ik, swarmik_prefer prefer,
                                      const swarmik_real start[], const swarmik_real q[]);

/*
 * Apply the preference to a converged q[ik->robot->n] (the rounds above).
 * NEAREST and CENTER need ref and scale (n values, every scale > 0: what
 * swarmik_problem_prefer passes); MANIPULABILITY reads neither (may be
 * NULL).  q is overwritten with the preferred answer; out->error is the
 * objective there (the reference FK: |p* - p| + w angle, or |p* - p| for a
 * position target); when no round moved q it is the objective at q.
 * out->evaluations counts the FK passes and Jacobians.  SWARMIK_EINVAL for
 * NULLs, NONE or an unknown preference, a bad cfg, a missing ref or scale
 * or a scale that is not > 0; SWARMIK_ENOTFINITE for a NaN or infinite q,
 * ref or scale.
 */
swarmik_status swarmik_nullspace_prefer(const swarmik_ik *ik, swarmik_real q[],
                                        swarmik_prefer prefer, const swarmik_real ref[],
                                        const swarmik_real scale[],
                                        const swarmik_refine_config *cfg,
                                        swarmik_refine_result *out);

#ifdef __cplusplus
}
#endif

#endif /* SWARMIK_NULLSPACE_H */
