/*
 * test_collision.c - the collision model (collision.h) against distances
 * worked by hand: a sphere, a capsule's side and ends, a box's faces, corner
 * and inside, a box turned 90 degrees about z; the clearance of the paper's
 * arm from spheres placed on its base and end-effector frames, whose centres
 * come from swarmik_fk_position and swarmik_fk_frames (other code paths than
 * the frame poses collision.c uses); neighbours, ignored pairs, and the checks.
 */
#include <math.h>
#include "suites.h"

#ifdef SWARMIK_REAL_FLOAT
#define TOL_COLL 2e-6
#else
#define TOL_COLL 1e-14
#endif

static const swarmik_real zero3[3] = {0, 0, 0};

START_TEST(distances_by_hand)
{
    swarmik_obstacle o;
    const swarmik_real c1[3] = {1, 0, 0}, a[3] = {0, 0, 1}, b[3] = {0, 0, 3};
    const swarmik_real side[3] = {2, 0, 2}, beyond[3] = {0, 0, 5}, before[3] = {0, 0, 0};
    const swarmik_real bc[3] = {1, 2, 3}, half[3] = {0.5, 1, 2}, id[4] = {0, 0, 0, 1};
    const swarmik_real face[3] = {3, 2, 3}, corner[3] = {1 + 0.5 + 3, 2 + 1 + 4, 3};
    ck_assert_int_eq(swarmik_obstacle_sphere(&o, c1, SWARMIK_R(0.2)), SWARMIK_OK);
    ck_near(swarmik_obstacle_distance(&o, zero3, SWARMIK_R(0.1)), 0.7, TOL_COLL);
    ck_assert_int_eq(swarmik_obstacle_capsule(&o, a, b, SWARMIK_R(0.5)), SWARMIK_OK);
    ck_near(swarmik_obstacle_distance(&o, side, 0), 1.5, TOL_COLL);   /* the side: 2 - 0.5 */
    ck_near(swarmik_obstacle_distance(&o, beyond, 0), 1.5, TOL_COLL); /* past b: 2 - 0.5 */
    ck_near(swarmik_obstacle_distance(&o, before, 0), 0.5, TOL_COLL); /* before a: 1 - 0.5 */
    ck_assert_int_eq(swarmik_obstacle_box(&o, bc, half, id), SWARMIK_OK);
    ck_near(swarmik_obstacle_distance(&o, face, 0), 1.5, TOL_COLL);   /* 3 - 1 - 0.5 */
    ck_near(swarmik_obstacle_distance(&o, corner, 0), 5.0, TOL_COLL); /* sqrt(3^2 + 4^2) */
    ck_near(swarmik_obstacle_distance(&o, bc, 0), -0.5, TOL_COLL);    /* inside: the nearest face */
    ck_near(swarmik_obstacle_distance(&o, bc, SWARMIK_R(0.25)), -0.75, TOL_COLL);
}
END_TEST

START_TEST(turned_box)
{
    /* 90 degrees about z (an unnormalised quaternion: the setter normalises): the
     * box's long x side now lies along the base's y axis. */
    swarmik_obstacle o;
    const swarmik_real half[3] = {2, 0.5, 0.5}, quat[4] = {0, 0, 3, 3};
    const swarmik_real on_y[3] = {0, 3, 0}, on_x[3] = {3, 0, 0};
    ck_assert_int_eq(swarmik_obstacle_box(&o, zero3, half, quat), SWARMIK_OK);
    ck_near(swarmik_obstacle_distance(&o, on_y, 0), 1.0, TOL_COLL); /* 3 - 2 */
    ck_near(swarmik_obstacle_distance(&o, on_x, 0), 2.5, TOL_COLL); /* 3 - 0.5 */
}
END_TEST

