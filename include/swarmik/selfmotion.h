/*
 * swarmik/selfmotion.h - the self-motion of a redundant arm: the family of
 * answers of one target, traced and sampled, and answers spread over it.
 *
 * An arm of n joints on a target of m task rows (3 for a position, 5 for a
 * tool axis, 6 for a pose; nullspace.h) has, where n > m, a family of exact
 * answers of n - m dimensions (a 7-DOF arm: a curve for a pose, a 4-D one
 * for a position), possibly in several pieces (the branches of its
 * shoulder, elbow and wrist, cut by the joint limits).  A tracer samples
 * the pieces it is given an answer of:
 *
 *   static swarmik_selfmotion fam;          large (SWARMIK_SELFMOTION_REALS reals): static
 *   swarmik_selfmotion_config cfg;
 *   swarmik_selfmotion_config_default(&cfg);
 *   cfg.tol = ...; cfg.tol_rot = ...;
 *   swarmik_selfmotion_init(&fam, &ik, &cfg);              ik: the target (ik.h), copied
 *   if (swarmik_selfmotion_add(&fam, q))                   q: an answer, a piece's first sample
 *       while (swarmik_selfmotion_step(&fam) == SWARMIK_OK) ;   one re-convergence a call
 *   k = swarmik_selfmotion_spread(&fam, first, 8, min, 1, chosen);   farthest-point sampling
 *
 * The rules:
 *  - the metric: d(a, b) = max_j w_j |a_j - b_j|, w_j 1 for a revolute
 *    joint (rad) and per_m for a prismatic one (rad per m); with wrap 1 a
 *    revolute joint's difference is taken modulo 2 pi (the tracing itself
 *    never wraps: its samples are joint values within the limits);
 *  - a step: from a sample, along each of the d = n - m directions of the
 *    null-space basis there (swarmik_nullspace_basis), both ways, scaled
 *    to the length step (d = 1) or step_wide (d >= 2) in the metric; a
 *    move beyond a joint limit is halved once and otherwise not made (the
 *    piece ends at the limit); the move is re-converged with the target's
 *    Levenberg-Marquardt (swarmik_refine_pose, at most max_iterations
 *    iterations) and kept as a new sample when its errors are within tol
 *    (m) and tol_rot (rad, pose and axis targets), it lies between a
 *    quarter and 3 steps from where it started, and it is more than half a
 *    step from every sample so far (where a curve closes on itself, or
 *    meets a stretch already traced, no sample is added);
 *  - the order: breadth first from the piece's first sample (a curve grows
 *    both ways at once); a piece ends when no sample is left to step from,
 *    when it holds max_samples samples, or when the table is full:
 *    capacity min(SWARMIK_SELFMOTION_SAMPLES, SWARMIK_SELFMOTION_REALS / n)
 *    samples of all pieces together (1024 for 7 joints);
 *  - a sample rejected by the reject hook (non-zero) is neither kept nor
 *    stepped from (e.g. a clearance the caller wants kept).
 * A step costs one Jacobian and n projections when it starts from a new
 * sample, one re-convergence (at most max_iterations FK passes and
 * Jacobians), and a distance to each sample so far.  No heap, no stdio;
 * every loop bounded by the capacity, n or max_iterations.
 */
#ifndef SWARMIK_SELFMOTION_H
#define SWARMIK_SELFMOTION_H

#include "swarmik/ik.h"
#include "swarmik/problem.h"

