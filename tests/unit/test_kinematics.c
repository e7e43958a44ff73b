/* test_kinematics.c - FK against positions derived without the library. */
#include <math.h>
#include "suites.h"

#define D2R(x) ((swarmik_real)((x) * 3.14159265358979323846 / 180.0))

static void deg_vector(const double deg[7], swarmik_real q[7])
{
    int i;
    for (i = 0; i < 7; i++)
        q[i] = D2R(deg[i]);
}

/* The paper's manual pose; x,y,z from a plain 4x4 product of Eq. 1 in Python. */
START_TEST(manual_pose)
{
    static const double deg[7] = {45, 0, 45, 0, 45, 0, 0};
    swarmik_robot r;
    swarmik_real q[7], p[3];
    swarmik_robot_paper(&r);
    deg_vector(deg, q);
    swarmik_fk_position(&r, q, p);
    ck_near(p[0], -0.24748737341529142, TOL_POS);
    ck_near(p[1], 1.009619407771256, TOL_POS);
    ck_near(p[2], 0.5, TOL_POS);
}
END_TEST

/* The angles the paper reports for ABC (Fig. 7) land 3.624e-4 m from the
 * manual target: the erratum that Table 3's "cm" are metres. */
START_TEST(paper_abc_answer_error)
{
    static const double man[7] = {45, 0, 45, 0, 45, 0, 0};
    static const double abc[7] = {101.190080691136, -9.51890813773679, -14.3155800174267,
                                  -4.35578591323361, 39.6787526304158, 35.9420677837833,
                                  72.6774064516414};
    swarmik_robot r;
    swarmik_real q[7], target[3], p[3];
    swarmik_robot_paper(&r);
    deg_vector(man, q);
    swarmik_fk_position(&r, q, target);
    deg_vector(abc, q);
    swarmik_fk_position(&r, q, p);
    ck_near(swarmik_distance(p, target), 3.6243097331725536e-4, TOL_POS);
}
END_TEST

/* Two links of length 1 and 0.5 in a plane, worked by hand. */
START_TEST(planar_two_link)
{
    swarmik_dh t[2] = {{1, 0, 0, 0, -4, 4}, {SWARMIK_R(0.5), 0, 0, 0, -4, 4}};
    swarmik_robot r;
    swarmik_real q[2], p[3];
    ck_assert_int_eq(swarmik_robot_init(&r, 2, t), SWARMIK_OK);
    q[0] = D2R(90);
    q[1] = D2R(-90);
    swarmik_fk_position(&r, q, p); /* up 1, then right 0.5 */
    ck_near(p[0], 0.5, TOL_POS);
    ck_near(p[1], 1.0, TOL_POS);
    ck_near(p[2], 0.0, TOL_POS);
    q[0] = D2R(30);
    q[1] = D2R(60);
    swarmik_fk_position(&r, q, p); /* (cos30 + 0.5 cos90, sin30 + 0.5 sin90) */
    ck_near(p[0], sqrt(3.0) / 2, TOL_POS);
    ck_near(p[1], 1.0, TOL_POS);
}
END_TEST

/* A twist and an offset by hand: joint 1 rises d=1 and turns x up (alpha=90);
 * joint 2 (a=1) then swings in the x-z plane; offset 90 deg on joint 1. */
START_TEST(twist_and_offset)
{
    swarmik_dh t[2] = {{0, D2R(90), 1, D2R(90), -4, 4}, {1, 0, 0, 0, -4, 4}};
    swarmik_robot r;
    swarmik_real q[2] = {0, D2R(90)}, p[3];
    ck_assert_int_eq(swarmik_robot_init(&r, 2, t), SWARMIK_OK);
    swarmik_fk_position(&r, q, p);
    /* frame 1: x1 = y0, z1 = -x0 (Rz 90 then Rx 90); link 2 along y1 = z0: (0, 0, 2) */
    ck_near(p[0], 0.0, TOL_POS);
    ck_near(p[1], 0.0, TOL_POS);
    ck_near(p[2], 2.0, TOL_POS);
    q[1] = 0; /* link 2 along x1 = y0: (0, 1, 1) */
    swarmik_fk_position(&r, q, p);
    ck_near(p[0], 0.0, TOL_POS);
    ck_near(p[1], 1.0, TOL_POS);
    ck_near(p[2], 1.0, TOL_POS);
}
END_TEST

/* The paper's closed form: Eqs. 5 and 6 as printed, Eq. 4 with its lost signs mended. */
static void closed_form(const double q[7], double p[3])
{
    const double l1 = 0.5, l2 = 0.2, l3 = 0.25, l4 = 0.3, l5 = 0.2, l6 = 0.2, l7 = 0.1, d7 = 0.05;
    double s1 = sin(q[0]), s2 = sin(q[1]), s3 = sin(q[2]), s4 = sin(q[3]), s5 = sin(q[4]);
    double s6 = sin(q[5]), s7 = sin(q[6]);
    double c1 = cos(q[0]), c2 = cos(q[1]), c3 = cos(q[2]), c4 = cos(q[3]), c5 = cos(q[4]);
    double c6 = cos(q[5]), c7 = cos(q[6]);
    double A = c5 * c6 * l7 * c7 - c5 * s6 * l7 * s7 - s5 * d7 + c5 * c6 * l6 + l5 * c5;
    double B = s5 * c6 * l7 * c7 - s5 * s6 * l7 * s7 + c5 * d7 + s5 * c6 * l6 + l5 * s5;
    double C = -s6 * l7 * c7 - c6 * l7 * s7 - l6 * s6;
    p[0] = (c1 * c2 * c3 * c4 - s1 * s3 * c4 - c1 * s2 * s4) * A + (-c1 * c2 * s3 - s1 * c3) * B +
           (c1 * c2 * c3 * s4 - s1 * s3 * s4 + c1 * s2 * c4) * C +
           c1 * c2 * (c3 * c4 * l4 + l3 * c3) - s1 * (s3 * c4 * l4 + l3 * s3) -
           c1 * s2 * l4 * s4 + c1 * c2 * l2;
    p[1] = (s1 * c2 * c3 * c4 + c1 * s3 * c4 - s1 * s2 * s4) * A + (-s1 * c2 * s3 + c1 * c3) * B +
           (s1 * c2 * c3 * s4 + c1 * s3 * s4 + s1 * s2 * c4) * C +
           s1 * c2 * (c3 * c4 * l4 + l3 * c3) + c1 * (s3 * c4 * l4 + l3 * s3) -
           s1 * s2 * s4 * l4 + s1 * c2 * l2;
    p[2] = (-s2 * c3 * c4 - c2 * s4) * A + s2 * s3 * B + (-s2 * c3 * s4 + c2 * c4) * C -
           s2 * (c3 * c4 * l4 + l3 * c3) - c2 * s4 * l4 - s2 * l2 + l1;
}

