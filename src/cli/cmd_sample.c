/*
 * cmd_sample.c - `swarmik sample`: reachable targets from uniform joint vectors.
 *
 * Row id i draws its angles from PCG32 seeded with swarmik_seed_derive(seed, i),
 * so a row does not depend on how many rows come before it.  The angles are
 * printed in degrees and the position is the FK of the printed (rounded)
 * angles, so `swarmik fk` on this output gives back exactly these x,y,z.
 */
#include <stdlib.h>
#include <string.h>
#include "cli.h"
#include "commands.h"
#include "opts.h"
#include "output.h"
#include "robotfile.h"

/* A fixed stream for sampling, apart from the solvers' streams. */
#define SAMPLE_STREAM 0x5a3b1e0f00d5eedULL

enum { OPT_N = 1, OPT_SEED, OPT_ROBOT, OPT_BASE, OPT_TIP, OPT_POSE, OPT_AXIS, OPT_UNITS, OPT_HELP, OPT_VERSION };

static const cli_option sample_options[] = {
    {"count", 'n', 1, OPT_N},
    {"seed", 's', 1, OPT_SEED},
    {"robot", 'r', 1, OPT_ROBOT},
    {"base", 0, 1, OPT_BASE},
    {"tip", 0, 1, OPT_TIP},
    {"pose", 'P', 0, OPT_POSE},
    {"axis", 0, 0, OPT_AXIS},
    {"units", 0, 1, OPT_UNITS},
    {"help", 'h', 0, OPT_HELP},
    {"version", 'V', 0, OPT_VERSION},
    {NULL, 0, 0, 0}
};

void cli_help_sample(FILE *out)
{
    fprintf(out,
            "usage: swarmik sample [-n N] [--seed S] [--robot FILE [--base LINK] [--tip LINK]]\n"
            "\n"
            "Write N targets the arm can reach: joint vectors drawn uniformly within the\n"
            "joint limits (-180..180 degrees for a continuous joint), and their\n"
            "end-effector positions.\n"
            "Output: id,x,y,z,q1,...,qN  (ids 1..N, metres; q in degrees, metres for a\n"
            "prismatic joint); with --pose id,x,y,z,qx,qy,qz,qw,q1..qN, with --axis\n"
            "id,x,y,z,ax,ay,az,q1..qN: targets for `swarmik solve` as they are\n"
            "\n"
            "  -n, --count N    number of targets (default 100)\n"
            "  -s, --seed S     run seed, 0..2^64-1 (default 1); row i uses\n"
            "                   swarmik_seed_derive(S, i)\n"
            "  -r, --robot FILE robot file or URDF (default: the paper's 7-DOF arm)\n"
            "      --base LINK, --tip LINK  URDF: the chain (default: root, only leaf)\n"
            "  -P, --pose       also the tool's orientation: a unit quaternion qx,qy,qz,qw\n"
            "                   (Hamilton, the ROS/TUM order, qw >= 0): 6-D targets\n"
            "      --axis       also the tool's z axis ax,ay,az: 5-D targets\n"
            "      --units U    the angles q1..qN in deg (default) or rad\n"
            "  -h, --help       this help\n"
            "  -V, --version    the version\n");
}

int cli_sample_parse(int argc, char **argv, cli_sample_args *a, char *err, size_t errlen)
{
    cli_opts s;
    int id;
    a->n = 100;
    a->seed = 1;
    a->robot = NULL;
    a->base = a->tip = NULL;
    a->orient = 0;
    a->units = CLI_UNITS_DEG;
    cli_opts_init(&s, argc, argv);
    while ((id = cli_opts_next(&s, sample_options)) != CLI_OPT_END) {
        switch (id) {
        case OPT_N:
            if (cli_parse_long(s.arg, 0, 1000000000L, &a->n) != CLI_NUM_OK) {
                snprintf(err, errlen, "-n '%.40s': expected a count from 0 to 1000000000", s.arg);
                return CLI_PARSE_USAGE;
            }
            break;
        case OPT_SEED:
            if (cli_parse_seed(s.arg, &a->seed, err, errlen) != 0)
                return CLI_PARSE_USAGE;
            break;
        case OPT_ROBOT:
            a->robot = s.arg;
            break;
        case OPT_BASE:
            a->base = s.arg;
            break;
        case OPT_TIP:
            a->tip = s.arg;
            break;
        case OPT_POSE:
        case OPT_AXIS:
            if (a->orient != 0 && a->orient != (id == OPT_POSE ? 1 : 2)) {
                snprintf(err, errlen, "--pose and --axis: give one of them");
                return CLI_PARSE_USAGE;
            }
            a->orient = id == OPT_POSE ? 1 : 2;
            break;
        case OPT_UNITS:
            if (cli_parse_units(s.arg, &a->units) != 0) {
                snprintf(err, errlen, "--units '%.40s': expected deg or rad", s.arg);
                return CLI_PARSE_USAGE;
            }
            break;
        case OPT_HELP:
            return CLI_PARSE_HELP;
        case OPT_VERSION:
            return CLI_PARSE_VERSION;
        case CLI_OPT_OPERAND:
            snprintf(err, errlen, "sample takes no operands (got '%.40s')", s.arg);
            return CLI_PARSE_USAGE;
        default:
            snprintf(err, errlen, "%s", s.err);
            return CLI_PARSE_USAGE;
        }
    }
    return CLI_PARSE_OK;
}

