/* refine.c - bounded Levenberg-Marquardt on the position error. */
#include <stddef.h>
#include "swarmik/refine.h"
#include "swarmik/kinematics.h"
#include "solver_internal.h"
#include "rmath.h"
#include "rotation.h"
#include "fasttrig.h"
#include "chain.h"
#include "refine_fold.h"

#define LAMBDA_UP SWARMIK_R(4)
#define LAMBDA_DOWN SWARMIK_R(0.25)
#define LAMBDA_MAX SWARMIK_R(1e10) /* damped this hard, no step helps: a local minimum */
#define LAMBDA_MIN SWARMIK_R(1e-12)
/*
 * The pose LM (swarmik_refine_pose), measured on 300 random 6-D targets of
 * five arms (mk/bench_arms.sh): a failed step raises the damping 20x (4x:
 * 18 % more FK passes at the median, 10 % more on the mean), and an attempt
 * whose cost has not fallen to POSE_STALL_RATIO of itself in
 * POSE_STALL_WINDOW iterations has stalled in a local minimum and ends (the
 * hybrid restarts it elsewhere): without that rule the mean was 2.7-4.8x the
 * median, stuck attempts running their whole iteration budget.  Halving in
 * 8 iterations gave 1.5-1.9x; 0.7 in 4, on 1000 targets an arm, mean FK
 * passes 1-11 % fewer again (iiwa 14 24.7 -> 23.4, Panda 40.6 -> 36.3,
 * Baxter 37.1 -> 34.1), the medians the same; 0.5 in 4, 0.5 or 0.7 in 3 and
 * in 2 were worse on some arm.
 * Not below POSE_STALL_FLOOR times the arm's reach, though: there LM only
 * crawls near a singular solution (a wrist at 0.06 degrees from straight),
 * and that crawl ends at the answer.
 */
#define POSE_LAMBDA_UP SWARMIK_R(20)
#define POSE_STALL_WINDOW 4
#define POSE_STALL_RATIO SWARMIK_R(0.7)
#define POSE_STALL_FLOOR SWARMIK_R(1e-3) /* of the reach: below it, a crawl is convergence */

/* One FK pass in the state the Jacobian needs: every joint axis and origin. */
typedef struct chain_state {
    swarmik_real p[3];                       /* end point */
    swarmik_real e[3];                       /* target - p */
    swarmik_real err;                        /* |e| */
    swarmik_real z[SWARMIK_MAX_JOINTS][3];   /* axis of joint i (z of frame i-1) */
    swarmik_real o[SWARMIK_MAX_JOINTS][3];   /* origin of frame i-1 */
} chain_state;

/*
 * The same for a general robot (base, P_i, tool, modified or prismatic
 * joints), with the fast sine and cosine: swarmik_refine reports the error
 * of its answer by swarmik_fk_position, so its passes need not be libm's.
 */
static void general_pass(const swarmik_robot *robot, const swarmik_fold *fold,
                         const swarmik_real q[], const swarmik_real target[3], chain_state *cs)
{
    swarmik_real T[12];
    int r;
    if (fold != NULL && fold->n > 0)
        swarmik_fold_pass(fold, robot, q, 0, T, cs->z, cs->o);
    else
        swarmik_fk_axes_fast(robot, q, T, cs->z, cs->o);
    for (r = 0; r < 3; r++) {
        cs->p[r] = T[4 * r + 3];
        cs->e[r] = target[r] - cs->p[r];
    }
    cs->err = r_sqrt(cs->e[0] * cs->e[0] + cs->e[1] * cs->e[1] + cs->e[2] * cs->e[2]);
}

/*
 * T <- T A_i with A_i of Eq. 1 written out column by column: with
 * u = c T0 + s T1 and w = c T1 - s T0 (T0..T3 the columns of T),
 * A's columns give u, ca w + sa T2, ca T2 - sa w and T3 + a u + d T2.
 * The fast sine and cosine (fasttrig.h, about 2 ulp of libm's): LM's step
 * direction and its test of a step do not need libm's last bits, and the
 * answer's error is the reference FK's (swarmik_refine reports
 * swarmik_fk_position's; the null-space rounds re-converge).
 */
static void forward_pass(const swarmik_robot *robot, const swarmik_fold *fold,
                         const swarmik_real q[], const swarmik_real target[3], chain_state *cs)
{
    /* T's columns in scalars (x, y, z axes and origin o), so that the stores to
     * cs do not make the compiler reload them and the robot (the same
     * arithmetic as the loop over rows, in the same order: the same bits) */
    swarmik_real x0 = 1, x1 = 0, x2 = 0, y0 = 0, y1 = 1, y2 = 0, z0 = 0, z1 = 0, z2 = 1;
    swarmik_real o0 = 0, o1 = 0, o2 = 0;
    int i;
    if (robot->general) {
        general_pass(robot, fold, q, target, cs);
        return;
    }
    for (i = 0; i < robot->n; i++) {
        const swarmik_dh *j = &robot->joint[i];
        swarmik_real th = q[i] + j->theta_offset, a = j->a, d = j->d;
        swarmik_real c, s, u0, u1, u2, w0, w1, w2;
        swarmik_real ca = robot->cos_alpha[i], sa = robot->sin_alpha[i];
        swarmik_sincos_fast(th, &s, &c);
        cs->z[i][0] = z0;
        cs->z[i][1] = z1;
        cs->z[i][2] = z2;
        cs->o[i][0] = o0;
        cs->o[i][1] = o1;
        cs->o[i][2] = o2;
        u0 = c * x0 + s * y0;
        u1 = c * x1 + s * y1;
        u2 = c * x2 + s * y2;
        w0 = c * y0 - s * x0;
        w1 = c * y1 - s * x1;
        w2 = c * y2 - s * x2;
        x0 = u0;
        x1 = u1;
        x2 = u2;
        y0 = ca * w0 + sa * z0;
        y1 = ca * w1 + sa * z1;
        y2 = ca * w2 + sa * z2;
        o0 = o0 + a * u0 + d * z0;
        o1 = o1 + a * u1 + d * z1;
        o2 = o2 + a * u2 + d * z2;
        z0 = ca * z0 - sa * w0;
        z1 = ca * z1 - sa * w1;
        z2 = ca * z2 - sa * w2;
    }
    cs->p[0] = o0;
    cs->p[1] = o1;
    cs->p[2] = o2;
    cs->e[0] = target[0] - o0;
    cs->e[1] = target[1] - o1;
    cs->e[2] = target[2] - o2;
    cs->err = r_sqrt(cs->e[0] * cs->e[0] + cs->e[1] * cs->e[1] + cs->e[2] * cs->e[2]);
}

