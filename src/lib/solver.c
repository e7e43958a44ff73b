/* solver.c - one interface over every solver (solver.h): the table and the dispatch. */
#include <stddef.h>
#include "swarmik/solver.h"
#include "solver_internal.h"
#include "rmath.h"

/* One row per solver kind, in enum order. */
static const struct solver_entry {
    const char *name;
    const char *summary;
} solver_table[SWARMIK_SOLVER_KINDS] = {
    {"abc", "Artificial Bee Colony (Karaboga), colony NP default 100"},
    {"pso", "Particle Swarm Optimization, default 300 particles"},
    {"gabc", "gbest-guided ABC (Zhu & Kwong 2010), colony NP default 100"},
    {"hybrid", "small ABC swarm + Levenberg-Marquardt + restarts until --tol ("
               SWARMIK_XSTR(SWARMIK_DEFAULT_TOL) " m)"},
};

static int known(swarmik_solver_kind kind)
{
    return (unsigned)kind < (unsigned)SWARMIK_SOLVER_KINDS;
}

const char *swarmik_solver_name(swarmik_solver_kind kind)
{
    return known(kind) ? solver_table[kind].name : NULL;
}

const char *swarmik_solver_summary(swarmik_solver_kind kind)
{
    return known(kind) ? solver_table[kind].summary : NULL;
}

/* strcmp, bounded, without libc's string functions (the firmware image links none). */
static int same_name(const char *a, const char *b)
{
    int i;
    for (i = 0; i < 64; i++) {
        if (a[i] != b[i])
            return 0;
        if (a[i] == '\0')
            return 1;
    }
    return 0;
}

swarmik_status swarmik_solver_find(const char *name, swarmik_solver_kind *kind)
{
    int k;
    if (name == NULL || kind == NULL)
        return SWARMIK_EINVAL;
    for (k = 0; k < SWARMIK_SOLVER_KINDS; k++)
        if (same_name(name, solver_table[k].name)) {
            *kind = (swarmik_solver_kind)k;
            return SWARMIK_OK;
        }
    return SWARMIK_EINVAL;
}

void swarmik_solver_config_default(swarmik_solver_config *cfg, swarmik_solver_kind kind)
{
    int k;
    cfg->kind = known(kind) ? kind : SWARMIK_SOLVER_ABC;
    switch (cfg->kind) {
    case SWARMIK_SOLVER_PSO:
        swarmik_pso_config_default(&cfg->u.pso);
        break;
    case SWARMIK_SOLVER_HYBRID:
        swarmik_hybrid_config_default(&cfg->u.hybrid);
        break;
    case SWARMIK_SOLVER_GABC:
        swarmik_abc_config_default(&cfg->u.abc);
        cfg->u.abc.variant = SWARMIK_ABC_GBEST;
        break;
    case SWARMIK_SOLVER_ABC:
    default:
        swarmik_abc_config_default(&cfg->u.abc);
        break;
    }
    cfg->refine = 0;
    swarmik_refine_config_default(&cfg->refine_cfg);
    cfg->start.has_start = 0;
    for (k = 0; k < SWARMIK_MAX_DIM; k++)
        cfg->start.q[k] = 0;
    cfg->start.prefer = SWARMIK_PREFER_NONE;
}

/* The start (dim of its values) and the preference: what every kind shares. */
static swarmik_status check_path(const swarmik_solver_config *cfg, int dim,
                                 swarmik_config_fault *fault)
{
    swarmik_status st = swarmik_start_check(&cfg->start, dim, fault);
    if (st != SWARMIK_OK)
        return st;
    if (cfg->start.prefer != SWARMIK_PREFER_NONE && cfg->kind != SWARMIK_SOLVER_HYBRID &&
        !cfg->refine)
        return swarmik_fault(fault, "prefer", "NONE unless refine is 1 (or the solver the hybrid)",
                             SWARMIK_EINVAL);
    return SWARMIK_OK;
}

/*
 * How much of cfg->start the preference step reads: the problem's dimension
 * (all of it without a valid problem, which init refuses anyway), none
 * without a start.  A cold row through the CLI spends ~10k instructions
 * outside its solve; copying all SWARMIK_MAX_DIM entries was 1.5 % of them.
 */
static int start_length(const swarmik_solver_config *cfg, const swarmik_problem *problem)
{
    if (!cfg->start.has_start)
        return 0;
    if (problem == NULL || problem->dim < 1 || problem->dim > SWARMIK_MAX_DIM)
        return SWARMIK_MAX_DIM;
    return problem->dim;
}


/*
 * What the kinds' own checks do not see: refine, the path fields (dim of the
 * start's values), the kind and the ABC variant.
 */
