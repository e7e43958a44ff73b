/*
 * cmd_solve.c - `swarmik solve`: targets x,y,z in, joint angles out (the
 * options are in solve_args.c; each row is one request to the library's IK
 * session, session.h, which owns every rule of a solve and its verdict).
 *
 * One row per target, each solved with the seed swarmik_seed_derive(seed, id),
 * so a row's answer does not depend on the rows around it (sharding gives
 * the rows of one process).  The row id is the `id` column, or else the data
 * row's number (1 for the first row after the header, bad rows counted).
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "cli.h"
#include "commands.h"
#include "opts.h"
#include "output.h"
#include "progress.h"
#include "robotfile.h"
#include "solve_fields.h"
#include "solve_rows.h"
#include "solve_window.h"
#include "table.h"

/* Rows done are handed on at least this often (seconds). */
#define CLI_FLUSH_S 0.1

/* ---- the run ---- */

/* One `solve` command's working state: large (the solver's), so malloc'd once. */
typedef struct solve_run {
    const cli_solve_args *a;
    const swarmik_robot *robot;
    FILE *msg;                /* messages (stderr; NULL: none) */
    cli_table t;
    cli_solve_columns cols;   /* of the input */
    cli_out out;              /* the result rows */
    cli_out trace;            /* --trace FILE, when tracing */
    int tracing;
    uint64_t id;
    swarmik_ik_request req;   /* the command's request; each row sets its target, start, seed */
    int with_dq;              /* rows have starts: the dq_deg column */
    cli_solve_path path;      /* each row's start and time step (solve_rows.h) */
    const char *robot_name;   /* --robot, for messages */
    double flushed;           /* cli_clock when the rows were last handed on (--no-times) */
    double unflushed_s;       /* solving time since then */
    swarmik_ik_session session; /* the current row's solve */
    swarmik_solutions set;      /* --solutions: the current row's answers */
    int holding;                /* --lookahead: rows wait in the window (solve_window.h) */
    cli_window win;
} solve_run;

/* The id, the solution's number (0: no such column) and the solver's name: the first fields. */
static void put_head(cli_row_text *t, uint64_t id, int solution, const char *solver, int refine)
{
    t->bad |= cli_put_u64(t->buf, sizeof t->buf, &t->pos, id);
    if (solution > 0)
        cli_row_long(t, solution);
    t->bad |= cli_put_char(t->buf, sizeof t->buf, &t->pos, ',');
    t->bad |= cli_put_str(t->buf, sizeof t->buf, &t->pos, solver);
    if (refine)
        t->bad |= cli_put_str(t->buf, sizeof t->buf, &t->pos, "+refine");
}

/* Joint values: degrees, metres for a prismatic joint. */
static void put_angles(cli_row_text *t, const swarmik_robot *robot, const swarmik_real *x, cli_units u)
{
    int j;
    for (j = 0; j < robot->n; j++)
        cli_row_real(t, cli_joint_to_user(robot, j, x[j], u));
}

/* The trace hook: one row per iteration. */
static int trace_row(void *ctx, const swarmik_result *r)
{
    solve_run *run = ctx;
    cli_row_text t;
    t.pos = 0;
    t.bad = 0;
    put_head(&t, run->id, 0, swarmik_solver_name(run->req.solver), 0);
    cli_row_long(&t, r->iterations);
    cli_row_real(&t, (double)r->f);
    put_angles(&t, run->robot, r->x, run->a->units);
    if (!run->a->no_times)
        cli_row_real(&t, r->compute_time_s);
    t.bad |= cli_put_char(t.buf, sizeof t.buf, &t.pos, '\n');
    if (!t.bad)
        (void)cli_out_write(&run->trace, t.buf, t.pos);
    return 0;
}

/*
 * The hook when there is no trace: a signal (SIGINT, SIGTERM, SIGHUP) that
 * came during a long row ends the process here, after an iteration, with the
 * lines written so far handed on whole (output.c) and this row not written,
 * instead of when the row would end.  Returning 0 changes no answer.
 */
