/*
 * test_orient.c - the orientation set (orient.h) against values derived apart:
 * directions from z_i = 1 - (2i+1)/n and the azimuth i * pi (3 - sqrt 5) in
 * floating point (not the fixed-point fraction of orient.c), quaternions
 * from the rotation matrix R_arc Rz(roll) (Rodrigues' formula about z x d by
 * acos(dz), then Shepperd's matrix-to-quaternion), computed in Python's
 * math module.  Then properties: R(q) z is the direction, rolls turn the x
 * axis by 2 pi / rolls about it, the set is spread evenly.
 */
#include <math.h>
#include "suites.h"

#ifdef SWARMIK_REAL_FLOAT
#define TOL_ORIENT 2e-6
#else
#define TOL_ORIENT 1e-14
#endif

START_TEST(directions_by_formula)
{
    static const struct { long i, n; double d[3]; } want[] = {
        {0, 4, {0.66143782776614768, 0, 0.75}},
        {1, 4, {-0.71395434620224496, 0.65404066504990732, 0.25}},
        {3, 4, {0.40244447853436799, 0.52491755704796217, -0.75}},
        {5, 7, {0.69242930705685346, -0.4404668460666113, -0.5714285714285714}},
    };
    size_t k;
    int j;
    for (k = 0; k < sizeof want / sizeof want[0]; k++) {
        swarmik_real d[3];
        ck_assert_int_eq(swarmik_sphere_direction(want[k].i, want[k].n, d), SWARMIK_OK);
        for (j = 0; j < 3; j++)
            ck_near(d[j], want[k].d[j], TOL_ORIENT);
    }
}
END_TEST

START_TEST(quaternions_by_matrix)
{
    static const struct { long k, n, rolls; double q[4]; } want[] = {
        {0, 4, 1, {0, 0.35355339059327379, 0, 0.93541434669348533}},
        {1, 4, 1, {-0.4136516367857983, -0.45154437587509599, 0, 0.79056941504209488}},
        {5, 4, 3, {0.18422308205092336, -0.58400501371106295, -0.68465319688145776, 0.39528470752104727}},
        {11, 4, 3, {-0.86406457525732006, -0.35831886607515817, -0.30618621784789724, 0.17677669529663689}},
        {20, 7, 3, {-0.24864741227273157, -0.93099188661421906, -0.23145502494313774, 0.13363062095621206}},
    };
    size_t k;
    int j;
    for (k = 0; k < sizeof want / sizeof want[0]; k++) {
        swarmik_real q[4];
        ck_assert_int_eq(swarmik_orientation(want[k].k, want[k].n, want[k].rolls, q), SWARMIK_OK);
        for (j = 0; j < 4; j++)
            ck_near(q[j], want[k].q[j], TOL_ORIENT);
    }
}
END_TEST

/* Column c of the rotation of unit quaternion q (x, y, z, w), in double. */
static void quat_column(const swarmik_real q[4], int c, double v[3])
{
    double x = (double)q[0], y = (double)q[1], z = (double)q[2], w = (double)q[3];
    double R[3][3] = {{1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)},
                      {2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)},
                      {2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)}};
    int r;
    for (r = 0; r < 3; r++)
        v[r] = R[r][c];
}

START_TEST(tool_axis_along_direction_and_rolls_turn_about_it)
{
    const long n = 37, rolls = 5;
    const double turn = 2 * 3.14159265358979323846 / (double)rolls;
    long i, r;
    for (i = 0; i < n; i++) {
        swarmik_real d[3];
        double x0[3] = {0, 0, 0}; /* set at r = 0, read after */
        ck_assert_int_eq(swarmik_sphere_direction(i, n, d), SWARMIK_OK);
        ck_near(d[2], 1 - (2.0 * (double)i + 1) / (double)n, TOL_ORIENT);
        ck_near(sqrt((double)(d[0] * d[0] + d[1] * d[1] + d[2] * d[2])), 1, TOL_ORIENT);
        for (r = 0; r < rolls; r++) {
            swarmik_real q[4];
            double z[3], x[3], c, s, cr[3];
            int j;
            ck_assert_int_eq(swarmik_orientation(i * rolls + r, n, rolls, q), SWARMIK_OK);
            ck_assert((double)q[3] >= 0);
            ck_near(sqrt((double)(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3])), 1, TOL_ORIENT);
            quat_column(q, 2, z);
            for (j = 0; j < 3; j++)
                ck_near(z[j], d[j], 4 * TOL_ORIENT);
            quat_column(q, 0, x);
            if (r == 0) {
                for (j = 0; j < 3; j++)
                    x0[j] = x[j];
                continue;
            }
            /* x = Rot(d, r turn) x0: cos and sin of the angle from x0 to x about d */
            c = x0[0] * x[0] + x0[1] * x[1] + x0[2] * x[2];
            cr[0] = x0[1] * x[2] - x0[2] * x[1];
            cr[1] = x0[2] * x[0] - x0[0] * x[2];
            cr[2] = x0[0] * x[1] - x0[1] * x[0];
            s = cr[0] * (double)d[0] + cr[1] * (double)d[1] + cr[2] * (double)d[2];
            ck_near(c, cos((double)r * turn), 8 * TOL_ORIENT);
            ck_near(s, sin((double)r * turn), 8 * TOL_ORIENT);
        }
    }
}
END_TEST

