/*
 * test_session.c - the IK session (session.h): a request solved exactly as
 * `swarmik solve` solves it, and the session's own rules.
 *
 * The CLI is the independent side: the same target text goes to the binary
 * (SWARMIK_CLI, set by make unit-test) and to a session built here from the
 * options' documented meaning, and every field the CLI prints must read back
 * to the session's value exactly (the CLI prints the shortest digits that
 * read back to the value written).
 */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include "suites.h"

#ifdef SWARMIK_REAL_FLOAT
#define READ_REAL(s) ((swarmik_real)strtof((s), NULL))
#define TEXT_DIGITS 9
#else
#define READ_REAL(s) ((swarmik_real)strtod((s), NULL))
#define TEXT_DIGITS 17
#endif

#define MAX_COLS 48
#define LINE_MAX_ 8192

/* The CLI's header and one output row, split at commas. */
struct cli_row {
    char header[LINE_MAX_], row[LINE_MAX_];
    char *names[MAX_COLS], *fields[MAX_COLS];
    int n;
};

static int split(char *line, char *out[])
{
    int n = 0;
    char *p = line, *c;
    line[strcspn(line, "\n")] = '\0';
    for (; n < MAX_COLS; p = c + 1) {
        out[n++] = p;
        c = strchr(p, ',');
        if (c == NULL)
            break;
        *c = '\0';
    }
    return n;
}

static const char *field(const struct cli_row *r, const char *name)
{
    int k;
    for (k = 0; k < r->n; k++)
        if (strcmp(r->names[k], name) == 0)
            return r->fields[k];
    ck_abort_msg("the CLI's output has no column %s", name);
    return NULL;
}

/* Run `swarmik solve OPTIONS --no-times -q` on one target row (header, values): its row. */
static void run_cli(const char *options, const char *header, const char *values, struct cli_row *out)
{
    const char *cli = getenv("SWARMIK_CLI");
    char path[] = "/tmp/swarmik-session-XXXXXX", cmd[1024];
    FILE *fp;
    int fd, n;
    ck_assert_msg(cli != NULL && access(cli, X_OK) == 0,
                  "SWARMIK_CLI must name the built swarmik (make unit-test sets it)");
    fd = mkstemp(path);
    ck_assert_int_ge(fd, 0);
    fp = fdopen(fd, "w");
    ck_assert_ptr_nonnull(fp);
    fprintf(fp, "%s\n%s\n", header, values);
    ck_assert_int_eq(fclose(fp), 0);
    n = snprintf(cmd, sizeof cmd, "ulimit -t 60; ulimit -f 64; '%s' solve %s --no-times -q '%s'", cli,
                 options, path);
    ck_assert(n > 0 && (size_t)n < sizeof cmd);
    fp = popen(cmd, "r");
    ck_assert_ptr_nonnull(fp);
    ck_assert_ptr_nonnull(fgets(out->header, sizeof out->header, fp));
    ck_assert_ptr_nonnull(fgets(out->row, sizeof out->row, fp));
    ck_assert_int_eq(pclose(fp), 0);
    unlink(path);
    out->n = split(out->header, out->names);
    ck_assert_int_eq(split(out->row, out->fields), out->n);
}

/* Every field of the CLI's row against the session's answer, exactly. */
static void same_as_cli(const struct cli_row *c, const swarmik_robot *robot, const swarmik_ik_result *r,
                        swarmik_ik_mode mode)
{
    char name[16];
    int j;
    for (j = 0; j < robot->n; j++) {
        snprintf(name, sizeof name, "q%d", j + 1);
        ck_assert_msg(READ_REAL(field(c, name)) == swarmik_rad2deg(r->q[j]),
                      "%s: the CLI printed %s, the session has %.17g deg", name, field(c, name),
                      (double)swarmik_rad2deg(r->q[j]));
    }
    ck_assert(READ_REAL(field(c, "error_m")) == r->error);
    if (mode != SWARMIK_IK_POSITION)
        ck_assert(READ_REAL(field(c, "rot_error_rad")) == r->rot_error);
    ck_assert_int_eq(atol(field(c, "iterations")), r->iterations);
    ck_assert_int_eq(atol(field(c, "best_iteration")), r->best_iteration);
    ck_assert_int_eq(atol(field(c, "evaluations")), r->evaluations);
    ck_assert_str_eq(field(c, "status"), swarmik_ik_verdict_name(r->verdict));
}

