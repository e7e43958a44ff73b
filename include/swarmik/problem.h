/*
 * swarmik/problem.h - what a solver minimises: an objective over box bounds.
 *
 * The solvers know nothing of robots.  A problem is an objective, its
 * bounds and optional hooks a problem may offer to go faster or further:
 * an incremental form (ABC changes one variable per move), a batch form
 * (PSO evaluates its whole swarm at once) and a local refinement (the
 * hybrid solver's second stage, and --refine).  Inverse kinematics (ik.h)
 * is one problem that sets them; a caller's own function (testfn.h, or any
 * other) is another, usually with none.
 */
#ifndef SWARMIK_PROBLEM_H
#define SWARMIK_PROBLEM_H

#include "swarmik/config.h"

#ifdef __cplusplus
extern "C" {
#endif

/*
 * The objective: ctx is the caller's, x holds dim variables.  It must return
 * a value >= 0 for ABC's fitness 1/(1+f) to rank correctly (PSO accepts any
 * value); a NaN is treated as +infinity (the worst).
 */
typedef swarmik_real (*swarmik_objective_fn)(void *ctx, const swarmik_real x[], int dim);

/* Most reals one point's incremental cache may need (IK needs 2n + 3(n + 1)). */
#define SWARMIK_INC_CACHE(dim) (5 * (dim) + 3)

/*
 * Optional: the objective evaluated incrementally.  A solver keeps a cache of
 * SWARMIK_INC_CACHE(dim) reals beside each point; the results must be the
 * same bits as objective() (ABC's answers do not depend on the hook).
 */
typedef struct swarmik_incremental {
    /* f(x), filling x's cache. */
    swarmik_real (*full)(void *ctx, const swarmik_real x[], int dim, swarmik_real cache[]);
    /*
     * f(x) for an x that differs from the cached point only in x[j]; cache
     * is the cached point's (unchanged).  What a cache for x would hold
     * differently is written to scratch (same layout, same size).
     */
    swarmik_real (*move)(void *ctx, const swarmik_real x[], int dim, const swarmik_real cache[],
                         int j, swarmik_real scratch[]);
    /* The moved point replaces the cached one: bring cache up to date from scratch. */
    void (*accept)(void *ctx, int dim, int j, const swarmik_real scratch[], swarmik_real cache[]);
} swarmik_incremental;

/*
 * Optional: the objective of count points at once, structure of arrays:
 * value j of point k at x[j * stride + k] (stride >= count), into f[k]: the
 * same bits as objective() gives for each (a NaN too; the solver maps it as
 * swarmik_problem_eval does).  PSO hands each block of its swarm to it; a
 * problem can then evaluate the points side by side (IK: the FK of the
 * particles lane by lane, which the compiler vectorises).  ctx is the
 * problem's.
 */
typedef void (*swarmik_batch_fn)(void *ctx, const swarmik_real *x, int stride, int count, int dim,
                                 swarmik_real f[]);

/* Settings of a local refinement (a bounded damped least-squares, for IK). */
/*
 * Optional: whether a refinement should give up at its iterate q[dim], asked
 * after each accepted step (the objective falling) while not converged;
 * nonzero stops it there, not converged (a caller that already has the
 * answer the iterate is heading into: solutions.h).
 */
typedef int (*swarmik_abandon_fn)(void *ctx, const swarmik_real q[], int dim);

typedef struct swarmik_refine_config {
    long max_iterations;  /* iterations (accepted or not); default 60 */
    swarmik_real tol;     /* stop at f <= tol; default 1e-12 (double), 1e-6 (float) */
    swarmik_real lambda0; /* initial damping, relative; default 1e-3 */
    swarmik_abandon_fn abandon; /* NULL (default): never; read by the IK refinements
                                   (swarmik_refine_pose) */
    void *abandon_ctx;          /* its ctx */
} swarmik_refine_config;

/* What a local refinement did. */
typedef struct swarmik_refine_result {
    swarmik_real error;   /* the objective at the refined point */
    long iterations;      /* iterations done */
    long evaluations;     /* evaluations (for IK: FK passes) done */
    int converged;        /* 1 when error <= tol */
} swarmik_refine_result;

/* The defaults above. */
void swarmik_refine_config_default(swarmik_refine_config *cfg);

/*
 * Optional: refine x[dim] in place, never leaving the bounds, never to a
 * worse objective value; out may not be NULL.  SWARMIK_OK, or an error.
 */
typedef swarmik_status (*swarmik_refine_fn)(void *ctx, swarmik_real x[], int dim,
                                            const swarmik_refine_config *cfg,
                                            swarmik_refine_result *out);

/*
 * Which of many exact answers a solver prefers (redundant problems: a 7-joint
 * arm reaches a position with a 4-D family of joint vectors).  A secondary
 * objective only: it never costs accuracy (see swarmik_prefer_fn).
 */
typedef enum swarmik_prefer {
    SWARMIK_PREFER_NONE = 0,    /* whatever the solver finds (default) */
    SWARMIK_PREFER_NEAREST = 1, /* nearest to the start: smallest sum (x_j - start_j)^2 */
    SWARMIK_PREFER_CENTER = 2,  /* away from the limits: smallest sum ((x_j - mid_j) / range_j)^2 */
    SWARMIK_PREFER_MANIPULABILITY = 3 /* away from singularities: the problem's own measure,
                                         larger the better (IK: Yoshikawa's sqrt(det(J J^T)),
                                         nullspace.h) */
} swarmik_prefer;

/*
 * Where a solve starts (where the arm is) and which answer it prefers: the
 * one struct every solver reads (solver.h's config holds it, the hybrid
 * reads it by pointer, the IK request of session.h holds it).  Size:
 * SWARMIK_MAX_DIM reals and two ints.
 */
typedef struct swarmik_start {
    int has_start;                   /* 1: q[] is the start; default 0 */
    swarmik_real q[SWARMIK_MAX_DIM]; /* the start: the problem's dim values, within its
                                        bounds (the solver's init refuses others) */
    swarmik_prefer prefer;           /* default NONE; NEAREST needs has_start 1 */
} swarmik_start;

/*
 * Optional: move a converged x[dim] along the answers while the objective
 * stays at most max(its value at x, cfg->tol), never leaving the bounds:
 * for NEAREST and CENTER towards ref[] (smaller
 * sum ((x_j - ref_j) / scale_j)^2, scale_j > 0), for MANIPULABILITY to a
 * larger value of the problem's measure (ref and scale NULL); for IK,
 * null-space steps with LM re-convergence (refine.h, nullspace.h).  A hook
 * that knows no such measure returns SWARMIK_EINVAL.  out may not be NULL;
 * out->error is the objective at the new x (when x is left unchanged it may
 * be an estimate: swarmik_problem_prefer then keeps the caller's value).
 * SWARMIK_OK, or an error.
 */
typedef swarmik_status (*swarmik_prefer_fn)(void *ctx, swarmik_real x[], int dim,
                                            swarmik_prefer prefer, const swarmik_real ref[],
                                            const swarmik_real scale[],
                                            const swarmik_refine_config *cfg,
                                            swarmik_refine_result *out);

/*
 * An objective with its bounds.  lo, hi (and ctx) point to memory the caller
 * keeps alive.  Fill it with swarmik_problem_init (the hooks then are NULL)
 * or a problem maker such as swarmik_ik_init.
 */
typedef struct swarmik_problem {
    swarmik_objective_fn objective;
    void *ctx;
    int dim;                 /* 1..SWARMIK_MAX_DIM */
    const swarmik_real *lo;  /* lower bounds, dim values */
    const swarmik_real *hi;  /* upper bounds, dim values, hi[j] >= lo[j] */
    const swarmik_incremental *incremental; /* optional, NULL: none */
    swarmik_refine_fn refine;               /* optional, NULL: none */
    swarmik_batch_fn batch;                 /* optional, NULL: none */
    swarmik_prefer_fn prefer;               /* optional, NULL: none (preferences do nothing) */
} swarmik_problem;

/* A problem without hooks. */
void swarmik_problem_init(swarmik_problem *problem, swarmik_objective_fn objective, void *ctx,
                          int dim, const swarmik_real lo[], const swarmik_real hi[]);

/* Check a problem: SWARMIK_EINVAL, SWARMIK_ETOOBIG, SWARMIK_ENOTFINITE (also for a
 * range hi - lo that overflows) or SWARMIK_EBOUNDS. */
swarmik_status swarmik_problem_check(const swarmik_problem *problem);

/*
 * Apply a preference to a converged x[dim] with value *f (nothing for
 * SWARMIK_PREFER_NONE or a problem without a prefer hook): NEAREST towards
 * start[] (may be NULL otherwise) in plain units, CENTER towards the middle
 * of the bounds in units of each range, MANIPULABILITY up the problem's
 * measure.  *f and x are updated, *evaluations
 * grows by the work done.  SWARMIK_OK, or the hook's error (x, *f unchanged).
 */
swarmik_status swarmik_problem_prefer(const swarmik_problem *problem, swarmik_prefer prefer,
                                      const swarmik_real start[], const swarmik_refine_config *cfg,
                                      swarmik_real x[], swarmik_real *f, long *evaluations);

/* The largest |a_j - b_j| over dim values: how far a move goes in any one variable. */
swarmik_real swarmik_max_change(const swarmik_real a[], const swarmik_real b[], int dim);

/* Evaluate, mapping NaN to +infinity so that comparisons stay total. */
swarmik_real swarmik_problem_eval(const swarmik_problem *problem, const swarmik_real x[]);

/* 1 when every x[j] lies within [lo[j], hi[j]], else 0. */
int swarmik_problem_within_bounds(const swarmik_problem *problem, const swarmik_real x[]);

#ifdef __cplusplus
}
#endif

#endif /* SWARMIK_PROBLEM_H */
