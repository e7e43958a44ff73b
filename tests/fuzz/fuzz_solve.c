/*
 * fuzz_solve.c - the library API itself, as firmware calls it: a robot, a
 * target and solver settings taken straight from the input bytes (any bit
 * pattern, NaN, infinity and 1e300 included), then ABC, PSO, refinement and
 * the hybrid with small budgets.
 *
 * Properties: a bad robot, target or setting is refused with an error status
 * and never run; an accepted solve ends within its iteration budget, keeps
 * its answer within the joint limits, reports a best value that is the
 * objective at its answer, and never counts down.
 */
#define _POSIX_C_SOURCE 200809L
#include <string.h>
#include "fuzz.h"
#include "swarmik.h"

/* Reads the input a field at a time; past its end, zeros. */
typedef struct bytes {
    const uint8_t *p;
    size_t n;
} bytes;

static void take(bytes *b, void *out, size_t size)
{
    size_t k = size < b->n ? size : b->n;
    memset(out, 0, size);
    memcpy(out, b->p, k);
    b->p += k;
    b->n -= k;
}

static unsigned take_u8(bytes *b)
{
    uint8_t v;
    take(b, &v, 1);
    return v;
}

/* A real: half the time any bit pattern, else a small decimal-ish value. */
static swarmik_real take_real(bytes *b)
{
    swarmik_real v;
    unsigned mode = take_u8(b);
    if (mode & 1u) {
        take(b, &v, sizeof v);
        return v;
    }
    return (swarmik_real)((int)take_u8(b) - 128) / SWARMIK_R(64);
}

static void check_result(const swarmik_robot *robot, const swarmik_problem *problem,
                         const swarmik_result *r, long max_iterations)
{
    swarmik_real f;
    fuzz_check(r->iterations >= 0 && r->iterations <= max_iterations);
    fuzz_check(r->best_iteration >= 0 && r->best_iteration <= r->iterations);
    fuzz_check(r->evaluations >= r->best_evaluation && r->best_evaluation >= 1);
    fuzz_check(swarmik_robot_within_limits(robot, r->x));
    /* The problem's own objective (swarmik_ik_init picks it), NaN mapped as the solvers do. */
    f = swarmik_problem_eval(problem, r->x);
    fuzz_check(r->f == f);
}

static void run_abc(bytes *b, const swarmik_robot *robot, const swarmik_problem *problem)
{
    static swarmik_abc abc;
    swarmik_abc_config c;
    swarmik_status st;
    swarmik_abc_config_default(&c);
    c.colony = (int)(take_u8(b) % 24) - 2;
    c.max_cycles = (long)(take_u8(b) % 12) - 1;
    c.limit = (long)(take_u8(b) % 40) - 1;
    c.selection = (swarmik_abc_selection)(take_u8(b) % 3);
    c.variant = (swarmik_abc_variant)(take_u8(b) % 3);
    c.incremental = (int)(take_u8(b) % 3);
    c.gbest_c = take_real(b);
    c.tol = take_real(b);
    st = swarmik_abc_init(&abc, &c, problem, take_u8(b), NULL);
    if (swarmik_abc_config_check(&c, NULL) != SWARMIK_OK) {
        fuzz_check(st < 0 && swarmik_abc_step(&abc) == SWARMIK_EINVAL);
        return;
    }
    fuzz_check(st == SWARMIK_OK);
    fuzz_check(swarmik_abc_run(&abc) == SWARMIK_DONE && abc.result.stop != SWARMIK_STOP_NONE);
    fuzz_check(swarmik_abc_step(&abc) == SWARMIK_DONE);
    check_result(robot, problem, &abc.result, c.max_cycles);
}

