/*
 * test_solutions.c - the solution set (solutions.h) against answers derived apart.
 *
 * A planar two-link arm (links 0.3 m, joints about z) reaches (x, y) with exactly two
 * answers, elbow up and down: q2 = +-acos((x^2 + y^2 - a1^2 - a2^2) / (2 a1 a2)),
 * q1 = atan2(y, x) - atan2(a2 sin q2, a1 + a2 cos q2).  With a first joint of +-2 pi,
 * each answer has one alias a whole turn away.
 */
#include <math.h>
#include <string.h>
#include "suites.h"

static swarmik_solutions set; /* large: static */
#define PI_ 3.14159265358979323846

static void two_link(swarmik_robot *robot, double span)
{
    swarmik_robot_def def;
    int j;
    memset(&def, 0, sizeof def);
    def.n = 2;
    for (j = 0; j < 2; j++) {
        def.joint[j].dh.a = SWARMIK_R(0.3);
        def.joint[j].dh.qmin = (swarmik_real)(j == 0 ? -span : -3.0);
        def.joint[j].dh.qmax = (swarmik_real)(j == 0 ? span : 3.0);
    }
    ck_assert_int_eq(swarmik_robot_build(robot, &def), SWARMIK_OK);
}

/* The closed form's answer k (0: elbow one way, 1: the other). */
static void closed_form(double x, double y, int k, double q[2])
{
    double c2 = (x * x + y * y - 0.18) / 0.18;
    q[1] = (k == 0 ? 1 : -1) * acos(c2);
    q[0] = atan2(y, x) - atan2(0.3 * sin(q[1]), 0.3 + 0.3 * cos(q[1]));
}

/* Which closed-form answer r is, modulo whole turns of joint 1 (to 1e-6 rad): 0, 1 or -1. */
static int which(const swarmik_ik_result *r, double x, double y)
{
    int k;
    for (k = 0; k < 2; k++) {
        double q[2], d0, d1;
        closed_form(x, y, k, q);
        d0 = fmod(fabs((double)r->q[0] - q[0]) + 3.14159265358979323846, 2 * 3.14159265358979323846) -
             3.14159265358979323846;
        d1 = (double)r->q[1] - q[1];
        if (fabs(d0) < 1e-4 && fabs(d1) < 1e-4)
            return k;
    }
    return -1;
}

static void request(swarmik_ik_request *req, double x, double y)
{
    swarmik_ik_request_default(req, SWARMIK_SOLVER_HYBRID);
    req->position[0] = (swarmik_real)x;
    req->position[1] = (swarmik_real)y;
    req->tol = SWARMIK_R(SWARMIK_DEFAULT_TOL) * 10;
}

START_TEST(test_both_elbows)
{
    swarmik_robot robot;
    swarmik_ik_request req;
    swarmik_solutions_config cfg;
    int seen[2] = {0, 0}, k;
    two_link(&robot, 3.0);
    request(&req, 0.4, 0.2);
    swarmik_solutions_config_default(&cfg);
    cfg.max_solutions = 4;
    ck_assert_int_eq(swarmik_solutions_init(&set, &robot, &req, &cfg), SWARMIK_OK);
    ck_assert_int_eq(swarmik_solutions_count(&set), 0); /* not finished */
    ck_assert_ptr_null(swarmik_solutions_get(&set, 0));
    ck_assert_int_eq(swarmik_solutions_run(&set), SWARMIK_DONE);
    ck_assert_int_eq(swarmik_solutions_count(&set), 2);
    for (k = 0; k < 2; k++) {
        const swarmik_ik_result *r = swarmik_solutions_get(&set, k);
        int w = which(r, 0.4, 0.2);
        ck_assert_int_eq(r->verdict, SWARMIK_IK_OK);
        ck_assert_int_ge(w, 0);
        seen[w]++;
    }
    ck_assert(seen[0] == 1 && seen[1] == 1);
    ck_assert_ptr_null(swarmik_solutions_get(&set, 2));
    ck_assert_int_eq(swarmik_solutions_step(&set), SWARMIK_DONE);
}
END_TEST

