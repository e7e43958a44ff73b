/* nullspace.c - preferences among exact answers: steps in the task's null space (nullspace.h). */
#include <stddef.h>
#include "swarmik/nullspace.h"
#include "swarmik/kinematics.h"
#include "swarmik/refine.h"
#include "rmath.h"
#include "rotation.h"
#include "solver_internal.h"
#include "chain.h"

/* A round that improves the preference by less than this share of its value is a crawl. */
#define NULLSPACE_GAIN SWARMIK_R(5e-2)
#define NULLSPACE_WORTH SWARMIK_R(2e-3)
/* The first damping of the re-convergence after a null-space step. */
#define NULLSPACE_LAMBDA0 SWARMIK_R(1e-6)

/*
 * The task Jacobian (swarmik_task_jacobian) and, with f non-NULL, the
 * objective at q from the same pass.  fast: the fast sine and cosine (a
 * round's direction and bound; the re-convergence judges every answer by
 * the reference FK).
 */
static int jacobian_at(const swarmik_ik *ik, const swarmik_real q[], int fast, swarmik_real J[][6],
                       swarmik_real *f)
{
    const swarmik_robot *robot = ik->robot;
    swarmik_real T[12], z[SWARMIK_MAX_JOINTS][3], o[SWARMIK_MAX_JOINTS][3];
    const int m = ik->mode == SWARMIK_IK_POSE ? 6 : ik->mode == SWARMIK_IK_AXIS ? 5 : 3;
    int i, r;
    if (fast)
        swarmik_fk_axes_fast(robot, q, T, z, o);
    else
        swarmik_fk_axes(robot, q, T, z, o);
    if (f != NULL) {
        swarmik_real p[3];
        p[0] = T[3], p[1] = T[7], p[2] = T[11];
        *f = swarmik_distance(p, ik->target);
        if (m == 6)
            *f += ik->rot_weight * swarmik_rotation_error(ik->rot, T, NULL);
        else if (m == 5)
            *f += ik->rot_weight * swarmik_axis_error(ik->axis, T, NULL);
    }
    for (i = 0; i < robot->n; i++) {
        const swarmik_real *a = z[i];
        swarmik_real w[3] = {0, 0, 0};
        if (robot->kind[i] & SWARMIK_JOINT_PRISMATIC) {
            for (r = 0; r < 3; r++)
                J[i][r] = a[r];
        } else {
            swarmik_real dx = T[3] - o[i][0], dy = T[7] - o[i][1], dz = T[11] - o[i][2];
            J[i][0] = a[1] * dz - a[2] * dy;
            J[i][1] = a[2] * dx - a[0] * dz;
            J[i][2] = a[0] * dy - a[1] * dx;
            for (r = 0; r < 3; r++)
                w[r] = a[r];
        }
        if (m == 6) {
            for (r = 0; r < 3; r++)
                J[i][3 + r] = w[r];
        } else if (m == 5) { /* about the tool's x and y axes: its z is free */
            J[i][3] = w[0] * T[0] + w[1] * T[4] + w[2] * T[8];
            J[i][4] = w[0] * T[1] + w[1] * T[5] + w[2] * T[9];
        }
    }
    return m;
}

int swarmik_task_jacobian(const swarmik_ik *ik, const swarmik_real q[], swarmik_real J[][6])
{
    return jacobian_at(ik, q, 0, J, NULL);
}

/* A = J J^T (m x m, lower triangle filled); returns its trace. */
static swarmik_real gram(int n, int m, const swarmik_real J[][6], swarmik_real A[6][6])
{
    swarmik_real trace = 0;
    int i, r, c;
    for (r = 0; r < m; r++)
        for (c = 0; c <= r; c++) {
            swarmik_real s = 0;
            for (i = 0; i < n; i++)
                s += J[i][r] * J[i][c];
            A[r][c] = s;
        }
    for (r = 0; r < m; r++)
        trace += A[r][r];
    return trace;
}

