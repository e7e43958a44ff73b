/* ik.c - position IK as a problem: objective, incremental form, refinement, verdict. */
#include <stddef.h>
#include <stdint.h>
#include "swarmik/ik.h"
#include "swarmik/kinematics.h"
#include "swarmik/nullspace.h"
#include "swarmik/refine.h"
#include "rmath.h"
#include "chain.h"
#include "fasttrig.h"
#include "rotation.h"
#include "simd.h"

/*
 * The IK cache of a point q of n joints:
 *   cache[2k], cache[2k+1]     cos and sin of joint k's angle (k < n)
 *   cache[2n + 3k .. +2]       P_k, the chain state after joints n-1..k (k <= n,
 *                              P_n = 0); kept only where a move starts from it
 *                              (!SWARMIK_BIG_CORE, chain_move)
 * A move of joint j changes the pair j and P_0..P_j only.
 */
#define PAIRS(c) (c)
#define POINTS(c, n) ((swarmik_real(*)[3])((c) + 2 * (n)))
#define CPOINTS(c, n) ((const swarmik_real(*)[3])((c) + 2 * (n)))

static inline swarmik_real distance_to_target(const swarmik_ik *ik, const swarmik_real p[3])
{
    /* swarmik_distance's arithmetic, inline */
    swarmik_real dx = p[0] - ik->target[0], dy = p[1] - ik->target[1], dz = p[2] - ik->target[2];
    swarmik_real f = r_sqrt(dx * dx + dy * dy + dz * dz);
    return f == f ? f : R_HUGE; /* as swarmik_problem_eval does */
}

swarmik_real swarmik_ik_objective_fast(void *ctx, const swarmik_real q[], int dim)
{
    const swarmik_ik *ik = (const swarmik_ik *)ctx;
    swarmik_real p[3];
    (void)dim;
    swarmik_fk_position_fast(ik->robot, q, p);
    return swarmik_distance(p, ik->target);
}

#if SWARMIK_BIG_CORE
/*
 * The chain n-1..0 with the cached pairs, joint j's from scratch (j < 0:
 * none): swarmik_fk_position_fast's steps from P_n = 0, the objective's bits.
 */
static inline swarmik_real chain_pairs(const swarmik_ik *ik, const swarmik_real cache[], int j,
                                       const swarmik_real scratch[])
{
    const swarmik_robot *robot = ik->robot;
    swarmik_real p[3] = {0, 0, 0};
    int i;
    for (i = robot->n - 1; i >= 0; i--) {
        const swarmik_real *pair = (i == j ? scratch : cache) + 2 * i; /* a select, no branch */
        swarmik_chain_joint(robot, i, pair[0], pair[1], &p[0], &p[1], &p[2]);
    }
    return distance_to_target(ik, p);
}

static swarmik_real chain_all(const swarmik_ik *ik, swarmik_real cache[])
{
    return chain_pairs(ik, PAIRS(cache), -1, NULL);
}
#else
static swarmik_real chain_all(const swarmik_ik *ik, swarmik_real cache[])
{
    int n = ik->robot->n;
    swarmik_real (*pts)[3] = POINTS(cache, n);
    pts[n][0] = pts[n][1] = pts[n][2] = 0;
    swarmik_fk_chain(ik->robot, PAIRS(cache), n - 1, NULL, pts[n], pts);
    return distance_to_target(ik, pts[0]);
}
#endif

static swarmik_real ik_full(void *ctx, const swarmik_real q[], int dim, swarmik_real cache[])
{
    const swarmik_ik *ik = (const swarmik_ik *)ctx;
    (void)dim;
    swarmik_fk_trig(ik->robot, q, PAIRS(cache));
    return chain_all(ik, cache);
}

static swarmik_real ik_full_fast(void *ctx, const swarmik_real q[], int dim, swarmik_real cache[])
{
    const swarmik_ik *ik = (const swarmik_ik *)ctx;
    (void)dim;
    swarmik_fk_trig_fast(ik->robot, q, PAIRS(cache));
    return chain_all(ik, cache);
}

