/* keepout.c - the collision model as part of an IK problem (keepout.h). */
#include <stddef.h>
#include "swarmik/keepout.h"
#include "swarmik/kinematics.h"
#include "rmath.h"

#ifdef SWARMIK_REAL_FLOAT
#define GRAD_STEP SWARMIK_R(1e-3) /* m: central differences of a distance (float) */
#define DAMPING SWARMIK_R(1e-5)   /* of J J^T and of the rows' system */
#else
#define GRAD_STEP SWARMIK_R(1e-6)
#define DAMPING SWARMIK_R(1e-9)
#endif
/* No null-space step turns a joint by more than this (rad; m for a prismatic one). */
#define MAX_STEP SWARMIK_R(0.3)
/* Halvings of a step whose LM re-convergence misses the tolerance. */
#define HALVINGS 2

static swarmik_real violation(const swarmik_keepout *k, const swarmik_real q[])
{
    return k->clearance - swarmik_collision_clearance(k->collision, k->ik->robot, q, NULL);
}

static swarmik_real penalty_of(const swarmik_keepout *k, swarmik_real v)
{
    return v > 0 ? SWARMIK_R(SWARMIK_KEEPOUT_OFFSET) + k->stop + v : 0;
}

swarmik_real swarmik_keepout_penalty(const swarmik_keepout *k, const swarmik_real q[])
{
    return penalty_of(k, violation(k, q));
}

/* The objective's term: the penalty for the swarms, nothing for the hybrid's seeds. */
static swarmik_real term(const swarmik_keepout *k, const swarmik_real q[])
{
    return k->penalize ? swarmik_keepout_penalty(k, q) : 0;
}

static swarmik_real ko_objective(void *ctx, const swarmik_real x[], int dim)
{
    const swarmik_keepout *k = (const swarmik_keepout *)ctx;
    return k->inner.objective(k->inner.ctx, x, dim) + term(k, x);
}

static swarmik_real ko_full(void *ctx, const swarmik_real x[], int dim, swarmik_real cache[])
{
    const swarmik_keepout *k = (const swarmik_keepout *)ctx;
    return k->inner.incremental->full(k->inner.ctx, x, dim, cache) + term(k, x);
}

static swarmik_real ko_move(void *ctx, const swarmik_real x[], int dim, const swarmik_real cache[],
                            int j, swarmik_real scratch[])
{
    const swarmik_keepout *k = (const swarmik_keepout *)ctx;
    return k->inner.incremental->move(k->inner.ctx, x, dim, cache, j, scratch) + term(k, x);
}

static void ko_accept(void *ctx, int dim, int j, const swarmik_real scratch[], swarmik_real cache[])
{
    const swarmik_keepout *k = (const swarmik_keepout *)ctx;
    k->inner.incremental->accept(k->inner.ctx, dim, j, scratch, cache);
}

static const swarmik_incremental ko_incremental = {ko_full, ko_move, ko_accept};

static void ko_batch(void *ctx, const swarmik_real *x, int stride, int count, int dim,
                     swarmik_real f[])
{
    const swarmik_keepout *k = (const swarmik_keepout *)ctx;
    swarmik_real q[SWARMIK_MAX_DIM];
    int i, j;
    k->inner.batch(k->inner.ctx, x, stride, count, dim, f);
    for (i = 0; i < count && k->penalize; i++) {
        for (j = 0; j < dim; j++)
            q[j] = x[j * stride + i];
        f[i] += swarmik_keepout_penalty(k, q);
    }
}

/* Cholesky A = L L^T of the symmetric positive definite A (m x m, row-major), L in place: 0 if not SPD. */
static int spd_factor(swarmik_real A[], int m)
{
    int i, j, r;
    if (m <= 0)
        return 0;
    for (j = 0; j < m; j++) {
        swarmik_real d = A[j * m + j];
        for (r = 0; r < j; r++)
            d -= A[j * m + r] * A[j * m + r];
        if (!(d > 0))
            return 0;
        A[j * m + j] = r_sqrt(d);
        for (i = j + 1; i < m; i++) {
            swarmik_real v = A[i * m + j];
            for (r = 0; r < j; r++)
                v -= A[i * m + r] * A[j * m + r];
            A[i * m + j] = v / A[j * m + j];
        }
    }
    return 1;
}

