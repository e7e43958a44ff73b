/*
 * fuzz_urdf.c - the URDF reader (--robot FILE.urdf), src/robotdesc/urdf.c, and the
 * content test that sends a file to it or to the robot-file reader.
 *
 * Any bytes: cli_robot_read_any must return without a crash or a leak,
 * with 0 (a usable robot) or CLI_EXIT_DATAERR / CLI_EXIT_OSERR and robot.n
 * 0.  An accepted robot is usable: forward kinematics at its limits and
 * midpoint is finite and stays within the reach bound of swarmik_robot_reach.
 * Also tried with a --tip taken from the input (the text after the last
 * 'tip=' up to a quote), so chains below the default are reached too.
 */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <string.h>
#include "fuzz.h"
#include "cli.h"
#include "robotfile.h"

static void check_pose(const swarmik_robot *robot, const swarmik_real q[])
{
    swarmik_real pose[16], p[3];
    swarmik_real cr[3], rr;
    double c[3], r, dx, dy, dz;
    swarmik_fk_pose(robot, q, pose);
    swarmik_fk_position(robot, q, p);
    swarmik_robot_reach(robot, cr, &rr);
    c[0] = (double)cr[0];
    c[1] = (double)cr[1];
    c[2] = (double)cr[2];
    r = (double)rr;
    dx = (double)p[0] - c[0];
    dy = (double)p[1] - c[1];
    dz = (double)p[2] - c[2];
    fuzz_check(isfinite((double)p[0]) && isfinite((double)p[1]) && isfinite((double)p[2]));
    fuzz_check(sqrt(dx * dx + dy * dy + dz * dz) <= r * (1 + 1e-4) + 1e-9);
    fuzz_check(fabs((double)(pose[3] - p[0])) <= 1e-3 * (1 + r));
}

/* Read the input as --robot would, after opening it. */
static void try_load(const uint8_t *data, size_t size, const char *tip)
{
    static swarmik_robot robot;
    swarmik_real lo[SWARMIK_MAX_JOINTS], hi[SWARMIK_MAX_JOINTS], mid[SWARMIK_MAX_JOINTS];
    FILE *fp = fuzz_stream(data, size);
    int rc, i;
    if (fp == NULL)
        return;
    robot.n = 99;
    rc = cli_robot_read_any(fp, "fuzz", NULL, NULL, tip, &robot, NULL);
    fclose(fp);
    if (rc != 0) {
        fuzz_check((rc == CLI_EXIT_DATAERR || rc == CLI_EXIT_OSERR || rc == CLI_EXIT_USAGE) &&
                   robot.n == 0);
        return;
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
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char tip[64];
    const uint8_t *t = NULL;
    size_t i, k = 0;
    try_load(data, size, NULL);
    for (i = 0; i + 4 < size; i++)
        if (memcmp(data + i, "tip=", 4) == 0)
            t = data + i + 4;
    if (t == NULL)
        return 0;
    while (t + k < data + size && k + 1 < sizeof tip && t[k] != '"' && t[k] != '\0') {
        tip[k] = (char)t[k];
        k++;
    }
    tip[k] = '\0';
    try_load(data, size, tip);
    return 0;
}
