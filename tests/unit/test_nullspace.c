/*
 * test_nullspace.c - preferences on pose, axis and position targets (nullspace.h):
 * the manipulability against a Jacobian made here (central differences of an
 * FK written here), and nearest / center / manipulability against none.
 */
#include <math.h>
#include <string.h>
#include "suites.h"

#ifdef SWARMIK_REAL_FLOAT
#define NS_TOL 5e-5   /* the solves' tolerances */
#define W_REL 2e-3    /* manipulability, relative */
#else
#define NS_TOL 1e-9
#define W_REL 1e-7
#endif
#define DEG (3.14159265358979323846 / 180)

/* The paper's arm by its DH table (Eq. 1), in double, 4x4 row-major: apart from the library. */
static void dh_fk(const double q[7], double T[4][4])
{
    const swarmik_dh *tab = swarmik_paper_table();
    double M[4][4];
    int i, a, b, k;
    for (a = 0; a < 4; a++)
        for (b = 0; b < 4; b++)
            T[a][b] = a == b;
    for (i = 0; i < SWARMIK_PAPER_JOINTS; i++) {
        double th = q[i] + (double)tab[i].theta_offset, al = (double)tab[i].alpha;
        double ct = cos(th), st = sin(th), ca = cos(al), sa = sin(al);
        double A[4][4] = {{ct, -st * ca, st * sa, (double)tab[i].a * ct},
                          {st, ct * ca, -ct * sa, (double)tab[i].a * st},
                          {0, sa, ca, (double)tab[i].d},
                          {0, 0, 0, 1}};
        for (a = 0; a < 4; a++)
            for (b = 0; b < 4; b++) {
                M[a][b] = 0;
                for (k = 0; k < 4; k++)
                    M[a][b] += T[a][k] * A[k][b];
            }
        memcpy(T, M, sizeof M);
    }
}

/*
 * The task Jacobian by central differences of dh_fk: rows 0-2 dp/dq, rows
 * 3-5 the angular velocity (the skew part of dR R^T); rows 3-4 of an axis
 * task are it dotted with the tool's x and y axes.  m rows (3, 5, 6).
 */
static void fd_jacobian(const double q[7], int m, double J[6][7])
{
    const double h = 1e-6;
    double T[4][4], Tp[4][4], Tm[4][4], qq[7], dR[3][3], W[3][3], w[3];
    int i, r, c, k;
    dh_fk(q, T);
    for (i = 0; i < 7; i++) {
        memcpy(qq, q, sizeof qq);
        qq[i] = q[i] + h;
        dh_fk(qq, Tp);
        qq[i] = q[i] - h;
        dh_fk(qq, Tm);
        for (r = 0; r < 3; r++) {
            J[r][i] = (Tp[r][3] - Tm[r][3]) / (2 * h);
            for (c = 0; c < 3; c++)
                dR[r][c] = (Tp[r][c] - Tm[r][c]) / (2 * h);
        }
        for (r = 0; r < 3; r++) /* W = dR R^T, skew */
            for (c = 0; c < 3; c++) {
                W[r][c] = 0;
                for (k = 0; k < 3; k++)
                    W[r][c] += dR[r][k] * T[c][k];
            }
        w[0] = (W[2][1] - W[1][2]) / 2, w[1] = (W[0][2] - W[2][0]) / 2, w[2] = (W[1][0] - W[0][1]) / 2;
        if (m == 6)
            for (r = 0; r < 3; r++)
                J[3 + r][i] = w[r];
        else if (m == 5)
            for (r = 0; r < 2; r++) /* the tool's x (r = 0) and y (r = 1) axes: columns of R */
                J[3 + r][i] = w[0] * T[0][r] + w[1] * T[1][r] + w[2] * T[2][r];
    }
}

/* sqrt(det(J J^T)) by Gaussian elimination with partial pivoting, in double. */
static double fd_manipulability(const double q[7], int m)
{
    double J[6][7], A[6][6], det = 1;
    int r, c, k, p;
    fd_jacobian(q, m, J);
    for (r = 0; r < m; r++)
        for (c = 0; c < m; c++) {
            A[r][c] = 0;
            for (k = 0; k < 7; k++)
                A[r][c] += J[r][k] * J[c][k];
        }
    for (c = 0; c < m; c++) {
        for (p = c, r = c + 1; r < m; r++)
            if (fabs(A[r][c]) > fabs(A[p][c]))
                p = r;
        if (p != c)
            for (k = 0, det = -det; k < m; k++) {
                double t = A[c][k];
                A[c][k] = A[p][k], A[p][k] = t;
            }
        det *= A[c][c];
        for (r = c + 1; r < m; r++)
            for (k = m - 1; k >= c; k--)
                A[r][k] -= A[r][c] / A[c][c] * A[c][k];
    }
    return det > 0 ? sqrt(det) : 0;
}