static int watch_signals(void *ctx, const swarmik_result *r)
{
    (void)ctx;
    (void)r;
    cli_signal_check();
    return 0;
}

static void write_headers(solve_run *run)
{
    int j, n = run->robot->n;
    (void)cli_out_puts(&run->out, run->a->solutions > 0 ? "id,solution,solver,x,y,z" : "id,solver,x,y,z");
    if (run->cols.mode == SWARMIK_IK_POSE)
        (void)cli_out_puts(&run->out, ",qx,qy,qz,qw");
    else if (run->cols.mode == SWARMIK_IK_AXIS)
        (void)cli_out_puts(&run->out, ",ax,ay,az");
    for (j = 0; j < n; j++)
        (void)cli_out_printf(&run->out, ",q%d", j + 1);
    (void)cli_out_printf(&run->out, ",error_m%s,iterations,best_iteration,evaluations%s%s%s%s%s,status\n",
                         run->cols.mode == SWARMIK_IK_POSITION ? "" : ",rot_error_rad",
                         run->a->no_times ? "" : ",solution_time_s,compute_time_s",
                         !run->with_dq ? "" : run->a->units == CLI_UNITS_RAD ? ",dq_rad" : ",dq_deg",
                         run->path.timed ? ",speed_ratio" : "",
                         run->a->print_preference ? ",preference_value" : "",
                         run->req.collision ? ",clearance_m" : "");
    if (!run->tracing)
        return;
    (void)cli_out_puts(&run->trace, "id,solver,iteration,best_error_m");
    for (j = 0; j < n; j++)
        (void)cli_out_printf(&run->trace, ",q%d", j + 1);
    (void)cli_out_puts(&run->trace, run->a->no_times ? "\n" : ",elapsed_s\n");
}

/* The dq_deg field (empty without a start), speed_ratio (empty untimed), the
 * preference's value (--print-preference) and the status. */
static void put_path_fields(const solve_run *run, const swarmik_ik_result *r, cli_row_text *t)
{
    double shown = 0;
    int j;
    /* in the output's units: degrees (metres for a prismatic joint) */
    for (j = 0; j < run->robot->n && r->has_start; j++)
        shown = fmax(shown, fabs(cli_joint_to_user(run->robot, j, r->q[j], run->a->units) -
                                 cli_joint_to_user(run->robot, j, r->start[j], run->a->units)));
    if (run->with_dq) {
        t->bad |= cli_put_char(t->buf, sizeof t->buf, &t->pos, ',');
        if (r->has_start)
            t->bad |= cli_put_real(t->buf, sizeof t->buf, &t->pos, shown);
    }
    if (run->path.timed) {
        t->bad |= cli_put_char(t->buf, sizeof t->buf, &t->pos, ',');
        if (r->has_start && run->req.dt > 0)
            t->bad |= cli_put_real(t->buf, sizeof t->buf, &t->pos, (double)r->speed_ratio);
    }
    if (run->a->print_preference) { /* empty without a value (solve_fields.h) */
        double v;
        t->bad |= cli_put_char(t->buf, sizeof t->buf, &t->pos, ',');
        if (cli_preference_value(run->robot, &run->req, r, run->a->units, &v) == 0)
            t->bad |= cli_put_real(t->buf, sizeof t->buf, &t->pos, v);
    }
    t->bad |= cli_put_clearance_field(t->buf, sizeof t->buf, &t->pos, run->req.collision, r->clearance_m);
    t->bad |= cli_put_char(t->buf, sizeof t->buf, &t->pos, ',');
    t->bad |= cli_put_str(t->buf, sizeof t->buf, &t->pos, swarmik_ik_verdict_name(r->verdict));
}

/*
 * Rows reach a pipeline as they come: written once CLI_FLUSH_S of solving has
 * passed since they were last handed on (the rows' own compute_time_s added
 * up; the clock itself with --no-times), and before the reader waits for more
 * input (cli_reader_direct), but not with a write(2) per row, which costs as
 * much as a fast row's solve.
 */