static void run_pso(bytes *b, const swarmik_robot *robot, const swarmik_problem *problem)
{
    static swarmik_pso pso;
    swarmik_pso_config c;
    swarmik_status st;
    swarmik_pso_config_default(&c);
    if (take_u8(b) & 1u)
        swarmik_pso_config_inertia(&c);
    c.particles = (int)(take_u8(b) % 24) - 1;
    c.max_iterations = (long)(take_u8(b) % 12) - 1;
    c.chi = take_real(b);
    c.c1 = take_real(b);
    c.c2 = take_real(b);
    c.w_start = take_real(b);
    c.w_end = take_real(b);
    c.vmax_frac = take_real(b);
    c.tol = take_real(b);
    st = swarmik_pso_init(&pso, &c, problem, take_u8(b), NULL);
    if (swarmik_pso_config_check(&c, NULL) != SWARMIK_OK) {
        fuzz_check(st < 0 && swarmik_pso_step(&pso) == SWARMIK_EINVAL);
        return;
    }
    fuzz_check(st == SWARMIK_OK);
    fuzz_check(swarmik_pso_run(&pso) == SWARMIK_DONE && pso.result.stop != SWARMIK_STOP_NONE);
    check_result(robot, problem, &pso.result, c.max_iterations);
}

static void run_refine(bytes *b, const swarmik_robot *robot, const swarmik_real target[3])
{
    static swarmik_hybrid h;
    static swarmik_ik hik;
    static swarmik_problem hp;
    swarmik_refine_config rc;
    swarmik_refine_result rr;
    swarmik_hybrid_config hc;
    swarmik_real q[SWARMIK_MAX_JOINTS];
    swarmik_status st;
    int i;
    for (i = 0; i < robot->n; i++)
        q[i] = take_real(b);
    swarmik_refine_config_default(&rc);
    rc.max_iterations = (long)(take_u8(b) % 30) - 1;
    if (take_u8(b) & 1u)
        rc.tol = take_real(b);
    st = swarmik_refine(robot, target, q, &rc, &rr);
    if (st == SWARMIK_OK) {
        fuzz_check(rr.iterations >= 0 && rr.iterations <= rc.max_iterations);
        fuzz_check(swarmik_robot_within_limits(robot, q));
    } else {
        fuzz_check(st < 0);
    }
    swarmik_hybrid_config_default(&hc);
    hc.max_attempts = (long)(take_u8(b) % 4);
    hc.max_evaluations = (long)(take_u8(b) % 3) * 500;
    st = swarmik_ik_init(&hik, robot, target, &hp);
    if (st == SWARMIK_OK)
        st = swarmik_hybrid_init(&h, &hc, &hp, take_u8(b), NULL);
    if (st == SWARMIK_OK)
        st = swarmik_hybrid_run(&h);
    if (st == SWARMIK_DONE) {
        fuzz_check(h.result.iterations >= 1 && h.result.iterations <= hc.max_attempts);
        fuzz_check(swarmik_robot_within_limits(robot, h.result.x));
    } else {
        fuzz_check(st < 0);
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static swarmik_robot robot;
    static swarmik_ik ik;
    swarmik_dh table[SWARMIK_MAX_JOINTS];
    swarmik_real target[3];
    swarmik_problem problem;
    bytes b;
    int n, i;
    b.p = data;
    b.n = size;
    n = (int)(take_u8(&b) % (SWARMIK_MAX_JOINTS + 2));
    for (i = 0; i < n && i < SWARMIK_MAX_JOINTS; i++) {
        table[i].a = take_real(&b);
        table[i].alpha = take_real(&b);
        table[i].d = take_real(&b);
        table[i].theta_offset = take_real(&b);
        table[i].qmin = take_real(&b);
        table[i].qmax = take_real(&b);
    }
    if (swarmik_robot_init(&robot, n, table) != SWARMIK_OK) {
        fuzz_check(robot.n == 0);
        return 0;
    }
    fuzz_check(robot.n == n);
    for (i = 0; i < 3; i++)
        target[i] = take_real(&b);
    if (swarmik_ik_init(&ik, &robot, target, &problem) != SWARMIK_OK)
        return 0;
    run_abc(&b, &robot, &problem);
    run_pso(&b, &robot, &problem);
    run_refine(&b, &robot, target);
    return 0;
}
