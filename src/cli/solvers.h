/*
 * solvers.h - the solvers `swarmik solve` offers, one table entry each.
 *
 * To add a solver (a hybrid, a refinement stage, ...) write its five
 * functions in its own file and add one line to cli_solvers[] in solvers.c.
 * The command line parses every tuning option into cli_solver_params; an
 * entry says which of them it uses (CLI_P_*), and solve refuses the others.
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

typedef struct cli_solver {
    const char *name;     /* --solver NAME, and the `solver` column */
    const char *summary;  /* one line for --help */
    unsigned accepts;     /* CLI_P_* options it uses */
    /* Check the params once, before any row: 0, or -1 with a message in err. */
    int (*configure)(const cli_solver_params *p, char *err, size_t errlen);
    /* Start one solve; the problem and hooks are copied. */
    swarmik_status (*init)(const swarmik_problem *problem, uint64_t seed, const swarmik_hooks *hooks);
    /* One iteration: SWARMIK_OK for more, SWARMIK_DONE when finished. */
    swarmik_status (*step)(void);
    /* The answer so far. */
    const swarmik_result *(*result)(void);
} cli_solver;

/* The hybrid entry (solver_hybrid.c): small swarm + refinement + restarts. */
int cli_hybrid_configure(const cli_solver_params *p, char *err, size_t errlen);
swarmik_status cli_hybrid_init(const swarmik_problem *problem, uint64_t seed, const swarmik_hooks *hooks);
swarmik_status cli_hybrid_step(void);
const swarmik_result *cli_hybrid_result(void);

/* The table, ended by an entry with a NULL name. */
extern const cli_solver cli_solvers[];

/* The entry called name, or NULL. */
const cli_solver *cli_solver_find(const char *name);

#endif
