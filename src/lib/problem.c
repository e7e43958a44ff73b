/* problem.c - objectives over box bounds. */
#include <stddef.h>
#include "swarmik/problem.h"
#include "rmath.h"
#include "solver_internal.h"

void swarmik_problem_init(swarmik_problem *problem, swarmik_objective_fn objective, void *ctx,
                          int dim, const swarmik_real lo[], const swarmik_real hi[])
{
    problem->objective = objective;
    problem->ctx = ctx;
    problem->dim = dim;
    problem->lo = lo;
    problem->hi = hi;
    problem->incremental = NULL;
    problem->refine = NULL;
    problem->batch = NULL;
    problem->prefer = NULL;
}

swarmik_real swarmik_max_change(const swarmik_real a[], const swarmik_real b[], int dim)
{
    swarmik_real m = 0;
    int j;
    for (j = 0; j < dim; j++) {
        swarmik_real d = r_fabs(a[j] - b[j]);
        m = d > m || d != d ? d : m; /* a NaN shows */
    }
    return m;
}

swarmik_status swarmik_problem_prefer(const swarmik_problem *problem, swarmik_prefer prefer,
                                      const swarmik_real start[], const swarmik_refine_config *cfg,
                                      swarmik_real x[], swarmik_real *f, long *evaluations)
{
    swarmik_real ref[SWARMIK_MAX_DIM], scale[SWARMIK_MAX_DIM], y[SWARMIK_MAX_DIM];
    swarmik_refine_result rr;
    swarmik_status st;
    int j, n = problem->dim;
    if (prefer == SWARMIK_PREFER_NONE || problem->prefer == NULL)
        return SWARMIK_OK;
    if ((prefer == SWARMIK_PREFER_NEAREST && start == NULL) || n < 1 || n > SWARMIK_MAX_DIM ||
        (prefer != SWARMIK_PREFER_NEAREST && prefer != SWARMIK_PREFER_CENTER &&
         prefer != SWARMIK_PREFER_MANIPULABILITY))
        return SWARMIK_EINVAL;
    for (j = 0; j < n; j++) {
        swarmik_real w = problem->hi[j] - problem->lo[j];
        if (prefer == SWARMIK_PREFER_NEAREST) {
            ref[j] = start[j];
            scale[j] = SWARMIK_R(1);
        } else {
            /* the middle, and the range as the unit (a zero-width range cannot move) */
            ref[j] = problem->lo[j] + w / SWARMIK_R(2);
            scale[j] = w > 0 ? w : SWARMIK_R(1);
        }
        y[j] = x[j];
    }
    st = prefer == SWARMIK_PREFER_MANIPULABILITY
             ? problem->prefer(problem->ctx, y, n, prefer, NULL, NULL, cfg, &rr)
             : problem->prefer(problem->ctx, y, n, prefer, ref, scale, cfg, &rr);
    if (st != SWARMIK_OK)
        return st;
    *evaluations += rr.evaluations;
    if (swarmik_max_change(x, y, n) == 0)
        return SWARMIK_OK; /* nothing moved: *f stays the objective's own value */
    /* The hook promises not to lose accuracy; hold it to that here too. */
    if (!(rr.error <= *f || rr.error <= cfg->tol) || !swarmik_problem_within_bounds(problem, y))
        return SWARMIK_OK;
    for (j = 0; j < n; j++)
        x[j] = y[j];
    *f = rr.error;
    return SWARMIK_OK;
}

void swarmik_refine_config_default(swarmik_refine_config *cfg)
{
    cfg->max_iterations = 60;
#ifdef SWARMIK_REAL_FLOAT
    cfg->tol = SWARMIK_R(1e-6);
#else
    cfg->tol = SWARMIK_R(1e-12);
#endif
    cfg->lambda0 = SWARMIK_R(1e-3);
    cfg->abandon = NULL;
    cfg->abandon_ctx = NULL;
}

swarmik_status swarmik_refine_config_check(const swarmik_refine_config *cfg,
                                           swarmik_config_fault *fault)
{
    if (cfg == NULL)
        return swarmik_fault(fault, NULL, "a configuration", SWARMIK_EINVAL);
    if (cfg->max_iterations < 0 || cfg->max_iterations > SWARMIK_MAX_ITERATIONS)
        return swarmik_fault(fault, "max_iterations", SWARMIK_RULE_COUNT(0, SWARMIK_MAX_ITERATIONS),
                             SWARMIK_EINVAL);
    if (!(cfg->tol >= 0) || !r_finite(cfg->tol))
        return swarmik_fault(fault, "tol", SWARMIK_RULE_TOL, SWARMIK_EINVAL);
    if (!(cfg->lambda0 > 0) || !r_finite(cfg->lambda0))
        return swarmik_fault(fault, "lambda0", "a finite number > 0", SWARMIK_EINVAL);
    return SWARMIK_OK;
}

swarmik_status swarmik_problem_check(const swarmik_problem *problem)
{
    int j;
    if (problem == NULL || problem->objective == NULL || problem->lo == NULL ||
        problem->hi == NULL || problem->dim < 1)
        return SWARMIK_EINVAL;
    if (problem->dim > SWARMIK_MAX_DIM)
        return SWARMIK_ETOOBIG;
    for (j = 0; j < problem->dim; j++) {
        /* The width, which solvers scale by, must not overflow; a finite width
         * also means finite ends (an infinity or a NaN in either makes it one). */
        if (!r_finite(problem->hi[j] - problem->lo[j]))
            return SWARMIK_ENOTFINITE;
        if (problem->lo[j] > problem->hi[j])
            return SWARMIK_EBOUNDS;
    }
    return SWARMIK_OK;
}

swarmik_real swarmik_problem_eval(const swarmik_problem *problem, const swarmik_real x[])
{
    swarmik_real f = problem->objective(problem->ctx, x, problem->dim);
    return f == f ? f : R_HUGE;
}

int swarmik_problem_within_bounds(const swarmik_problem *problem, const swarmik_real x[])
{
    int j;
    for (j = 0; j < problem->dim; j++)
        if (!(x[j] >= problem->lo[j] && x[j] <= problem->hi[j]))
            return 0;
    return 1;
}
