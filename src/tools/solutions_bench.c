/*
 * solutions_bench.c - every solution of 6-D targets, timed per target (make bench-solutions-kdl).
 *
 *   solutions_bench --robot FILE [--base LINK] [--tip LINK] [--targets N] [--seed S]
 *                   [--reps R] [--max K] [--patience P] [--out FILE] [--targets-out FILE]
 *
 * Samples joint vectors uniformly within the limits and takes their FK as
 * pose targets (each known to have a solution).  Solves each target with
 * the hybrid as one session (a single-solution solve) and as a solution set
 * of at most K (default 16) answers with the default set configuration
 * (solutions.h; --patience P sets its patience), alternating, --reps times (each target's time the least of
 * its repeats: same seed, same answers), and prints one line per kind:
 * targets, targets with an ok answer, answers per target, median, mean, p99
 * and max microseconds, then the per-target ratio of the two times (median,
 * mean, p99, max).
 * --out writes the sets' ok answers as id,solution,q1..qN (rad, m) for an
 * outside comparison (KDL); --targets-out the targets as id,x,y,z,qx,qy,qz,qw.
 * The robot file is read as the command line reads it (--robot, --base, --tip).
 */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "swarmik.h"
#include "robotfile.h"
#include "bench_targets.h"

#define MAX_TARGETS 20000

typedef struct options {
    const char *robot, *base, *tip, *out, *targets_out;
    int targets, reps, max;
    long patience;
    uint64_t seed;
} options;

static void usage(void)
{
    fprintf(stderr, "usage: solutions_bench --robot FILE [--base LINK] [--tip LINK] [--targets N] "
                    "[--seed S] [--reps R] [--max K] [--patience P] [--out FILE] [--targets-out FILE]\n");
    exit(64);
}

static void parse(int argc, char **argv, options *o)
{
    int i;
    o->robot = o->base = o->tip = o->out = o->targets_out = NULL;
    o->targets = 1000, o->reps = 1, o->max = SWARMIK_MAX_SOLUTIONS, o->seed = 1;
    o->patience = 0;
    for (i = 1; i + 1 < argc; i += 2) {
        const char *a = argv[i], *v = argv[i + 1];
        if (strcmp(a, "--robot") == 0) o->robot = v;
        else if (strcmp(a, "--base") == 0) o->base = v;
        else if (strcmp(a, "--tip") == 0) o->tip = v;
        else if (strcmp(a, "--out") == 0) o->out = v;
        else if (strcmp(a, "--targets-out") == 0) o->targets_out = v;
        else if (strcmp(a, "--targets") == 0) o->targets = (int)strtol(v, NULL, 10);
        else if (strcmp(a, "--reps") == 0) o->reps = (int)strtol(v, NULL, 10);
        else if (strcmp(a, "--max") == 0) o->max = (int)strtol(v, NULL, 10);
        else if (strcmp(a, "--seed") == 0) o->seed = strtoull(v, NULL, 10);
        else if (strcmp(a, "--patience") == 0) o->patience = strtol(v, NULL, 10);
        else
            usage();
    }
    if (i != argc || o->robot == NULL || o->targets < 1 || o->targets > MAX_TARGETS ||
        o->reps < 1 || o->reps > 101 || o->max < 1 || o->max > SWARMIK_MAX_SOLUTIONS)
        usage();
}

static void sample_targets(const swarmik_robot *robot, uint64_t seed, int count, bench_target t[])
{
    swarmik_rng rng;
    int i;
    bench_rng_seed(&rng, seed);
    for (i = 0; i < count; i++) {
        bench_draw(&rng, robot, &t[i]);
        bench_pose(robot, &t[i]);
    }
}

static void request(const bench_target *t, swarmik_ik_request *req)
{
    int k;
    swarmik_ik_request_default(req, SWARMIK_SOLVER_HYBRID);
    req->mode = SWARMIK_IK_POSE;
    for (k = 0; k < 3; k++)
        req->position[k] = t->p[k];
    for (k = 0; k < 4; k++)
        req->orientation[k] = t->quat[k];
}

static swarmik_ik_session session;
static swarmik_solutions set;

/* One single-solution solve of t: its time (s); 1 in *ok when its verdict is ok. */
static double solve_one(const swarmik_robot *robot, const bench_target *t, int *ok)
{
    swarmik_ik_request req;
    double t0;
    request(t, &req);
    t0 = bench_now_s();
    if (swarmik_ik_session_init(&session, robot, &req) != SWARMIK_OK ||
        swarmik_ik_session_run(&session) != SWARMIK_DONE) {
        fprintf(stderr, "solutions_bench: the session failed\n");
        exit(70);
    }
    t0 = bench_now_s() - t0;
    *ok = swarmik_ik_session_result(&session)->verdict == SWARMIK_IK_OK;
    return t0;
}

