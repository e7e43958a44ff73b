/*
 * swarmik/pso.h - Particle Swarm Optimization, global-best topology.
 *
 * Velocity and position updates of Eq. 11-12, per dimension d:
 *   constriction (default, Clerc & Kennedy 2002):
 *     v = chi (v + c1 r1 (p_d - x_d) + c2 r2 (g_d - x_d)),  chi 0.7298, c1 = c2 = 1.49618
 *   inertia weight (Shi & Eberhart 1998):
 *     v = w v + c1 r1 (p_d - x_d) + c2 r2 (g_d - x_d),  w 0.9 -> 0.4 linearly, c1 = c2 = 2
 * then |v| <= vmax_frac (hi - lo) and x = x + v, clamped to [lo, hi] with
 * the velocity of a clamped coordinate zeroed (an absorbing wall).
 *
 * Usage as for ABC: config_default, init, step (one iteration) or run.
 */
#ifndef SWARMIK_PSO_H
#define SWARMIK_PSO_H

#include "swarmik/rng.h"
#include "swarmik/result.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum swarmik_pso_variant {
    SWARMIK_PSO_CONSTRICTION = 0,
    SWARMIK_PSO_INERTIA = 1
} swarmik_pso_variant;

typedef struct swarmik_pso_config {
    int particles;         /* 2..SWARMIK_MAX_POP; default 300 (the paper) */
    long max_iterations;   /* default 500 (the paper) */
    swarmik_pso_variant variant;
    swarmik_real chi;      /* constriction factor, default 0.7298 */
    swarmik_real c1, c2;   /* default 1.49618 (constriction) */
    swarmik_real w_start, w_end; /* inertia variant: 0.9 -> 0.4 */
    swarmik_real vmax_frac;/* velocity clamp as a share of the range, default 0.5 */
    swarmik_real tol;      /* stop when best f <= tol; 0 = never (default) */
    long max_evaluations;  /* 0 = no budget (default) */
    const swarmik_real *start; /* NULL (default), or dim values within the bounds: particle
                                  0 starts there (a warm start; read at init only) */
} swarmik_pso_config;

/*
 * Particles moved ahead of their evaluation at a time (pso.c): the
 * iteration goes block by block, the block's random numbers drawn at once
 * and, for a problem with a batch hook, its particles moved side by side
 * and evaluated together.
 */
#define SWARMIK_PSO_BLOCK 32
/* SWARMIK_MAX_POP rounded up to whole blocks: the last block's moves run
 * over all its lanes (the ones past the swarm are zeros, never used). */
#define SWARMIK_PSO_POP_PAD \
    ((SWARMIK_MAX_POP + SWARMIK_PSO_BLOCK - 1) / SWARMIK_PSO_BLOCK * SWARMIK_PSO_BLOCK)

/*
 * Solver state, caller-owned.  Size: about 3 * SWARMIK_PSO_POP_PAD *
 * SWARMIK_MAX_DIM + 4 * SWARMIK_PSO_BLOCK * SWARMIK_MAX_DIM reals (272 KiB in
 * double with the defaults; 32 KiB in float for -DSWARMIK_MAX_DIM=7
 * -DSWARMIK_MAX_POP=300).  sizeof tells exactly.  The swarm is kept as
 * structure of arrays, coordinate j of particle i at x[j][i], so that the
 * moves of a block are loops over particles that the compiler vectorises.
 */
typedef struct swarmik_pso {
    swarmik_pso_config cfg;
    swarmik_problem problem;
    swarmik_hooks hooks;
    swarmik_rng rng;
    double t0;
    swarmik_real vmax[SWARMIK_MAX_DIM];
    swarmik_real x[SWARMIK_MAX_DIM][SWARMIK_PSO_POP_PAD];
    swarmik_real v[SWARMIK_MAX_DIM][SWARMIK_PSO_POP_PAD];
    swarmik_real p[SWARMIK_MAX_DIM][SWARMIK_PSO_POP_PAD]; /* personal bests */
    swarmik_real pf[SWARMIK_PSO_POP_PAD];                 /* their values */
    swarmik_result result;                                /* x is the global best */
    /* one block (pso.c): its draws r1, r2, its moved particles, their values */
    swarmik_real draws[2][SWARMIK_MAX_DIM][SWARMIK_PSO_BLOCK];
    swarmik_real xn[SWARMIK_MAX_DIM][SWARMIK_PSO_BLOCK];
    swarmik_real vn[SWARMIK_MAX_DIM][SWARMIK_PSO_BLOCK];
    swarmik_real fn[SWARMIK_PSO_BLOCK];
    swarmik_real row[SWARMIK_MAX_DIM]; /* one particle's coordinates side by side */
} swarmik_pso;

/* Constriction PSO with the paper's 300 particles and 500 iterations. */
void swarmik_pso_config_default(swarmik_pso_config *cfg);

/* Switch cfg to the inertia-weight variant with its classic constants. */
void swarmik_pso_config_inertia(swarmik_pso_config *cfg);

/* As swarmik_abc_config_check: SWARMIK_OK, SWARMIK_EINVAL or SWARMIK_ETOOBIG, and the field. */
swarmik_status swarmik_pso_config_check(const swarmik_pso_config *cfg, swarmik_config_fault *fault);

swarmik_status swarmik_pso_init(swarmik_pso *pso, const swarmik_pso_config *cfg,
                                const swarmik_problem *problem, uint64_t seed,
                                const swarmik_hooks *hooks);

/* One iteration: SWARMIK_OK, or SWARMIK_DONE when finished. */
swarmik_status swarmik_pso_step(swarmik_pso *pso);

swarmik_status swarmik_pso_run(swarmik_pso *pso);

/* The answer so far (pso->result); NULL for a NULL state. */
const swarmik_result *swarmik_pso_result(const swarmik_pso *pso);

#ifdef __cplusplus
}
#endif

#endif /* SWARMIK_PSO_H */