static swarmik_ik_session session; /* large: static */

/* Solve req on robot with a session: the judged answer. */
static const swarmik_ik_result *solve(const swarmik_robot *robot, const swarmik_ik_request *req)
{
    ck_assert_int_eq(swarmik_ik_session_init(&session, robot, req), SWARMIK_OK);
    ck_assert_ptr_null(swarmik_ik_session_result(&session)); /* not before it is done */
    ck_assert_int_eq(swarmik_ik_session_run(&session), SWARMIK_DONE);
    ck_assert_ptr_nonnull(swarmik_ik_session_result(&session));
    return swarmik_ik_session_result(&session);
}

/* The pose of joints q (deg) as the text of a row x,y,z,qx,qy,qz,qw, and read back into req. */
static void pose_row(const swarmik_robot *robot, const double qdeg[], char *text, size_t cap,
                     swarmik_ik_request *req)
{
    swarmik_real q[SWARMIK_MAX_JOINTS], P[16], v[7];
    char *p = text;
    int j;
    for (j = 0; j < robot->n; j++)
        q[j] = swarmik_deg2rad((swarmik_real)qdeg[j]);
    swarmik_fk_pose(robot, q, P);
    v[0] = P[3], v[1] = P[7], v[2] = P[11];
    swarmik_transform_quat(P, v + 3);
    p += snprintf(p, cap, "1");
    for (j = 0; j < 7; j++)
        p += snprintf(p, cap - (size_t)(p - text), ",%.*g", TEXT_DIGITS, (double)v[j]);
    p = text + 2; /* the values as the CLI reads them */
    for (j = 0; j < 7; j++) {
        swarmik_real x = READ_REAL(p);
        if (j < 3)
            req->position[j] = x;
        else
            req->orientation[j - 3] = x;
        if (j < 6)
            p = strchr(p, ',') + 1;
    }
    req->mode = SWARMIK_IK_POSE;
}

static const double pose_deg[7] = {30, -20, 40, 10, 50, -30, 20};

START_TEST(test_pose_hybrid_as_cli)
{
    swarmik_robot robot;
    swarmik_ik_request req;
    struct cli_row c;
    char values[512];
    const swarmik_ik_result *r;
    swarmik_robot_paper(&robot);
    swarmik_ik_request_default(&req, SWARMIK_SOLVER_HYBRID);
    pose_row(&robot, pose_deg, values, sizeof values, &req);
    req.seed = swarmik_seed_derive(1, 1); /* --seed 1 (the default), row id 1 */
    r = solve(&robot, &req);
    run_cli("--solver hybrid", "id,x,y,z,qx,qy,qz,qw", values, &c);
    same_as_cli(&c, &robot, r, SWARMIK_IK_POSE);
    ck_assert_int_eq(r->verdict, SWARMIK_IK_OK); /* and it is a real answer */
    ck_assert(r->error <= req.tol && r->rot_error <= req.tol_rot);
}
END_TEST