/* The solution set of t (at most max answers): its time (s); the set stays in set. */
static double solve_set(const swarmik_robot *robot, const bench_target *t, int max, long patience)
{
    swarmik_ik_request req;
    swarmik_solutions_config cfg;
    double t0;
    request(t, &req);
    swarmik_solutions_config_default(&cfg);
    cfg.max_solutions = max;
    if (patience > 0)
        cfg.patience = patience;
    t0 = bench_now_s();
    if (swarmik_solutions_init(&set, robot, &req, &cfg) != SWARMIK_OK ||
        swarmik_solutions_run(&set) != SWARMIK_DONE) {
        fprintf(stderr, "solutions_bench: the solution set failed\n");
        exit(70);
    }
    return bench_now_s() - t0;
}

static void summary(const char *name, double v[], int n, int ok, double per)
{
    double sum = 0;
    int i;
    for (i = 0; i < n; i++)
        sum += v[i];
    qsort(v, (size_t)n, sizeof v[0], bench_cmp_double);
    printf("%s,%d,%d,%.2f,%.1f,%.1f,%.1f,%.1f\n", name, n, ok, per, v[n / 2], sum / n,
           v[(int)(0.99 * (n - 1) + 0.5)], v[n - 1]);
}

static bench_target tgt[MAX_TARGETS];
static double us_one[MAX_TARGETS], us_set[MAX_TARGETS], ratio[MAX_TARGETS];

/* The set's ok answers of target i as rows of out. */
static void write_set(FILE *out, const swarmik_robot *robot, int i, int *ok, long *answers)
{
    int k, j, m = 0;
    for (k = 0; k < swarmik_solutions_count(&set); k++) {
        const swarmik_ik_result *r = swarmik_solutions_get(&set, k);
        if (r->verdict != SWARMIK_IK_OK)
            continue;
        m++;
        if (out == NULL)
            continue;
        fprintf(out, "%d,%d", i + 1, m);
        for (j = 0; j < robot->n; j++)
            fprintf(out, ",%.17g", (double)r->q[j]);
        fprintf(out, "\n");
    }
    *ok += m > 0;
    *answers += m;
}

int main(int argc, char **argv)
{
    swarmik_robot robot;
    options o;
    FILE *out, *tout;
    int i, j, ok_one = 0, ok_set = 0;
    long answers = 0;
    parse(argc, argv, &o);
    if (cli_robot_load_chain(stderr, o.robot, o.base, o.tip, &robot) != 0)
        return 65;
    sample_targets(&robot, o.seed, o.targets, tgt);
    if (bench_open("solutions_bench", o.out, &out, o.targets_out, &tout) != 0)
        return 73;
    if (out != NULL) {
        fprintf(out, "id,solution");
        for (j = 0; j < robot.n; j++)
            fprintf(out, ",q%d", j + 1);
        fprintf(out, "\n");
    }
    if (tout != NULL)
        bench_targets_header(tout, 0);
    for (i = 0; i < o.targets; i++) {
        int rep, ok = 0;
        us_one[i] = us_set[i] = 0;
        for (rep = 0; rep < o.reps; rep++) { /* the least of the repeats: the run least disturbed */
            double a = 1e6 * solve_one(&robot, &tgt[i], &ok);
            double b = 1e6 * solve_set(&robot, &tgt[i], o.max, o.patience);
            us_one[i] = rep == 0 || a < us_one[i] ? a : us_one[i];
            us_set[i] = rep == 0 || b < us_set[i] ? b : us_set[i];
        }
        ok_one += ok;
        ratio[i] = us_set[i] / us_one[i];
        write_set(out, &robot, i, &ok_set, &answers);
        if (tout != NULL)
            bench_targets_row(tout, i + 1, &tgt[i], 0);
    }
    printf("run,targets,ok,answers_per_target,median_us,mean_us,p99_us,max_us\n");
    summary("single", us_one, o.targets, ok_one, 1.0);
    summary("solutions", us_set, o.targets, ok_set, (double)answers / o.targets);
    summary("ratio", ratio, o.targets, ok_set, (double)answers / o.targets);
    if (out != NULL)
        fclose(out);
    if (tout != NULL)
        fclose(tout);
    return 0;
}
