/*
 * fuzz_collision.c - the keep-out files (src/robotdesc/collfile.c): --collision,
 * --obstacles and --srdf, and a URDF's <collision> shapes (robotparts.c).
 *
 * The first byte picks the reader: '0' (or anything else) the sphere file
 * (frames by number, or by link of the small URDF below), '1' the obstacle
 * file, '2' the SRDF, '3' a URDF read with its parts (the input whole).  Any
 * bytes: each returns without a crash or a leak, with 0 or CLI_EXIT_DATAERR /
 * CLI_EXIT_OSERR.  An accepted model is usable: counts within the build's
 * tables, every sphere's frame on the chain and radius >= 0, every box's axes
 * orthonormal, and the clearance at the joints' midpoints a number (not NaN).
 */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <string.h>
#include "fuzz.h"
#include "cli.h"
#include "collfile.h"
#include "robotfile.h"
#include "robotparts.h"

static const char arm_urdf[] =
    "<robot name=\"f\"><link name=\"base\"/>"
    "<link name=\"l1\"><collision><origin xyz=\"0 0 0.2\"/><geometry><cylinder radius=\"0.05\" length=\"0.4\"/>"
    "</geometry></collision></link><link name=\"l2\"/><link name=\"side\"/>"
    "<joint name=\"j1\" type=\"revolute\"><parent link=\"base\"/><child link=\"l1\"/><limit lower=\"-3\" upper=\"3\"/></joint>"
    "<joint name=\"j2\" type=\"revolute\"><parent link=\"l1\"/><child link=\"l2\"/><origin xyz=\"0 0 0.4\"/>"
    "<axis xyz=\"0 1 0\"/><limit lower=\"-3\" upper=\"3\"/></joint>"
    "<joint name=\"j3\" type=\"prismatic\"><parent link=\"l1\"/><child link=\"side\"/><limit lower=\"0\" upper=\"1\"/></joint>"
    "</robot>";

/* The model is one the library accepts and can measure. */
static void check_model(const swarmik_collision *c, const swarmik_robot *robot)
{
    swarmik_real q[SWARMIK_MAX_JOINTS], d;
    int i, k;
    fuzz_check(c->n_spheres >= 0 && c->n_spheres <= SWARMIK_MAX_SPHERES);
    fuzz_check(c->n_obstacles >= 0 && c->n_obstacles <= SWARMIK_MAX_OBSTACLES);
    for (i = 0; i < c->n_spheres; i++)
        fuzz_check(c->sphere[i].frame >= 0 && c->sphere[i].frame <= robot->n && c->sphere[i].r >= 0);
    for (i = 0; i < c->n_obstacles; i++)
        if (c->obstacle[i].kind == SWARMIK_OBSTACLE_BOX)
            for (k = 0; k < 3; k++) {
                const swarmik_real *R = c->obstacle[i].rot;
                double n = (double)(R[k] * R[k] + R[3 + k] * R[3 + k] + R[6 + k] * R[6 + k]);
                fuzz_check(fabs(n - 1) < 1e-3);
            }
    for (i = 0; i < robot->n; i++)
        q[i] = robot->joint[i].qmin * SWARMIK_R(0.5) + robot->joint[i].qmax * SWARMIK_R(0.5);
    fuzz_check(swarmik_collision_check(c, robot) == SWARMIK_OK);
    d = swarmik_collision_clearance(c, robot, q, NULL);
    fuzz_check(d == d);
}

static int load_arm(swarmik_robot *robot, cli_robot_parts *parts)
{
    FILE *fp = fuzz_stream((const uint8_t *)arm_urdf, sizeof arm_urdf - 1);
    int rc;
    if (fp == NULL)
        return -1;
    rc = cli_robot_read_parts(fp, "arm", NULL, NULL, "l2", robot, NULL, parts);
    fclose(fp);
    return rc;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static swarmik_robot robot;
    static swarmik_collision model;
    cli_robot_parts parts;
    FILE *fp;
    int rc, which = size > 0 ? data[0] : '0';
    if (size > 0) {
        data++;
        size--;
    }
    cli_robot_parts_init(&parts);
    fp = fuzz_stream(data, size);
    if (fp == NULL)
        return 0;
    if (which == '3') {
        rc = cli_robot_read_parts(fp, "fuzz", NULL, NULL, NULL, &robot, NULL, &parts);
        if (rc == 0) {
            int i;
            swarmik_collision_init(&model);
            for (i = 0; i < parts.nspheres && i < SWARMIK_MAX_SPHERES; i++) {
                fuzz_check(parts.sphere[i].frame >= 0 && parts.sphere[i].frame <= robot.n);
                fuzz_check(swarmik_collision_add_sphere(&model, parts.sphere[i].frame, parts.sphere[i].c,
                                                        parts.sphere[i].r) == SWARMIK_OK);
            }
            check_model(&model, &robot);
        } else {
            fuzz_check(rc == CLI_EXIT_DATAERR || rc == CLI_EXIT_OSERR || rc == CLI_EXIT_USAGE);
        }
    } else if (load_arm(&robot, &parts) == 0) {
        swarmik_collision_init(&model);
        rc = which == '1'   ? cli_obstacles_read(fp, "fuzz", NULL, &model)
             : which == '2' ? cli_srdf_read(fp, "fuzz", NULL, &parts, &model)
                            : cli_spheres_read(fp, "fuzz", NULL, &robot, &parts, &model);
        fuzz_check(rc == 0 || rc == CLI_EXIT_DATAERR || rc == CLI_EXIT_OSERR);
        if (rc == 0)
            check_model(&model, &robot);
    }
    fclose(fp);
    cli_robot_parts_free(&parts);
    return 0;
}