static void random_q(swarmik_rng *rng, const swarmik_robot *r, swarmik_real q[])
{
    int j;
    for (j = 0; j < r->n; j++)
        q[j] = swarmik_rng_range(rng, r->joint[j].qmin, r->joint[j].qmax);
}

/* The pose (or axis: the tool's z) of q by dh_fk, as a request's target. */
static void target_of(const swarmik_real q[7], swarmik_ik_mode mode, swarmik_ik_request *req)
{
    double qd[7], T[4][4], tr, s;
    int i;
    for (i = 0; i < 7; i++)
        qd[i] = (double)q[i];
    dh_fk(qd, T);
    req->mode = mode;
    for (i = 0; i < 3; i++)
        req->position[i] = (swarmik_real)T[i][3];
    if (mode == SWARMIK_IK_AXIS) {
        for (i = 0; i < 3; i++)
            req->orientation[i] = (swarmik_real)T[i][2];
        req->orientation[3] = 0;
        return;
    }
    /* a quaternion of R (w >= 1/2 is not needed: the rotations here are any) */
    tr = T[0][0] + T[1][1] + T[2][2];
    if (tr > 0) {
        s = 2 * sqrt(tr + 1);
        req->orientation[3] = (swarmik_real)(s / 4);
        req->orientation[0] = (swarmik_real)((T[2][1] - T[1][2]) / s);
        req->orientation[1] = (swarmik_real)((T[0][2] - T[2][0]) / s);
        req->orientation[2] = (swarmik_real)((T[1][0] - T[0][1]) / s);
    } else if (T[0][0] > T[1][1] && T[0][0] > T[2][2]) {
        s = 2 * sqrt(1 + T[0][0] - T[1][1] - T[2][2]);
        req->orientation[0] = (swarmik_real)(s / 4);
        req->orientation[1] = (swarmik_real)((T[0][1] + T[1][0]) / s);
        req->orientation[2] = (swarmik_real)((T[0][2] + T[2][0]) / s);
        req->orientation[3] = (swarmik_real)((T[2][1] - T[1][2]) / s);
    } else if (T[1][1] > T[2][2]) {
        s = 2 * sqrt(1 + T[1][1] - T[0][0] - T[2][2]);
        req->orientation[1] = (swarmik_real)(s / 4);
        req->orientation[0] = (swarmik_real)((T[0][1] + T[1][0]) / s);
        req->orientation[2] = (swarmik_real)((T[1][2] + T[2][1]) / s);
        req->orientation[3] = (swarmik_real)((T[0][2] - T[2][0]) / s);
    } else {
        s = 2 * sqrt(1 + T[2][2] - T[0][0] - T[1][1]);
        req->orientation[2] = (swarmik_real)(s / 4);
        req->orientation[0] = (swarmik_real)((T[0][2] + T[2][0]) / s);
        req->orientation[1] = (swarmik_real)((T[1][2] + T[2][1]) / s);
        req->orientation[3] = (swarmik_real)((T[1][0] - T[0][1]) / s);
    }
}

