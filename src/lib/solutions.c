/* solutions.c - the distinct answers of one IK request (solutions.h). */
#include <stddef.h>
#include "swarmik/solutions.h"
#include "swarmik/nullspace.h"
#include "swarmik/kinematics.h"
#include "swarmik/collision.h"
#include "rmath.h"
#include "solver_internal.h"
#include "branches.h"

/* Whole turns tried per joint for aliases: more than any +-2 pi joint has within its limits. */
#define ALIAS_TURNS 2
/* Redundant arms: every this many samples of the family have their branch flips tried. */
#define FLIP_STRIDE 4

void swarmik_solutions_config_default(swarmik_solutions_config *cfg)
{
    cfg->max_solutions = SWARMIK_MAX_SOLUTIONS;
    cfg->distinct = SWARMIK_R(SWARMIK_SOLUTIONS_DISTINCT);
    cfg->distinct_m = SWARMIK_R(SWARMIK_SOLUTIONS_DISTINCT_M);
    cfg->aliases = 0;
    /* Measured with make bench-solutions-kdl (1000 random poses of the UR5 and the
     * IRB 2400, every distinct answer of KDL's LMA from 50 seeds) when those arms' sets
     * came from the flips and cold solves alone (their poses' branches are now made
     * exactly, branches.h; the patience serves the other arms): once the variants of
     * every answer were tried, 12 cold attempts in a row without a new answer leave 6
     * and 0 targets short of KDL's set (8: 10 and 1, at 0.85x the cost on the IRB 2400,
     * whose limits leave 2 or 4 branches; 16: 3 and 0, at 1.18x); at most 64 solves. */
    cfg->max_solves = 64;
    cfg->patience = 12;
}

swarmik_status swarmik_solutions_config_check(const swarmik_solutions_config *cfg,
                                              swarmik_config_fault *fault)
{
    if (cfg == NULL)
        return swarmik_fault(fault, NULL, "a configuration", SWARMIK_EINVAL);
    if (cfg->max_solutions < 1 || cfg->max_solutions > SWARMIK_MAX_SOLUTIONS)
        return swarmik_fault(fault, "max_solutions", "1..SWARMIK_MAX_SOLUTIONS", SWARMIK_EINVAL);
    if (!r_finite(cfg->distinct) || !(cfg->distinct > 0))
        return swarmik_fault(fault, "distinct", "a finite number > 0", SWARMIK_EINVAL);
    if (!r_finite(cfg->distinct_m) || !(cfg->distinct_m > 0))
        return swarmik_fault(fault, "distinct_m", "a finite number > 0", SWARMIK_EINVAL);
    if (cfg->aliases != 0 && cfg->aliases != 1)
        return swarmik_fault(fault, "aliases", "0 or 1", SWARMIK_EINVAL);
    if (cfg->max_solves < 1 || cfg->max_solves > SWARMIK_MAX_ITERATIONS)
        return swarmik_fault(fault, "max_solves", SWARMIK_RULE_COUNT(1, SWARMIK_MAX_ITERATIONS),
                             SWARMIK_EINVAL);
    if (cfg->patience < 1 || cfg->patience > SWARMIK_MAX_ITERATIONS)
        return swarmik_fault(fault, "patience", SWARMIK_RULE_COUNT(1, SWARMIK_MAX_ITERATIONS),
                             SWARMIK_EINVAL);
    return SWARMIK_OK;
}

/* Whether joint j is revolute. */
static int revolute(const swarmik_robot *robot, int j)
{
    return !(robot->kind[j] & SWARMIK_JOINT_PRISMATIC);
}

/*
 * Variant v of answer q as a start: v < n - 2 flips the revolute joints
 * k = v, k + 1, k + 2 as a spherical wrist's other branch does (q_k + pi,
 * -q_k+1, q_k+2 + pi: exact where the three axes meet and the middle one is
 * square to the others, a near seed elsewhere); then joint v - (n - 2)
 * turned by half a turn.  0 when the variant does not apply (a prismatic
 * joint), else 1.  The session takes the start into the limits.
 */
