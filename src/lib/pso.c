/* pso.c - global-best PSO with constriction (default) or inertia weight (Eq. 11-12). */
#include <stddef.h>
#include "swarmik/pso.h"
#include "solver_internal.h"
#include "rng_inline.h"
#include "rmath.h"

void swarmik_pso_config_default(swarmik_pso_config *cfg)
{
    cfg->particles = 300;
    cfg->max_iterations = 500;
    cfg->variant = SWARMIK_PSO_CONSTRICTION;
    cfg->chi = SWARMIK_R(0.7298);
    cfg->c1 = SWARMIK_R(1.49618);
    cfg->c2 = SWARMIK_R(1.49618);
    cfg->w_start = SWARMIK_R(0.9);
    cfg->w_end = SWARMIK_R(0.4);
    cfg->vmax_frac = SWARMIK_R(0.5);
    cfg->tol = 0;
    cfg->max_evaluations = 0;
    cfg->start = NULL;
}

void swarmik_pso_config_inertia(swarmik_pso_config *cfg)
{
    cfg->variant = SWARMIK_PSO_INERTIA;
    cfg->chi = SWARMIK_R(1);
    cfg->c1 = SWARMIK_R(2);
    cfg->c2 = SWARMIK_R(2);
    cfg->w_start = SWARMIK_R(0.9);
    cfg->w_end = SWARMIK_R(0.4);
}

static int finite_nonneg(swarmik_real v)
{
    return r_finite(v) && v >= 0;
}

/* Every meaningless value first (SWARMIK_EINVAL), then sizes beyond the limits. */
swarmik_status swarmik_pso_config_check(const swarmik_pso_config *cfg, swarmik_config_fault *fault)
{
    static const char nonneg[] = "a finite number >= 0";
    if (cfg == NULL)
        return swarmik_fault(fault, NULL, "a configuration", SWARMIK_EINVAL);
    if (cfg->particles < 2)
        return swarmik_fault(fault, "particles", "an integer, 2..SWARMIK_MAX_POP (" SWARMIK_XSTR(SWARMIK_MAX_POP) " in this build)", SWARMIK_EINVAL);
    if (cfg->max_iterations < 0)
        return swarmik_fault(fault, "max_iterations", SWARMIK_RULE_COUNT(0, SWARMIK_MAX_ITERATIONS),
                             SWARMIK_EINVAL);
    if (cfg->max_evaluations < 0)
        return swarmik_fault(fault, "max_evaluations", SWARMIK_RULE_BUDGET, SWARMIK_EINVAL);
    if (cfg->variant != SWARMIK_PSO_CONSTRICTION && cfg->variant != SWARMIK_PSO_INERTIA)
        return swarmik_fault(fault, "variant", "SWARMIK_PSO_CONSTRICTION or SWARMIK_PSO_INERTIA",
                             SWARMIK_EINVAL);
    if (!finite_nonneg(cfg->chi))
        return swarmik_fault(fault, "chi", nonneg, SWARMIK_EINVAL);
    if (!finite_nonneg(cfg->c1))
        return swarmik_fault(fault, "c1", nonneg, SWARMIK_EINVAL);
    if (!finite_nonneg(cfg->c2))
        return swarmik_fault(fault, "c2", nonneg, SWARMIK_EINVAL);
    if (!r_finite(cfg->w_start))
        return swarmik_fault(fault, "w_start", "a finite number", SWARMIK_EINVAL);
    if (!r_finite(cfg->w_end))
        return swarmik_fault(fault, "w_end", "a finite number", SWARMIK_EINVAL);
    if (!(cfg->vmax_frac > 0) || !r_finite(cfg->vmax_frac))
        return swarmik_fault(fault, "vmax_frac", "a finite number > 0", SWARMIK_EINVAL);
    if (!finite_nonneg(cfg->tol))
        return swarmik_fault(fault, "tol", SWARMIK_RULE_TOL, SWARMIK_EINVAL);
    if (cfg->particles > SWARMIK_MAX_POP)
        return swarmik_fault(fault, "particles", "an integer, 2..SWARMIK_MAX_POP (" SWARMIK_XSTR(SWARMIK_MAX_POP) " in this build)", SWARMIK_ETOOBIG);
    if (cfg->max_iterations > SWARMIK_MAX_ITERATIONS)
        return swarmik_fault(fault, "max_iterations", SWARMIK_RULE_COUNT(0, SWARMIK_MAX_ITERATIONS),
                             SWARMIK_ETOOBIG);
    if (cfg->max_evaluations > SWARMIK_MAX_EVALUATIONS)
        return swarmik_fault(fault, "max_evaluations", SWARMIK_RULE_BUDGET, SWARMIK_ETOOBIG);
    return SWARMIK_OK;
}