static swarmik_status check_shared(const swarmik_solver_config *cfg, int dim,
                                   swarmik_config_fault *fault)
{
    swarmik_status st;
    if (cfg == NULL)
        return swarmik_fault(fault, NULL, "a configuration", SWARMIK_EINVAL);
    if (cfg->refine != 0 && cfg->refine != 1)
        return swarmik_fault(fault, "refine", "0 or 1", SWARMIK_EINVAL);
    st = check_path(cfg, dim, fault);
    if (st != SWARMIK_OK)
        return st;
    if (cfg->refine) {
        st = swarmik_refine_config_check(&cfg->refine_cfg, fault);
        if (st != SWARMIK_OK) {
            if (fault != NULL)
                fault->field = "refine_cfg";
            return st;
        }
    }
    switch (cfg->kind) {
    case SWARMIK_SOLVER_ABC:
    case SWARMIK_SOLVER_GABC:
        if (cfg->u.abc.variant != (cfg->kind == SWARMIK_SOLVER_GABC ? SWARMIK_ABC_GBEST
                                                                     : SWARMIK_ABC_STANDARD))
            return swarmik_fault(fault, "variant",
                                 "SWARMIK_ABC_STANDARD for abc, SWARMIK_ABC_GBEST for gabc",
                                 SWARMIK_EINVAL);
        return SWARMIK_OK;
    case SWARMIK_SOLVER_PSO:
    case SWARMIK_SOLVER_HYBRID:
        return SWARMIK_OK;
    }
    return swarmik_fault(fault, "kind", "a swarmik_solver_kind", SWARMIK_EINVAL);
}

swarmik_status swarmik_solver_config_check(const swarmik_solver_config *cfg,
                                           swarmik_config_fault *fault)
{
    swarmik_hybrid_config hybrid;
    swarmik_status st = check_shared(cfg, SWARMIK_MAX_DIM, fault);
    if (st != SWARMIK_OK)
        return st;
    switch (cfg->kind) {
    case SWARMIK_SOLVER_PSO:
        return swarmik_pso_config_check(&cfg->u.pso, fault);
    case SWARMIK_SOLVER_HYBRID:
        hybrid = cfg->u.hybrid;
        hybrid.start = &cfg->start; /* the solver's start is the hybrid's */
        return swarmik_hybrid_config_check(&hybrid, fault);
    case SWARMIK_SOLVER_ABC:
    case SWARMIK_SOLVER_GABC:
    default:
        return swarmik_abc_config_check(&cfg->u.abc, fault);
    }
}

/* The kind's own init, with the start and the preference passed on. */
static swarmik_status init_kind(swarmik_solver *s, const swarmik_solver_config *cfg,
                                const swarmik_problem *problem, uint64_t seed,
                                const swarmik_hooks *hooks)
{
    swarmik_abc_config abc;
    swarmik_pso_config pso;
    switch (cfg->kind) {
    case SWARMIK_SOLVER_PSO:
        pso = cfg->u.pso;
        if (cfg->start.has_start)
            pso.start = cfg->start.q;
        return swarmik_pso_init(&s->u.pso, &pso, problem, seed, hooks);
    case SWARMIK_SOLVER_HYBRID:
        /* set in place, in the state: the start it reads is the solver's copy */
        s->u.hybrid.cfg = cfg->u.hybrid;
        s->u.hybrid.cfg.start = &s->start;
        return swarmik_hybrid_init(&s->u.hybrid, &s->u.hybrid.cfg, problem, seed, hooks);
    case SWARMIK_SOLVER_ABC:
    case SWARMIK_SOLVER_GABC:
    default:
        abc = cfg->u.abc;
        if (cfg->start.has_start)
            abc.start = cfg->start.q;
        return swarmik_abc_init(&s->u.abc, &abc, problem, seed, hooks);
    }
}

swarmik_status swarmik_solver_init(swarmik_solver *s, const swarmik_solver_config *cfg,
                                   const swarmik_problem *problem, uint64_t seed,
                                   const swarmik_hooks *hooks)
{
    swarmik_status st;
    int k, len;
    if (s == NULL)
        return SWARMIK_EINVAL;
    s->phase = 0; /* unusable until init succeeds */
    /* The kind's own init checks its config (once: a warm solve per control tick
     * is a few thousand instructions, and checks were a fifth of them); the
     * start's values that the solve reads, the problem's dim. */
    st = check_shared(cfg, cfg != NULL ? start_length(cfg, problem) : 0, NULL);
    if (st != SWARMIK_OK)
        return st;
    if (cfg->refine && problem != NULL && problem->refine == NULL)
        return SWARMIK_EINVAL;
    s->kind = cfg->kind;
    s->refine = cfg->refine;
    s->refine_cfg = cfg->refine_cfg;
    s->start.has_start = cfg->start.has_start;
    s->start.prefer = cfg->start.prefer;
    len = start_length(cfg, problem);
    for (k = 0; k < len; k++)
        s->start.q[k] = cfg->start.q[k];
    st = init_kind(s, cfg, problem, seed, hooks);
    if (st == SWARMIK_OK)
        s->phase = 1;
    return st;
}