START_TEST(test_pose_abc_as_cli)
{
    swarmik_robot robot;
    swarmik_ik_request req;
    struct cli_row c;
    char values[512];
    swarmik_robot_paper(&robot);
    swarmik_ik_request_default(&req, SWARMIK_SOLVER_ABC);
    pose_row(&robot, pose_deg, values, sizeof values, &req);
    req.abc.colony = 20;      /* --pop 20 */
    req.abc.max_cycles = 40;  /* --iters 40 */
    req.rot_weight = SWARMIK_R(0.5);
    req.refine = 1;
    req.seed = swarmik_seed_derive(7, 1);
    run_cli("--solver abc --pop 20 --iters 40 --rot-weight 0.5 --refine --seed 7",
            "id,x,y,z,qx,qy,qz,qw", values, &c);
    same_as_cli(&c, &robot, solve(&robot, &req), SWARMIK_IK_POSE);
    ck_assert_str_eq(field(&c, "solver"), "abc+refine");
}
END_TEST

START_TEST(test_axis_pso_stop_as_cli)
{
    swarmik_robot robot;
    swarmik_ik_request req;
    struct cli_row c;
    char values[512];
    swarmik_robot_paper(&robot);
    swarmik_ik_request_default(&req, SWARMIK_SOLVER_PSO);
    pose_row(&robot, pose_deg, values, sizeof values, &req);
    /* the tool's z axis (the third column of the tool's rotation) in place of qx..qw */
    {
        swarmik_real q[SWARMIK_PAPER_JOINTS], P[16], *o = req.orientation;
        char *p = values;
        int k;
        for (k = 0; k < SWARMIK_PAPER_JOINTS; k++)
            q[k] = swarmik_deg2rad((swarmik_real)pose_deg[k]);
        swarmik_fk_pose(&robot, q, P);
        for (k = 0; k < 4; k++)
            p = strchr(p, ',') + 1;
        snprintf(p, sizeof values - (size_t)(p - values), "%.*g,%.*g,%.*g", TEXT_DIGITS,
                 (double)P[2], TEXT_DIGITS, (double)P[6], TEXT_DIGITS, (double)P[10]);
        for (k = 0; k < 3; k++) {
            o[k] = READ_REAL(p);
            if (k < 2)
                p = strchr(p, ',') + 1;
        }
    }
    req.mode = SWARMIK_IK_AXIS;
    req.pso.particles = 60;
    req.pso.max_iterations = 200;
    req.tol = SWARMIK_R(1e-2);
    req.tol_rot = SWARMIK_R(5e-2);
    req.stop_at_tol = 1;
    req.rot_weight = 1;
    req.seed = swarmik_seed_derive(1, 1);
    run_cli("--solver pso --pop 60 --iters 200 --tol 1e-2 --tol-rot 5e-2 --rot-weight 1 --stop-at-tol",
            "id,x,y,z,ax,ay,az", values, &c);
    same_as_cli(&c, &robot, solve(&robot, &req), SWARMIK_IK_AXIS);
    ck_assert_int_lt(atol(field(&c, "iterations")), 200); /* it stopped at the tolerance */
}
END_TEST

/* A start far from the target and a step bound: the jump verdict, as the CLI's status. */
START_TEST(test_jump_as_cli)
{
    swarmik_robot robot;
    swarmik_ik_request req;
    struct cli_row c;
    char values[512];
    const swarmik_ik_result *r;
    int j;
    swarmik_robot_paper(&robot);
    swarmik_ik_request_default(&req, SWARMIK_SOLVER_HYBRID);
    pose_row(&robot, pose_deg, values, sizeof values, &req);
    req.mode = SWARMIK_IK_POSITION;
    for (j = 0; j < 4; j++)
        *strrchr(values, ',') = '\0'; /* keep id,x,y,z */
    req.start.has_start = 1;
    for (j = 0; j < robot.n; j++)
        req.start.q[j] = 0;
    req.start.prefer = SWARMIK_PREFER_NEAREST; /* the CLI's default with a start and the hybrid */
    req.max_step = swarmik_deg2rad(SWARMIK_R(1));
    req.seed = swarmik_seed_derive(1, 1);
    r = solve(&robot, &req);
    run_cli("--solver hybrid --init 0,0,0,0,0,0,0 --max-step 1", "id,x,y,z", values, &c);
    same_as_cli(&c, &robot, r, SWARMIK_IK_POSITION);
    ck_assert_int_eq(r->verdict, SWARMIK_IK_JUMP);
    ck_assert(r->step > req.max_step && r->error <= req.tol);
}
END_TEST

