/* lookahead.c - answers along a path chosen with the rows ahead (lookahead.h). */
#include <stddef.h>
#include "swarmik/lookahead.h"
#include "swarmik/kinematics.h"
#include "swarmik/nullspace.h"
#include "swarmik/refine.h"
#include "swarmik/selfmotion.h"
#include "rmath.h"
#include "solver_internal.h"

#define LA_DEG (R_PI / SWARMIK_R(180))
/* Of a row's samples, a traced piece takes at most this many. */
#define LA_PIECE (SWARMIK_LOOKAHEAD_SAMPLES / 2)

void swarmik_lookahead_config_default(swarmik_lookahead_config *cfg)
{
    if (cfg == NULL)
        return;
    cfg->rows = 32;
    cfg->spacing = LA_DEG;
    cfg->radius = 60 * LA_DEG;
    cfg->trigger = 2;
    cfg->gain = SWARMIK_R(1.5);
    swarmik_refine_config_default(&cfg->refine);
    cfg->refine.max_iterations = 100;
    cfg->tol = SWARMIK_DEFAULT_TOL;
    cfg->tol_rot = SWARMIK_DEFAULT_TOL;
}

swarmik_status swarmik_lookahead_config_check(const swarmik_lookahead_config *cfg,
                                              swarmik_config_fault *fault)
{
    if (cfg == NULL)
        return swarmik_fault(fault, "cfg", "not NULL", SWARMIK_EINVAL);
    if (cfg->rows > SWARMIK_LOOKAHEAD_ROWS)
        return swarmik_fault(fault, "rows", "at most SWARMIK_LOOKAHEAD_ROWS", SWARMIK_ETOOBIG);
    if (cfg->rows < 2)
        return swarmik_fault(fault, "rows", "at least 2", SWARMIK_EINVAL);
    if (!r_finite(cfg->spacing) || !(cfg->spacing > 0))
        return swarmik_fault(fault, "spacing", "a finite number > 0", SWARMIK_EINVAL);
    if (!r_finite(cfg->radius) || !(cfg->radius >= cfg->spacing))
        return swarmik_fault(fault, "radius", "a finite number >= spacing", SWARMIK_EINVAL);
    if (!r_finite(cfg->trigger) || !(cfg->trigger >= 1))
        return swarmik_fault(fault, "trigger", "a finite number >= 1", SWARMIK_EINVAL);
    if (!r_finite(cfg->tol) || !(cfg->tol > 0))
        return swarmik_fault(fault, "tol", "a finite number > 0", SWARMIK_EINVAL);
    if (!r_finite(cfg->tol_rot) || !(cfg->tol_rot > 0))
        return swarmik_fault(fault, "tol_rot", "a finite number > 0", SWARMIK_EINVAL);
    if (!r_finite(cfg->gain) || !(cfg->gain >= 1))
        return swarmik_fault(fault, "gain", "a finite number >= 1", SWARMIK_EINVAL);
    return swarmik_refine_config_check(&cfg->refine, fault);
}

/* The largest joint change between a and b. */
static swarmik_real max_dist(int n, const swarmik_real a[], const swarmik_real b[])
{
    swarmik_real m = 0;
    int j;
    for (j = 0; j < n; j++) {
        swarmik_real d = r_fabs(a[j] - b[j]);
        m = d > m ? d : m;
    }
    return m;
}

static void copy_q(int n, swarmik_real dst[], const swarmik_real src[])
{
    int j;
    for (j = 0; j < n; j++)
        dst[j] = src[j];
}

/* The rows of ik's task: 6 for a pose, 5 for a tool axis, 3 for a position. */
static int task_rows(const swarmik_ik *ik)
{
    return ik->mode == SWARMIK_IK_POSE ? 6 : ik->mode == SWARMIK_IK_AXIS ? 5 : 3;
}

/* The self-motion is a curve (one joint more than task rows): the plan samples it. */
static int one_dimensional(const swarmik_ik *ik)
{
    return ik->robot->n == task_rows(ik) + 1;
}

