/*
 * cmd_solve.c - `swarmik solve`: targets x,y,z in, joint angles out (the
 * options are in solve_args.c, the solvers in the library: solver.h).
 *
 * One row per target, each solved with the seed swarmik_seed_derive(seed, id),
 * so a row's answer does not depend on the rows around it (sharding gives
 * the rows of one process).  The row id is the `id` column, or else the data
 * row's number (1 for the first row after the header, bad rows counted).
 */
#include <stdlib.h>
#include <string.h>
#include "cli.h"
#include "commands.h"
#include "opts.h"
#include "progress.h"
#include "robotfile.h"
#include "table.h"

/* Targets farther out would overflow squared distances in float; no arm is this large. */
#define CLI_MAX_COORD 1e15

/* ---- the run ---- */

/* One `solve` command's working state: large (the solver's), so malloc'd once. */
typedef struct solve_run {
    const cli_solve_args *a;
    const swarmik_robot *robot;
    FILE *msg;                /* messages (stderr; NULL: none) */
    cli_table t;
    int xcol[3], id_col;
    FILE *trace;
    uint64_t id;
    swarmik_solver solver;    /* the current row's solve */
} solve_run;

/* Joint values: degrees, metres for a prismatic joint. */
static void put_angles(char *buf, size_t cap, size_t *pos, int *bad, const swarmik_robot *robot,
                       const swarmik_real *x)
{
    int j;
    for (j = 0; j < robot->n; j++) {
        *bad |= cli_put_str(buf, cap, pos, ",");
        *bad |= cli_put_real(buf, cap, pos, cli_joint_to_user(robot, j, x[j]));
    }
}

/* The trace hook: one row per iteration. */
static int trace_row(void *ctx, const swarmik_result *r)
{
    solve_run *run = ctx;
    char row[8192];
    size_t pos = 0;
    int bad = 0;
    bad |= cli_put_u64(row, sizeof row, &pos, run->id);
    bad |= cli_put_str(row, sizeof row, &pos, ",");
    bad |= cli_put_str(row, sizeof row, &pos, swarmik_solver_name(run->a->config.kind));
    bad |= cli_put_str(row, sizeof row, &pos, ",");
    bad |= cli_put_long(row, sizeof row, &pos, r->iterations);
    bad |= cli_put_str(row, sizeof row, &pos, ",");
    bad |= cli_put_real(row, sizeof row, &pos, (double)r->f);
    put_angles(row, sizeof row, &pos, &bad, run->robot, r->x);
    if (!run->a->no_times) {
        bad |= cli_put_str(row, sizeof row, &pos, ",");
        bad |= cli_put_real(row, sizeof row, &pos, r->compute_time_s);
    }
    bad |= cli_put_str(row, sizeof row, &pos, "\n");
    if (!bad)
        fputs(row, run->trace);
    return 0;
}

static void write_headers(const solve_run *run)
{
    int j, n = run->robot->n;
    fputs("id,solver,x,y,z", stdout);
    for (j = 0; j < n; j++)
        printf(",q%d", j + 1);
    printf(",error_m,iterations,best_iteration,evaluations%s,status\n",
           run->a->no_times ? "" : ",solution_time_s,compute_time_s");
    if (run->trace == NULL)
        return;
    fputs("id,solver,iteration,best_error_m", run->trace);
    for (j = 0; j < n; j++)
        fprintf(run->trace, ",q%d", j + 1);
    fputs(run->a->no_times ? "\n" : ",elapsed_s\n", run->trace);
}

