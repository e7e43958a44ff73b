/* test_main.c - runs every unit suite; exit status 0 only when all pass. */
#include <stdio.h>
#include <stdlib.h>
#include "suites.h"

int main(void)
{
    SRunner *sr = srunner_create(rng_suite());
    int failed;
    srunner_add_suite(sr, robot_suite());
    srunner_add_suite(sr, kinematics_suite());
    srunner_add_suite(sr, problem_suite());
    srunner_add_suite(sr, testfn_suite());
    srunner_add_suite(sr, abc_suite());
    srunner_add_suite(sr, pso_suite());
    srunner_add_suite(sr, fastfk_suite());
    srunner_add_suite(sr, refine_suite());
    srunner_add_suite(sr, precision_suite());
    srunner_add_suite(sr, model_suite());
    srunner_add_suite(sr, solver_suite());
    printf("swarmik unit tests, %s precision\n", SWARMIK_REAL_NAME);
    srunner_run_all(sr, CK_NORMAL);
    failed = srunner_ntests_failed(sr);
    srunner_free(sr);
    return failed == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