static swarmik_solver_limits limits_of(const swarmik_pso *pso)
{
    swarmik_solver_limits lim;
    lim.max_iterations = pso->cfg.max_iterations;
    lim.max_evaluations = pso->cfg.max_evaluations;
    lim.tol = pso->cfg.tol;
    return lim;
}

/* Particle i (at x[i]) has value f: count it, keep it as the best or its own best. */
static void take_value(swarmik_pso *pso, int i, swarmik_real f)
{
    swarmik_solver_offer(&pso->result, pso->x[i], f);
    if (f < pso->pf[i]) {
        int j;
        pso->pf[i] = f;
        for (j = 0; j < pso->problem.dim; j++)
            pso->p[i][j] = pso->x[i][j];
    }
}

static void evaluate_particle(swarmik_pso *pso, int i)
{
    take_value(pso, i, swarmik_problem_eval(&pso->problem, pso->x[i]));
}

swarmik_status swarmik_pso_init(swarmik_pso *pso, const swarmik_pso_config *cfg,
                                const swarmik_problem *problem, uint64_t seed,
                                const swarmik_hooks *hooks)
{
    swarmik_status st;
    swarmik_solver_limits lim;
    int i, j;
    if (pso == NULL)
        return SWARMIK_EINVAL;
    pso->cfg.particles = 0;
    st = swarmik_pso_config_check(cfg, NULL);
    if (st != SWARMIK_OK)
        return st;
    st = swarmik_problem_check(problem);
    if (st != SWARMIK_OK)
        return st;
    if (cfg->start != NULL && !swarmik_problem_within_bounds(problem, cfg->start))
        return SWARMIK_EBOUNDS;
    pso->cfg = *cfg;
    pso->cfg.start = NULL; /* read here only */
    pso->problem = *problem;
    swarmik_rng_seed(&pso->rng, seed, 0x5851f42d4c957f2dULL);
    swarmik_solver_begin(&pso->hooks, hooks, &pso->t0, &pso->result, problem->dim);
    for (j = 0; j < problem->dim; j++)
        pso->vmax[j] = cfg->vmax_frac * (problem->hi[j] - problem->lo[j]);
    for (i = 0; i < cfg->particles; i++) {
        for (j = 0; j < problem->dim; j++) {
            pso->x[i][j] = swarmik_rng_range(&pso->rng, problem->lo[j], problem->hi[j]);
            pso->v[i][j] = swarmik_rng_range(&pso->rng, -pso->vmax[j], pso->vmax[j]);
            /* a warm start: particle 0 there, the draws made all the same */
            if (i == 0 && cfg->start != NULL)
                pso->x[i][j] = cfg->start[j];
        }
        pso->pf[i] = R_HUGE;
        evaluate_particle(pso, i);
        if (pso->pf[i] == R_HUGE) {
            /* f = +inf never beats the initial value: still remember where it was. */
            for (j = 0; j < problem->dim; j++)
                pso->p[i][j] = pso->x[i][j];
        }
    }
    lim = limits_of(pso);
    /* A stop found already (tol met by a random particle) shows in result.stop. */
    (void)swarmik_solver_after_init(&pso->result, &pso->hooks, pso->t0, &lim);
    return SWARMIK_OK;
}

/* Inertia weight of this iteration, falling linearly from w_start to w_end. */
static swarmik_real inertia(const swarmik_pso *pso)
{
    swarmik_real t;
    if (pso->cfg.max_iterations <= 1)
        return pso->cfg.w_start;
    t = (swarmik_real)(pso->result.iterations - 1) / (swarmik_real)(pso->cfg.max_iterations - 1);
    return pso->cfg.w_start + (pso->cfg.w_end - pso->cfg.w_start) * t;
}

/*
 * Particle i's move (Eq. 11-12) with its draws r (r1, r2 per dimension), from
 * x[i], v[i] into xo, vo (which may be x[i], v[i]).
 */
