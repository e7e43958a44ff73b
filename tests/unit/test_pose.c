/* test_pose.c - pose (6-D) and tool-axis (5-D) targets, checked with an FK written here. */
#include <math.h>
#include <string.h>
#include "suites.h"
#include "../../src/lib/rotation.h" /* white-box: the orientation errors */

#define PI_D 3.14159265358979323846

#ifdef SWARMIK_REAL_FLOAT
#define POSE_TOL 5e-5
#else
#define POSE_TOL 1e-9
#endif

/* The paper's arm by its DH table (Eq. 1), in double, 4x4 row-major: independent of the library. */
static void dh_fk(const swarmik_robot *r, const swarmik_real q[], double T[4][4])
{
    const swarmik_dh *tab = swarmik_paper_table();
    double A[4][4], M[4][4];
    int i, a, b, k;
    (void)r;
    for (a = 0; a < 4; a++)
        for (b = 0; b < 4; b++)
            T[a][b] = a == b;
    for (i = 0; i < SWARMIK_PAPER_JOINTS; i++) {
        double th = (double)q[i] + (double)tab[i].theta_offset, al = (double)tab[i].alpha;
        double ct = cos(th), st = sin(th), ca = cos(al), sa = sin(al);
        double row[4][4] = {{ct, -st * ca, st * sa, (double)tab[i].a * ct},
                            {st, ct * ca, -ct * sa, (double)tab[i].a * st},
                            {0, sa, ca, (double)tab[i].d},
                            {0, 0, 0, 1}};
        memcpy(A, row, sizeof A);
        for (a = 0; a < 4; a++)
            for (b = 0; b < 4; b++) {
                M[a][b] = 0;
                for (k = 0; k < 4; k++)
                    M[a][b] += T[a][k] * A[k][b];
            }
        memcpy(T, M, sizeof M);
    }
}

/* Shepperd's method: the unit quaternion (x, y, z, w) of T's rotation. */
static void to_quat(double T[4][4], swarmik_real q[4])
{
    double tr = T[0][0] + T[1][1] + T[2][2], x, y, z, w, s;
    if (tr > 0) {
        s = 2 * sqrt(tr + 1);
        w = s / 4, x = (T[2][1] - T[1][2]) / s, y = (T[0][2] - T[2][0]) / s, z = (T[1][0] - T[0][1]) / s;
    } else if (T[0][0] > T[1][1] && T[0][0] > T[2][2]) {
        s = 2 * sqrt(1 + T[0][0] - T[1][1] - T[2][2]);
        x = s / 4, y = (T[0][1] + T[1][0]) / s, z = (T[0][2] + T[2][0]) / s, w = (T[2][1] - T[1][2]) / s;
    } else if (T[1][1] > T[2][2]) {
        s = 2 * sqrt(1 + T[1][1] - T[0][0] - T[2][2]);
        y = s / 4, x = (T[0][1] + T[1][0]) / s, z = (T[1][2] + T[2][1]) / s, w = (T[0][2] - T[2][0]) / s;
    } else {
        s = 2 * sqrt(1 + T[2][2] - T[0][0] - T[1][1]);
        z = s / 4, x = (T[0][2] + T[2][0]) / s, y = (T[1][2] + T[2][1]) / s, w = (T[1][0] - T[0][1]) / s;
    }
    q[0] = (swarmik_real)x, q[1] = (swarmik_real)y, q[2] = (swarmik_real)z, q[3] = (swarmik_real)w;
}

/* Position error and geodesic angle between two transforms, in double. */
static void pose_diff(double A[4][4], double B[4][4], double *pe, double *angle)
{
    double tr = 0, v[3];
    int i, k;
    *pe = sqrt((A[0][3] - B[0][3]) * (A[0][3] - B[0][3]) + (A[1][3] - B[1][3]) * (A[1][3] - B[1][3]) +
               (A[2][3] - B[2][3]) * (A[2][3] - B[2][3]));
    /* E = A^T B: its trace and skew part */
    {
        double E[3][3];
        for (i = 0; i < 3; i++)
            for (k = 0; k < 3; k++)
                E[i][k] = A[0][i] * B[0][k] + A[1][i] * B[1][k] + A[2][i] * B[2][k];
        tr = E[0][0] + E[1][1] + E[2][2];
        v[0] = E[2][1] - E[1][2], v[1] = E[0][2] - E[2][0], v[2] = E[1][0] - E[0][1];
    }
    *angle = atan2(0.5 * sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]), 0.5 * (tr - 1));
}

static void random_q(swarmik_rng *rng, const swarmik_robot *r, swarmik_real q[])
{
    int j;
    for (j = 0; j < r->n; j++)
        q[j] = swarmik_rng_range(rng, r->joint[j].qmin, r->joint[j].qmax);
}

