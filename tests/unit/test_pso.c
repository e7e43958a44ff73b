/* test_pso.c - the PSO solver: limits, determinism, convergence, the paper's target. */
#include <math.h>
#include <string.h>
#include <stdlib.h>
#include "suites.h"

static swarmik_pso pso, pso2; /* 240 KiB each in double: static */

START_TEST(defaults)
{
    swarmik_pso_config c;
    swarmik_pso_config_default(&c);
    ck_assert_int_eq(c.particles, 300);
    ck_assert_int_eq(c.max_iterations, 500);
    ck_assert_int_eq(c.variant, SWARMIK_PSO_CONSTRICTION);
    ck_near(c.chi, 0.7298, 1e-6);
    ck_near(c.c1, 1.49618, 1e-6);
    ck_near(c.c2, 1.49618, 1e-6);
    ck_assert_int_eq(swarmik_pso_config_check(&c, NULL), SWARMIK_OK);
    swarmik_pso_config_inertia(&c);
    ck_assert_int_eq(c.variant, SWARMIK_PSO_INERTIA);
    ck_near(c.c1, 2, 0);
    ck_near(c.w_start, 0.9, 1e-6);
    ck_near(c.w_end, 0.4, 1e-6);
    ck_assert_int_eq(swarmik_pso_config_check(&c, NULL), SWARMIK_OK);
}
END_TEST

START_TEST(rejects_bad_config)
{
    swarmik_pso_config c;
    swarmik_real lo[2], hi[2];
    swarmik_problem p;
    sphere_problem(&p, lo, hi, 2, 1);
    swarmik_pso_config_default(&c);
    c.particles = 1;
    ck_assert_int_eq(swarmik_pso_init(&pso, &c, &p, 1, NULL), SWARMIK_EINVAL);
    ck_assert_int_eq(swarmik_pso_step(&pso), SWARMIK_EINVAL);
    ck_assert_int_eq(swarmik_pso_run(&pso), SWARMIK_EINVAL);
    c.particles = SWARMIK_MAX_POP + 1;
    ck_assert_int_eq(swarmik_pso_config_check(&c, NULL), SWARMIK_ETOOBIG);
    c.particles = 10;
    c.vmax_frac = 0;
    ck_assert_int_eq(swarmik_pso_config_check(&c, NULL), SWARMIK_EINVAL);
    c.vmax_frac = SWARMIK_R(0.5);
    c.c1 = (swarmik_real)NAN;
    ck_assert_int_eq(swarmik_pso_config_check(&c, NULL), SWARMIK_EINVAL);
    c.c1 = 1;
    c.max_iterations = -1;
    ck_assert_int_eq(swarmik_pso_config_check(&c, NULL), SWARMIK_EINVAL);
    c.max_iterations = 10;
    c.variant = (swarmik_pso_variant)9;
    ck_assert_int_eq(swarmik_pso_config_check(&c, NULL), SWARMIK_EINVAL);
    ck_assert_int_eq(swarmik_pso_config_check(NULL, NULL), SWARMIK_EINVAL);
    swarmik_pso_config_default(&c);
    lo[0] = 2;
    ck_assert_int_eq(swarmik_pso_init(&pso, &c, &p, 1, NULL), SWARMIK_EBOUNDS);
    ck_assert_int_eq(swarmik_pso_init(NULL, &c, &p, 1, NULL), SWARMIK_EINVAL);
}
END_TEST

START_TEST(never_leaves_limits)
{
    swarmik_pso_config c;
    swarmik_real lo[5] = {-1, 0, 2, -3, SWARMIK_R(0.5)}, hi[5] = {1, 0, 3, -2, SWARMIK_R(0.6)};
    swarmik_problem p = {swarmik_sphere, NULL, 5, lo, hi, NULL, NULL, NULL, NULL};
    int variant;
    for (variant = 0; variant < 2; variant++) {
        long it;
        int i;
        swarmik_pso_config_default(&c);
        if (variant)
            swarmik_pso_config_inertia(&c);
        c.particles = 30;
        c.max_iterations = 200;
        c.vmax_frac = 2; /* large steps: the walls must hold */
        ck_assert_int_eq(swarmik_pso_init(&pso, &c, &p, 21u + (uint64_t)variant, NULL), SWARMIK_OK);
        for (it = 0; it < 200; it++) {
            swarmik_status st = swarmik_pso_step(&pso);
            ck_assert(st == SWARMIK_OK || (st == SWARMIK_DONE && it == 199));
            for (i = 0; i < c.particles; i++) {
                swarmik_real xi[5], pi[5]; /* the swarm is kept as structure of arrays */
                int j;
                for (j = 0; j < 5; j++) {
                    xi[j] = pso.x[j][i];
                    pi[j] = pso.p[j][i];
                }
                ck_assert(inside_box(&p, xi));
                ck_assert(inside_box(&p, pi));
            }
        }
        ck_assert_int_eq(swarmik_pso_step(&pso), SWARMIK_DONE);
        ck_near(pso.result.f, 4 + 4 + 0.25, 1e-3);
    }
}
END_TEST