/* Solve L L^T x = b in place, L from spd_factor. */
static void spd_back(const swarmik_real L[], int m, swarmik_real b[])
{
    int i, r;
    for (i = 0; i < m; i++) {
        for (r = 0; r < i; r++)
            b[i] -= L[i * m + r] * b[r];
        b[i] /= L[i * m + i];
    }
    for (i = m - 1; i >= 0; i--) {
        for (r = i + 1; r < m; r++)
            b[i] -= L[r * m + i] * b[r];
        b[i] /= L[i * m + i];
    }
}

/* The arm's geometry at q: every frame, every joint's axis and a point on it. */
typedef struct arm_state {
    swarmik_real frames[SWARMIK_MAX_JOINTS + 1][12];
    swarmik_real pose[12];
    swarmik_real axis[SWARMIK_MAX_JOINTS][3], point[SWARMIK_MAX_JOINTS][3];
    swarmik_real centre[SWARMIK_MAX_SPHERES][3];
} arm_state;

static void arm_at(const swarmik_keepout *k, const swarmik_real q[], arm_state *a)
{
    const swarmik_collision *c = k->collision;
    int i, r;
    swarmik_fk_frame_poses(k->ik->robot, q, a->frames);
    swarmik_fk_axes(k->ik->robot, q, a->pose, a->axis, a->point);
    for (i = 0; i < c->n_spheres; i++) {
        const swarmik_real *T = a->frames[c->sphere[i].frame], *s = c->sphere[i].c;
        for (r = 0; r < 3; r++)
            a->centre[i][r] = T[4 * r] * s[0] + T[4 * r + 1] * s[1] + T[4 * r + 2] * s[2] +
                              T[4 * r + 3];
    }
}

/* d p / d q_j of a point p moved by joint j (it lies beyond joint j). */
static void point_column(const swarmik_robot *robot, const arm_state *a, int j,
                         const swarmik_real p[3], swarmik_real col[3])
{
    const swarmik_real *w = a->axis[j], *o = a->point[j];
    swarmik_real d[3];
    if (robot->kind[j] & SWARMIK_JOINT_PRISMATIC) {
        col[0] = w[0], col[1] = w[1], col[2] = w[2];
        return;
    }
    d[0] = p[0] - o[0], d[1] = p[1] - o[1], d[2] = p[2] - o[2];
    col[0] = w[1] * d[2] - w[2] * d[1];
    col[1] = w[2] * d[0] - w[0] * d[2];
    col[2] = w[0] * d[1] - w[1] * d[0];
}

/*
 * The task's Jacobian J (rows x n, row-major), what the target holds: the
 * tool's position, and its orientation (POSE) or its z axis (AXIS: the
 * rotation rows without their part about the tool's z, which is free).
 */
static int task_jacobian(const swarmik_keepout *k, const arm_state *a, swarmik_real J[])
{
    const swarmik_robot *robot = k->ik->robot;
    const swarmik_real p[3] = {a->pose[3], a->pose[7], a->pose[11]};
    const swarmik_real z[3] = {a->pose[2], a->pose[6], a->pose[10]};
    int n = robot->n, rows = k->ik->mode == SWARMIK_IK_POSITION ? 3 : 6, j, r;
    for (j = 0; j < n; j++) {
        swarmik_real col[3], w[3] = {0, 0, 0}, wz;
        point_column(robot, a, j, p, col);
        if (!(robot->kind[j] & SWARMIK_JOINT_PRISMATIC))
            w[0] = a->axis[j][0], w[1] = a->axis[j][1], w[2] = a->axis[j][2];
        wz = k->ik->mode == SWARMIK_IK_AXIS ? w[0] * z[0] + w[1] * z[1] + w[2] * z[2] : 0;
        for (r = 0; r < 3; r++) {
            J[r * n + j] = col[r];
            if (rows == 6)
                J[(3 + r) * n + j] = w[r] - wz * z[r];
        }
    }
    return rows;
}

