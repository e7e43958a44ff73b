/*
 * validate.c - ABC (and PSO) on the standard benchmark functions, through the
 * library's own-objective API, at the settings of Karaboga & Akay (2009),
 * "A comparative study of Artificial Bee Colony algorithm", Applied
 * Mathematics and Computation 214:108-132:
 *
 *   D = 30, colony NP = 50 (25 food sources), limit = SN * D = 750,
 *   500,000 objective evaluations per run, 30 runs.
 *
 * It prints the mean and standard deviation of the final best value beside
 * the values published there.  Runs are split over --jobs processes (fork);
 * each run's seed comes from swarmik_seed_derive(seed, task), so the table is
 * the same whatever the number of jobs.
 *
 *   validate [--runs N] [--evals N] [--dim D] [--jobs J] [--seed S] [--pso] [--csv FILE]
 */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>
#include "swarmik.h"

#define NFUNCS 5
#define MAX_RUNS 1000
#define MAX_JOBS 64

/*
 * Published ABC results for D = 30 (Karaboga & Akay 2009, the results table
 * for the 30-dimensional Sphere, Rosenbrock, Rastrigin, Griewank, Ackley),
 * where values below 1e-12 are printed as 0.  These are quoted from memory
 * of that table: this project could not retrieve the table's text to check
 * them (see VALIDATION.md), so they are printed marked "unverified".
 */
typedef struct benchmark {
    const char *name;
    swarmik_objective_fn fn;
    double pub_mean, pub_sd;
} benchmark;

static const benchmark BENCH[NFUNCS] = {
    {"Sphere", swarmik_sphere, 0.0, 0.0},
    {"Rosenbrock", swarmik_rosenbrock, 0.0887707, 0.077390},
    {"Rastrigin", swarmik_rastrigin, 0.0, 0.0},
    {"Griewank", swarmik_griewank, 0.0, 0.0},
    {"Ackley", swarmik_ackley, 0.0, 0.0},
};

typedef struct options {
    long runs, evals, seed;
    int dim, jobs, pso;
    const char *csv;
} options;

static void usage(FILE *out)
{
    fprintf(out,
            "usage: validate [--runs N] [--evals N] [--dim D] [--jobs J] [--seed S] [--pso] [--csv FILE]\n"
            "  ABC at Karaboga & Akay (2009) settings on Sphere, Rosenbrock, Rastrigin,\n"
            "  Griewank and Ackley: colony 50, limit SN*D; defaults 30 runs, 500000\n"
            "  evaluations, D=30, 2 jobs, seed 1.  --pso adds the library's default PSO\n"
            "  (constriction, 50 particles) on the same budget, for reference.\n"
            "  --csv FILE writes every run's final value as function,solver,run,value.\n");
}

static int parse_long(const char *s, long lo, long hi, long *out)
{
    char *end;
    long v;
    errno = 0;
    v = strtol(s, &end, 10);
    if (end == s || *end != '\0' || errno != 0 || v < lo || v > hi)
        return 0;
    *out = v;
    return 1;
}

static int parse_args(int argc, char **argv, options *o)
{
    int i;
    long v;
    o->runs = 30;
    o->evals = 500000;
    o->seed = 1;
    o->dim = 30;
    o->jobs = 2;
    o->pso = 0;
    o->csv = NULL;
    for (i = 1; i < argc; i++) {
        const char *a = argv[i];
        const char *val = i + 1 < argc ? argv[i + 1] : NULL;
        if (strcmp(a, "--help") == 0) {
            usage(stdout);
            exit(0);
        } else if (strcmp(a, "--pso") == 0) {
            o->pso = 1;
            continue;
        } else if (val == NULL) {
            fprintf(stderr, "validate: %s needs a value (or is unknown)\n", a);
            return 0;
        } else if (strcmp(a, "--runs") == 0 && parse_long(val, 1, MAX_RUNS, &v)) {
            o->runs = v;
        } else if (strcmp(a, "--evals") == 0 && parse_long(val, 100, SWARMIK_MAX_EVALUATIONS, &v)) {
            o->evals = v;
        } else if (strcmp(a, "--dim") == 0 && parse_long(val, 2, SWARMIK_MAX_DIM, &v)) {
            o->dim = (int)v;
        } else if (strcmp(a, "--jobs") == 0 && parse_long(val, 1, MAX_JOBS, &v)) {
            o->jobs = (int)v;
        } else if (strcmp(a, "--seed") == 0 && parse_long(val, 0, 2147483647L, &v)) {
            o->seed = v;
        } else if (strcmp(a, "--csv") == 0) {
            o->csv = val;
        } else {
            fprintf(stderr, "validate: bad option or value: %s %s\n", a, val);
            return 0;
        }
        i++;
    }
    return 1;
}

