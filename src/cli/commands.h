/*
 * commands.h - the subcommands of swarmik.  Each takes the words after its
 * name and the stream for its messages (stderr in the tool, NULL for none)
 * and returns the exit status.  Each also has a parse function that only
 * fills a struct (no output, no exit), for tests and fuzzing.
 */
#ifndef SWARMIK_CLI_COMMANDS_H
#define SWARMIK_CLI_COMMANDS_H

#include <stdint.h>
#include <stdio.h>
#include "robotfile.h"
#include "keepout.h"
#include "opts.h"

#define CLI_PARSE_OK 0
#define CLI_PARSE_HELP 1    /* --help was asked for */
#define CLI_PARSE_USAGE 2   /* an error, described in err */
#define CLI_PARSE_VERSION 3 /* --version was asked for */

/* "swarmik 0.1.0 (double)" and the build's limits. */
void cli_print_version(FILE *out);

int cli_cmd_sample(int argc, char **argv, FILE *msg);
int cli_cmd_fk(int argc, char **argv, FILE *msg);
int cli_cmd_solve(int argc, char **argv, FILE *msg);
int cli_cmd_robot(int argc, char **argv, FILE *msg);
int cli_cmd_man(int argc, char **argv, FILE *msg);
int cli_cmd_reach(int argc, char **argv, FILE *msg);

void cli_help_sample(FILE *out);
void cli_help_fk(FILE *out);
void cli_help_solve(FILE *out);
void cli_help_robot(FILE *out);
void cli_help_man(FILE *out);
void cli_help_reach(FILE *out);

typedef struct cli_sample_args {
    long n;
    uint64_t seed;
    const char *robot;
    const char *base, *tip; /* --base, --tip (URDF) */
    int orient;             /* 0; 1 --pose: qx,qy,qz,qw; 2 --axis: ax,ay,az */
    cli_units units;        /* --units: the generating angles in degrees or radians */
} cli_sample_args;

int cli_sample_parse(int argc, char **argv, cli_sample_args *a, char *err, size_t errlen);

#define CLI_FK_MAX_OPERANDS (SWARMIK_MAX_JOINTS + 1)

typedef struct cli_fk_args {
    int frames;
    int pose;            /* --pose: x,y,z,qx,qy,qz,qw */
    int no_limits;
    const char *robot;
    const char *base, *tip; /* --base, --tip (URDF) */
    cli_units units;        /* --units: the joint values in degrees or radians */
    cli_keepout ko;         /* --clearance, --collision, --obstacles, --srdf */
    int noperands;
    char *operands[CLI_FK_MAX_OPERANDS]; /* angles, or one FILE */
} cli_fk_args;

int cli_fk_parse(int argc, char **argv, cli_fk_args *a, char *err, size_t errlen);

/* The rows a followed 6-D path holds before it writes them (--lookahead). */
#define CLI_LOOKAHEAD_ROWS 32

typedef struct cli_solve_args {
    swarmik_ik_request req; /* the solver, its settings, tolerances and path rules (the rows
                               fill in the target, the start and the seed) */
    uint64_t seed;
    const char *robot;
    const char *base, *tip; /* --base, --tip (URDF) */
    const char *trace;
    const char *input;   /* NULL: stdin */
    int no_times;
    int strict;
    int progress;        /* 1 --progress, -1 --quiet, 0 terminal only */
    /* paths; req.start.has_start says whether rows have starts */
    const char *init;      /* --init Q1,...,QN (degrees), read against the robot in cmd_solve.c */
    int row_starts;        /* --row-starts: q1..qN columns are the rows' starts */
    int follow;            /* --follow: the previous answer is the next start */
    const char *prefer;    /* --prefer, as given (NULL: the default), in req.start.prefer */
    int print_preference;  /* --print-preference: the preference_value column */
    const char *max_step;  /* --max-step, as given, in req.max_step */
    cli_units units;       /* --units: joint values in and out in degrees or radians */
    double dt;             /* --dt: seconds per row (0: none; a `t` column may time the rows) */
    double velocity_scale; /* --velocity-scale: the share of each velocity limit (0: not given, 1) */
    int lookahead;         /* --lookahead N: rows a followed path holds (0: none; default
                              CLI_LOOKAHEAD_ROWS with --follow) */
    /* solution sets */
    int solutions;         /* --solutions K: up to K answers per target (0: one, as always) */
    const char *distinct;  /* --distinct DEG, as given, in sol */
    int aliases;           /* --aliases */
    swarmik_solutions_config sol; /* with solutions > 0 */
    cli_keepout ko;        /* --clearance M, --collision, --obstacles, --srdf */
} cli_solve_args;

int cli_solve_parse(int argc, char **argv, cli_solve_args *a, char *err, size_t errlen);

/*
 * A command that takes every solve option and some of its own (reach): its
 * options (ids >= CLI_SOLVE_EXTRA_ID, at most CLI_SOLVE_EXTRA_MAX, ended by
 * a zero id), the handler of each (0, or -1 with the reason in err), and
 * its own request defaults, set before the options are read.
 */
#define CLI_SOLVE_EXTRA_ID 1000
#define CLI_SOLVE_EXTRA_MAX 16
typedef struct cli_solve_extra {
    const cli_option *options;
    int (*take)(void *ctx, int id, const char *word, const char *arg, char *err, size_t errlen);
    void (*defaults)(void *ctx, swarmik_ik_request *req);
    void *ctx;
} cli_solve_extra;

int cli_solve_parse_with(int argc, char **argv, const cli_solve_extra *extra, cli_solve_args *a,
                         char *err, size_t errlen);

/* `swarmik reach`: the solve options (s; s.req.mode POSE or AXIS) and its own. */
typedef struct cli_reach_args {
    cli_solve_args s;
    int has_box;
    double box[6];              /* --box x0,y0,z0,x1,y1,z1 (m) */
    double step;                /* --step (m) */
    long orientations, rolls;   /* -k, --rolls */
    int rolls_given, axis;      /* --rolls given; --axis */
    const char *answers, *poses;
    long part, parts;           /* --part I/N (1/1: the whole map) */
} cli_reach_args;

int cli_reach_parse(int argc, char **argv, cli_reach_args *r, char *err, size_t errlen);

#endif