/* The library's measure against the Jacobian made here, for all three kinds of target. */
START_TEST(manipulability_against_differences)
{
    static const swarmik_ik_mode modes[3] = {SWARMIK_IK_POSITION, SWARMIK_IK_AXIS, SWARMIK_IK_POSE};
    static const int rows[3] = {3, 5, 6};
    swarmik_robot r;
    swarmik_ik ik;
    swarmik_problem p;
    swarmik_ik_request req;
    swarmik_rng rng;
    swarmik_real q[7];
    double qd[7];
    int i, k, j, checked = 0;
    swarmik_robot_paper(&r);
    swarmik_rng_seed(&rng, 71, 72);
    swarmik_ik_request_default(&req, SWARMIK_SOLVER_HYBRID);
    for (i = 0; i < 40; i++) {
        random_q(&rng, &r, q);
        for (j = 0; j < 7; j++)
            qd[j] = (double)q[j];
        for (k = 0; k < 3; k++) {
            double want = fd_manipulability(qd, rows[k]), got;
            target_of(q, modes[k], &req);
            if (k == 0)
                ck_assert_int_eq(swarmik_ik_init(&ik, &r, req.position, &p), SWARMIK_OK);
            else if (k == 1)
                ck_assert_int_eq(swarmik_ik_init_axis(&ik, &r, req.position, req.orientation,
                                                      SWARMIK_R(0.2), &p), SWARMIK_OK);
            else
                ck_assert_int_eq(swarmik_ik_init_pose(&ik, &r, req.position, req.orientation,
                                                      SWARMIK_R(0.2), &p), SWARMIK_OK);
            got = (double)swarmik_ik_manipulability(&ik, q);
            ck_assert_msg(fabs(got - want) <= W_REL * want + 1e-9,
                          "target %d rows %d: manipulability %.17g, by differences %.17g", i,
                          rows[k], got, want);
            ck_near(swarmik_preference_value(&ik, SWARMIK_PREFER_MANIPULABILITY, NULL, q), got, 0);
            checked += want > 1e-4;
        }
    }
    ck_assert_int_ge(checked, 100); /* not all near zero: the comparison means something */
}
END_TEST

static swarmik_ik_session ses;

/* One hybrid solve of req; the answer into out. */
static void solve(const swarmik_robot *r, const swarmik_ik_request *req, swarmik_ik_result *out)
{
    ck_assert_int_eq(swarmik_ik_session_init(&ses, r, req), SWARMIK_OK);
    ck_assert_int_eq(swarmik_ik_session_run(&ses), SWARMIK_DONE);
    *out = *swarmik_ik_session_result(&ses);
}

static double distance_to(const swarmik_real a[], const swarmik_real b[], int n)
{
    double s = 0;
    int j;
    for (j = 0; j < n; j++)
        s += ((double)a[j] - (double)b[j]) * ((double)a[j] - (double)b[j]);
    return sqrt(s);
}

/*
 * A 7-DOF arm on 6-D targets, started 30 degrees off an answer in every joint:
 * nearest never ends farther from the start than none, ends nearer on most,
 * and every answer stays within the tolerances (checked by dh_fk too).
 */
START_TEST(nearest_on_pose_targets)
{
    swarmik_robot r;
    swarmik_ik_request req;
    swarmik_ik_result none, near;
    swarmik_rng rng;
    swarmik_real q[7];
    double sum_none = 0, sum_near = 0;
    int i, j, nearer = 0;
    swarmik_robot_paper(&r);
    swarmik_rng_seed(&rng, 81, 82);
    swarmik_ik_request_default(&req, SWARMIK_SOLVER_HYBRID);
    req.tol = req.tol_rot = SWARMIK_R(NS_TOL);
    for (i = 0; i < 40; i++) {
        random_q(&rng, &r, q);
        target_of(q, SWARMIK_IK_POSE, &req);
        req.start.has_start = 1;
        for (j = 0; j < 7; j++) { /* 30 degrees off, the way that stays within the limits */
            swarmik_real off = (swarmik_real)(30 * DEG) * (swarmik_rng_unit(&rng) < 0.5 ? -1 : 1);
            req.start.q[j] = q[j] + off;
            if (req.start.q[j] < r.joint[j].qmin || req.start.q[j] > r.joint[j].qmax)
                req.start.q[j] = q[j] - off;
        }
        req.seed = (uint64_t)i + 1;
        req.start.prefer = SWARMIK_PREFER_NONE;
        solve(&r, &req, &none);
        req.start.prefer = SWARMIK_PREFER_NEAREST;
        solve(&r, &req, &near);
        ck_assert_int_eq(none.verdict, SWARMIK_IK_OK);
        ck_assert_msg(near.verdict == SWARMIK_IK_OK && near.error <= req.tol &&
                          near.rot_error <= req.tol_rot,
                      "target %d: nearest %s, errors %g m %g rad", i,
                      swarmik_ik_verdict_name(near.verdict), (double)near.error,
                      (double)near.rot_error);
        ck_assert(swarmik_robot_within_limits(&r, near.q));
        {
            double d0 = distance_to(none.q, req.start.q, 7), d1 = distance_to(near.q, req.start.q, 7);
            double T[4][4], qd[7], pe;
            ck_assert_msg(d1 <= d0 + 1e-6, "target %d: nearest %.9g rad from the start, none %.9g",
                          i, d1, d0);
            nearer += d1 < d0 - 1e-3;
            sum_none += d0;
            sum_near += d1;
            for (j = 0; j < 7; j++)
                qd[j] = (double)near.q[j];
            dh_fk(qd, T);
            pe = sqrt((T[0][3] - req.position[0]) * (T[0][3] - req.position[0]) +
                      (T[1][3] - req.position[1]) * (T[1][3] - req.position[1]) +
                      (T[2][3] - req.position[2]) * (T[2][3] - req.position[2]));
            ck_assert_msg(pe <= 2 * NS_TOL, "target %d: %g m by the FK here", i, pe);
        }
    }
    ck_assert_msg(nearer >= 20 && sum_near < sum_none,
                  "nearest nearer on %d of 40 (mean %.4g rad against none's %.4g)", nearer,
                  sum_near / 40, sum_none / 40);
}
END_TEST

