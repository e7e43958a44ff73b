/* test_lookahead.c - a path's window: its checks, its ring, the aliases, a plan near a singular stretch. */
#include <math.h>
#include <string.h>
#include "suites.h"

#define DEG (3.14159265358979323846 / 180)
#define PATH_ROWS 100

/* The KUKA iiwa 14 by its standard DH table (a spherical shoulder and wrist, no elbow offset). */
static void iiwa(swarmik_robot *r)
{
    static const double alpha[7] = {-90, 90, 90, -90, -90, 90, 0};
    static const double d[7] = {0.36, 0, 0.42, 0, 0.4, 0, 0.126};
    static const double lim[7] = {170, 120, 170, 120, 170, 120, 175};
    swarmik_dh t[7];
    int j;
    for (j = 0; j < 7; j++) {
        t[j].a = 0;
        t[j].alpha = (swarmik_real)(alpha[j] * DEG);
        t[j].d = (swarmik_real)d[j];
        t[j].theta_offset = 0;
        t[j].qmin = (swarmik_real)(-lim[j] * DEG);
        t[j].qmax = (swarmik_real)(lim[j] * DEG);
    }
    ck_assert_int_eq(swarmik_robot_init(r, 7, t), SWARMIK_OK);
}

/* mk/singular_path.sh's motion at t (radians): the elbow nearly straight while q2 and q6 pass 0. */
static void motion(double t, swarmik_real q[7])
{
    const double pi = 3.14159265358979323846;
    q[0] = (swarmik_real)((-43.75 + 57.75 * sin(1.7 * pi * t + 2.532)) * DEG);
    q[1] = (swarmik_real)((47.8 + 48.34 * sin(1.468 * pi * t + 1.554)) * DEG);
    q[2] = (swarmik_real)((-22.81 + 58.99 * sin(1.294 * pi * t + 5.93)) * DEG);
    q[3] = (swarmik_real)((0.5 + 60 * (t - 0.684) * (t - 0.684)) * DEG);
    q[4] = (swarmik_real)((6.13 + 2.77 * sin(1.427 * pi * t + 2.672)) * DEG);
    q[5] = (swarmik_real)((30.22 + 46.57 * sin(1.494 * pi * t + 1.07)) * DEG);
    q[6] = (swarmik_real)((-21.71 + 18.66 * sin(1.537 * pi * t + 0.65)) * DEG);
}

static double max_step(const swarmik_real a[7], const swarmik_real b[7])
{
    double m = 0;
    int j;
    for (j = 0; j < 7; j++)
        m = fmax(m, fabs((double)a[j] - (double)b[j]));
    return m;
}

START_TEST(config_checks)
{
    swarmik_lookahead_config c;
    swarmik_config_fault f;
    swarmik_lookahead_config_default(&c);
    ck_assert_int_eq(swarmik_lookahead_config_check(&c, &f), SWARMIK_OK);
    ck_assert_int_eq(c.rows, 32);
    c.rows = 1;
    ck_assert_int_eq(swarmik_lookahead_config_check(&c, &f), SWARMIK_EINVAL);
    ck_assert_str_eq(f.field, "rows");
    c.rows = SWARMIK_LOOKAHEAD_ROWS + 1;
    ck_assert_int_eq(swarmik_lookahead_config_check(&c, &f), SWARMIK_ETOOBIG);
    swarmik_lookahead_config_default(&c);
    c.radius = c.spacing / 2;
    ck_assert_int_eq(swarmik_lookahead_config_check(&c, &f), SWARMIK_EINVAL);
    ck_assert_str_eq(f.field, "radius");
    swarmik_lookahead_config_default(&c);
    c.spacing = (swarmik_real)NAN;
    ck_assert_int_eq(swarmik_lookahead_config_check(&c, &f), SWARMIK_EINVAL);
    ck_assert_str_eq(f.field, "spacing");
    swarmik_lookahead_config_default(&c);
    c.gain = SWARMIK_R(0.5);
    ck_assert_int_eq(swarmik_lookahead_config_check(&c, &f), SWARMIK_EINVAL);
    ck_assert_str_eq(f.field, "gain");
    swarmik_lookahead_config_default(&c);
    c.tol_rot = 0;
    ck_assert_int_eq(swarmik_lookahead_config_check(&c, &f), SWARMIK_EINVAL);
    ck_assert_str_eq(f.field, "tol_rot");
    ck_assert_int_eq(swarmik_lookahead_config_check(NULL, NULL), SWARMIK_EINVAL);
}
END_TEST