/*
 * f after joint j's new pair (already in scratch).  Joints j..0 from the
 * cached P_{j+1} are the fewest steps (P_0..P_j into scratch), but on a core
 * that predicts branches (SWARMIK_BIG_CORE, simd.h) their loop, stopping at
 * a random j, mispredicts its exit on most moves (cachegrind: about one a
 * move), which costs more than the steps saved: there the whole chain runs,
 * n steps for every j, with the cached pairs elsewhere, and no P is kept.
 * Above j it redoes P_{n-1}..P_{j+1} bit for bit (the same steps on the
 * same pairs made them), so f is the same bits either way.
 */
static inline swarmik_real chain_move(const swarmik_ik *ik, const swarmik_real cache[], int j,
                                      swarmik_real scratch[])
{
#if SWARMIK_BIG_CORE
    return chain_pairs(ik, PAIRS(cache), j, scratch);
#else
    int n = ik->robot->n;
    swarmik_real (*pts)[3] = POINTS(scratch, n);
    swarmik_chain_from(ik->robot, PAIRS(cache), j, &scratch[2 * j], CPOINTS(cache, n)[j + 1], pts);
    return distance_to_target(ik, pts[0]);
#endif
}

static swarmik_real ik_move(void *ctx, const swarmik_real q[], int dim, const swarmik_real cache[],
                            int j, swarmik_real scratch[])
{
    const swarmik_ik *ik = (const swarmik_ik *)ctx;
    swarmik_real th = q[j] + ik->robot->joint[j].theta_offset;
    (void)dim;
    scratch[2 * j] = r_cos(th);
    scratch[2 * j + 1] = r_sin(th);
    return chain_move(ik, cache, j, scratch);
}

static swarmik_real ik_move_fast(void *ctx, const swarmik_real q[], int dim,
                                 const swarmik_real cache[], int j, swarmik_real scratch[])
{
    const swarmik_ik *ik = (const swarmik_ik *)ctx;
    (void)dim;
    swarmik_sincos_fast(q[j] + ik->robot->joint[j].theta_offset, &scratch[2 * j + 1],
                        &scratch[2 * j]);
    return chain_move(ik, cache, j, scratch);
}

static void ik_accept(void *ctx, int dim, int j, const swarmik_real scratch[], swarmik_real cache[])
{
    (void)dim;
    cache[2 * j] = scratch[2 * j];
    cache[2 * j + 1] = scratch[2 * j + 1];
#if SWARMIK_BIG_CORE
    (void)ctx;
#else
    {
        const swarmik_ik *ik = (const swarmik_ik *)ctx;
        int n = ik->robot->n, k;
        for (k = 2 * n; k < 2 * n + 3 * (j + 1); k++)
            cache[k] = scratch[k];
    }
#endif
}

static const swarmik_incremental ik_incremental = {ik_full, ik_move, ik_accept};
static const swarmik_incremental ik_incremental_fast = {ik_full_fast, ik_move_fast, ik_accept};

/*
 * The batch hook: the FK of IK_LANES points side by side, structure of
 * arrays, every loop over the lanes of fixed length so that gcc vectorises
 * it (SSE2 at plain -O2: 2 doubles or 4 floats a register; gcc 12's -O2
 * vectorises loops of constant trip count).  Each lane does exactly the
 * scalar path's arithmetic (swarmik_sincos_fast, swarmik_chain_joint,
 * swarmik_distance) in its order: the same bits as the objective.  The
 * sines and cosines of all joints come first (they do not depend on the
 * chain), then the chain.  Only the table lookup is lane by lane (SSE2 has
 * no gather).  A lane with an angle outside the fast range (or NaN) is
 * computed on 0 meanwhile and then redone whole by the scalar objective,
 * which takes libm there.  Robots with more than the paper's chain
 * (general) get no batch hook.
 */
#define IK_LANES 16

/* The reduction and polynomials of swarmik_sincos_fast, lane by lane; bad[k]
 * becomes nonzero for a lane with an angle outside the fast range (or NaN),
 * whose values here are then meaningless (ik_batch_lanes redoes it). */
