/*
 * cmd_solve.c - `swarmik solve`: targets x,y,z in, joint angles out.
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

enum {
    OPT_SOLVER = 1, OPT_POP, OPT_ITERS, OPT_LIMIT, OPT_SELECTION, OPT_VARIANT, OPT_C1, OPT_C2,
    OPT_CHI, OPT_WSTART, OPT_WEND, OPT_VMAX, OPT_TOL, OPT_SEED, OPT_ROBOT, OPT_TRACE,
    OPT_NO_TIMES, OPT_STRICT, OPT_PROGRESS, OPT_QUIET, OPT_HELP, OPT_VERSION, OPT_REFINE
};

static const cli_option solve_options[] = {
    {"solver", 'a', 1, OPT_SOLVER},
    {"pop", 'p', 1, OPT_POP},
    {"iters", 'i', 1, OPT_ITERS},
    {"limit", 0, 1, OPT_LIMIT},
    {"selection", 0, 1, OPT_SELECTION},
    {"pso-variant", 0, 1, OPT_VARIANT},
    {"c1", 0, 1, OPT_C1},
    {"c2", 0, 1, OPT_C2},
    {"chi", 0, 1, OPT_CHI},
    {"w-start", 0, 1, OPT_WSTART},
    {"w-end", 0, 1, OPT_WEND},
    {"vmax", 0, 1, OPT_VMAX},
    {"tol", 't', 1, OPT_TOL},
    {"seed", 's', 1, OPT_SEED},
    {"robot", 'r', 1, OPT_ROBOT},
    {"trace", 'T', 1, OPT_TRACE},
    {"no-times", 0, 0, OPT_NO_TIMES},
    {"strict", 0, 0, OPT_STRICT},
    {"progress", 0, 0, OPT_PROGRESS},
    {"quiet", 'q', 0, OPT_QUIET},
    {"refine", 0, 0, OPT_REFINE},
    {"help", 'h', 0, OPT_HELP},
    {"version", 'V', 0, OPT_VERSION},
    {NULL, 0, 0, 0}
};

void cli_help_solve(FILE *out)
{
    const cli_solver *s;
    fprintf(out,
            "usage: swarmik solve [options] [FILE]\n"
            "\n"
            "Inverse kinematics for each target row of FILE (or stdin).  Input: CSV with\n"
            "columns x,y,z in metres and an optional id (other columns are ignored).\n"
            "Without an id column a row's id is its data row number (1 = first row after\n"
            "the header; bad rows count).\n"
            "Output: id,solver,x,y,z,q1..qN,error_m,iterations,best_iteration,evaluations,\n"
            "        solution_time_s,compute_time_s,status\n"
            "  x,y,z is the target, q the answer in degrees, error_m the distance from it in\n"
            "  metres (the paper's Eq. 13), best_iteration the iteration that found it.\n"
            "\n"
            "  -a, --solver NAME    the algorithm (default abc):\n");
    for (s = cli_solvers; s->name != NULL; s++)
        fprintf(out, "                         %-5s %s\n", s->name, s->summary);
    fprintf(out,
            "  -p, --pop N          ABC colony size NP (even; NP/2 food sources) or PSO\n"
            "                       particles; default 100 (abc, gabc), 300 (pso); at most %d\n"
            "  -i, --iters N        iterations (ABC cycles), default 500; at most %ld\n"
            "      --limit N        ABC abandonment limit, default (NP/2) * joints\n"
            "      --selection S    ABC onlookers: karaboga (0.9 fit/max + 0.1, default) or\n"
            "                       roulette (the paper's Eq. 10, fit/sum fit)\n"
            "      --pso-variant V  constriction (default: chi 0.7298, c1 = c2 = 1.49618) or\n"
            "                       inertia (w 0.9 -> 0.4, c1 = c2 = 2)\n"
            "      --c1 C, --c2 C   PSO acceleration constants\n"
            "      --chi X          PSO constriction factor\n"
            "      --w-start W, --w-end W   PSO inertia weight, first and last iteration\n"
            "      --vmax F         PSO velocity clamp, share of each joint's range (0.5)\n"
            "  -t, --tol T          stop a row once its error is <= T metres; default 0 runs\n"
            "                       the whole budget, as the paper did (the hybrid: 1e-9 m)\n"
            "      --refine         polish each answer with bounded Levenberg-Marquardt\n"
            "                       (within the joint limits; solver column NAME+refine)\n"
            "  -s, --seed S         run seed, 0..2^64-1 (default 1)\n"
            "  -r, --robot FILE     DH table CSV (default: the paper's 7-DOF arm)\n"
            "  -T, --trace FILE     write id,solver,iteration,best_error_m,q1..qN,elapsed_s\n"
            "                       for every iteration (0 = initial population) to FILE\n"
            "      --no-times       leave out solution_time_s and compute_time_s (and the\n"
            "                       trace's elapsed_s), so that runs compare byte for byte\n"
            "      --strict         stop at the first bad row\n"
            "      --progress       show progress on stderr even when it is not a terminal\n"
            "  -q, --quiet          no progress\n"
            "  -h, --help           this help\n"
            "  -V, --version        the version\n"
            "\n"
            "status: ok             the answer (within the solver's tolerance, if it has one)\n"
            "        not_converged  the error is above the solver's tolerance: --tol T, or\n"
            "                       the hybrid's own (1e-9 m; 1e-5 m in float) without it\n"
            "        unreachable    the target is farther from the first joint's axis point\n"
            "                       (0,0,d1) than |a1| + sum sqrt(a^2+d^2) of the other\n"
            "                       joints: no pose reaches it; solved best-effort anyway\n"
            "\n"
            "Exit status: 0 all rows good, 65 some input row was bad (reported on stderr\n"
            "as swarmik: FILE:LINE: what; the good rows are still solved), 2 usage error.\n",
            SWARMIK_MAX_POP, (long)SWARMIK_MAX_ITERATIONS);
}

static int parse_param(cli_opts *s, int id, cli_solver_params *p, char *err, size_t errlen)
{
    double *target = NULL;
    unsigned bit = 0;
    cli_num r;
    switch (id) {
    case OPT_POP:
        p->given |= CLI_P_POP;
        r = cli_parse_long(s->arg, 1, 2000000000L, &p->pop);
        if (r != CLI_NUM_OK) {
            snprintf(err, errlen, "--pop '%.40s': expected a positive integer (at most %d in this build)",
                     s->arg, SWARMIK_MAX_POP);
            return -1;
        }
        return 0;
    case OPT_ITERS:
        p->given |= CLI_P_ITERS;
        r = cli_parse_long(s->arg, 0, 2000000000L, &p->iters);
        if (r != CLI_NUM_OK) {
            snprintf(err, errlen, "--iters '%.40s': expected an integer >= 0 (at most %ld in this build)",
                     s->arg, (long)SWARMIK_MAX_ITERATIONS);
            return -1;
        }
        return 0;
    case OPT_LIMIT:
        p->given |= CLI_P_LIMIT;
        if (cli_parse_long(s->arg, 0, 2000000000L, &p->limit) != CLI_NUM_OK) {
            snprintf(err, errlen, "--limit '%.40s': expected an integer >= 0 (0: (NP/2) * joints)", s->arg);
            return -1;
        }
        return 0;
    case OPT_SELECTION:
        p->given |= CLI_P_SELECTION;
        if (strcmp(s->arg, "karaboga") == 0)
            p->selection = SWARMIK_ABC_SELECT_KARABOGA;
        else if (strcmp(s->arg, "roulette") == 0)
            p->selection = SWARMIK_ABC_SELECT_ROULETTE;
        else {
            snprintf(err, errlen, "--selection '%.40s': expected karaboga or roulette", s->arg);
            return -1;
        }
        return 0;
    case OPT_VARIANT:
        p->given |= CLI_P_VARIANT;
        if (strcmp(s->arg, "constriction") == 0)
            p->variant = SWARMIK_PSO_CONSTRICTION;
        else if (strcmp(s->arg, "inertia") == 0)
            p->variant = SWARMIK_PSO_INERTIA;
        else {
            snprintf(err, errlen, "--pso-variant '%.40s': expected constriction or inertia", s->arg);
            return -1;
        }
        return 0;
    case OPT_C1: target = &p->c1; bit = CLI_P_C1; break;
    case OPT_C2: target = &p->c2; bit = CLI_P_C2; break;
    case OPT_CHI: target = &p->chi; bit = CLI_P_CHI; break;
    case OPT_WSTART: target = &p->w_start; bit = CLI_P_WSTART; break;
    case OPT_WEND: target = &p->w_end; bit = CLI_P_WEND; break;
    case OPT_VMAX: target = &p->vmax; bit = CLI_P_VMAX; break;
    case OPT_TOL: target = &p->tol; bit = CLI_P_TOL; break;
    default:
        return 1; /* not a tuning option */
    }
    p->given |= bit;
    r = cli_parse_real(s->arg, target);
    if (r != CLI_NUM_OK || *target < 0) {
        snprintf(err, errlen, "%.30s '%.40s': expected a finite number >= 0", s->word, s->arg);
        return -1;
    }
    return 0;
}

