/* hybrid.c - a small swarm, the problem's local refinement, restarts (hybrid.h). */
#include <stddef.h>
#include "swarmik/hybrid.h"
#include "solver_internal.h"
#include "rmath.h"

void swarmik_hybrid_config_default(swarmik_hybrid_config *cfg)
{
    swarmik_abc_config_default(&cfg->swarm);
    /* 3 food sources, and the best of them refined: measured on 1000 position
     * targets of the paper's arm and of three URDF arms (mk/bench_arms.sh), a
     * swarm cycle on top (10 more FK passes) gave LM no better start: mean FK
     * passes per target 27 -> 17 on the paper's arm, 27-32 -> 15-21 on the
     * others, without it; longer swarms only add time.  And 3 sources instead
     * of 5 (1000 6-D targets on each of five arms): mean FK passes 3-8 % fewer
     * (iiwa 14 23.4 -> 21.8, IRB 2400 19.6 -> 18.0), position medians 14 -> 12;
     * 2 sources: more passes on the Panda and Baxter. */
    cfg->swarm.colony = 6;
    cfg->swarm.max_cycles = 0;
    swarmik_refine_config_default(&cfg->refine);
    cfg->tol = SWARMIK_R(SWARMIK_DEFAULT_TOL);
    /* The budget is one of FK passes (objective calls and refinement passes),
     * so the worst case is stated whatever an attempt costs: measured
     * (mk/bench_arms.sh, 1000 random and 200 near-limit 6-D targets on each of
     * five arms) the largest any target needed is under 2,000. */
    cfg->max_attempts = SWARMIK_HYBRID_MAX_ATTEMPTS;
    cfg->max_evaluations = SWARMIK_HYBRID_BUDGET;
    cfg->start = NULL;
    cfg->max_step = 0;
    cfg->max_steps = NULL;
    cfg->step_retries = 8;
    /* Measured (FK passes per row, --prefer none): on make bench-paths' path 5.0
     * instead of 6.0 with 1e-3 (that damping bounds LM's error reduction to about
     * 1/300 a step there); from a far start (--init 0,...,0 to 1000 sampled
     * targets) 16.9 instead of 14.6, as failing steps raise it (1e-6: 19.3). */
    cfg->warm_lambda0 = SWARMIK_R(1e-4);
}

/* Whether the solve has a start point. */
static int has_start(const swarmik_hybrid_config *cfg)
{
    return cfg->start != NULL && cfg->start->has_start;
}

/*
 * The path fields: a start (dim of its values), a preference, a step bound
 * (steps of max_steps' values: 0 before init, which knows how many there are).
 */
static swarmik_status check_path(const swarmik_hybrid_config *cfg, int dim, int steps,
                                 swarmik_config_fault *fault)
{
    int i;
    swarmik_status st = cfg->start != NULL ? swarmik_start_check(cfg->start, dim, fault)
                                           : SWARMIK_OK;
    if (st != SWARMIK_OK)
        return st;
    if (!(cfg->max_step >= 0) || !r_finite(cfg->max_step))
        return swarmik_fault(fault, "max_step", "a finite number >= 0 (0: none)", SWARMIK_EINVAL);
    if (cfg->max_step > 0 && !has_start(cfg))
        return swarmik_fault(fault, "max_step", "0 without a start (has_start 1)", SWARMIK_EINVAL);
    for (i = 0; i < steps && cfg->max_steps != NULL; i++)
        if (!r_finite(cfg->max_steps[i]) || !(cfg->max_steps[i] > 0))
            return swarmik_fault(fault, "max_steps", "NULL, or finite numbers > 0", SWARMIK_EINVAL);
    if (cfg->step_retries < 0 || cfg->step_retries > SWARMIK_MAX_ITERATIONS)
        return swarmik_fault(fault, "step_retries", SWARMIK_RULE_COUNT(0, SWARMIK_MAX_ITERATIONS),
                             SWARMIK_EINVAL);
    if (!(cfg->warm_lambda0 > 0) || !r_finite(cfg->warm_lambda0))
        return swarmik_fault(fault, "warm_lambda0", "a finite number > 0", SWARMIK_EINVAL);
    return SWARMIK_OK;
}

