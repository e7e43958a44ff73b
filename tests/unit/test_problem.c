/* test_problem.c - box-bounded problems and the IK objective (Eq. 13). */
#include <math.h>
#include "suites.h"

static swarmik_real nan_objective(void *ctx, const swarmik_real x[], int dim)
{
    (void)ctx;
    (void)x;
    (void)dim;
    return (swarmik_real)NAN;
}

START_TEST(problem_check)
{
    swarmik_real lo[2] = {-1, -1}, hi[2] = {1, 1};
    swarmik_problem p = {swarmik_sphere, NULL, 2, lo, hi, NULL, NULL, NULL, NULL};
    ck_assert_int_eq(swarmik_problem_check(&p), SWARMIK_OK);
    ck_assert_int_eq(swarmik_problem_check(NULL), SWARMIK_EINVAL);
    p.dim = 0;
    ck_assert_int_eq(swarmik_problem_check(&p), SWARMIK_EINVAL);
    p.dim = SWARMIK_MAX_DIM + 1;
    ck_assert_int_eq(swarmik_problem_check(&p), SWARMIK_ETOOBIG);
    p.dim = 2;
    p.objective = NULL;
    ck_assert_int_eq(swarmik_problem_check(&p), SWARMIK_EINVAL);
    p.objective = swarmik_sphere;
    p.lo = NULL;
    ck_assert_int_eq(swarmik_problem_check(&p), SWARMIK_EINVAL);
    p.lo = lo;
    lo[1] = 2;
    ck_assert_int_eq(swarmik_problem_check(&p), SWARMIK_EBOUNDS);
    lo[1] = (swarmik_real)-INFINITY;
    ck_assert_int_eq(swarmik_problem_check(&p), SWARMIK_ENOTFINITE);
    /* finite bounds whose width overflows */
#ifdef SWARMIK_REAL_FLOAT
    lo[1] = -3e38f;
    hi[1] = 3e38f;
#else
    lo[1] = -1e308;
    hi[1] = 1e308;
#endif
    ck_assert_int_eq(swarmik_problem_check(&p), SWARMIK_ENOTFINITE);
    hi[1] = lo[1];
    ck_assert_int_eq(swarmik_problem_check(&p), SWARMIK_OK);
}
END_TEST

START_TEST(eval_maps_nan_to_worst)
{
    swarmik_real lo[1] = {0}, hi[1] = {1}, x[1] = {SWARMIK_R(0.5)};
    swarmik_problem p = {nan_objective, NULL, 1, lo, hi, NULL, NULL, NULL, NULL};
    swarmik_real f = swarmik_problem_eval(&p, x);
    ck_assert(f > 0 && isinf((double)f));
    p.objective = swarmik_sphere;
    ck_near(swarmik_problem_eval(&p, x), 0.25, 0);
}
END_TEST

START_TEST(ik_objective)
{
    swarmik_robot r;
    swarmik_ik ik;
    swarmik_problem p;
    swarmik_real target[3] = {SWARMIK_R(-0.24748737341529142), SWARMIK_R(1.009619407771256),
                              SWARMIK_R(0.5)};
    swarmik_real q[7] = {0, 0, 0, 0, 0, 0, 0};
    int i;
    swarmik_robot_paper(&r);
    ck_assert_int_eq(swarmik_ik_init(&ik, &r, target, &p), SWARMIK_OK);
    ck_assert_int_eq(p.dim, 7);
    ck_assert_int_eq(swarmik_problem_check(&p), SWARMIK_OK);
    for (i = 0; i < 7; i++) {
        ck_assert(p.lo[i] == r.joint[i].qmin);
        ck_assert(p.hi[i] == r.joint[i].qmax);
    }
    /* all joints zero: the arm stretched to (1.25, 0.05, 0.5) */
    ck_near(swarmik_problem_eval(&p, q),
            sqrt(pow(1.25 + 0.24748737341529142, 2) + pow(0.05 - 1.009619407771256, 2)), 1e-6);
    q[0] = q[2] = q[4] = swarmik_deg2rad(SWARMIK_R(45));
    ck_near(swarmik_ik_objective(&ik, q, 7), 0.0, 1e-6);
    target[1] = (swarmik_real)NAN;
    ck_assert_int_eq(swarmik_ik_init(&ik, &r, target, &p), SWARMIK_ENOTFINITE);
    ck_assert_int_eq(swarmik_ik_init(&ik, NULL, target, &p), SWARMIK_EINVAL);
    ck_assert_int_eq(swarmik_ik_init(NULL, &r, target, &p), SWARMIK_EINVAL);
}
END_TEST

Suite *problem_suite(void)
{
    Suite *s = suite_create("problem");
    TCase *tc = tcase_create("objective");
    tcase_add_test(tc, problem_check);
    tcase_add_test(tc, eval_maps_nan_to_worst);
    tcase_add_test(tc, ik_objective);
    suite_add_tcase(s, tc);
    return s;
}
