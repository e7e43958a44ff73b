/* abc.c - Artificial Bee Colony after Karaboga's reference implementation. */
#include <stddef.h>
#include "swarmik/abc.h"
#include "solver_internal.h"
#include "rmath.h"
#include "rng_inline.h"

/* Cyclic onlooker scans give up after this many passes over the sources;
 * with every p_i >= 0.1 a pass places an onlooker with probability
 * >= 0.1, so this bound is never reached in practice. */
#define ONLOOKER_MAX_PASSES 1000

void swarmik_abc_config_default(swarmik_abc_config *cfg)
{
    cfg->colony = 100;
    cfg->max_cycles = 500;
    cfg->limit = 0;
    cfg->tol = 0;
    cfg->max_evaluations = 0;
    cfg->selection = SWARMIK_ABC_SELECT_KARABOGA;
    cfg->variant = SWARMIK_ABC_STANDARD;
    cfg->gbest_c = SWARMIK_R(1.5);
    cfg->incremental = 1;
    cfg->start = NULL;
}

#define RULE_COLONY "even, 4..SWARMIK_MAX_POP (" SWARMIK_XSTR(SWARMIK_MAX_POP) " in this build)"

/* Every meaningless value first (SWARMIK_EINVAL), then sizes beyond the limits. */
swarmik_status swarmik_abc_config_check(const swarmik_abc_config *cfg, swarmik_config_fault *fault)
{
    if (cfg == NULL)
        return swarmik_fault(fault, NULL, "a configuration", SWARMIK_EINVAL);
    if (cfg->colony < 4 || cfg->colony % 2 != 0)
        return swarmik_fault(fault, "colony", RULE_COLONY, SWARMIK_EINVAL);
    if (cfg->max_cycles < 0)
        return swarmik_fault(fault, "max_cycles", SWARMIK_RULE_COUNT(0, SWARMIK_MAX_ITERATIONS),
                             SWARMIK_EINVAL);
    if (cfg->limit < 0)
        return swarmik_fault(fault, "limit", "0 ((NP/2) * D) or a positive count", SWARMIK_EINVAL);
    if (cfg->max_evaluations < 0)
        return swarmik_fault(fault, "max_evaluations", SWARMIK_RULE_BUDGET, SWARMIK_EINVAL);
    if (!(cfg->tol >= 0) || !r_finite(cfg->tol))
        return swarmik_fault(fault, "tol", SWARMIK_RULE_TOL, SWARMIK_EINVAL);
    if (cfg->selection != SWARMIK_ABC_SELECT_KARABOGA && cfg->selection != SWARMIK_ABC_SELECT_ROULETTE)
        return swarmik_fault(fault, "selection",
                             "SWARMIK_ABC_SELECT_KARABOGA or SWARMIK_ABC_SELECT_ROULETTE", SWARMIK_EINVAL);
    if (cfg->variant != SWARMIK_ABC_STANDARD && cfg->variant != SWARMIK_ABC_GBEST)
        return swarmik_fault(fault, "variant", "SWARMIK_ABC_STANDARD or SWARMIK_ABC_GBEST",
                             SWARMIK_EINVAL);
    if (cfg->incremental != 0 && cfg->incremental != 1)
        return swarmik_fault(fault, "incremental", "0 or 1", SWARMIK_EINVAL);
    if (!(cfg->gbest_c >= 0) || !r_finite(cfg->gbest_c))
        return swarmik_fault(fault, "gbest_c", "a finite number >= 0", SWARMIK_EINVAL);
    if (cfg->colony > SWARMIK_MAX_POP)
        return swarmik_fault(fault, "colony", RULE_COLONY, SWARMIK_ETOOBIG);
    if (cfg->max_cycles > SWARMIK_MAX_ITERATIONS)
        return swarmik_fault(fault, "max_cycles", SWARMIK_RULE_COUNT(0, SWARMIK_MAX_ITERATIONS),
                             SWARMIK_ETOOBIG);
    if (cfg->max_evaluations > SWARMIK_MAX_EVALUATIONS)
        return swarmik_fault(fault, "max_evaluations", SWARMIK_RULE_BUDGET, SWARMIK_ETOOBIG);
    return SWARMIK_OK;
}