static void hand_on(solve_run *run, double compute_time_s)
{
    if (compute_time_s >= 0) {
        run->unflushed_s += compute_time_s;
    } else {
        double now = cli_clock(NULL);
        run->unflushed_s = now - run->flushed;
        if (run->unflushed_s >= CLI_FLUSH_S)
            run->flushed = now;
    }
    if (run->unflushed_s < CLI_FLUSH_S)
        return;
    (void)cli_out_flush(&run->out);
    run->unflushed_s = 0;
}

/* One output row: answer r of row id, target at x and o (solution 1..k, or 0: no column). */
static int write_answer(solve_run *run, uint64_t id, const swarmik_real x[3], const swarmik_real o[4],
                        const swarmik_ik_result *r, int solution)
{
    const swarmik_ik_request *q = &run->req;
    cli_row_text t;
    int k, n_orient = q->mode == SWARMIK_IK_POSE ? 4 : q->mode == SWARMIK_IK_AXIS ? 3 : 0;
    t.pos = 0;
    t.bad = 0;
    put_head(&t, id, solution, swarmik_solver_name(q->solver), q->refine);
    for (k = 0; k < 3; k++)
        cli_row_real(&t, (double)x[k]);
    for (k = 0; k < n_orient; k++)
        cli_row_real(&t, (double)o[k]);
    put_angles(&t, run->robot, r->q, run->a->units);
    cli_row_real(&t, (double)r->error);
    if (q->mode != SWARMIK_IK_POSITION)
        cli_row_real(&t, (double)r->rot_error);
    cli_row_long(&t, r->iterations);
    cli_row_long(&t, r->best_iteration);
    cli_row_long(&t, r->evaluations);
    if (!run->a->no_times) {
        cli_row_real(&t, r->solution_time_s);
        cli_row_real(&t, r->compute_time_s);
    }
    put_path_fields(run, r, &t);
    t.bad |= cli_put_char(t.buf, sizeof t.buf, &t.pos, '\n');
    if (t.bad) {
        cli_reader_report(&run->t.in, run->t.in.line, "output row too long");
        return -1;
    }
    (void)cli_out_write(&run->out, t.buf, t.pos);
    hand_on(run, r->compute_time_s);
    return 0;
}

/* --solutions: every answer of the current row, one output row each; the first, or NULL. */
static const swarmik_ik_result *solve_set(solve_run *run)
{
    swarmik_status st = swarmik_solutions_init(&run->set, run->robot, &run->req, &run->a->sol);
    int k, n;
    if (st == SWARMIK_OK)
        st = swarmik_solutions_run(&run->set) == SWARMIK_DONE ? SWARMIK_OK : SWARMIK_EINVAL;
    if (st != SWARMIK_OK) {
        cli_reader_report(&run->t.in, run->t.in.line, "cannot solve this target: %s",
                          swarmik_status_name(st));
        return NULL;
    }
    n = swarmik_solutions_count(&run->set);
    for (k = 0; k < n; k++)
        if (write_answer(run, run->id, run->req.position, run->req.orientation,
                         swarmik_solutions_get(&run->set, k), k + 1) != 0)
            return NULL;
    return swarmik_solutions_get(&run->set, 0);
}

/* --lookahead: write a row the window gives out (solve_window.h). */
static int write_held(void *ctx, const cli_window_row *h)
{
    return write_answer(ctx, h->id, h->position, h->orientation, &h->r, 0);
}

/* A signal ends the run: the held rows (solved, as they stand) go out first. */
static void write_held_on_signal(void *ctx)
{
    solve_run *run = ctx;
    (void)cli_window_flush(&run->win, write_held, run, NULL, 0);
}