START_TEST(same_seed_same_bits)
{
    swarmik_pso_config c;
    swarmik_robot r;
    swarmik_ik ik;
    swarmik_problem p;
    swarmik_real t[3];
    swarmik_robot_paper(&r);
    paper_target(t);
    ck_assert_int_eq(swarmik_ik_init(&ik, &r, t, &p), SWARMIK_OK);
    swarmik_pso_config_default(&c);
    c.max_iterations = 50;
    ck_assert_int_eq(swarmik_pso_init(&pso, &c, &p, 42u, NULL), SWARMIK_OK);
    ck_assert_int_eq(swarmik_pso_init(&pso2, &c, &p, 42u, NULL), SWARMIK_OK);
    ck_assert_int_eq(swarmik_pso_run(&pso), SWARMIK_DONE);
    ck_assert_int_eq(swarmik_pso_run(&pso2), SWARMIK_DONE);
    ck_assert(memcmp(&pso.result, &pso2.result, sizeof pso.result) == 0);
    ck_assert(memcmp(pso.x, pso2.x, sizeof pso.x) == 0);
    ck_assert_int_eq(swarmik_pso_init(&pso2, &c, &p, 43u, NULL), SWARMIK_OK);
    ck_assert_int_eq(swarmik_pso_run(&pso2), SWARMIK_DONE);
    ck_assert(memcmp(pso.result.x, pso2.result.x, sizeof pso.result.x) != 0);
}
END_TEST

START_TEST(converges_on_sphere)
{
    swarmik_pso_config c;
    swarmik_real lo[10], hi[10];
    swarmik_problem p;
    int variant;
    sphere_problem(&p, lo, hi, 10, 100);
    for (variant = 0; variant < 2; variant++) {
        swarmik_pso_config_default(&c);
        if (variant)
            swarmik_pso_config_inertia(&c);
        c.particles = 40;
        c.max_iterations = 1000;
        ck_assert_int_eq(swarmik_pso_init(&pso, &c, &p, 1u, NULL), SWARMIK_OK);
        ck_assert_int_eq(swarmik_pso_run(&pso), SWARMIK_DONE);
        ck_assert_int_eq(pso.result.evaluations, 40 * 1001);
#ifdef SWARMIK_REAL_FLOAT
        ck_assert_msg(pso.result.f < 1e-3, "variant %d: f = %g", variant, (double)pso.result.f);
#else
        ck_assert_msg(pso.result.f < 1e-6, "variant %d: f = %g", variant, (double)pso.result.f);
#endif
    }
}
END_TEST

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* The paper reports 3.71e-3 m for PSO (300 particles, 500 iterations). */
START_TEST(solves_paper_target)
{
    swarmik_pso_config c;
    swarmik_robot r;
    swarmik_ik ik;
    swarmik_problem p;
    swarmik_real t[3], reach[3];
    double err[5];
    int s;
    swarmik_robot_paper(&r);
    paper_target(t);
    ck_assert_int_eq(swarmik_ik_init(&ik, &r, t, &p), SWARMIK_OK);
    swarmik_pso_config_default(&c);
    for (s = 0; s < 5; s++) {
        ck_assert_int_eq(swarmik_pso_init(&pso, &c, &p, (uint64_t)s + 1u, NULL), SWARMIK_OK);
        ck_assert_int_eq(swarmik_pso_run(&pso), SWARMIK_DONE);
        ck_assert(swarmik_robot_within_limits(&r, pso.result.x));
        swarmik_fk_position(&r, pso.result.x, reach);
        err[s] = (double)swarmik_distance(reach, t);
        ck_near(err[s], pso.result.f, TOL_POS);
        ck_assert_int_eq(pso.result.evaluations, 300 * 501);
    }
    qsort(err, 5, sizeof err[0], cmp_double);
    ck_assert_msg(err[2] <= 3.71e-3, "median error %g m", err[2]);
}
END_TEST

START_TEST(tolerance_budget_trace)
{
    swarmik_pso_config c;
    swarmik_real lo[3], hi[3];
    swarmik_problem p;
    swarmik_hooks h = {NULL, NULL, trace_check, NULL};
    struct trace_log log = {0, -1, HUGE_VAL, 0, 1};
    double clock_now = 0;
    sphere_problem(&p, lo, hi, 3, 5);
    h.trace_ctx = &log;
    h.clock = fake_clock;
    h.clock_ctx = &clock_now;
    swarmik_pso_config_default(&c);
    c.particles = 20;
    c.max_iterations = 100000;
    c.tol = SWARMIK_R(1e-4);
    ck_assert_int_eq(swarmik_pso_init(&pso, &c, &p, 9u, &h), SWARMIK_OK);
    ck_assert_int_eq(swarmik_pso_run(&pso), SWARMIK_DONE);
    ck_assert_int_eq(pso.result.stop, SWARMIK_STOP_TOLERANCE);
    ck_assert(pso.result.f <= c.tol);
    ck_assert_int_eq(log.calls, pso.result.iterations + 1);
    ck_assert_int_eq(log.monotone, 1);
    ck_assert(pso.result.solution_time_s > 0);
    ck_assert(pso.result.solution_time_s <= pso.result.compute_time_s);
    c.tol = 0;
    c.max_evaluations = 500;
    ck_assert_int_eq(swarmik_pso_init(&pso, &c, &p, 9u, NULL), SWARMIK_OK);
    ck_assert_int_eq(swarmik_pso_run(&pso), SWARMIK_DONE);
    ck_assert_int_eq(pso.result.stop, SWARMIK_STOP_EVALUATIONS);
    ck_assert_int_eq(pso.result.evaluations, 500);
}
END_TEST

Suite *pso_suite(void)
{
    Suite *s = suite_create("pso");
    TCase *tc = tcase_create("pso");
    tcase_add_test(tc, defaults);
    tcase_add_test(tc, rejects_bad_config);
    tcase_add_test(tc, never_leaves_limits);
    tcase_add_test(tc, same_seed_same_bits);
    tcase_add_test(tc, converges_on_sphere);
    tcase_add_test(tc, solves_paper_target);
    tcase_add_test(tc, tolerance_budget_trace);
    suite_add_tcase(s, tc);
    return s;
}
