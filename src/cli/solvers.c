/*
 * solvers.c - the solver table and its ABC, gbest-ABC and PSO entries.
 *
 * The entries keep nothing of their own: settings go into the caller's
 * cli_solver_config, solves into the caller's cli_solver_ctx.
 */
#include <stdio.h>
#include <string.h>
#include "solvers.h"

void cli_solver_params_default(cli_solver_params *p)
{
    swarmik_pso_config pso;
    swarmik_pso_config_default(&pso);
    memset(p, 0, sizeof *p);
    p->pop = 0;
    p->iters = 500;
    p->limit = 0;
    p->selection = SWARMIK_ABC_SELECT_KARABOGA;
    p->variant = SWARMIK_PSO_CONSTRICTION;
    p->c1 = (double)pso.c1;
    p->c2 = (double)pso.c2;
    p->chi = (double)pso.chi;
    p->w_start = (double)pso.w_start;
    p->w_end = (double)pso.w_end;
    p->vmax = (double)pso.vmax_frac;
    p->tol = 0.0;
}

/* Shared limits on the budget, so a huge request is refused, never run. */
static int check_budget(const cli_solver_params *p, long pop, char *err, size_t errlen)
{
    if (pop > SWARMIK_MAX_POP) {
        snprintf(err, errlen, "--pop %ld is above this build's limit SWARMIK_MAX_POP = %d", pop,
                 SWARMIK_MAX_POP);
        return -1;
    }
    if (p->iters > SWARMIK_MAX_ITERATIONS) {
        snprintf(err, errlen, "--iters %ld is above this build's limit SWARMIK_MAX_ITERATIONS = %ld",
                 p->iters, (long)SWARMIK_MAX_ITERATIONS);
        return -1;
    }
    return 0;
}

/* ---- ABC (standard and gbest-guided) ---- */

static int abc_configure_variant(cli_solver_config *out, const cli_solver_params *p,
                                 swarmik_abc_variant variant, char *err, size_t errlen)
{
    swarmik_abc_config *cfg = &out->u.abc;
    swarmik_abc_config_default(cfg);
    if (p->pop > 0)
        cfg->colony = (int)(p->pop > SWARMIK_MAX_POP ? SWARMIK_MAX_POP + 1 : p->pop);
    if (check_budget(p, p->pop > 0 ? p->pop : cfg->colony, err, errlen) != 0)
        return -1;
    if (cfg->colony < 4 || cfg->colony % 2 != 0) {
        snprintf(err, errlen, "--pop %d: an ABC colony (employed + onlooker bees) must be even and at least 4",
                 cfg->colony);
        return -1;
    }
    cfg->max_cycles = p->iters;
    cfg->limit = p->limit;
    cfg->tol = (swarmik_real)p->tol;
    cfg->selection = p->selection;
    cfg->variant = variant;
    if (swarmik_abc_config_check(cfg) != SWARMIK_OK) {
        snprintf(err, errlen, "the ABC settings are not valid");
        return -1;
    }
    out->success_tol = p->tol; /* 0 without --tol: the whole budget, no criterion */
    return 0;
}

static int abc_configure(cli_solver_config *cfg, const cli_solver_params *p, char *err, size_t errlen)
{
    return abc_configure_variant(cfg, p, SWARMIK_ABC_STANDARD, err, errlen);
}

static int gabc_configure(cli_solver_config *cfg, const cli_solver_params *p, char *err, size_t errlen)
{
    return abc_configure_variant(cfg, p, SWARMIK_ABC_GBEST, err, errlen);
}

static swarmik_status abc_init(cli_solver_ctx *ctx, const cli_solver_config *cfg,
                               const swarmik_problem *problem, uint64_t seed, const swarmik_hooks *hooks)
{
    ctx->cfg = cfg;
    return swarmik_abc_init(&ctx->state.abc, &cfg->u.abc, problem, seed, hooks);
}

static swarmik_status abc_step(cli_solver_ctx *ctx)
{
    return swarmik_abc_step(&ctx->state.abc);
}

static const swarmik_result *abc_result(const cli_solver_ctx *ctx)
{
    return &ctx->state.abc.result;
}