static const swarmik_result *inner_result(const swarmik_solver *s)
{
    switch (s->kind) {
    case SWARMIK_SOLVER_PSO: return swarmik_pso_result(&s->u.pso);
    case SWARMIK_SOLVER_HYBRID: return swarmik_hybrid_result(&s->u.hybrid);
    case SWARMIK_SOLVER_ABC:
    case SWARMIK_SOLVER_GABC:
    default: return swarmik_abc_result(&s->u.abc);
    }
}

/* The inner solver's problem, hooks and start time. */
static void inner_context(const swarmik_solver *s, const swarmik_problem **problem,
                          const swarmik_hooks **hooks, double *t0)
{
    switch (s->kind) {
    case SWARMIK_SOLVER_PSO:
        *problem = &s->u.pso.problem, *hooks = &s->u.pso.hooks, *t0 = s->u.pso.t0;
        break;
    case SWARMIK_SOLVER_HYBRID:
        *problem = &s->u.hybrid.problem, *hooks = &s->u.hybrid.hooks, *t0 = s->u.hybrid.t0;
        break;
    case SWARMIK_SOLVER_ABC:
    case SWARMIK_SOLVER_GABC:
    default:
        *problem = &s->u.abc.problem, *hooks = &s->u.abc.hooks, *t0 = s->u.abc.t0;
        break;
    }
}

/*
 * The final refinement: the answer, refined by the problem's hook.  A
 * refinement that does not reach at least the solver's value is dropped
 * whole (answer and work), so the answer is never worse than the swarm's;
 * one that does adds its evaluations and time, and the answer counts as
 * found when it ends.
 */
static void refine_answer(swarmik_solver *s)
{
    const swarmik_result *r = inner_result(s);
    const swarmik_problem *problem;
    const swarmik_hooks *hooks;
    swarmik_refine_result rr;
    double t0, t1;
    inner_context(s, &problem, &hooks, &t0);
    t1 = hooks->clock != NULL ? hooks->clock(hooks->clock_ctx) : -1.0;
    s->refined = *r;
    if (problem->refine(problem->ctx, s->refined.x, problem->dim, &s->refine_cfg, &rr) != SWARMIK_OK ||
        !(rr.error <= r->f)) {
        s->refined = *r;
        return;
    }
    s->refined.f = rr.error;
    s->refined.evaluations += rr.evaluations;
    /* the preference, once the refinement converged (never at the cost of accuracy) */
    if (rr.converged)
        (void)swarmik_problem_prefer(problem, s->start.prefer, s->start.has_start ? s->start.q : NULL,
                                     &s->refine_cfg, s->refined.x, &s->refined.f,
                                     &s->refined.evaluations);
    if (t1 >= 0 && s->refined.compute_time_s >= 0) {
        s->refined.compute_time_s += hooks->clock(hooks->clock_ctx) - t1;
        s->refined.solution_time_s = s->refined.compute_time_s;
    }
}

swarmik_status swarmik_solver_step(swarmik_solver *s)
{
    swarmik_status st;
    if (s == NULL)
        return SWARMIK_EINVAL;
    if (s->phase != 1)
        return s->phase == 2 ? SWARMIK_DONE : SWARMIK_EINVAL;
    switch (s->kind) {
    case SWARMIK_SOLVER_PSO: st = swarmik_pso_step(&s->u.pso); break;
    case SWARMIK_SOLVER_HYBRID: st = swarmik_hybrid_step(&s->u.hybrid); break;
    case SWARMIK_SOLVER_ABC:
    case SWARMIK_SOLVER_GABC:
    default: st = swarmik_abc_step(&s->u.abc); break;
    }
    if (st == SWARMIK_DONE) {
        if (s->refine)
            refine_answer(s);
        s->phase = 2;
    }
    return st;
}

swarmik_status swarmik_solver_run(swarmik_solver *s)
{
    swarmik_status st = SWARMIK_OK;
    long guard;
    if (s == NULL)
        return SWARMIK_EINVAL;
    /* Every solver stops within its own budget; the guard only makes the bound visible. */
    for (guard = 0; guard <= SWARMIK_MAX_ITERATIONS + 1 && st == SWARMIK_OK; guard++)
        st = swarmik_solver_step(s);
    return st;
}

const swarmik_result *swarmik_solver_result(const swarmik_solver *s)
{
    if (s == NULL)
        return NULL;
    return (s->refine && s->phase == 2) ? &s->refined : inner_result(s);
}
