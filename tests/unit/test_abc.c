/* test_abc.c - the ABC solver: limits, determinism, convergence, the paper's target. */
#include <math.h>
#include <string.h>
#include <stdlib.h>
#include "suites.h"

static swarmik_abc abc, abc2; /* 48 KiB each: static, as firmware would */

START_TEST(defaults_are_the_papers)
{
    swarmik_abc_config c;
    swarmik_abc_config_default(&c);
    ck_assert_int_eq(c.colony, 100);
    ck_assert_int_eq(c.max_cycles, 500);
    ck_assert_int_eq(c.limit, 0);
    ck_assert(c.tol == 0);
    ck_assert_int_eq(c.selection, SWARMIK_ABC_SELECT_KARABOGA);
    ck_assert_int_eq(c.variant, SWARMIK_ABC_STANDARD);
    ck_assert_int_eq(swarmik_abc_config_check(&c, NULL), SWARMIK_OK);
}
END_TEST

START_TEST(rejects_bad_config)
{
    swarmik_abc_config c;
    swarmik_real lo[2], hi[2];
    swarmik_problem p;
    sphere_problem(&p, lo, hi, 2, 1);
    swarmik_abc_config_default(&c);
    c.colony = 7;
    ck_assert_int_eq(swarmik_abc_init(&abc, &c, &p, 1, NULL), SWARMIK_EINVAL);
    ck_assert_int_eq(swarmik_abc_step(&abc), SWARMIK_EINVAL); /* not initialised */
    ck_assert_int_eq(swarmik_abc_run(&abc), SWARMIK_EINVAL);
    c.colony = 2;
    ck_assert_int_eq(swarmik_abc_config_check(&c, NULL), SWARMIK_EINVAL);
    c.colony = SWARMIK_MAX_POP + 2;
    ck_assert_int_eq(swarmik_abc_config_check(&c, NULL), SWARMIK_ETOOBIG);
    c.colony = 10;
    c.max_cycles = SWARMIK_MAX_ITERATIONS + 1;
    ck_assert_int_eq(swarmik_abc_config_check(&c, NULL), SWARMIK_ETOOBIG);
    c.max_cycles = 10;
    c.tol = (swarmik_real)NAN;
    ck_assert_int_eq(swarmik_abc_config_check(&c, NULL), SWARMIK_EINVAL);
    c.tol = -1;
    ck_assert_int_eq(swarmik_abc_config_check(&c, NULL), SWARMIK_EINVAL);
    c.tol = 0;
    c.selection = (swarmik_abc_selection)5;
    ck_assert_int_eq(swarmik_abc_config_check(&c, NULL), SWARMIK_EINVAL);
    ck_assert_int_eq(swarmik_abc_config_check(NULL, NULL), SWARMIK_EINVAL);
    swarmik_abc_config_default(&c);
    p.dim = SWARMIK_MAX_DIM + 1;
    ck_assert_int_eq(swarmik_abc_init(&abc, &c, &p, 1, NULL), SWARMIK_ETOOBIG);
    ck_assert_int_eq(swarmik_abc_init(NULL, &c, &p, 1, NULL), SWARMIK_EINVAL);
}
END_TEST

/* Every food source inside the bounds after every cycle, for both selections
 * and both variants, on a problem whose optimum sits outside the box. */