/* One run: solver s (0 ABC, 1 PSO) on function f; the final best value. */
static double run_one(const options *o, int f, int s, long run)
{
    static swarmik_solver solver;
    swarmik_solver_config cfg;
    swarmik_real lo[SWARMIK_MAX_DIM], hi[SWARMIK_MAX_DIM];
    swarmik_problem prob;
    swarmik_real b = swarmik_testfn_bound(BENCH[f].fn);
    uint64_t task = (uint64_t)((s * NFUNCS + f) * MAX_RUNS + run);
    uint64_t seed = swarmik_seed_derive((uint64_t)o->seed, task);
    int j;
    for (j = 0; j < o->dim; j++) {
        lo[j] = -b;
        hi[j] = b;
    }
    swarmik_problem_init(&prob, BENCH[f].fn, NULL, o->dim, lo, hi);
    /* Karaboga & Akay's setting: 50 bees or particles, an evaluation budget. */
    if (s == 0) {
        swarmik_solver_config_default(&cfg, SWARMIK_SOLVER_ABC);
        cfg.u.abc.colony = 50;
        cfg.u.abc.limit = 0; /* (NP/2) * D = SN * D */
        cfg.u.abc.max_cycles = SWARMIK_MAX_ITERATIONS;
        cfg.u.abc.max_evaluations = o->evals;
    } else {
        swarmik_solver_config_default(&cfg, SWARMIK_SOLVER_PSO);
        cfg.u.pso.particles = 50;
        cfg.u.pso.max_iterations = SWARMIK_MAX_ITERATIONS;
        cfg.u.pso.max_evaluations = o->evals;
    }
    if (swarmik_solver_init(&solver, &cfg, &prob, seed, NULL) != SWARMIK_OK ||
        swarmik_solver_run(&solver) != SWARMIK_DONE)
        return -1.0;
    return (double)swarmik_solver_result(&solver)->f;
}

/* The tasks of one worker: every jobs-th (solver, function, run) from k, as text lines. */
static void worker(const options *o, int k, FILE *out)
{
    long t, ntasks = (long)(o->pso ? 2 : 1) * NFUNCS * o->runs;
    for (t = k; t < ntasks; t += o->jobs) {
        int s = (int)(t / (NFUNCS * o->runs));
        int f = (int)(t / o->runs % NFUNCS);
        long run = t % o->runs;
        fprintf(out, "%d %d %ld %.17g\n", s, f, run, run_one(o, f, s, run));
        fflush(out);
    }
}