/* Solve the current row's request and write its output row (rows, with --solutions). */
static int solve_target(solve_run *run)
{
    const swarmik_ik_result *r;
    if (run->a->solutions > 0) {
        r = solve_set(run);
        if (r == NULL)
            return -1;
    } else {
        swarmik_status st = swarmik_ik_session_init(&run->session, run->robot, &run->req);
        if (st == SWARMIK_OK)
            st = swarmik_ik_session_run(&run->session) == SWARMIK_DONE ? SWARMIK_OK : SWARMIK_EINVAL;
        if (st != SWARMIK_OK) {
            cli_reader_report(&run->t.in, run->t.in.line, "cannot solve this target: %s",
                       swarmik_status_name(st));
            return -1;
        }
        r = swarmik_ik_session_result(&run->session);
        if (run->holding) { /* held; the next row starts where the window says */
            if (cli_window_hold(&run->win, &run->session.ik, run->id, &run->req, r,
                                run->req.hooks.clock, write_held, run) != 0)
                return -1;
            cli_solve_path_answer(&run->path, cli_window_start(&run->win), run->robot->n);
            return 0;
        }
        if (write_answer(run, run->id, run->req.position, run->req.orientation, r, 0) != 0)
            return -1;
    }
    if (run->a->follow)
        cli_solve_path_answer(&run->path, r->q, run->robot->n);
    return 0;
}

/* Parse the current row: 0 and solved, or -1 after a message. */
static int solve_row(solve_run *run)
{
    if (cli_solve_row_target(&run->cols, &run->t, &run->id, &run->req) != 0 ||
        (run->with_dq && cli_solve_row_path(&run->path, &run->cols, &run->t, run->robot,
                                            run->a->units, &run->req) != 0))
        return -1;
    run->req.seed = swarmik_seed_derive(run->a->seed, run->id);
    if (run->holding && !run->path.have_prev && /* a chain (re)starts: the last path's rows first */
        cli_window_flush(&run->win, write_held, run, run->path.has_init ? run->path.init : NULL, 1) != 0)
        return -1;
    return solve_target(run);
}

static int output_failed(const solve_run *run)
{
    return cli_out_failed(&run->out) || (run->tracing && cli_out_failed(&run->trace));
}

static int solve_stream(solve_run *run, FILE *fp, const char *name)
{
    cli_progress prog;
    int r, bad = 0;
    if (cli_table_begin(&run->t, fp, name, run->msg) != 0 ||
        cli_solve_columns_map(&run->cols, &run->t, run->msg, run->robot->n, run->a->follow,
                              run->a->row_starts) != 0)
        return CLI_EXIT_DATAERR;
    run->t.in.strict = run->a->strict; /* so the reader's messages do not say "skipped" */
    if (cli_solve_path_timing(&run->path, &run->cols, &run->t, run->msg, run->a->velocity_scale,
                              run->a->req.solver == SWARMIK_SOLVER_HYBRID, run->req.vmax,
                              run->robot->n, run->robot_name) != 0)
        return CLI_EXIT_DATAERR;
    run->req.mode = run->cols.mode;
    run->holding = cli_window_applies(run->a->lookahead, &run->req, run->robot->n,
                                      run->a->solutions, run->path.timed);
    if (run->holding) {
        cli_window_begin(&run->win, run->robot, run->a->lookahead, &run->req, NULL);
        cli_signal_before_end(write_held_on_signal, run);
    }
    write_headers(run);
    cli_progress_begin(&prog, run->a->progress, fp, run->msg);
    /* Stop at the first failed write (of the rows or of the trace): nobody gets the rest. */
    while (!output_failed(run) && (r = cli_table_next(&run->t)) != 0) {
        if (r < 0 || solve_row(run) != 0) {
            bad = 1;
            if (run->a->strict)
                break;
        }
        cli_progress_row(&prog);
    }
    if (run->holding && cli_window_flush(&run->win, write_held, run, NULL, 0) != 0)
        bad = 1;
    cli_signal_before_end(NULL, NULL);
    cli_progress_end(&prog);
    if (!(bad && run->a->strict) && cli_table_end(&run->t) != 0)
        bad = 1;
    return bad ? CLI_EXIT_DATAERR : CLI_EXIT_OK;
}