/* The checks, with the start's values read over dim; steps as check_path's. */
static swarmik_status check_config(const swarmik_hybrid_config *cfg, int dim, int steps,
                                   swarmik_config_fault *fault)
{
    swarmik_status st;
    if (cfg == NULL)
        return swarmik_fault(fault, NULL, "a configuration", SWARMIK_EINVAL);
    if (cfg->max_attempts < 1)
        return swarmik_fault(fault, "max_attempts", SWARMIK_RULE_COUNT(1, SWARMIK_MAX_ITERATIONS),
                             SWARMIK_EINVAL);
    if (cfg->max_attempts > SWARMIK_MAX_ITERATIONS)
        return swarmik_fault(fault, "max_attempts", SWARMIK_RULE_COUNT(1, SWARMIK_MAX_ITERATIONS),
                             SWARMIK_ETOOBIG);
    if (cfg->max_evaluations < 0 || cfg->max_evaluations > SWARMIK_MAX_EVALUATIONS)
        return swarmik_fault(fault, "max_evaluations", SWARMIK_RULE_BUDGET,
                             cfg->max_evaluations < 0 ? SWARMIK_EINVAL : SWARMIK_ETOOBIG);
    if (!(cfg->tol >= 0) || !r_finite(cfg->tol))
        return swarmik_fault(fault, "tol", SWARMIK_RULE_TOL, SWARMIK_EINVAL);
    st = check_path(cfg, dim, steps, fault);
    if (st != SWARMIK_OK)
        return st;
    st = swarmik_abc_config_check(&cfg->swarm, fault);
    if (st != SWARMIK_OK) {
        if (fault != NULL)
            fault->field = swarmik_hybrid_swarm_field(fault->field);
        return st;
    }
    st = swarmik_refine_config_check(&cfg->refine, fault);
    if (st != SWARMIK_OK) {
        if (fault != NULL)
            fault->field = "refine";
        return st;
    }
    /* Without a budget the evaluation count must still fit a 32-bit long (Cortex-M):
     * per attempt at most (NP + 1) per cycle and init, plus the refinement's. */
    if (cfg->max_evaluations == 0 &&
        ((long long)cfg->swarm.colony + 1) * ((long long)cfg->swarm.max_cycles + 1) +
                cfg->refine.max_iterations + 2 > 2147483647LL / cfg->max_attempts)
        return swarmik_fault(fault, "max_attempts",
                             "small enough that the evaluation count fits a 32-bit long "
                             "(or set max_evaluations)", SWARMIK_ETOOBIG);
    return SWARMIK_OK;
}

swarmik_status swarmik_hybrid_config_check(const swarmik_hybrid_config *cfg,
                                           swarmik_config_fault *fault)
{
    return check_config(cfg, SWARMIK_MAX_DIM, 0, fault);
}

swarmik_status swarmik_hybrid_init(swarmik_hybrid *h, const swarmik_hybrid_config *cfg,
                                   const swarmik_problem *problem, uint64_t seed,
                                   const swarmik_hooks *hooks)
{
    swarmik_status st;
    if (h == NULL)
        return SWARMIK_EINVAL;
    h->result.dim = 0;
    st = swarmik_problem_check(problem);
    if (st != SWARMIK_OK)
        return st;
    st = check_config(cfg, problem->dim, problem->dim, NULL);
    if (st != SWARMIK_OK)
        return st;
    if (problem->refine == NULL)
        return SWARMIK_EINVAL;
    if (has_start(cfg) && !swarmik_problem_within_bounds(problem, cfg->start->q))
        return SWARMIK_EBOUNDS;
    if (cfg != &h->cfg) /* swarmik_solver_init merges the config in place */
        h->cfg = *cfg;
    h->cfg.swarm.start = NULL; /* its start is has_start/start (attempt 1), not the swarm's */
    h->problem = *problem;
    h->seed = seed;
    swarmik_solver_begin(&h->hooks, hooks, &h->t0, &h->result, problem->dim);
    h->timed = h->t0 >= 0;
    return SWARMIK_OK;
}

/*
 * Where a warm attempt starts: attempt 1 at the start itself; with max_step,
 * attempts 2..1+step_retries at start + uniform noise within +-max_step
 * (clamped), from the attempt's derived seed.  0: a swarm attempt.
 */
