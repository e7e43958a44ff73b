/*
 * test_keepout.c - keep-out IK (keepout.h) through the session, every solver.
 *
 * The scene: the paper's arm with spheres on its frame origins and link
 * midpoints, and a ball put where the elbow of the obstacle-free answer is
 * (so that answer collides).  Every solver must then answer clear of it (the
 * hybrid also ok: the redundant arm reaches the target around the ball),
 * also from a start (a path's next row); a sphere on the base inside a ball
 * (nothing moves it) gives the verdict collision; a model with nothing to
 * keep apart leaves the answer's bits as they are without one.  The clearance
 * of each answer is recomputed here from swarmik_fk_frames (another FK path
 * than the frame poses collision.c uses) with distances worked out here.
 */
#include <math.h>
#include <string.h>
#include "suites.h"

static swarmik_ik_session session; /* large: static */
static swarmik_collision model;

static const swarmik_ik_result *solve(const swarmik_robot *robot, const swarmik_ik_request *req)
{
    ck_assert_int_eq(swarmik_ik_session_init(&session, robot, req), SWARMIK_OK);
    ck_assert_int_eq(swarmik_ik_session_run(&session), SWARMIK_DONE);
    return swarmik_ik_session_result(&session);
}

#define ARM_R 0.04
#define BALL_R 0.08

/* Link i has a midpoint sphere: no offset d (its middle is then the origins' midpoint). */
static int has_mid(const swarmik_robot *robot, int i)
{
    return robot->joint[i - 1].d == 0 && robot->joint[i - 1].a != 0;
}

/* Spheres of ARM_R on frames 1..7: at the origin and half a link back along x (DH a). */
static void arm_spheres(const swarmik_robot *robot, swarmik_collision *c)
{
    int i;
    swarmik_collision_init(c);
    for (i = 1; i <= robot->n; i++) {
        swarmik_real o[3] = {0, 0, 0}, mid[3] = {0, 0, 0};
        mid[0] = -robot->joint[i - 1].a / 2;
        ck_assert_int_eq(swarmik_collision_add_sphere(c, i, o, SWARMIK_R(ARM_R)), SWARMIK_OK);
        if (has_mid(robot, i))
            ck_assert_int_eq(swarmik_collision_add_sphere(c, i, mid, SWARMIK_R(ARM_R)), SWARMIK_OK);
    }
    c->self = 0; /* the ball is the test here (self pairs: test_collision.c, tests/fcl) */
}

/* The least distance of the arm's spheres from the ball at centre b, by swarmik_fk_frames. */
static double ball_clearance(const swarmik_robot *robot, const swarmik_real q[], const swarmik_real b[3])
{
    swarmik_real origin[SWARMIK_MAX_JOINTS + 1][3];
    double least = 1e30;
    int i, k;
    swarmik_fk_frames(robot, q, origin);
    for (i = 1; i <= robot->n; i++) {
        double p[2][3], d;
        int s;
        for (k = 0; k < 3; k++) {
            p[0][k] = (double)origin[i][k];
            p[1][k] = ((double)origin[i][k] + (double)origin[i - 1][k]) / 2;
        }
        for (s = 0; s < 1 + has_mid(robot, i); s++) {
            d = sqrt((p[s][0] - b[0]) * (p[s][0] - b[0]) + (p[s][1] - b[1]) * (p[s][1] - b[1]) +
                     (p[s][2] - b[2]) * (p[s][2] - b[2])) - ARM_R - BALL_R;
            least = d < least ? d : least;
        }
    }
    return least;
}

/* The scene: the ball at the elbow (frame 4's origin) of the hybrid's obstacle-free answer. */
static void scene(const swarmik_robot *robot, swarmik_ik_request *req, swarmik_real ball[3])
{
    swarmik_real origin[SWARMIK_MAX_JOINTS + 1][3];
    swarmik_obstacle o;
    const swarmik_ik_result *r;
    swarmik_ik_request_default(req, SWARMIK_SOLVER_HYBRID);
    paper_target(req->position);
    r = solve(robot, req);
    ck_assert_int_eq(r->verdict, SWARMIK_IK_OK);
    swarmik_fk_frames(robot, r->q, origin);
    ball[0] = origin[4][0], ball[1] = origin[4][1], ball[2] = origin[4][2];
    arm_spheres(robot, &model);
    ck_assert_int_eq(swarmik_obstacle_sphere(&o, ball, SWARMIK_R(BALL_R)), SWARMIK_OK);
    ck_assert_int_eq(swarmik_collision_add_obstacle(&model, &o), SWARMIK_OK);
    ck_assert(swarmik_collision_clearance(&model, robot, r->q, NULL) < -SWARMIK_R(0.1));
    req->collision = &model;
    req->clearance = SWARMIK_R(0.01);
}