/*
 * Timed paths: a 3-joint spatial arm (isolated position solutions), the
 * target 0.05 rad per joint from the start.  With 1 rad/s and dt 0.1 s the
 * move is half the bound (ok, speed_ratio 0.5); with dt 0.02 s it is 2.5
 * times the bound, and no answer is within it: too_fast, the answer kept.
 */
START_TEST(test_timed_too_fast)
{
    swarmik_robot_def def;
    swarmik_robot robot;
    swarmik_ik_request req;
    swarmik_config_fault fault = {NULL, NULL};
    const swarmik_ik_result *r;
    const swarmik_real q0[3] = {SWARMIK_R(0.2), SWARMIK_R(0.3), SWARMIK_R(0.4)};
    swarmik_real q1[3];
    int j;
    memset(&def, 0, sizeof def);
    def.n = 3;
    for (j = 0; j < 3; j++) {
        def.joint[j].dh.a = j == 0 ? 0 : SWARMIK_R(0.3);
        def.joint[j].dh.qmin = SWARMIK_R(-2);
        def.joint[j].dh.qmax = SWARMIK_R(2);
        q1[j] = q0[j] + SWARMIK_R(0.05);
    }
    def.joint[0].dh.d = SWARMIK_R(0.3);
    def.joint[0].dh.alpha = swarmik_deg2rad(SWARMIK_R(90));
    ck_assert_int_eq(swarmik_robot_build(&robot, &def), SWARMIK_OK);
    swarmik_ik_request_default(&req, SWARMIK_SOLVER_HYBRID);
    swarmik_fk_position(&robot, q1, req.position);
    req.start.has_start = 1;
    for (j = 0; j < 3; j++) {
        req.start.q[j] = q0[j];
        req.vmax[j] = 1;
    }
    r = solve(&robot, &req); /* untimed */
    ck_assert_int_eq(r->verdict, SWARMIK_IK_OK);
    ck_assert(r->speed_ratio == 0);
    req.dt = SWARMIK_R(0.1);
    r = solve(&robot, &req);
    ck_assert_int_eq(r->verdict, SWARMIK_IK_OK);
    ck_near(r->speed_ratio, 0.5, 1e-4);
    req.dt = SWARMIK_R(0.02);
    r = solve(&robot, &req);
    ck_assert_int_eq(r->verdict, SWARMIK_IK_TOO_FAST);
    ck_assert(r->error <= req.tol && r->speed_ratio > 1);
    ck_near(r->speed_ratio, (double)(r->step / (req.vmax[0] * req.dt)), 1e-4); /* one vmax for all */
    ck_assert_str_eq(swarmik_ik_verdict_name(SWARMIK_IK_TOO_FAST), "too_fast");
    /* a timed start needs every joint's limit; max_step's bound, when smaller, is a jump */
    req.max_step = SWARMIK_R(0.01);
    r = solve(&robot, &req);
    ck_assert_int_eq(r->verdict, SWARMIK_IK_JUMP);
    req.max_step = 0;
    req.vmax[2] = 0;
    ck_assert_int_eq(swarmik_ik_request_check(&req, &fault), SWARMIK_OK); /* no robot: n unknown */
    ck_assert_int_eq(swarmik_ik_session_init(&session, &robot, &req), SWARMIK_EINVAL);
    req.vmax[2] = (swarmik_real)NAN;
    ck_assert_int_eq(swarmik_ik_request_check(&req, &fault), SWARMIK_EINVAL);
    ck_assert_str_eq(fault.field, "vmax");
    req.vmax[2] = 1;
    req.dt = -1;
    ck_assert_int_eq(swarmik_ik_request_check(&req, &fault), SWARMIK_EINVAL);
    ck_assert_str_eq(fault.field, "dt");
    req.dt = SWARMIK_R(0.02);
    req.solver = SWARMIK_SOLVER_ABC; /* only the hybrid retries from a start */
    ck_assert_int_eq(swarmik_ik_request_check(&req, &fault), SWARMIK_EINVAL);
    ck_assert_str_eq(fault.field, "dt");
}
END_TEST