/* The orientation errors by hand: rotations about z by known angles, quaternions of them. */
START_TEST(rotation_errors_by_hand)
{
    static const double angles[] = {0, 1e-7, 0.1, 1, 2.5, 3.1, 3.14159};
    swarmik_real R[9], T[12] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0}, w[3], quat[4], a[3] = {0, 0, 1};
    size_t k;
    for (k = 0; k < sizeof angles / sizeof angles[0]; k++) {
        double th = angles[k];
        quat[0] = 0, quat[1] = 0, quat[2] = (swarmik_real)sin(th / 2), quat[3] = (swarmik_real)cos(th / 2);
        swarmik_quat_rotation(quat, R);
        ck_near(R[0], cos(th), 4 * TOL_POS);
        ck_near(R[3], sin(th), 4 * TOL_POS);
        ck_near(swarmik_rotation_error(R, T, w), th, 1e3 * TOL_POS);
        ck_near(w[2], th, 1e3 * TOL_POS);
        ck_near(w[0], 0, 4 * TOL_POS);
        /* a rotation about z leaves the z axis: no axis error */
        ck_near(swarmik_axis_error(a, T, w), 0, 4 * TOL_POS);
    }
    /* the axis error: x against z is a quarter turn about -y (z x x = y turns z onto x) */
    a[0] = 1, a[1] = 0, a[2] = 0;
    ck_near(swarmik_axis_error(a, T, w), PI_D / 2, 4 * TOL_POS);
    ck_near(w[1], PI_D / 2, 4 * TOL_POS);
    a[0] = 0, a[2] = -1; /* opposite: pi about some axis perpendicular to z */
    ck_near(swarmik_axis_error(a, T, w), PI_D, 4 * TOL_POS);
    ck_near(sqrt((double)(w[0] * w[0] + w[1] * w[1] + w[2] * w[2])), PI_D, 8 * TOL_POS);
    ck_near(w[2], 0, 4 * TOL_POS);
}
END_TEST

static swarmik_hybrid hyb;
static swarmik_solver sol;

/* 6-D targets from FK of random joints: the hybrid reaches them, checked by the FK above. */
START_TEST(hybrid_reaches_pose_targets)
{
    swarmik_robot r;
    swarmik_ik ik;
    swarmik_problem p;
    swarmik_hybrid_config c;
    swarmik_rng rng;
    swarmik_real q[7], pos[3], quat[4], pe, re;
    double T[4][4], S[4][4], dpe, dangle;
    int i, ok = 0;
    swarmik_robot_paper(&r);
    swarmik_hybrid_config_default(&c);
    swarmik_rng_seed(&rng, 61, 62);
    for (i = 0; i < 100; i++) {
        random_q(&rng, &r, q);
        dh_fk(&r, q, T);
        pos[0] = (swarmik_real)T[0][3], pos[1] = (swarmik_real)T[1][3], pos[2] = (swarmik_real)T[2][3];
        to_quat(T, quat);
        ck_assert_int_eq(swarmik_ik_init_pose(&ik, &r, pos, quat, SWARMIK_R(SWARMIK_IK_ROT_WEIGHT), &p),
                         SWARMIK_OK);
        c.tol = swarmik_ik_objective_tol(&ik, SWARMIK_R(POSE_TOL), SWARMIK_R(POSE_TOL));
        ck_assert_int_eq(swarmik_hybrid_init(&hyb, &c, &p, (uint64_t)i, NULL), SWARMIK_OK);
        ck_assert_int_eq(swarmik_hybrid_run(&hyb), SWARMIK_DONE);
        ck_assert(swarmik_robot_within_limits(&r, hyb.result.x));
        dh_fk(&r, hyb.result.x, S);
        pose_diff(T, S, &dpe, &dangle);
        swarmik_ik_errors(&ik, hyb.result.x, &pe, &re);
        ck_near(pe, dpe, 1e3 * TOL_POS);
        ck_near(re, dangle, 1e3 * TOL_POS);
        ok += dpe <= POSE_TOL * 1.01 + 8 * TOL_POS && dangle <= POSE_TOL * 1.01 + 8 * TOL_POS;
    }
    ck_assert_msg(ok == 100, "%d of 100 6-D targets reached", ok);
}
END_TEST