/*
 * manipulability and center on a 7-DOF arm: pose, axis and position targets
 * solved cold; the preferred answer's measure is never worse than none's,
 * better on most, and the answer within the tolerances.
 */
START_TEST(manipulability_and_center_improve)
{
    static const swarmik_ik_mode modes[3] = {SWARMIK_IK_POSITION, SWARMIK_IK_AXIS, SWARMIK_IK_POSE};
    static const swarmik_prefer prefs[2] = {SWARMIK_PREFER_MANIPULABILITY, SWARMIK_PREFER_CENTER};
    swarmik_robot r;
    swarmik_ik_request req;
    swarmik_ik_result none, pref;
    swarmik_rng rng;
    swarmik_real q[7];
    int i, k, m, better[2][3] = {{0, 0, 0}, {0, 0, 0}};
    swarmik_robot_paper(&r);
    swarmik_rng_seed(&rng, 91, 92);
    swarmik_ik_request_default(&req, SWARMIK_SOLVER_HYBRID);
    req.tol = req.tol_rot = SWARMIK_R(NS_TOL);
    for (i = 0; i < 12; i++) {
        random_q(&rng, &r, q);
        for (m = 0; m < 3; m++) {
            target_of(q, modes[m], &req);
            req.seed = (uint64_t)i + 1;
            req.start.prefer = SWARMIK_PREFER_NONE;
            solve(&r, &req, &none);
            if (none.verdict != SWARMIK_IK_OK)
                continue;
            for (k = 0; k < 2; k++) {
                double v0 = (double)swarmik_preference_value(&ses.ik, prefs[k], NULL, none.q), v1;
                req.start.prefer = prefs[k];
                solve(&r, &req, &pref);
                ck_assert_msg(pref.verdict == SWARMIK_IK_OK, "target %d mode %d prefer %d: %s", i,
                              m, k, swarmik_ik_verdict_name(pref.verdict));
                ck_assert(pref.error <= req.tol && pref.rot_error <= req.tol_rot);
                v1 = (double)swarmik_preference_value(&ses.ik, prefs[k], NULL, pref.q);
                if (prefs[k] == SWARMIK_PREFER_MANIPULABILITY) {
                    ck_assert_msg(v1 >= v0 * (1 - 1e-6), "manipulability fell: %g < %g", v1, v0);
                    better[k][m] += v1 > v0 * 1.01;
                } else {
                    ck_assert_msg(v1 <= v0 * (1 + 1e-6) + 1e-9, "center farther: %g > %g", v1, v0);
                    better[k][m] += v1 < v0 * 0.99;
                }
            }
        }
    }
    for (k = 0; k < 2; k++)
        for (m = 0; m < 3; m++)
            ck_assert_msg(better[k][m] >= 6, "prefer %d mode %d: better on %d of 12", k, m,
                          better[k][m]);
}
END_TEST