/* q with joints k, k+1, k+2 flipped (k + pi, -(k+1), k+2 + pi, each turn into the limits). */
static int flip(const swarmik_robot *robot, int k, const swarmik_real q[], swarmik_real out[])
{
    int j, s;
    copy_q(robot->n, out, q);
    out[k + 1] = -q[k + 1];
    for (s = 0; s < 3; s += 2) {
        j = k + s;
        out[j] = q[j] + R_PI;
        if (out[j] > robot->joint[j].qmax)
            out[j] = q[j] - R_PI;
    }
    for (j = k; j < k + 3; j++)
        if (out[j] < robot->joint[j].qmin || out[j] > robot->joint[j].qmax)
            return 0;
    return 1;
}

/* Whether the flip of joints k..k+2 keeps the end pose at a test vector (any q: FK only). */
static int flip_is_alias(const swarmik_robot *robot, int k)
{
    swarmik_real q[SWARMIK_MAX_JOINTS], f[SWARMIK_MAX_JOINTS], a[16], b[16], tol;
    int j, s;
    for (j = k; j < k + 3; j++)
        if (robot->kind[j] & SWARMIK_JOINT_PRISMATIC)
            return 0;
    for (j = 0; j < robot->n; j++)
        q[j] = SWARMIK_R(0.3) + SWARMIK_R(0.17) * (swarmik_real)j; /* no joint at 0 or pi */
    copy_q(robot->n, f, q);
    f[k] += R_PI, f[k + 1] = -f[k + 1], f[k + 2] += R_PI; /* limits do not matter to FK */
    swarmik_fk_pose(robot, q, a);
    swarmik_fk_pose(robot, f, b);
    tol = r_sqrt(SWARMIK_REAL_EPSILON) * (1 + robot->reach_radius);
    for (s = 0; s < 12; s++)
        if (r_fabs(a[s] - b[s]) > tol)
            return 0;
    return 1;
}

swarmik_status swarmik_lookahead_init(swarmik_lookahead *la, const swarmik_robot *robot,
                                      const swarmik_lookahead_config *cfg,
                                      const swarmik_real start[])
{
    int k;
    if (la == NULL || robot == NULL || robot->n < 1)
        return SWARMIK_EINVAL;
    if (swarmik_lookahead_config_check(cfg, NULL) != SWARMIK_OK)
        return SWARMIK_EINVAL;
    if (start != NULL && !r_all_finite(start, robot->n))
        return SWARMIK_ENOTFINITE;
    la->robot = robot;
    la->cfg = *cfg;
    la->aliases = 0;
    for (k = 0; k + 2 < robot->n && k < 30; k++)
        if (flip_is_alias(robot, k))
            la->aliases |= 1u << k;
    la->has_anchor = start != NULL;
    if (start != NULL)
        copy_q(robot->n, la->anchor, start);
    la->first = la->count = 0;
    la->plans = la->taken = la->evaluations = 0;
    return SWARMIK_OK;
}

static swarmik_lookahead_row *row_at(swarmik_lookahead *la, int i)
{
    return &la->row[(la->first + i) % SWARMIK_LOOKAHEAD_ROWS];
}

const swarmik_real *swarmik_lookahead_start(const swarmik_lookahead *la)
{
    if (la == NULL)
        return NULL;
    if (la->count > 0)
        return la->row[(la->first + la->count - 1) % SWARMIK_LOOKAHEAD_ROWS].q;
    return la->has_anchor ? la->anchor : NULL;
}

int swarmik_lookahead_count(const swarmik_lookahead *la)
{
    return la != NULL ? la->count : 0;
}

int swarmik_lookahead_full(const swarmik_lookahead *la)
{
    return la != NULL && la->count >= la->cfg.rows;
}

/* ---- sampling a row's self-motion ---- */

/* q is an answer: within cfg's tolerances by the reference FK. */
static int exact(const swarmik_lookahead *la, const swarmik_ik *ik, const swarmik_real q[])
{
    swarmik_real pe, re;
    swarmik_ik_errors(ik, q, &pe, &re);
    return pe <= la->cfg.tol && re <= la->cfg.tol_rot;
}

/*
 * The target's LM from q: 1 when it ends on an answer.  (Near a singular
 * pose single precision's LM stalls above refine.tol, often within the
 * tolerances still.)
 */
