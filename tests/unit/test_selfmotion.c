/*
 * test_selfmotion.c - the self-motion tracer and farthest-point sampling (selfmotion.h).
 *
 * The tracer on the paper's 7-joint arm and a position target (a 4-D family): every sample
 * reaches the target by fk_frames (a path apart from the solvers' FK), lies within the
 * limits and half a step from every other.  Farthest-point sampling on points set by hand
 * on a line (joint 1 at 0, 0.1, ..., 1 rad): from 0 it picks 1, then 0.5, as worked out here.
 */
#include <math.h>
#include "suites.h"

static swarmik_selfmotion fam; /* large: static */

static void paper_ik(swarmik_robot *robot, swarmik_ik *ik)
{
    swarmik_problem p;
    swarmik_real t[3];
    swarmik_robot_paper(robot);
    paper_target(t);
    ck_assert_int_eq(swarmik_ik_init(ik, robot, t, &p), SWARMIK_OK);
}

START_TEST(test_config)
{
    swarmik_selfmotion_config cfg;
    swarmik_config_fault fault;
    swarmik_selfmotion_config_default(&cfg);
    ck_assert_int_eq(swarmik_selfmotion_config_check(&cfg, &fault), SWARMIK_OK);
    cfg.step = 0;
    ck_assert_int_eq(swarmik_selfmotion_config_check(&cfg, &fault), SWARMIK_EINVAL);
    ck_assert_str_eq(fault.field, "step");
    swarmik_selfmotion_config_default(&cfg);
    cfg.max_samples = SWARMIK_SELFMOTION_SAMPLES + 1;
    ck_assert_int_eq(swarmik_selfmotion_config_check(&cfg, &fault), SWARMIK_EINVAL);
    ck_assert_str_eq(fault.field, "max_samples");
    swarmik_selfmotion_config_default(&cfg);
    cfg.tol_rot = (swarmik_real)NAN;
    ck_assert_int_eq(swarmik_selfmotion_config_check(&cfg, &fault), SWARMIK_EINVAL);
    ck_assert_str_eq(fault.field, "tol_rot");
    ck_assert_int_eq(swarmik_selfmotion_config_check(NULL, NULL), SWARMIK_EINVAL);
    ck_assert_int_eq(swarmik_selfmotion_init(&fam, NULL, &cfg), SWARMIK_EINVAL);
    ck_assert_int_eq(swarmik_selfmotion_step(&fam), SWARMIK_EINVAL);
    ck_assert_int_eq(swarmik_selfmotion_count(&fam), 0);
}
END_TEST

START_TEST(test_trace_position)
{
    swarmik_robot robot;
    swarmik_ik ik;
    swarmik_selfmotion_config cfg;
    swarmik_real q[7];
    int j, k, i, steps;
    paper_ik(&robot, &ik);
    for (j = 0; j < 7; j++)
        q[j] = (swarmik_real)((j == 0 || j == 2 || j == 4) ? 45 * 3.14159265358979323846 / 180 : 0);
    swarmik_selfmotion_config_default(&cfg);
#ifdef SWARMIK_REAL_FLOAT
    cfg.tol = SWARMIK_R(1e-5);
#else
    cfg.tol = SWARMIK_R(1e-9);
#endif
    cfg.max_samples = 60;
    ck_assert_int_eq(swarmik_selfmotion_init(&fam, &ik, &cfg), SWARMIK_OK);
    ck_assert_int_eq(swarmik_selfmotion_step(&fam), SWARMIK_DONE); /* no piece yet */
    ck_assert_int_eq(swarmik_selfmotion_add(&fam, q), 1);
    ck_assert_int_eq(swarmik_selfmotion_add(&fam, q), 0); /* its piece is known */
    for (steps = 0; steps < 10000 && swarmik_selfmotion_step(&fam) == SWARMIK_OK; steps++)
        ;
    ck_assert_int_lt(steps, 10000);
    ck_assert_int_eq(swarmik_selfmotion_count(&fam), 60); /* a 4-D family: the bound ends it */
    for (k = 0; k < swarmik_selfmotion_count(&fam); k++) {
        const swarmik_real *s = swarmik_selfmotion_sample(&fam, k);
        swarmik_real t[3];
        paper_target(t);
        ck_assert_double_le(frame_error(&robot, s, t), (double)cfg.tol * 1.01);
        for (j = 0; j < 7; j++) {
            ck_assert(s[j] >= robot.joint[j].qmin && s[j] <= robot.joint[j].qmax);
        }
        for (i = 0; i < k; i++) /* the samples half a step apart (step_wide: a 4-D family) */
            ck_assert(swarmik_selfmotion_distance(&fam, s, swarmik_selfmotion_sample(&fam, i), 0) >
                      cfg.step_wide / 2);
    }
    ck_assert_ptr_null(swarmik_selfmotion_sample(&fam, 60));
}
END_TEST

START_TEST(test_spread_line)
{
    swarmik_robot robot;
    swarmik_ik ik;
    swarmik_selfmotion_config cfg;
    swarmik_real q[7] = {0}, first[7] = {0};
    int chosen[4], k;
    paper_ik(&robot, &ik);
    swarmik_selfmotion_config_default(&cfg);
    cfg.step = SWARMIK_R(0.1);
    ck_assert_int_eq(swarmik_selfmotion_init(&fam, &ik, &cfg), SWARMIK_OK);
    for (k = 0; k <= 10; k++) { /* pieces of one sample each, 0.1 rad apart on joint 1 */
        q[0] = (swarmik_real)(0.1 * k);
        ck_assert_int_eq(swarmik_selfmotion_add(&fam, q), 1);
    }
    ck_assert_int_eq(swarmik_selfmotion_count(&fam), 11);
    ck_assert_int_eq(swarmik_selfmotion_spread(&fam, first, 3, SWARMIK_R(0.05), 1, chosen), 2);
    ck_assert_int_eq(chosen[0], 10); /* 1 rad, the farthest from 0 */
    ck_assert_int_eq(chosen[1], 5);  /* 0.5, the farthest from both */
    /* least 0.6: after 1 rad nothing is 0.6 from both */
    ck_assert_int_eq(swarmik_selfmotion_spread(&fam, first, 4, SWARMIK_R(0.6), 1, chosen), 1);
    ck_assert_int_eq(swarmik_selfmotion_spread(&fam, first, 1, 0, 1, chosen), 0);
    ck_assert_double_eq_tol(swarmik_selfmotion_distance(&fam, swarmik_selfmotion_sample(&fam, 10),
                                                        first, 0), 1.0, TOL_POS * 10);
}
END_TEST

Suite *selfmotion_suite(void)
{
    Suite *s = suite_create("selfmotion");
    TCase *tc = tcase_create("core");
    tcase_set_timeout(tc, 60);
    tcase_add_test(tc, test_config);
    tcase_add_test(tc, test_trace_position);
    tcase_add_test(tc, test_spread_line);
    suite_add_tcase(s, tc);
    return s;
}