START_TEST(never_leaves_limits)
{
    swarmik_abc_config c;
    swarmik_real lo[5] = {-1, 0, 2, -3, SWARMIK_R(0.5)}, hi[5] = {1, 0, 3, -2, SWARMIK_R(0.6)};
    swarmik_problem p = {swarmik_sphere, NULL, 5, lo, hi, NULL, NULL, NULL, NULL};
    int mode;
    for (mode = 0; mode < 4; mode++) {
        long cyc;
        int i;
        swarmik_abc_config_default(&c);
        c.colony = 20;
        c.max_cycles = 200;
        c.limit = 5; /* many scouts */
        c.selection = (mode & 1) ? SWARMIK_ABC_SELECT_ROULETTE : SWARMIK_ABC_SELECT_KARABOGA;
        c.variant = (mode & 2) ? SWARMIK_ABC_GBEST : SWARMIK_ABC_STANDARD;
        ck_assert_int_eq(swarmik_abc_init(&abc, &c, &p, 11u + (uint64_t)mode, NULL), SWARMIK_OK);
        for (cyc = 0; cyc < 200; cyc++) {
            swarmik_status st = swarmik_abc_step(&abc);
            ck_assert(st == SWARMIK_OK || (st == SWARMIK_DONE && cyc == 199));
            for (i = 0; i < abc.foods; i++)
                ck_assert(inside_box(&p, abc.x[i]));
            ck_assert(inside_box(&p, abc.result.x));
        }
        ck_assert_int_eq(swarmik_abc_step(&abc), SWARMIK_DONE);
        ck_assert_int_eq(abc.result.stop, SWARMIK_STOP_ITERATIONS);
        /* the optimum of the box: the corner nearest 0 */
        ck_near(abc.result.f, 0 + 0 + 4 + 4 + 0.25, 1e-3);
    }
}
END_TEST

START_TEST(same_seed_same_bits)
{
    swarmik_abc_config c;
    swarmik_robot r;
    swarmik_ik ik;
    swarmik_problem p;
    swarmik_real t[3];
    swarmik_robot_paper(&r);
    paper_target(t);
    ck_assert_int_eq(swarmik_ik_init(&ik, &r, t, &p), SWARMIK_OK);
    swarmik_abc_config_default(&c);
    c.max_cycles = 100;
    ck_assert_int_eq(swarmik_abc_init(&abc, &c, &p, 42u, NULL), SWARMIK_OK);
    ck_assert_int_eq(swarmik_abc_init(&abc2, &c, &p, 42u, NULL), SWARMIK_OK);
    ck_assert_int_eq(swarmik_abc_run(&abc), SWARMIK_DONE);
    ck_assert_int_eq(swarmik_abc_run(&abc2), SWARMIK_DONE);
    ck_assert(memcmp(&abc.result, &abc2.result, sizeof abc.result) == 0);
    ck_assert(memcmp(abc.x, abc2.x, sizeof abc.x) == 0);
    ck_assert_int_eq(swarmik_abc_init(&abc2, &c, &p, 43u, NULL), SWARMIK_OK);
    ck_assert_int_eq(swarmik_abc_run(&abc2), SWARMIK_DONE);
    ck_assert(memcmp(abc.result.x, abc2.result.x, sizeof abc.result.x) != 0);
}
END_TEST

START_TEST(converges_on_sphere)
{
    swarmik_abc_config c;
    swarmik_real lo[10], hi[10];
    swarmik_problem p;
    sphere_problem(&p, lo, hi, 10, 100);
    swarmik_abc_config_default(&c);
    c.colony = 40;
    c.max_cycles = 2000;
    ck_assert_int_eq(swarmik_abc_init(&abc, &c, &p, 1u, NULL), SWARMIK_OK);
    ck_assert_int_eq(swarmik_abc_run(&abc), SWARMIK_DONE);
    /* from an initial ~3e4 to ~1e-15 in double (fitness 1/(1+f) saturates
     * near machine epsilon); float stalls near its epsilon instead */
#ifdef SWARMIK_REAL_FLOAT
    ck_assert_msg(abc.result.f < 1e-4, "f = %g", (double)abc.result.f);
#else
    ck_assert_msg(abc.result.f < 1e-10, "f = %g", (double)abc.result.f);
#endif
}
END_TEST

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* The paper reports 4.75e-4 m from one ABC run (NP 100, 500 cycles).  Over
 * seeds our errors spread about 2e-4..1e-3 m (median ~5e-4): the best of
 * seven seeds must match the paper and the median stay within 1e-3 m. */