const char *swarmik_hybrid_swarm_field(const char *abc_field)
{
    static const char *const names[][2] = {
        {"colony", "swarm.colony"}, {"max_cycles", "swarm.max_cycles"}, {"limit", "swarm.limit"},
        {"max_evaluations", "swarm.max_evaluations"}, {"tol", "swarm.tol"},
        {"selection", "swarm.selection"}, {"variant", "swarm.variant"},
        {"incremental", "swarm.incremental"}, {"gbest_c", "swarm.gbest_c"}};
    size_t i;
    for (i = 0; i < sizeof names / sizeof names[0]; i++)
        if (abc_field == names[i][0])
            return names[i][1];
    return "swarm";
}

/* Karaboga's CalculateFitness. */
static swarmik_real fitness(swarmik_real f)
{
    return f >= 0 ? SWARMIK_R(1) / (SWARMIK_R(1) + f) : SWARMIK_R(1) + r_fabs(f);
}

static void evaluate_source(swarmik_abc *abc, int i)
{
#if SWARMIK_ABC_INCREMENTAL
    if (abc->inc != NULL)
        abc->f[i] = abc->inc->full(abc->problem.ctx, abc->x[i], abc->problem.dim, abc->cache[i]);
    else
#endif
        abc->f[i] = swarmik_problem_eval(&abc->problem, abc->x[i]);
    abc->fit[i] = fitness(abc->f[i]);
    abc->trial[i] = 0;
    swarmik_solver_offer(&abc->result, abc->x[i], abc->f[i]);
}

/* Eq. 7: a uniform random source within the bounds. */
static void scatter_source(swarmik_abc *abc, int i)
{
    int j;
    for (j = 0; j < abc->problem.dim; j++)
        abc->x[i][j] = swarmik_rng_range(&abc->rng, abc->problem.lo[j], abc->problem.hi[j]);
    evaluate_source(abc, i);
}

/* A warm start: the source at x; the random draws are made all the same, so
 * the other sources are those of a cold start. */
static void place_source(swarmik_abc *abc, int i, const swarmik_real x[])
{
    int j;
    for (j = 0; j < abc->problem.dim; j++) {
        (void)swarmik_rng_range(&abc->rng, abc->problem.lo[j], abc->problem.hi[j]);
        abc->x[i][j] = x[j];
    }
    evaluate_source(abc, i);
}

static swarmik_solver_limits limits_of(const swarmik_abc *abc)
{
    swarmik_solver_limits lim;
    lim.max_iterations = abc->cfg.max_cycles;
    lim.max_evaluations = abc->cfg.max_evaluations;
    lim.tol = abc->cfg.tol;
    return lim;
}

swarmik_status swarmik_abc_init(swarmik_abc *abc, const swarmik_abc_config *cfg,
                                const swarmik_problem *problem, uint64_t seed,
                                const swarmik_hooks *hooks)
{
    swarmik_status st;
    swarmik_solver_limits lim;
    int i;
    if (abc == NULL)
        return SWARMIK_EINVAL;
    abc->foods = 0;
    st = swarmik_abc_config_check(cfg, NULL);
    if (st != SWARMIK_OK)
        return st;
    st = swarmik_problem_check(problem);
    if (st != SWARMIK_OK)
        return st;
    if (cfg->start != NULL && !swarmik_problem_within_bounds(problem, cfg->start))
        return SWARMIK_EBOUNDS;
    abc->cfg = *cfg;
    abc->cfg.start = NULL; /* read here only: the caller's memory need not outlive init */
    abc->problem = *problem;
    abc->foods = cfg->colony / 2;
    abc->inc = (SWARMIK_ABC_INCREMENTAL && cfg->incremental &&
                SWARMIK_INC_CACHE(problem->dim) <= SWARMIK_ABC_CACHE)
                   ? problem->incremental
                   : NULL;
    abc->limit = cfg->limit > 0 ? cfg->limit : (long)abc->foods * problem->dim;
    swarmik_rng_seed(&abc->rng, seed, 0xda3e39cb94b95bdbULL);
    swarmik_solver_begin(&abc->hooks, hooks, &abc->t0, &abc->result, problem->dim);
    for (i = 0; i < abc->foods; i++) {
        if (i == 0 && cfg->start != NULL)
            place_source(abc, 0, cfg->start);
        else
            scatter_source(abc, i);
    }
    lim = limits_of(abc);
    /* A stop found already (tol met by a random source) shows in result.stop. */
    (void)swarmik_solver_after_init(&abc->result, &abc->hooks, abc->t0, &lim);
    return SWARMIK_OK;
}