/* Column i of the position Jacobian: z_i x (p - o_i) for a revolute joint, z_i for a prismatic one. */
static void jacobian(const swarmik_robot *robot, const chain_state *cs,
                     swarmik_real J[][3])
{
    int i;
    for (i = 0; i < robot->n; i++) {
        const swarmik_real *z = cs->z[i];
        if (robot->kind[i] & SWARMIK_JOINT_PRISMATIC) {
            J[i][0] = z[0];
            J[i][1] = z[1];
            J[i][2] = z[2];
            continue;
        }
        swarmik_real dx = cs->p[0] - cs->o[i][0], dy = cs->p[1] - cs->o[i][1];
        swarmik_real dz = cs->p[2] - cs->o[i][2];
        J[i][0] = z[1] * dz - z[2] * dy;
        J[i][1] = z[2] * dx - z[0] * dz;
        J[i][2] = z[0] * dy - z[1] * dx;
    }
}

/*
 * jacobian and normal3 over every joint in one loop (the Jacobian of each
 * accepted step; the same sums in the same order: the same bits).
 */
static swarmik_real jacobian_normal(const swarmik_robot *robot, const chain_state *cs,
                                    swarmik_real J[][3], swarmik_real A[3][3])
{
    swarmik_real a00 = 0, a10 = 0, a11 = 0, a20 = 0, a21 = 0, a22 = 0;
    const swarmik_real px = cs->p[0], py = cs->p[1], pz = cs->p[2];
    int i;
    for (i = 0; i < robot->n; i++) {
        const swarmik_real *z = cs->z[i];
        swarmik_real j0, j1, j2;
        if (robot->kind[i] & SWARMIK_JOINT_PRISMATIC) {
            j0 = z[0];
            j1 = z[1];
            j2 = z[2];
        } else {
            swarmik_real dx = px - cs->o[i][0], dy = py - cs->o[i][1], dz = pz - cs->o[i][2];
            j0 = z[1] * dz - z[2] * dy;
            j1 = z[2] * dx - z[0] * dz;
            j2 = z[0] * dy - z[1] * dx;
        }
        J[i][0] = j0;
        J[i][1] = j1;
        J[i][2] = j2;
        a00 += j0 * j0;
        a10 += j1 * j0;
        a11 += j1 * j1;
        a20 += j2 * j0;
        a21 += j2 * j1;
        a22 += j2 * j2;
    }
    A[0][0] = a00;
    A[1][0] = a10;
    A[1][1] = a11;
    A[2][0] = a20;
    A[2][1] = a21;
    A[2][2] = a22;
    return a00 + a11 + a22;
}

/*
 * Solve the 3 x 3 SPD system A y = b by its LDL^T factors (A is J W J^T +
 * lambda I, positive definite for lambda > 0): no square root, and one
 * division a pivot, the rest multiplications by its reciprocal (a
 * Cholesky's roots and divisions make one long chain of slow operations
 * on every LM step).  Returns 0 when A is not numerically positive
 * definite (a pivot not above 0).
 */
static int solve3(const swarmik_real A[3][3], const swarmik_real b[3], swarmik_real y[3])
{
    swarmik_real l10, l20, l21, d0, d1, d2, r0, r1, r2, z0, z1, z2;
    swarmik_real u10, u20, u21;
    d0 = A[0][0];
    if (!(d0 > 0))
        return 0;
    r0 = SWARMIK_R(1) / d0;
    u10 = A[1][0];
    l10 = u10 * r0;
    u20 = A[2][0];
    l20 = u20 * r0;
    d1 = A[1][1] - u10 * l10;
    if (!(d1 > 0))
        return 0;
    r1 = SWARMIK_R(1) / d1;
    u21 = A[2][1] - u20 * l10;
    l21 = u21 * r1;
    d2 = A[2][2] - u20 * l20 - u21 * l21;
    if (!(d2 > 0))
        return 0;
    r2 = SWARMIK_R(1) / d2;
    z0 = b[0];
    z1 = b[1] - l10 * z0;
    z2 = b[2] - l20 * z0 - l21 * z1;
    y[2] = z2 * r2;
    y[1] = z1 * r1 - l21 * y[2];
    y[0] = z0 * r0 - l10 * y[1] - l20 * y[2];
    return 1;
}