static int make_variant(const swarmik_robot *robot, const swarmik_real q[], int v,
                        swarmik_real out[])
{
    int j, n = robot->n, k = v < n - 2 ? v : v - (n - 2);
    for (j = 0; j < n; j++)
        out[j] = q[j];
    if (v < n - 2) {
        if (!revolute(robot, k) || !revolute(robot, k + 1) || !revolute(robot, k + 2))
            return 0;
        out[k] += out[k] > 0 ? -R_PI : R_PI;
        out[k + 1] = -out[k + 1];
        out[k + 2] += out[k + 2] > 0 ? -R_PI : R_PI;
        return 1;
    }
    if (!revolute(robot, k))
        return 0;
    out[k] += out[k] > 0 ? -R_PI : R_PI;
    return 1;
}

/*
 * q within the limits, each revolute joint moved by whole turns where that
 * brings it in (the start as the limits allow it): 1, or 0 when a joint
 * stays out (the branch a variant points at is beyond the limits; the
 * clamped start would mostly find an answer already found).
 */
static int within(const swarmik_robot *robot, swarmik_real q[])
{
    const swarmik_real turn = 2 * R_PI;
    int j;
    for (j = 0; j < robot->n; j++) {
        swarmik_real lo = robot->joint[j].qmin, hi = robot->joint[j].qmax;
        if (revolute(robot, j) && q[j] > hi && q[j] - turn >= lo)
            q[j] -= turn;
        else if (revolute(robot, j) && q[j] < lo && q[j] + turn <= hi)
            q[j] += turn;
        if (q[j] < lo || q[j] > hi)
            return 0;
    }
    return 1;
}

static int distinct(const swarmik_solutions *s, const swarmik_real q[]);

/*
 * Redundant arms, once the answers' variants are tried: the variants that
 * found a new answer already, of the family's samples (every FLIP_STRIDE-th,
 * each variant once, the samples of pieces traced meanwhile too).  The
 * limits cut a family into many short pieces; the other branches of a
 * sample's arm pose lie on pieces of their own, which no answer's variant
 * may reach.
 */
static int next_sample_variant(swarmik_solutions *s, swarmik_real q[])
{
    const int variants = 2 * s->robot->n - 2;
    long guard;
    for (guard = 0; guard < (long)SWARMIK_SELFMOTION_SAMPLES * variants &&
                    s->flip_from < swarmik_selfmotion_count(&s->family); guard++) {
        int from = s->flip_from, v = s->flip_variant;
        if (++s->flip_variant >= variants) {
            s->flip_variant = 0;
            s->flip_from += FLIP_STRIDE;
        }
        if (v >= 0 && (s->useful & (1UL << v)) &&
            make_variant(s->robot, swarmik_selfmotion_sample(&s->family, from), v, q) &&
            within(s->robot, q) && distinct(s, q)) {
            s->variant = v;
            return 1;
        }
    }
    return 0;
}

/*
 * The next warm start: 1 and the start in q, or 0 when every answer's
 * variants were tried.  The first answer tries every variant; a later one
 * first only those that found a new answer already (a branch flip that
 * worked once tends to work from the other branches too), then the rest.
 * A variant of an answer that another answer's same variant found is
 * skipped (it would most likely lead back), and so is a start not distinct
 * from an answer found (it would only find that answer again).
 */
static int next_variant(swarmik_solutions *s, swarmik_real q[])
{
    const int variants = 2 * s->robot->n - 2;
    int pass, from, v;
    for (pass = 0; pass < 2; pass++)
        for (from = 0; from < s->count; from++)
            for (v = 0; v < variants; v++) {
                unsigned long bit = 1UL << v;
                if ((s->tried[from] & bit) ||
                    (pass == 0 && from > 0 && !(s->useful & bit)))
                    continue;
                s->tried[from] |= bit;
                if (make_variant(s->robot, s->table[from].q, v, q) && within(s->robot, q) && distinct(s, q)) {
                    s->variant = v;
                    return 1;
                }
            }
    return s->redundant && next_sample_variant(s, q);
}