SWARMIK_LANES_INLINE void reduce_lanes(const swarmik_real t[IK_LANES], swarmik_real shifted[IK_LANES],
                         swarmik_real sr[IK_LANES], swarmik_real cm1[IK_LANES],
                         swarmik_real bad[IK_LANES])
{
    int k;
    for (k = 0; k < IK_LANES; k++) {
        swarmik_real sh, f, r, z;
        /* a select of bad alone, no branch around the arithmetic: that one
         * the vectoriser takes as a mask */
        bad[k] = r_fabs(t[k]) <= FT_RANGE ? bad[k] : SWARMIK_R(1);
        sh = t[k] * FT_32OPI + FT_SHIFTER;
        f = sh - FT_SHIFTER;
        r = ((t[k] - f * FT_P1) - f * FT_P2) - f * FT_P3;
        z = r * r;
        shifted[k] = sh;
        sr[k] = poly_sin(r, z);
        cm1[k] = poly_cos_m1(z);
    }
}

/*
 * The table's sin and cos of k pi/32 for each lane's k, read from the low
 * bits of the shifted value k + 1.5 * 2^52 (2^23 in float): they are k mod
 * 64, as the scalar path's (long)fk & 63, for every |k| below 2^51 (2^22), and
 * some entry (never out of bounds) for a bad lane.
 */
#ifdef SWARMIK_REAL_FLOAT
typedef uint32_t ik_bits;
#else
typedef uint64_t ik_bits;
#endif
SWARMIK_LANES_INLINE void table_lanes(const swarmik_real shifted[IK_LANES], swarmik_real ts[IK_LANES],
                        swarmik_real tc[IK_LANES])
{
    int k;
    for (k = 0; k < IK_LANES; k++) {
        union { /* C99 6.5.2.3: the bytes reinterpreted (string.h's memcpy is no
                 * freestanding header) */
            swarmik_real r;
            ik_bits b;
        } u;
        u.r = shifted[k];
        ts[k] = swarmik_ft_table[u.b & 63u][0];
        tc[k] = swarmik_ft_table[u.b & 63u][1];
    }
}

/* swarmik_sincos_fast's last step and swarmik_chain_joint on every lane. */
SWARMIK_LANES_INLINE void joint_lanes(const swarmik_robot *robot, int i, const swarmik_real ts[IK_LANES],
                        const swarmik_real tc[IK_LANES], const swarmik_real sr[IK_LANES],
                        const swarmik_real cm1[IK_LANES], swarmik_real x[IK_LANES],
                        swarmik_real y[IK_LANES], swarmik_real z[IK_LANES])
{
    const swarmik_real a = robot->joint[i].a, d = robot->joint[i].d;
    const swarmik_real ca = robot->cos_alpha[i], sa = robot->sin_alpha[i];
    int k;
    for (k = 0; k < IK_LANES; k++) {
        swarmik_real s = ts[k] + (ts[k] * cm1[k] + tc[k] * sr[k]);
        swarmik_real c = tc[k] + (tc[k] * cm1[k] - ts[k] * sr[k]);
        swarmik_real ux = x[k] + a;
        swarmik_real uy = ca * y[k] - sa * z[k];
        swarmik_real uz = sa * y[k] + ca * z[k] + d;
        x[k] = c * ux - s * uy;
        y[k] = s * ux + c * uy;
        z[k] = uz;
    }
}

/* Points 0..m-1 (m <= IK_LANES) of the batch at q: value j of point k at
 * q[j * stride + k]. */
SWARMIK_LANES_INLINE void ik_batch_lanes(const swarmik_ik *ik, const swarmik_real *q, int stride, int m,
                           swarmik_real f[])
{
    const swarmik_robot *robot = ik->robot;
    const int n = robot->n;
    /* one joint at a time, last to first: a few lanes' worth of stack */
    swarmik_real th[IK_LANES], sh[IK_LANES], sr[IK_LANES], cm1[IK_LANES], ts[IK_LANES], tc[IK_LANES];
    swarmik_real x[IK_LANES], y[IK_LANES], z[IK_LANES], bad[IK_LANES];
    int i, k;
    for (k = 0; k < IK_LANES; k++)
        x[k] = y[k] = z[k] = bad[k] = 0;
    for (i = n - 1; i >= 0; i--) {
        const swarmik_real off = robot->joint[i].theta_offset, *qi = q + (long)i * stride;
        if (m == IK_LANES)
            for (k = 0; k < IK_LANES; k++)
                th[k] = qi[k] + off;
        else
            for (k = 0; k < IK_LANES; k++)
                th[k] = qi[k < m ? k : 0] + off; /* idle lanes redo the first point */
        reduce_lanes(th, sh, sr, cm1, bad);
        table_lanes(sh, ts, tc);
        joint_lanes(robot, i, ts, tc, sr, cm1, x, y, z);
    }
    for (k = 0; k < m; k++) {
        if (bad[k] != 0) {
            swarmik_real qk[SWARMIK_MAX_JOINTS], p[3]; /* swarmik_ik_objective_fast */
            for (i = 0; i < n; i++)
                qk[i] = q[(long)i * stride + k];
            swarmik_fk_position_fast(robot, qk, p);
            f[k] = swarmik_distance(p, ik->target);
        } else {
            swarmik_real dx = x[k] - ik->target[0], dy = y[k] - ik->target[1], dz = z[k] - ik->target[2];
            f[k] = r_sqrt(dx * dx + dy * dy + dz * dz);
        }
    }
}