/* Solve the current row's target and write its output row. */
static int solve_target(solve_run *run, const swarmik_real target[3])
{
    const swarmik_solver_config *cfg = &run->a->config;
    const swarmik_result *r;
    swarmik_hooks hooks;
    swarmik_problem problem;
    swarmik_ik ik;
    char row[8192];
    size_t pos = 0;
    int bad = 0, k;
    swarmik_status st = swarmik_ik_init(&ik, run->robot, target, &problem);
    hooks.clock = run->a->no_times ? NULL : cli_clock;
    hooks.clock_ctx = NULL;
    hooks.trace = run->trace != NULL ? trace_row : NULL;
    hooks.trace_ctx = run;
    if (st == SWARMIK_OK)
        st = swarmik_solver_init(&run->solver, cfg, &problem,
                                 swarmik_seed_derive(run->a->seed, run->id), &hooks);
    if (st == SWARMIK_OK)
        st = swarmik_solver_run(&run->solver) == SWARMIK_DONE ? SWARMIK_OK : SWARMIK_EINVAL;
    if (st != SWARMIK_OK) {
        cli_report(run->msg, run->t.in.name, run->t.in.line, "cannot solve this target: %s",
                   swarmik_status_name(st));
        return -1;
    }
    r = swarmik_solver_result(&run->solver);
    bad |= cli_put_u64(row, sizeof row, &pos, run->id);
    bad |= cli_put_str(row, sizeof row, &pos, ",");
    bad |= cli_put_str(row, sizeof row, &pos, swarmik_solver_name(cfg->kind));
    if (cfg->refine)
        bad |= cli_put_str(row, sizeof row, &pos, "+refine");
    for (k = 0; k < 3; k++) {
        bad |= cli_put_str(row, sizeof row, &pos, ",");
        bad |= cli_put_real(row, sizeof row, &pos, (double)target[k]);
    }
    put_angles(row, sizeof row, &pos, &bad, run->robot, r->x);
    bad |= cli_put_str(row, sizeof row, &pos, ",");
    bad |= cli_put_real(row, sizeof row, &pos, (double)r->f);
    bad |= cli_put_str(row, sizeof row, &pos, ",");
    bad |= cli_put_long(row, sizeof row, &pos, r->iterations);
    bad |= cli_put_str(row, sizeof row, &pos, ",");
    bad |= cli_put_long(row, sizeof row, &pos, r->best_iteration);
    bad |= cli_put_str(row, sizeof row, &pos, ",");
    bad |= cli_put_long(row, sizeof row, &pos, r->evaluations);
    if (!run->a->no_times) {
        bad |= cli_put_str(row, sizeof row, &pos, ",");
        bad |= cli_put_real(row, sizeof row, &pos, r->solution_time_s);
        bad |= cli_put_str(row, sizeof row, &pos, ",");
        bad |= cli_put_real(row, sizeof row, &pos, r->compute_time_s);
    }
    bad |= cli_put_str(row, sizeof row, &pos, ",");
    bad |= cli_put_str(row, sizeof row, &pos,
                       swarmik_ik_verdict_name(swarmik_ik_judge(&ik, r->f, swarmik_solver_tolerance(cfg))));
    bad |= cli_put_str(row, sizeof row, &pos, "\n");
    if (bad) {
        cli_report(run->msg, run->t.in.name, run->t.in.line, "output row too long");
        return -1;
    }
    fputs(row, stdout);
    /* A row costs milliseconds: hand it on at once, so a pipeline sees rows as they come. */
    fflush(stdout);
    return 0;
}

/* Parse the current row: 0 and solved, or -1 after a message. */
static int solve_row(solve_run *run)
{
    static const char *const axis[3] = {"x", "y", "z"};
    swarmik_real target[3];
    int k;
    run->id = (uint64_t)run->t.ordinal;
    if (run->id_col >= 0 && cli_parse_u64(run->t.fields[run->id_col], &run->id) != CLI_NUM_OK) {
        cli_report(run->msg, run->t.in.name, run->t.in.line, "id '%s' is not a non-negative integer",
                   run->t.fields[run->id_col]);
        return -1;
    }
    for (k = 0; k < 3; k++) {
        const char *f = run->t.fields[run->xcol[k]];
        double v;
        cli_num r = cli_parse_real(f, &v);
        if (r != CLI_NUM_OK) {
            cli_report(run->msg, run->t.in.name, run->t.in.line, "%s: '%s' %s", axis[k], f,
                       cli_num_phrase(r));
            return -1;
        }
        if (v > CLI_MAX_COORD || v < -CLI_MAX_COORD) {
            cli_report(run->msg, run->t.in.name, run->t.in.line, "%s: '%s' is beyond %g m", axis[k], f,
                       CLI_MAX_COORD);
            return -1;
        }
        target[k] = (swarmik_real)v;
    }
    return solve_target(run, target);
}

