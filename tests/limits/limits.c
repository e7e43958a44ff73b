/*
 * limits.c - bounded work: a solve too large for the compile-time limits, or
 * one whose work would overflow the library's counters, is refused at init
 * with SWARMIK_ETOOBIG, never started (mk/hardening.mk runs this in make test).
 * The largest accepted settings are accepted: the limits are exact, not loose.
 */
#include <stdio.h>
#include "swarmik.h"

static int failures;

#define EXPECT(cond) \
    do { \
        if (!(cond)) { \
            printf("limits: %s:%d: %s\n", __FILE__, __LINE__, #cond); \
            failures++; \
        } \
    } while (0)

static swarmik_abc abc;
static swarmik_pso pso;
static swarmik_hybrid hybrid;

static void abc_limits(const swarmik_problem *p)
{
    swarmik_abc_config c;
    swarmik_abc_config_default(&c);
    c.colony = SWARMIK_MAX_POP + 2;
    EXPECT(swarmik_abc_init(&abc, &c, p, 1, NULL) == SWARMIK_ETOOBIG);
    EXPECT(swarmik_abc_step(&abc) == SWARMIK_EINVAL); /* a refused state cannot run */
    c.colony = SWARMIK_MAX_POP;
    c.max_cycles = SWARMIK_MAX_ITERATIONS + 1;
    EXPECT(swarmik_abc_init(&abc, &c, p, 1, NULL) == SWARMIK_ETOOBIG);
    c.max_cycles = SWARMIK_MAX_ITERATIONS;
    c.max_evaluations = SWARMIK_MAX_EVALUATIONS + 1;
    EXPECT(swarmik_abc_init(&abc, &c, p, 1, NULL) == SWARMIK_ETOOBIG);
    c.max_evaluations = 0;
    EXPECT(swarmik_abc_init(&abc, &c, p, 1, NULL) == SWARMIK_OK);
    /* That the worst accepted solve still counts in a 32-bit long is a property
     * of the limits alone: config.h refuses to compile any that break it. */
}

static void pso_limits(const swarmik_problem *p)
{
    swarmik_pso_config c;
    swarmik_pso_config_default(&c);
    c.particles = SWARMIK_MAX_POP + 1;
    EXPECT(swarmik_pso_init(&pso, &c, p, 1, NULL) == SWARMIK_ETOOBIG);
    EXPECT(swarmik_pso_step(&pso) == SWARMIK_EINVAL);
    c.particles = SWARMIK_MAX_POP;
    c.max_iterations = SWARMIK_MAX_ITERATIONS + 1;
    EXPECT(swarmik_pso_init(&pso, &c, p, 1, NULL) == SWARMIK_ETOOBIG);
    c.max_iterations = SWARMIK_MAX_ITERATIONS;
    EXPECT(swarmik_pso_init(&pso, &c, p, 1, NULL) == SWARMIK_OK);
}

/* init then run: the init's error, or the run's status. */
static swarmik_status hybrid_solve(const swarmik_hybrid_config *c, const swarmik_problem *p)
{
    swarmik_status st = swarmik_hybrid_init(&hybrid, c, p, 1, NULL);
    return st != SWARMIK_OK ? st : swarmik_hybrid_run(&hybrid);
}

static void hybrid_limits(const swarmik_problem *p, const swarmik_problem *far)
{
    swarmik_hybrid_config c;
    swarmik_hybrid_config_default(&c);
    c.max_attempts = SWARMIK_MAX_ITERATIONS + 1;
    EXPECT(hybrid_solve(&c, p) == SWARMIK_ETOOBIG);
    /* Each attempt within the limits, but all of them together past 2^31 evaluations
     * when no budget in evaluations bounds them (the default has one). */
    c.max_evaluations = 0;
    c.max_attempts = 10000;
    c.swarm.colony = SWARMIK_MAX_POP;
    c.swarm.max_cycles = 10000;
    EXPECT(hybrid_solve(&c, p) == SWARMIK_ETOOBIG);
    /* An evaluation budget bounds the count: then it is accepted, and stops after
     * the attempt that spends it (tol 0 is never met on a target out of reach; on
     * the reachable one an exact 0 can happen, and depends on the compiler). */
    c.max_evaluations = 20000;
    c.swarm.max_cycles = 100;
    c.tol = 0;
    EXPECT(hybrid_solve(&c, far) == SWARMIK_DONE);
    EXPECT(hybrid.result.stop == SWARMIK_STOP_EVALUATIONS);
    EXPECT(hybrid.result.evaluations <= 20000 + (SWARMIK_MAX_POP + 1) * 101L + 62);
    c.refine.max_iterations = -1;
    EXPECT(hybrid_solve(&c, p) == SWARMIK_EINVAL);
}

int main(void)
{
    static swarmik_robot robot;
    static swarmik_ik ik, ik_far;
    swarmik_problem p, far;
    swarmik_real q[SWARMIK_PAPER_JOINTS] = {0}, target[3], out_of_reach[3] = {3, 3, 3};
    swarmik_robot_paper(&robot);
    swarmik_fk_position(&robot, q, target);
    EXPECT(swarmik_ik_init(&ik, &robot, target, &p) == SWARMIK_OK);
    abc_limits(&p);
    pso_limits(&p);
    EXPECT(swarmik_ik_init(&ik_far, &robot, out_of_reach, &far) == SWARMIK_OK);
    hybrid_limits(&p, &far);
    printf("limits (%s): %s\n", SWARMIK_REAL_NAME, failures == 0 ? "all refused or accepted as expected" : "FAILED");
    return failures == 0 ? 0 : 1;
}
