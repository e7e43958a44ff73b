/*
 * swarmik/abc.h - Artificial Bee Colony, after Karaboga's reference code.
 *
 * Colony size NP = employed + onlookers; NP/2 food sources.  Each cycle:
 *  1. employed phase: each source i tries v_ij = x_ij + phi (x_ij - x_kj),
 *     phi in [-1,1], k != i, one random j, clamped to the bounds (Eq. 8-9),
 *     kept greedily on fit = 1/(1+f);
 *  2. onlooker phase: NP/2 onlookers pick sources by probability, either
 *     Karaboga's p_i = 0.9 fit_i / max fit + 0.1 with a cyclic scan
 *     (default) or the paper's Eq. 10 roulette p_i = fit_i / sum fit;
 *  3. at most one scout: the source with the largest trial count above
 *     `limit` is replaced by a uniform random point (Eq. 7).
 * The gbest-guided variant (Zhu & Kwong 2010) adds psi (y_j - x_ij), psi in
 * [0, gbest_c], y the best so far.
 *
 * Usage: swarmik_abc_config_default, adjust, swarmik_abc_init, then either
 * swarmik_abc_step until it returns SWARMIK_DONE (one cycle per call, for a
 * control loop) or swarmik_abc_run.  Read the answer from state->result.
 */
#ifndef SWARMIK_ABC_H
#define SWARMIK_ABC_H

#include "swarmik/rng.h"
#include "swarmik/result.h"

#ifdef __cplusplus
extern "C" {
#endif

/*
 * Incremental evaluation of one-variable moves (the problem's optional
 * incremental hook, problem.h; IK has one) keeps a cache of
 * SWARMIK_INC_CACHE(SWARMIK_MAX_DIM) reals beside each food source.  Build
 * with -DSWARMIK_ABC_INCREMENTAL=0 to drop that memory (and the speed-up).
 */
#ifndef SWARMIK_ABC_INCREMENTAL
#define SWARMIK_ABC_INCREMENTAL 1
#endif
#if SWARMIK_ABC_INCREMENTAL
#define SWARMIK_ABC_CACHE SWARMIK_INC_CACHE(SWARMIK_MAX_DIM)
#else
#define SWARMIK_ABC_CACHE 1
#endif

/* Most food sources: half the largest colony. */
#define SWARMIK_ABC_MAX_FOODS (SWARMIK_MAX_POP / 2)

typedef enum swarmik_abc_selection {
    SWARMIK_ABC_SELECT_KARABOGA = 0, /* 0.9 fit/max fit + 0.1, cyclic scan */
    SWARMIK_ABC_SELECT_ROULETTE = 1  /* the paper's Eq. 10, fit/sum fit */
} swarmik_abc_selection;

typedef enum swarmik_abc_variant {
    SWARMIK_ABC_STANDARD = 0, /* Karaboga's ABC (default, the paper's) */
    SWARMIK_ABC_GBEST = 1     /* Zhu & Kwong's gbest-guided ABC */
} swarmik_abc_variant;

typedef struct swarmik_abc_config {
    int colony;            /* NP, even, 4..SWARMIK_MAX_POP; default 100 (the paper) */
    long max_cycles;       /* default 500 (the paper); at most SWARMIK_MAX_ITERATIONS */
    long limit;            /* abandonment limit; 0 = (NP/2) * D (default) */
    swarmik_real tol;      /* stop when best f <= tol; 0 = never (default) */
    long max_evaluations;  /* 0 = no budget (default); else stop when spent */
    swarmik_abc_selection selection;
    swarmik_abc_variant variant;
    swarmik_real gbest_c;  /* psi range of the gbest variant; default 1.5 */
    int incremental;       /* 1 (default): use the problem's incremental hook when it
                              has one (same results, fewer sin/cos); 0: always the full one */
    const swarmik_real *start; /* NULL (default), or dim values within the bounds: food
                                  source 0 starts there (a warm start; read at init only) */
} swarmik_abc_config;

/*
 * Solver state, caller-owned.  Size: about
 * SWARMIK_ABC_MAX_FOODS * (6 * SWARMIK_MAX_DIM + 6) reals with the
 * incremental cache (SWARMIK_ABC_MAX_FOODS * (SWARMIK_MAX_DIM + 3) without):
 * 249 KiB (46 KiB) in double with the default limits, 10 KiB in float for
 * -DSWARMIK_MAX_DIM=7 -DSWARMIK_MAX_JOINTS=7 -DSWARMIK_MAX_POP=100.  sizeof
 * tells exactly.
 */
typedef struct swarmik_abc {
    swarmik_abc_config cfg;
    swarmik_problem problem;
    swarmik_hooks hooks;
    swarmik_rng rng;
    int foods;                   /* NP/2 */
    long limit;                  /* resolved abandonment limit */
    double t0;                   /* clock at init */
    swarmik_real x[SWARMIK_ABC_MAX_FOODS][SWARMIK_MAX_DIM];
    swarmik_real f[SWARMIK_ABC_MAX_FOODS];
    swarmik_real fit[SWARMIK_ABC_MAX_FOODS];
    long trial[SWARMIK_ABC_MAX_FOODS];
    const swarmik_incremental *inc;               /* NULL: full evaluations */
    swarmik_real cache[SWARMIK_ABC_MAX_FOODS][SWARMIK_ABC_CACHE];
    swarmik_real scratch[SWARMIK_ABC_CACHE];      /* the candidate's cache changes */
    swarmik_result result;
} swarmik_abc;

/* The paper's settings: NP 100, 500 cycles, limit (NP/2)*D, no early stop. */
void swarmik_abc_config_default(swarmik_abc_config *cfg);

/*
 * Check a configuration: SWARMIK_OK, SWARMIK_EINVAL (odd or small colony,
 * negative cycles, ...) or SWARMIK_ETOOBIG (beyond a SWARMIK_MAX_* limit);
 * with fault non-NULL, the offending field and its rule.  The one place of
 * the colony rule: even, 4..SWARMIK_MAX_POP.
 */
swarmik_status swarmik_abc_config_check(const swarmik_abc_config *cfg, swarmik_config_fault *fault);

/*
 * Place the initial food sources (Eq. 7) and evaluate them.  The problem is
 * copied (its bounds and context are kept by pointer); hooks may be NULL.
 */
swarmik_status swarmik_abc_init(swarmik_abc *abc, const swarmik_abc_config *cfg,
                                const swarmik_problem *problem, uint64_t seed,
                                const swarmik_hooks *hooks);

/* One cycle.  SWARMIK_OK: more to do; SWARMIK_DONE: finished (see result.stop). */
swarmik_status swarmik_abc_step(swarmik_abc *abc);

/* Cycles until done; returns SWARMIK_DONE, or an error for an uninitialised state. */
swarmik_status swarmik_abc_run(swarmik_abc *abc);

/* The answer so far (abc->result); NULL for a NULL state. */
const swarmik_result *swarmik_abc_result(const swarmik_abc *abc);

#ifdef __cplusplus
}
#endif

#endif /* SWARMIK_ABC_H */