/* Refuse tuning options the chosen solver would ignore. */
static int check_accepted(const cli_solve_args *a, char *err, size_t errlen)
{
    static const struct { unsigned bit; const char *name; } names[] = {
        {CLI_P_LIMIT, "--limit"}, {CLI_P_SELECTION, "--selection"},
        {CLI_P_VARIANT, "--pso-variant"}, {CLI_P_C1, "--c1"}, {CLI_P_C2, "--c2"},
        {CLI_P_CHI, "--chi"}, {CLI_P_WSTART, "--w-start"}, {CLI_P_WEND, "--w-end"},
        {CLI_P_VMAX, "--vmax"}
    };
    size_t i;
    unsigned extra = a->params.given & ~a->solver->accepts;
    for (i = 0; i < sizeof names / sizeof names[0]; i++)
        if (extra & names[i].bit) {
            snprintf(err, errlen, "%s does not apply to --solver %s", names[i].name, a->solver->name);
            return -1;
        }
    return 0;
}

/* "--solver 'x': expected one of abc, pso, ..." from the table. */
static void unknown_solver(const char *name, char *err, size_t errlen)
{
    const cli_solver *sv;
    size_t pos;
    snprintf(err, errlen, "--solver '%.40s': expected one of", name);
    for (sv = cli_solvers; sv->name != NULL; sv++) {
        pos = strlen(err);
        if (pos + 1 < errlen)
            snprintf(err + pos, errlen - pos, "%s %s", sv == cli_solvers ? "" : ",", sv->name);
    }
}

