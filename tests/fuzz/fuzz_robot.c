/*
 * fuzz_robot.c - the robot file reader (--robot FILE), src/robotdesc/robotfile.c.
 *
 * Any bytes: cli_robot_read must return without a crash.  When it accepts
 * the file, the robot must be usable: forward kinematics at three poses is
 * finite (no inf or nan: absurd link lengths are refused) and stays inside
 * the reach bound swarmik_robot_reach promises, and a tiny ABC solve keeps
 * its answer within the limits.
 */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include "fuzz.h"
#include "cli.h"
#include "robotfile.h"

/* Rounding slack of the reach bound: n joint steps of a few ulps each. */
#ifdef SWARMIK_REAL_FLOAT
#define REACH_REL 1e-4
#else
#define REACH_REL 1e-10
#endif

static void check_pose(const swarmik_robot *robot, const swarmik_real q[])
{
    static swarmik_real origin[SWARMIK_MAX_JOINTS + 1][3];
    swarmik_real p[3];
    swarmik_real cr[3], rr;
    double c[3], r, dx, dy, dz, dist;
    swarmik_fk_position(robot, q, p);
    swarmik_fk_frames(robot, q, origin);
    swarmik_robot_reach(robot, cr, &rr);
    c[0] = (double)cr[0], c[1] = (double)cr[1], c[2] = (double)cr[2], r = (double)rr;
    dx = (double)p[0] - c[0];
    dy = (double)p[1] - c[1];
    dz = (double)p[2] - c[2];
    dist = sqrt(dx * dx + dy * dy + dz * dz);
    /* Link lengths are bounded when the file is read: an accepted robot never gives inf or nan. */
    fuzz_check(isfinite((double)p[0]) && isfinite((double)p[1]) && isfinite((double)p[2]));
    fuzz_check(isfinite(r) && isfinite(dist));
    if (isfinite(dist) && isfinite(r) && r < 1e30 && fabs(c[2]) < 1e30)
        fuzz_check(dist <= r * (1 + REACH_REL * robot->n) + REACH_REL * fabs(c[2]) + 1e-30);
}

static void tiny_solve(const swarmik_robot *robot, const swarmik_real target[3])
{
    static swarmik_abc abc;
    swarmik_abc_config cfg;
    swarmik_ik ik;
    swarmik_problem problem;
    if (swarmik_ik_init(&ik, robot, target, &problem) != SWARMIK_OK)
        return;
    swarmik_abc_config_default(&cfg);
    cfg.colony = 4;
    cfg.max_cycles = 3;
    fuzz_check(swarmik_abc_init(&abc, &cfg, &problem, 1, NULL) == SWARMIK_OK);
    fuzz_check(swarmik_abc_run(&abc) == SWARMIK_DONE);
    fuzz_check(abc.result.iterations == 3);
    fuzz_check(swarmik_robot_within_limits(robot, abc.result.x));
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static swarmik_robot robot;
    swarmik_real lo[SWARMIK_MAX_JOINTS], hi[SWARMIK_MAX_JOINTS], mid[SWARMIK_MAX_JOINTS], p[3];
    FILE *fp = fuzz_stream(data, size);
    int i;
    if (fp == NULL)
        return 0;
    i = cli_robot_read(fp, "fuzz", NULL, &robot);
    fclose(fp);
    if (i != 0) {
        fuzz_check(i == CLI_EXIT_DATAERR && robot.n == 0);
        return 0;
    }
    fuzz_check(robot.n >= 1 && robot.n <= SWARMIK_MAX_JOINTS);
    for (i = 0; i < robot.n; i++) {
        lo[i] = robot.joint[i].qmin;
        hi[i] = robot.joint[i].qmax;
        mid[i] = lo[i] * SWARMIK_R(0.5) + hi[i] * SWARMIK_R(0.5);
    }
    check_pose(&robot, lo);
    check_pose(&robot, hi);
    check_pose(&robot, mid);
    swarmik_fk_position(&robot, mid, p);
    tiny_solve(&robot, p);
    return 0;
}