/* Cholesky A = L L^T of the lower triangle of A (m <= 6); 0 when not positive definite. */
static int cholesky(int m, const swarmik_real A[6][6], swarmik_real L[6][6])
{
    int r, c, k;
    if (m < 1 || m > 6)
        return 0;
    for (r = 0; r < m; r++)
        for (c = 0; c <= r; c++) {
            swarmik_real s = A[r][c];
            for (k = 0; k < c; k++)
                s -= L[r][k] * L[c][k];
            if (r == c) {
                if (!(s > 0))
                    return 0;
                L[r][r] = r_sqrt(s);
            } else {
                L[r][c] = s / L[c][c];
            }
        }
    return 1;
}

/* Solve L L^T y = b. */
static void cholesky_solve(int m, const swarmik_real L[6][6], const swarmik_real b[6], swarmik_real y[6])
{
    int r, k;
    if (m < 1 || m > 6)
        return;
    for (r = 0; r < m; r++) {
        swarmik_real s = b[r];
        for (k = 0; k < r; k++)
            s -= L[r][k] * y[k];
        y[r] = s / L[r][r];
    }
    for (r = m - 1; r >= 0; r--) {
        swarmik_real s = y[r];
        for (k = r + 1; k < m; k++)
            s -= L[k][r] * y[k];
        y[r] = s / L[r][r];
    }
}

/* sqrt(det(J J^T)) = the product of the Cholesky diagonal; 0 when singular or n < m. */
static swarmik_real measure(int n, int m, const swarmik_real J[][6])
{
    swarmik_real A[6][6], L[6][6], w = 1;
    int r;
    if (n < m)
        return 0;
    (void)gram(n, m, J, A);
    if (!cholesky(m, (const swarmik_real(*)[6])A, L))
        return 0;
    for (r = 0; r < m; r++)
        w *= L[r][r];
    return w;
}

swarmik_real swarmik_ik_manipulability(const swarmik_ik *ik, const swarmik_real q[])
{
    swarmik_real J[SWARMIK_MAX_JOINTS][6];
    int m;
    if (ik == NULL || q == NULL || ik->robot == NULL)
        return 0;
    m = swarmik_task_jacobian(ik, q, J);
    return measure(ik->robot->n, m, (const swarmik_real(*)[6])J);
}