/* The lower triangle of J W J^T over the free joints, and its trace. */
static swarmik_real normal3(int n, const swarmik_real J[][3], const unsigned char freej[],
                            swarmik_real A[3][3])
{
    swarmik_real a00 = 0, a10 = 0, a11 = 0, a20 = 0, a21 = 0, a22 = 0;
    int i;
    for (i = 0; i < n; i++) {
        const swarmik_real *j = J[i];
        if (!freej[i])
            continue;
        a00 += j[0] * j[0];
        a10 += j[1] * j[0];
        a11 += j[1] * j[1];
        a20 += j[2] * j[0];
        a21 += j[2] * j[1];
        a22 += j[2] * j[2];
    }
    A[0][0] = a00;
    A[1][0] = a10;
    A[1][1] = a11;
    A[2][0] = a20;
    A[2][1] = a21;
    A[2][2] = a22;
    return a00 + a11 + a22;
}

/* The damped step dq = W J^T (A + lambda' I)^-1 e, A = J W J^T of the free joints with its trace. */
static int damped_step(int n, const swarmik_real J[][3], const unsigned char freej[],
                       const swarmik_real A[3][3], swarmik_real trace, const swarmik_real e[3],
                       swarmik_real lambda, swarmik_real dq[])
{
    swarmik_real D[3][3], y[3];
    int i, r, c;
    if (!(trace > 0))
        return 0;
    for (r = 0; r < 3; r++) {
        for (c = 0; c < r; c++)
            D[r][c] = A[r][c];
        D[r][r] = A[r][r] + lambda * trace / SWARMIK_R(3);
    }
    if (!solve3((const swarmik_real(*)[3])D, e, y))
        return 0;
    for (i = 0; i < n; i++)
        dq[i] = freej[i] ? J[i][0] * y[0] + J[i][1] * y[1] + J[i][2] * y[2] : SWARMIK_R(0);
    return 1;
}

/*
 * The active set: a joint on a limit whose step points out of the box is
 * frozen (freej[i] = 0) and the step recomputed without it.  1 when this
 * froze a joint, so the step must be computed again.
 */
static int freeze_blocked(const swarmik_robot *robot, const swarmik_real q[], const swarmik_real dq[],
                          unsigned char freej[])
{
    int i, changed = 0;
    for (i = 0; i < robot->n; i++) {
        const swarmik_dh *j = &robot->joint[i];
        if (freej[i] && !(robot->kind[i] & SWARMIK_JOINT_UNLIMITED) &&
            ((q[i] <= j->qmin && dq[i] < 0) || (q[i] >= j->qmax && dq[i] > 0))) {
            freej[i] = 0;
            changed = 1;
        }
    }
    return changed;
}

static void free_all(int n, unsigned char freej[])
{
    int i;
    for (i = 0; i < n; i++)
        freej[i] = 1;
}

/*
 * The damped step within the limits (at most n + 1 rounds of the active
 * set).  A0 and trace0 are J J^T over all joints, made once per Jacobian (a
 * failed LM step changes only lambda); a round with a joint frozen builds
 * its own.
 */
static int bounded_step(const swarmik_robot *robot, const swarmik_real q[], const swarmik_real J[][3],
                        const swarmik_real A0[3][3], swarmik_real trace0, const swarmik_real e[3],
                        swarmik_real lambda, swarmik_real dq[])
{
    unsigned char freej[SWARMIK_MAX_JOINTS];
    swarmik_real A[3][3], trace;
    int round, n = robot->n;
    free_all(n, freej);
    if (!damped_step(n, J, freej, A0, trace0, e, lambda, dq))
        return 0;
    for (round = 1; round <= n && freeze_blocked(robot, q, dq, freej); round++) {
        trace = normal3(n, J, freej, A);
        if (!damped_step(n, J, freej, (const swarmik_real(*)[3])A, trace, e, lambda, dq))
            return 0;
    }
    return 1;
}

/*
 * Joint i's value v kept in its range: clamped, or for an unlimited
 * (continuous) joint wrapped into [-pi, pi] (the same angle).
 */
static swarmik_real keep_in_range(const swarmik_robot *robot, int i, swarmik_real v)
{
    if (robot->kind[i] & SWARMIK_JOINT_UNLIMITED) {
        /* |v| is at most a few pi here (a damped step from within [-pi, pi]) */
        int k;
        for (k = 0; k < 64 && v > R_PI; k++)
            v -= SWARMIK_R(2) * R_PI;
        for (k = 0; k < 64 && v < -R_PI; k++)
            v += SWARMIK_R(2) * R_PI;
    }
    return swarmik_solver_clamp(v, robot->joint[i].qmin, robot->joint[i].qmax);
}

/*
 * LM's trial point: a revolute joint whose range spans a full turn that
 * would step past an end takes the same angle a turn back (when that lies in
 * range) rather than stopping at the end, where the active set would freeze
 * it; the rest as keep_in_range.  Measured (mk/bench_arms.sh, 1000 targets):
 * 6-D, the UR5's (+-2 pi) mean FK passes 40 -> 25, the IRB 2400's 34 -> 21;
 * position, the UR5's 31 -> 27; no change on arms without such joints.
 */
static swarmik_real step_in_range(const swarmik_robot *robot, int i, swarmik_real v)
{
    const swarmik_dh *j = &robot->joint[i];
    if (v >= j->qmin && v <= j->qmax) /* the common case, first: nothing to do */
        return v;
    if (!(robot->kind[i] & (SWARMIK_JOINT_PRISMATIC | SWARMIK_JOINT_UNLIMITED)) &&
        j->qmax - j->qmin >= SWARMIK_R(2) * R_PI) {
        if (v > j->qmax && v - SWARMIK_R(2) * R_PI >= j->qmin)
            v -= SWARMIK_R(2) * R_PI;
        else if (v < j->qmin && v + SWARMIK_R(2) * R_PI <= j->qmax)
            v += SWARMIK_R(2) * R_PI;
    }
    return keep_in_range(robot, i, v);
}