static int map_columns(solve_run *run)
{
    static const char *const axis[3] = {"x", "y", "z"};
    int k;
    for (k = 0; k < 3; k++) {
        run->xcol[k] = cli_table_column(&run->t, axis[k]);
        if (run->xcol[k] == -1)
            cli_report(run->msg, run->t.in.name, run->t.header_line,
                       "missing column '%s' (targets need x,y,z)", axis[k]);
        if (run->xcol[k] < 0)
            return -1;
    }
    run->id_col = cli_table_column(&run->t, "id");
    return run->id_col == -2 ? -1 : 0;
}

static int solve_stream(solve_run *run, FILE *fp, const char *name)
{
    cli_progress prog;
    int r, bad = 0;
    if (cli_table_begin(&run->t, fp, name, run->msg) != 0 || map_columns(run) != 0)
        return CLI_EXIT_DATAERR;
    write_headers(run);
    cli_progress_begin(&prog, run->a->progress, fp, run->msg);
    while ((r = cli_table_next(&run->t)) != 0) {
        if (r < 0 || solve_row(run) != 0) {
            bad = 1;
            if (run->a->strict)
                break;
        }
        cli_progress_row(&prog);
        if (ferror(stdout))
            break;
    }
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
    int rc, out;
    FILE *fp = cli_open_input(run->msg, a->input, &name);
    if (fp == NULL)
        return CLI_EXIT_NOINPUT;
    if (a->trace != NULL && (run->trace = fopen(a->trace, "w")) == NULL) {
        cli_error(run->msg, "--trace %s: cannot open for writing", a->trace);
        cli_close_input(fp);
        return CLI_EXIT_USAGE;
    }
    rc = solve_stream(run, fp, name);
    cli_close_input(fp);
    if (run->trace != NULL) {
        int failed = fflush(run->trace) != 0 || ferror(run->trace);
        if (fclose(run->trace) != 0 || failed) {
            cli_error(run->msg, "--trace %s: write error", a->trace);
            rc = CLI_EXIT_IOERR;
        }
    }
    out = cli_finish_output(run->msg);
    return out != 0 ? out : rc;
}

int cli_cmd_solve(int argc, char **argv, FILE *msg)
{
    cli_solve_args a;
    swarmik_robot robot;
    solve_run *run;
    char err[200];
    int rc = cli_solve_parse(argc, argv, &a, err, sizeof err);
    if (rc == CLI_PARSE_HELP) {
        cli_help_solve(stdout);
        return CLI_EXIT_OK;
    }
    if (rc == CLI_PARSE_VERSION) {
        cli_print_version(stdout);
        return CLI_EXIT_OK;
    }
    if (rc != CLI_PARSE_OK) {
        cli_error(msg, "solve: %s", err);
        if (msg != NULL)
            fputs("usage: swarmik solve [options] [FILE]   (swarmik solve --help for more)\n", msg);
        return CLI_EXIT_USAGE;
    }
    rc = cli_robot_load_chain(msg, a.robot, a.base, a.tip, &robot);
    if (rc != 0)
        return rc;
    /* Hundreds of KiB (the solver's state): once per command, zeroed, freed below. */
    run = calloc(1, sizeof *run);
    if (run == NULL) {
        cli_error(msg, "solve: out of memory (%lu bytes)", (unsigned long)sizeof *run);
        return CLI_EXIT_OSERR;
    }
    run->a = &a;
    run->robot = &robot;
    run->msg = msg;
    rc = solve_file(run);
    free(run);
    return rc;
}