/* A joint value as printed, and read back: what the output row really says. */
static double as_printed(double value, char *text, size_t cap)
{
    size_t pos = 0;
    (void)cli_put_real(text, cap, &pos, value);
    return strtod(text, NULL);
}

/* The orientation columns of q's pose: the quaternion (--pose) or the tool's z axis (--axis). */
static int put_orientation(char *row, size_t cap, size_t *pos, const swarmik_robot *robot,
                           const swarmik_real q[], int orient)
{
    swarmik_real P[16], v[4];
    int bad = 0, k, n = orient == 1 ? 4 : 3;
    swarmik_fk_pose(robot, q, P);
    if (orient == 1)
        swarmik_transform_quat(P, v);
    else
        v[0] = P[2], v[1] = P[6], v[2] = P[10];
    for (k = 0; k < n; k++) {
        bad |= cli_put_char(row, cap, pos, ',');
        bad |= cli_put_real(row, cap, pos, (double)v[k]);
    }
    return bad;
}

static int sample_row(cli_out *out, const swarmik_robot *robot, const cli_sample_args *a, uint64_t id)
{
    int orient = a->orient;
    cli_units units = a->units;
    char row[4096], text[SWARMIK_MAX_JOINTS][40];
    swarmik_real q[SWARMIK_MAX_JOINTS], p[3];
    swarmik_rng rng;
    size_t pos = 0;
    int j, bad = 0;
    swarmik_rng_seed(&rng, swarmik_seed_derive(a->seed, id), SAMPLE_STREAM);
    for (j = 0; j < robot->n; j++) {
        swarmik_real r = swarmik_rng_range(&rng, robot->joint[j].qmin, robot->joint[j].qmax);
        double v = as_printed(cli_joint_to_user(robot, j, r, units), text[j], sizeof text[j]);
        q[j] = cli_joint_from_user(robot, j, v, units);
    }
    swarmik_fk_position(robot, q, p);
    bad |= cli_put_u64(row, sizeof row, &pos, id);
    for (j = 0; j < 3; j++) {
        bad |= cli_put_char(row, sizeof row, &pos, ',');
        bad |= cli_put_real(row, sizeof row, &pos, (double)p[j]);
    }
    if (orient)
        bad |= put_orientation(row, sizeof row, &pos, robot, q, orient);
    for (j = 0; j < robot->n; j++) {
        bad |= cli_put_char(row, sizeof row, &pos, ',');
        bad |= cli_put_str(row, sizeof row, &pos, text[j]);
    }
    bad |= cli_put_char(row, sizeof row, &pos, '\n');
    if (bad)
        return -1;
    (void)cli_out_write(out, row, pos);
    return 0;
}

int cli_cmd_sample(int argc, char **argv, FILE *msg)
{
    cli_sample_args a;
    swarmik_robot robot;
    cli_out out;
    char err[200];
    long i;
    int j, rc = cli_sample_parse(argc, argv, &a, err, sizeof err);
    if (rc == CLI_PARSE_HELP) {
        cli_help_sample(stdout);
        return cli_finish_output(msg);
    }
    if (rc == CLI_PARSE_VERSION) {
        cli_print_version(stdout);
        return cli_finish_output(msg);
    }
    if (rc != CLI_PARSE_OK) {
        cli_error(msg, "sample: %s", err);
        if (msg != NULL)
            cli_help_sample(msg);
        return CLI_EXIT_USAGE;
    }
    rc = cli_robot_load_chain(msg, a.robot, a.base, a.tip, &robot);
    if (rc != 0)
        return rc;
    cli_out_stdout(&out);
    (void)cli_out_puts(&out, a.orient == 1 ? "id,x,y,z,qx,qy,qz,qw"
                             : a.orient == 2 ? "id,x,y,z,ax,ay,az" : "id,x,y,z");
    for (j = 0; j < robot.n; j++)
        (void)cli_out_printf(&out, ",q%d", j + 1);
    (void)cli_out_puts(&out, "\n");
    rc = CLI_EXIT_OK;
    /* Stop at the first failed write. */
    for (i = 1; i <= a.n && !cli_out_failed(&out); i++)
        if (sample_row(&out, &robot, &a, (uint64_t)i) != 0) {
            cli_error(msg, "sample: row %ld does not fit the output buffer", i);
            rc = CLI_EXIT_DATAERR;
            break;
        }
    return cli_out_close(&out, msg) != 0 ? CLI_EXIT_IOERR : rc;
}