/*
 * A step that turns some joint by more than STEP_CAP radians (or moves it
 * that many metres) is scaled down to it: far from the answer the
 * Gauss-Newton step of a linearisation overshoots by turns, and the damping
 * would take several failed steps to learn that.  Measured as above: 6-D FK
 * passes 5-13 % fewer at the median and on the mean of the 7-DOF arms.
 */
#define STEP_CAP SWARMIK_R(1)
static void cap_step(int n, swarmik_real dq[])
{
    swarmik_real big = 0;
    int i;
    for (i = 0; i < n; i++)
        big = r_fabs(dq[i]) > big ? r_fabs(dq[i]) : big;
    if (big > STEP_CAP)
        for (i = 0; i < n; i++)
            dq[i] *= STEP_CAP / big;
}

static swarmik_status check_refine(const swarmik_robot *robot, const swarmik_real target[3],
                                   const swarmik_real q[], const swarmik_refine_config *cfg)
{
    int i;
    if (robot == NULL || target == NULL || q == NULL || cfg == NULL || robot->n < 1 ||
        robot->n > SWARMIK_MAX_JOINTS || cfg->max_iterations < 0 ||
        cfg->max_iterations > SWARMIK_MAX_ITERATIONS || !(cfg->tol >= 0) ||
        !(cfg->lambda0 > 0) || !r_finite(cfg->tol) || !r_finite(cfg->lambda0))
        return SWARMIK_EINVAL;
    for (i = 0; i < 3; i++)
        if (!r_finite(target[i]))
            return SWARMIK_ENOTFINITE;
    for (i = 0; i < robot->n; i++)
        if (!r_finite(q[i]))
            return SWARMIK_ENOTFINITE;
    return SWARMIK_OK;
}

/*
 * swarmik_refine with the caller's room for the folded chain: a pose
 * refinement of a position target lends its own, so that the two never
 * hold one each on the stack at once (1.6 KiB in double).
 */
static swarmik_status refine_position(const swarmik_robot *robot, const swarmik_real target[3],
                                      swarmik_real q[], const swarmik_refine_config *cfg,
                                      swarmik_refine_result *out, swarmik_fold *fold)
{
    chain_state pass[2], *cur = &pass[0], *trial = &pass[1], *t; /* swapped, not copied */
    swarmik_real J[SWARMIK_MAX_JOINTS][3], dq[SWARMIK_MAX_JOINTS], qt[SWARMIK_MAX_JOINTS];
    swarmik_real lambda, p[3], A[3][3], trace;
    swarmik_refine_result res;
    swarmik_status st = check_refine(robot, target, q, cfg);
    int i, n;
    if (st != SWARMIK_OK)
        return st;
    n = robot->n;
    for (i = 0; i < n; i++)
        q[i] = keep_in_range(robot, i, q[i]);
    fold->n = 0;
    if (robot->general)
        swarmik_fold_build(fold, robot);
    forward_pass(robot, fold, q, target, cur);
    res.evaluations = 1;
    res.iterations = 0;
    lambda = cfg->lambda0;
    trace = jacobian_normal(robot, cur, J, A);
    while (cur->err > cfg->tol && res.iterations < cfg->max_iterations && lambda < LAMBDA_MAX) {
        res.iterations++;
        if (!bounded_step(robot, q, (const swarmik_real(*)[3])J, (const swarmik_real(*)[3])A, trace,
                          cur->e, lambda, dq))
            break; /* every joint frozen on a limit, or J vanished: nothing moves */
        cap_step(n, dq);
        for (i = 0; i < n; i++)
            qt[i] = step_in_range(robot, i, q[i] + dq[i]);
        forward_pass(robot, fold, qt, target, trial);
        res.evaluations++;
        if (trial->err < cur->err) {
            for (i = 0; i < n; i++)
                q[i] = qt[i];
            t = cur;
            cur = trial;
            trial = t;
            trace = jacobian_normal(robot, cur, J, A);
            lambda = lambda * LAMBDA_DOWN > LAMBDA_MIN ? lambda * LAMBDA_DOWN : LAMBDA_MIN;
            if (cur->err > cfg->tol && cfg->abandon != NULL && cfg->abandon(cfg->abandon_ctx, q, n))
                break;
        } else {
            lambda *= LAMBDA_UP;
        }
    }
    /* Report the error the IK objective would give for q. */
    swarmik_fk_position(robot, q, p);
    res.error = swarmik_distance(p, target);
    res.evaluations++;
    res.converged = res.error <= cfg->tol;
    if (out != NULL)
        *out = res;
    return SWARMIK_OK;
}

swarmik_status swarmik_refine(const swarmik_robot *robot, const swarmik_real target[3],
                              swarmik_real q[], const swarmik_refine_config *cfg,
                              swarmik_refine_result *out)
{
    swarmik_fold fold;
    return refine_position(robot, target, q, cfg, out, &fold);

}


/* ---- pose and axis targets: the 6-row form ---- */

/* One FK pass for a pose target: the end transform, every axis and point, the residual. */
typedef struct pose_state {
    swarmik_real T[12];
    swarmik_real z[SWARMIK_MAX_JOINTS][3];
    swarmik_real o[SWARMIK_MAX_JOINTS][3];
    swarmik_real e[6];   /* p* - p, then w times the rotation vector */
    swarmik_real cost;   /* |e|: what LM lowers */
    swarmik_real f;      /* |p* - p| + w angle: the objective */
} pose_state;

