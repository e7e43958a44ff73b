/* test_robot.c - DH models: the paper's Table 1, validation of tables. */
#include <math.h>
#include "suites.h"

#define D2R(x) ((x) * 3.14159265358979323846 / 180.0)

START_TEST(paper_table_1)
{
    /* Table 1 of the paper: a, alpha, d (m, deg) and the joint ranges (deg). */
    static const double t[7][5] = {
        {0, -90, 0.5, -180, 180}, {0.2, 90, 0, -90, 30}, {0.25, -90, 0, -90, 120},
        {0.3, 90, 0, -90, 90},    {0.2, -90, 0, -90, 90}, {0.2, 0, 0, -90, 90},
        {0.1, 0, 0.05, -30, 90}};
    swarmik_robot r;
    int i;
    swarmik_robot_paper(&r);
    ck_assert_int_eq(r.n, 7);
    ck_assert_int_eq(SWARMIK_PAPER_JOINTS, 7);
    for (i = 0; i < 7; i++) {
        ck_near(r.joint[i].a, t[i][0], 1e-7);
        ck_near(r.joint[i].alpha, D2R(t[i][1]), 1e-6);
        ck_near(r.joint[i].d, t[i][2], 1e-7);
        ck_near(r.joint[i].theta_offset, 0, 0);
        ck_near(r.joint[i].qmin, D2R(t[i][3]), 1e-6);
        ck_near(r.joint[i].qmax, D2R(t[i][4]), 1e-6);
        /* twists of +-90 and 0 degrees give exact cosines and sines */
        ck_assert(r.cos_alpha[i] == (t[i][1] == 0 ? 1 : 0));
        ck_assert(r.sin_alpha[i] == (t[i][1] > 0 ? 1 : (t[i][1] < 0 ? -1 : 0)));
        ck_assert(swarmik_paper_table()[i].a == r.joint[i].a);
    }
}
END_TEST

START_TEST(init_rejects_bad_tables)
{
    swarmik_robot r;
    swarmik_dh row[SWARMIK_MAX_JOINTS + 1];
    int i;
    for (i = 0; i <= SWARMIK_MAX_JOINTS; i++) {
        row[i].a = SWARMIK_R(0.1);
        row[i].alpha = 0;
        row[i].d = 0;
        row[i].theta_offset = 0;
        row[i].qmin = SWARMIK_R(-1);
        row[i].qmax = SWARMIK_R(1);
    }
    ck_assert_int_eq(swarmik_robot_init(NULL, 1, row), SWARMIK_EINVAL);
    ck_assert_int_eq(swarmik_robot_init(&r, 1, NULL), SWARMIK_EINVAL);
    ck_assert_int_eq(swarmik_robot_init(&r, 0, row), SWARMIK_EINVAL);
    ck_assert_int_eq(r.n, 0);
    ck_assert_int_eq(swarmik_robot_init(&r, SWARMIK_MAX_JOINTS + 1, row), SWARMIK_ETOOBIG);
    ck_assert_int_eq(swarmik_robot_init(&r, SWARMIK_MAX_JOINTS, row), SWARMIK_OK);
    ck_assert_int_eq(r.n, SWARMIK_MAX_JOINTS);
    row[1].qmin = SWARMIK_R(2);
    ck_assert_int_eq(swarmik_robot_init(&r, 2, row), SWARMIK_EBOUNDS);
    ck_assert_int_eq(r.n, 0);
    row[1].qmin = SWARMIK_R(-1);
    row[1].d = (swarmik_real)NAN;
    ck_assert_int_eq(swarmik_robot_init(&r, 2, row), SWARMIK_ENOTFINITE);
    row[1].d = (swarmik_real)INFINITY;
    ck_assert_int_eq(swarmik_robot_init(&r, 2, row), SWARMIK_ENOTFINITE);
    row[1].d = 0;
#ifdef SWARMIK_REAL_FLOAT
    row[1].qmin = -3e38f; /* finite limits whose range overflows */
    row[1].qmax = 3e38f;
#else
    row[1].qmin = -1e308;
    row[1].qmax = 1e308;
#endif
    ck_assert_int_eq(swarmik_robot_init(&r, 2, row), SWARMIK_ENOTFINITE);
    row[1].qmin = SWARMIK_R(-1);
    row[1].qmax = row[1].qmin; /* a locked joint is allowed */
    ck_assert_int_eq(swarmik_robot_init(&r, 2, row), SWARMIK_OK);
}
END_TEST

START_TEST(general_twist)
{
    swarmik_dh row = {SWARMIK_R(0.1), SWARMIK_R(0.3), 0, 0, -1, 1};
    swarmik_robot r;
    ck_assert_int_eq(swarmik_robot_init(&r, 1, &row), SWARMIK_OK);
    ck_near(r.cos_alpha[0], cos(0.3), 1e-7);
    ck_near(r.sin_alpha[0], sin(0.3), 1e-7);
}
END_TEST

START_TEST(limits_and_units)
{
    swarmik_robot r;
    swarmik_real q[7] = {0, 0, 0, 0, 0, 0, 0};
    swarmik_robot_paper(&r);
    ck_assert_int_eq(swarmik_robot_within_limits(&r, q), 1);
    q[1] = swarmik_deg2rad(SWARMIK_R(31)); /* theta2 < 30 */
    ck_assert_int_eq(swarmik_robot_within_limits(&r, q), 0);
    q[1] = swarmik_deg2rad(SWARMIK_R(30));
    ck_assert_int_eq(swarmik_robot_within_limits(&r, q), 1);
    q[6] = swarmik_deg2rad(SWARMIK_R(-31)); /* theta7 > -30 */
    ck_assert_int_eq(swarmik_robot_within_limits(&r, q), 0);
    q[6] = (swarmik_real)NAN;
    ck_assert_int_eq(swarmik_robot_within_limits(&r, q), 0);
    ck_near(swarmik_deg2rad(SWARMIK_R(180)), 3.14159265358979323846, 1e-6);
    ck_near(swarmik_rad2deg(SWARMIK_R(1)), 57.295779513082321, 1e-4);
    ck_assert_str_eq(swarmik_status_name(SWARMIK_OK), "ok");
    ck_assert_str_eq(swarmik_status_name(SWARMIK_EBOUNDS), "lower bound above upper bound");
    ck_assert_str_eq(swarmik_status_name((swarmik_status)99), "unknown status");
}
END_TEST

Suite *robot_suite(void)
{
    Suite *s = suite_create("robot");
    TCase *tc = tcase_create("model");
    tcase_add_test(tc, paper_table_1);
    tcase_add_test(tc, init_rejects_bad_tables);
    tcase_add_test(tc, general_twist);
    tcase_add_test(tc, limits_and_units);
    suite_add_tcase(s, tc);
    return s;
}
