/*
 * swarmik/lookahead.h - answers along a path chosen with the rows ahead.
 *
 * A follower that knows only the rows so far takes the answer nearest the
 * previous one.  Where a redundant arm's self-motion (the 1-D family of
 * joint vectors with the same pose, for a 7-joint arm and a 6-D pose, or
 * a 6-joint arm and a tool axis) pinches near a singular stretch, the
 * nearest answer can end on a side of the pinch from which the next rows
 * are reached only by a jump.  A window holds the last rows of a path
 * (their targets and answers) before they are given out; when a row's
 * step is a jump against the window's others, a plan looks at the whole
 * window at once:
 *  - each row's self-motion is sampled (once a row) by the self-motion
 *    tracer (selfmotion.h: steps of spacing, each re-converged by the
 *    target's Levenberg-Marquardt and kept within tol and tol_rot) from its
 *    answer and from the LM answer nearest the row before it (a solve that
 *    jumped has its answer far from the part that matters), at most
 *    SWARMIK_LOOKAHEAD_SAMPLES / 2 samples a piece, those up to radius from
 *    where the piece began kept; then the exact aliases of the samples:
 *    where three consecutive joint
 *    axes meet in a point with the middle one across the others (a
 *    spherical shoulder or wrist), (q_k + pi, -q_k+1, q_k+2 + pi) is the
 *    same pose; which triples of a robot do that is found at init, by FK;
 *  - a dynamic programme over the window picks one candidate a row (the
 *    row's answer or a sample) minimising the largest joint step of the
 *    whole window, from the last answer given out, then the sum of the
 *    squared steps (a bottleneck path);
 *  - the plan replaces the window's answers only when its largest step is
 *    at most 1/gain of theirs, and then polishes each replaced answer
 *    towards the middle of its neighbours along its self-motion
 *    (swarmik_nullspace_prefer, NEAREST), keeping a polish only when it
 *    lowers the larger of the row's two steps.
 * Every answer the plan gives is the target's own LM answer, converged to
 * cfg.refine.tol or within cfg.tol and cfg.tol_rot, within the joint
 * limits.  Deterministic (no randomness); stack and the caller's struct
 * only: sizeof(swarmik_lookahead) (about 0.85 MiB in double with the
 * default limits, 0.45 MiB in float, a tracer included): static or pooled
 * memory.  Bounded: a row's sampling costs at most SWARMIK_LOOKAHEAD_SAMPLES
 * tracer steps and 4 refinements a sample (cfg.refine.max_iterations FK
 * passes each), a plan rows * (SAMPLES + 1)^2 joint-vector distances and
 * rows * SWARMIK_LOOKAHEAD_POLISH preference calls.  Targets whose
 * self-motion is not one-dimensional (position targets, a 7-joint arm's
 * tool axis) are held and given out unchanged.
 *
 *   swarmik_lookahead_init(&la, &robot, &cfg, start);   start: NULL or the arm's joints
 *   for each row: solve it from swarmik_lookahead_start(&la) (a follower), then
 *       if (swarmik_lookahead_full(&la)) swarmik_lookahead_pop(&la, q, &changed);   give out
 *       swarmik_lookahead_push(&la, &ik, answer);
 *   at the end of the path: pop until swarmik_lookahead_count(&la) is 0.
 */
#ifndef SWARMIK_LOOKAHEAD_H
#define SWARMIK_LOOKAHEAD_H

#include "swarmik/ik.h"
#include "swarmik/problem.h"
#include "swarmik/selfmotion.h"

