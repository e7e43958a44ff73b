/*
 * solve_window.h - `swarmik solve --follow --lookahead N`: the rows of a
 * followed path held in the library's window (swarmik/lookahead.h) before
 * they are written, with what each output row needs (its id, target and
 * judged answer).  A row given out with another answer than its solve's,
 * or after a row that was, is judged again: its errors (by the reference
 * FK), its step from the answer written before it and its verdict (the
 * tolerances, then --max-step's jump rule).
 */
#ifndef SWARMIK_CLI_SOLVE_WINDOW_H
#define SWARMIK_CLI_SOLVE_WINDOW_H

#include <stdint.h>
#include "swarmik.h"

/* One held row. */
typedef struct cli_window_row {
    uint64_t id;
    swarmik_ik ik;                            /* its target */
    swarmik_real position[3], orientation[4]; /* the target as the request had it */
    swarmik_ik_result r;                      /* its answer, judged */
} cli_window_row;

typedef struct cli_window {
    swarmik_lookahead la;
    cli_window_row row[SWARMIK_LOOKAHEAD_ROWS]; /* a ring beside la's rows */
    int first;
    int has_prev;                               /* the answer written last (the row's start) */
    swarmik_real prev[SWARMIK_MAX_JOINTS];
    swarmik_real tol, tol_rot, max_step, max_step_m; /* the request's rules */
    swarmik_ik_request rules;                   /* the request the path began with */
} cli_window;

/*
 * Whether a solve holds rows: --lookahead > 0 with --follow and the
 * nearest preference, the hybrid, one answer a row, untimed, without a
 * keep-out model, and targets whose self-motion is a curve (a 6-D pose
 * and 7 joints, a tool axis and 6).
 */
int cli_window_applies(int lookahead, const swarmik_ik_request *req, int n, int solutions,
                       int timed);

/* A path begins: rows held (2..SWARMIK_LOOKAHEAD_ROWS), start NULL or where the arm is. */
void cli_window_begin(cli_window *w, const swarmik_robot *robot, int rows,
                      const swarmik_ik_request *req, const swarmik_real start[]);

/* Where the next row starts (NULL: nowhere, a cold solve). */
const swarmik_real *cli_window_start(const cli_window *w);

int cli_window_count(const cli_window *w);
int cli_window_full(const cli_window *w);

/* Writes a row given out: 0, or -1 (the solve stops as for any failed row). */
typedef int (*cli_window_write_fn)(void *ctx, const cli_window_row *row);

/*
 * Hold a row (cli_window_push), writing the oldest (cli_window_pop) first
 * when the window is full: 0, or -1.
 */
int cli_window_hold(cli_window *w, const swarmik_ik *ik, uint64_t id, const swarmik_ik_request *req,
                    const swarmik_ik_result *r, double (*clock)(void *), cli_window_write_fn write,
                    void *ctx);

/*
 * Write every held row (the end of a path); with begin, the next path
 * begins with the same robot, rows and rules from start (NULL: cold).  0,
 * or -1 after a failed write.
 */
int cli_window_flush(cli_window *w, cli_window_write_fn write, void *ctx, const swarmik_real start[],
                     int begin);

/*
 * Hold a row: its target ik (the session's), id, the request's target and
 * the solve's answer r.  The FK passes (and, with clock non-NULL, the time)
 * of a plan it sets off are added to its evaluations (and compute_time_s).
 * 0, or -1 when the library refused (it does not for a row of a begun path).
 */
int cli_window_push(cli_window *w, const swarmik_ik *ik, uint64_t id, const swarmik_ik_request *req,
                    const swarmik_ik_result *r, double (*clock)(void *));

/* The oldest row, judged again where its answer or its start changed, into *out. */
void cli_window_pop(cli_window *w, cli_window_row *out);

#endif