/* Each solver's answer keeps the clearance; the hybrid's is ok. */
START_TEST(every_solver_keeps_out)
{
    static const swarmik_solver_kind kinds[] = {SWARMIK_SOLVER_HYBRID, SWARMIK_SOLVER_ABC,
                                                SWARMIK_SOLVER_PSO, SWARMIK_SOLVER_GABC};
    swarmik_robot robot;
    swarmik_ik_request req, plain;
    swarmik_real ball[3];
    int k;
    swarmik_robot_paper(&robot);
    scene(&robot, &req, ball);
    for (k = 0; k < 4; k++) {
        const swarmik_ik_result *r;
        swarmik_ik_request_default(&plain, kinds[k]);
        plain.position[0] = req.position[0], plain.position[1] = req.position[1];
        plain.position[2] = req.position[2];
        plain.collision = &model;
        plain.clearance = req.clearance;
        if (kinds[k] != SWARMIK_SOLVER_HYBRID) { /* the paper's budgets, halved: time */
            plain.abc.max_cycles = 250;
            plain.pso.max_iterations = 250;
            plain.tol = SWARMIK_R(0.01); /* a swarm's accuracy; the clearance is the test */
        }
        r = solve(&robot, &plain);
        ck_assert_msg(r->clearance_m >= plain.clearance, "%s: clearance %g",
                      swarmik_solver_name(kinds[k]), (double)r->clearance_m);
        ck_near(r->clearance_m, ball_clearance(&robot, r->q, ball), 1e-5);
        ck_assert_msg(r->verdict == SWARMIK_IK_OK, "%s: %s, error %g",
                      swarmik_solver_name(kinds[k]), swarmik_ik_verdict_name(r->verdict),
                      (double)r->error);
        ck_near(r->error, frame_error(&robot, r->q, plain.position), 1e-6);
    }
}
END_TEST

/* The hybrid from a start inside the ball's reach (a path's row) and with the refine option. */
START_TEST(start_and_refine_keep_out)
{
    swarmik_robot robot;
    swarmik_ik_request req;
    swarmik_real ball[3];
    const swarmik_ik_result *r;
    int j;
    swarmik_robot_paper(&robot);
    scene(&robot, &req, ball);
    swarmik_ik_request_default(&req, SWARMIK_SOLVER_HYBRID);
    paper_target(req.position);
    r = solve(&robot, &req); /* the colliding answer is the start */
    req.start.has_start = 1;
    for (j = 0; j < robot.n; j++)
        req.start.q[j] = r->q[j];
    req.start.prefer = SWARMIK_PREFER_NEAREST;
    req.collision = &model;
    req.clearance = SWARMIK_R(0.01);
    r = solve(&robot, &req);
    ck_assert_int_eq(r->verdict, SWARMIK_IK_OK);
    ck_assert(r->clearance_m >= req.clearance);
    ck_near(r->clearance_m, ball_clearance(&robot, r->q, ball), 1e-5);
    /* ABC with the final refinement: LM and the repair, then ok at the hybrid's tolerance */
    swarmik_ik_request_default(&req, SWARMIK_SOLVER_ABC);
    paper_target(req.position);
    req.abc.max_cycles = 100;
    req.refine = 1;
    req.collision = &model;
    req.clearance = SWARMIK_R(0.01);
    r = solve(&robot, &req);
    ck_assert(r->clearance_m >= req.clearance);
    ck_assert_msg(r->verdict == SWARMIK_IK_OK, "abc+refine: %s, error %g",
                  swarmik_ik_verdict_name(r->verdict), (double)r->error);
}
END_TEST

/* A sphere on the base inside a ball: every answer within the tolerance is a collision. */
START_TEST(colliding_only_scene)
{
    static const swarmik_solver_kind kinds[] = {SWARMIK_SOLVER_HYBRID, SWARMIK_SOLVER_ABC,
                                                SWARMIK_SOLVER_PSO, SWARMIK_SOLVER_GABC};
    const swarmik_real zero[3] = {0, 0, 0};
    swarmik_robot robot;
    swarmik_ik_request req;
    swarmik_obstacle o;
    int k;
    swarmik_robot_paper(&robot);
    swarmik_collision_init(&model);
    ck_assert_int_eq(swarmik_collision_add_sphere(&model, 0, zero, SWARMIK_R(0.05)), SWARMIK_OK);
    ck_assert_int_eq(swarmik_obstacle_sphere(&o, zero, SWARMIK_R(0.1)), SWARMIK_OK);
    ck_assert_int_eq(swarmik_collision_add_obstacle(&model, &o), SWARMIK_OK);
    for (k = 0; k < 4; k++) {
        const swarmik_ik_result *r;
        swarmik_ik_request_default(&req, kinds[k]);
        paper_target(req.position);
        req.abc.max_cycles = 100;
        req.pso.max_iterations = 100;
        req.hybrid.max_evaluations = 2000;
        if (kinds[k] != SWARMIK_SOLVER_HYBRID)
            req.tol = SWARMIK_R(0.05);
        req.collision = &model;
        r = solve(&robot, &req);
        ck_assert_msg(r->verdict == SWARMIK_IK_COLLISION, "%s: %s", swarmik_solver_name(kinds[k]),
                      swarmik_ik_verdict_name(r->verdict));
        ck_near(r->clearance_m, -0.15, 1e-6);
        ck_assert(r->error <= req.tol);
        ck_near(r->error, frame_error(&robot, r->q, req.position), 1e-6);
    }
}
END_TEST