/* All points of the batch, IK_LANES at a time. */
SWARMIK_LANES_INLINE void ik_batch_all(const swarmik_ik *ik, const swarmik_real *x, int stride,
                                       int count, swarmik_real f[])
{
    int b;
    for (b = 0; b < count; b += IK_LANES)
        ik_batch_lanes(ik, x + b, stride, count - b < IK_LANES ? count - b : IK_LANES, f + b);
}

#if SWARMIK_DISPATCH_AVX2
/* The same loops for AVX2 (simd.h). */
SWARMIK_TARGET_AVX2 static void ik_batch_avx2(const swarmik_ik *ik, const swarmik_real *x,
                                              int stride, int count, swarmik_real f[])
{
    ik_batch_all(ik, x, stride, count, f);
}
#endif

static void ik_batch_fast(void *ctx, const swarmik_real *x, int stride, int count, int dim,
                          swarmik_real f[])
{
    const swarmik_ik *ik = (const swarmik_ik *)ctx;
    (void)dim;
#if SWARMIK_DISPATCH_AVX2
    if (swarmik_cpu_avx2()) {
        ik_batch_avx2(ik, x, stride, count, f);
        return;
    }
#endif
    ik_batch_all(ik, x, stride, count, f);
}

swarmik_real swarmik_ik_objective(void *ctx, const swarmik_real q[], int dim)
{
    const swarmik_ik *ik = (const swarmik_ik *)ctx;
    swarmik_real p[3];
    (void)dim;
    swarmik_fk_position(ik->robot, q, p);
    return swarmik_distance(p, ik->target);
}

/* The refine hook: bounded Levenberg-Marquardt (refine.c). */
static swarmik_status ik_refine(void *ctx, swarmik_real q[], int dim, const swarmik_refine_config *cfg,
                                swarmik_refine_result *out)
{
    const swarmik_ik *ik = (const swarmik_ik *)ctx;
    (void)dim;
    return swarmik_refine(ik->robot, ik->target, q, cfg, out);
}

/* The prefer hook: null-space steps towards ref (refine.c), or up the manipulability
 * (nullspace.c). */
static swarmik_status ik_prefer(void *ctx, swarmik_real q[], int dim, swarmik_prefer prefer,
                                const swarmik_real ref[], const swarmik_real scale[],
                                const swarmik_refine_config *cfg, swarmik_refine_result *out)
{
    const swarmik_ik *ik = (const swarmik_ik *)ctx;
    (void)dim;
    if (prefer == SWARMIK_PREFER_MANIPULABILITY)
        return swarmik_nullspace_prefer(ik, q, prefer, ref, scale, cfg, out);
    return swarmik_refine_toward(ik->robot, ik->target, q, ref, scale, cfg, out);
}

/* The prefer hook of pose and axis targets: null-space steps of the 6- or 5-row task. */
static swarmik_status pose_prefer(void *ctx, swarmik_real q[], int dim, swarmik_prefer prefer,
                                  const swarmik_real ref[], const swarmik_real scale[],
                                  const swarmik_refine_config *cfg, swarmik_refine_result *out)
{
    (void)dim;
    return swarmik_nullspace_prefer((const swarmik_ik *)ctx, q, prefer, ref, scale, cfg, out);
}

