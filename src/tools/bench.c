/*
 * bench.c - swarmik speed and precision on this machine (make bench).
 *
 *   bench [--reps N] [--targets N] [--seed S] [--targets-out FILE] [--baseline PROGRAM]
 *   bench --solve WHAT   one solve only, for instruction counts under callgrind
 *                        (make bench-callgrind): fk (1000 reference FKs), fk-fast (1000),
 *                        abc, abc-libm, abc-full (no incremental path), gabc,
 *                        pso, pso-libm, hybrid, refine (paper ABC + LM); abc and
 *                        pso use the default objective (fast sin/cos)
 *
 * Prints, one section after another:
 *   fk      ns per position FK: reference (libm), fast sin/cos, ABC's
 *           incremental one-joint move, and the batch hook PSO uses (structure of
 *           arrays, SWARMIK_PSO_BLOCK points a call); median of 5N samples of 100000
 *   rates   rows/s of the library work behind one row of the CLI's sample
 *           and fk (mk/bench_cli.sh sets the CLI's own rows/s beside them)
 *   paper   ms per solve at the paper's settings: ABC NP=100 x 500 cycles
 *           (default objective with fast sin/cos: standard, without the
 *           incremental path, gbest-guided; and the libm reference), PSO
 *           300 x 500 (default and libm); median of 5N solves
 *   baseline with --baseline PROGRAM (a plain C port of the paper, built), right
 *           after the paper runs: its ABC and PSO mean ms beside ours, the speedup
 *   study   seconds for the 100-point study, ABC and PSO at paper settings
 *   ik      the refined and combined modes on --targets sampled reachable
 *           targets (uniform joints within limits, FK): success at 1e-6 and
 *           1e-9 m within limits, median / mean / p99 microseconds per
 *           target (each target's median over N repetitions for hybrid)
 * --targets-out writes the targets as id,x,y,z for the KDL peer (kdl_peer.cpp),
 * which prints the same ik columns.  Times come from CLOCK_MONOTONIC; the
 * machine may be shared, so read medians, and use callgrind for comparisons.
 */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include "swarmik.h"

#define MAX_REPS 101
#define MAX_SAMPLES (5 * MAX_REPS) /* short samples filter out bursts of other load */
#define MAX_TARGETS 100000
#define FK_VECTORS 1024
#define FK_CALLS 100000L