static int warm_point(const swarmik_hybrid *h, long a, swarmik_real q[])
{
    const swarmik_hybrid_config *c = &h->cfg;
    swarmik_rng rng;
    int i;
    if (!has_start(c) || (a > 1 && !(c->max_step > 0 && a <= 1 + c->step_retries)))
        return 0;
    swarmik_rng_seed(&rng, swarmik_seed_derive(h->seed, (uint64_t)a), 0x2545f4914f6cdd1dULL);
    for (i = 0; i < h->problem.dim; i++) {
        swarmik_real v = c->start->q[i], b = c->max_steps != NULL ? c->max_steps[i] : c->max_step;
        if (a > 1)
            v += swarmik_rng_range(&rng, -b, b);
        q[i] = swarmik_solver_clamp(v, h->problem.lo[i], h->problem.hi[i]);
    }
    return 1;
}

/* One attempt: a small swarm from a derived seed (or a warm point), then refinement of its best. */
static swarmik_status attempt(swarmik_hybrid *h, long a, swarmik_real q[], swarmik_real *err,
                              long *evals)
{
    swarmik_refine_result rr;
    swarmik_status st;
    int i;
    if (warm_point(h, a, q)) {
        swarmik_refine_config warm = h->cfg.refine;
        warm.lambda0 = h->cfg.warm_lambda0;
        st = h->problem.refine(h->problem.ctx, q, h->problem.dim, &warm, &rr);
        *err = rr.error;
        *evals = rr.evaluations;
        return st;
    }
    st = swarmik_abc_init(&h->abc, &h->cfg.swarm, &h->problem,
                          swarmik_seed_derive(h->seed, (uint64_t)a), NULL);
    if (st != SWARMIK_OK)
        return st;
    (void)swarmik_abc_run(&h->abc);
    for (i = 0; i < h->problem.dim; i++)
        q[i] = h->abc.result.x[i];
    st = h->problem.refine(h->problem.ctx, q, h->problem.dim, &h->cfg.refine, &rr);
    if (st != SWARMIK_OK)
        return st;
    *err = rr.error;
    *evals = h->abc.result.evaluations + rr.evaluations;
    return SWARMIK_OK;
}

static double clock_now(const swarmik_hybrid *h)
{
    return h->hooks.clock != NULL ? h->hooks.clock(h->hooks.clock_ctx) : -1.0;
}

static int converged(const swarmik_hybrid *h, const swarmik_real x[], swarmik_real f)
{
    return f <= h->cfg.tol && swarmik_problem_within_bounds(&h->problem, x);
}

/*
 * How far x moved from the start: the largest change of a variable, or with
 * max_steps the largest share of its own bound (1: at the bound).
 */
static swarmik_real jump_of(const swarmik_hybrid *h, const swarmik_real x[])
{
    const swarmik_real *s = h->cfg.start->q, *b = h->cfg.max_steps;
    swarmik_real m = 0;
    int i;
    if (b == NULL)
        return swarmik_max_change(x, s, h->problem.dim);
    for (i = 0; i < h->problem.dim; i++) {
        swarmik_real d = r_fabs(x[i] - s[i]) / b[i];
        m = d > m ? d : m;
    }
    return m;
}

/* With max_step: no variable farther than its bound from the start. */
static int near_start(const swarmik_hybrid *h, const swarmik_real x[])
{
    const swarmik_real *s = h->cfg.start->q, *b = h->cfg.max_steps;
    int i, near = 1;
    if (b == NULL)
        return swarmik_max_change(x, s, h->problem.dim) <= h->cfg.max_step;
    for (i = 0; i < h->problem.dim; i++)
        near &= r_fabs(x[i] - s[i]) <= b[i];
    return near;
}

/*
 * With max_step, answers rank: converged and near the start, then converged
 * (the smaller jump first), then the rest by error.
 */
static int better_on_path(const swarmik_hybrid *h, const swarmik_real q[], swarmik_real err)
{
    const swarmik_result *res = &h->result;
    int cq = converged(h, q, err), cb = converged(h, res->x, res->f);
    int rq = cq ? (near_start(h, q) ? 0 : 1) : 2, rb = cb ? (near_start(h, res->x) ? 0 : 1) : 2;
    if (rq != rb)
        return rq < rb;
    if (rq == 1)
        return jump_of(h, q) < jump_of(h, res->x);
    return err < res->f;
}

#define NEAR_ENOUGH (R_PI / SWARMIK_R(180)) /* a degree (or 17 mm): see prefer_answer */

/*
 * The preference on a converged answer (problem.h), kept only when the
 * answer stays converged and, with max_step, no farther from the start.
 */