/* Evenly spread: no two of 200 directions closer than 0.85 of the spacing
 * sqrt(4 pi / n) of equal areas (the golden-angle sphere keeps ~0.87), and
 * the mean direction near 0. */
START_TEST(spread_evenly)
{
    static swarmik_real d[200][3];
    const long n = 200;
    double m[3] = {0, 0, 0}, least = 4, spacing = sqrt(4 * 3.14159265358979323846 / 200.0);
    long i, j;
    for (i = 0; i < n; i++) {
        ck_assert_int_eq(swarmik_sphere_direction(i, n, d[i]), SWARMIK_OK);
        for (j = 0; j < 3; j++)
            m[j] += (double)d[i][j] / (double)n;
        for (j = 0; j < i; j++) {
            double c = (double)(d[i][0] * d[j][0] + d[i][1] * d[j][1] + d[i][2] * d[j][2]);
            double a = acos(c > 1 ? 1 : c);
            if (a < least)
                least = a;
        }
    }
    ck_assert_msg(least >= 0.85 * spacing, "closest pair %g rad, spacing %g", least, spacing);
    ck_assert_msg(sqrt(m[0] * m[0] + m[1] * m[1] + m[2] * m[2]) < 0.01, "mean direction off 0");
}
END_TEST

/* The last of 10^9 directions: 1/n above the south pole, still a unit vector and a
 * finite quaternion (its arc's cosine 1 + z = 1/n does not cancel, in float too). */
START_TEST(large_indices)
{
    swarmik_real d[3], q[4];
    const long n = SWARMIK_MAX_ORIENTATIONS;
    ck_assert_int_eq(swarmik_sphere_direction(n - 1, n, d), SWARMIK_OK);
    ck_near(d[2], -1 + 1e-9, 1e-6);
    ck_near(sqrt((double)(d[0] * d[0] + d[1] * d[1] + d[2] * d[2])), 1, TOL_ORIENT);
    ck_assert_int_eq(swarmik_orientation(n - 1, n, 1, q), SWARMIK_OK);
    ck_assert((double)q[3] > 0);
}
END_TEST

START_TEST(bad_arguments)
{
    swarmik_real d[3], q[4];
    ck_assert_int_eq(swarmik_sphere_direction(0, 0, d), SWARMIK_EINVAL);
    ck_assert_int_eq(swarmik_sphere_direction(-1, 4, d), SWARMIK_EINVAL);
    ck_assert_int_eq(swarmik_sphere_direction(4, 4, d), SWARMIK_EINVAL);
    ck_assert_int_eq(swarmik_sphere_direction(0, 4, NULL), SWARMIK_EINVAL);
    ck_assert_int_eq(swarmik_sphere_direction(0, SWARMIK_MAX_ORIENTATIONS + 1, d), SWARMIK_EINVAL);
    ck_assert_int_eq(swarmik_orientation(0, 4, 0, q), SWARMIK_EINVAL);
    ck_assert_int_eq(swarmik_orientation(12, 4, 3, q), SWARMIK_EINVAL);
    ck_assert_int_eq(swarmik_orientation(-1, 4, 3, q), SWARMIK_EINVAL);
    ck_assert_int_eq(swarmik_orientation(0, 4, 3, NULL), SWARMIK_EINVAL);
    ck_assert_int_eq(swarmik_orientation(0, 100000, 100000, q), SWARMIK_EINVAL);
}
END_TEST

Suite *orient_suite(void)
{
    Suite *s = suite_create("orient");
    TCase *tc = tcase_create("fibonacci sphere");
    tcase_add_test(tc, directions_by_formula);
    tcase_add_test(tc, quaternions_by_matrix);
    tcase_add_test(tc, tool_axis_along_direction_and_rolls_turn_about_it);
    tcase_add_test(tc, spread_evenly);
    tcase_add_test(tc, large_indices);
    tcase_add_test(tc, bad_arguments);
    suite_add_tcase(s, tc);
    return s;
}