/* Joint 1 spans +-2 pi: with aliases each elbow's answer and its alias, 4 in all. */
START_TEST(test_aliases)
{
    swarmik_robot robot;
    swarmik_ik_request req;
    swarmik_solutions_config cfg;
    int k, j;
    two_link(&robot, 2 * 3.14159265358979323846);
    request(&req, 0.4, 0.2);
    swarmik_solutions_config_default(&cfg);
    ck_assert_int_eq(swarmik_solutions_init(&set, &robot, &req, &cfg), SWARMIK_OK);
    ck_assert_int_eq(swarmik_solutions_run(&set), SWARMIK_DONE);
    ck_assert_int_eq(swarmik_solutions_count(&set), 2); /* modulo a turn: the same two */
    cfg.aliases = 1;
    ck_assert_int_eq(swarmik_solutions_init(&set, &robot, &req, &cfg), SWARMIK_OK);
    ck_assert_int_eq(swarmik_solutions_run(&set), SWARMIK_DONE);
    ck_assert_int_eq(swarmik_solutions_count(&set), 4);
    for (k = 0; k < 4; k++) {
        const swarmik_ik_result *r = swarmik_solutions_get(&set, k);
        ck_assert_int_ge(which(r, 0.4, 0.2), 0);
        ck_assert(swarmik_robot_within_limits(&robot, r->q));
        for (j = 0; j < k; j++) /* pairwise a joint apart by >= 10 degrees, no modulo */
            ck_assert(fabs((double)(r->q[0] - swarmik_solutions_get(&set, j)->q[0])) >= 0.17 ||
                      fabs((double)(r->q[1] - swarmik_solutions_get(&set, j)->q[1])) >= 0.17);
    }
    cfg.max_solutions = 3; /* a table of 3: the fourth is left out */
    ck_assert_int_eq(swarmik_solutions_init(&set, &robot, &req, &cfg), SWARMIK_OK);
    ck_assert_int_eq(swarmik_solutions_run(&set), SWARMIK_DONE);
    ck_assert_int_eq(swarmik_solutions_count(&set), 3);
}
END_TEST

/* Beyond reach: no answer is ok; the best one is the table's only entry, with its verdict. */
START_TEST(test_unreachable_keeps_the_best)
{
    swarmik_robot robot;
    swarmik_ik_request req;
    swarmik_solutions_config cfg;
    const swarmik_ik_result *r;
    two_link(&robot, 3.0);
    request(&req, 0.8, 0.0);
    swarmik_solutions_config_default(&cfg);
    cfg.patience = 2;
    ck_assert_int_eq(swarmik_solutions_init(&set, &robot, &req, &cfg), SWARMIK_OK);
    ck_assert_int_eq(swarmik_solutions_run(&set), SWARMIK_DONE);
    ck_assert_int_eq(swarmik_solutions_count(&set), 1);
    r = swarmik_solutions_get(&set, 0);
    ck_assert_int_eq(r->verdict, SWARMIK_IK_UNREACHABLE);
    ck_near(r->error, 0.2, 1e-6); /* stretched out: 0.6 m of the 0.8 */
}
END_TEST

START_TEST(test_config_checks)
{
    swarmik_robot robot;
    swarmik_ik_request req;
    swarmik_solutions_config cfg;
    swarmik_config_fault fault = {NULL, NULL};
    two_link(&robot, 3.0);
    request(&req, 0.4, 0.2);
    swarmik_solutions_config_default(&cfg);
    ck_assert_int_eq(swarmik_solutions_config_check(&cfg, &fault), SWARMIK_OK);
    cfg.max_solutions = SWARMIK_MAX_SOLUTIONS + 1;
    ck_assert_int_eq(swarmik_solutions_config_check(&cfg, &fault), SWARMIK_EINVAL);
    ck_assert_str_eq(fault.field, "max_solutions");
    ck_assert_int_eq(swarmik_solutions_init(&set, &robot, &req, &cfg), SWARMIK_EINVAL);
    ck_assert_int_eq(swarmik_solutions_step(&set), SWARMIK_EINVAL);
    swarmik_solutions_config_default(&cfg);
    cfg.distinct = (swarmik_real)NAN;
    ck_assert_int_eq(swarmik_solutions_config_check(&cfg, &fault), SWARMIK_EINVAL);
    ck_assert_str_eq(fault.field, "distinct");
    swarmik_solutions_config_default(&cfg);
    cfg.patience = 0;
    ck_assert_int_eq(swarmik_solutions_config_check(&cfg, &fault), SWARMIK_EINVAL);
    ck_assert_str_eq(fault.field, "patience");
    ck_assert_int_eq(swarmik_solutions_config_check(NULL, &fault), SWARMIK_EINVAL);
    ck_assert_int_eq(swarmik_solutions_init(NULL, &robot, &req, &cfg), SWARMIK_EINVAL);
    ck_assert_int_eq(swarmik_solutions_run(NULL), SWARMIK_EINVAL);
    ck_assert_int_eq(swarmik_solutions_count(NULL), 0);
    ck_assert_ptr_null(swarmik_solutions_get(NULL, 0));
}
END_TEST