/*
 * A warm refinement's abandon test (problem.h): its iterate, falling, is
 * within the distinct radius of an answer found, so it would only find that
 * answer again (most warm starts do: on 1000 random UR5 poses 22 of the 28
 * per target, whose refinements this cuts from 11 FK passes to 8.4 on the mean).
 */
static int known(void *ctx, const swarmik_real q[], int dim)
{
    (void)dim;
    return !distinct((const swarmik_solutions *)ctx, q);
}

/*
 * The next solve: the request itself first; then a refinement from a
 * variant of an answer found (the other branches of a 6-DOF arm lie a few
 * half turns away), else a cold solve from a derived seed.
 */
static swarmik_status start_solve(swarmik_solutions *s)
{
    swarmik_ik_request req = s->req;
    s->warm = 0;
    if (s->solves > 0) {
        req.start.prefer = SWARMIK_PREFER_NONE;
        req.max_step = 0;
        req.dt = 0;
        s->warm = next_variant(s, req.start.q);
        req.start.has_start = s->warm;
        req.hybrid.refine.abandon = known;
        req.hybrid.refine.abandon_ctx = s;
        if (s->warm) {
            req.hybrid.max_attempts = 1; /* the refinement from the start alone */
        } else {
            /* the attempts the patience has left: each one that adds nothing is a miss */
            long left = s->cfg.patience - s->misses;
            if (left < req.hybrid.max_attempts)
                req.hybrid.max_attempts = left;
            req.seed = swarmik_seed_derive(s->req.seed, (uint64_t)++s->cold);
        }
    }
    return swarmik_ik_session_init(&s->session, s->robot, &req);
}

/* Whether unit directions a and b are parallel (either sense). */
static int parallel(const swarmik_real a[3], const swarmik_real b[3])
{
    swarmik_real c[3];
    c[0] = a[1] * b[2] - a[2] * b[1];
    c[1] = a[2] * b[0] - a[0] * b[2];
    c[2] = a[0] * b[1] - a[1] * b[0];
    return c[0] * c[0] + c[1] * c[1] + c[2] * c[2] < SWARMIK_R(1e-12);
}

/* Whether the line (p, a) passes through x. */
static int on_line(const swarmik_real p[3], const swarmik_real a[3], const swarmik_real x[3])
{
    swarmik_real d[3], t;
    int i;
    for (i = 0; i < 3; i++)
        d[i] = x[i] - p[i];
    t = d[0] * a[0] + d[1] * a[1] + d[2] * a[2];
    for (i = 0; i < 3; i++)
        d[i] -= t * a[i];
    return d[0] * d[0] + d[1] * d[1] + d[2] * d[2] < SWARMIK_R(1e-12);
}

/*
 * The most branches a pose can have, when known: 8 for six revolute joints
 * of which three in a row have parallel axes or axes through one point
 * (Pieper's arms: the position and the orientation part apart, 2 x 2 x 2);
 * 0 (no bound) for any other arm (a general 6R arm has up to 16).  The
 * relation is the same in every configuration: checked at q = 0.
 */