/* The flips found at init: the shoulder (1-3), the elbow (3-5) and the wrist (5-7) only. */
START_TEST(aliases_of_a_spherical_shoulder_and_wrist)
{
    static swarmik_lookahead la;
    swarmik_lookahead_config c;
    swarmik_robot r;
    swarmik_real bad[7] = {0, 0, 0, 0, 0, 0, (swarmik_real)NAN};
    iiwa(&r);
    swarmik_lookahead_config_default(&c);
    ck_assert_int_eq(swarmik_lookahead_init(NULL, &r, &c, NULL), SWARMIK_EINVAL);
    ck_assert_int_eq(swarmik_lookahead_init(&la, &r, &c, bad), SWARMIK_ENOTFINITE);
    ck_assert_int_eq(swarmik_lookahead_init(&la, &r, &c, NULL), SWARMIK_OK);
    ck_assert_uint_eq(la.aliases, (1u << 0) | (1u << 2) | (1u << 4));
    ck_assert_ptr_null(swarmik_lookahead_start(&la));
}
END_TEST

/* Rows in and out in order; a position target (a 4-D self-motion) is never planned. */
START_TEST(ring)
{
    static swarmik_lookahead la;
    swarmik_lookahead_config c;
    swarmik_robot r;
    swarmik_ik ik;
    swarmik_problem p;
    swarmik_real t[3] = {SWARMIK_R(0.3), SWARMIK_R(0.2), SWARMIK_R(0.5)}, q[7], out[7];
    int i, j, changed;
    iiwa(&r);
    ck_assert_int_eq(swarmik_ik_init(&ik, &r, t, &p), SWARMIK_OK);
    swarmik_lookahead_config_default(&c);
    c.rows = 4;
    for (j = 0; j < 7; j++)
        q[j] = 0;
    ck_assert_int_eq(swarmik_lookahead_init(&la, &r, &c, q), SWARMIK_OK);
    ck_assert_ptr_eq(swarmik_lookahead_start(&la), la.anchor);
    ck_assert_int_eq(swarmik_lookahead_pop(&la, out, &changed), SWARMIK_EINVAL);
    for (i = 0; i < 10; i++) {
        for (j = 0; j < 7; j++)
            q[j] = (swarmik_real)(i * (i % 3 == 0 ? 30 : 1)) * SWARMIK_R(0.01); /* jumps too */
        if (swarmik_lookahead_full(&la)) {
            ck_assert_int_eq(swarmik_lookahead_push(&la, &ik, q), SWARMIK_EINVAL);
            ck_assert_int_eq(swarmik_lookahead_pop(&la, out, &changed), SWARMIK_OK);
            ck_assert_int_eq(changed, 0);
            ck_near(out[0], (swarmik_real)((i - 4) * ((i - 4) % 3 == 0 ? 30 : 1)) * SWARMIK_R(0.01), 0);
        }
        ck_assert_int_eq(swarmik_lookahead_push(&la, &ik, q), SWARMIK_OK);
        ck_near(swarmik_lookahead_start(&la)[6], q[6], 0);
    }
    ck_assert_int_eq(swarmik_lookahead_count(&la), 4);
    ck_assert_int_eq(la.plans, 0);
    q[0] = (swarmik_real)NAN;
    ck_assert_int_eq(swarmik_lookahead_pop(&la, out, NULL), SWARMIK_OK);
    ck_assert_int_eq(swarmik_lookahead_push(&la, &ik, q), SWARMIK_ENOTFINITE);
}
END_TEST

/*
 * Follow PATH_ROWS poses of the singular motion (t in [0.5, 0.8]) with nearest warm starts,
 * with a window of rows (0: none); the answers given out into ans, the plans made.
 */