static double now_s(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static double clock_hook(void *ctx)
{
    (void)ctx;
    return now_s();
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : (x > y ? 1 : 0);
}

/* Sorts v in place. */
static double median(double *v, int n)
{
    if (n < 1)
        return 0.0;
    qsort(v, (size_t)n, sizeof *v, cmp_double);
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/* Sorts v in place (as median does). */
static double minimum(double *v, int n)
{
    (void)median(v, n);
    return n > 0 ? v[0] : 0.0;
}

/* The p-th percentile by the nearest-rank rule on sorted v. */
static double percentile(const double *sorted, int n, double p)
{
    int k = (int)ceil(p / 100.0 * n) - 1;
    return sorted[k < 0 ? 0 : (k >= n ? n - 1 : k)];
}

static swarmik_robot robot;
static swarmik_real fkq[FK_VECTORS][SWARMIK_MAX_JOINTS];
static volatile double sink;

static void random_joints(swarmik_rng *rng, swarmik_real q[])
{
    int j;
    for (j = 0; j < robot.n; j++)
        q[j] = swarmik_rng_range(rng, robot.joint[j].qmin, robot.joint[j].qmax);
}

static double fk_ns(void (*fk)(const swarmik_robot *, const swarmik_real *, swarmik_real *))
{
    swarmik_real p[3];
    double acc = 0, t;
    long i;
    t = now_s();
    for (i = 0; i < FK_CALLS; i++) {
        fk(&robot, fkq[i & (FK_VECTORS - 1)], p);
        acc += (double)p[0];
    }
    t = now_s() - t;
    sink = acc;
    return t / (double)FK_CALLS * 1e9;
}

/* ABC's move: one joint changed, the others' cos/sin from the cache. */
static double move_ns(int libm)
{
    static swarmik_real cache[FK_VECTORS][SWARMIK_INC_CACHE(SWARMIK_MAX_JOINTS)];
    swarmik_real target[3] = {SWARMIK_R(0.3), SWARMIK_R(0.4), SWARMIK_R(0.5)}, q[SWARMIK_MAX_JOINTS];
    swarmik_real scratch[SWARMIK_INC_CACHE(SWARMIK_MAX_JOINTS)];
    swarmik_problem prob;
    swarmik_ik ik;
    const swarmik_incremental *inc;
    double acc = 0, t;
    long i;
    int k;
    swarmik_ik_init(&ik, &robot, target, &prob);
    if (libm)
        swarmik_ik_use_libm(&prob);
    inc = prob.incremental;
    for (k = 0; k < FK_VECTORS; k++)
        (void)inc->full(&ik, fkq[k], robot.n, cache[k]);
    t = now_s();
    for (i = 0; i < FK_CALLS; i++) {
        int v = (int)(i & (FK_VECTORS - 1)), j = (int)(i % robot.n);
        memcpy(q, fkq[v], sizeof q);
        q[j] = fkq[(v + 1) & (FK_VECTORS - 1)][j];
        acc += (double)inc->move(&ik, q, robot.n, cache[v], j, scratch);
    }
    t = now_s() - t;
    sink = acc;
    return t / (double)FK_CALLS * 1e9;
}

/* The IK problem's batch hook (PSO's path): blocks of SWARMIK_PSO_BLOCK points. */
static double batch_ns(void)
{
    swarmik_real target[3] = {SWARMIK_R(0.3), SWARMIK_R(0.4), SWARMIK_R(0.5)};
    swarmik_real f[SWARMIK_PSO_BLOCK];
    static swarmik_real fkt[SWARMIK_MAX_JOINTS][FK_VECTORS]; /* the hook's structure of arrays */
    swarmik_problem prob;
    swarmik_ik ik;
    double acc = 0, t;
    long i;
    int j;
    swarmik_ik_init(&ik, &robot, target, &prob);
    if (prob.batch == NULL)
        return 0;
    for (i = 0; i < FK_VECTORS; i++)
        for (j = 0; j < robot.n; j++)
            fkt[j][i] = fkq[i][j];
    t = now_s();
    for (i = 0; i < FK_CALLS; i += SWARMIK_PSO_BLOCK) {
        prob.batch(&ik, &fkt[0][i & (FK_VECTORS - 1)], FK_VECTORS, SWARMIK_PSO_BLOCK, robot.n, f);
        acc += (double)f[0];
    }
    t = now_s() - t;
    sink = acc;
    return t / (double)i * 1e9;
}

static void bench_fk(int reps)
{
    double ref[MAX_SAMPLES], fast[MAX_SAMPLES], mv[MAX_SAMPLES], mvf[MAX_SAMPLES], bat[MAX_SAMPLES];
    swarmik_rng rng;
    int r, k;
    swarmik_rng_seed(&rng, 7, 1);
    for (k = 0; k < FK_VECTORS; k++)
        random_joints(&rng, fkq[k]);
    for (r = 0; r < reps; r++) {
        ref[r] = fk_ns(swarmik_fk_position);
        fast[r] = fk_ns(swarmik_fk_position_fast);
        mv[r] = move_ns(1);
        mvf[r] = move_ns(0);
        bat[r] = batch_ns();
    }
    printf("\n== fk: ns per position FK evaluation (%d samples of %ld calls; target <= 60 ns)\n",
           reps, FK_CALLS);
    printf("path,median_ns,min_ns\n");
    printf("fk_reference_libm,%.1f,%.1f\n", median(ref, reps), minimum(ref, reps));
    printf("fk_fast_sincos,%.1f,%.1f\n", median(fast, reps), minimum(fast, reps));
    printf("abc_move_incremental_libm,%.1f,%.1f\n", median(mv, reps), minimum(mv, reps));
    printf("abc_move_incremental_fast,%.1f,%.1f\n", median(mvf, reps), minimum(mvf, reps));
    printf("fk_batch_soa_fast,%.1f,%.1f\n", median(bat, reps), minimum(bat, reps));
}

static void paper_target(swarmik_real target[3])
{
    static const double deg[SWARMIK_PAPER_JOINTS] = {45, 0, 45, 0, 45, 0, 0};
    swarmik_real q[SWARMIK_PAPER_JOINTS];
    int j;
    for (j = 0; j < SWARMIK_PAPER_JOINTS; j++)
        q[j] = swarmik_deg2rad((swarmik_real)deg[j]);
    swarmik_fk_position(&robot, q, target);
}

static swarmik_solver solver;

/* One solve by the library's solver interface, timed; libm: the reference sin/cos. */
static double solve_with(swarmik_solver_config *cfg, const swarmik_real target[3], int libm,
                         uint64_t seed, const swarmik_hooks *hooks, double *f)
{
    swarmik_problem prob;
    swarmik_ik ik;
    double t;
    swarmik_ik_init(&ik, &robot, target, &prob);
    if (libm)
        swarmik_ik_use_libm(&prob);
    t = now_s();
    swarmik_solver_init(&solver, cfg, &prob, seed, hooks);
    swarmik_solver_run(&solver);
    t = now_s() - t;
    *f = (double)swarmik_solver_result(&solver)->f;
    return t;
}

/* One ABC solve at the paper's settings; returns seconds, *f the error. */
static double abc_solve_with(const swarmik_real target[3], swarmik_abc_variant variant,
                             int incremental, int libm, uint64_t seed, double *f)
{
    swarmik_solver_config cfg;
    swarmik_solver_config_default(&cfg, variant == SWARMIK_ABC_GBEST ? SWARMIK_SOLVER_GABC
                                                                      : SWARMIK_SOLVER_ABC);
    cfg.u.abc.incremental = incremental;
    return solve_with(&cfg, target, libm, seed, NULL, f);
}

static double abc_solve(const swarmik_real target[3], swarmik_abc_variant variant, int incremental,
                        uint64_t seed, double *f)
{
    return abc_solve_with(target, variant, incremental, 0, seed, f);
}

static double pso_solve(const swarmik_real target[3], int libm, uint64_t seed, double *f)
{
    swarmik_solver_config cfg;
    swarmik_solver_config_default(&cfg, SWARMIK_SOLVER_PSO);
    return solve_with(&cfg, target, libm, seed, NULL, f);
}

static double mean_of(const double *v, int n)
{
    double s = 0;
    int i;
    for (i = 0; i < n; i++)
        s += v[i];
    return n > 0 ? s / n : 0.0;
}

/* Prints the row; returns the least time in ms (the least disturbed run, as for the baseline). */
static double paper_row(const char *name, double t[], double f[], int reps, double *mean_ms)
{
    double m = median(t, reps);
    *mean_ms = 1e3 * mean_of(t, reps);
    printf("%s,%.3f,%.3f,%.3g\n", name, 1e3 * m, 1e3 * minimum(t, reps), median(f, reps));
    return 1e3 * minimum(t, reps);
}

/*
 * the baseline program (a plain C port of the paper: naive 4x4 FK,
 * ABC and PSO at the paper's settings), run right after our own paper runs
 * so that both see the same machine: `runs` processes of one solve each
 * (it reports the mean of its runs), and for both sides the least time (the
 * run least disturbed by other load: the ratio that varies least) beside
 * the means.
 */
static void bench_baseline(const char *program, int runs, double abc_min, double pso_min,
                           double abc_mean, double pso_mean)
{
    char cmd[1024], line[512];
    double babc_min = 0, bpso_min = 0, babc_sum = 0, bpso_sum = 0;
    int k;
    snprintf(cmd, sizeof cmd, "'%s' 1 100 500", program);
    for (k = 0; k < runs; k++) {
        double babc = 0, bpso = 0;
        /* The baseline is a program of the user's checkout, run on purpose (a benchmark tool). */
        FILE *fp = popen(cmd, "r"); /* NOLINT(cert-env33-c) */
        if (fp == NULL) {
            printf("\n== baseline: skipped: cannot run %s\n", program);
            return;
        }
        while (fgets(line, sizeof line, fp) != NULL)
            (void)sscanf(line, "abc mean time %lf ms, pso %lf ms", &babc, &bpso); /* NOLINT(cert-err34-c): 0 = no line */
        if (pclose(fp) != 0 || babc <= 0 || bpso <= 0) {
            printf("\n== baseline: skipped: %s gave no 'abc mean time' line\n", program);
            return;
        }
        babc_min = k == 0 || babc < babc_min ? babc : babc_min;
        bpso_min = k == 0 || bpso < bpso_min ? bpso : bpso_min;
        babc_sum += babc;
        bpso_sum += bpso;
    }
    printf("\n== baseline: the plain C port of the paper (naive 4x4 FK), %d processes\n", runs);
    printf("== of one solve each, right after the paper runs above; speedup = baseline / swarmik by the\n");
    printf("== least time of each side (targets: >= 6x), and by the means\n");
    printf("solver,baseline_min_ms,swarmik_min_ms,speedup,baseline_mean_ms,swarmik_mean_ms,speedup_of_means\n");
    printf("abc_np100_500,%.3f,%.3f,%.2f,%.3f,%.3f,%.2f\n", babc_min, abc_min, babc_min / abc_min,
           babc_sum / runs, abc_mean, babc_sum / runs / abc_mean);
    printf("pso_300x500,%.3f,%.3f,%.2f,%.3f,%.3f,%.2f\n", bpso_min, pso_min, bpso_min / pso_min,
           bpso_sum / runs, pso_mean, bpso_sum / runs / pso_mean);
}

static const char *baseline_program; /* --baseline PROGRAM, or NULL */

static void bench_paper(int reps, uint64_t seed)
{
    double t[MAX_SAMPLES], f[MAX_SAMPLES], fi[MAX_SAMPLES] = {0}, fs[MAX_SAMPLES];
    swarmik_real target[3];
    int r, same = 1;
    double abc_ms, pso_ms, abc_mean, pso_mean, unused;
    paper_target(target);
    printf("\n== paper: one solve at the paper's settings, manual target 45,0,45,0,45,0,0 deg\n");
    printf("== (%d seeds; targets: ABC <= 2.5 ms, PSO <= 10 ms; min = least disturbed by other load)\n", reps);
    printf("solver,median_ms,min_ms,median_error_m\n");
    for (r = 0; r < reps; r++)
        t[r] = abc_solve(target, SWARMIK_ABC_STANDARD, 1, seed + (uint64_t)r, &fi[r]);
    memcpy(fs, fi, (size_t)reps * sizeof fs[0]);
    abc_ms = paper_row("abc_np100_500", t, fs, reps, &abc_mean); /* median() sorts: keep fi in seed order */
    for (r = 0; r < reps; r++) {
        t[r] = abc_solve(target, SWARMIK_ABC_STANDARD, 0, seed + (uint64_t)r, &f[r]);
        if (f[r] != fi[r])
            same = 0;
    }
    paper_row("abc_np100_500_no_incremental", t, f, reps, &unused);
    for (r = 0; r < reps; r++)
        t[r] = abc_solve_with(target, SWARMIK_ABC_STANDARD, 1, 1, seed + (uint64_t)r, &f[r]);
    paper_row("abc_np100_500_libm", t, f, reps, &unused);
    for (r = 0; r < reps; r++)
        t[r] = abc_solve(target, SWARMIK_ABC_GBEST, 1, seed + (uint64_t)r, &f[r]);
    paper_row("gbest_abc_np100_500", t, f, reps, &unused);
    for (r = 0; r < reps; r++)
        t[r] = pso_solve(target, 0, seed + (uint64_t)r, &f[r]);
    pso_ms = paper_row("pso_300x500", t, f, reps, &pso_mean);
    for (r = 0; r < reps; r++)
        t[r] = pso_solve(target, 1, seed + (uint64_t)r, &f[r]);
    paper_row("pso_300x500_libm", t, f, reps, &unused);
    printf("abc_incremental_same_results,%s\n", same ? "yes" : "NO");
    if (baseline_program != NULL)
        bench_baseline(baseline_program, 10, abc_ms, pso_ms, abc_mean, pso_mean);
}

/* Uniform joints within limits, FK: reachable targets, seeded. */
static void sample_targets(swarmik_real (*tg)[3], int n, uint64_t seed)
{
    swarmik_rng rng;
    swarmik_real q[SWARMIK_MAX_JOINTS];
    int i;
    swarmik_rng_seed(&rng, seed, 54);
    for (i = 0; i < n; i++) {
        random_joints(&rng, q);
        swarmik_fk_position(&robot, q, tg[i]);
    }
}

/* The 100-point study for both solvers (libm: the reference sin/cos); *ta, *tp: seconds per solver. */
static void study_once(swarmik_real (*tg)[3], int libm, uint64_t seed, double *ta, double *tp)
{
    double f;
    int i;
    *ta = *tp = 0;
    for (i = 0; i < 100; i++) {
        uint64_t s = swarmik_seed_derive(seed, (uint64_t)i);
        *ta += abc_solve_with(tg[i], SWARMIK_ABC_STANDARD, 1, libm, s, &f);
        *tp += pso_solve(tg[i], libm, s, &f);
    }
}

static void bench_study(int reps, uint64_t seed)
{
    static swarmik_real tg[100][3];
    double t[MAX_REPS], ta[MAX_REPS], tp[MAX_REPS], tf[MAX_REPS], dummy;
    int r;
    sample_targets(tg, 100, seed + 1000);
    for (r = 0; r < reps; r++) {
        study_once(tg, 0, seed, &ta[r], &tp[r]);
        t[r] = ta[r] + tp[r];
        study_once(tg, 1, seed, &tf[r], &dummy);
        tf[r] += dummy;
    }
    printf("\n== study: the 100-point study, ABC (NP=100 x 500) and PSO (300 x 500), one thread\n");
    printf("== (median of %d runs; target < 2 s)\n", reps);
    printf("study_abc_s,%.3f\n", median(ta, reps));
    printf("study_pso_s,%.3f\n", median(tp, reps));
    printf("study_total_s,%.3f\n", median(t, reps));
    printf("study_total_libm_s,%.3f\n", median(tf, reps));
}

static void ik_header(int n)
{
    printf("\n== ik: %d sampled reachable targets; success = error <= tol within joint limits\n", n);
    printf("mode,targets,ok_1e-6,ok_1e-9,within_limits,median_us,mean_us,p99_us\n");
}

static void ik_row(const char *mode, int n, int ok6, int ok9, int inlim, double *us)
{
    double mean = 0;
    int i;
    for (i = 0; i < n; i++)
        mean += us[i];
    mean /= n;
    qsort(us, (size_t)n, sizeof *us, cmp_double);
    printf("%s,%d,%.1f%%,%.1f%%,%.1f%%,%.2f,%.2f,%.2f\n", mode, n, 100.0 * ok6 / n, 100.0 * ok9 / n,
           100.0 * inlim / n, percentile(us, n, 50), mean, percentile(us, n, 99));
}

static void count(double err, const swarmik_real q[], int *ok6, int *ok9, int *inlim)
{
    int in = swarmik_robot_within_limits(&robot, q);
    *inlim += in;
    *ok6 += in && err <= 1e-6;
    *ok9 += in && err <= 1e-9;
}

/* The paper's ABC with the final refinement (the CLI's --refine). */
static void bench_abc_refine(swarmik_real (*tg)[3], int n, uint64_t seed, double *us)
{
    swarmik_solver_config cfg;
    int i, ok6 = 0, ok9 = 0, inlim = 0;
    double f;
    swarmik_solver_config_default(&cfg, SWARMIK_SOLVER_ABC);
    cfg.refine = 1;
    for (i = 0; i < n; i++) {
        us[i] = solve_with(&cfg, tg[i], 0, swarmik_seed_derive(seed, (uint64_t)i), NULL, &f) * 1e6;
        count(f, swarmik_solver_result(&solver)->x, &ok6, &ok9, &inlim);
    }
    ik_row("abc_paper+refine", n, ok6, ok9, inlim, us);
}

static void bench_hybrid(const char *mode, long cycles, swarmik_real (*tg)[3], int n, int reps,
                         uint64_t seed, double *us, double *scratch)
{
    swarmik_solver_config cfg;
    swarmik_hooks hooks = {clock_hook, NULL, NULL, NULL};
    const swarmik_result *res;
    int i, r, ok6 = 0, ok9 = 0, inlim = 0;
    long attempts = 0, worst = 0;
    double f;
    swarmik_solver_config_default(&cfg, SWARMIK_SOLVER_HYBRID);
    if (cycles >= 0)
        cfg.u.hybrid.swarm.max_cycles = cycles;
    for (i = 0; i < n; i++) {
        for (r = 0; r < reps; r++)
            scratch[r] = 1e6 * solve_with(&cfg, tg[i], 0, swarmik_seed_derive(seed, (uint64_t)i),
                                          &hooks, &f);
        us[i] = median(scratch, reps);
        res = swarmik_solver_result(&solver);
        count((double)res->f, res->x, &ok6, &ok9, &inlim);
        attempts += res->iterations;
        if (res->iterations > worst)
            worst = res->iterations;
    }
    ik_row(mode, n, ok6, ok9, inlim, us);
    printf("%s_attempts_mean,%.2f\n%s_attempts_max,%ld\n", mode, (double)attempts / n, mode, worst);
}

static void bench_ik(int n, int reps, uint64_t seed, const char *out)
{
    static swarmik_real tg[MAX_TARGETS][3];
    static double us[MAX_TARGETS];
    double scratch[MAX_REPS];
    int i;
    sample_targets(tg, n, seed);
    if (out != NULL) {
        FILE *fp = fopen(out, "w");
        if (fp == NULL) {
            perror(out);
            exit(1);
        }
        fprintf(fp, "id,x,y,z\n");
        for (i = 0; i < n; i++)
            fprintf(fp, "%d,%.17g,%.17g,%.17g\n", i, (double)tg[i][0], (double)tg[i][1],
                    (double)tg[i][2]);
        fclose(fp);
    }
    ik_header(n);
    bench_hybrid("hybrid", -1, tg, n, reps, seed, us, scratch);
    bench_hybrid("hybrid_init_only", 0, tg, n, reps, seed, us, scratch);
    bench_abc_refine(tg, n, seed, us);
}

/*
 * The library work behind one row of the CLI's `sample` (a derived seed,
 * one uniform draw per joint, the FK) and `fk` (the FK), without the CLI:
 * the rate the pipeline would reach if reading and writing cost nothing.
 * mk/bench_cli.sh divides the CLI's own rows/s by these.
 */
#define RATE_ROWS 100000L
static void bench_rates(int reps)
{
    double ts[MAX_SAMPLES], tf[MAX_SAMPLES], acc = 0;
    swarmik_real q[SWARMIK_MAX_JOINTS], p[3];
    int r, j;
    long i;
    for (r = 0; r < reps; r++) {
        double t = now_s();
        for (i = 0; i < RATE_ROWS; i++) {
            swarmik_rng rng;
            swarmik_rng_seed(&rng, swarmik_seed_derive(1, (uint64_t)i), 54);
            for (j = 0; j < robot.n; j++)
                q[j] = swarmik_rng_range(&rng, robot.joint[j].qmin, robot.joint[j].qmax);
            swarmik_fk_position(&robot, q, p);
            acc += (double)p[0];
        }
        ts[r] = now_s() - t;
        t = now_s();
        for (i = 0; i < RATE_ROWS; i++) {
            swarmik_fk_position(&robot, fkq[i & (FK_VECTORS - 1)], p);
            acc += (double)p[0];
        }
        tf[r] = now_s() - t;
    }
    sink = acc;
    printf("\n== rates: the library work of one CLI row, without the CLI (%ld rows, median of %d)\n",
           RATE_ROWS, reps);
    printf("job,library_rows_per_s\n");
    printf("sample,%.0f\n", (double)RATE_ROWS / median(ts, reps));
    printf("fk,%.0f\n", (double)RATE_ROWS / median(tf, reps));
}

/* One unit of work, nothing printed but its result: callgrind counts it (make bench-callgrind). */
static int solve_one(const char *what)
{
    swarmik_real target[3], p[3];
    swarmik_solver_config cfg;
    swarmik_rng rng;
    double f = 0;
    int i;
    paper_target(target);
    swarmik_rng_seed(&rng, 7, 1);
    for (i = 0; i < FK_VECTORS; i++) /* in every mode, so the baseline run counts it too */
        random_joints(&rng, fkq[i]);
    if (strcmp(what, "fk") == 0 || strcmp(what, "fk-fast") == 0) {
        for (i = 0; i < 1000; i++) {
            if (what[2] == '\0')
                swarmik_fk_position(&robot, fkq[i], p);
            else
                swarmik_fk_position_fast(&robot, fkq[i], p);
            f += (double)p[0];
        }
    } else if (strcmp(what, "abc") == 0) {
        abc_solve(target, SWARMIK_ABC_STANDARD, 1, 1, &f);
    } else if (strcmp(what, "abc-libm") == 0) {
        abc_solve_with(target, SWARMIK_ABC_STANDARD, 1, 1, 1, &f);
    } else if (strcmp(what, "abc-full") == 0) {
        abc_solve(target, SWARMIK_ABC_STANDARD, 0, 1, &f);
    } else if (strcmp(what, "gabc") == 0) {
        abc_solve(target, SWARMIK_ABC_GBEST, 1, 1, &f);
    } else if (strcmp(what, "pso") == 0) {
        pso_solve(target, 0, 1, &f);
    } else if (strcmp(what, "pso-libm") == 0) {
        pso_solve(target, 1, 1, &f);
    } else if (strcmp(what, "hybrid") == 0) {
        swarmik_solver_config_default(&cfg, SWARMIK_SOLVER_HYBRID);
        solve_with(&cfg, target, 0, 1, NULL, &f);
    } else if (strcmp(what, "refine") == 0) {
        swarmik_solver_config_default(&cfg, SWARMIK_SOLVER_ABC);
        cfg.refine = 1;
        solve_with(&cfg, target, 0, 1, NULL, &f);
    } else if (strcmp(what, "none") != 0) { /* none: the baseline of bench-callgrind */
        fprintf(stderr, "bench: --solve '%s': expected fk, fk-fast, abc, abc-libm, abc-full, gabc, "
                        "pso, pso-libm, hybrid or refine\n", what);
        return 2;
    }
    sink = f;
    return 0;
}

static long arg_long(const char *s, long lo, long hi, const char *what)
{
    char *end;
    long v = strtol(s, &end, 10);
    if (*s == '\0' || *end != '\0' || v < lo || v > hi) {
        fprintf(stderr, "bench: %s must be an integer in %ld..%ld, not '%s'\n", what, lo, hi, s);
        exit(2);
    }
    return v;
}

int main(int argc, char **argv)
{
    int reps = 5, targets = 1000, i;
    uint64_t seed = 1;
    const char *out = NULL, *solve = NULL;
    for (i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--reps") == 0 && i + 1 < argc)
            reps = (int)arg_long(argv[++i], 1, MAX_REPS, "--reps");
        else if (strcmp(argv[i], "--targets") == 0 && i + 1 < argc)
            targets = (int)arg_long(argv[++i], 1, MAX_TARGETS, "--targets");
        else if (strcmp(argv[i], "--seed") == 0 && i + 1 < argc)
            seed = (uint64_t)arg_long(argv[++i], 0, 2147483647L, "--seed");
        else if (strcmp(argv[i], "--targets-out") == 0 && i + 1 < argc)
            out = argv[++i];
        else if (strcmp(argv[i], "--solve") == 0 && i + 1 < argc)
            solve = argv[++i];
        else if (strcmp(argv[i], "--baseline") == 0 && i + 1 < argc)
            baseline_program = argv[++i];
        else {
            fprintf(stderr, "usage: bench [--reps N] [--targets N] [--seed S] [--targets-out FILE]\n"
                            "             [--baseline PROGRAM]\n"
                            "       bench --solve WHAT\n");
            return 2;
        }
    }
    swarmik_robot_paper(&robot);
    if (solve != NULL)
        return solve_one(solve);
    printf("swarmik bench: %s precision, the paper's 7-DOF arm, one thread\n", SWARMIK_REAL_NAME);
    bench_fk(5 * reps);
    bench_rates(reps);
    bench_paper(5 * reps, seed);
    bench_study(reps < 3 ? reps : 3, seed);
    bench_ik(targets, reps, seed, out);
    return 0;
}
