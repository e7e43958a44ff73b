/* test_testfn.c - benchmark functions at hand-computed points. */
#include <math.h>
#include "suites.h"

START_TEST(known_values)
{
    swarmik_real zero[4] = {0, 0, 0, 0}, ones[4] = {1, 1, 1, 1}, x[2] = {1, 2};
    ck_near(swarmik_sphere(NULL, x, 2), 5.0, 0);
    ck_near(swarmik_sphere(NULL, zero, 4), 0.0, 0);
    ck_near(swarmik_rosenbrock(NULL, ones, 4), 0.0, 0);
    ck_near(swarmik_rosenbrock(NULL, zero, 2), 1.0, 0);         /* 100 (0-0)^2 + (0-1)^2 */
    ck_near(swarmik_rosenbrock(NULL, x, 2), 100.0 * 1.0, 1e-5); /* 100 (2-1)^2 + 0 */
    ck_near(swarmik_rastrigin(NULL, zero, 4), 0.0, 1e-5);
    ck_near(swarmik_rastrigin(NULL, ones, 4), 4.0, 1e-4);       /* 1 - 10 cos 2pi + 10 each */
    ck_near(swarmik_griewank(NULL, zero, 4), 0.0, 1e-6);
    ck_near(swarmik_griewank(NULL, x, 2), 5.0 / 4000 - cos(1.0) * cos(2.0 / sqrt(2.0)) + 1, 1e-6);
    ck_near(swarmik_ackley(NULL, zero, 4), 0.0, 1e-5);
    ck_near(swarmik_ackley(NULL, ones, 2), 20 + exp(1.0) - 20 * exp(-0.2) - exp(1.0), 1e-5);
}
END_TEST

START_TEST(domains)
{
    ck_near(swarmik_testfn_bound(swarmik_sphere), 100, 0);
    ck_near(swarmik_testfn_bound(swarmik_rosenbrock), 30, 0);
    ck_near(swarmik_testfn_bound(swarmik_rastrigin), 5.12, 1e-6);
    ck_near(swarmik_testfn_bound(swarmik_griewank), 600, 0);
    ck_near(swarmik_testfn_bound(swarmik_ackley), 32, 0);
    ck_near(swarmik_testfn_bound(swarmik_ik_objective), 0, 0);
}
END_TEST

Suite *testfn_suite(void)
{
    Suite *s = suite_create("testfn");
    TCase *tc = tcase_create("values");
    tcase_add_test(tc, known_values);
    tcase_add_test(tc, domains);
    suite_add_tcase(s, tc);
    return s;
}