/* A 6-DOF arm on a pose has no null space: the answer comes back as given; and the argument rules. */
START_TEST(no_null_space_and_arguments)
{
    swarmik_dh tab[6];
    swarmik_robot r6, r;
    swarmik_ik ik;
    swarmik_problem p;
    swarmik_refine_config cfg;
    swarmik_refine_result rr;
    swarmik_real q[7] = {0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7}, q0[7], ref[7] = {0}, scale[7];
    swarmik_real pos[3] = {0.3, 0.2, 0.5}, quat[4] = {0, 0, 0, 1};
    int j;
    memcpy(tab, swarmik_paper_table(), sizeof tab);
    ck_assert_int_eq(swarmik_robot_init(&r6, 6, tab), SWARMIK_OK);
    swarmik_refine_config_default(&cfg);
    for (j = 0; j < 7; j++)
        scale[j] = 1;
    ck_assert_int_eq(swarmik_ik_init_pose(&ik, &r6, pos, quat, SWARMIK_R(0.2), &p), SWARMIK_OK);
    memcpy(q0, q, sizeof q0);
    ck_assert_int_eq(swarmik_nullspace_prefer(&ik, q, SWARMIK_PREFER_NEAREST, ref, scale, &cfg, &rr),
                     SWARMIK_OK);
    ck_assert(memcmp(q, q0, sizeof q) == 0);
    ck_assert_int_eq(swarmik_nullspace_prefer(&ik, q, SWARMIK_PREFER_MANIPULABILITY, NULL, NULL,
                                              &cfg, &rr), SWARMIK_OK);
    ck_assert(memcmp(q, q0, sizeof q) == 0);
    swarmik_robot_paper(&r);
    ck_assert_int_eq(swarmik_ik_init_pose(&ik, &r, pos, quat, SWARMIK_R(0.2), &p), SWARMIK_OK);
    ck_assert_int_eq(swarmik_nullspace_prefer(&ik, q, SWARMIK_PREFER_NONE, ref, scale, &cfg, &rr),
                     SWARMIK_EINVAL);
    ck_assert_int_eq(swarmik_nullspace_prefer(&ik, q, (swarmik_prefer)9, ref, scale, &cfg, &rr),
                     SWARMIK_EINVAL);
    ck_assert_int_eq(swarmik_nullspace_prefer(&ik, q, SWARMIK_PREFER_NEAREST, NULL, scale, &cfg, &rr),
                     SWARMIK_EINVAL);
    ck_assert_int_eq(swarmik_nullspace_prefer(NULL, q, SWARMIK_PREFER_NEAREST, ref, scale, &cfg, &rr),
                     SWARMIK_EINVAL);
    ck_assert_int_eq(swarmik_nullspace_prefer(&ik, q, SWARMIK_PREFER_CENTER, ref, scale, NULL, &rr),
                     SWARMIK_EINVAL);
    scale[2] = 0;
    ck_assert_int_eq(swarmik_nullspace_prefer(&ik, q, SWARMIK_PREFER_CENTER, ref, scale, &cfg, &rr),
                     SWARMIK_EINVAL);
    scale[2] = 1;
    ref[1] = (swarmik_real)NAN;
    ck_assert_int_eq(swarmik_nullspace_prefer(&ik, q, SWARMIK_PREFER_CENTER, ref, scale, &cfg, &rr),
                     SWARMIK_ENOTFINITE);
    q[3] = (swarmik_real)INFINITY;
    ck_assert_int_eq(swarmik_nullspace_prefer(&ik, q, SWARMIK_PREFER_MANIPULABILITY, NULL, NULL,
                                              &cfg, &rr), SWARMIK_ENOTFINITE);
    /* the values: nearest and center by hand */
    q[3] = 0.4;
    ck_near(swarmik_preference_value(&ik, SWARMIK_PREFER_NEAREST, q0, q), 0, 0);
    ck_near(swarmik_preference_value(&ik, SWARMIK_PREFER_NONE, q0, q), 0, 0);
    ck_near(swarmik_preference_value(&ik, SWARMIK_PREFER_NEAREST, NULL, q), 0, 0);
    q[0] += SWARMIK_R(0.3);
    q[1] -= SWARMIK_R(0.4);
    ck_near(swarmik_preference_value(&ik, SWARMIK_PREFER_NEAREST, q0, q), 0.5, 8 * TOL_POS);
    {
        double h = 0;
        for (j = 0; j < 7; j++) {
            double w = (double)r.joint[j].qmax - (double)r.joint[j].qmin;
            double d = ((double)q[j] - ((double)r.joint[j].qmin + w / 2)) / w;
            h += d * d;
        }
        ck_near(swarmik_preference_value(&ik, SWARMIK_PREFER_CENTER, NULL, q), sqrt(h), 8 * TOL_POS);
    }
}
END_TEST

Suite *nullspace_suite(void)
{
    Suite *s = suite_create("nullspace");
    TCase *tc = tcase_create("measure");
    tcase_add_test(tc, manipulability_against_differences);
    tcase_add_test(tc, no_null_space_and_arguments);
    suite_add_tcase(s, tc);
    tc = tcase_create("preferences");
    tcase_set_timeout(tc, 120);
    tcase_add_test(tc, nearest_on_pose_targets);
    tcase_add_test(tc, manipulability_and_center_improve);
    suite_add_tcase(s, tc);
    return s;
}
