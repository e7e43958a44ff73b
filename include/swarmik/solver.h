/*
 * swarmik/solver.h - every solver behind one interface.
 *
 * One cycle for all of them:
 *   swarmik_solver_config_default(&cfg, SWARMIK_SOLVER_PSO);   adjust cfg.u.pso ...
 *   swarmik_solver_config_check(&cfg, &fault);                 which field is wrong
 *   swarmik_solver_init(&s, &cfg, &problem, seed, &hooks);
 *   while (swarmik_solver_step(&s) == SWARMIK_OK) ;            or swarmik_solver_run
 *   r = swarmik_solver_result(&s);
 * A step is one iteration of the chosen solver (an ABC cycle, a PSO
 * iteration, a hybrid attempt), so firmware can interleave it with a control
 * loop.  The result holds the whole solve's work, the optional final
 * refinement included.  The problem is any swarmik_problem (problem.h); the
 * hybrid needs one with a refine hook (ik.h makes such problems).
 *
 * The start and preference (start, a swarmik_start: problem.h) serve every
 * kind: ABC, PSO and GABC place one member of the initial population at
 * start.q; the hybrid reads it by pointer (u.hybrid.start is set to the
 * solver's copy: the one given there is not read), its first attempt
 * refines it and it applies the preference once converged; ABC, PSO and
 * GABC apply the preference after the final refinement (refine 1) when it
 * converged.  u.hybrid.max_step bounds the hybrid's steps from the start
 * (hybrid.h).
 *
 * Adding a solver: its own header and source with config_default,
 * config_check, init, step and result (as abc.h), one enum value below, one
 * member in each union, one row in the table in solver.c.
 */
#ifndef SWARMIK_SOLVER_H
#define SWARMIK_SOLVER_H

#include "swarmik/abc.h"
#include "swarmik/pso.h"
#include "swarmik/hybrid.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum swarmik_solver_kind {
    SWARMIK_SOLVER_ABC = 0,   /* Karaboga's ABC (abc.h), the paper's */
    SWARMIK_SOLVER_PSO = 1,   /* PSO (pso.h) */
    SWARMIK_SOLVER_GABC = 2,  /* gbest-guided ABC (abc.h, SWARMIK_ABC_GBEST) */
    SWARMIK_SOLVER_HYBRID = 3 /* small ABC + local refinement + restarts (hybrid.h) */
} swarmik_solver_kind;
#define SWARMIK_SOLVER_KINDS 4

typedef struct swarmik_solver_config {
    swarmik_solver_kind kind;
    union {
        swarmik_abc_config abc;       /* ABC and GABC */
        swarmik_pso_config pso;       /* PSO */
        swarmik_hybrid_config hybrid; /* HYBRID */
    } u;
    int refine;                       /* 1: polish the final answer with the problem's
                                         refine hook; default 0 */
    swarmik_refine_config refine_cfg; /* its settings; default swarmik_refine_config_default */
    /* Paths: where the arm is, and which answer to prefer (default: no start, NONE);
     * a preference other than NONE for ABC, PSO and GABC needs refine (it acts after it). */
    swarmik_start start;
} swarmik_solver_config;

/*
 * One solve in progress, caller-owned.  Large (the biggest solver state:
 * about 250 KiB in double with the default limits; sizeof tells): static
 * or pooled memory, not a small stack.
 */
typedef struct swarmik_solver {
    swarmik_solver_kind kind;
    int refine;                       /* from the config */
    swarmik_refine_config refine_cfg;
    int phase;                        /* 0 not initialised, 1 running, 2 finished (and refined) */
    swarmik_result refined;           /* the answer after the final refinement */
    swarmik_start start;              /* the config's (the problem's dim values of q) */
    union {
        swarmik_abc abc;
        swarmik_pso pso;
        swarmik_hybrid hybrid;
    } u;
} swarmik_solver;

/* The solver's name ("abc", "pso", "gabc", "hybrid"); NULL for an unknown kind. */
const char *swarmik_solver_name(swarmik_solver_kind kind);

/* A one-line description of the solver and its defaults; NULL for an unknown kind. */
const char *swarmik_solver_summary(swarmik_solver_kind kind);

/* The kind called name: SWARMIK_OK, or SWARMIK_EINVAL for an unknown name. */
swarmik_status swarmik_solver_find(const char *name, swarmik_solver_kind *kind);

/* The defaults of kind (for an unknown kind, ABC's). */
void swarmik_solver_config_default(swarmik_solver_config *cfg, swarmik_solver_kind kind);

/*
 * Check a configuration: SWARMIK_OK, SWARMIK_EINVAL or SWARMIK_ETOOBIG; with
 * fault non-NULL, the field at fault (the name in the kind's own config, e.g.
 * "colony", "max_iterations", "swarm.colony", or "refine_cfg") and its rule.
 */
swarmik_status swarmik_solver_config_check(const swarmik_solver_config *cfg,
                                           swarmik_config_fault *fault);

/*
 * Start a solve (the initial population of ABC and PSO is evaluated here).
 * The config is copied (of start.q the problem's dim values: only they are
 * read), the problem too (its bounds and context are kept by pointer);
 * hooks may be NULL.  The errors of the checks, SWARMIK_EINVAL for
 * refine without a refine hook in the problem.
 */
swarmik_status swarmik_solver_init(swarmik_solver *s, const swarmik_solver_config *cfg,
                                   const swarmik_problem *problem, uint64_t seed,
                                   const swarmik_hooks *hooks);

/*
 * One iteration; the last one also runs the final refinement when asked for.
 * SWARMIK_OK: more to do; SWARMIK_DONE: finished (see the result's stop).
 */
swarmik_status swarmik_solver_step(swarmik_solver *s);

/* Steps until done: SWARMIK_DONE, or an error for an uninitialised state. */
swarmik_status swarmik_solver_run(swarmik_solver *s);

/* The answer so far; NULL for a NULL state. */
const swarmik_result *swarmik_solver_result(const swarmik_solver *s);

#ifdef __cplusplus
}
#endif

#endif /* SWARMIK_SOLVER_H */