/*
 * A redundant arm (the paper's 7 joints, a position: a 4-D family): the answers come from the
 * family, the first the single solve's, each reaching the target by fk_frames (apart from
 * the solvers' FK), pairs at least distinct apart (modulo a turn).
 */
START_TEST(test_redundant_spread)
{
    swarmik_robot robot;
    swarmik_ik_request req;
    swarmik_solutions_config cfg;
    static swarmik_ik_session single;
    const swarmik_ik_result *one;
    int a, b, j;
    swarmik_robot_paper(&robot);
    swarmik_ik_request_default(&req, SWARMIK_SOLVER_HYBRID);
    paper_target(req.position);
    swarmik_solutions_config_default(&cfg);
    cfg.max_solutions = 6;
    ck_assert_int_eq(swarmik_solutions_init(&set, &robot, &req, &cfg), SWARMIK_OK);
    ck_assert_int_eq(swarmik_solutions_run(&set), SWARMIK_DONE);
    ck_assert_int_eq(swarmik_solutions_count(&set), 6);
    ck_assert_int_gt(swarmik_selfmotion_count(&set.family), 6);
    ck_assert_int_eq(swarmik_ik_session_init(&single, &robot, &req), SWARMIK_OK);
    ck_assert_int_eq(swarmik_ik_session_run(&single), SWARMIK_DONE);
    one = swarmik_ik_session_result(&single);
    for (j = 0; j < robot.n; j++)
        ck_assert(swarmik_solutions_get(&set, 0)->q[j] == one->q[j]);
    for (a = 0; a < 6; a++) {
        const swarmik_ik_result *r = swarmik_solutions_get(&set, a);
        ck_assert_int_eq(r->verdict, SWARMIK_IK_OK);
        ck_assert_double_le(frame_error(&robot, r->q, req.position), (double)req.tol * 1.01);
        for (b = 0; b < a; b++) {
            const swarmik_ik_result *o = swarmik_solutions_get(&set, b);
            double far = 0;
            for (j = 0; j < robot.n; j++) {
                double d = fmod(fabs((double)r->q[j] - (double)o->q[j]), 2 * PI_);
                d = d > PI_ ? 2 * PI_ - d : d;
                far = d > far ? d : far;
            }
            ck_assert_double_ge(far, (double)cfg.distinct);
        }
    }
}
END_TEST

/* The PUMA 560 (standard DH, Corke's table): a shoulder offset, an elbow offset and a
 * spherical wrist; every joint +-pi. */
static const double puma_dh[6][3] = { /* a, alpha, d */
    {0, PI_ / 2, 0}, {0.4318, 0, 0}, {0.0203, -PI_ / 2, 0.15005},
    {0, PI_ / 2, 0.4318}, {0, -PI_ / 2, 0}, {0, 0, 0}};

static void puma(swarmik_robot *robot)
{
    swarmik_robot_def def;
    int j;
    memset(&def, 0, sizeof def);
    def.n = 6;
    for (j = 0; j < 6; j++) {
        def.joint[j].dh.a = (swarmik_real)puma_dh[j][0];
        def.joint[j].dh.alpha = (swarmik_real)puma_dh[j][1];
        def.joint[j].dh.d = (swarmik_real)puma_dh[j][2];
        def.joint[j].dh.qmin = (swarmik_real)-PI_;
        def.joint[j].dh.qmax = (swarmik_real)PI_;
    }
    ck_assert_int_eq(swarmik_robot_build(robot, &def), SWARMIK_OK);
}

/* The flange pose of q by the DH product, written here (row-major 3 x 4). */
static void puma_fk(const swarmik_real q[6], double T[12])
{
    double N[12];
    int i, r, c;
    for (i = 0; i < 12; i++)
        T[i] = (i % 5) == 0;
    for (i = 0; i < 6; i++) {
        double ct = cos((double)q[i]), st = sin((double)q[i]);
        double ca = cos(puma_dh[i][1]), sa = sin(puma_dh[i][1]), a = puma_dh[i][0];
        const double M[12] = {ct, -st * ca, st * sa, a * ct, st, ct * ca, -ct * sa, a * st,
                        0, sa, ca, puma_dh[i][2]};
        for (r = 0; r < 3; r++)
            for (c = 0; c < 4; c++)
                N[4 * r + c] = T[4 * r] * M[c] + T[4 * r + 1] * M[4 + c] + T[4 * r + 2] * M[8 + c] +
                               (c == 3 ? T[4 * r + 3] : 0);
        memcpy(T, N, sizeof N);
    }
}

