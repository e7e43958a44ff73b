/*
 * solvers.h - the solvers `swarmik solve` offers, one table entry each.
 *
 * To add a solver (a hybrid, a refinement stage, ...) write its four
 * functions in its own file, add its config and state to the unions below
 * and one line to cli_solvers[] in solvers.c.  The command line parses every
 * tuning option into cli_solver_params; an entry says which of them it uses
 * (CLI_P_*), and solve refuses the others.  No entry keeps state of its own:
 * configure writes a cli_solver_config, the others work on the caller's
 * cli_solver_ctx.
 */
#ifndef SWARMIK_CLI_SOLVERS_H
#define SWARMIK_CLI_SOLVERS_H

#include <stddef.h>
#include "swarmik.h"

/* Tuning options, one bit each: which were given, which a solver takes. */
#define CLI_P_POP       0x001u
#define CLI_P_ITERS     0x002u
#define CLI_P_LIMIT     0x004u
#define CLI_P_SELECTION 0x008u
#define CLI_P_VARIANT   0x010u
#define CLI_P_C1        0x020u
#define CLI_P_C2        0x040u
#define CLI_P_CHI       0x080u
#define CLI_P_WSTART    0x100u
#define CLI_P_WEND      0x200u
#define CLI_P_VMAX      0x400u
#define CLI_P_TOL       0x800u

typedef struct cli_solver_params {
    unsigned given;                 /* CLI_P_* bits of the options on the command line */
    long pop;                       /* 0: the solver's default */
    long iters;                     /* default 500, the paper's */
    long limit;                     /* ABC; 0: (NP/2) * D */
    swarmik_abc_selection selection;
    swarmik_pso_variant variant;
    double c1, c2, chi, w_start, w_end, vmax;
    double tol;                     /* 0: run the whole budget */
} cli_solver_params;

/* Fill in the defaults common to all solvers. */
void cli_solver_params_default(cli_solver_params *p);

/*
 * What configure makes of the params, once, before any row: the solver's own
 * settings and the tolerance that defines its success.  It belongs to the
 * parsed command line (cli_solve_args) and is read-only from then on.
 */
typedef struct cli_solver_config {
    union {
        swarmik_abc_config abc;       /* abc, gabc */
        swarmik_pso_config pso;       /* pso */
        swarmik_hybrid_config hybrid; /* hybrid */
    } u;
    double success_tol; /* an error above it is not_converged; 0: no criterion */
} cli_solver_config;

/* The hybrid's solve in progress: the library runs it in one call from step(). */
typedef struct cli_hybrid_run {
    swarmik_hybrid state;
    const swarmik_ik *ik;      /* from init's problem; NULL once solved */
    uint64_t seed;
    swarmik_hooks hooks;
} cli_hybrid_run;

/*
 * One solve in progress, owned by the caller.  Large (hundreds of KiB with
 * the default limits: sizeof tells), so allocate it, never on the stack.
 * One context serves any number of rows, one after the other.
 */
typedef struct cli_solver_ctx {
    const cli_solver_config *cfg; /* set by init, kept by pointer */
    union {
        swarmik_abc abc;
        swarmik_pso pso;
        cli_hybrid_run hybrid;
    } state;
} cli_solver_ctx;

typedef struct cli_solver {
    const char *name;     /* --solver NAME, and the `solver` column */
    const char *summary;  /* one line for --help */
    unsigned accepts;     /* CLI_P_* options it uses */
    /* Check the params once, before any row, into cfg: 0, or -1 with a message in err. */
    int (*configure)(cli_solver_config *cfg, const cli_solver_params *p, char *err, size_t errlen);
    /* Start one solve in ctx; the problem and hooks are copied, cfg must outlive the solve. */
    swarmik_status (*init)(cli_solver_ctx *ctx, const cli_solver_config *cfg,
                           const swarmik_problem *problem, uint64_t seed, const swarmik_hooks *hooks);
    /* One iteration: SWARMIK_OK for more, SWARMIK_DONE when finished. */
    swarmik_status (*step)(cli_solver_ctx *ctx);
    /* The answer so far. */
    const swarmik_result *(*result)(const cli_solver_ctx *ctx);
} cli_solver;

/* The hybrid entry (solver_hybrid.c): small swarm + refinement + restarts. */
int cli_hybrid_configure(cli_solver_config *out, const cli_solver_params *p, char *err, size_t errlen);
swarmik_status cli_hybrid_init(cli_solver_ctx *ctx, const cli_solver_config *cfg,
                               const swarmik_problem *problem, uint64_t seed, const swarmik_hooks *hooks);
swarmik_status cli_hybrid_step(cli_solver_ctx *ctx);
const swarmik_result *cli_hybrid_result(const cli_solver_ctx *ctx);

/* The table, ended by an entry with a NULL name. */
extern const cli_solver cli_solvers[];

/* The entry called name, or NULL. */
const cli_solver *cli_solver_find(const char *name);

#endif