START_TEST(paper_closed_form)
{
    swarmik_robot r;
    swarmik_rng g;
    int n, i;
    swarmik_robot_paper(&r);
    swarmik_rng_seed(&g, 2019u, 5u);
    for (n = 0; n < 1000; n++) {
        swarmik_real q[7], p[3], pose[16], origin[8][3];
        double qd[7], want[3];
        for (i = 0; i < 7; i++) {
            q[i] = swarmik_rng_range(&g, r.joint[i].qmin, r.joint[i].qmax);
            qd[i] = (double)q[i];
        }
        closed_form(qd, want);
        swarmik_fk_position(&r, q, p);
        swarmik_fk_pose(&r, q, pose);
        swarmik_fk_frames(&r, q, origin);
        for (i = 0; i < 3; i++) {
            ck_near(p[i], want[i], TOL_POS);
            ck_near(pose[4 * i + 3], want[i], TOL_POS);
            ck_near(origin[7][i], want[i], TOL_POS);
        }
    }
}
END_TEST

START_TEST(pose_is_rigid)
{
    static const double deg[7] = {10, -20, 30, -40, 50, -60, 70};
    swarmik_robot r;
    swarmik_real q[7], T[16];
    int i, j, k;
    swarmik_robot_paper(&r);
    deg_vector(deg, q);
    swarmik_fk_pose(&r, q, T);
    for (i = 0; i < 3; i++)
        for (j = 0; j < 3; j++) {
            double dot = 0;
            for (k = 0; k < 3; k++)
                dot += (double)T[4 * k + i] * (double)T[4 * k + j];
            ck_near(dot, i == j ? 1.0 : 0.0, TOL_POS);
        }
    ck_assert(T[12] == 0 && T[13] == 0 && T[14] == 0 && T[15] == 1);
    /* all joints at zero: the arm's z axes alternate, x stays along x0 */
    for (i = 0; i < 7; i++)
        q[i] = 0;
    swarmik_fk_pose(&r, q, T);
    ck_near(T[3], 0.2 + 0.25 + 0.3 + 0.2 + 0.2 + 0.1, TOL_POS);
    ck_near(T[7], 0.05, TOL_POS); /* d7 along z6, which the four twists turn to +y0 */
    ck_near(T[11], 0.5, TOL_POS);
}
END_TEST

START_TEST(frames_of_manual_pose)
{
    static const double deg[7] = {45, 0, 45, 0, 45, 0, 0};
    swarmik_robot r;
    swarmik_real q[7], o[8][3];
    swarmik_robot_paper(&r);
    deg_vector(deg, q);
    swarmik_fk_frames(&r, q, o);
    ck_assert(o[0][0] == 0 && o[0][1] == 0 && o[0][2] == 0);
    ck_near(o[1][0], 0, TOL_POS); /* frame 1: straight up d1 = 0.5 */
    ck_near(o[1][1], 0, TOL_POS);
    ck_near(o[1][2], 0.5, TOL_POS);
    ck_near(o[2][0], 0.2 * sqrt(0.5), TOL_POS); /* l2 along the 45 deg azimuth */
    ck_near(o[2][1], 0.2 * sqrt(0.5), TOL_POS);
    ck_near(o[2][2], 0.5, TOL_POS);
    ck_near(o[7][0], -0.24748737341529142, TOL_POS);
    ck_near(o[7][1], 1.009619407771256, TOL_POS);
    ck_near(o[7][2], 0.5, TOL_POS);
}
END_TEST

START_TEST(distance_eq13)
{
    swarmik_real a[3] = {1, 2, 3}, b[3] = {4, 6, 3};
    ck_near(swarmik_distance(a, b), 5.0, 1e-6);
    ck_near(swarmik_distance(a, a), 0.0, 0.0);
}
END_TEST

Suite *kinematics_suite(void)
{
    Suite *s = suite_create("kinematics");
    TCase *tc = tcase_create("fk");
    tcase_add_test(tc, manual_pose);
    tcase_add_test(tc, paper_abc_answer_error);
    tcase_add_test(tc, planar_two_link);
    tcase_add_test(tc, twist_and_offset);
    tcase_add_test(tc, paper_closed_form);
    tcase_add_test(tc, pose_is_rigid);
    tcase_add_test(tc, frames_of_manual_pose);
    tcase_add_test(tc, distance_eq13);
    suite_add_tcase(s, tc);
    return s;
}