static int branch_bound(const swarmik_robot *robot)
{
    swarmik_real q[SWARMIK_MAX_JOINTS], pose[12], axis[SWARMIK_MAX_JOINTS][3],
        point[SWARMIK_MAX_JOINTS][3], x[3];
    int j, k;
    if (robot->n != 6)
        return 0;
    for (j = 0; j < robot->n; j++) {
        if (!revolute(robot, j))
            return 0;
        q[j] = 0;
    }
    swarmik_fk_axes(robot, q, pose, axis, point);
    for (k = 0; k + 2 < robot->n; k++) {
        swarmik_real n1, t, w[3], c, b2;
        if (parallel(axis[k], axis[k + 1]) && parallel(axis[k + 1], axis[k + 2]))
            return 8;
        /* the meeting point of axes k and k + 1 (closest points of two lines) */
        if (parallel(axis[k], axis[k + 1]))
            continue;
        for (j = 0; j < 3; j++)
            w[j] = point[k][j] - point[k + 1][j];
        c = axis[k][0] * axis[k + 1][0] + axis[k][1] * axis[k + 1][1] + axis[k][2] * axis[k + 1][2];
        b2 = 1 - c * c;
        n1 = w[0] * axis[k][0] + w[1] * axis[k][1] + w[2] * axis[k][2];
        /* the parameter on axis k: (c (w.a1) - (w.a0)) / (1 - c^2) */
        t = (c * (w[0] * axis[k + 1][0] + w[1] * axis[k + 1][1] + w[2] * axis[k + 1][2]) - n1) / b2;
        for (j = 0; j < 3; j++)
            x[j] = point[k][j] + t * axis[k][j];
        if (on_line(point[k + 1], axis[k + 1], x) && on_line(point[k + 2], axis[k + 2], x))
            return 8;
    }
    return 0;
}

/* The family's reject hook: a sample closer to an obstacle than the request's clearance. */
static int too_close(void *ctx, const swarmik_real q[], int dim)
{
    const swarmik_solutions *s = (const swarmik_solutions *)ctx;
    (void)dim;
    return swarmik_collision_clearance(s->req.collision, s->robot, q, NULL) < s->req.clearance;
}

/*
 * More joints than the target's rows (and more than one answer wanted): a
 * family of answers, whose pieces are traced from the answers found and
 * sampled (selfmotion.h) at the request's tolerances, for the spread.
 */
static swarmik_status family_init(swarmik_solutions *s)
{
    const swarmik_ik *ik = &s->session.ik;
    const int rows = ik->mode == SWARMIK_IK_POSE ? 6 : ik->mode == SWARMIK_IK_AXIS ? 5 : 3;
    swarmik_selfmotion_config fc;
    s->redundant = s->robot->n > rows && s->cfg.max_solutions > 1;
    if (!s->redundant)
        return SWARMIK_OK;
    swarmik_selfmotion_config_default(&fc);
    if (s->req.tol > 0)
        fc.tol = s->req.tol;
    if (s->req.tol_rot > 0)
        fc.tol_rot = s->req.tol_rot;
    fc.per_m = s->cfg.distinct / s->cfg.distinct_m;
    /* four pieces fill the table: a piece's stretch of it */
    fc.max_samples = SWARMIK_SELFMOTION_SAMPLES / 4;
    if (s->req.collision != NULL) {
        fc.reject = too_close;
        fc.reject_ctx = s;
    }
    return swarmik_selfmotion_init(&s->family, ik, &fc);
}

/* Whether q lies within the distinct radius of a sample of the family (a piece known). */
static int on_family(const swarmik_solutions *s, const swarmik_real q[])
{
    return swarmik_selfmotion_near(&s->family, q, s->cfg.distinct, !s->cfg.aliases);
}

swarmik_status swarmik_solutions_init(swarmik_solutions *s, const swarmik_robot *robot,
                                      const swarmik_ik_request *req,
                                      const swarmik_solutions_config *cfg)
{
    swarmik_status st;
    if (s == NULL)
        return SWARMIK_EINVAL;
    s->phase = 0;
    if (robot == NULL || req == NULL)
        return SWARMIK_EINVAL;
    st = swarmik_solutions_config_check(cfg, NULL);
    if (st != SWARMIK_OK)
        return st;
    s->robot = robot;
    s->req = *req;
    s->cfg = *cfg;
    s->count = 0;
    s->nearest = req->start.has_start && req->start.prefer == SWARMIK_PREFER_NEAREST;
    s->fallback.n = 0;
    s->solves = 0;
    s->misses = 0;
    s->cold = 0;
    s->useful = 0;
    s->branches = 0;
    s->bound = branch_bound(robot);
    /* a pose alone has isolated branches (a position or an axis has a family of answers) */
    s->exact = req->mode == SWARMIK_IK_POSE && swarmik_branch_class(robot);
    s->mapped = 0;
    s->variant = 0;
    s->warm = 0;
    s->redundant = 0;
    s->tracing = 0;
    s->stop = 0;
    s->flip_from = 0;
    s->flip_variant = 0;
    st = start_solve(s);
    if (st == SWARMIK_OK)
        st = family_init(s);
    if (st == SWARMIK_OK)
        s->phase = 1;
    return st;
}