/* 5-D: the tool's z axis onto a direction, the rotation about it free. */
START_TEST(hybrid_reaches_axis_targets)
{
    swarmik_robot r;
    swarmik_ik ik;
    swarmik_problem p;
    swarmik_hybrid_config c;
    swarmik_rng rng;
    swarmik_real q[7], pos[3], axis[3];
    double T[4][4], S[4][4], dpe, dot;
    int i, ok = 0;
    swarmik_robot_paper(&r);
    swarmik_hybrid_config_default(&c);
    swarmik_rng_seed(&rng, 71, 72);
    for (i = 0; i < 100; i++) {
        random_q(&rng, &r, q);
        dh_fk(&r, q, T);
        pos[0] = (swarmik_real)T[0][3], pos[1] = (swarmik_real)T[1][3], pos[2] = (swarmik_real)T[2][3];
        axis[0] = (swarmik_real)T[0][2], axis[1] = (swarmik_real)T[1][2], axis[2] = (swarmik_real)T[2][2];
        ck_assert_int_eq(swarmik_ik_init_axis(&ik, &r, pos, axis, SWARMIK_R(SWARMIK_IK_ROT_WEIGHT), &p),
                         SWARMIK_OK);
        c.tol = swarmik_ik_objective_tol(&ik, SWARMIK_R(POSE_TOL), SWARMIK_R(POSE_TOL));
        ck_assert_int_eq(swarmik_hybrid_init(&hyb, &c, &p, (uint64_t)i, NULL), SWARMIK_OK);
        ck_assert_int_eq(swarmik_hybrid_run(&hyb), SWARMIK_DONE);
        ck_assert(swarmik_robot_within_limits(&r, hyb.result.x));
        dh_fk(&r, hyb.result.x, S);
        dpe = sqrt((T[0][3] - S[0][3]) * (T[0][3] - S[0][3]) + (T[1][3] - S[1][3]) * (T[1][3] - S[1][3]) +
                   (T[2][3] - S[2][3]) * (T[2][3] - S[2][3]));
        dot = T[0][2] * S[0][2] + T[1][2] * S[1][2] + T[2][2] * S[2][2];
        {   /* the angle between the z axes by atan2 (acos loses half the digits near 0) */
            double cx = T[1][2] * S[2][2] - T[2][2] * S[1][2], cy = T[2][2] * S[0][2] - T[0][2] * S[2][2];
            double cz = T[0][2] * S[1][2] - T[1][2] * S[0][2];
            double angle = atan2(sqrt(cx * cx + cy * cy + cz * cz), dot);
            ok += dpe <= POSE_TOL * 1.01 + 8 * TOL_POS && angle <= POSE_TOL * 1.01 + 8 * TOL_POS;
        }
    }
    ck_assert_msg(ok == 100, "%d of 100 5-D targets reached", ok);
}
END_TEST

/* The swarm solvers take pose problems too: the objective is position + w angle. */
START_TEST(swarms_on_pose_objective)
{
    swarmik_robot r;
    swarmik_ik ik;
    swarmik_problem p;
    swarmik_solver_config c;
    swarmik_real q[7] = {0.3f, -0.2f, 0.5f, 0.4f, -0.3f, 0.2f, 0.1f}, pos[3], quat[4], pe, re;
    double T[4][4];
    const swarmik_result *res;
    int k;
    swarmik_robot_paper(&r);
    dh_fk(&r, q, T);
    pos[0] = (swarmik_real)T[0][3], pos[1] = (swarmik_real)T[1][3], pos[2] = (swarmik_real)T[2][3];
    to_quat(T, quat);
    ck_assert_int_eq(swarmik_ik_init_pose(&ik, &r, pos, quat, SWARMIK_R(0.2), &p), SWARMIK_OK);
    ck_assert(p.incremental == NULL && p.refine != NULL);
    for (k = 0; k < 3; k++) {
        swarmik_solver_config_default(&c, (swarmik_solver_kind)k);
        if (k == SWARMIK_SOLVER_PSO)
            c.u.pso.max_iterations = 60;
        else
            c.u.abc.max_cycles = 60;
        ck_assert_int_eq(swarmik_solver_init(&sol, &c, &p, 5, NULL), SWARMIK_OK);
        ck_assert_int_eq(swarmik_solver_run(&sol), SWARMIK_DONE);
        res = swarmik_solver_result(&sol);
        swarmik_ik_errors(&ik, res->x, &pe, &re);
        ck_near(res->f, pe + SWARMIK_R(0.2) * re, 8 * TOL_POS);
        ck_assert(swarmik_robot_within_limits(&r, res->x));
        ck_assert(res->f < 0.5);
    }
    /* bad orientations are refused */
    quat[0] = quat[1] = quat[2] = quat[3] = 0;
    ck_assert_int_eq(swarmik_ik_init_pose(&ik, &r, pos, quat, SWARMIK_R(0.2), &p), SWARMIK_EINVAL);
    quat[3] = 1;
    ck_assert_int_eq(swarmik_ik_init_pose(&ik, &r, pos, quat, 0, &p), SWARMIK_EINVAL);
    quat[0] = (swarmik_real)NAN;
    ck_assert_int_eq(swarmik_ik_init_pose(&ik, &r, pos, quat, SWARMIK_R(0.2), &p), SWARMIK_ENOTFINITE);
    /* the tolerance on f that guarantees both */
    quat[0] = 0;
    ck_assert_int_eq(swarmik_ik_init_pose(&ik, &r, pos, quat, SWARMIK_R(0.2), &p), SWARMIK_OK);
    ck_near(swarmik_ik_objective_tol(&ik, SWARMIK_R(1e-3), SWARMIK_R(1e-3)), 2e-4, 1e-9);
    ck_near(swarmik_ik_objective_tol(&ik, SWARMIK_R(1e-4), SWARMIK_R(1e-3)), 1e-4, 1e-9);
}
END_TEST

Suite *pose_suite(void)
{
    Suite *s = suite_create("pose");
    TCase *tc = tcase_create("pose");
    tcase_set_timeout(tc, 60);
    tcase_add_test(tc, rotation_errors_by_hand);
    tcase_add_test(tc, hybrid_reaches_pose_targets);
    tcase_add_test(tc, hybrid_reaches_axis_targets);
    tcase_add_test(tc, swarms_on_pose_objective);
    suite_add_tcase(s, tc);
    return s;
}
