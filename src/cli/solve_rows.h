/*
 * solve_rows.h - what `swarmik solve` reads from its input: the columns of
 * the header (x,y,z, id, an orientation, start columns, path) and each
 * row's values; and --init's joint values.  Messages say FILE:LINE: what.
 */
#ifndef SWARMIK_CLI_SOLVE_ROWS_H
#define SWARMIK_CLI_SOLVE_ROWS_H

#include <stdint.h>
#include <stdio.h>
#include "swarmik.h"
#include "table.h"

/* The columns of a solve input (indices into the row's fields). */
typedef struct cli_solve_columns {
    int x[3];                     /* x, y, z */
    int id;                       /* -1: none (a row's id is its ordinal) */
    swarmik_ik_mode mode;         /* by the columns: position, pose (qx..qw) or axis (ax..az) */
    int orient[4];                /* the orientation's columns */
    int q[SWARMIK_MAX_JOINTS];    /* row_starts: the q1..qN columns */
    int path;                     /* follow: the `path` column, or -1 */
    int t;                        /* follow: the `t` column (seconds), or -1 */
} cli_solve_columns;

/*
 * Find the columns in t's header for a robot of n joints (q1..qN only with
 * row_starts, path and t only with follow): 0, or -1 after a message on msg.
 */
int cli_solve_columns_map(cli_solve_columns *c, cli_table *t, FILE *msg, int n, int follow,
                          int row_starts);

/*
 * The current row's id (its ordinal without an id column), target and
 * orientation (checked for unit length) into *id and req's position and
 * orientation: 0, or -1 after a message.
 */
int cli_solve_row_target(const cli_solve_columns *c, cli_table *t, uint64_t *id,
                         swarmik_ik_request *req);

/* The current row's t (seconds, finite) into *t: 0, or -1 after a message. */
int cli_solve_row_time(const cli_solve_columns *c, cli_table *t, double *seconds);

/* The current row's start columns (degrees; metres for prismatic) into q: 0, or -1. */
int cli_solve_row_start(const cli_solve_columns *c, cli_table *t, const swarmik_robot *robot,
                        cli_units u, swarmik_real q[]);

/*
 * A row's start and time step along a path: its q columns (row_starts), the
 * previous answer (follow, unless the `path` value changed), --init, or none;
 * and a timed path's step (--dt with a start, or the row's t less the last
 * answer's; the first row of a path has none).  The caller fills the options.
 */
typedef struct cli_solve_path {
    int row_starts, follow;                /* the options */
    double dt;                             /* --dt, or 0 */
    int timed;                             /* --dt or a t column: the speed_ratio column */
    int has_init;
    swarmik_real init[SWARMIK_MAX_JOINTS]; /* --init (radians) */
    int have_prev;
    swarmik_real prev[SWARMIK_MAX_JOINTS]; /* follow: the last answer */
    char prev_path[CLI_LINE_MAX + 1];      /* and its path value */
    double prev_t, row_t;                  /* the t of the last answer and of this row */
} cli_solve_path;

/*
 * Whether the path is timed (--dt, or --follow with a t column) into
 * p->timed and, if so, that the solver is the hybrid and every one of the
 * n joints has a velocity limit (vmax[j] > 0): 0, or -1 after a message.
 * velocity_scale > 0: --velocity-scale was given; robot_name for messages
 * (NULL: the built-in arm).
 */
int cli_solve_path_timing(cli_solve_path *p, const cli_solve_columns *c, cli_table *t, FILE *msg,
                          double velocity_scale, int hybrid, const swarmik_real vmax[], int n,
                          const char *robot_name);

/* The current row's start and step into req (start, dt): 0, or -1 after a message. */
int cli_solve_row_path(cli_solve_path *p, const cli_solve_columns *c, cli_table *t,
                       const swarmik_robot *robot, cli_units u, swarmik_ik_request *req);

/* follow: q (n values) is the answer the next row starts from. */
void cli_solve_path_answer(cli_solve_path *p, const swarmik_real q[], int n);

/* --init Q1,...,QN: one value per joint, within the limits, into q.  0, or -1 with err. */
int cli_solve_parse_init(const swarmik_robot *robot, const char *arg, cli_units u, swarmik_real q[],
                         char *err, size_t errlen);

#endif