/* Nothing to keep apart: every solver's answer is the same bits as without a model. */
START_TEST(empty_model_same_bits)
{
    static const swarmik_solver_kind kinds[] = {SWARMIK_SOLVER_HYBRID, SWARMIK_SOLVER_ABC,
                                                SWARMIK_SOLVER_PSO, SWARMIK_SOLVER_GABC};
    swarmik_robot robot;
    swarmik_ik_request req;
    swarmik_ik_result plain;
    int k;
    swarmik_robot_paper(&robot);
    swarmik_collision_init(&model);
    for (k = 0; k < 4; k++) {
        const swarmik_ik_result *r;
        swarmik_ik_request_default(&req, kinds[k]);
        paper_target(req.position);
        req.abc.max_cycles = 50;
        req.pso.max_iterations = 50;
        plain = *solve(&robot, &req);
        req.collision = &model;
        r = solve(&robot, &req);
        ck_assert_msg(memcmp(r->q, plain.q, (size_t)robot.n * sizeof plain.q[0]) == 0, "%s",
                      swarmik_solver_name(kinds[k]));
        ck_assert(r->f == plain.f);
        ck_assert(plain.clearance_m == SWARMIK_CLEARANCE_NONE && r->clearance_m == SWARMIK_CLEARANCE_NONE);
    }
}
END_TEST

START_TEST(init_checks)
{
    static swarmik_ik ik;
    static swarmik_keepout k;
    swarmik_problem p, out;
    swarmik_robot robot;
    swarmik_real t[3];
    const swarmik_real zero[3] = {0, 0, 0};
    swarmik_robot_paper(&robot);
    paper_target(t);
    ck_assert_int_eq(swarmik_ik_init(&ik, &robot, t, &p), SWARMIK_OK);
    swarmik_collision_init(&model);
    ck_assert_int_eq(swarmik_keepout_init(&k, &p, &ik, &model, 0, 0, 1, &out), SWARMIK_OK);
    ck_assert_ptr_eq(out.ctx, &k);
    ck_assert(out.refine != NULL && out.objective != p.objective);
    ck_assert_int_eq(swarmik_keepout_init(NULL, &p, &ik, &model, 0, 0, 1, &out), SWARMIK_EINVAL);
    ck_assert_int_eq(swarmik_keepout_init(&k, &p, &ik, NULL, 0, 0, 1, &out), SWARMIK_EINVAL);
    ck_assert_int_eq(swarmik_keepout_init(&k, &p, &ik, &model, -1, 0, 1, &out), SWARMIK_EINVAL);
    ck_assert_int_eq(swarmik_keepout_init(&k, &p, &ik, &model, (swarmik_real)NAN, 0, 1, &out),
                     SWARMIK_EINVAL);
    ck_assert_int_eq(swarmik_keepout_init(&k, &p, &ik, &model, 0, -1, 1, &out), SWARMIK_EINVAL);
    ck_assert_int_eq(swarmik_keepout_init(&k, &p, &ik, &model, 0, 0, 2, &out), SWARMIK_EINVAL);
    ck_assert_int_eq(swarmik_collision_add_sphere(&model, robot.n, zero, SWARMIK_R(0.1)), SWARMIK_OK);
    model.sphere[0].frame = robot.n + 1; /* beyond the chain */
    ck_assert_int_eq(swarmik_keepout_init(&k, &p, &ik, &model, 0, 0, 1, &out), SWARMIK_EINVAL);
    /* the penalty: 0 when clear, OFFSET + stop + violation otherwise */
    model.sphere[0].frame = 0;
    ck_assert_int_eq(swarmik_keepout_init(&k, &p, &ik, &model, SWARMIK_R(0.5), SWARMIK_R(1e-9), 1,
                                          &out), SWARMIK_OK);
    {
        swarmik_obstacle o;
        const swarmik_real q[7] = {0, 0, 0, 0, 0, 0, 0}, far[3] = {0, 0, -1};
        ck_assert_int_eq(swarmik_obstacle_sphere(&o, far, SWARMIK_R(0.2)), SWARMIK_OK);
        ck_assert_int_eq(swarmik_collision_add_obstacle(&model, &o), SWARMIK_OK);
        /* the base sphere (r 0.1 at the origin) is 0.7 from the ball: 0.5 needed, clear */
        ck_near(swarmik_keepout_penalty(&k, q), 0, 0);
        k.clearance = SWARMIK_R(0.8); /* 0.1 short */
        ck_near(swarmik_keepout_penalty(&k, q), SWARMIK_KEEPOUT_OFFSET + 1e-9 + 0.1, 1e-6);
    }
}
END_TEST

Suite *keepout_suite(void)
{
    Suite *s = suite_create("keepout");
    TCase *tc = tcase_create("solvers");
    tcase_set_timeout(tc, 60);
    tcase_add_test(tc, every_solver_keeps_out);
    tcase_add_test(tc, start_and_refine_keep_out);
    tcase_add_test(tc, colliding_only_scene);
    tcase_add_test(tc, empty_model_same_bits);
    tcase_add_test(tc, init_checks);
    suite_add_tcase(s, tc);
    return s;
}