/* N = I - J^T (J J^T + damping)^-1 J: the task's null-space projector (n x n). */
static int null_projector(const swarmik_real J[], int rows, int n, swarmik_real N[])
{
    swarmik_real A[36], X[6 * SWARMIK_MAX_JOINTS], b[6];
    int i, j, r, s;
    for (r = 0; r < rows; r++)
        for (s = 0; s < rows; s++) {
            swarmik_real v = r == s ? DAMPING : 0;
            for (j = 0; j < n; j++)
                v += J[r * n + j] * J[s * n + j];
            A[r * rows + s] = v;
        }
    if (!spd_factor(A, rows))
        return 0;
    for (j = 0; j < n; j++) { /* X = A^-1 J, a column at a time */
        for (r = 0; r < rows; r++)
            b[r] = J[r * n + j];
        spd_back(A, rows, b);
        for (r = 0; r < rows; r++)
            X[r * n + j] = b[r];
    }
    for (i = 0; i < n; i++)
        for (j = 0; j < n; j++) {
            swarmik_real v = i == j ? SWARMIK_R(1) : 0;
            for (r = 0; r < rows; r++)
                v -= J[r * n + i] * X[r * n + j];
            N[i * n + j] = v;
        }
    return 1;
}

/* One near pair: sphere i against obstacle `other` (obstacle 1) or arm sphere `other`. */
typedef struct near_pair {
    int i, other, obstacle;
    swarmik_real d;
} near_pair;

/* Keep the nearest pairs below `below`, nearest first (at most SWARMIK_KEEPOUT_ROWS). */
static void keep_near(near_pair p[], int *count, near_pair x, swarmik_real below)
{
    int m;
    if (!(x.d < below) || (*count == SWARMIK_KEEPOUT_ROWS && !(x.d < p[*count - 1].d)))
        return;
    m = *count < SWARMIK_KEEPOUT_ROWS ? (*count)++ : *count - 1;
    for (; m > 0 && p[m - 1].d > x.d; m--)
        p[m] = p[m - 1];
    p[m] = x;
}

/* The nearest pairs of the arm at a closer than below; the count. */
static int near_pairs(const swarmik_keepout *k, const arm_state *a, swarmik_real below,
                      near_pair p[])
{
    const swarmik_collision *c = k->collision;
    int i, j, count = 0;
    for (i = 0; i < c->n_spheres; i++) {
        near_pair x;
        x.i = i;
        x.obstacle = 1;
        for (j = 0; j < c->n_obstacles; j++) {
            x.other = j;
            x.d = swarmik_obstacle_distance(&c->obstacle[j], a->centre[i], c->sphere[i].r);
            keep_near(p, &count, x, below);
        }
        x.obstacle = 0;
        for (j = i + 1; j < c->n_spheres; j++)
            if (swarmik_collision_self_pair(c, i, j)) {
                x.other = j;
                x.d = swarmik_distance(a->centre[i], a->centre[j]) - c->sphere[i].r -
                      c->sphere[j].r;
                keep_near(p, &count, x, below);
            }
    }
    return count;
}

/* Where the pair's distance grows fastest with sphere x.i's centre (unit, or 0). */
static void pair_direction(const swarmik_keepout *k, const arm_state *a, near_pair x,
                           swarmik_real u[3])
{
    const swarmik_collision *c = k->collision;
    swarmik_real len;
    int r;
    if (x.obstacle) {
        const swarmik_obstacle *o = &c->obstacle[x.other];
        for (r = 0; r < 3; r++) { /* central differences: every shape, its edges and inside */
            swarmik_real p[3] = {a->centre[x.i][0], a->centre[x.i][1], a->centre[x.i][2]}, hi;
            p[r] += GRAD_STEP;
            hi = swarmik_obstacle_distance(o, p, 0);
            p[r] -= 2 * GRAD_STEP;
            u[r] = (hi - swarmik_obstacle_distance(o, p, 0)) / (2 * GRAD_STEP);
        }
    } else
        for (r = 0; r < 3; r++)
            u[r] = a->centre[x.i][r] - a->centre[x.other][r];
    len = r_sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
    for (r = 0; r < 3; r++)
        u[r] = len > 0 ? u[r] / len : 0;
}

/* d(distance)/dq of a pair: a row of n. */
static void pair_row(const swarmik_keepout *k, const arm_state *a, near_pair x, swarmik_real g[])
{
    const swarmik_collision *c = k->collision;
    const swarmik_robot *robot = k->ik->robot;
    swarmik_real u[3], col[3];
    int j, fi = c->sphere[x.i].frame, fo = x.obstacle ? 0 : c->sphere[x.other].frame;
    pair_direction(k, a, x, u);
    for (j = 0; j < robot->n; j++) {
        g[j] = 0;
        if (j < fi) {
            point_column(robot, a, j, a->centre[x.i], col);
            g[j] += u[0] * col[0] + u[1] * col[1] + u[2] * col[2];
        }
        if (j < fo) { /* the other sphere moves too: the distance shrinks along u */
            point_column(robot, a, j, a->centre[x.other], col);
            g[j] -= u[0] * col[0] + u[1] * col[1] + u[2] * col[2];
        }
    }
}