/* h(q) = sum ((q_j - ref_j) / scale_j)^2 */
static swarmik_real scaled_cost(int n, const swarmik_real q[], const swarmik_real ref[],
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

swarmik_real swarmik_preference_value(const swarmik_ik *ik, swarmik_prefer prefer,
                                      const swarmik_real start[], const swarmik_real q[])
{
    swarmik_real h = 0;
    int i;
    if (ik == NULL || q == NULL || ik->robot == NULL)
        return 0;
    if (prefer == SWARMIK_PREFER_MANIPULABILITY)
        return swarmik_ik_manipulability(ik, q);
    if (prefer == SWARMIK_PREFER_NEAREST && start != NULL) {
        for (i = 0; i < ik->robot->n; i++)
            h += (q[i] - start[i]) * (q[i] - start[i]);
    } else if (prefer == SWARMIK_PREFER_CENTER) {
        for (i = 0; i < ik->robot->n; i++) {
            swarmik_real w = ik->hi[i] - ik->lo[i];
            swarmik_real d = w > 0 ? (q[i] - (ik->lo[i] + w / SWARMIK_R(2))) / w : SWARMIK_R(0);
            h += d * d;
        }
    }
    return r_sqrt(h);
}

/*
 * v projected onto the null space of J (n x m): v - J^T (J J^T + eps tr I)^-1 J v.
 * The tiny damping keeps the system solvable at a singularity (the
 * re-convergence makes up for it).  0: J vanished.
 */
static int project(int n, int m, const swarmik_real J[][6], const swarmik_real v[], swarmik_real pv[])
{
    swarmik_real A[6][6], L[6][6], b[6], y[6], trace;
    int i, r;
    trace = gram(n, m, J, A);
    if (!(trace > 0))
        return 0;
    for (r = 0; r < m; r++) {
        A[r][r] += SWARMIK_REAL_EPSILON * trace;
        b[r] = 0;
        for (i = 0; i < n; i++)
            b[r] += J[i][r] * v[i];
    }
    if (!cholesky(m, (const swarmik_real(*)[6])A, L))
        return 0;
    cholesky_solve(m, (const swarmik_real(*)[6])L, b, y);
    for (i = 0; i < n; i++) {
        swarmik_real s = v[i];
        for (r = 0; r < m; r++)
            s -= J[i][r] * y[r];
        pv[i] = s;
    }
    return 1;
}

int swarmik_nullspace_basis(const swarmik_ik *ik, const swarmik_real q[],
                            swarmik_real basis[][SWARMIK_MAX_JOINTS])
{
    swarmik_real J[SWARMIK_MAX_JOINTS][6], P[SWARMIK_MAX_JOINTS][SWARMIK_MAX_JOINTS],
        A[6][6], L[6][6], y[6], trace;
    int i, k, r, d, m, n;
    if (ik == NULL || ik->robot == NULL || q == NULL || basis == NULL || ik->robot->n < 1 ||
        ik->robot->n > SWARMIK_MAX_JOINTS || !r_all_finite(q, ik->robot->n))
        return 0;
    n = ik->robot->n;
    m = jacobian_at(ik, q, 0, J, NULL);
    if (n <= m)
        return 0;
    /* the projector's columns, each unit vector projected off the task's row space as
     * project() does it, with one factorisation for all: e_i - J^T (J J^T + eps tr I)^-1 J e_i */
    trace = gram(n, m, (const swarmik_real(*)[6])J, A);
    if (!(trace > 0))
        return 0;
    for (r = 0; r < m; r++)
        A[r][r] += SWARMIK_REAL_EPSILON * trace;
    if (!cholesky(m, (const swarmik_real(*)[6])A, L))
        return 0;
    for (i = 0; i < n; i++) {
        cholesky_solve(m, (const swarmik_real(*)[6])L, J[i], y); /* J e_i is joint i's column */
        for (k = 0; k < n; k++) {
            swarmik_real v = k == i ? SWARMIK_R(1) : SWARMIK_R(0);
            for (r = 0; r < m; r++)
                v -= J[k][r] * y[r];
            P[i][k] = v;
        }
    }
    /* Gram-Schmidt with pivoting: the longest remaining column first, n - m of them */
    for (d = 0; d < n - m; d++) {
        swarmik_real best = 0, len;
        int pick = -1;
        for (i = 0; i < n; i++) {
            swarmik_real s = 0;
            for (k = 0; k < n; k++)
                s += P[i][k] * P[i][k];
            if (s > best) {
                best = s;
                pick = i;
            }
        }
        if (pick < 0 || !(best > SWARMIK_REAL_EPSILON))
            return d;
        len = r_sqrt(best);
        for (k = 0; k < n; k++)
            basis[d][k] = P[pick][k] / len;
        for (i = 0; i < n; i++) {
            swarmik_real dot = 0;
            for (k = 0; k < n; k++)
                dot += P[i][k] * basis[d][k];
            for (k = 0; k < n; k++)
                P[i][k] -= dot * basis[d][k];
        }
    }
    return d;
}

/* What a round needs to know of its request. */
typedef struct nullspace_job {
    const swarmik_ik *ik;
    swarmik_prefer prefer;
    const swarmik_real *ref, *scale;
    const swarmik_refine_config *cfg;
    swarmik_real bound; /* the objective may not rise above this (< 0: not known yet) */
} nullspace_job;

/*
 * NEAREST, CENTER: the step to the point nearest ref on the tangent space
 * (scaled units), dq = -S P_s S^-1 (q - ref); 0 when it is not worth a
 * re-convergence: it changes no joint by more than sqrt(epsilon) of its
 * scale, or would shorten the scaled distance sqrt(h) by no more than
 * sqrt(epsilon) or NULLSPACE_GAIN of it (a converged LM answer from a
 * nearby start is nearest to first order already: what a round could gain
 * is second order).
 */
static int toward_step(const nullspace_job *job, int m, const swarmik_real J[][6],
                       const swarmik_real q[], swarmik_real dq[])
{
    swarmik_real Js[SWARMIK_MAX_JOINTS][6], d[SWARMIK_MAX_JOINTS] = {0}, pd[SWARMIK_MAX_JOINTS];
    swarmik_real big = 0, gain = 0, h0;
    int i, r, n = job->ik->robot->n;
    for (i = 0; i < n; i++) {
        d[i] = (q[i] - job->ref[i]) / job->scale[i];
        for (r = 0; r < m; r++)
            Js[i][r] = J[i][r] * job->scale[i];
    }
    if (!project(n, m, (const swarmik_real(*)[6])Js, d, pd))
        return 0;
    for (i = 0; i < n; i++) {
        swarmik_real rel = r_fabs(pd[i]);
        dq[i] = -job->scale[i] * pd[i];
        big = rel > big ? rel : big;
        gain += rel * rel;
    }
    h0 = scaled_cost(n, q, job->ref, job->scale);
    gain = r_sqrt(h0) - r_sqrt(h0 > gain ? h0 - gain : 0);
    return big > r_sqrt(SWARMIK_REAL_EPSILON) && gain > r_sqrt(SWARMIK_REAL_EPSILON) &&
           gain > NULLSPACE_WORTH * r_sqrt(h0);
}

/*
 * MANIPULABILITY: the projected gradient of w (forward differences of the
 * task Jacobian), its largest joint change SWARMIK_NULLSPACE_STEP; 0 when
 * the projection vanishes.  *evaluations grows by the Jacobians taken.
 */
static int ascent_step(const nullspace_job *job, swarmik_real w0, const swarmik_real J[][6], int m,
                       const swarmik_real q[], swarmik_real dq[], long *evaluations)
{
    const swarmik_ik *ik = job->ik;
    swarmik_real Jh[SWARMIK_MAX_JOINTS][6], g[SWARMIK_MAX_JOINTS] = {0}, qh[SWARMIK_MAX_JOINTS];
    swarmik_real h = r_sqrt(SWARMIK_REAL_EPSILON), big = 0;
    int i, n = ik->robot->n;
    for (i = 0; i < n; i++) {
        int k;
        for (k = 0; k < n; k++)
            qh[k] = k == i ? q[k] + h : q[k];
        (void)jacobian_at(ik, qh, 1, Jh, NULL);
        g[i] = (measure(n, m, (const swarmik_real(*)[6])Jh) - w0) / h;
    }
    *evaluations += n;
    if (!project(n, m, J, g, dq))
        return 0;
    for (i = 0; i < n; i++)
        big = r_fabs(dq[i]) > big ? r_fabs(dq[i]) : big;
    if (!(big > r_sqrt(SWARMIK_REAL_EPSILON) * (r_fabs(w0) + h)) || !r_finite(big))
        return 0;
    for (i = 0; i < n; i++)
        dq[i] *= SWARMIK_R(SWARMIK_NULLSPACE_STEP) / big;
    return 1;
}

/* The preference's figure of merit, lower the better (w negated). */
static swarmik_real merit(const nullspace_job *job, const swarmik_real q[])
{
    if (job->prefer == SWARMIK_PREFER_MANIPULABILITY)
        return -swarmik_ik_manipulability(job->ik, q);
    return r_sqrt(scaled_cost(job->ik->robot->n, q, job->ref, job->scale));
}

/*
 * One round: a step (halved up to 3 times), each try re-converged.  0: q
 * did not move; 1: it moved; 2: it moved by a crawl, the last round worth
 * making.
 */
static int nullspace_round(nullspace_job *job, swarmik_real q[], swarmik_refine_result *res)
{
    const swarmik_robot *robot = job->ik->robot;
    swarmik_real J[SWARMIK_MAX_JOINTS][6], dq[SWARMIK_MAX_JOINTS], qt[SWARMIK_MAX_JOINTS];
    swarmik_real alpha = 1, v0 = 0, v1, f = 0;
    swarmik_refine_result rr;
    int i, k, n = robot->n, first = job->bound < 0;
    int m = jacobian_at(job->ik, q, 1, J, first ? &f : NULL);
    res->evaluations++;
    if (first) { /* never worse than the answer given, nor than the tolerance */
        res->error = f;
        job->bound = f > job->cfg->tol ? f : job->cfg->tol;
    }
    if (n <= m)
        return 0; /* no null space */
    if (job->prefer == SWARMIK_PREFER_MANIPULABILITY) {
        v0 = -measure(n, m, (const swarmik_real(*)[6])J);
        if (!ascent_step(job, -v0, (const swarmik_real(*)[6])J, m, q, dq, &res->evaluations))
            return 0;
    } else {
        if (!toward_step(job, m, (const swarmik_real(*)[6])J, q, dq))
            return 0;
        v0 = merit(job, q);
    }
    for (k = 0; k < 4; k++) {
        if (k > 0)
            alpha *= SWARMIK_R(0.5);
        for (i = 0; i < n; i++)
            qt[i] = swarmik_solver_clamp(q[i] + alpha * dq[i], robot->joint[i].qmin,
                                         robot->joint[i].qmax);
        if (swarmik_refine_pose(job->ik, qt, job->cfg, &rr) != SWARMIK_OK)
            return 0;
        res->evaluations += rr.evaluations + (job->prefer == SWARMIK_PREFER_MANIPULABILITY);
        res->iterations += rr.iterations;
        v1 = merit(job, qt);
        if (rr.error <= job->bound && v1 < v0) {
            for (i = 0; i < n; i++)
                q[i] = qt[i];
            res->error = rr.error;
            return v0 - v1 > NULLSPACE_GAIN * r_fabs(v0) ? 1 : 2;
        }
    }
    return 0;
}

/* The arguments' rules (nullspace.h). */
static swarmik_status check_args(const swarmik_ik *ik, const swarmik_real q[], swarmik_prefer prefer,
                                 const swarmik_real ref[], const swarmik_real scale[],
                                 const swarmik_refine_config *cfg)
{
    int i;
    if (ik == NULL || ik->robot == NULL || q == NULL || cfg == NULL || ik->robot->n < 1 ||
        ik->robot->n > SWARMIK_MAX_JOINTS)
        return SWARMIK_EINVAL;
    if (swarmik_refine_config_check(cfg, NULL) != SWARMIK_OK)
        return SWARMIK_EINVAL;
    if (prefer != SWARMIK_PREFER_NEAREST && prefer != SWARMIK_PREFER_CENTER &&
        prefer != SWARMIK_PREFER_MANIPULABILITY)
        return SWARMIK_EINVAL;
    if (!r_all_finite(q, ik->robot->n))
        return SWARMIK_ENOTFINITE;
    if (prefer == SWARMIK_PREFER_MANIPULABILITY)
        return SWARMIK_OK;
    if (ref == NULL || scale == NULL)
        return SWARMIK_EINVAL;
    for (i = 0; i < ik->robot->n; i++) {
        if (!r_finite(ref[i]) || !r_finite(scale[i]))
            return SWARMIK_ENOTFINITE;
        if (!(scale[i] > 0))
            return SWARMIK_EINVAL;
    }
    return SWARMIK_OK;
}

swarmik_status swarmik_nullspace_prefer(const swarmik_ik *ik, swarmik_real q[],
                                        swarmik_prefer prefer, const swarmik_real ref[],
                                        const swarmik_real scale[],
                                        const swarmik_refine_config *cfg,
                                        swarmik_refine_result *out)
{
    nullspace_job job;
    swarmik_refine_config warm;
    swarmik_refine_result res;
    swarmik_status st = check_args(ik, q, prefer, ref, scale, cfg);
    int round;
    if (st != SWARMIK_OK)
        return st;
    job.ik = ik;
    job.prefer = prefer;
    job.ref = ref;
    job.scale = scale;
    /* The re-convergence starts next to an answer: nearly Gauss-Newton steps
     * (measured on 200 iiwa 14 poses with starts 30 degrees off, nearest:
     * 19.5 FK passes a row with cfg's 1e-3, 17.5 with this, the same answers
     * to 1e-7 degrees); a failing step raises the damping as always. */
    warm = *cfg;
    warm.lambda0 = cfg->lambda0 > NULLSPACE_LAMBDA0 ? NULLSPACE_LAMBDA0 : cfg->lambda0;
    job.cfg = &warm;
    job.bound = -1;
    res.error = 0; /* the first round sets it */
    res.evaluations = 0;
    res.iterations = 0;
    res.converged = 0;
    for (round = 0; round < SWARMIK_NULLSPACE_ROUNDS; round++)
        if (nullspace_round(&job, q, &res) != 1)
            break;
    res.converged = res.error <= cfg->tol;
    if (out != NULL)
        *out = res;
    return SWARMIK_OK;
}