swarmik_status swarmik_ik_init(swarmik_ik *ik, const swarmik_robot *robot,
                               const swarmik_real target[3], swarmik_problem *problem)
{
    int i;
    if (ik == NULL || robot == NULL || target == NULL || problem == NULL || robot->n < 1)
        return SWARMIK_EINVAL;
    if (robot->n > SWARMIK_MAX_JOINTS)
        return SWARMIK_ETOOBIG;
    for (i = 0; i < 3; i++) {
        if (!r_finite(target[i]))
            return SWARMIK_ENOTFINITE;
        ik->target[i] = target[i];
    }
    ik->robot = robot;
    for (i = 0; i < robot->n; i++) {
        ik->lo[i] = robot->joint[i].qmin;
        ik->hi[i] = robot->joint[i].qmax;
    }
    ik->mode = SWARMIK_IK_POSITION;
    for (i = 0; i < 9; i++)
        ik->rot[i] = (i % 4 == 0) ? SWARMIK_R(1) : SWARMIK_R(0);
    ik->axis[0] = ik->axis[1] = 0;
    ik->axis[2] = 1;
    ik->rot_weight = 0;
    /* The fast sin/cos path: within 2 ulp of libm (fasttrig.h), and what
     * brings ABC and PSO within their time targets. */
    swarmik_problem_init(problem, swarmik_ik_objective_fast, ik, robot->n, ik->lo, ik->hi);
    /* The cached chain is the paper's (no base, tool, fixed transforms, prismatic or
     * modified joints): other robots are evaluated whole. */
    problem->incremental = robot->general ? NULL : &ik_incremental_fast;
    problem->batch = robot->general ? NULL : ik_batch_fast;
    problem->refine = ik_refine;
    problem->prefer = ik_prefer;
    return SWARMIK_OK;
}

void swarmik_ik_use_libm(swarmik_problem *problem)
{
    if (problem == NULL)
        return;
    problem->objective = swarmik_ik_objective;
    problem->batch = NULL; /* its lanes use the fast sin/cos */
    if (problem->incremental != NULL)
        problem->incremental = &ik_incremental;
}

swarmik_ik_verdict swarmik_ik_judge(const swarmik_ik *ik, swarmik_real error, swarmik_real tol)
{
    if (swarmik_robot_beyond_reach(ik->robot, ik->target))
        return SWARMIK_IK_UNREACHABLE;
    if (tol > 0 && !(error <= tol))
        return SWARMIK_IK_NOT_CONVERGED;
    return SWARMIK_IK_OK;
}

const char *swarmik_ik_verdict_name(swarmik_ik_verdict verdict)
{
    switch (verdict) {
    case SWARMIK_IK_OK: return "ok";
    case SWARMIK_IK_NOT_CONVERGED: return "not_converged";
    case SWARMIK_IK_UNREACHABLE: return "unreachable";
    case SWARMIK_IK_JUMP: return "jump";
    case SWARMIK_IK_TOO_FAST: return "too_fast";
    case SWARMIK_IK_COLLISION: return "collision";
    }
    return "unknown";
}

/* The tool's transform by the reference FK (robot.h's 12 reals). */
static void tool_transform(const swarmik_robot *robot, const swarmik_real q[], swarmik_real T[12])
{
    swarmik_real pose[16];
    int i;
    swarmik_fk_pose(robot, q, pose);
    for (i = 0; i < 12; i++)
        T[i] = pose[i];
}

static void pose_errors(const swarmik_ik *ik, const swarmik_real q[], swarmik_real *position,
                        swarmik_real *rotation)
{
    swarmik_real T[12], p[3];
    tool_transform(ik->robot, q, T);
    p[0] = T[3], p[1] = T[7], p[2] = T[11];
    *position = swarmik_distance(p, ik->target);
    *rotation = ik->mode == SWARMIK_IK_POSE ? swarmik_rotation_error(ik->rot, T, NULL)
                                            : swarmik_axis_error(ik->axis, T, NULL);
}

/* f = |p - p*| + w angle: the swarm solvers' objective for pose and axis targets. */
static swarmik_real pose_objective(void *ctx, const swarmik_real q[], int dim)
{
    const swarmik_ik *ik = (const swarmik_ik *)ctx;
    swarmik_real pe, re;
    (void)dim;
    pose_errors(ik, q, &pe, &re);
    return pe + ik->rot_weight * re;
}