/* A continuous joint's start is wrapped (the same angle), a limited joint's clamped. */
START_TEST(test_start_wrapped_or_clamped)
{
    swarmik_robot_def def;
    swarmik_robot robot;
    swarmik_ik_request req;
    const swarmik_ik_result *r;
    int j;
    memset(&def, 0, sizeof def);
    def.n = 3;
    for (j = 0; j < 3; j++) {
        def.joint[j].dh.a = SWARMIK_R(0.3);
        def.joint[j].dh.qmin = SWARMIK_R(-2);
        def.joint[j].dh.qmax = SWARMIK_R(2);
    }
    def.joint[0].kind = SWARMIK_JOINT_UNLIMITED;
    ck_assert_int_eq(swarmik_robot_build(&robot, &def), SWARMIK_OK);
    swarmik_ik_request_default(&req, SWARMIK_SOLVER_HYBRID);
    req.position[0] = SWARMIK_R(0.5), req.position[1] = SWARMIK_R(0.3);
    req.start.has_start = 1;
    req.start.q[0] = swarmik_deg2rad(SWARMIK_R(270)); /* continuous: -90 degrees */
    req.start.q[1] = SWARMIK_R(3);                    /* beyond qmax 2: 2 */
    req.start.q[2] = SWARMIK_R(-1);                   /* within: kept */
    r = solve(&robot, &req);
    ck_assert(r->has_start);
    ck_near(r->start[0], -0.5 * 3.14159265358979323846, 4 * SWARMIK_REAL_EPSILON);
    ck_assert(r->start[1] == SWARMIK_R(2));
    ck_assert(r->start[2] == SWARMIK_R(-1));
    /* -450 degrees is -90 too; -7 pi/2 + 4 pi */
    req.start.q[0] = swarmik_deg2rad(SWARMIK_R(-450));
    r = solve(&robot, &req);
    ck_near(r->start[0], -0.5 * 3.14159265358979323846, 8 * SWARMIK_REAL_EPSILON);
    ck_assert(r->start[0] >= robot.joint[0].qmin && r->start[0] <= robot.joint[0].qmax);
}
END_TEST

/* Without a start the solve is cold: NEAREST and max_step have nothing to act on. */
START_TEST(test_cold_without_start)
{
    swarmik_robot robot;
    swarmik_ik_request req;
    const swarmik_ik_result *r;
    swarmik_ik_result cold;
    swarmik_robot_paper(&robot);
    swarmik_ik_request_default(&req, SWARMIK_SOLVER_HYBRID);
    paper_target(req.position);
    cold = *solve(&robot, &req);
    req.start.prefer = SWARMIK_PREFER_NEAREST;
    req.max_step = SWARMIK_R(0.01);
    ck_assert_int_eq(swarmik_ik_request_check(&req, NULL), SWARMIK_OK);
    r = solve(&robot, &req);
    ck_assert(memcmp(r->q, cold.q, (size_t)robot.n * sizeof cold.q[0]) == 0);
    ck_assert_int_eq(r->verdict, SWARMIK_IK_OK);
    ck_assert_int_eq(r->has_start, 0);
    ck_assert(r->step == 0);
}
END_TEST

