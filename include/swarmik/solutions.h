/*
 * swarmik/solutions.h - every solution of one target: a table of distinct answers.
 *
 * A 6-DOF arm has up to 8 isolated solutions of a pose (elbow up or down,
 * wrist flipped or not, shoulder left or right), and more where a joint
 * spans more than a turn (its aliases, q + 2 pi k); a redundant arm has a
 * family of them.  A solution set solves one IK request (session.h) many
 * times and keeps the answers within the tolerances that are distinct:
 *
 *   static swarmik_solutions set;          large (a session): static
 *   swarmik_solutions_config cfg;
 *   swarmik_solutions_config_default(&cfg);
 *   cfg.max_solutions = 8;
 *   if (swarmik_solutions_init(&set, &robot, &req, &cfg) == SWARMIK_OK)
 *       while (swarmik_solutions_step(&set) == SWARMIK_OK) ;   one solver step a call
 *   for (k = 0; k < swarmik_solutions_count(&set); k++)
 *       r = swarmik_solutions_get(&set, k);   the k-th answer, judged (session.h)
 *
 * The rules:
 *  - solve 1 is the request itself (its seed, start and preference: the
 *    answer a single solve gives); the later ones have no preference, no
 *    max_step and no dt;
 *  - a pose target of an arm whose branches follow from the chain's
 *    geometry (six revolute joints, axes 2 and 3 parallel, axis 5 square
 *    to axes 4 and 6 and meeting both, and axes 4, 5 and 6 through one
 *    point or axes 2, 3 and 4 parallel: the spherical-wrist industrial arms
 *    and the UR family; read from the robot model): the first answer found
 *    gives every branch of the pose, each made exactly from it (the
 *    shoulder, the elbow and the wrist either way: at most 8, each unique
 *    modulo whole turns; a few FK passes each, no solve), taken into the
 *    limits by whole turns (with a start: the turns nearest it) and judged
 *    as a solve's answer is (iterations 0).  When every branch is in the
 *    table or shown absent (out of reach, beyond the limits, in collision)
 *    the set is complete and the solves stop; a branch the pose makes
 *    singular (the point where axes 5 and 6 meet on axis 1, the arm
 *    straight, axes 4 and 6 parallel) or one that misses the tolerances
 *    leaves the search below to go on;
 *  - otherwise each answer found is a start for more: the
 *    refinement alone (hybrid.max_attempts 1) from its branch flips, the
 *    variants: for each k, joints k, k + 1, k + 2 (revolute) flipped as a
 *    spherical wrist's other branch is (q_k + pi, -q_k+1, q_k+2 + pi), then
 *    each revolute joint turned by half a turn.  The first answer tries
 *    every variant; a later one first those that found a new answer
 *    already (not the one it was found by), then the rest.  A start beyond
 *    the limits (whole turns taken where that brings it in) or not distinct
 *    from an answer in the table is skipped, and a refinement whose
 *    iterate comes within the distinct radius of an answer in the table
 *    is given up there (refine.abandon, problem.h: it would only find that
 *    answer again).  When no variant is left, a
 *    cold solve (no start) with the seed swarmik_seed_derive(req->seed, c)
 *    for its c-th cold solve, whose attempts (hybrid.h) are given up as
 *    the warm refinements are and at most as many as patience has left;
 *  - an answer joins the table when its verdict is ok and it is distinct
 *    from every answer there: some joint differs by at least distinct (rad,
 *    measured modulo 2 pi for a revolute joint unless aliases is 1) or
 *    distinct_m (m, a prismatic joint);
 *  - aliases 1: each new answer's aliases within the limits (revolute
 *    joints moved by whole turns) join the table too, as distinct answers;
 *  - the solves stop once the table holds max_solutions answers, after
 *    patience cold attempts in a row added none, after max_solves cold
 *    solves (the warm ones are bounded by the table: 2 n - 2 per answer),
 *    or once a pose's every branch is found where the arm bounds them: 8
 *    solves' answers for six revolute joints of which three in a row have
 *    parallel axes or axes through one point (Pieper's arms; a general 6R
 *    arm, up to 16, has no such stop);
 *  - every answer's start and step are the request's (the start as solve
 *    1 used it: within the limits), whichever solve found it;
 *  - order: best first by the request's preference: nearest to the start
 *    first (the largest joint change, as result.step) when the request has
 *    a start and prefers NEAREST, the nearest the middle of the limits first
 *    for CENTER, the largest manipulability first for MANIPULABILITY
 *    (swarmik_preference_value, nullspace.h); else in the order found (the
 *    request's own answer first);
 *  - no ok answer at all: the table holds the solve with the least
 *    objective value (its verdict says why), so there is always one.
 * Redundant arms (more joints than the target's rows: 6 for a pose, 5 for
 * a tool axis, 3 for a position) have a family of answers, and max_solutions
 * > 1 spreads the answers over it:
 *  - each answer that joins the table is a piece of the family: the set
 *    traces it (selfmotion.h: steps along the null space, each re-converged
 *    to the request's tol and tol_rot, within the limits and, with a
 *    collision model, the clearance) before the next solve, at most
 *    SWARMIK_SELFMOTION_SAMPLES / 4 samples a piece; the branch flips and
 *    cold solves above seed the other pieces;
 *  - a start, an iterate or an answer within distinct of a sample is on a
 *    piece known (skipped, given up, not added as above); the table holds
 *    up to SWARMIK_MAX_SOLUTIONS pieces whatever max_solutions is (the
 *    solves stop when it is full);
 *  - then the first answer by the order above stays first, and the others
 *    are chosen by farthest-point sampling on the samples of every piece
 *    (swarmik_selfmotion_spread), by the distinct measure (the largest
 *    joint difference, modulo 2 pi unless aliases is 1, prismatic joints
 *    weighted distinct / distinct_m), none nearer than distinct to
 *    another: fewer than max_solutions when the family is that small.  Its
 *    covering radius is at most twice the least any max_solutions samples
 *    achieve.  These answers had no solve of their own: iterations,
 *    evaluations and times 0, speed_ratio 0, the first answer's start.
 * max_solutions 1 is the single solve on any arm.
 */
