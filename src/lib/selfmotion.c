/* selfmotion.c - a redundant arm's family of answers, traced and spread (selfmotion.h). */
#include <stddef.h>
#include "swarmik/selfmotion.h"
#include "swarmik/nullspace.h"
#include "swarmik/refine.h"
#include "rmath.h"
#include "solver_internal.h"

/* The first damping of a step's re-convergence: it starts next to an answer (as nullspace.c's). */
#define SELFMOTION_LAMBDA0 SWARMIK_R(1e-6)

void swarmik_selfmotion_config_default(swarmik_selfmotion_config *cfg)
{
    cfg->step = SWARMIK_R(SWARMIK_SELFMOTION_STEP);
    cfg->step_wide = SWARMIK_R(SWARMIK_SELFMOTION_STEP_WIDE);
    cfg->per_m = 10;
    cfg->tol = SWARMIK_R(SWARMIK_DEFAULT_TOL);
    cfg->tol_rot = SWARMIK_R(SWARMIK_DEFAULT_TOL);
    cfg->max_samples = SWARMIK_SELFMOTION_SAMPLES;
    cfg->max_iterations = 30;
    cfg->reject = NULL;
    cfg->reject_ctx = NULL;
}

/* Whether v is a finite number > 0. */
static int positive(swarmik_real v)
{
    return r_finite(v) && v > 0;
}

swarmik_status swarmik_selfmotion_config_check(const swarmik_selfmotion_config *cfg,
                                               swarmik_config_fault *fault)
{
    if (cfg == NULL)
        return swarmik_fault(fault, NULL, "a configuration", SWARMIK_EINVAL);
    if (!positive(cfg->step))
        return swarmik_fault(fault, "step", "a finite number > 0", SWARMIK_EINVAL);
    if (!positive(cfg->step_wide))
        return swarmik_fault(fault, "step_wide", "a finite number > 0", SWARMIK_EINVAL);
    if (!positive(cfg->per_m))
        return swarmik_fault(fault, "per_m", "a finite number > 0", SWARMIK_EINVAL);
    if (!positive(cfg->tol))
        return swarmik_fault(fault, "tol", "a finite number > 0", SWARMIK_EINVAL);
    if (!positive(cfg->tol_rot))
        return swarmik_fault(fault, "tol_rot", "a finite number > 0", SWARMIK_EINVAL);
    if (cfg->max_samples < 1 || cfg->max_samples > SWARMIK_SELFMOTION_SAMPLES)
        return swarmik_fault(fault, "max_samples", "1..SWARMIK_SELFMOTION_SAMPLES", SWARMIK_EINVAL);
    if (cfg->max_iterations < 1 || cfg->max_iterations > SWARMIK_MAX_ITERATIONS)
        return swarmik_fault(fault, "max_iterations",
                             SWARMIK_RULE_COUNT(1, SWARMIK_MAX_ITERATIONS), SWARMIK_EINVAL);
    return SWARMIK_OK;
}

swarmik_status swarmik_selfmotion_init(swarmik_selfmotion *s, const swarmik_ik *ik,
                                       const swarmik_selfmotion_config *cfg)
{
    int n;
    if (s == NULL)
        return SWARMIK_EINVAL;
    s->phase = 0;
    if (ik == NULL || ik->robot == NULL || swarmik_selfmotion_config_check(cfg, NULL) != SWARMIK_OK)
        return SWARMIK_EINVAL;
    n = ik->robot->n;
    if (n < 1 || n > SWARMIK_MAX_JOINTS)
        return SWARMIK_EINVAL;
    s->ik = *ik;
    s->cfg = *cfg;
    s->n = n;
    s->capacity = SWARMIK_SELFMOTION_REALS / n;
    if (s->capacity > SWARMIK_SELFMOTION_SAMPLES)
        s->capacity = SWARMIK_SELFMOTION_SAMPLES;
    s->count = 0;
    s->first = 0;
    s->head = 0;
    s->tries = 0;
    s->dim = 0;
    s->evaluations = 0;
    s->phase = 1;
    return SWARMIK_OK;
}

/* Joint j's difference in the metric (rmath.h's, a metre as per_m rad). */
static swarmik_real joint_distance(const swarmik_selfmotion *s, int j, swarmik_real a,
                                   swarmik_real b, int wrap)
{
    if (s->ik.robot->kind[j] & SWARMIK_JOINT_PRISMATIC)
        return r_fabs(a - b) * s->cfg.per_m;
    return r_turn_distance(a, b, wrap);
}