/*
 * fast: the fast sine and cosine (LM's own passes; the reference FK judges
 * the answer), on the folded chain when there is one (refine_fold.h).
 */
static void pose_pass(const swarmik_ik *ik, const swarmik_fold *fold, const swarmik_real q[],
                      int fast, pose_state *ps)
{
    swarmik_real w[3], angle, pe = 0, c = 0;
    int r;
    if (fast && fold->n > 0)
        swarmik_fold_pass(fold, ik->robot, q, 1, ps->T, ps->z, ps->o);
    else if (fast)
        swarmik_fk_axes_fast(ik->robot, q, ps->T, ps->z, ps->o);
    else
        swarmik_fk_axes(ik->robot, q, ps->T, ps->z, ps->o);
    for (r = 0; r < 3; r++)
        ps->e[r] = ik->target[r] - ps->T[4 * r + 3];
    angle = ik->mode == SWARMIK_IK_POSE ? swarmik_rotation_error(ik->rot, ps->T, w)
                                        : swarmik_axis_error(ik->axis, ps->T, w);
    for (r = 0; r < 3; r++) {
        ps->e[3 + r] = ik->rot_weight * w[r];
        pe += ps->e[r] * ps->e[r];
    }
    for (r = 0; r < 6; r++)
        c += ps->e[r] * ps->e[r];
    ps->cost = r_sqrt(c);
    ps->f = r_sqrt(pe) + ik->rot_weight * angle;
}

/* Column i of the 6-row Jacobian (rotation rows weighted, and projected off z for an axis target). */
static void pose_jacobian(const swarmik_ik *ik, const pose_state *ps, swarmik_real J[][6])
{
    const swarmik_robot *robot = ik->robot;
    const swarmik_real zt[3] = {ps->T[2], ps->T[6], ps->T[10]};
    int i, r;
    for (i = 0; i < robot->n; i++) {
        const swarmik_real *z = ps->z[i];
        swarmik_real wz[3];
        if (robot->kind[i] & SWARMIK_JOINT_PRISMATIC) {
            for (r = 0; r < 3; r++) {
                J[i][r] = z[r];
                J[i][3 + r] = 0;
            }
            continue;
        }
        {
            swarmik_real dx = ps->T[3] - ps->o[i][0], dy = ps->T[7] - ps->o[i][1];
            swarmik_real dz = ps->T[11] - ps->o[i][2];
            J[i][0] = z[1] * dz - z[2] * dy;
            J[i][1] = z[2] * dx - z[0] * dz;
            J[i][2] = z[0] * dy - z[1] * dx;
        }
        for (r = 0; r < 3; r++)
            wz[r] = z[r];
        if (ik->mode == SWARMIK_IK_AXIS) {
            swarmik_real d = z[0] * zt[0] + z[1] * zt[1] + z[2] * zt[2];
            for (r = 0; r < 3; r++)
                wz[r] -= d * zt[r];
        }
        for (r = 0; r < 3; r++)
            J[i][3 + r] = ik->rot_weight * wz[r];
    }
}

/*
 * Solve the 6 x 6 SPD system A y = b by its LDL^T factors, as solve3 (the
 * lower triangle of A read); 0 when A is not numerically positive definite.
 * The textbook loops written out: the solve runs once per LM step, and the
 * loops' index work cost more than their arithmetic.
 */
static int solve_spd6(const swarmik_real A[6][6], const swarmik_real b[6], swarmik_real y[6])
{
    swarmik_real l10, l20, l21, l30, l31, l32, l40, l41, l42, l43, l50, l51;
    swarmik_real l52, l53, l54, d0, d1, d2, d3, d4, d5, r0, r1, r2;
    swarmik_real r3, r4, r5, z0, z1, z2, z3, z4, z5, u10, u20, u21;
    swarmik_real u30, u31, u32, u40, u41, u42, u43, u50, u51, u52, u53, u54;
    d0 = A[0][0];
    if (!(d0 > 0))
        return 0;
    r0 = SWARMIK_R(1) / d0;
    u10 = A[1][0];
    l10 = u10 * r0;
    u20 = A[2][0];
    l20 = u20 * r0;
    u30 = A[3][0];
    l30 = u30 * r0;
    u40 = A[4][0];
    l40 = u40 * r0;
    u50 = A[5][0];
    l50 = u50 * r0;
    d1 = A[1][1] - u10 * l10;
    if (!(d1 > 0))
        return 0;
    r1 = SWARMIK_R(1) / d1;
    u21 = A[2][1] - u20 * l10;
    l21 = u21 * r1;
    u31 = A[3][1] - u30 * l10;
    l31 = u31 * r1;
    u41 = A[4][1] - u40 * l10;
    l41 = u41 * r1;
    u51 = A[5][1] - u50 * l10;
    l51 = u51 * r1;
    d2 = A[2][2] - u20 * l20 - u21 * l21;
    if (!(d2 > 0))
        return 0;
    r2 = SWARMIK_R(1) / d2;
    u32 = A[3][2] - u30 * l20 - u31 * l21;
    l32 = u32 * r2;
    u42 = A[4][2] - u40 * l20 - u41 * l21;
    l42 = u42 * r2;
    u52 = A[5][2] - u50 * l20 - u51 * l21;
    l52 = u52 * r2;
    d3 = A[3][3] - u30 * l30 - u31 * l31 - u32 * l32;
    if (!(d3 > 0))
        return 0;
    r3 = SWARMIK_R(1) / d3;
    u43 = A[4][3] - u40 * l30 - u41 * l31 - u42 * l32;
    l43 = u43 * r3;
    u53 = A[5][3] - u50 * l30 - u51 * l31 - u52 * l32;
    l53 = u53 * r3;
    d4 = A[4][4] - u40 * l40 - u41 * l41 - u42 * l42 - u43 * l43;
    if (!(d4 > 0))
        return 0;
    r4 = SWARMIK_R(1) / d4;
    u54 = A[5][4] - u50 * l40 - u51 * l41 - u52 * l42 - u53 * l43;
    l54 = u54 * r4;
    d5 = A[5][5] - u50 * l50 - u51 * l51 - u52 * l52 - u53 * l53 - u54 * l54;
    if (!(d5 > 0))
        return 0;
    r5 = SWARMIK_R(1) / d5;
    z0 = b[0];
    z1 = b[1] - l10 * z0;
    z2 = b[2] - l20 * z0 - l21 * z1;
    z3 = b[3] - l30 * z0 - l31 * z1 - l32 * z2;
    z4 = b[4] - l40 * z0 - l41 * z1 - l42 * z2 - l43 * z3;
    z5 = b[5] - l50 * z0 - l51 * z1 - l52 * z2 - l53 * z3 - l54 * z4;
    y[5] = z5 * r5;
    y[4] = z4 * r4 - l54 * y[5];
    y[3] = z3 * r3 - l43 * y[4] - l53 * y[5];
    y[2] = z2 * r2 - l32 * y[3] - l42 * y[4] - l52 * y[5];
    y[1] = z1 * r1 - l21 * y[2] - l31 * y[3] - l41 * y[4] - l51 * y[5];
    y[0] = z0 * r0 - l10 * y[1] - l20 * y[2] - l30 * y[3] - l40 * y[4] - l50 * y[5];
    return 1;
}