#ifndef SWARMIK_SOLUTIONS_H
#define SWARMIK_SOLUTIONS_H

#include "swarmik/session.h"
#include "swarmik/selfmotion.h"

#ifdef __cplusplus
extern "C" {
#endif

/* How distinct answers must be by default: 10 degrees (in rad), or 10 m for a prismatic joint. */
#define SWARMIK_SOLUTIONS_DISTINCT 0.17453292519943295
#define SWARMIK_SOLUTIONS_DISTINCT_M 10.0

typedef struct swarmik_solutions_config {
    int max_solutions;      /* 1..SWARMIK_MAX_SOLUTIONS; default SWARMIK_MAX_SOLUTIONS */
    swarmik_real distinct;  /* > 0, rad: a revolute joint's least difference; default 10 deg */
    swarmik_real distinct_m; /* > 0, m: a prismatic joint's; default 10 (the CLI's one number) */
    int aliases;            /* 1: whole turns apart are distinct, and aliases are listed;
                               0 (default): answers are compared modulo 2 pi */
    long max_solves;        /* cold solves: 1..SWARMIK_MAX_ITERATIONS; default 64 */
    long patience;          /* 1..SWARMIK_MAX_ITERATIONS: stop after this many cold attempts
                               in a row added nothing; default 12 */
} swarmik_solutions_config;

void swarmik_solutions_config_default(swarmik_solutions_config *cfg);

/* SWARMIK_OK or SWARMIK_EINVAL, with the field and its rule in fault (may be NULL). */
swarmik_status swarmik_solutions_config_check(const swarmik_solutions_config *cfg,
                                              swarmik_config_fault *fault);

/*
 * The state, caller-owned.  Large (a session, a copy of the request and
 * SWARMIK_MAX_SOLUTIONS results; sizeof tells): static or pooled memory.
 * The robot is kept by pointer.
 */
typedef struct swarmik_solutions {
    const swarmik_robot *robot;
    swarmik_ik_request req;            /* the request; each solve sets its seed and start */
    swarmik_solutions_config cfg;
    int count;                         /* answers in table */
    int nearest;                       /* 1: ordered by the change from the start */
    swarmik_ik_result table[SWARMIK_MAX_SOLUTIONS];
    swarmik_ik_result fallback;        /* the least objective value so far (no ok answer) */
    long solves, misses;               /* solves finished; cold ones in a row adding nothing */
    long cold;                         /* cold solves started */
    unsigned long tried[SWARMIK_MAX_SOLUTIONS]; /* each answer's variants tried (bits) */
    unsigned long useful;              /* the variants that found a new answer (bits) */
    int variant, warm;                 /* the current warm start's variant; 1: warm */
    int branches, bound;               /* answers found by solves; the most a pose has (0: ?) */
    int exact, mapped;                 /* 1: the arm's branches are made exactly; 1: made */
    int has_start;                     /* the request's start as its solve used it: */
    swarmik_real start[SWARMIK_MAX_JOINTS]; /* every answer's step is from it */
    int phase;                         /* 0 not initialised, 1 running, 2 finished */
    swarmik_ik_session session;        /* the current solve */
    int redundant;                     /* 1: a family of answers, spread (more joints than rows) */
    int tracing, stop;                 /* 1: a piece being traced; 1: the solves are over */
    swarmik_selfmotion family;         /* redundant: the pieces traced from the answers */
} swarmik_solutions;

/*
 * Set up the solves of req for robot (kept by pointer).  The errors of the
 * config check and of swarmik_ik_session_init for the request.
 */
swarmik_status swarmik_solutions_init(swarmik_solutions *s, const swarmik_robot *robot,
                                      const swarmik_ik_request *req,
                                      const swarmik_solutions_config *cfg);

/*
 * One step of the current solve (session.h); a solve's last step also
 * files its answer.  SWARMIK_OK: more to do; SWARMIK_DONE: the table is
 * final; SWARMIK_EINVAL for NULL or a state whose init failed.
 */
swarmik_status swarmik_solutions_step(swarmik_solutions *s);

/* Steps until done: SWARMIK_DONE, or the error of a step. */
swarmik_status swarmik_solutions_run(swarmik_solutions *s);

/* The answers once done (at least 1); 0 for NULL or a set not finished. */
int swarmik_solutions_count(const swarmik_solutions *s);

/* Answer k (0: the first by the order above), or NULL when k is out of range. */
const swarmik_ik_result *swarmik_solutions_get(const swarmik_solutions *s, int k);

#ifdef __cplusplus
}
#endif

#endif /* SWARMIK_SOLUTIONS_H */