static int converge(swarmik_lookahead *la, const swarmik_ik *ik, swarmik_real q[])
{
    swarmik_refine_result out;
    if (swarmik_refine_pose(ik, q, &la->cfg.refine, &out) != SWARMIK_OK)
        return 0;
    la->evaluations += out.evaluations;
    return out.converged || exact(la, ik, q);
}

/* The piece of the self-motion through the answer seed, by the tracer (selfmotion.h). */
static void trace_piece(swarmik_lookahead *la, swarmik_lookahead_row *row, const swarmik_real seed[])
{
    swarmik_selfmotion_config c;
    int k, guard, n = la->robot->n;
    swarmik_selfmotion_config_default(&c);
    c.step = la->cfg.spacing;
    c.tol = la->cfg.tol;
    c.tol_rot = la->cfg.tol_rot;
    c.max_samples = LA_PIECE;
    c.max_iterations = la->cfg.refine.max_iterations;
    if (swarmik_selfmotion_init(&la->tracer, &row->ik, &c) != SWARMIK_OK ||
        !swarmik_selfmotion_add(&la->tracer, seed))
        return;
    for (guard = 0; guard < 2 * SWARMIK_MAX_JOINTS * SWARMIK_SELFMOTION_SAMPLES; guard++)
        if (swarmik_selfmotion_step(&la->tracer) != SWARMIK_OK)
            break; /* a step a call; the piece ends within max_samples samples */
    la->evaluations += la->tracer.evaluations;
    for (k = seed == row->q ? 1 : 0; k < swarmik_selfmotion_count(&la->tracer) &&
                                     row->count < SWARMIK_LOOKAHEAD_SAMPLES; k++) {
        const swarmik_real *q = swarmik_selfmotion_sample(&la->tracer, k);
        if (max_dist(n, q, seed) <= la->cfg.radius)
            copy_q(n, row->sample[row->count++], q);
    }
}

/* Whether q lies within spacing of the row's answer or a sample (found already). */
static int sampled(const swarmik_lookahead *la, const swarmik_lookahead_row *row, const swarmik_real q[])
{
    int i, n = la->robot->n;
    if (max_dist(n, q, row->q) <= la->cfg.spacing)
        return 1;
    for (i = 0; i < row->count; i++)
        if (max_dist(n, q, row->sample[i]) <= la->cfg.spacing)
            return 1;
    return 0;
}

/* The aliases (flips) of the row's answer and samples that lie within the radius. */
static void add_aliases(swarmik_lookahead *la, swarmik_lookahead_row *row)
{
    int i, k, n = la->robot->n, traced = row->count;
    for (i = -1; i < traced; i++)
        for (k = 0; k + 2 < n && k < 30; k++) {
            swarmik_real a[SWARMIK_MAX_JOINTS];
            const swarmik_real *q = i < 0 ? row->q : row->sample[i];
            if (!(la->aliases & (1u << k)) || row->count >= SWARMIK_LOOKAHEAD_SAMPLES ||
                !flip(la->robot, k, q, a) || max_dist(n, a, row->q) > la->cfg.radius ||
                !converge(la, &row->ik, a))
                continue;
            copy_q(n, row->sample[row->count++], a);
        }
}

/*
 * The row's samples: its self-motion from its answer, and from the LM
 * answer nearest prev (the answer before it: a solve that jumped leaves
 * the near part of the self-motion unseen from its own answer), then
 * the aliases.
 */
static void sample_row(swarmik_lookahead *la, swarmik_lookahead_row *row, const swarmik_real *prev)
{
    swarmik_real near[SWARMIK_MAX_JOINTS];
    row->count = 0;
    if (!one_dimensional(&row->ik))
        return;
    trace_piece(la, row, row->q);
    if (prev != NULL) {
        copy_q(la->robot->n, near, prev);
        if (converge(la, &row->ik, near) && !sampled(la, row, near))
            trace_piece(la, row, near);
    }
    add_aliases(la, row);
}

/* ---- the plan: a bottleneck path over the window ---- */

/* Candidate c of a row: 0 its answer, 1..count its samples. */
static const swarmik_real *candidate(const swarmik_lookahead_row *row, int c)
{
    return c == 0 ? row->q : row->sample[c - 1];
}

