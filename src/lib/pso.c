/* pso.c - global-best PSO with constriction (default) or inertia weight (Eq. 11-12). */
#include <stddef.h>
#include "swarmik/pso.h"
#include "solver_internal.h"
#include "rng_inline.h"
#include "rmath.h"
#include "simd.h"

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

/* Particle i, whose coordinates are also in row[], has value f: count it,
 * keep it as the best or its own best. */
static void take_value(swarmik_pso *pso, int i, const swarmik_real row[], swarmik_real f)
{
    swarmik_solver_offer(&pso->result, row, f);
    if (f < pso->pf[i]) {
        int j;
        pso->pf[i] = f;
        for (j = 0; j < pso->problem.dim; j++)
            pso->p[j][i] = row[j];
    }
}

/* Particle i's coordinates side by side in pso->row. */
static const swarmik_real *row_of(swarmik_pso *pso, int i)
{
    int j;
    for (j = 0; j < pso->problem.dim; j++)
        pso->row[j] = pso->x[j][i];
    return pso->row;
}

static void evaluate_particle(swarmik_pso *pso, int i)
{
    const swarmik_real *row = row_of(pso, i);
    take_value(pso, i, row, swarmik_problem_eval(&pso->problem, row));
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
    /* The lanes past the swarm (in the last block) are moved with the
     * rest, never used: zeros, so that no lane reads indeterminate values. */
    for (j = 0; j < problem->dim; j++)
        for (i = cfg->particles; i < SWARMIK_PSO_POP_PAD; i++)
            pso->x[j][i] = pso->v[j][i] = pso->p[j][i] = 0;
    for (j = 0; j < problem->dim; j++)
        for (i = 0; i < SWARMIK_PSO_BLOCK; i++)
            pso->draws[0][j][i] = pso->draws[1][j][i] = 0;
    for (i = 0; i < cfg->particles; i++) {
        for (j = 0; j < problem->dim; j++) {
            pso->x[j][i] = swarmik_rng_range(&pso->rng, problem->lo[j], problem->hi[j]);
            pso->v[j][i] = swarmik_rng_range(&pso->rng, -pso->vmax[j], pso->vmax[j]);
            /* a warm start: particle 0 there, the draws made all the same */
            if (i == 0 && cfg->start != NULL)
                pso->x[j][i] = cfg->start[j];
        }
        pso->pf[i] = R_HUGE;
        evaluate_particle(pso, i);
        if (pso->pf[i] == R_HUGE) {
            /* f = +inf never beats the initial value: still remember where it was. */
            for (j = 0; j < problem->dim; j++)
                pso->p[j][i] = pso->x[j][i];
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
 * Particle i's move (Eq. 11-12) with its draws r1, r2 (draws[.][j][k]), in
 * place and into pso->row.  move_block does the same arithmetic lane by lane.
 */
static void move_particle(swarmik_pso *pso, int i, int k, swarmik_real w, swarmik_real chi)
{
    const swarmik_real *g = pso->result.x, *lo = pso->problem.lo, *hi = pso->problem.hi;
    const swarmik_real c1 = pso->cfg.c1, c2 = pso->cfg.c2;
    const int dim = pso->problem.dim;
    int j;
    for (j = 0; j < dim; j++) {
        swarmik_real r1 = pso->draws[0][j][k], r2 = pso->draws[1][j][k];
        swarmik_real x = pso->x[j][i];
        swarmik_real v = chi * (w * pso->v[j][i] + c1 * r1 * (pso->p[j][i] - x) + c2 * r2 * (g[j] - x));
        v = swarmik_solver_clamp(v, -pso->vmax[j], pso->vmax[j]);
        x += v;
        if (x < lo[j] || x > hi[j]) {
            x = swarmik_solver_clamp(x, lo[j], hi[j]);
            v = 0;
        }
        pso->row[j] = pso->x[j][i] = x;
        pso->v[j][i] = v;
    }
}

/* The constants of one coordinate's move (move_lanes). */
typedef struct move_consts {
    swarmik_real w, chi, c1, c2, g, lo, hi, vmin, vmax;
} move_consts;

/*
 * move_particle's arithmetic on SWARMIK_PSO_BLOCK lanes of one coordinate:
 * a loop of constant length, which gcc vectorises (restrict: the lanes do
 * not overlap).  Each comparison becomes a select of its own, on every
 * lane; the clamps one after the other give swarmik_solver_clamp's values
 * as vmin <= vmax and lo <= hi.
 */
SWARMIK_LANES_INLINE void move_lanes(const move_consts *m, const swarmik_real *restrict xi,
                       const swarmik_real *restrict vi, const swarmik_real *restrict pi,
                       const swarmik_real *restrict r1, const swarmik_real *restrict r2,
                       swarmik_real *restrict xo, swarmik_real *restrict vo)
{
    const swarmik_real w = m->w, chi = m->chi, c1 = m->c1, c2 = m->c2, g = m->g;
    const swarmik_real lo = m->lo, hi = m->hi, vmin = m->vmin, vmax = m->vmax;
    int k;
    for (k = 0; k < SWARMIK_PSO_BLOCK; k++) {
        swarmik_real x = xi[k], xc;
        swarmik_real v = chi * (w * vi[k] + c1 * r1[k] * (pi[k] - x) + c2 * r2[k] * (g - x));
        /* the clamps in the operand order of SSE2's maxpd (a > b ? a : b)
         * and minpd (a < b ? a : b): one instruction each, NaN as the scalar
         * clamp (its comparisons are false: v or x stays); x's upper bound
         * first, which gcc keeps apart from the two masks on v */
        v = vmin > v ? vmin : v;
        v = vmax < v ? vmax : v;
        x += v;
        xc = hi < x ? hi : x;
        xc = lo > xc ? lo : xc;
        v = x < lo ? 0 : v;
        v = x > hi ? 0 : v;
        xo[k] = xc;
        vo[k] = v;
    }
}

/* Every lane of the block at `first` moved into xn, vn. */
SWARMIK_LANES_INLINE void move_block_all(swarmik_pso *pso, int first, swarmik_real w,
                                         swarmik_real chi)
{
    move_consts m;
    int j;
    m.w = w;
    m.chi = chi;
    m.c1 = pso->cfg.c1;
    m.c2 = pso->cfg.c2;
    for (j = 0; j < pso->problem.dim; j++) {
        m.g = pso->result.x[j];
        m.lo = pso->problem.lo[j];
        m.hi = pso->problem.hi[j];
        m.vmax = pso->vmax[j];
        m.vmin = -pso->vmax[j];
        move_lanes(&m, &pso->x[j][first], &pso->v[j][first], &pso->p[j][first], pso->draws[0][j],
                   pso->draws[1][j], pso->xn[j], pso->vn[j]);
    }
}

#if SWARMIK_DISPATCH_AVX2
/* The same loops for AVX2 (simd.h). */
SWARMIK_TARGET_AVX2 static void move_block_avx2(swarmik_pso *pso, int first, swarmik_real w,
                                                swarmik_real chi)
{
    move_block_all(pso, first, w, chi);
}
#endif

static void move_block(swarmik_pso *pso, int first, swarmik_real w, swarmik_real chi)
{
#if SWARMIK_DISPATCH_AVX2
    if (swarmik_cpu_avx2()) {
        move_block_avx2(pso, first, w, chi);
        return;
    }
#endif
    move_block_all(pso, first, w, chi);
}

/* take_value for particle i, moved to lane k of xn. */
static void take_lane(swarmik_pso *pso, int i, int k, swarmik_real f)
{
    swarmik_solver_offer_inline(&pso->result, &pso->xn[0][k], SWARMIK_PSO_BLOCK, f);
    if (f < pso->pf[i]) {
        int j;
        pso->pf[i] = f;
        for (j = 0; j < pso->problem.dim; j++)
            pso->p[j][i] = pso->xn[j][k];
    }
}

/*
 * A block of nb particles from `first` with the batch hook.  The iteration is
 * asynchronous (a particle moves towards the global best as it is after the
 * particles before it), so: move the block towards today's best, evaluate
 * the rest of it in one call, take the values in order, and when one of them
 * moves the global best, move and evaluate the particles after it again.
 * The best moves about 0.2 times per iteration at the paper's settings; the
 * answers are those of one particle after the other, bit for bit.
 */
static void block_batched(swarmik_pso *pso, int first, int nb, swarmik_real w, swarmik_real chi)
{
    const int dim = pso->problem.dim;
    int i = 0, pass, k, j;
    for (pass = 0; pass < nb && i < nb; pass++) {
        move_block(pso, first, w, chi);
        pso->problem.batch(pso->problem.ctx, &pso->xn[0][i], SWARMIK_PSO_BLOCK, nb - i, dim,
                           &pso->fn[i]);
        for (k = i; k < nb; k++) {
            long best = pso->result.best_evaluation;
            swarmik_real f = pso->fn[k];
            take_lane(pso, first + k, k, f == f ? f : R_HUGE); /* as swarmik_problem_eval */
            if (pso->result.best_evaluation != best) {
                k++;
                break;
            }
        }
        /* the particles taken, i..k-1, move on */
        for (j = 0; j < dim; j++) {
            int t;
            for (t = i; t < k; t++) {
                pso->x[j][first + t] = pso->xn[j][t];
                pso->v[j][first + t] = pso->vn[j][t];
            }
        }
        i = k;
    }
}

/*
 * The block's draws, in the stream's order (particle by particle, r1 and r2
 * of each coordinate), into draws[0][j][k] and draws[1][j][k].
 */
static void draw_block(swarmik_pso *pso, int nb)
{
    swarmik_pcg32_fill_pairs(&pso->rng, pso->draws[0][0], pso->draws[1][0], SWARMIK_PSO_BLOCK,
                             pso->problem.dim, nb);
}

/*
 * Moving a block side by side pays where the compiler has vector registers
 * (x86-64's SSE2, NEON); elsewhere (Cortex-M4F) moving and evaluating one
 * particle after the other is cheaper.  The same bits either way.
 */
#ifndef SWARMIK_PSO_BATCHED
#if defined(__SSE2__) || defined(__ARM_NEON) || defined(__ALTIVEC__) || defined(__wasm_simd128__)
#define SWARMIK_PSO_BATCHED 1
#else
#define SWARMIK_PSO_BATCHED 0
#endif
#endif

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
        draw_block(pso, nb);
        if (SWARMIK_PSO_BATCHED && pso->problem.batch != NULL) {
            block_batched(pso, i, nb, w, chi);
            continue;
        }
        for (k = 0; k < nb; k++) {
            move_particle(pso, i + k, k, w, chi);
            take_value(pso, i + k, pso->row, swarmik_problem_eval(&pso->problem, pso->row));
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
    return pso != NULL ? &pso->result : NULL;
}