/* Open the input (and the trace), solve every row, close, flush: the exit status. */
static int solve_file(solve_run *run)
{
    const cli_solve_args *a = run->a;
    const char *name;
    cli_file_id inputs[2];
    int rc, out;
    FILE *fp;
    rc = cli_open_input(run->msg, a->input, &name, &fp);
    if (rc != 0)
        return rc;
    if (a->trace != NULL) {
        /* Neither the input nor the robot file may be the trace: it would be emptied. */
        inputs[0] = cli_file_id_stream(fp);
        inputs[1] = cli_file_id_path(a->robot);
        rc = cli_out_open_file(&run->trace, a->trace, "--trace", inputs, 2, run->msg);
        if (rc != 0) {
            cli_close_input(fp);
            return rc;
        }
        run->tracing = 1;
    }
    cli_out_stdout(&run->out);
    rc = solve_stream(run, fp, name);
    cli_close_input(fp);
    out = cli_out_close(&run->out, run->msg);
    if (run->tracing) {
        if (cli_out_close(&run->trace, run->msg) != 0)
            rc = CLI_EXIT_IOERR;
        cli_out_close_file(&run->trace);
    }
    return out != 0 ? out : rc;
}

int cli_cmd_solve(int argc, char **argv, FILE *msg)
{
    cli_solve_args a;
    swarmik_robot robot;
    swarmik_real vmax[SWARMIK_MAX_JOINTS];
    swarmik_collision *model;
    solve_run *run;
    char err[200];
    int j;
    int rc = cli_solve_parse(argc, argv, &a, err, sizeof err);
    if (rc == CLI_PARSE_HELP) {
        cli_help_solve(stdout);
        return cli_finish_output(msg);
    }
    if (rc == CLI_PARSE_VERSION) {
        cli_print_version(stdout);
        return cli_finish_output(msg);
    }
    if (rc != CLI_PARSE_OK) {
        cli_error(msg, "solve: %s", err);
        if (msg != NULL)
            fputs("usage: swarmik solve [options] [FILE]   (swarmik solve --help for more)\n", msg);
        return CLI_EXIT_USAGE;
    }
    rc = cli_keepout_load(msg, &a.ko, a.robot, a.base, a.tip, &robot, vmax, &model);
    if (rc != 0)
        return rc;
    /* Hundreds of KiB (the solver's state): once per command, zeroed, freed below. */
    run = calloc(1, sizeof *run);
    if (run == NULL) {
        cli_error(msg, "solve: out of memory (%lu bytes)", (unsigned long)sizeof *run);
        free(model);
        return CLI_EXIT_OSERR;
    }
    run->a = &a;
    run->robot = &robot;
    run->msg = msg;
    run->req = a.req; /* the mode from the columns, then each row's target, start and seed */
    run->req.collision = model; /* keep-out (keepout.h): NULL without a model */
    run->req.clearance = (swarmik_real)a.ko.clearance;
    run->req.hooks.clock = a.no_times ? NULL : cli_clock;
    run->req.hooks.trace = a.trace != NULL ? trace_row : watch_signals;
    run->req.hooks.trace_ctx = run;
    run->with_dq = a.req.start.has_start;
    run->robot_name = a.robot;
    for (j = 0; j < robot.n; j++) /* checked once the input says whether the path is timed */
        run->req.vmax[j] = vmax[j] * (swarmik_real)(a.velocity_scale > 0 ? a.velocity_scale : 1);
    run->path.row_starts = a.row_starts, run->path.follow = a.follow, run->path.dt = a.dt;
    run->path.has_init = a.init != NULL;
    if (a.init != NULL && cli_solve_parse_init(&robot, a.init, a.units, run->path.init, err, sizeof err) != 0) {
        cli_error(msg, "solve: %s", err);
        rc = CLI_EXIT_USAGE;
    } else
        rc = solve_file(run);
    free(run);
    free(model);
    return rc;
}