static void prefer_answer(swarmik_hybrid *h)
{
    swarmik_result *res = &h->result;
    swarmik_real x[SWARMIK_MAX_DIM], f = res->f;
    long evals = 0;
    int i, n = h->problem.dim;
    const swarmik_start *start = h->cfg.start;
    if (start == NULL || start->prefer == SWARMIK_PREFER_NONE || h->problem.prefer == NULL)
        return;
    /* An answer that LM reached from the start itself (attempt 1) and close to it
     * is the nearest to first order: LM's damped least-squares steps are the least
     * joint motion that removes the error, and what null-space rounds could add is
     * second order in the distance.  Measured with --follow on a 1000-point path of
     * 0.7-degree steps: the rounds made the mean largest joint change 0.5435
     * degrees instead of 0.5459 (0.45 % nearer) at 2.1x the FK passes of the solve
     * itself, so within NEAR_ENOUGH of the start they are not made. */
    if (start->prefer == SWARMIK_PREFER_NEAREST && has_start(&h->cfg) && res->best_iteration == 1 &&
        swarmik_max_change(res->x, start->q, n) <= NEAR_ENOUGH)
        return;
    for (i = 0; i < n; i++)
        x[i] = res->x[i];
    if (swarmik_problem_prefer(&h->problem, start->prefer, start->has_start ? start->q : NULL,
                               &h->cfg.refine, x, &f, &evals) != SWARMIK_OK)
        return;
    res->evaluations += evals;
    if (!converged(h, x, f) ||
        (h->cfg.max_step > 0 && near_start(h, res->x) && !near_start(h, x)))
        return;
    for (i = 0; i < n; i++)
        res->x[i] = x[i];
    res->f = f;
    res->best_evaluation = res->evaluations;
    if (h->timed)
        res->solution_time_s = res->compute_time_s = clock_now(h) - h->t0;
}

swarmik_status swarmik_hybrid_step(swarmik_hybrid *h)
{
    swarmik_real q[SWARMIK_MAX_DIM], err;
    swarmik_result *res;
    swarmik_status st;
    double now;
    long a, evals;
    int i;
    if (h == NULL || h->result.dim < 1)
        return SWARMIK_EINVAL;
    res = &h->result;
    if (res->stop != SWARMIK_STOP_NONE)
        return SWARMIK_DONE;
    a = res->iterations + 1;
    st = attempt(h, a, q, &err, &evals);
    if (st != SWARMIK_OK)
        return st;
    res->iterations = a;
    res->evaluations += evals;
    /* The first attempt always counts, as ABC and PSO keep their first point:
     * with an error of inf or NaN, x would otherwise stay 0, maybe off limits. */
    now = h->timed ? clock_now(h) - h->t0 : 0; /* one reading for both times: the attempt's end */
    if (a == 1 || (h->cfg.max_step > 0 ? better_on_path(h, q, err) : err < res->f)) {
        for (i = 0; i < h->problem.dim; i++)
            res->x[i] = q[i];
        res->f = err;
        res->best_iteration = a;
        res->best_evaluation = res->evaluations;
        if (h->timed)
            res->solution_time_s = now;
    }
    if (h->timed)
        res->compute_time_s = now;
    if (converged(h, res->x, res->f) && (h->cfg.max_step <= 0 || near_start(h, res->x) ||
                                         a >= 1 + h->cfg.step_retries)) {
        res->stop = SWARMIK_STOP_TOLERANCE;
        prefer_answer(h);
    } else if (h->cfg.max_evaluations > 0 && res->evaluations >= h->cfg.max_evaluations)
        res->stop = SWARMIK_STOP_EVALUATIONS;
    else if (a >= h->cfg.max_attempts)
        res->stop = SWARMIK_STOP_ITERATIONS;
    if (h->hooks.trace != NULL && h->hooks.trace(h->hooks.trace_ctx, res) != 0 &&
        res->stop == SWARMIK_STOP_NONE)
        res->stop = SWARMIK_STOP_CALLER;
    return res->stop == SWARMIK_STOP_NONE ? SWARMIK_OK : SWARMIK_DONE;
}

swarmik_status swarmik_hybrid_run(swarmik_hybrid *h)
{
    swarmik_status st = SWARMIK_OK;
    long guard;
    if (h == NULL || h->result.dim < 1)
        return SWARMIK_EINVAL;
    for (guard = 0; guard <= SWARMIK_MAX_ITERATIONS && st == SWARMIK_OK; guard++)
        st = swarmik_hybrid_step(h);
    return st;
}

const swarmik_result *swarmik_hybrid_result(const swarmik_hybrid *h)
{
    return h != NULL ? &h->result : NULL;
}