START_TEST(clearance_of_the_paper_arm)
{
    static swarmik_collision c;
    swarmik_robot robot;
    swarmik_obstacle o;
    swarmik_clearance_pair where;
    swarmik_real q[7] = {0.3, -0.2, 0.5, 0.4, -0.6, 0.2, 0.1}, tip[3], near[3];
    const swarmik_real up[3] = {0, 0, 0.5}, above[3] = {0, 0, 1};
    swarmik_robot_paper(&robot);
    swarmik_fk_position(&robot, q, tip);
    swarmik_collision_init(&c);
    ck_near(swarmik_collision_clearance(&c, &robot, q, &where), SWARMIK_CLEARANCE_NONE, 0);
    ck_assert_int_eq(where.sphere, -1);
    /* A sphere on the base (frame 0: B is the identity for the paper's arm) under a ball. */
    ck_assert_int_eq(swarmik_collision_add_sphere(&c, 0, up, SWARMIK_R(0.1)), SWARMIK_OK);
    ck_assert_int_eq(swarmik_obstacle_sphere(&o, above, SWARMIK_R(0.2)), SWARMIK_OK);
    ck_assert_int_eq(swarmik_collision_add_obstacle(&c, &o), SWARMIK_OK);
    ck_near(swarmik_collision_clearance(&c, &robot, q, &where), 0.2, TOL_COLL); /* 0.5 - 0.3 */
    ck_assert_int_eq(where.sphere, 0);
    ck_assert_int_eq(where.obstacle, 1);
    /* One on the end effector, 0.15 m from a second ball: now the least. */
    ck_assert_int_eq(swarmik_collision_add_sphere(&c, robot.n, zero3, SWARMIK_R(0.05)), SWARMIK_OK);
    near[0] = tip[0] + SWARMIK_R(0.3), near[1] = tip[1], near[2] = tip[2];
    ck_assert_int_eq(swarmik_obstacle_sphere(&o, near, SWARMIK_R(0.1)), SWARMIK_OK);
    ck_assert_int_eq(swarmik_collision_add_obstacle(&c, &o), SWARMIK_OK);
    ck_near(swarmik_collision_clearance(&c, &robot, q, &where), 0.15, 4 * TOL_COLL);
    ck_assert_int_eq(where.sphere, 1);
    ck_assert_int_eq(where.other, 1);
    ck_assert_int_eq(swarmik_collision_check(&c, &robot), SWARMIK_OK);
}
END_TEST

START_TEST(self_pairs)
{
    static swarmik_collision c;
    swarmik_robot robot;
    swarmik_clearance_pair where;
    swarmik_real q[7] = {0.1, 0.4, -0.3, 1.2, 0.2, -0.5, 0.3}, origin[8][3], d2;
    int k;
    swarmik_robot_paper(&robot);
    swarmik_fk_frames(&robot, q, origin);
    swarmik_collision_init(&c);
    ck_assert_int_eq(swarmik_collision_add_sphere(&c, 0, zero3, SWARMIK_R(0.01)), SWARMIK_OK);
    ck_assert_int_eq(swarmik_collision_add_sphere(&c, 1, zero3, SWARMIK_R(0.01)), SWARMIK_OK);
    /* frames 0 and 1 are neighbours: no pair */
    ck_near(swarmik_collision_clearance(&c, &robot, q, &where), SWARMIK_CLEARANCE_NONE, 0);
    ck_assert_int_eq(swarmik_collision_add_sphere(&c, 4, zero3, SWARMIK_R(0.02)), SWARMIK_OK);
    d2 = 0;
    for (k = 0; k < 3; k++)
        d2 += (origin[4][k] - origin[1][k]) * (origin[4][k] - origin[1][k]);
    {
        double d14 = sqrt((double)d2), d04 = 0;
        for (k = 0; k < 3; k++)
            d04 += (double)(origin[4][k] - origin[0][k]) * (double)(origin[4][k] - origin[0][k]);
        d04 = sqrt(d04);
        ck_near(swarmik_collision_clearance(&c, &robot, q, &where),
                (d14 < d04 ? d14 : d04) - 0.03, 8 * TOL_COLL);
        ck_assert_int_eq(where.obstacle, 0);
        /* ignore 1-4 and 0-4: nothing left */
        ck_assert_int_eq(swarmik_collision_ignore(&c, 4, 1), SWARMIK_OK);
        ck_assert_int_eq(swarmik_collision_ignore(&c, 0, 4), SWARMIK_OK);
        ck_near(swarmik_collision_clearance(&c, &robot, q, &where), SWARMIK_CLEARANCE_NONE, 0);
        c.ignore[0][4] = c.ignore[4][0] = 0;
        ck_near(swarmik_collision_clearance(&c, &robot, q, &where), d04 - 0.03, 8 * TOL_COLL);
        c.self = 0;
        ck_near(swarmik_collision_clearance(&c, &robot, q, &where), SWARMIK_CLEARANCE_NONE, 0);
    }
}
END_TEST

