/*
 * main.c - the swarmik command line: dispatch to a subcommand.
 *
 * Conventions (jq, GNU): --help and --version on stdout with exit 0, a
 * usage error on stderr with exit 2, bad input rows exit 65.
 */
#include <string.h>
#include "cli.h"
#include "commands.h"
#include "output.h"

typedef struct command {
    const char *name;
    int (*run)(int argc, char **argv, FILE *msg);
    void (*help)(FILE *out);
    const char *summary;
} command;

static const command commands[] = {
    {"solve", cli_cmd_solve, cli_help_solve, "targets (position, 6-D pose or tool axis) -> joint angles (ABC, PSO, hybrid)"},
    {"fk", cli_cmd_fk, cli_help_fk, "joint angles -> position, or every frame origin"},
    {"sample", cli_cmd_sample, cli_help_sample, "N reachable targets from uniform joint vectors"},
    {"reach", cli_cmd_reach, cli_help_reach, "a reachability map: which tool orientations the arm reaches in each voxel"},
    {"robot", cli_cmd_robot, cli_help_robot, "print the DH table in use"},
    {NULL, NULL, NULL, NULL}
};

static void usage(FILE *out)
{
    const command *c;
    fprintf(out, "usage: swarmik COMMAND [options] [FILE]\n"
                 "       swarmik help [COMMAND] | --help | --version\n\n"
                 "Inverse kinematics of serial arms with swarm heuristics (Dereli & Koker 2019).\n"
                 "CSV in (a FILE or stdin), CSV out on stdout, messages on stderr.  Angles in\n"
                 "degrees, lengths in metres.\n\ncommands:\n");
    for (c = commands; c->name != NULL; c++)
        fprintf(out, "  %-8s %s\n", c->name, c->summary);
    fprintf(out, "\nExample: swarmik sample -n 100 | swarmik solve > out.csv\n"
                 "Exit status: 0 ok, 2 usage error, 65 bad input data, 66 cannot open a file,\n"
                 "74 cannot write the output.  See swarmik COMMAND --help and man swarmik.\n");
}

static const command *find(const char *name)
{
    const command *c;
    for (c = commands; c->name != NULL; c++)
        if (strcmp(c->name, name) == 0)
            return c;
    return NULL;
}

static int help(int argc, char **argv)
{
    const command *c;
    if (argc == 0) {
        usage(stdout);
        return cli_finish_output(stderr);
    }
    c = find(argv[0]);
    if (c == NULL) {
        cli_error(stderr, "help: unknown command '%s'", argv[0]);
        usage(stderr);
        return CLI_EXIT_USAGE;
    }
    if (argc > 1) {
        cli_error(stderr, "help takes one COMMAND, got '%s' after '%s'", argv[1], argv[0]);
        return CLI_EXIT_USAGE;
    }
    c->help(stdout);
    return cli_finish_output(stderr);
}

int main(int argc, char **argv)
{
    const command *c;
    /* First: no file opened later may take descriptor 0, 1 or 2. */
    cli_std_fds();
    cli_signals_install();
    if (argc < 2) {
        usage(stderr);
        return CLI_EXIT_USAGE;
    }
    if (strcmp(argv[1], "--help") == 0 || strcmp(argv[1], "-h") == 0)
        return help(0, NULL);
    if (strcmp(argv[1], "help") == 0)
        return help(argc - 2, argv + 2);
    if (strcmp(argv[1], "--version") == 0 || strcmp(argv[1], "-V") == 0) {
        cli_print_version(stdout);
        return cli_finish_output(stderr);
    }
    c = find(argv[1]);
    if (c == NULL) {
        cli_error(stderr, "unknown command '%s'", argv[1]);
        usage(stderr);
        return CLI_EXIT_USAGE;
    }
    return c->run(argc - 2, argv + 2, stderr);
}