static swarmik_status pose_refine(void *ctx, swarmik_real q[], int dim, const swarmik_refine_config *cfg,
                                  swarmik_refine_result *out)
{
    (void)dim;
    return swarmik_refine_pose((const swarmik_ik *)ctx, q, cfg, out);
}

/* The position part of either init, then the pose objective and its hooks. */
static swarmik_status init_oriented(swarmik_ik *ik, const swarmik_robot *robot, const swarmik_real position[3],
                                    const swarmik_real v[], int len, swarmik_real rot_weight,
                                    swarmik_problem *problem)
{
    swarmik_real norm = 0;
    int i;
    swarmik_status st = swarmik_ik_init(ik, robot, position, problem);
    if (st != SWARMIK_OK)
        return st;
    if (v == NULL || !r_finite(rot_weight) || !(rot_weight > 0))
        return SWARMIK_EINVAL;
    for (i = 0; i < len; i++) {
        if (!r_finite(v[i]))
            return SWARMIK_ENOTFINITE;
        norm += v[i] * v[i];
    }
    norm = r_sqrt(norm);
    if (!(norm > 0) || !r_finite(norm))
        return SWARMIK_EINVAL;
    ik->rot_weight = rot_weight;
    if (len == 4) {
        swarmik_real quat[4];
        for (i = 0; i < 4; i++)
            quat[i] = v[i] / norm;
        ik->mode = SWARMIK_IK_POSE;
        swarmik_quat_rotation(quat, ik->rot);
    } else {
        for (i = 0; i < 3; i++)
            ik->axis[i] = v[i] / norm;
        ik->mode = SWARMIK_IK_AXIS;
    }
    problem->objective = pose_objective;
    problem->incremental = NULL;
    problem->batch = NULL; /* the batch hook is position error only */
    problem->refine = pose_refine;
    problem->prefer = pose_prefer;
    return SWARMIK_OK;
}

swarmik_status swarmik_ik_init_pose(swarmik_ik *ik, const swarmik_robot *robot,
                                    const swarmik_real position[3], const swarmik_real quat[4],
                                    swarmik_real rot_weight, swarmik_problem *problem)
{
    return init_oriented(ik, robot, position, quat, 4, rot_weight, problem);
}

swarmik_status swarmik_ik_init_axis(swarmik_ik *ik, const swarmik_robot *robot,
                                    const swarmik_real position[3], const swarmik_real axis[3],
                                    swarmik_real rot_weight, swarmik_problem *problem)
{
    return init_oriented(ik, robot, position, axis, 3, rot_weight, problem);
}

void swarmik_ik_errors(const swarmik_ik *ik, const swarmik_real q[], swarmik_real *position,
                       swarmik_real *rotation)
{
    if (ik->mode == SWARMIK_IK_POSITION) {
        swarmik_real p[3];
        swarmik_fk_position(ik->robot, q, p); /* swarmik_ik_objective's arithmetic */
        *position = swarmik_distance(p, ik->target);
        *rotation = 0;
        return;
    }
    pose_errors(ik, q, position, rotation);
}

swarmik_real swarmik_ik_objective_tol(const swarmik_ik *ik, swarmik_real tol, swarmik_real tol_rot)
{
    swarmik_real r;
    if (ik->mode == SWARMIK_IK_POSITION)
        return tol;
    r = ik->rot_weight * tol_rot;
    return tol_rot > 0 && (tol <= 0 || r < tol) ? r : tol;
}

swarmik_ik_verdict swarmik_ik_assess(const swarmik_ik *ik, const swarmik_real q[], swarmik_real f,
                                     swarmik_real tol, swarmik_real tol_rot,
                                     swarmik_real *position, swarmik_real *rotation)
{
    swarmik_ik_verdict v;
    if (ik->mode == SWARMIK_IK_POSITION) {
        *position = f;
        *rotation = 0;
        return swarmik_ik_judge(ik, f, tol);
    }
    pose_errors(ik, q, position, rotation);
    v = swarmik_ik_judge(ik, *position, tol);
    if (v == SWARMIK_IK_OK && tol_rot > 0 && !(*rotation <= tol_rot))
        v = SWARMIK_IK_NOT_CONVERGED;
    return v;
}
