/*
 * keepout_bench.c - keep-out IK on a scene (make bench-keepout, tests/fcl).
 *
 *   keepout_bench --robot FILE [--base LINK] [--tip LINK] --spheres FILE --obstacles FILE
 *                 [--srdf FILE] [--targets N] [--seed S] [--solver KIND]
 *                 [--mode position|pose] [--tol M] [--clearance M] [--refine]
 *                 [--reps R] [--out FILE] [--targets-out FILE]
 *
 * Samples joint vectors uniformly within the limits, keeps those whose
 * clearance (the arm's spheres against the obstacles and each other) is at
 * least --clearance, and takes their FK as targets (each known to have a
 * collision-free solution).  Solves each target twice with the session:
 * with the collision model and the clearance, and without any model (the
 * same targets, the obstacle-free time), alternating, --reps times (each
 * target's time the least of its repeats: same seed, same answer), and
 * prints one line per run: ok share (the session's verdict), median, mean,
 * p99 and max microseconds.
 * --out writes the keep-out answers as id,status,clearance_m,error_m,
 * rot_error_rad,us,q1..qN (rad) for an outside check (FCL); --targets-out
 * the targets as id,x,y,z,qx,qy,qz,qw,q1..qN (the sampled joints, rad).
 *
 * The robot and the files are read as the command line reads them
 * (--robot, --base, --tip, --collision, --obstacles, --srdf: docs/cli.md).
 */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "swarmik.h"
#include "robotfile.h"
#include "collfile.h"
#include "bench_targets.h"

#define MAX_TARGETS 20000
#define SAMPLE_TRIES 1000 /* joint samples per kept target, at most */

/* Targets: FK of joint samples whose clearance is at least the clearance. */
static int sample_targets(const swarmik_robot *robot, const swarmik_collision *c, swarmik_real clearance,
                          uint64_t seed, int count, bench_target t[])
{
    swarmik_rng rng;
    long tries;
    int n = 0;
    bench_rng_seed(&rng, seed);
    for (tries = 0; n < count && tries < (long)count * SAMPLE_TRIES; tries++) {
        bench_draw(&rng, robot, &t[n]);
        if (swarmik_collision_clearance(c, robot, t[n].q, NULL) < clearance)
            continue;
        bench_pose(robot, &t[n]);
        n++;
    }
    return n;
}

typedef struct options {
    const char *robot, *base, *tip, *out, *targets_out;
    cli_collision_files files;
    int targets, refine, reps;
    uint64_t seed;
    swarmik_solver_kind solver;
    swarmik_ik_mode mode;
    double tol, clearance;
} options;

static void usage(void)
{
    fprintf(stderr, "usage: keepout_bench --robot FILE [--base LINK] [--tip LINK] --spheres FILE "
                    "--obstacles FILE [--srdf FILE] [--targets N] [--seed S] [--solver KIND] "
                    "[--mode position|pose] [--tol M] [--clearance M] [--refine] [--reps R] [--out FILE] "
                    "[--targets-out FILE]\n");
    exit(64);
}

static void parse(int argc, char **argv, options *o)
{
    int i;
    o->robot = o->base = o->tip = o->out = o->targets_out = NULL;
    o->files.spheres = o->files.obstacles = o->files.srdf = NULL;
    o->targets = 1000, o->refine = 0, o->reps = 1, o->seed = 1;
    o->solver = SWARMIK_SOLVER_HYBRID, o->mode = SWARMIK_IK_POSE;
    o->tol = SWARMIK_DEFAULT_TOL, o->clearance = 0;
    for (i = 1; i < argc; i++) {
        const char *a = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
        if (strcmp(a, "--refine") == 0) {
            o->refine = 1;
            continue;
        }
        if (v == NULL)
            usage();
        i++;
        if (strcmp(a, "--robot") == 0) o->robot = v;
        else if (strcmp(a, "--base") == 0) o->base = v;
        else if (strcmp(a, "--tip") == 0) o->tip = v;
        else if (strcmp(a, "--spheres") == 0) o->files.spheres = v;
        else if (strcmp(a, "--obstacles") == 0) o->files.obstacles = v;
        else if (strcmp(a, "--srdf") == 0) o->files.srdf = v;
        else if (strcmp(a, "--out") == 0) o->out = v;
        else if (strcmp(a, "--targets-out") == 0) o->targets_out = v;
        else if (strcmp(a, "--targets") == 0) o->targets = (int)strtol(v, NULL, 10);
        else if (strcmp(a, "--reps") == 0) o->reps = (int)strtol(v, NULL, 10);
        else if (strcmp(a, "--seed") == 0) o->seed = strtoull(v, NULL, 10);
        else if (strcmp(a, "--tol") == 0) o->tol = strtod(v, NULL);
        else if (strcmp(a, "--clearance") == 0) o->clearance = strtod(v, NULL);
        else if (strcmp(a, "--mode") == 0) o->mode = strcmp(v, "position") == 0 ? SWARMIK_IK_POSITION : SWARMIK_IK_POSE;
        else if (strcmp(a, "--solver") == 0) {
            if (swarmik_solver_find(v, &o->solver) != SWARMIK_OK)
                usage();
        } else
            usage();
    }
    if (o->robot == NULL || o->files.spheres == NULL || o->files.obstacles == NULL || o->targets < 1 ||
        o->targets > MAX_TARGETS || o->reps < 1 || o->reps > 101)
        usage();
}