START_TEST(solves_paper_target)
{
    swarmik_abc_config c;
    swarmik_robot r;
    swarmik_ik ik;
    swarmik_problem p;
    swarmik_real t[3], reach[3];
    double err[7];
    int s;
    swarmik_robot_paper(&r);
    paper_target(t);
    ck_assert_int_eq(swarmik_ik_init(&ik, &r, t, &p), SWARMIK_OK);
    swarmik_abc_config_default(&c);
    for (s = 0; s < 7; s++) {
        ck_assert_int_eq(swarmik_abc_init(&abc, &c, &p, (uint64_t)s + 1u, NULL), SWARMIK_OK);
        ck_assert_int_eq(swarmik_abc_run(&abc), SWARMIK_DONE);
        ck_assert(swarmik_robot_within_limits(&r, abc.result.x));
        swarmik_fk_position(&r, abc.result.x, reach);
        err[s] = (double)swarmik_distance(reach, t);
        ck_near(err[s], abc.result.f, TOL_POS); /* the reported error is the real one */
        ck_assert_int_eq(abc.result.iterations, 500);
        ck_assert_int_le(abc.result.best_iteration, 500);
        /* 50 initial sources, 100 moves a cycle, at most one scout a cycle */
        ck_assert_int_ge(abc.result.evaluations, 50 + 500 * 100);
        ck_assert_int_le(abc.result.evaluations, 50 + 500 * 101);
    }
    qsort(err, 7, sizeof err[0], cmp_double);
    ck_assert_msg(err[0] <= 4.75e-4, "best error %g m", err[0]);
    ck_assert_msg(err[3] <= 1e-3, "median error %g m", err[3]);
}
END_TEST

START_TEST(tolerance_budget_trace_clock)
{
    swarmik_abc_config c;
    swarmik_real lo[3], hi[3];
    swarmik_problem p;
    swarmik_hooks h;
    struct trace_log log = {0, -1, HUGE_VAL, 0, 1};
    double clock_now = 0;
    sphere_problem(&p, lo, hi, 3, 5);
    swarmik_abc_config_default(&c);
    c.colony = 20;
    c.max_cycles = 100000;
    c.tol = SWARMIK_R(1e-3);
    h.clock = fake_clock;
    h.clock_ctx = &clock_now;
    h.trace = trace_check;
    h.trace_ctx = &log;
    ck_assert_int_eq(swarmik_abc_init(&abc, &c, &p, 5u, &h), SWARMIK_OK);
    ck_assert_int_eq(swarmik_abc_run(&abc), SWARMIK_DONE);
    ck_assert_int_eq(abc.result.stop, SWARMIK_STOP_TOLERANCE);
    ck_assert(abc.result.f <= c.tol);
    ck_assert_int_lt(abc.result.iterations, 100000);
    ck_assert_int_eq(abc.result.best_iteration, abc.result.iterations);
    ck_assert_int_eq(log.calls, abc.result.iterations + 1); /* init is iteration 0 */
    ck_assert_int_eq(log.monotone, 1);
    /* one fake-clock millisecond per read: the start, the end of init, each iteration */
    ck_near(abc.result.compute_time_s, 0.001 * (double)(abc.result.iterations + 1), 1e-9);
    ck_assert(abc.result.solution_time_s <= abc.result.compute_time_s);

    c.tol = 0;
    c.max_evaluations = 1000;
    ck_assert_int_eq(swarmik_abc_init(&abc, &c, &p, 5u, NULL), SWARMIK_OK);
    ck_assert_int_eq(swarmik_abc_run(&abc), SWARMIK_DONE);
    ck_assert_int_eq(abc.result.stop, SWARMIK_STOP_EVALUATIONS);
    ck_assert_int_ge(abc.result.evaluations, 1000);
    ck_assert_int_le(abc.result.evaluations, 1000 + 21);
    ck_assert(abc.result.solution_time_s < 0 && abc.result.compute_time_s < 0); /* no clock */

    c.max_evaluations = 0;
    log.calls = 0;
    log.last_iteration = -1;
    log.last_f = HUGE_VAL;
    log.stop_after = 7;
    ck_assert_int_eq(swarmik_abc_init(&abc, &c, &p, 5u, &h), SWARMIK_OK);
    ck_assert_int_eq(swarmik_abc_run(&abc), SWARMIK_DONE);
    ck_assert_int_eq(abc.result.stop, SWARMIK_STOP_CALLER);
    ck_assert_int_eq(abc.result.iterations, 7);
}
END_TEST