static void move_into(const swarmik_pso *pso, int i, const swarmik_real r[], swarmik_real w,
                      swarmik_real chi, swarmik_real xo[], swarmik_real vo[])
{
    /* Locals, so the compiler need not reload them after every store to xo and vo. */
    const swarmik_real *g = pso->result.x, *lo = pso->problem.lo, *hi = pso->problem.hi;
    const swarmik_real c1 = pso->cfg.c1, c2 = pso->cfg.c2;
    const swarmik_real *xi = pso->x[i], *vi = pso->v[i], *pi = pso->p[i];
    const int dim = pso->problem.dim;
    int j;
    for (j = 0; j < dim; j++) {
        swarmik_real r1 = r[2 * j], r2 = r[2 * j + 1];
        swarmik_real x = xi[j];
        swarmik_real v = chi * (w * vi[j] + c1 * r1 * (pi[j] - x) + c2 * r2 * (g[j] - x));
        v = swarmik_solver_clamp(v, -pso->vmax[j], pso->vmax[j]);
        x += v;
        if (x < lo[j] || x > hi[j]) {
            x = swarmik_solver_clamp(x, lo[j], hi[j]);
            v = 0;
        }
        xo[j] = x;
        vo[j] = v;
    }
}

/*
 * A block of nb particles from `first` with the batch hook.  The iteration is
 * asynchronous (a particle moves towards the global best as it is after the
 * particles before it), so: move the rest of the block towards today's best,
 * evaluate it in one call, take the values in order, and when one of them
 * moves the global best, move and evaluate the particles after it again.
 * The best moves about 0.2 times per iteration at the paper's settings; the
 * answers are those of one particle after the other, bit for bit.
 */
static void block_batched(swarmik_pso *pso, int first, int nb, swarmik_real w, swarmik_real chi)
{
    const int dim = pso->problem.dim;
    int i = 0, pass, k, j;
    for (pass = 0; pass < nb && i < nb; pass++) {
        for (k = i; k < nb; k++)
            move_into(pso, first + k, &pso->draws[k * 2 * dim], w, chi, pso->xn[k], pso->vn[k]);
        pso->problem.batch(pso->problem.ctx, pso->xn[i], SWARMIK_MAX_DIM, nb - i, dim, &pso->fn[i]);
        for (k = i; k < nb; k++) {
            long best = pso->result.best_evaluation;
            swarmik_real f = pso->fn[k];
            for (j = 0; j < dim; j++) {
                pso->x[first + k][j] = pso->xn[k][j];
                pso->v[first + k][j] = pso->vn[k][j];
            }
            take_value(pso, first + k, f == f ? f : R_HUGE); /* as swarmik_problem_eval */
            if (pso->result.best_evaluation != best) {
                k++;
                break;
            }
        }
        i = k;
    }
}

swarmik_status swarmik_pso_step(swarmik_pso *pso)
{
    swarmik_solver_limits lim;
    swarmik_real w, chi;
    int i;
    if (pso == NULL || pso->cfg.particles < 2)
        return SWARMIK_EINVAL;
    if (pso->result.stop != SWARMIK_STOP_NONE)
        return SWARMIK_DONE;
    swarmik_solver_next_iteration(&pso->result);
    if (pso->cfg.variant == SWARMIK_PSO_INERTIA) {
        w = inertia(pso);
        chi = SWARMIK_R(1);
    } else {
        w = SWARMIK_R(1);
        chi = pso->cfg.chi;
    }
    /* Asynchronous gbest: a particle sees improvements made earlier in the same
     * iteration.  Block by block: the draws of a block at once (the same stream). */
    for (i = 0; i < pso->cfg.particles; i += SWARMIK_PSO_BLOCK) {
        int nb = pso->cfg.particles - i < SWARMIK_PSO_BLOCK ? pso->cfg.particles - i
                                                            : SWARMIK_PSO_BLOCK;
        int k;
        swarmik_pcg32_fill_unit(&pso->rng, pso->draws, nb * 2 * pso->problem.dim);
        if (pso->problem.batch != NULL) {
            block_batched(pso, i, nb, w, chi);
            continue;
        }
        for (k = 0; k < nb; k++) {
            move_into(pso, i + k, &pso->draws[k * 2 * pso->problem.dim], w, chi, pso->x[i + k],
                      pso->v[i + k]);
            evaluate_particle(pso, i + k);
        }
    }
    lim = limits_of(pso);
    return swarmik_solver_after_iteration(&pso->result, &pso->hooks, pso->t0, &lim);
}

swarmik_status swarmik_pso_run(swarmik_pso *pso)
{
    long n;
    swarmik_status st = SWARMIK_DONE;
    if (pso == NULL || pso->cfg.particles < 2)
        return SWARMIK_EINVAL;
    for (n = 0; n <= pso->cfg.max_iterations; n++) {
        st = swarmik_pso_step(pso);
        if (st != SWARMIK_OK)
            break;
    }
    return st;
}

const swarmik_result *swarmik_pso_result(const swarmik_pso *pso)
{
    return &pso->result;
}