int cli_solve_parse(int argc, char **argv, cli_solve_args *a, char *err, size_t errlen)
{
    cli_opts s;
    int id, rc;
    memset(a, 0, sizeof *a);
    a->solver = cli_solver_find("abc");
    a->seed = 1;
    cli_solver_params_default(&a->params);
    cli_opts_init(&s, argc, argv);
    while ((id = cli_opts_next(&s, solve_options)) != CLI_OPT_END) {
        rc = parse_param(&s, id, &a->params, err, errlen);
        if (rc < 0)
            return CLI_PARSE_USAGE;
        if (rc == 0)
            continue;
        switch (id) {
        case OPT_SOLVER:
            a->solver = cli_solver_find(s.arg);
            if (a->solver == NULL) {
                unknown_solver(s.arg, err, errlen);
                return CLI_PARSE_USAGE;
            }
            break;
        case OPT_SEED:
            if (cli_parse_seed(s.arg, &a->seed, err, errlen) != 0)
                return CLI_PARSE_USAGE;
            break;
        case OPT_ROBOT: a->robot = s.arg; break;
        case OPT_TRACE: a->trace = s.arg; break;
        case OPT_NO_TIMES: a->no_times = 1; break;
        case OPT_STRICT: a->strict = 1; break;
        case OPT_PROGRESS: a->progress = 1; break;
        case OPT_QUIET: a->progress = -1; break;
        case OPT_REFINE: a->refine = 1; break;
        case OPT_HELP: return CLI_PARSE_HELP;
        case OPT_VERSION: return CLI_PARSE_VERSION;
        case CLI_OPT_OPERAND:
            if (a->input != NULL) {
                snprintf(err, errlen, "solve reads one FILE (got '%.40s' and '%.40s')", a->input, s.arg);
                return CLI_PARSE_USAGE;
            }
            a->input = s.arg;
            break;
        default:
            snprintf(err, errlen, "%s", s.err);
            return CLI_PARSE_USAGE;
        }
    }
    if (check_accepted(a, err, errlen) != 0 ||
        a->solver->configure(&a->config, &a->params, err, errlen) != 0)
        return CLI_PARSE_USAGE;
    return CLI_PARSE_OK;
}

/* ---- the run ---- */

/* One `solve` command's working state: large (the solver's), so malloc'd once. */
typedef struct solve_run {
    const cli_solve_args *a;
    const swarmik_robot *robot;
    FILE *msg;                /* messages (stderr; NULL: none) */
    double center[3], radius;
    cli_table t;
    int xcol[3], id_col;
    FILE *trace;
    uint64_t id;
    cli_solver_ctx solver;    /* the current row's solve */
} solve_run;