START_TEST(zero_cycles_is_init_only)
{
    swarmik_abc_config c;
    swarmik_real lo[2], hi[2];
    swarmik_problem p;
    sphere_problem(&p, lo, hi, 2, 1);
    swarmik_abc_config_default(&c);
    c.colony = 10;
    c.max_cycles = 0;
    ck_assert_int_eq(swarmik_abc_init(&abc, &c, &p, 3u, NULL), SWARMIK_OK);
    ck_assert_int_eq(abc.result.stop, SWARMIK_STOP_ITERATIONS);
    ck_assert_int_eq(swarmik_abc_run(&abc), SWARMIK_DONE);
    ck_assert_int_eq(abc.result.evaluations, 5);
    ck_assert_int_eq(abc.result.iterations, 0);
}
END_TEST

/* An objective that is NaN everywhere (infinitely bad after swarmik_problem_eval). */
static swarmik_real nowhere_objective(void *ctx, const swarmik_real x[], int dim)
{
    (void)ctx;
    (void)x;
    (void)dim;
    return (swarmik_real)NAN;
}

/* With every fitness 0 the onlookers must still each make a move (no 0/0
 * probabilities), under both selection rules, and the best stays in bounds. */
START_TEST(all_sources_infinitely_bad)
{
    swarmik_abc_config c;
    swarmik_real lo[3] = {-1, -1, -1}, hi[3] = {1, 1, 1};
    swarmik_problem p = {nowhere_objective, NULL, 3, lo, hi, NULL, NULL, NULL, NULL};
    int sel;
    for (sel = 0; sel < 2; sel++) {
        swarmik_abc_config_default(&c);
        c.colony = 10;
        c.max_cycles = 20;
        c.selection = sel ? SWARMIK_ABC_SELECT_ROULETTE : SWARMIK_ABC_SELECT_KARABOGA;
        ck_assert_int_eq(swarmik_abc_init(&abc, &c, &p, 7u, NULL), SWARMIK_OK);
        ck_assert_int_eq(swarmik_abc_run(&abc), SWARMIK_DONE);
        /* 5 initial sources, then 5 employed and 5 onlooker moves a cycle, <= 1 scout */
        ck_assert_int_ge(abc.result.evaluations, 5 + 20 * 10);
        ck_assert_int_le(abc.result.evaluations, 5 + 20 * 11);
        ck_assert(inside_box(&p, abc.result.x));
    }
}
END_TEST

Suite *abc_suite(void)
{
    Suite *s = suite_create("abc");
    TCase *tc = tcase_create("abc");
    tcase_add_test(tc, defaults_are_the_papers);
    tcase_add_test(tc, rejects_bad_config);
    tcase_add_test(tc, never_leaves_limits);
    tcase_add_test(tc, same_seed_same_bits);
    tcase_add_test(tc, converges_on_sphere);
    tcase_add_test(tc, solves_paper_target);
    tcase_add_test(tc, tolerance_budget_trace_clock);
    tcase_add_test(tc, zero_cycles_is_init_only);
    tcase_add_test(tc, all_sources_infinitely_bad);
    suite_add_tcase(s, tc);
    return s;
}