/* |a - b| as the comparison measures it: modulo a turn for a revolute joint without aliases. */
static swarmik_real joint_difference(const swarmik_solutions *s, int j, swarmik_real a,
                                     swarmik_real b)
{
    return r_turn_distance(a, b, !s->cfg.aliases && !(s->robot->kind[j] & SWARMIK_JOINT_PRISMATIC));
}

/* Whether q is distinct from every answer in the table (and, redundant, from the family). */
static int distinct(const swarmik_solutions *s, const swarmik_real q[])
{
    int k, j;
    if (s->redundant && on_family(s, q))
        return 0;
    for (k = 0; k < s->count; k++) {
        int differs = 0;
        for (j = 0; j < s->robot->n && !differs; j++) {
            int prismatic = (s->robot->kind[j] & SWARMIK_JOINT_PRISMATIC) != 0;
            differs = joint_difference(s, j, q[j], s->table[k].q[j]) >=
                      (prismatic ? s->cfg.distinct_m : s->cfg.distinct);
        }
        if (!differs)
            return 0;
    }
    return 1;
}

/* The table's room: max_solutions answers, or a piece of the family each (redundant). */
static int room(const swarmik_solutions *s)
{
    return s->redundant ? SWARMIK_MAX_SOLUTIONS : s->cfg.max_solutions;
}

/* r into the table when it is distinct and there is room: 1 added, 0 not. */
static int add(swarmik_solutions *s, const swarmik_ik_result *r)
{
    if (s->count >= room(s) || !distinct(s, r->q))
        return 0;
    s->tried[s->count] = 0;
    s->table[s->count++] = *r;
    return 1;
}

/*
 * The aliases of r within the limits: each revolute joint moved by -ALIAS_TURNS..
 * ALIAS_TURNS whole turns, every combination (a mixed-radix count), as answers of
 * their own (the same tool pose; the change from the start recomputed).  1 when any
 * was added.
 */
static int add_aliases(swarmik_solutions *s, const swarmik_ik_result *r)
{
    const int radix = 2 * ALIAS_TURNS + 1;
    const swarmik_robot *robot = s->robot;
    int digit[SWARMIK_MAX_JOINTS], j, added = 0;
    long combo, combos = 1;
    swarmik_ik_result a = *r;
    for (j = 0; j < robot->n; j++) {
        digit[j] = 0;
        /* joints whose limits are narrower than a turn have no alias: one digit value */
        if (!(robot->kind[j] & (SWARMIK_JOINT_PRISMATIC | SWARMIK_JOINT_UNLIMITED)) &&
            robot->joint[j].qmax - robot->joint[j].qmin > 2 * R_PI && combos < 1000000L)
            combos *= radix;
    }
    for (combo = 1; combo < combos && s->count < s->cfg.max_solutions; combo++) {
        int ok = 1;
        for (j = 0; j < robot->n; j++) { /* the next combination */
            if (robot->kind[j] & (SWARMIK_JOINT_PRISMATIC | SWARMIK_JOINT_UNLIMITED) ||
                !(robot->joint[j].qmax - robot->joint[j].qmin > 2 * R_PI))
                continue;
            if (++digit[j] < radix)
                break;
            digit[j] = 0;
        }
        for (j = 0; j < robot->n; j++) {
            a.q[j] = r->q[j] + 2 * R_PI * (swarmik_real)(digit[j] - ALIAS_TURNS);
            ok &= a.q[j] >= robot->joint[j].qmin && a.q[j] <= robot->joint[j].qmax;
        }
        if (!ok)
            continue;
        a.step = a.has_start ? swarmik_max_change(a.q, a.start, a.n) : 0;
        added |= add(s, &a);
    }
    return added;
}