/* The lower triangle of J W J^T over the free joints, and its trace. */
static swarmik_real pose_normal(int n, const swarmik_real J[][6], const unsigned char freej[],
                                swarmik_real A[6][6])
{
    swarmik_real a[21] = {0}; /* row-major lower triangle, in registers */
    int i, r, c, k;
    for (i = 0; i < n; i++) {
        const swarmik_real *j = J[i];
        if (!freej[i])
            continue;
        a[0] += j[0] * j[0];
        a[1] += j[1] * j[0];
        a[2] += j[1] * j[1];
        a[3] += j[2] * j[0];
        a[4] += j[2] * j[1];
        a[5] += j[2] * j[2];
        a[6] += j[3] * j[0];
        a[7] += j[3] * j[1];
        a[8] += j[3] * j[2];
        a[9] += j[3] * j[3];
        a[10] += j[4] * j[0];
        a[11] += j[4] * j[1];
        a[12] += j[4] * j[2];
        a[13] += j[4] * j[3];
        a[14] += j[4] * j[4];
        a[15] += j[5] * j[0];
        a[16] += j[5] * j[1];
        a[17] += j[5] * j[2];
        a[18] += j[5] * j[3];
        a[19] += j[5] * j[4];
        a[20] += j[5] * j[5];
    }
    for (r = 0, k = 0; r < 6; r++)
        for (c = 0; c <= r; c++)
            A[r][c] = a[k++];
    return a[0] + a[2] + a[5] + a[9] + a[14] + a[20];
}

/*
 * The damped step dq = W J^T (A + lambda' I)^-1 e, A = J W J^T of the free
 * joints given with its trace (lambda' = lambda trace / 6).
 */
static int pose_damped_step(int n, const swarmik_real J[][6], const unsigned char freej[],
                            const swarmik_real A[6][6], swarmik_real trace,
                            const swarmik_real e[6], swarmik_real lambda, swarmik_real dq[])
{
    swarmik_real D[6][6], y[6];
    int i, r, c;
    if (!(trace > 0))
        return 0;
    for (r = 0; r < 6; r++) {
        for (c = 0; c < r; c++)
            D[r][c] = A[r][c];
        D[r][r] = A[r][r] + lambda * trace / SWARMIK_R(6);
    }
    if (!solve_spd6((const swarmik_real(*)[6])D, e, y))
        return 0;
    for (i = 0; i < n; i++) {
        swarmik_real v = 0;
        for (r = 0; r < 6 && freej[i]; r++)
            v += J[i][r] * y[r];
        dq[i] = v;
    }
    return 1;
}

/*
 * As bounded_step, for the 6-row form.  A0 and trace0 are J J^T over all
 * joints, made once per Jacobian (an LM step that fails only changes lambda,
 * and the first round of the active set frees every joint); a round with a
 * joint frozen builds its own.
 */
static int pose_bounded_step(const swarmik_robot *robot, const swarmik_real q[],
                             const swarmik_real J[][6], const swarmik_real A0[6][6],
                             swarmik_real trace0, const swarmik_real e[6], swarmik_real lambda,
                             swarmik_real dq[])
{
    unsigned char freej[SWARMIK_MAX_JOINTS];
    swarmik_real A[6][6], trace;
    int round, n = robot->n;
    free_all(n, freej);
    if (!pose_damped_step(n, J, freej, A0, trace0, e, lambda, dq))
        return 0;
    for (round = 1; round <= n && freeze_blocked(robot, q, dq, freej); round++) {
        trace = pose_normal(n, J, freej, A);
        if (!pose_damped_step(n, J, freej, (const swarmik_real(*)[6])A, trace, e, lambda, dq))
            return 0;
    }
    return 1;
}