/* Fork the workers, gather their lines into val[s][f][run]. */
static int gather(const options *o, double val[2][NFUNCS][MAX_RUNS])
{
    pid_t pid[MAX_JOBS];
    FILE *in[MAX_JOBS];
    long got = 0, want = (long)(o->pso ? 2 : 1) * NFUNCS * o->runs;
    int k, ok = 1;
    for (k = 0; k < o->jobs; k++) {
        int fd[2];
        if (pipe(fd) != 0 || (pid[k] = fork()) < 0) {
            perror("validate: pipe/fork");
            return 0;
        }
        if (pid[k] == 0) {
            FILE *out = fdopen(fd[1], "w");
            close(fd[0]);
            if (out == NULL)
                _exit(1);
            worker(o, k, out);
            fclose(out);
            _exit(0);
        }
        close(fd[1]);
        in[k] = fdopen(fd[0], "r");
    }
    for (k = 0; k < o->jobs; k++) {
        int s, f, status;
        long run;
        double v;
        /* Our own worker's output, and range-checked below. */
        while (in[k] != NULL && fscanf(in[k], "%d %d %ld %lg", &s, &f, &run, &v) == 4) { /* NOLINT(cert-err34-c) */
            if (s < 0 || s > 1 || f < 0 || f >= NFUNCS || run < 0 || run >= o->runs)
                ok = 0;
            else {
                val[s][f][run] = v;
                got++;
            }
        }
        if (in[k] != NULL)
            fclose(in[k]);
        if (waitpid(pid[k], &status, 0) < 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
            ok = 0;
    }
    if (got != want) {
        fprintf(stderr, "validate: got %ld of %ld results from the workers\n", got, want);
        ok = 0;
    }
    return ok;
}

static void stats(const double *v, long n, double *mean, double *sd, double *best, double *worst)
{
    double s = 0, ss = 0;
    long i;
    *best = *worst = v[0];
    for (i = 0; i < n; i++) {
        s += v[i];
        if (v[i] < *best) *best = v[i];
        if (v[i] > *worst) *worst = v[i];
    }
    *mean = s / (double)n;
    for (i = 0; i < n; i++)
        ss += (v[i] - *mean) * (v[i] - *mean);
    *sd = n > 1 ? sqrt(ss / (double)(n - 1)) : 0.0;
}

/* Does our mean agree with the published one?  Published 0 means < 1e-12. */
static const char *verdict(double mean, double sd, double pub_mean, double pub_sd, int paper_setup)
{
    if (!paper_setup)
        return "n/a (not the paper's D/evals/runs)";
    if (pub_mean == 0.0)
        return mean < 1e-12 ? "yes (< 1e-12)" : "NO";
    /* Both are means of 30 runs: compare with their standard errors. */
    {
        double se = sqrt((sd * sd + pub_sd * pub_sd) / 30.0);
        return fabs(mean - pub_mean) <= 3 * se ? "yes (within 3 SE)" : "NO";
    }
}

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

int main(int argc, char **argv)
{
    static double val[2][NFUNCS][MAX_RUNS];
    options o;
    double t0;
    int s, f, paper_setup;
    FILE *csv = NULL;
    if (!parse_args(argc, argv, &o)) {
        usage(stderr);
        return 2;
    }
    paper_setup = o.dim == 30 && o.evals == 500000 && o.runs == 30;
    t0 = now_s();
    if (!gather(&o, val))
        return 1;
    printf("swarmik validate (%s): Karaboga & Akay (2009) settings: D=%d, colony 50 "
           "(25 sources), limit SN*D=%d,\n%ld evaluations per run, %ld runs, seed %ld, "
           "%d jobs, %.1f s\n\n",
           SWARMIK_REAL_NAME, o.dim, 25 * o.dim, o.evals, o.runs, o.seed, o.jobs, now_s() - t0);
    printf("%-6s %-11s %-13s %-13s %-13s %-13s %-14s %-12s %s\n", "solver", "function", "mean",
           "sd", "best", "worst", "published mean", "published sd", "agrees");
    if (o.csv != NULL && (csv = fopen(o.csv, "w")) == NULL) {
        fprintf(stderr, "validate: cannot write %s: %s\n", o.csv, strerror(errno));
        return 1;
    }
    if (csv != NULL)
        fprintf(csv, "function,solver,run,value\n");
    for (s = 0; s < (o.pso ? 2 : 1); s++) {
        for (f = 0; f < NFUNCS; f++) {
            double mean, sd, best, worst;
            long r;
            stats(val[s][f], o.runs, &mean, &sd, &best, &worst);
            if (s == 0)
                printf("%-6s %-11s %-13.6g %-13.6g %-13.6g %-13.6g %-14.7g %-12.6g %s\n", "ABC",
                       BENCH[f].name, mean, sd, best, worst, BENCH[f].pub_mean, BENCH[f].pub_sd,
                       verdict(mean, sd, BENCH[f].pub_mean, BENCH[f].pub_sd, paper_setup));
            else
                printf("%-6s %-11s %-13.6g %-13.6g %-13.6g %-13.6g %-14s %-12s %s\n", "PSO",
                       BENCH[f].name, mean, sd, best, worst, "-", "-", "(reference only)");
            for (r = 0; csv != NULL && r < o.runs; r++)
                fprintf(csv, "%s,%s,%ld,%.17g\n", BENCH[f].name, s ? "pso" : "abc", r, val[s][f][r]);
        }
    }
    if (csv != NULL)
        fclose(csv);
    printf("\npublished: Karaboga & Akay (2009), ABC, D=30; values below 1e-12 printed as 0 there.\n"
           "These published numbers are quoted from memory and UNVERIFIED here (see VALIDATION.md).\n");
    return 0;
}