static long follow(const swarmik_robot *r, int rows, swarmik_real ans[][7])
{
    static swarmik_ik_session s;
    static swarmik_lookahead la;
    swarmik_lookahead_config c;
    swarmik_real q0[7];
    int i, j, k = 0;
    swarmik_lookahead_config_default(&c);
    c.rows = rows > 0 ? rows : 2;
    motion(0.5, q0);
    ck_assert_int_eq(swarmik_lookahead_init(&la, r, &c, q0), SWARMIK_OK);
    for (i = 0; i < PATH_ROWS; i++) {
        swarmik_ik_request req;
        swarmik_real q[7], T[16];
        const swarmik_real *st = rows > 0 ? swarmik_lookahead_start(&la) : k > 0 ? ans[k - 1] : q0;
        motion(0.5 + 0.3 * i / (PATH_ROWS - 1), q);
        swarmik_fk_pose(r, q, T);
        swarmik_ik_request_default(&req, SWARMIK_SOLVER_HYBRID);
        req.mode = SWARMIK_IK_POSE;
        req.position[0] = T[3], req.position[1] = T[7], req.position[2] = T[11];
        swarmik_transform_quat(T, req.orientation);
        req.start.has_start = 1;
        req.start.prefer = SWARMIK_PREFER_NEAREST;
        for (j = 0; j < 7; j++)
            req.start.q[j] = st[j];
        req.seed = (uint64_t)i + 1;
        ck_assert_int_eq(swarmik_ik_session_init(&s, r, &req), SWARMIK_OK);
        ck_assert_int_eq(swarmik_ik_session_run(&s), SWARMIK_DONE);
        if (rows == 0) {
            memcpy(ans[k++], swarmik_ik_session_result(&s)->q, sizeof ans[0]);
            continue;
        }
        if (swarmik_lookahead_full(&la))
            ck_assert_int_eq(swarmik_lookahead_pop(&la, ans[k++], NULL), SWARMIK_OK);
        ck_assert_int_eq(swarmik_lookahead_push(&la, &s.ik, swarmik_ik_session_result(&s)->q), SWARMIK_OK);
    }
    while (swarmik_lookahead_count(&la) > 0)
        ck_assert_int_eq(swarmik_lookahead_pop(&la, ans[k++], NULL), SWARMIK_OK);
    ck_assert_int_eq(k, PATH_ROWS);
    return la.plans;
}

/* The answers' worst step (the first from the motion's start), each checked on its pose. */
static double worst_step(const swarmik_robot *r, swarmik_real ans[][7], double tol)
{
    swarmik_real q0[7], q[7];
    double w = 0;
    int i;
    motion(0.5, q0);
    for (i = 0; i < PATH_ROWS; i++) {
        swarmik_real T[16], A[16];
        int e;
        motion(0.5 + 0.3 * i / (PATH_ROWS - 1), q);
        swarmik_fk_pose(r, q, T);
        swarmik_fk_pose(r, ans[i], A);
        for (e = 0; e < 12; e++)
            ck_near(A[e], T[e], tol);
        ck_assert(swarmik_robot_within_limits(r, ans[i]));
        w = fmax(w, max_step(i > 0 ? ans[i - 1] : q0, ans[i]));
    }
    return w;
}

START_TEST(singular_stretch)
{
    static swarmik_real alone[PATH_ROWS][7], held[PATH_ROWS][7], again[PATH_ROWS][7];
    swarmik_robot r;
    swarmik_real a[7], b[7];
    double gen = 0, w_alone, w_held;
    int i;
    iiwa(&r);
    for (i = 1; i < PATH_ROWS; i++) {
        motion(0.5 + 0.3 * (i - 1) / (PATH_ROWS - 1), a);
        motion(0.5 + 0.3 * i / (PATH_ROWS - 1), b);
        gen = fmax(gen, max_step(a, b));
    }
    (void)follow(&r, 0, alone);
    ck_assert_int_gt(follow(&r, 32, held), 0);
    w_alone = worst_step(&r, alone, 10 * TOL_POS + 1e-9);
    w_held = worst_step(&r, held, 10 * TOL_POS + 1e-9);
#ifndef SWARMIK_REAL_FLOAT
    /* the follower alone jumps on this arm too; the window keeps within 3x the motion's step */
    ck_assert_msg(w_alone > 3 * gen, "alone %g deg, motion %g", w_alone / DEG, gen / DEG);
    ck_assert_msg(w_held <= 3 * gen, "held %g deg, motion %g", w_held / DEG, gen / DEG);
#else
    (void)w_alone, (void)w_held; /* single precision: not the 3x rule (docs/cli.md) */
#endif
    (void)follow(&r, 32, again);
    ck_assert_int_eq(memcmp(held, again, sizeof held), 0);
}
END_TEST

Suite *lookahead_suite(void)
{
    Suite *s = suite_create("lookahead");
    TCase *tc = tcase_create("core");
    tcase_add_test(tc, config_checks);
    tcase_add_test(tc, aliases_of_a_spherical_shoulder_and_wrist);
    tcase_add_test(tc, ring);
    tcase_add_test(tc, singular_stretch);
    suite_add_tcase(s, tc);
    return s;
}