static int candidates(const swarmik_lookahead_row *row)
{
    return 1 + (row->count > 0 ? row->count : 0);
}

/* (w, s) before (bw, bs): a smaller largest step, then a smaller sum of squares. */
static int better(swarmik_real w, swarmik_real s, swarmik_real bw, swarmik_real bs)
{
    return w < bw || (w == bw && s < bs);
}

/* Row 0's costs: its step from the anchor (none without one). */
static void first_costs(const swarmik_lookahead *la, swarmik_lookahead_row *row)
{
    int c, nc = candidates(row);
    for (c = 0; c < nc; c++) {
        swarmik_real d = la->has_anchor ? max_dist(la->robot->n, la->anchor, candidate(row, c)) : 0;
        row->worst[c] = d;
        row->sum[c] = d * d;
        row->from[c] = -1;
    }
}

/* Each candidate of row's best way from a candidate of prev. */
static void next_costs(int n, const swarmik_lookahead_row *prev, swarmik_lookahead_row *row)
{
    int c, p, nc = candidates(row), np = candidates(prev);
    for (c = 0; c < nc; c++) {
        const swarmik_real *q = candidate(row, c);
        swarmik_real bw = R_HUGE, bs = R_HUGE;
        int bp = 0;
        for (p = 0; p < np; p++) {
            swarmik_real d, w;
            if (prev->worst[p] > bw)
                continue; /* cannot do better than the best so far */
            d = max_dist(n, candidate(prev, p), q);
            w = d > prev->worst[p] ? d : prev->worst[p];
            if (better(w, prev->sum[p] + d * d, bw, bs)) {
                bw = w;
                bs = prev->sum[p] + d * d;
                bp = p;
            }
        }
        row->worst[c] = bw;
        row->sum[c] = bs;
        row->from[c] = (short)bp;
    }
}

/* The largest step of the window's answers as they are (from the anchor). */
static swarmik_real current_worst(swarmik_lookahead *la)
{
    swarmik_real w = 0;
    int i, n = la->robot->n;
    for (i = 0; i < la->count; i++) {
        const swarmik_real *prev = i > 0 ? row_at(la, i - 1)->q : la->has_anchor ? la->anchor : NULL;
        swarmik_real d = prev != NULL ? max_dist(n, prev, row_at(la, i)->q) : 0;
        w = d > w ? d : w;
    }
    return w;
}

/* The larger of q's steps from prev and to next (either may be NULL). */
static swarmik_real local_worst(int n, const swarmik_real *prev, const swarmik_real q[],
                                const swarmik_real *next)
{
    swarmik_real a = prev != NULL ? max_dist(n, prev, q) : 0;
    swarmik_real b = next != NULL ? max_dist(n, q, next) : 0;
    return a > b ? a : b;
}

/* Move a replaced answer towards the middle of its neighbours, along its self-motion. */
static void polish_row(swarmik_lookahead *la, int i)
{
    swarmik_lookahead_row *row = row_at(la, i);
    const swarmik_real *prev = i > 0 ? row_at(la, i - 1)->q : la->has_anchor ? la->anchor : NULL;
    const swarmik_real *next = i + 1 < la->count ? row_at(la, i + 1)->q : NULL;
    swarmik_real ref[SWARMIK_MAX_JOINTS], ones[SWARMIK_MAX_JOINTS], q[SWARMIK_MAX_JOINTS];
    swarmik_refine_result out;
    int j, n = la->robot->n;
    if (prev == NULL && next == NULL)
        return;
    for (j = 0; j < n; j++) {
        ref[j] = prev == NULL ? next[j] : next == NULL ? prev[j] : (prev[j] + next[j]) / 2;
        ones[j] = 1;
    }
    copy_q(n, q, row->q);
    if (swarmik_nullspace_prefer(&row->ik, q, SWARMIK_PREFER_NEAREST, ref, ones, &la->cfg.refine,
                                 &out) != SWARMIK_OK)
        return;
    la->evaluations += out.evaluations;
    if ((out.converged || exact(la, &row->ik, q)) &&
        local_worst(n, prev, q, next) < local_worst(n, prev, row->q, next))
        copy_q(n, row->q, q);
}