/* ---- PSO ---- */

static int pso_configure(cli_solver_config *out, const cli_solver_params *p, char *err, size_t errlen)
{
    swarmik_pso_config *cfg = &out->u.pso;
    swarmik_pso_config_default(cfg);
    if (p->variant == SWARMIK_PSO_INERTIA)
        swarmik_pso_config_inertia(cfg);
    if (check_budget(p, p->pop > 0 ? p->pop : cfg->particles, err, errlen) != 0)
        return -1;
    if (p->pop > 0)
        cfg->particles = (int)p->pop;
    if (cfg->particles < 2) {
        snprintf(err, errlen, "--pop %d: PSO needs at least 2 particles", cfg->particles);
        return -1;
    }
    cfg->max_iterations = p->iters;
    /* Only the constants given override the variant's own. */
    if (p->given & CLI_P_C1) cfg->c1 = (swarmik_real)p->c1;
    if (p->given & CLI_P_C2) cfg->c2 = (swarmik_real)p->c2;
    if (p->given & CLI_P_CHI) cfg->chi = (swarmik_real)p->chi;
    if (p->given & CLI_P_WSTART) cfg->w_start = (swarmik_real)p->w_start;
    if (p->given & CLI_P_WEND) cfg->w_end = (swarmik_real)p->w_end;
    if (p->given & CLI_P_VMAX) cfg->vmax_frac = (swarmik_real)p->vmax;
    cfg->tol = (swarmik_real)p->tol;
    if (swarmik_pso_config_check(cfg) != SWARMIK_OK) {
        snprintf(err, errlen, "the PSO settings are not valid (c1, c2, chi must be >= 0, vmax > 0)");
        return -1;
    }
    out->success_tol = p->tol; /* 0 without --tol: the whole budget, no criterion */
    return 0;
}

static swarmik_status pso_init(cli_solver_ctx *ctx, const cli_solver_config *cfg,
                               const swarmik_problem *problem, uint64_t seed, const swarmik_hooks *hooks)
{
    ctx->cfg = cfg;
    return swarmik_pso_init(&ctx->state.pso, &cfg->u.pso, problem, seed, hooks);
}

static swarmik_status pso_step(cli_solver_ctx *ctx)
{
    return swarmik_pso_step(&ctx->state.pso);
}

static const swarmik_result *pso_result(const cli_solver_ctx *ctx)
{
    return &ctx->state.pso.result;
}

#define ABC_PARAMS (CLI_P_POP | CLI_P_ITERS | CLI_P_LIMIT | CLI_P_SELECTION | CLI_P_TOL)
#define PSO_PARAMS (CLI_P_POP | CLI_P_ITERS | CLI_P_VARIANT | CLI_P_C1 | CLI_P_C2 | CLI_P_CHI | \
                    CLI_P_WSTART | CLI_P_WEND | CLI_P_VMAX | CLI_P_TOL)

const cli_solver cli_solvers[] = {
    {"abc", "Artificial Bee Colony (Karaboga), colony NP default 100", ABC_PARAMS,
     abc_configure, abc_init, abc_step, abc_result},
    {"pso", "Particle Swarm Optimization, default 300 particles", PSO_PARAMS,
     pso_configure, pso_init, pso_step, pso_result},
    {"gabc", "gbest-guided ABC (Zhu & Kwong 2010), colony NP default 100", ABC_PARAMS,
     gabc_configure, abc_init, abc_step, abc_result},
    {"hybrid", "small ABC swarm + Levenberg-Marquardt + restarts until --tol (1e-9 m)",
     CLI_P_POP | CLI_P_ITERS | CLI_P_TOL,
     cli_hybrid_configure, cli_hybrid_init, cli_hybrid_step, cli_hybrid_result},
    {NULL, NULL, 0, NULL, NULL, NULL, NULL}
};

const cli_solver *cli_solver_find(const char *name)
{
    const cli_solver *s;
    for (s = cli_solvers; s->name != NULL; s++)
        if (strcmp(s->name, name) == 0)
            return s;
    return NULL;
}