/* f(x_i) just after parameter j of source i was changed (the cache still holds the old x_i). */
static swarmik_real evaluate_move(swarmik_abc *abc, int i, int j)
{
#if SWARMIK_ABC_INCREMENTAL
    if (abc->inc != NULL)
        return abc->inc->move(abc->problem.ctx, abc->x[i], abc->problem.dim, abc->cache[i], j,
                              abc->scratch);
#else
    (void)j;
#endif
    return swarmik_problem_eval(&abc->problem, abc->x[i]);
}

/* The candidate replaces source i: bring i's cache up to date. */
static void accept_cache(swarmik_abc *abc, int i, int j)
{
#if SWARMIK_ABC_INCREMENTAL
    if (abc->inc != NULL)
        abc->inc->accept(abc->problem.ctx, abc->problem.dim, j, abc->scratch, abc->cache[i]);
#else
    (void)abc;
    (void)i;
    (void)j;
#endif
}

/* The two bounds of every move's draws with their swarmik_mod_magic: once a cycle. */
typedef struct move_bounds {
    uint32_t dim, others;
    uint64_t dim_c, others_c;
} move_bounds;

static void bounds_of(const swarmik_abc *abc, move_bounds *b)
{
    b->dim = (uint32_t)abc->problem.dim;
    b->others = (uint32_t)(abc->foods - 1);
    b->dim_c = swarmik_mod_magic(b->dim);
    b->others_c = swarmik_mod_magic(b->others);
}

/* Eq. 8 (plus the gbest term of the variant) on one parameter of source i, then greedy selection. */
static void move_source(swarmik_abc *abc, const move_bounds *b, int i)
{
    /* swarmik_rng_below's draws, without its divisions (two a move) */
    int j = (int)swarmik_rng_below_magic(&abc->rng, b->dim, b->dim_c);
    int k = (int)swarmik_rng_below_magic(&abc->rng, b->others, b->others_c);
    swarmik_real phi, v, f, old;
    if (k >= i)
        k++;
    phi = (swarmik_pcg32_unit(&abc->rng) - SWARMIK_R(0.5)) * SWARMIK_R(2);
    v = abc->x[i][j] + phi * (abc->x[i][j] - abc->x[k][j]);
    if (abc->cfg.variant == SWARMIK_ABC_GBEST)
        v += swarmik_pcg32_unit(&abc->rng) * abc->cfg.gbest_c * (abc->result.x[j] - abc->x[i][j]);
    /* swarmik_solver_clamp's value (lo <= hi, NaN stays), written in the
     * operand order of maxsd and minsd: no branch, which mispredicted on
     * sources at a limit */
    v = abc->problem.lo[j] > v ? abc->problem.lo[j] : v;
    v = abc->problem.hi[j] < v ? abc->problem.hi[j] : v;
    /* The candidate is source i with x_ij = v: built in place (no copy of the
     * other D-1 parameters) and undone when greedy selection rejects it. */
    old = abc->x[i][j];
    abc->x[i][j] = v;
    f = evaluate_move(abc, i, j);
    swarmik_solver_offer_inline(&abc->result, abc->x[i], 1, f);
    /* fitness() never increases with f (in rounded arithmetic too) and fit[i]
     * is fitness(f[i]): f >= f[i] cannot win, and most moves are rejected so
     * without the division (f is never NaN: the evaluations map it). */
    if (f < abc->f[i] && fitness(f) > abc->fit[i]) {
        accept_cache(abc, i, j);
        abc->f[i] = f;
        abc->fit[i] = fitness(f);
        abc->trial[i] = 0;
    } else {
        abc->x[i][j] = old;
        abc->trial[i]++;
    }
}