#ifdef __cplusplus
extern "C" {
#endif

#define SWARMIK_LOOKAHEAD_ROWS 40     /* the largest window */
#define SWARMIK_LOOKAHEAD_SAMPLES 256 /* samples of a row's self-motion, aliases included */
#define SWARMIK_LOOKAHEAD_JOINTS 7    /* a curve of answers: 7 joints for a pose, 6 for an axis */
#define SWARMIK_LOOKAHEAD_POLISH 3    /* polishing sweeps over the window after a plan */

typedef struct swarmik_lookahead_config {
    int rows;              /* the window: rows held, 2..SWARMIK_LOOKAHEAD_ROWS; default 32 */
    swarmik_real spacing;  /* rad: the tracer's step (selfmotion.h's metric: the largest
                              joint change); default 1 degree */
    swarmik_real radius;   /* the samples stay this close to the row's answer (any joint);
                              default 60 degrees */
    swarmik_real trigger;  /* a plan when a row's step exceeds trigger times the median
                              step of the window's earlier rows (and spacing); default 2 */
    swarmik_real gain;     /* a plan is taken when its largest step is at most 1/gain of
                              the answers'; default 1.5 */
    swarmik_real tol, tol_rot;    /* an answer: position error <= tol (m) and rotation error
                                     <= tol_rot (rad), swarmik_ik_errors; both > 0; default
                                     SWARMIK_DEFAULT_TOL (a session's acceptance) */
    swarmik_refine_config refine; /* the corrector's LM (its answers: converged to refine.tol,
                                     or within tol and tol_rot); default
                                     swarmik_refine_config_default with 100 iterations */
} swarmik_lookahead_config;

void swarmik_lookahead_config_default(swarmik_lookahead_config *cfg);

/* SWARMIK_OK, or SWARMIK_EINVAL / SWARMIK_ETOOBIG with the field in fault (may be NULL). */
swarmik_status swarmik_lookahead_config_check(const swarmik_lookahead_config *cfg,
                                              swarmik_config_fault *fault);

/* One row of the window. */
typedef struct swarmik_lookahead_row {
    swarmik_ik ik;                                 /* its target (the robot by pointer) */
    swarmik_real q[SWARMIK_MAX_JOINTS];            /* its answer: the caller's or a plan's */
    int changed;                                   /* 1: a plan's */
    int count;                                     /* samples; -1: not sampled yet */
    swarmik_real sample[SWARMIK_LOOKAHEAD_SAMPLES][SWARMIK_LOOKAHEAD_JOINTS];
    /* a plan's scratch, per candidate (0 the answer, 1..count the samples): */
    swarmik_real worst[SWARMIK_LOOKAHEAD_SAMPLES + 1];
    swarmik_real sum[SWARMIK_LOOKAHEAD_SAMPLES + 1];
    short from[SWARMIK_LOOKAHEAD_SAMPLES + 1];
} swarmik_lookahead_row;

/* The window, caller-owned. */
typedef struct swarmik_lookahead {
    const swarmik_robot *robot;
    swarmik_lookahead_config cfg;
    unsigned aliases;                         /* bit k: joints k, k+1, k+2 flip (see above) */
    int has_anchor;                           /* the last answer given out (or the start): */
    swarmik_real anchor[SWARMIK_MAX_JOINTS];
    int first, count;                         /* the rows: a ring */
    long plans, taken;                        /* plans made, and taken */
    long evaluations;                         /* FK passes of sampling and polishing so far */
    swarmik_selfmotion tracer;                /* sampling's scratch */
    swarmik_lookahead_row row[SWARMIK_LOOKAHEAD_ROWS];
} swarmik_lookahead;

/*
 * Start a path: start (robot->n values, may be NULL) is where the arm is;
 * the robot is kept by pointer.  SWARMIK_EINVAL for NULLs or a bad cfg,
 * SWARMIK_ENOTFINITE for a non-finite start.
 */
swarmik_status swarmik_lookahead_init(swarmik_lookahead *la, const swarmik_robot *robot,
                                      const swarmik_lookahead_config *cfg,
                                      const swarmik_real start[]);

/* Where the next row starts: the newest row's answer, else the anchor, else NULL. */
const swarmik_real *swarmik_lookahead_start(const swarmik_lookahead *la);

/* Rows held; 1 when as many as cfg.rows (pop one before the next push). */
int swarmik_lookahead_count(const swarmik_lookahead *la);
int swarmik_lookahead_full(const swarmik_lookahead *la);

/*
 * Add a row: ik its target (copied; ik's robot must be la's), q its answer
 * (robot->n values, e.g. a follower's from swarmik_lookahead_start); may
 * plan (above).  SWARMIK_EINVAL for NULLs, another robot or a full window,
 * SWARMIK_ENOTFINITE for a non-finite q.
 */
swarmik_status swarmik_lookahead_push(swarmik_lookahead *la, const swarmik_ik *ik,
                                      const swarmik_real q[]);

/*
 * Give out the oldest row: its answer into q (robot->n values), *changed 1
 * when a plan replaced it (may be NULL); it becomes the anchor.
 * SWARMIK_EINVAL for NULLs or an empty window.
 */
swarmik_status swarmik_lookahead_pop(swarmik_lookahead *la, swarmik_real q[], int *changed);

#ifdef __cplusplus
}
#endif

#endif /* SWARMIK_LOOKAHEAD_H */
