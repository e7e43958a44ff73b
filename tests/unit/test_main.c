/*
 * test_main.c - runs every unit suite; exit status 0 only when all pass.
 *
 * No wall-clock timeout: Check kills a test after 4 s by default, which a
 * loaded machine trips (make -j4 test on 2 cores did, in the rng suite),
 * and a test that fails because the machine is busy is a false alarm.  A
 * hang is not what a timer has to catch here: every library loop is bounded
 * (make loops) and no test waits on anything.  CK_DEFAULT_TIMEOUT=0 (Check's
 * "no timeout") is set before any TCase is created, since tcase_create reads
 * it; a value already in the environment wins (CK_DEFAULT_TIMEOUT=4 brings
 * the old limit back).
 */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>
#include "suites.h"

int main(void)
{
    SRunner *sr;
    int failed;
    if (setenv("CK_DEFAULT_TIMEOUT", "0", 0) != 0)
        return EXIT_FAILURE;
    sr = srunner_create(rng_suite());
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
    srunner_add_suite(sr, pose_suite());
    srunner_add_suite(sr, paths_suite());
    srunner_add_suite(sr, solutions_suite());
    srunner_add_suite(sr, session_suite());
    srunner_add_suite(sr, orient_suite());
    srunner_add_suite(sr, collision_suite());
    srunner_add_suite(sr, nullspace_suite());
    srunner_add_suite(sr, selfmotion_suite());
    srunner_add_suite(sr, keepout_suite());
    srunner_add_suite(sr, lookahead_suite());
    printf("swarmik unit tests, %s precision\n", SWARMIK_REAL_NAME);
    srunner_run_all(sr, CK_NORMAL);
    failed = srunner_ntests_failed(sr);
    srunner_free(sr);
    return failed == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