/* r's move as from the request's start (a later solve's own start is a branch flip's). */
static void restart(const swarmik_solutions *s, swarmik_ik_result *r)
{
    int j;
    r->has_start = s->has_start;
    for (j = 0; j < r->n; j++)
        r->start[j] = s->has_start ? s->start[j] : 0;
    r->step = s->has_start ? swarmik_max_change(r->q, r->start, r->n) : 0;
}

/* The clock hook's time (s), or -1 without one. */
static double clock_s(const swarmik_solutions *s)
{
    return s->req.hooks.clock != NULL ? s->req.hooks.clock(s->req.hooks.clock_ctx) : -1;
}

/*
 * q judged as a session judges an answer (session.h: both errors against the
 * tolerances, the clearance with a collision model), into r; evaluations the
 * FK passes that made q.  The later solves' rules: no jump, no speed bound.
 */
static void judge(swarmik_solutions *s, const swarmik_real q[], long evaluations, double t0,
                  swarmik_ik_result *r)
{
    const swarmik_ik_session *ss = &s->session;
    int j;
    r->n = s->robot->n;
    for (j = 0; j < r->n; j++)
        r->q[j] = q[j];
    r->f = swarmik_problem_eval(&ss->problem, q);
    r->verdict = swarmik_ik_assess(&ss->ik, q, r->f, s->req.tol, s->req.tol_rot, &r->error,
                                   &r->rot_error);
    r->clearance_m = s->req.collision != NULL
                         ? swarmik_collision_clearance(s->req.collision, s->robot, q, NULL)
                         : SWARMIK_CLEARANCE_NONE;
    if (r->verdict == SWARMIK_IK_OK && r->clearance_m < s->req.clearance)
        r->verdict = SWARMIK_IK_COLLISION;
    r->speed_ratio = 0;
    restart(s, r);
    r->iterations = 0;
    r->best_iteration = 0;
    r->evaluations = evaluations + 1;
    r->compute_time_s = t0 < 0 ? -1 : clock_s(s) - t0;
    r->solution_time_s = r->compute_time_s;
    r->stop = r->verdict == SWARMIK_IK_OK ? SWARMIK_STOP_TOLERANCE : SWARMIK_STOP_ITERATIONS;
}

/*
 * With a start, each revolute joint of q (within the limits) moved by the
 * whole turns that bring it nearest the start and keep it within them:
 * the alias a path would take.
 */
static void toward_start(const swarmik_solutions *s, swarmik_real q[])
{
    const swarmik_real turn = 2 * R_PI;
    int j, k;
    for (j = 0; j < s->robot->n && s->has_start; j++) {
        swarmik_real d = (s->start[j] - q[j]) / turn, best = q[j];
        long m = (long)(d < 0 ? d - SWARMIK_R(0.5) : d + SWARMIK_R(0.5));
        if (!revolute(s->robot, j))
            continue;
        for (k = -1; k <= 1; k++) {
            swarmik_real v = q[j] + turn * (swarmik_real)(m + k);
            if (v >= s->robot->joint[j].qmin && v <= s->robot->joint[j].qmax &&
                r_fabs(v - s->start[j]) < r_fabs(best - s->start[j]))
                best = v;
        }
        q[j] = best;
    }
}

/*
 * Every branch of the pose from answer r (branches.h: the arm's class has
 * at most SWARMIK_BRANCHES, each unique): each made exactly, taken into the
 * limits (whole turns) and judged; one within the tolerances joins the
 * table.  1 when that settles the set: every branch is in the table or
 * shown absent (out of reach, beyond the limits, or within the tolerances
 * but too near an obstacle); 0 when a branch was singular or missed the
 * tolerances (the flips and cold solves go on from the table).
 */