#ifdef __cplusplus
extern "C" {
#endif

#define SWARMIK_SELFMOTION_REALS 8192   /* the sample table: reals of all samples' joints */
#define SWARMIK_SELFMOTION_SAMPLES 1024 /* the most samples, however few the joints */
#define SWARMIK_SELFMOTION_CHUNK 8     /* samples a box of near's (consecutive: one stretch) */
#define SWARMIK_SELFMOTION_STEP 0.1       /* rad: a step on a 1-D family (about 5.7 degrees) */
#define SWARMIK_SELFMOTION_STEP_WIDE 0.35 /* rad: a step on a family of 2 or more dimensions */

typedef struct swarmik_selfmotion_config {
    swarmik_real step;       /* > 0, rad: a step on a 1-D family; default SWARMIK_SELFMOTION_STEP */
    swarmik_real step_wide;  /* > 0, rad: on a wider family; default SWARMIK_SELFMOTION_STEP_WIDE */
    swarmik_real per_m;      /* > 0, rad per m: a prismatic joint's weight; default 10 */
    swarmik_real tol;        /* > 0, m: a sample's largest position error; default
                                SWARMIK_DEFAULT_TOL */
    swarmik_real tol_rot;    /* > 0, rad: its largest rotation error; default SWARMIK_DEFAULT_TOL */
    int max_samples;         /* 1..SWARMIK_SELFMOTION_SAMPLES: a piece's most samples; default
                                SWARMIK_SELFMOTION_SAMPLES */
    long max_iterations;     /* 1..SWARMIK_MAX_ITERATIONS: LM iterations a step; default 30 */
    swarmik_abandon_fn reject; /* NULL (default): none; else non-zero drops a sample */
    void *reject_ctx;          /* its ctx */
} swarmik_selfmotion_config;

void swarmik_selfmotion_config_default(swarmik_selfmotion_config *cfg);

/* SWARMIK_OK or SWARMIK_EINVAL, with the field and its rule in fault (may be NULL). */
swarmik_status swarmik_selfmotion_config_check(const swarmik_selfmotion_config *cfg,
                                               swarmik_config_fault *fault);

/* The state, caller-owned (sizeof tells: about 91 KiB in double): static or pooled memory. */
typedef struct swarmik_selfmotion {
    swarmik_ik ik;                     /* the target, copied (its robot by pointer) */
    swarmik_selfmotion_config cfg;
    int n, capacity, count;            /* joints; the most samples; samples so far */
    int first, head, tries, dim;       /* the piece's first sample; the sample stepped from,
                                          the steps tried from it and its basis' size */
    long evaluations;                  /* FK passes and Jacobians so far */
    int phase;                         /* 0 not initialised, 1 idle, 2 tracing a piece */
    swarmik_real basis[SWARMIK_MAX_JOINTS][SWARMIK_MAX_JOINTS]; /* at the head sample */
    swarmik_real q[SWARMIK_SELFMOTION_REALS];     /* sample k: q[k n .. k n + n - 1] */
    swarmik_real near[SWARMIK_SELFMOTION_SAMPLES]; /* the spread's distances */
    /* chunk c's joint j (samples c CHUNK .. c CHUNK + CHUNK - 1): its least and largest
     * value at box[2 (c n + j)] and the next: near skips a chunk whose box is beyond r */
    swarmik_real box[2 * (SWARMIK_SELFMOTION_REALS / SWARMIK_SELFMOTION_CHUNK + SWARMIK_MAX_JOINTS)];
} swarmik_selfmotion;

/*
 * Set up a tracer for ik's target (ik copied; its robot kept by pointer).
 * SWARMIK_EINVAL for NULLs, a bad cfg or a robot of no joints or more than
 * SWARMIK_MAX_JOINTS.
 */
swarmik_status swarmik_selfmotion_init(swarmik_selfmotion *s, const swarmik_ik *ik,
                                       const swarmik_selfmotion_config *cfg);

/*
 * Start a piece at q (an answer: taken as it is, not checked): 1 when q is
 * now its first sample, 0 when the table is full, q is within half a step
 * of a sample (its piece is known), is not finite or lies beyond the
 * limits, or s is not initialised.  A piece being traced ends here.
 */
int swarmik_selfmotion_add(swarmik_selfmotion *s, const swarmik_real q[]);

/*
 * One step of the current piece (the rules above): SWARMIK_OK, more to
 * do; SWARMIK_DONE, the piece is traced (or none was started);
 * SWARMIK_EINVAL for NULL or a tracer whose init failed.
 */
swarmik_status swarmik_selfmotion_step(swarmik_selfmotion *s);

/* The samples so far (0 for NULL), and sample k's joints (NULL out of range). */
int swarmik_selfmotion_count(const swarmik_selfmotion *s);
const swarmik_real *swarmik_selfmotion_sample(const swarmik_selfmotion *s, int k);

/* d(a, b) by the metric above (wrap 1: revolute joints modulo 2 pi); 0 for NULLs. */
swarmik_real swarmik_selfmotion_distance(const swarmik_selfmotion *s, const swarmik_real a[],
                                         const swarmik_real b[], int wrap);

/* Whether some sample lies within r of q (d <= r); 0 for NULLs.  A pass over the chunks'
 * boxes, the samples of those not surely beyond r one by one. */
int swarmik_selfmotion_near(const swarmik_selfmotion *s, const swarmik_real q[], swarmik_real r,
                            int wrap);

/*
 * Farthest-point sampling on the samples: with first (an answer, n joints)
 * chosen already, each next choice is the sample farthest from all chosen
 * so far (the lowest index on a tie), up to k - 1 of them, stopping early
 * when the farthest is nearer than least (no answer less than least from
 * another).  Their indices go to chosen[] (room for k - 1); returns how
 * many (0 for NULLs or k < 2).  The largest distance from a sample to its
 * nearest choice is then at most twice the least any k samples achieve
 * (Gonzalez's bound for k-centre), the choices at least least apart.
 * A pass over the samples a choice.
 */
int swarmik_selfmotion_spread(swarmik_selfmotion *s, const swarmik_real first[], int k,
                              swarmik_real least, int wrap, int chosen[]);

#ifdef __cplusplus
}
#endif

#endif /* SWARMIK_SELFMOTION_H */