START_TEST(bad_input)
{
    static swarmik_collision c;
    swarmik_robot robot;
    swarmik_obstacle o;
    const swarmik_real nan3[3] = {0, (swarmik_real)NAN, 0}, one[3] = {1, 1, 1};
    const swarmik_real q0[4] = {0, 0, 0, 0}, q1[4] = {0, 0, 0, 1}, neg[3] = {1, -1, 1};
    int i;
    swarmik_robot_paper(&robot);
    swarmik_collision_init(&c);
    ck_assert_int_eq(swarmik_collision_add_sphere(NULL, 0, one, 1), SWARMIK_EINVAL);
    ck_assert_int_eq(swarmik_collision_add_sphere(&c, -1, one, 1), SWARMIK_EINVAL);
    ck_assert_int_eq(swarmik_collision_add_sphere(&c, SWARMIK_MAX_JOINTS + 1, one, 1), SWARMIK_EINVAL);
    ck_assert_int_eq(swarmik_collision_add_sphere(&c, 0, one, -1), SWARMIK_EINVAL);
    ck_assert_int_eq(swarmik_collision_add_sphere(&c, 0, nan3, 1), SWARMIK_ENOTFINITE);
    ck_assert_int_eq(swarmik_obstacle_sphere(&o, one, -SWARMIK_R(0.1)), SWARMIK_EINVAL);
    ck_assert_int_eq(swarmik_obstacle_capsule(&o, one, nan3, 1), SWARMIK_ENOTFINITE);
    ck_assert_int_eq(swarmik_obstacle_box(&o, one, one, q0), SWARMIK_EINVAL);
    ck_assert_int_eq(swarmik_obstacle_box(&o, one, neg, q1), SWARMIK_EINVAL);
    ck_assert_int_eq(swarmik_collision_ignore(&c, 0, -2), SWARMIK_EINVAL);
    ck_assert_int_eq(c.n_spheres, 0);
    /* a frame beyond this robot's chain (7 joints: frames 0..7) */
    ck_assert_int_eq(swarmik_collision_add_sphere(&c, 8, one, 1), SWARMIK_OK);
    ck_assert_int_eq(swarmik_collision_check(&c, &robot), SWARMIK_EINVAL);
    swarmik_collision_init(&c);
    for (i = 0; i < SWARMIK_MAX_SPHERES; i++)
        ck_assert_int_eq(swarmik_collision_add_sphere(&c, 0, one, 1), SWARMIK_OK);
    ck_assert_int_eq(swarmik_collision_add_sphere(&c, 0, one, 1), SWARMIK_ETOOBIG);
    ck_assert_int_eq(swarmik_obstacle_sphere(&o, one, 1), SWARMIK_OK);
    for (i = 0; i < SWARMIK_MAX_OBSTACLES; i++)
        ck_assert_int_eq(swarmik_collision_add_obstacle(&c, &o), SWARMIK_OK);
    ck_assert_int_eq(swarmik_collision_add_obstacle(&c, &o), SWARMIK_ETOOBIG);
    o.r = -1;
    swarmik_collision_init(&c);
    ck_assert_int_eq(swarmik_collision_add_obstacle(&c, &o), SWARMIK_EINVAL);
}
END_TEST

Suite *collision_suite(void)
{
    Suite *s = suite_create("collision");
    TCase *tc = tcase_create("collision");
    tcase_add_test(tc, distances_by_hand);
    tcase_add_test(tc, turned_box);
    tcase_add_test(tc, clearance_of_the_paper_arm);
    tcase_add_test(tc, self_pairs);
    tcase_add_test(tc, bad_input);
    suite_add_tcase(s, tc);
    return s;
}