/* Plan over the window (lookahead.h); taken when its largest step is 1/gain of the answers'. */
static void plan(swarmik_lookahead *la)
{
    swarmik_real bw = R_HUGE, bs = R_HUGE;
    int i, c, best = 0, n = la->robot->n, last = la->count - 1, sweep;
    la->plans++;
    for (i = 0; i < la->count; i++) {
        swarmik_lookahead_row *row = row_at(la, i);
        if (row->count < 0)
            sample_row(la, row, i > 0 ? row_at(la, i - 1)->q : la->has_anchor ? la->anchor : NULL);
        if (i == 0)
            first_costs(la, row);
        else
            next_costs(n, row_at(la, i - 1), row);
    }
    for (c = 0; c < candidates(row_at(la, last)); c++)
        if (better(row_at(la, last)->worst[c], row_at(la, last)->sum[c], bw, bs)) {
            bw = row_at(la, last)->worst[c];
            bs = row_at(la, last)->sum[c];
            best = c;
        }
    if (!(bw * la->cfg.gain <= current_worst(la)))
        return;
    la->taken++;
    for (i = last, c = best; i >= 0; i--) {
        swarmik_lookahead_row *row = row_at(la, i);
        int from = row->from[c];
        if (c != 0) {
            copy_q(n, row->q, candidate(row, c)); /* candidate 0 is not read again below */
            row->changed = 1;
        }
        c = from;
    }
    for (sweep = 0; sweep < SWARMIK_LOOKAHEAD_POLISH; sweep++)
        for (i = 0; i < la->count; i++)
            if (row_at(la, i)->changed)
                polish_row(la, i);
}

/* The median of the steps of rows 0..count-2 that have one; 0: none. */
static swarmik_real median_step(swarmik_lookahead *la)
{
    swarmik_real s[SWARMIK_LOOKAHEAD_ROWS];
    int i, k, m = 0, n = la->robot->n;
    for (i = la->has_anchor ? 0 : 1; i + 1 < la->count; i++) {
        const swarmik_real *prev = i > 0 ? row_at(la, i - 1)->q : la->anchor;
        swarmik_real d = max_dist(n, prev, row_at(la, i)->q);
        for (k = m; k > 0 && s[k - 1] > d; k--) /* insertion: the window is short */
            s[k] = s[k - 1];
        s[k] = d;
        m++;
    }
    return m > 0 ? s[m / 2] : SWARMIK_R(0);
}

swarmik_status swarmik_lookahead_push(swarmik_lookahead *la, const swarmik_ik *ik,
                                      const swarmik_real q[])
{
    swarmik_lookahead_row *row;
    const swarmik_real *prev;
    swarmik_real med;
    if (la == NULL || ik == NULL || q == NULL || ik->robot != la->robot ||
        la->count >= la->cfg.rows)
        return SWARMIK_EINVAL;
    if (!r_all_finite(q, la->robot->n))
        return SWARMIK_ENOTFINITE;
    prev = swarmik_lookahead_start(la);
    row = row_at(la, la->count);
    row->ik = *ik;
    copy_q(la->robot->n, row->q, q);
    row->changed = 0;
    row->count = -1;
    la->count++;
    if (prev == NULL || la->count < 3 || !one_dimensional(ik))
        return SWARMIK_OK;
    med = median_step(la);
    if (max_dist(la->robot->n, prev, q) > la->cfg.trigger * med &&
        max_dist(la->robot->n, prev, q) > la->cfg.spacing)
        plan(la);
    return SWARMIK_OK;
}

swarmik_status swarmik_lookahead_pop(swarmik_lookahead *la, swarmik_real q[], int *changed)
{
    swarmik_lookahead_row *row;
    if (la == NULL || q == NULL || la->count < 1)
        return SWARMIK_EINVAL;
    row = row_at(la, 0);
    copy_q(la->robot->n, q, row->q);
    copy_q(la->robot->n, la->anchor, row->q);
    la->has_anchor = 1;
    if (changed != NULL)
        *changed = row->changed;
    la->first = (la->first + 1) % SWARMIK_LOOKAHEAD_ROWS;
    la->count--;
    return SWARMIK_OK;
}