static int map_branches(swarmik_solutions *s, const swarmik_ik_result *r)
{
    swarmik_real q[SWARMIK_MAX_JOINTS];
    swarmik_ik_result a;
    int b, settled = 1;
    s->mapped = 1;
    for (b = 0; b < SWARMIK_BRANCHES && s->count < room(s); b++) {
        long passes = 0;
        double t0 = clock_s(s);
        int st = swarmik_branch_map(s->robot, r->q, b, q, &passes);
        if (st < 0)
            settled = 0;
        if (st <= 0 || !within(s->robot, q) || !distinct(s, q))
            continue;
        toward_start(s, q);
        judge(s, q, passes, t0, &a);
        if (a.verdict == SWARMIK_IK_OK) {
            int added = add(s, &a);
            s->branches += added;
            if (added && s->cfg.aliases)
                (void)add_aliases(s, &a);
        } else if (a.verdict != SWARMIK_IK_COLLISION) {
            settled = 0;
        }
    }
    return settled;
}

/* The finished solve's answer: filed, and whether to stop. */
static int file_answer(swarmik_solutions *s)
{
    const swarmik_ik_result *r = swarmik_ik_session_result(&s->session);
    int added = 0, j;
    s->solves++;
    if (r == NULL)
        return 1;
    if (s->solves == 1) { /* the request's start as the session used it: every answer's */
        s->has_start = r->has_start;
        for (j = 0; j < r->n; j++)
            s->start[j] = r->start[j];
    }
    if (r->verdict == SWARMIK_IK_OK) {
        swarmik_ik_result a = *r;
        restart(s, &a);
        added = add(s, &a);
        s->branches += added;
        if (added && s->warm) {
            s->useful |= 1UL << s->variant;
            s->tried[s->count - 1] |= 1UL << s->variant;
        }
        if (added && s->cfg.aliases)
            (void)add_aliases(s, &a);
        if (s->redundant && !on_family(s, a.q)) { /* a new piece, in the table or not */
            s->tracing = swarmik_selfmotion_add(&s->family, a.q);
            added |= s->tracing;
        }
        if (added && s->exact && !s->mapped && map_branches(s, &a))
            return 1; /* every branch is in the table: the set is complete */
    } else if (s->fallback.n == 0 || r->f < s->fallback.f) {
        s->fallback = *r;
    }
    if (!s->warm)
        s->misses = added ? 0 : s->misses + (r->iterations > 1 ? r->iterations : 1);
    return (s->redundant ? swarmik_selfmotion_count(&s->family) >= s->family.capacity
                         : s->count >= room(s)) || s->misses >= s->cfg.patience ||
           (s->bound > 0 && s->branches >= s->bound) ||
           s->cold >= s->cfg.max_solves;
}

/*
 * Best first by the request's preference: a stable insertion sort (at most
 * SWARMIK_MAX_SOLUTIONS answers) by the step for NEAREST with a start, by
 * the distance from the middle of the limits for CENTER, by the
 * manipulability (the largest first) for MANIPULABILITY (nullspace.h); else
 * the order found.
 */
static void order(swarmik_solutions *s)
{
    swarmik_real key[SWARMIK_MAX_SOLUTIONS];
    swarmik_prefer p = s->req.start.prefer;
    int i, k;
    if (!s->nearest && p != SWARMIK_PREFER_CENTER && p != SWARMIK_PREFER_MANIPULABILITY)
        return;
    for (i = 0; i < s->count; i++)
        key[i] = s->nearest ? s->table[i].step
                 : p == SWARMIK_PREFER_CENTER
                     ? swarmik_preference_value(&s->session.ik, p, NULL, s->table[i].q)
                     : -swarmik_preference_value(&s->session.ik, p, NULL, s->table[i].q);
    for (i = 1; i < s->count; i++) {
        swarmik_ik_result t = s->table[i];
        swarmik_real kt = key[i];
        for (k = i; k > 0 && key[k - 1] > kt; k--) {
            s->table[k] = s->table[k - 1];
            key[k] = key[k - 1];
        }
        s->table[k] = t;
        key[k] = kt;
    }
}

/*
 * A redundant arm's answers spread over its family: the first by the
 * preference stays first; the others are the samples that farthest-point
 * sampling picks (selfmotion.h), by the distinct measure, none nearer than
 * distinct to another.  Each judged as a solve's answer is; it had no solve
 * of its own: no iterations, FK passes or times.
 */