/* The largest joint difference of a and b, modulo a turn (rad). */
static double turn_distance(const swarmik_real a[6], const swarmik_real b[6])
{
    double far = 0;
    int j;
    for (j = 0; j < 6; j++) {
        double d = fmod(fabs((double)a[j] - (double)b[j]), 2 * PI_);
        d = d > PI_ ? 2 * PI_ - d : d;
        far = d > far ? d : far;
    }
    return far;
}

/*
 * A pose arm of the class the branches are made for (solutions.h), through the DH model: on 12
 * poses (the FK of random joint vectors) each answer's pose by the DH product written here is
 * the target's, the generating angles are among the answers, and every distinct answer that 48
 * single solves from derived seeds find is in the set; most poses of this arm have all 8, and
 * all but the first are made from the branches (no solve: iterations 0).
 */
START_TEST(test_pose_branches)
{
    swarmik_robot robot;
    swarmik_rng rng;
    int t, eight = 0, made = 0;
    puma(&robot);
    swarmik_rng_seed(&rng, 7, 3);
    for (t = 0; t < 12; t++) {
        static swarmik_ik_session single;
        swarmik_ik_request req;
        swarmik_solutions_config cfg;
        swarmik_real q[6], P[16];
        double T[12], target[12];
        int j, k, n, seed, hit;
        for (j = 0; j < 6; j++)
            q[j] = swarmik_rng_range(&rng, (swarmik_real)-PI_, (swarmik_real)PI_);
        puma_fk(q, target);
        swarmik_fk_pose(&robot, q, P);
        swarmik_ik_request_default(&req, SWARMIK_SOLVER_HYBRID);
        req.mode = SWARMIK_IK_POSE;
        req.position[0] = P[3], req.position[1] = P[7], req.position[2] = P[11];
        swarmik_transform_quat(P, req.orientation);
        swarmik_solutions_config_default(&cfg);
        ck_assert_int_eq(swarmik_solutions_init(&set, &robot, &req, &cfg), SWARMIK_OK);
        ck_assert_int_eq(swarmik_solutions_run(&set), SWARMIK_DONE);
        n = swarmik_solutions_count(&set);
        ck_assert_int_le(n, 8);
        eight += n == 8;
        for (k = 0, hit = 0; k < n; k++) {
            const swarmik_ik_result *r = swarmik_solutions_get(&set, k);
            ck_assert_int_eq(r->verdict, SWARMIK_IK_OK);
            puma_fk(r->q, T);
            for (j = 0; j < 12; j++)
                ck_assert_double_le(fabs(T[j] - target[j]), (double)req.tol * 10);
            hit |= turn_distance(r->q, q) < 1e-3;
            made += r->iterations == 0;
        }
        ck_assert_msg(hit, "pose %d: the generating angles are not among the %d answers", t, n);
        for (seed = 1; seed <= 48; seed++) {
            const swarmik_ik_result *o;
            req.seed = (uint64_t)seed;
            ck_assert_int_eq(swarmik_ik_session_init(&single, &robot, &req), SWARMIK_OK);
            ck_assert_int_eq(swarmik_ik_session_run(&single), SWARMIK_DONE);
            o = swarmik_ik_session_result(&single);
            if (o->verdict != SWARMIK_IK_OK)
                continue;
            for (k = 0, hit = 0; k < n; k++)
                hit |= turn_distance(o->q, swarmik_solutions_get(&set, k)->q) < (double)cfg.distinct;
            ck_assert_msg(hit, "pose %d: seed %d's answer is not in the set of %d", t, seed, n);
        }
    }
    ck_assert_int_ge(eight, 6);
    ck_assert_int_ge(made, 7 * eight); /* on a pose with 8, every answer but the solve's is made */
}
END_TEST

Suite *solutions_suite(void)
{
    Suite *s = suite_create("solutions");
    TCase *tc = tcase_create("sets");
    tcase_add_test(tc, test_both_elbows);
    tcase_add_test(tc, test_aliases);
    tcase_add_test(tc, test_unreachable_keeps_the_best);
    tcase_add_test(tc, test_config_checks);
    tcase_add_test(tc, test_redundant_spread);
    tcase_add_test(tc, test_pose_branches);
    suite_add_tcase(s, tc);
    return s;
}