static void employed_phase(swarmik_abc *abc, const move_bounds *b)
{
    int i;
    for (i = 0; i < abc->foods; i++)
        move_source(abc, b, i);
}

/* Karaboga: p_i = 0.9 fit_i / max fit + 0.1, onlookers placed by a cyclic scan. */
static void onlookers_karaboga(swarmik_abc *abc, const move_bounds *b)
{
    swarmik_real maxfit = abc->fit[0];
    int i, placed = 0;
    long scans;
    for (i = 1; i < abc->foods; i++)
        if (abc->fit[i] > maxfit)
            maxfit = abc->fit[i];
    i = 0;
    for (scans = 0; placed < abc->foods && scans < (long)ONLOOKER_MAX_PASSES * abc->foods; scans++) {
        /* Every source infinitely bad (fit 0): all equally likely, not 0/0. */
        swarmik_real p = maxfit > 0 ? SWARMIK_R(0.9) * abc->fit[i] / maxfit + SWARMIK_R(0.1)
                                    : SWARMIK_R(1);
        if (swarmik_pcg32_unit(&abc->rng) < p) {
            move_source(abc, b, i);
            placed++;
        }
        if (++i == abc->foods)
            i = 0;
    }
}

/* The paper's Eq. 10: each onlooker picks source i with probability fit_i / sum fit. */
static void onlookers_roulette(swarmik_abc *abc, const move_bounds *b)
{
    int t;
    for (t = 0; t < abc->foods; t++) {
        swarmik_real sum = 0, r, acc = 0;
        int i;
        for (i = 0; i < abc->foods; i++)
            sum += abc->fit[i];
        if (!(sum > 0)) { /* every source infinitely bad: pick one uniformly */
            move_source(abc, b, (int)swarmik_rng_below(&abc->rng, (uint32_t)abc->foods));
            continue;
        }
        r = swarmik_pcg32_unit(&abc->rng) * sum;
        for (i = 0; i < abc->foods - 1; i++) {
            acc += abc->fit[i];
            if (r < acc)
                break;
        }
        move_source(abc, b, i);
    }
}

/* At most one scout: the most exhausted source, once its trials exceed the limit. */
static void scout_phase(swarmik_abc *abc)
{
    int i, worst = 0;
    for (i = 1; i < abc->foods; i++)
        if (abc->trial[i] > abc->trial[worst])
            worst = i;
    if (abc->trial[worst] > abc->limit)
        scatter_source(abc, worst);
}

swarmik_status swarmik_abc_step(swarmik_abc *abc)
{
    swarmik_solver_limits lim;
    move_bounds b;
    if (abc == NULL || abc->foods < 2)
        return SWARMIK_EINVAL;
    if (abc->result.stop != SWARMIK_STOP_NONE)
        return SWARMIK_DONE;
    swarmik_solver_next_iteration(&abc->result);
    bounds_of(abc, &b);
    employed_phase(abc, &b);
    if (abc->cfg.selection == SWARMIK_ABC_SELECT_ROULETTE)
        onlookers_roulette(abc, &b);
    else
        onlookers_karaboga(abc, &b);
    scout_phase(abc);
    lim = limits_of(abc);
    return swarmik_solver_after_iteration(&abc->result, &abc->hooks, abc->t0, &lim);
}

swarmik_status swarmik_abc_run(swarmik_abc *abc)
{
    long n;
    swarmik_status st = SWARMIK_DONE;
    if (abc == NULL || abc->foods < 2)
        return SWARMIK_EINVAL;
    for (n = 0; n <= abc->cfg.max_cycles; n++) {
        st = swarmik_abc_step(abc);
        if (st != SWARMIK_OK)
            break;
    }
    return st;
}

const swarmik_result *swarmik_abc_result(const swarmik_abc *abc)
{
    return abc != NULL ? &abc->result : NULL;
}
