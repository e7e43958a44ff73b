/* solver_internal.h - bookkeeping shared by the solvers (private). */
#ifndef SWARMIK_SOLVER_INTERNAL_H
#define SWARMIK_SOLVER_INTERNAL_H

#include "swarmik/solver.h"

/* Budgets and stop rule of one solve, resolved from a solver's config. */
typedef struct swarmik_solver_limits {
    long max_iterations;
    long max_evaluations; /* 0: none */
    swarmik_real tol;     /* 0: none */
} swarmik_solver_limits;

/* Copy hooks (or clear them for NULL) and read the start time. */
void swarmik_solver_begin(swarmik_hooks *dst, const swarmik_hooks *src, double *t0,
                  swarmik_result *res, int dim);

/* Count one evaluation of x with value f; keep it when it beats the best. */
void swarmik_solver_offer(swarmik_result *res, const swarmik_real x[], swarmik_real f);

/* Close initialisation (iteration 0): set times and any immediate stop. */
swarmik_status swarmik_solver_after_init(swarmik_result *res, const swarmik_hooks *hooks, double t0,
                                 const swarmik_solver_limits *lim);

/* Open the next iteration: evaluations from now on belong to it. */
static inline void swarmik_solver_next_iteration(swarmik_result *res)
{
    res->iterations++;
}

/* Close the iteration: time it, trace it and decide whether to stop. */
swarmik_status swarmik_solver_after_iteration(swarmik_result *res, const swarmik_hooks *hooks, double t0,
                                      const swarmik_solver_limits *lim);

/* Clamp v into [lo, hi] (Eq. 9). */
static inline swarmik_real swarmik_solver_clamp(swarmik_real v, swarmik_real lo, swarmik_real hi)
{
    return v < lo ? lo : (v > hi ? hi : v);
}

#endif