static void spread(swarmik_solutions *s)
{
    const swarmik_ik *ik = &s->session.ik;
    int chosen[SWARMIK_MAX_SOLUTIONS], k, m;
    if (s->count == 0 || s->table[0].verdict != SWARMIK_IK_OK)
        return;
    m = swarmik_selfmotion_spread(&s->family, s->table[0].q, s->cfg.max_solutions, s->cfg.distinct,
                                  !s->cfg.aliases, chosen);
    if (m == 0)
        return; /* the table's answers stay: no family was traced */
    s->count = 1;
    for (k = 0; k < m; k++) {
        swarmik_ik_result *r = &s->table[s->count];
        const swarmik_real *q = swarmik_selfmotion_sample(&s->family, chosen[k]);
        int j;
        *r = s->table[0];
        for (j = 0; j < r->n; j++)
            r->q[j] = q[j];
        r->f = swarmik_ik_objective((void *)ik, r->q, r->n);
        r->verdict = swarmik_ik_assess(ik, r->q, r->f, s->session.tol, s->session.tol_rot, &r->error,
                                       &r->rot_error);
        r->step = r->has_start ? swarmik_max_change(r->q, r->start, r->n) : 0;
        r->speed_ratio = 0;
        if (s->req.collision != NULL)
            r->clearance_m = swarmik_collision_clearance(s->req.collision, s->robot, r->q, NULL);
        r->iterations = 0;
        r->best_iteration = 0;
        r->evaluations = 0;
        r->solution_time_s = 0;
        r->compute_time_s = 0;
        s->count++;
    }
}

/* The solves are over (stop) or the next one starts. */
static swarmik_status next_solve(swarmik_solutions *s, int stop)
{
    swarmik_status st;
    if (!stop) {
        st = start_solve(s);
        return st == SWARMIK_OK ? SWARMIK_OK : st;
    }
    if (s->count == 0 && s->fallback.n > 0)
        s->table[s->count++] = s->fallback;
    order(s);
    if (s->redundant)
        spread(s);
    s->phase = 2;
    return SWARMIK_DONE;
}

swarmik_status swarmik_solutions_step(swarmik_solutions *s)
{
    swarmik_status st;
    if (s == NULL || s->phase == 0)
        return SWARMIK_EINVAL;
    if (s->phase == 2)
        return SWARMIK_DONE;
    if (s->tracing) { /* one step along a piece of the family a call */
        if (swarmik_selfmotion_step(&s->family) == SWARMIK_OK)
            return SWARMIK_OK;
        s->tracing = 0;
        return next_solve(s, s->stop);
    }
    st = swarmik_ik_session_step(&s->session);
    if (st != SWARMIK_DONE)
        return st;
    s->stop = file_answer(s);
    return s->tracing ? SWARMIK_OK : next_solve(s, s->stop);
}

swarmik_status swarmik_solutions_run(swarmik_solutions *s)
{
    swarmik_status st = SWARMIK_OK;
    long n;
    if (s == NULL)
        return SWARMIK_EINVAL;
    /* at most max_solves solves, each within its own budget (session.h): the guards
     * only make the bounds visible */
    for (n = 0; n <= SWARMIK_MAX_ITERATIONS && st == SWARMIK_OK; n++) {
        long solves = s->solves, guard;
        for (guard = 0; guard <= SWARMIK_MAX_ITERATIONS + 1 && st == SWARMIK_OK &&
                        s->solves == solves; guard++)
            st = swarmik_solutions_step(s);
    }
    return st;
}

int swarmik_solutions_count(const swarmik_solutions *s)
{
    return s != NULL && s->phase == 2 ? s->count : 0;
}

const swarmik_ik_result *swarmik_solutions_get(const swarmik_solutions *s, int k)
{
    return s != NULL && s->phase == 2 && k >= 0 && k < s->count ? &s->table[k] : NULL;
}
