/*
 * cmd_robot.c - `swarmik robot`: print the robot in use as a robot file.
 *
 * The output reads back with --robot.  --exact prints the library's own
 * values (radians, C99 hex floats) so two robots can be compared to the bit.
 */
#include <string.h>
#include "cli.h"
#include "commands.h"
#include "opts.h"
#include "robotfile.h"

enum { OPT_ROBOT = 1, OPT_EXACT, OPT_HELP };

static const cli_option robot_options[] = {
    {"robot", 'r', 1, OPT_ROBOT},
    {"exact", 0, 0, OPT_EXACT},
    {"help", 'h', 0, OPT_HELP},
    {NULL, 0, 0, 0}
};

void cli_help_robot(FILE *out)
{
    fprintf(out,
            "usage: swarmik robot [--robot FILE] [--exact]\n"
            "\n"
            "Print the DH table in use as a robot file: a,alpha,d,theta,min,max (metres and\n"
            "degrees), one row per joint, and its reach bound as a comment.\n"
            "\n"
            "  -r, --robot FILE DH table CSV (default: the paper's 7-DOF arm)\n"
            "      --exact      the values as the library holds them: radians, hex floats\n"
            "  -h, --help       this help\n");
}

static void print_value(double v, int exact, const char *sep)
{
    if (exact)
        printf("%a%s", v, sep);
    else
        printf("%.9g%s", v == 0.0 ? 0.0 : v, sep);
}

int cli_cmd_robot(int argc, char **argv, FILE *msg)
{
    swarmik_robot robot;
    cli_opts s;
    const char *path = NULL;
    swarmik_real center[3], radius;
    int id, exact = 0, i, rc;
    cli_opts_init(&s, argc, argv);
    while ((id = cli_opts_next(&s, robot_options)) != CLI_OPT_END) {
        if (id == OPT_ROBOT) {
            path = s.arg;
        } else if (id == OPT_EXACT) {
            exact = 1;
        } else if (id == OPT_HELP) {
            cli_help_robot(stdout);
            return CLI_EXIT_OK;
        } else {
            cli_error(msg, "robot: %s", id == CLI_OPT_OPERAND ? "takes no operands" : s.err);
            if (msg != NULL)
                cli_help_robot(msg);
            return CLI_EXIT_USAGE;
        }
    }
    rc = cli_robot_load(msg, path, &robot);
    if (rc != 0)
        return rc;
    swarmik_robot_reach(&robot, center, &radius);
    printf("# %d joints; reach: within %.9g m of (0,0,%.9g)\n", robot.n, (double)radius, (double)center[2]);
    printf("%s\n", exact ? "# exact: radians as C99 hex floats" : "# a_m,alpha_deg,d_m,theta_deg,min_deg,max_deg");
    if (!exact)
        printf("a,alpha,d,theta,min,max\n");
    for (i = 0; i < robot.n; i++) {
        const swarmik_dh *j = &robot.joint[i];
        print_value((double)j->a, exact, ",");
        if (!exact) {
            print_value((double)swarmik_rad2deg(j->alpha), 0, ",");
            print_value((double)j->d, 0, ",");
            print_value((double)swarmik_rad2deg(j->theta_offset), 0, ",");
            print_value((double)swarmik_rad2deg(j->qmin), 0, ",");
            print_value((double)swarmik_rad2deg(j->qmax), 0, "\n");
            continue;
        }
        print_value((double)j->alpha, 1, ",");
        print_value((double)j->d, 1, ",");
        print_value((double)j->theta_offset, 1, ",");
        print_value((double)j->qmin, 1, ",");
        print_value((double)j->qmax, 1, "\n");
    }
    return cli_finish_output(msg);
}