static void put_angles(char *buf, size_t cap, size_t *pos, int *bad, const swarmik_real *x, int n)
{
    int j;
    for (j = 0; j < n; j++) {
        *bad |= cli_put_str(buf, cap, pos, ",");
        *bad |= cli_put_real(buf, cap, pos, (double)swarmik_rad2deg(x[j]));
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
    bad |= cli_put_str(row, sizeof row, &pos, run->a->solver->name);
    bad |= cli_put_str(row, sizeof row, &pos, ",");
    bad |= cli_put_long(row, sizeof row, &pos, r->iterations);
    bad |= cli_put_str(row, sizeof row, &pos, ",");
    bad |= cli_put_real(row, sizeof row, &pos, (double)r->f);
    put_angles(row, sizeof row, &pos, &bad, r->x, run->robot->n);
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

static const char *row_status(const solve_run *run, const swarmik_real target[3], swarmik_real f)
{
    double dx = (double)target[0] - run->center[0], dy = (double)target[1] - run->center[1];
    double dz = (double)target[2] - run->center[2];
    if (dx * dx + dy * dy + dz * dz > run->radius * run->radius)
        return "unreachable";
    if (run->a->config.success_tol > 0 && (double)f > run->a->config.success_tol)
        return "not_converged";
    return "ok";
}

/* --refine: polish the solver's answer; *out is r with the refined x, f and work. */
static const swarmik_result *refine_answer(const solve_run *run, const swarmik_real target[3],
                                           const swarmik_result *r, swarmik_result *out)
{
    swarmik_refine_config cfg;
    swarmik_refine_result rr;
    double t0 = run->a->no_times ? -1.0 : cli_clock(NULL);
    *out = *r;
    swarmik_refine_config_default(&cfg);
    if (swarmik_refine(run->robot, target, out->x, &cfg, &rr) != SWARMIK_OK || !(rr.error <= r->f)) {
        *out = *r; /* never worse than the swarm's answer */
        return out;
    }
    out->f = rr.error;
    out->evaluations += rr.evaluations;
    if (t0 >= 0 && out->compute_time_s >= 0) {
        out->compute_time_s += cli_clock(NULL) - t0;
        out->solution_time_s = out->compute_time_s;
    }
    return out;
}

/* Solve the current row's target and write its output row. */
static int solve_target(solve_run *run, const swarmik_real target[3])
{
    const cli_solver *sv = run->a->solver;
    const swarmik_result *r;
    swarmik_result refined;
    swarmik_hooks hooks;
    swarmik_problem problem;
    swarmik_ik ik;
    char row[8192];
    size_t pos = 0;
    int bad = 0, k;
    long guard;
    swarmik_status st = swarmik_ik_init(&ik, run->robot, target, &problem);
    hooks.clock = run->a->no_times ? NULL : cli_clock;
    hooks.clock_ctx = NULL;
    hooks.trace = run->trace != NULL ? trace_row : NULL;
    hooks.trace_ctx = run;
    if (st == SWARMIK_OK)
        st = sv->init(&run->solver, &run->a->config, &problem,
                      swarmik_seed_derive(run->a->seed, run->id), &hooks);
    if (st != SWARMIK_OK) {
        cli_report(run->msg, run->t.in.name, run->t.in.line, "cannot solve this target: %s",
                   swarmik_status_name(st));
        return -1;
    }
    /* The library bounds every solve; the guard only makes that visible here. */
    for (guard = 0; guard <= SWARMIK_MAX_ITERATIONS && sv->step(&run->solver) == SWARMIK_OK; guard++)
        ;
    r = sv->result(&run->solver);
    if (run->a->refine)
        r = refine_answer(run, target, r, &refined);
    bad |= cli_put_u64(row, sizeof row, &pos, run->id);
    bad |= cli_put_str(row, sizeof row, &pos, ",");
    bad |= cli_put_str(row, sizeof row, &pos, sv->name);
    if (run->a->refine)
        bad |= cli_put_str(row, sizeof row, &pos, "+refine");
    for (k = 0; k < 3; k++) {
        bad |= cli_put_str(row, sizeof row, &pos, ",");
        bad |= cli_put_real(row, sizeof row, &pos, (double)target[k]);
    }
    put_angles(row, sizeof row, &pos, &bad, r->x, run->robot->n);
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
    bad |= cli_put_str(row, sizeof row, &pos, row_status(run, target, r->f));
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
    rc = cli_robot_load(msg, a.robot, &robot);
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
    cli_robot_reach(&robot, run->center, &run->radius);
    rc = solve_file(run);
    free(run);
    return rc;
}