swarmik_status swarmik_refine_pose(const swarmik_ik *ik, swarmik_real q[],
                                   const swarmik_refine_config *cfg, swarmik_refine_result *out)
{
    pose_state cur, trial; /* about 1 KiB each in double: stack, no heap */
    swarmik_fold fold;     /* about 1.7 KiB in double */
    swarmik_real J[SWARMIK_MAX_JOINTS][6], dq[SWARMIK_MAX_JOINTS], qt[SWARMIK_MAX_JOINTS];
    swarmik_real A[6][6], trace, mark, floor;
    unsigned char all[SWARMIK_MAX_JOINTS];
    swarmik_refine_result res;
    swarmik_real lambda;
    swarmik_status st;
    int i, n;
    if (ik == NULL)
        return SWARMIK_EINVAL;
    if (ik->mode == SWARMIK_IK_POSITION)
        return refine_position(ik->robot, ik->target, q, cfg, out, &fold);
    st = check_refine(ik->robot, ik->target, q, cfg);
    if (st != SWARMIK_OK)
        return st;
    n = ik->robot->n;
    for (i = 0; i < n; i++)
        q[i] = keep_in_range(ik->robot, i, q[i]);
    fold.n = 0;
    if (ik->robot->general)
        swarmik_fold_build(&fold, ik->robot);
    pose_pass(ik, &fold, q, 1, &cur);
    res.evaluations = 1;
    res.iterations = 0;
    lambda = cfg->lambda0;
    free_all(n, all);
    pose_jacobian(ik, &cur, J);
    trace = pose_normal(n, (const swarmik_real(*)[6])J, all, A);
    mark = cur.cost;
    floor = POSE_STALL_FLOOR * ik->robot->reach_radius;
    while (cur.f > cfg->tol && res.iterations < cfg->max_iterations && lambda < LAMBDA_MAX) {
        if (res.iterations > 0 && res.iterations % POSE_STALL_WINDOW == 0) {
            if (!(cur.cost <= POSE_STALL_RATIO * mark) && cur.cost > floor)
                break; /* stalled: a local minimum, or a crawl no budget would finish */
            mark = cur.cost;
        }
        res.iterations++;
        if (!pose_bounded_step(ik->robot, q, (const swarmik_real(*)[6])J,
                               (const swarmik_real(*)[6])A, trace, cur.e, lambda, dq))
            break;
        cap_step(n, dq);
        for (i = 0; i < n; i++)
            qt[i] = step_in_range(ik->robot, i, q[i] + dq[i]);
        pose_pass(ik, &fold, qt, 1, &trial);
        res.evaluations++;
        if (trial.cost < cur.cost) {
            for (i = 0; i < n; i++)
                q[i] = qt[i];
            cur = trial;
            pose_jacobian(ik, &cur, J);
            trace = pose_normal(n, (const swarmik_real(*)[6])J, all, A);
            lambda = lambda * LAMBDA_DOWN > LAMBDA_MIN ? lambda * LAMBDA_DOWN : LAMBDA_MIN;
            if (cur.f > cfg->tol && cfg->abandon != NULL && cfg->abandon(cfg->abandon_ctx, q, n))
                break;
        } else {
            lambda *= POSE_LAMBDA_UP;
        }
    }
    pose_pass(ik, &fold, q, 0, &trial); /* the objective by the reference FK */
    res.evaluations++;
    res.error = trial.f;
    res.converged = res.error <= cfg->tol;
    if (out != NULL)
        *out = res;
    return SWARMIK_OK;
}

/* ---- redundancy: null-space steps towards a preferred point ---- */

/* h(q) = sum ((q_j - ref_j) / scale_j)^2 */
static swarmik_real preference_cost(int n, const swarmik_real q[], const swarmik_real ref[],
                                    const swarmik_real scale[])
{
    swarmik_real h = 0;
    int i;
    for (i = 0; i < n; i++) {
        swarmik_real d = (q[i] - ref[i]) / scale[i];
        h += d * d;
    }
    return h;
}

/*
 * The step to the point nearest ref on the tangent space at q (scaled
 * units): dq = -S (d - Js^T (Js Js^T)^-1 Js d), d = S^-1 (q - ref).  A tiny
 * damping keeps the 3 x 3 system solvable near a singularity; the
 * re-convergence after the step makes up for it.  0: no step (J vanished).
 */
static int null_space_step(int n, const swarmik_real J[][3], const swarmik_real q[],
                           const swarmik_real ref[], const swarmik_real scale[], swarmik_real dq[])
{
    swarmik_real Js[SWARMIK_MAX_JOINTS][3], d[SWARMIK_MAX_JOINTS];
    swarmik_real A[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}}, b[3] = {0, 0, 0}, y[3], trace;
    int i, r, c;
    for (i = 0; i < n; i++) {
        d[i] = (q[i] - ref[i]) / scale[i];
        for (r = 0; r < 3; r++) {
            Js[i][r] = J[i][r] * scale[i];
            b[r] += Js[i][r] * d[i];
        }
        for (r = 0; r < 3; r++)
            for (c = 0; c <= r; c++)
                A[r][c] += Js[i][r] * Js[i][c];
    }
    trace = A[0][0] + A[1][1] + A[2][2];
    if (!(trace > 0))
        return 0;
    for (r = 0; r < 3; r++) {
        A[r][r] += SWARMIK_REAL_EPSILON * trace;
        for (c = r + 1; c < 3; c++)
            A[r][c] = A[c][r];
    }
    if (!solve3((const swarmik_real(*)[3])A, b, y))
        return 0;
    for (i = 0; i < n; i++)
        dq[i] = -scale[i] * (d[i] - (Js[i][0] * y[0] + Js[i][1] * y[1] + Js[i][2] * y[2]));
    return 1;
}