static swarmik_ik_session session;

/* One solve of target t: its time (s), the result in *out. */
static double solve(const swarmik_robot *robot, const options *o, const bench_target *t,
                    const swarmik_collision *c, swarmik_ik_result *out)
{
    swarmik_ik_request req;
    double t0;
    int k;
    swarmik_ik_request_default(&req, o->solver);
    req.mode = o->mode;
    for (k = 0; k < 3; k++)
        req.position[k] = t->p[k];
    for (k = 0; k < 4; k++)
        req.orientation[k] = t->quat[k];
    req.tol = req.tol_rot = (swarmik_real)o->tol;
    req.refine = o->refine;
    req.collision = c;
    req.clearance = (swarmik_real)o->clearance;
    t0 = bench_now_s();
    if (swarmik_ik_session_init(&session, robot, &req) != SWARMIK_OK ||
        swarmik_ik_session_run(&session) != SWARMIK_DONE) {
        fprintf(stderr, "keepout_bench: the session failed\n");
        exit(70);
    }
    t0 = bench_now_s() - t0;
    *out = *swarmik_ik_session_result(&session);
    return t0;
}

static void summary(const char *name, double us[], int n, int ok)
{
    double sum = 0;
    int i;
    for (i = 0; i < n; i++)
        sum += us[i];
    qsort(us, (size_t)n, sizeof us[0], bench_cmp_double);
    printf("%s,%d,%.2f,%.1f,%.1f,%.1f,%.1f\n", name, n, 100.0 * ok / n, us[n / 2], sum / n,
           us[(int)(0.99 * (n - 1) + 0.5)], us[n - 1]);
}

static bench_target tgt[MAX_TARGETS];
static double us_keep[MAX_TARGETS], us_free[MAX_TARGETS];
static swarmik_collision model;

int main(int argc, char **argv)
{
    swarmik_robot robot;
    cli_robot_parts parts;
    options o;
    FILE *out, *tout;
    int n, i, j, ok_keep = 0, ok_free = 0, clear_keep = 0;
    parse(argc, argv, &o);
    cli_robot_parts_init(&parts);
    if (cli_robot_load_parts(stderr, o.robot, o.base, o.tip, &robot, NULL, &parts) != 0 ||
        cli_collision_load(stderr, &o.files, &robot, &parts, &model) != 0)
        return 65;
    cli_robot_parts_free(&parts);
    n = sample_targets(&robot, &model, (swarmik_real)o.clearance, o.seed, o.targets, tgt);
    if (n < o.targets)
        fprintf(stderr, "keepout_bench: only %d clear samples\n", n);
    if (bench_open("keepout_bench", o.out, &out, o.targets_out, &tout) != 0)
        return 73;
    if (out != NULL) {
        fprintf(out, "id,status,clearance_m,error_m,rot_error_rad,us");
        for (j = 0; j < robot.n; j++)
            fprintf(out, ",q%d", j + 1);
        fprintf(out, "\n");
    }
    if (tout != NULL)
        bench_targets_header(tout, robot.n);
    for (i = 0; i < n; i++) {
        swarmik_ik_result r, f;
        int rep;
        us_keep[i] = 1e6 * solve(&robot, &o, &tgt[i], &model, &r);
        us_free[i] = 1e6 * solve(&robot, &o, &tgt[i], NULL, &f);
        for (rep = 1; rep < o.reps; rep++) { /* the least of the repeats: the run least disturbed */
            double k = 1e6 * solve(&robot, &o, &tgt[i], &model, &r);
            double u = 1e6 * solve(&robot, &o, &tgt[i], NULL, &f);
            us_keep[i] = k < us_keep[i] ? k : us_keep[i];
            us_free[i] = u < us_free[i] ? u : us_free[i];
        }
        ok_keep += r.verdict == SWARMIK_IK_OK;
        clear_keep += r.clearance_m >= (swarmik_real)o.clearance;
        ok_free += f.verdict == SWARMIK_IK_OK;
        if (out != NULL) {
            fprintf(out, "%d,%s,%.17g,%.17g,%.17g,%.2f", i + 1, swarmik_ik_verdict_name(r.verdict),
                    (double)r.clearance_m, (double)r.error, (double)r.rot_error, us_keep[i]);
            for (j = 0; j < robot.n; j++)
                fprintf(out, ",%.17g", (double)r.q[j]);
            fprintf(out, "\n");
        }
        if (tout != NULL)
            bench_targets_row(tout, i + 1, &tgt[i], robot.n);
    }
    printf("run,targets,ok_pct,median_us,mean_us,p99_us,max_us\n");
    summary("keepout", us_keep, n, ok_keep);
    summary("free", us_free, n, ok_free);
    printf("keepout answers clear: %d of %d; spheres %d, obstacles %d\n", clear_keep, n,
           model.n_spheres, model.n_obstacles);
    if (out != NULL)
        fclose(out);
    if (tout != NULL)
        fclose(tout);
    return 0;
}