swarmik_real swarmik_selfmotion_distance(const swarmik_selfmotion *s, const swarmik_real a[],
                                         const swarmik_real b[], int wrap)
{
    swarmik_real d = 0;
    int j;
    if (s == NULL || s->phase == 0 || a == NULL || b == NULL)
        return 0;
    for (j = 0; j < s->n; j++) {
        swarmik_real dj = joint_distance(s, j, a[j], b[j], wrap);
        d = dj > d ? dj : d;
    }
    return d;
}

/* The step length on the current piece's family: step for a curve, step_wide beyond. */
static swarmik_real step_length(const swarmik_selfmotion *s)
{
    return s->dim >= 2 ? s->cfg.step_wide : s->cfg.step;
}

/* Whether d(a, b) <= r: the joints one by one, the first beyond r settles it (most do). */
static int within_radius(const swarmik_selfmotion *s, const swarmik_real a[], const swarmik_real b[],
                         swarmik_real r, int wrap)
{
    int j;
    for (j = 0; j < s->n; j++)
        if (!(joint_distance(s, j, a[j], b[j], wrap) <= r))
            return 0;
    return 1;
}

/* The slack of a box's bound: far more than its rounding, in float too (rad). */
#define BOX_SLACK SWARMIK_R(1e-3)

/*
 * Whether every sample of chunk c is surely farther than r from q: a
 * revolute joint's distance from the box's middle less its half-width, a
 * lower bound of each sample's (the triangle inequality, around the circle
 * too), beyond r by more than the slack.  0 when unsure (a NaN too): the
 * samples are then measured one by one, as without the boxes.
 */
static int box_beyond(const swarmik_selfmotion *s, int c, const swarmik_real q[], swarmik_real r,
                      int wrap)
{
    const swarmik_real *b = &s->box[2 * c * s->n];
    int j;
    for (j = 0; j < s->n; j++) {
        swarmik_real mid = (b[2 * j] + b[2 * j + 1]) / 2, half = (b[2 * j + 1] - b[2 * j]) / 2;
        if (s->ik.robot->kind[j] & SWARMIK_JOINT_PRISMATIC)
            continue;
        if (r_turn_distance(q[j], mid, wrap) - half > r + BOX_SLACK)
            return 1;
    }
    return 0;
}

int swarmik_selfmotion_near(const swarmik_selfmotion *s, const swarmik_real q[], swarmik_real r,
                            int wrap)
{
    int c, k;
    if (s == NULL || s->phase == 0 || q == NULL)
        return 0;
    for (c = 0; c * SWARMIK_SELFMOTION_CHUNK < s->count; c++) {
        int end = (c + 1) * SWARMIK_SELFMOTION_CHUNK;
        if (box_beyond(s, c, q, r, wrap))
            continue;
        for (k = c * SWARMIK_SELFMOTION_CHUNK; k < end && k < s->count; k++)
            if (within_radius(s, q, &s->q[k * s->n], r, wrap))
                return 1;
    }
    return 0;
}

/* Whether q is farther than r from every sample (no wrap: the samples' own joint values). */
static int apart(const swarmik_selfmotion *s, const swarmik_real q[], swarmik_real r)
{
    return !swarmik_selfmotion_near(s, q, r, 0);
}

/* Whether q is finite and within the limits. */
static int inside(const swarmik_selfmotion *s, const swarmik_real q[])
{
    int j;
    for (j = 0; j < s->n; j++)
        if (!r_finite(q[j]) || q[j] < s->ik.lo[j] || q[j] > s->ik.hi[j])
            return 0;
    return 1;
}

/* q as the next sample, its chunk's box grown to hold it. */
static void keep(swarmik_selfmotion *s, const swarmik_real q[])
{
    swarmik_real *b = &s->box[2 * (s->count / SWARMIK_SELFMOTION_CHUNK) * s->n];
    int fresh = s->count % SWARMIK_SELFMOTION_CHUNK == 0, j;
    for (j = 0; j < s->n; j++) {
        s->q[s->count * s->n + j] = q[j];
        b[2 * j] = fresh || q[j] < b[2 * j] ? q[j] : b[2 * j];
        b[2 * j + 1] = fresh || q[j] > b[2 * j + 1] ? q[j] : b[2 * j + 1];
    }
    s->count++;
}

int swarmik_selfmotion_add(swarmik_selfmotion *s, const swarmik_real q[])
{
    if (s == NULL || s->phase == 0 || q == NULL || s->count >= s->capacity || !inside(s, q))
        return 0;
    /* a new piece's first step length is not known before its basis: the curve's
     * (the smaller) says whether q is on a piece already sampled */
    s->dim = 1;
    if (!apart(s, q, step_length(s) / 2))
        return 0;
    s->first = s->count;
    s->head = s->count;
    s->tries = 0;
    keep(s, q);
    s->phase = 2;
    return 1;
}