/*
 * The null-space step at q (dq[n]): the least-norm move within the task's
 * null space that opens the nearest pairs to clearance + margin and holds
 * those within two margins, to first order.  0 when there is no step.
 */
static int null_step(const swarmik_keepout *k, const swarmik_real q[], swarmik_real dq[])
{
    static const swarmik_real margin = SWARMIK_R(SWARMIK_KEEPOUT_MARGIN);
    arm_state a;
    near_pair p[SWARMIK_KEEPOUT_ROWS];
    swarmik_real J[6 * SWARMIK_MAX_JOINTS], N[SWARMIK_MAX_JOINTS * SWARMIK_MAX_JOINTS];
    swarmik_real G[SWARMIK_KEEPOUT_ROWS * SWARMIK_MAX_JOINTS], P[SWARMIK_KEEPOUT_ROWS * SWARMIK_MAX_JOINTS];
    swarmik_real M[SWARMIK_KEEPOUT_ROWS * SWARMIK_KEEPOUT_ROWS], y[SWARMIK_KEEPOUT_ROWS], big = 0;
    int n = k->ik->robot->n, rows, m, i, j, r;
    arm_at(k, q, &a);
    m = near_pairs(k, &a, k->clearance + 2 * margin, p);
    rows = task_jacobian(k, &a, J);
    if (m <= 0 || !null_projector(J, rows, n, N))
        return 0;
    for (i = 0; i < m; i++) {
        swarmik_real want = k->clearance + margin - p[i].d;
        pair_row(k, &a, p[i], G + i * n);
        y[i] = want > 0 ? want : 0;
        for (j = 0; j < n; j++) { /* P = G N */
            swarmik_real v = 0;
            for (r = 0; r < n; r++)
                v += G[i * n + r] * N[r * n + j];
            P[i * n + j] = v;
        }
    }
    for (i = 0; i < m; i++) /* M = G N G^T, damped */
        for (j = 0; j < m; j++) {
            swarmik_real v = i == j ? DAMPING : 0;
            for (r = 0; r < n; r++)
                v += P[i * n + r] * G[j * n + r];
            M[i * m + j] = v;
        }
    if (!spd_factor(M, m))
        return 0;
    spd_back(M, m, y);
    for (j = 0; j < n; j++) { /* dq = N G^T y = P^T y */
        swarmik_real v = 0;
        for (i = 0; i < m; i++)
            v += P[i * n + j] * y[i];
        dq[j] = v;
        big = r_fabs(v) > big ? r_fabs(v) : big;
    }
    for (j = 0; j < n && big > MAX_STEP; j++)
        dq[j] *= MAX_STEP / big;
    return big > 0;
}

/* q + s dq within the bounds. */
static void step_to(const swarmik_keepout *k, const swarmik_real q[], const swarmik_real dq[],
                    swarmik_real s, swarmik_real out[])
{
    int j;
    for (j = 0; j < k->inner.dim; j++) {
        swarmik_real v = q[j] + s * dq[j];
        out[j] = v < k->inner.lo[j] ? k->inner.lo[j] : (v > k->inner.hi[j] ? k->inner.hi[j] : v);
    }
}

/*
 * Push a converged q (error out->error <= stop, violation *v > 0) clear:
 * null-space steps, each re-converged by LM (halved when LM misses stop).
 * q, out and *v follow every kept step; out->evaluations grows by the work.
 */