/* The request's checks name the field; NULLs are errors, never a crash. */
START_TEST(test_request_checks)
{
    swarmik_ik_request req;
    swarmik_config_fault fault = {NULL, NULL};
    swarmik_robot robot;
    swarmik_robot_paper(&robot);
    swarmik_ik_request_default(&req, SWARMIK_SOLVER_ABC);
    ck_assert_int_eq(swarmik_ik_request_check(&req, &fault), SWARMIK_OK);
    req.tol = -1;
    ck_assert_int_eq(swarmik_ik_request_check(&req, &fault), SWARMIK_EINVAL);
    ck_assert_str_eq(fault.field, "tol");
    ck_assert_int_eq(swarmik_ik_session_init(&session, &robot, &req), SWARMIK_EINVAL);
    ck_assert_int_eq(swarmik_ik_session_step(&session), SWARMIK_EINVAL); /* init failed */
    ck_assert_ptr_null(swarmik_ik_session_result(&session));
    swarmik_ik_request_default(&req, SWARMIK_SOLVER_ABC);
    req.max_step = SWARMIK_R(0.1); /* only the hybrid retries from a start */
    ck_assert_int_eq(swarmik_ik_request_check(&req, &fault), SWARMIK_EINVAL);
    ck_assert_str_eq(fault.field, "max_step");
    swarmik_ik_request_default(&req, SWARMIK_SOLVER_PSO);
    req.pso.particles = 1;
    ck_assert_int_eq(swarmik_ik_request_check(&req, &fault), SWARMIK_EINVAL);
    ck_assert_str_eq(fault.field, "particles");
    swarmik_ik_request_default(&req, SWARMIK_SOLVER_HYBRID);
    req.mode = SWARMIK_IK_POSE;
    req.orientation[0] = req.orientation[1] = req.orientation[2] = req.orientation[3] = 0;
    ck_assert_int_eq(swarmik_ik_session_init(&session, &robot, &req), SWARMIK_EINVAL);
    ck_assert_int_eq(swarmik_ik_request_check(NULL, &fault), SWARMIK_EINVAL);
    ck_assert_int_eq(swarmik_ik_session_init(NULL, &robot, &req), SWARMIK_EINVAL);
    ck_assert_int_eq(swarmik_ik_session_init(&session, NULL, &req), SWARMIK_EINVAL);
    ck_assert_int_eq(swarmik_ik_session_init(&session, &robot, NULL), SWARMIK_EINVAL);
    ck_assert_int_eq(swarmik_ik_session_step(NULL), SWARMIK_EINVAL);
    ck_assert_int_eq(swarmik_ik_session_run(NULL), SWARMIK_EINVAL);
    ck_assert_ptr_null(swarmik_ik_session_result(NULL));
    ck_assert_str_eq(swarmik_ik_verdict_name(SWARMIK_IK_JUMP), "jump");
    ck_assert_str_eq(swarmik_ik_verdict_name((swarmik_ik_verdict)99), "unknown");
}
END_TEST

/*
 * Keep-out rules: without a model clearance_m is SWARMIK_CLEARANCE_NONE and
 * the answer the same bits; with one it is the model's clearance of the
 * answer; a sphere on the base inside a ball (no joint moves it) makes
 * every answer within the tolerance a collision; the checks name the field.
 */