/* Whether the errors at q are within the tolerances. */
static int exact(const swarmik_selfmotion *s, const swarmik_real q[])
{
    swarmik_real e, r;
    swarmik_ik_errors(&s->ik, q, &e, &r);
    return e <= s->cfg.tol && (s->ik.mode == SWARMIK_IK_POSITION || r <= s->cfg.tol_rot);
}

/*
 * Step try t from the head sample: direction t / 2 of the basis, forward
 * for an even t; a sample added or not.
 */
static void try_step(swarmik_selfmotion *s, int t)
{
    const swarmik_real *from = &s->q[s->head * s->n];
    swarmik_real dir[SWARMIK_MAX_JOINTS] = {0}, qt[SWARMIK_MAX_JOINTS], zero[SWARMIK_MAX_JOINTS] = {0};
    swarmik_real h = step_length(s), len, moved;
    swarmik_refine_config rc;
    swarmik_refine_result rr;
    int j, half;
    for (j = 0; j < s->n; j++)
        dir[j] = t % 2 ? -s->basis[t / 2][j] : s->basis[t / 2][j];
    len = swarmik_selfmotion_distance(s, dir, zero, 0);
    if (!(len > 0))
        return;
    for (half = 0; half < 2; half++) {
        swarmik_real scale = h / len / (swarmik_real)(1 + half);
        for (j = 0; j < s->n; j++)
            qt[j] = from[j] + scale * dir[j];
        if (inside(s, qt))
            break;
    }
    if (half == 2)
        return; /* the piece ends at a limit here */
    swarmik_refine_config_default(&rc);
    rc.max_iterations = s->cfg.max_iterations;
    rc.tol = swarmik_ik_objective_tol(&s->ik, s->cfg.tol, s->cfg.tol_rot);
    rc.lambda0 = SELFMOTION_LAMBDA0;
    if (swarmik_refine_pose(&s->ik, qt, &rc, &rr) != SWARMIK_OK)
        return;
    s->evaluations += rr.evaluations;
    moved = swarmik_selfmotion_distance(s, qt, from, 0);
    if (!exact(s, qt) || !(moved >= h / 4) || !(moved <= 3 * h) || !apart(s, qt, h / 2))
        return;
    if (s->cfg.reject != NULL && s->cfg.reject(s->cfg.reject_ctx, qt, s->n))
        return;
    keep(s, qt);
}

swarmik_status swarmik_selfmotion_step(swarmik_selfmotion *s)
{
    int guard;
    if (s == NULL || s->phase == 0)
        return SWARMIK_EINVAL;
    /* each pass either tries a step or moves on to the next sample: at most
     * 2 n + 1 passes per sample, the samples bounded by the capacity */
    for (guard = 0; guard <= (2 * SWARMIK_MAX_JOINTS + 1) * SWARMIK_SELFMOTION_SAMPLES &&
                    s->phase == 2; guard++) {
        if (s->head >= s->count || s->count >= s->capacity ||
            s->count - s->first >= s->cfg.max_samples)
            break;
        if (s->tries == 0) {
            s->dim = swarmik_nullspace_basis(&s->ik, &s->q[s->head * s->n], s->basis);
            s->evaluations++;
        }
        if (s->tries >= 2 * s->dim) {
            s->head++;
            s->tries = 0;
            continue;
        }
        try_step(s, s->tries++);
        return SWARMIK_OK;
    }
    s->phase = 1;
    return SWARMIK_DONE;
}

int swarmik_selfmotion_count(const swarmik_selfmotion *s)
{
    return s != NULL && s->phase != 0 ? s->count : 0;
}

const swarmik_real *swarmik_selfmotion_sample(const swarmik_selfmotion *s, int k)
{
    return s != NULL && s->phase != 0 && k >= 0 && k < s->count ? &s->q[k * s->n] : NULL;
}

int swarmik_selfmotion_spread(swarmik_selfmotion *s, const swarmik_real first[], int k,
                              swarmik_real least, int wrap, int chosen[])
{
    int i, c;
    if (s == NULL || s->phase == 0 || first == NULL || chosen == NULL || k < 2)
        return 0;
    for (i = 0; i < s->count; i++)
        s->near[i] = swarmik_selfmotion_distance(s, &s->q[i * s->n], first, wrap);
    for (c = 0; c < k - 1; c++) {
        int far = -1;
        for (i = 0; i < s->count; i++)
            if (far < 0 || s->near[i] > s->near[far])
                far = i;
        if (far < 0 || !(s->near[far] >= least))
            break;
        chosen[c] = far;
        for (i = 0; i < s->count; i++) {
            swarmik_real d = swarmik_selfmotion_distance(s, &s->q[i * s->n], &s->q[far * s->n], wrap);
            s->near[i] = d < s->near[i] ? d : s->near[i];
        }
    }
    return c;
}