static swarmik_status repair(const swarmik_keepout *k, swarmik_real q[],
                             const swarmik_refine_config *cfg, swarmik_refine_result *out,
                             swarmik_real *v)
{
    swarmik_real dq[SWARMIK_MAX_JOINTS], y[SWARMIK_MAX_JOINTS];
    swarmik_refine_result rr;
    int round, h, j, n = k->inner.dim;
    for (round = 0; round < SWARMIK_KEEPOUT_ROUNDS && *v > 0; round++) {
        swarmik_real s = SWARMIK_R(1);
        int kept = 0;
        out->evaluations += 2; /* the frames and the axes */
        if (!null_step(k, q, dq))
            break;
        for (h = 0; h <= HALVINGS && !kept; h++) {
            swarmik_status st;
            step_to(k, q, dq, s, y);
            s /= 2;
            st = k->inner.refine(k->inner.ctx, y, n, cfg, &rr);
            if (st != SWARMIK_OK)
                return st;
            out->evaluations += rr.evaluations + 1;
            kept = rr.error <= k->stop;
        }
        if (!kept)
            break;
        for (j = 0; j < n; j++)
            q[j] = y[j];
        out->error = rr.error;
        out->iterations += rr.iterations;
        out->converged = rr.converged;
        *v = violation(k, q);
    }
    return SWARMIK_OK;
}

/* Redundant for the task: more joints than the target's rows. */
static int redundant(const swarmik_keepout *k)
{
    int rows = k->ik->mode == SWARMIK_IK_POSITION ? 3 : (k->ik->mode == SWARMIK_IK_AXIS ? 5 : 6);
    return k->ik->robot->n > rows;
}

static swarmik_status ko_refine(void *ctx, swarmik_real q[], int dim,
                                const swarmik_refine_config *cfg, swarmik_refine_result *out)
{
    const swarmik_keepout *k = (const swarmik_keepout *)ctx;
    swarmik_real v;
    swarmik_status st = k->inner.refine(k->inner.ctx, q, dim, cfg, out);
    if (st != SWARMIK_OK)
        return st;
    v = violation(k, q);
    out->evaluations += 1;
    if (v > 0 && out->error <= k->stop && redundant(k)) {
        st = repair(k, q, cfg, out, &v);
        if (st != SWARMIK_OK)
            return st;
    }
    if (v > 0) { /* in collision: no answer, whatever its accuracy */
        out->error += penalty_of(k, v);
        out->converged = 0;
    }
    return SWARMIK_OK;
}

static swarmik_status ko_prefer(void *ctx, swarmik_real q[], int dim, swarmik_prefer prefer,
                                const swarmik_real ref[], const swarmik_real scale[],
                                const swarmik_refine_config *cfg, swarmik_refine_result *out)
{
    const swarmik_keepout *k = (const swarmik_keepout *)ctx;
    swarmik_real y[SWARMIK_MAX_DIM];
    int j;
    swarmik_status st;
    for (j = 0; j < dim; j++)
        y[j] = q[j];
    st = k->inner.prefer(k->inner.ctx, y, dim, prefer, ref, scale, cfg, out);
    if (st != SWARMIK_OK)
        return st;
    out->evaluations += 1;
    if (violation(k, y) > 0 && !(violation(k, q) > 0))
        return SWARMIK_OK; /* the move would collide: q stays as it is */
    for (j = 0; j < dim; j++)
        q[j] = y[j];
    return SWARMIK_OK;
}

swarmik_status swarmik_keepout_init(swarmik_keepout *k, const swarmik_problem *inner,
                                    const swarmik_ik *ik, const swarmik_collision *collision,
                                    swarmik_real clearance, swarmik_real stop, int penalize,
                                    swarmik_problem *out)
{
    if (k == NULL || inner == NULL || ik == NULL || collision == NULL || out == NULL ||
        inner->objective == NULL || (penalize != 0 && penalize != 1) || !r_finite(clearance) ||
        !(clearance >= 0) || !r_finite(stop) || !(stop >= 0) ||
        swarmik_collision_check(collision, ik->robot) != SWARMIK_OK ||
        inner->dim != ik->robot->n)
        return SWARMIK_EINVAL;
    k->inner = *inner;
    k->ik = ik;
    k->collision = collision;
    k->clearance = clearance;
    k->stop = stop;
    k->penalize = penalize;
    *out = *inner;
    out->objective = ko_objective;
    out->ctx = k;
    out->incremental = inner->incremental != NULL ? &ko_incremental : NULL;
    out->batch = inner->batch != NULL ? ko_batch : NULL;
    out->refine = inner->refine != NULL ? ko_refine : NULL;
    out->prefer = inner->prefer != NULL ? ko_prefer : NULL;
    return SWARMIK_OK;
}
