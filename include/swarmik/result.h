/*
 * swarmik/result.h - what every solver reports, and its optional hooks.
 *
 * Vocabulary, the same for every solver: an *iteration* is one ABC cycle,
 * one PSO iteration or one hybrid attempt (the configs name their budgets
 * max_cycles, max_iterations and max_attempts after them); an *evaluation*
 * is one objective call or one FK pass of a local refinement.
 */
#ifndef SWARMIK_RESULT_H
#define SWARMIK_RESULT_H

#include "swarmik/problem.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Seconds on any monotonic clock the caller likes; ctx is the caller's. */
typedef double (*swarmik_clock_fn)(void *ctx);

struct swarmik_result;
/*
 * Called after every iteration (ABC cycle, PSO iteration, hybrid attempt) and
 * after the initial population (iteration 0, ABC and PSO) with the result so
 * far.  Return 0 to go on, non-zero to stop the solve early.
 */
typedef int (*swarmik_trace_fn)(void *ctx, const struct swarmik_result *sofar);

/* Optional hooks: any field may be NULL.  Copied into the state at init. */
typedef struct swarmik_hooks {
    swarmik_clock_fn clock;
    void *clock_ctx;
    swarmik_trace_fn trace;
    void *trace_ctx;
} swarmik_hooks;

/* Why a solve stopped. */
typedef enum swarmik_stop {
    SWARMIK_STOP_NONE = 0,       /* still running */
    SWARMIK_STOP_ITERATIONS = 1, /* the iteration budget is spent */
    SWARMIK_STOP_TOLERANCE = 2,  /* best objective <= tol */
    SWARMIK_STOP_EVALUATIONS = 3,/* the evaluation budget is spent */
    SWARMIK_STOP_CALLER = 4      /* the trace hook asked to stop */
} swarmik_stop;

/*
 * The best found so far and the work it took.  Times are -1 without a clock.
 * Size: SWARMIK_MAX_DIM reals plus about 48 bytes.
 */
typedef struct swarmik_result {
    int dim;
    swarmik_real x[SWARMIK_MAX_DIM]; /* best point */
    swarmik_real f;                  /* its objective value */
    long iterations;                 /* iterations done (0 after init) */
    long best_iteration;             /* iteration that found x (0: initial population) */
    long evaluations;                /* objective calls so far */
    long best_evaluation;            /* evaluations when x was found */
    double solution_time_s;          /* clock time from init to finding x */
    double compute_time_s;           /* clock time from init to now */
    swarmik_stop stop;               /* why it stopped, or NONE */
} swarmik_result;

#ifdef __cplusplus
}
#endif

#endif /* SWARMIK_RESULT_H */