START_TEST(test_keepout_rules)
{
    static swarmik_collision c;
    swarmik_robot robot;
    swarmik_ik_request req;
    swarmik_ik_result plain;
    const swarmik_ik_result *r;
    swarmik_config_fault fault = {NULL, NULL};
    swarmik_obstacle o;
    const swarmik_real base[3] = {0, 0, 0}, far[3] = {5, 0, 0};
    swarmik_robot_paper(&robot);
    swarmik_ik_request_default(&req, SWARMIK_SOLVER_HYBRID);
    ck_assert_ptr_null(req.collision);
    ck_assert(req.clearance == 0);
    paper_target(req.position);
    plain = *solve(&robot, &req);
    ck_assert_int_eq(plain.verdict, SWARMIK_IK_OK);
    ck_assert(plain.clearance_m == SWARMIK_CLEARANCE_NONE);
    /* a model with nothing near: measured, judged ok */
    swarmik_collision_init(&c);
    ck_assert_int_eq(swarmik_collision_add_sphere(&c, robot.n, base, SWARMIK_R(0.05)), SWARMIK_OK);
    ck_assert_int_eq(swarmik_obstacle_sphere(&o, far, SWARMIK_R(0.5)), SWARMIK_OK);
    ck_assert_int_eq(swarmik_collision_add_obstacle(&c, &o), SWARMIK_OK);
    req.collision = &c;
    r = solve(&robot, &req);
    ck_assert_int_eq(r->verdict, SWARMIK_IK_OK);
    ck_assert(r->clearance_m == swarmik_collision_clearance(&c, &robot, r->q, NULL));
    ck_assert(r->clearance_m > 0 && r->clearance_m < 5);
    /* the sphere is the tool's point: more clearance than the target allows is a collision */
    req.clearance = r->clearance_m + SWARMIK_R(0.01);
    r = solve(&robot, &req);
    ck_assert_int_eq(r->verdict, SWARMIK_IK_COLLISION);
    ck_assert(r->error <= req.tol);
    ck_assert(r->clearance_m < req.clearance);
    /* a sphere on the base inside a ball: every answer collides, whatever the solver */
    swarmik_collision_init(&c);
    ck_assert_int_eq(swarmik_collision_add_sphere(&c, 0, base, SWARMIK_R(0.05)), SWARMIK_OK);
    ck_assert_int_eq(swarmik_obstacle_sphere(&o, base, SWARMIK_R(0.1)), SWARMIK_OK);
    ck_assert_int_eq(swarmik_collision_add_obstacle(&c, &o), SWARMIK_OK);
    req.clearance = 0;
    r = solve(&robot, &req);
    ck_assert_int_eq(r->verdict, SWARMIK_IK_COLLISION);
    ck_assert(fabs((double)r->clearance_m + 0.15) < 1e-6);
    ck_assert_str_eq(swarmik_ik_verdict_name(SWARMIK_IK_COLLISION), "collision");
    /* the checks: a clearance that is not finite and >= 0, a model beyond the chain */
    req.clearance = -SWARMIK_R(0.01);
    ck_assert_int_eq(swarmik_ik_request_check(&req, &fault), SWARMIK_EINVAL);
    ck_assert_str_eq(fault.field, "clearance");
    ck_assert_int_eq(swarmik_ik_session_init(&session, &robot, &req), SWARMIK_EINVAL);
    req.clearance = (swarmik_real)NAN;
    ck_assert_int_eq(swarmik_ik_request_check(&req, &fault), SWARMIK_EINVAL);
    req.clearance = 0;
    c.sphere[0].frame = robot.n + 1;
    ck_assert_int_eq(swarmik_ik_session_init(&session, &robot, &req), SWARMIK_EINVAL);
}
END_TEST