/* Measured on a 1000-point path of 0.7-degree steps (--follow, prefer nearest): without
 * this rule 19.1 FK passes per row, with it 12.1, the answers as near the start (the
 * mean largest joint change 0.54293 degrees both ways).  A round whose predicted gain
 * (the step's first-order shortening of the distance) is below it is not made: 7.8
 * passes a row there, the mean largest joint change 0.54593 degrees (prefer none:
 * 0.54594). */
#define TOWARD_GAIN SWARMIK_R(1e-3)
/*
 * One round: a null-space step (halved up to 3 times), re-converged.  0: q
 * did not move; 1: it moved; 2: it moved by a crawl (less than TOWARD_GAIN
 * of its distance to ref nearer), the last round worth making.
 */
static int toward_round(const swarmik_robot *robot, const swarmik_real target[3], swarmik_real q[],
                        const swarmik_real ref[], const swarmik_real scale[],
                        const swarmik_refine_config *cfg, swarmik_real *bound,
                        swarmik_refine_result *res)
{
    chain_state cs;
    swarmik_real J[SWARMIK_MAX_JOINTS][3], dq[SWARMIK_MAX_JOINTS], qt[SWARMIK_MAX_JOINTS];
    swarmik_real alpha = 1, h0, h1, big = 0, gain = 0;
    swarmik_refine_result rr;
    int i, k, n = robot->n;
    /* Only the direction of the step and a bound come from this pass (the
     * re-convergence below judges the answer): the fast sine and cosine. */
    forward_pass(robot, NULL, q, target, &cs);
    res->evaluations++;
    if (*bound < 0) { /* the first round: never worse than the answer given, nor than cfg->tol */
        *bound = cs.err > cfg->tol ? cs.err : cfg->tol;
        res->error = cs.err;
    }
    jacobian(robot, &cs, J);
    if (!null_space_step(n, (const swarmik_real(*)[3])J, q, ref, scale, dq))
        return 0;
    for (i = 0; i < n; i++) {
        swarmik_real rel = r_fabs(dq[i]) / scale[i];
        big = rel > big ? rel : big;
        gain += rel * rel;
    }
    h0 = preference_cost(n, q, ref, scale);
    /* The full step would shorten the scaled distance sqrt(h) to about
     * sqrt(h0 - |S^-1 dq|^2) (dq is the projection of d onto the null space,
     * orthogonal to what is left): a round that gains no more than
     * sqrt(epsilon) in that distance is not worth its re-convergence. */
    gain = r_sqrt(h0) - r_sqrt(h0 > gain ? h0 - gain : 0);
    if (!(big > r_sqrt(SWARMIK_REAL_EPSILON)) || !(gain > r_sqrt(SWARMIK_REAL_EPSILON)))
        return 0; /* at the preferred point already, as far as the precision tells */
    if (!(gain > TOWARD_GAIN * r_sqrt(h0)))
        return 0; /* the round would be a crawl: not worth its re-convergence */
    for (k = 0; k < 4; k++) {
        if (k > 0)
            alpha *= SWARMIK_R(0.5); /* halve the step for the next try */
        for (i = 0; i < n; i++)
            qt[i] = keep_in_range(robot, i, q[i] + alpha * dq[i]);
        if (swarmik_refine(robot, target, qt, cfg, &rr) != SWARMIK_OK)
            return 0;
        res->evaluations += rr.evaluations;
        res->iterations += rr.iterations;
        h1 = preference_cost(n, qt, ref, scale);
        if (rr.error <= *bound && h1 < h0) {
            for (i = 0; i < n; i++)
                q[i] = qt[i];
            res->error = rr.error;
            /* measured progress: a round that brought q less than TOWARD_GAIN of its
             * distance nearer is a crawl, and the next would be one too */
            return r_sqrt(h0) - r_sqrt(h1) > TOWARD_GAIN * r_sqrt(h0) ? 1 : 2;
        }
    }
    return 0;
}

swarmik_status swarmik_refine_toward(const swarmik_robot *robot, const swarmik_real target[3],
                                     swarmik_real q[], const swarmik_real ref[],
                                     const swarmik_real scale[], const swarmik_refine_config *cfg,
                                     swarmik_refine_result *out)
{
    swarmik_refine_result res;
    swarmik_real p[3], bound = -1;
    swarmik_status st = check_refine(robot, target, q, cfg);
    int i, round, moved = 0;
    if (st != SWARMIK_OK)
        return st;
    if (ref == NULL || scale == NULL)
        return SWARMIK_EINVAL;
    for (i = 0; i < robot->n; i++) {
        if (!r_finite(ref[i]) || !r_finite(scale[i]))
            return SWARMIK_ENOTFINITE;
        if (!(scale[i] > 0))
            return SWARMIK_EINVAL;
        q[i] = keep_in_range(robot, i, q[i]);
    }
    res.evaluations = 0;
    res.iterations = 0;
    res.error = 0; /* the first round sets it (bound < 0 there); clang-tidy cannot see that */
    for (round = 0; round < SWARMIK_REFINE_TOWARD_ROUNDS; round++) {
        int r = toward_round(robot, target, q, ref, scale, cfg, &bound, &res);
        moved |= r != 0;
        if (r != 1)
            break;
    }
    if (moved) { /* report the error the IK objective gives for q */
        swarmik_fk_position(robot, q, p);
        res.error = swarmik_distance(p, target);
        res.evaluations++;
    }
    res.converged = res.error <= cfg->tol;
    if (out != NULL)
        *out = res;
    return SWARMIK_OK;
}