/* The status codes the headers promise (ik.h, refine.h), and NULL states for the getters. */
START_TEST(test_status_codes_as_documented)
{
    static swarmik_ik ik;
    swarmik_problem p;
    swarmik_robot robot;
    swarmik_real pos[3], quat[4] = {0, 0, 0, 1}, axis[3] = {0, 0, 1}, q[SWARMIK_PAPER_JOINTS];
    swarmik_real ref[SWARMIK_PAPER_JOINTS], scale[SWARMIK_PAPER_JOINTS];
    swarmik_refine_config rc;
    swarmik_refine_result rr;
    const swarmik_real w = SWARMIK_R(SWARMIK_IK_ROT_WEIGHT);
    int j;
    swarmik_robot_paper(&robot);
    paper_target(pos);
    ck_assert_int_eq(swarmik_ik_init_pose(&ik, &robot, pos, quat, w, &p), SWARMIK_OK);
    quat[1] = (swarmik_real)NAN;
    ck_assert_int_eq(swarmik_ik_init_pose(&ik, &robot, pos, quat, w, &p), SWARMIK_ENOTFINITE);
    quat[1] = (swarmik_real)INFINITY;
    ck_assert_int_eq(swarmik_ik_init_pose(&ik, &robot, pos, quat, w, &p), SWARMIK_ENOTFINITE);
    quat[1] = 0, quat[3] = 0;
    ck_assert_int_eq(swarmik_ik_init_pose(&ik, &robot, pos, quat, w, &p), SWARMIK_EINVAL);
    quat[3] = 1;
    ck_assert_int_eq(swarmik_ik_init_pose(&ik, &robot, pos, NULL, w, &p), SWARMIK_EINVAL);
    ck_assert_int_eq(swarmik_ik_init_pose(&ik, &robot, pos, quat, (swarmik_real)NAN, &p), SWARMIK_EINVAL);
    ck_assert_int_eq(swarmik_ik_init_pose(&ik, &robot, pos, quat, 0, &p), SWARMIK_EINVAL);
    axis[0] = (swarmik_real)NAN;
    ck_assert_int_eq(swarmik_ik_init_axis(&ik, &robot, pos, axis, w, &p), SWARMIK_ENOTFINITE);
    axis[0] = axis[2] = 0;
    ck_assert_int_eq(swarmik_ik_init_axis(&ik, &robot, pos, axis, w, &p), SWARMIK_EINVAL);
    pos[0] = (swarmik_real)NAN;
    ck_assert_int_eq(swarmik_ik_init_pose(&ik, &robot, pos, quat, w, &p), SWARMIK_ENOTFINITE);

    paper_target(pos);
    swarmik_refine_config_default(&rc);
    for (j = 0; j < SWARMIK_PAPER_JOINTS; j++)
        q[j] = ref[j] = 0, scale[j] = 1;
    ck_assert_int_eq(swarmik_refine_toward(&robot, pos, q, ref, scale, &rc, &rr), SWARMIK_OK);
    scale[3] = (swarmik_real)NAN;
    ck_assert_int_eq(swarmik_refine_toward(&robot, pos, q, ref, scale, &rc, &rr), SWARMIK_ENOTFINITE);
    scale[3] = -1;
    ck_assert_int_eq(swarmik_refine_toward(&robot, pos, q, ref, scale, &rc, &rr), SWARMIK_EINVAL);
    scale[3] = 1, ref[2] = (swarmik_real)INFINITY;
    ck_assert_int_eq(swarmik_refine_toward(&robot, pos, q, ref, scale, &rc, &rr), SWARMIK_ENOTFINITE);
    ck_assert_int_eq(swarmik_refine_toward(&robot, pos, q, NULL, scale, &rc, &rr), SWARMIK_EINVAL);

    ck_assert_ptr_null(swarmik_solver_result(NULL));
    ck_assert_ptr_null(swarmik_abc_result(NULL));
    ck_assert_ptr_null(swarmik_pso_result(NULL));
    ck_assert_ptr_null(swarmik_hybrid_result(NULL));
    ck_assert_ptr_null(swarmik_ik_session_result(NULL));
}
END_TEST

Suite *session_suite(void)
{
    Suite *s = suite_create("session");
    TCase *tc = tcase_create("as the CLI");
    tcase_add_test(tc, test_pose_hybrid_as_cli);
    tcase_add_test(tc, test_pose_abc_as_cli);
    tcase_add_test(tc, test_axis_pso_stop_as_cli);
    tcase_add_test(tc, test_jump_as_cli);
    suite_add_tcase(s, tc);
    tc = tcase_create("rules");
    tcase_add_test(tc, test_start_wrapped_or_clamped);
    tcase_add_test(tc, test_timed_too_fast);
    tcase_add_test(tc, test_cold_without_start);
    tcase_add_test(tc, test_request_checks);
    tcase_add_test(tc, test_keepout_rules);
    tcase_add_test(tc, test_status_codes_as_documented);
    suite_add_tcase(s, tc);
    return s;
}
