/*
 * test_precision.c - what the float build costs in accuracy, against double.
 *
 * Every error here is measured by a reference of this file's own: the
 * paper's Table 1 as 4x4 products of Eq. 1 in double, from degrees, with no
 * library code.  The targets are the paper's pose and the demo's 100 points
 * (their joint angles; each target is the reference FK of those angles, so
 * it is reachable to the last bit), the same in both builds, so the float
 * and double runs of this suite measure the same thing and `make test`
 * prints both summaries.
 *
 * Stated bounds (measured values in README.md, "Firmware"):
 *   FK rounding of the library against the reference:  float 1e-6 m, double 1e-12 m
 *   error floor: PSO at the paper's 300 x 500 reaches it on the paper's
 *     target and on at least 95 of the 100 points (all 100 today; on other
 *     uniform point sets it stalls centimetres away on 1 or 2 in 100, in
 *     both precisions: a property of PSO, not of float); where it
 *     converges (error <= 1e-4 m), the same bounds
 *   the solver's own reported error against the reference: within the FK bound
 *   ABC at the paper's NP 100 x 500, which stops short of the floor in both
 *     precisions: 5e-3 m on the paper's target, median 1e-3 m over the 100 points
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include "suites.h"

#ifdef SWARMIK_REAL_FLOAT
#define FLOOR_M 1e-6
#else
#define FLOOR_M 1e-12
#endif
/* PSO either converges (to the floor) or is stuck centimetres away: 1e-4 m tells them apart. */
#define CONVERGED_M 1e-4
#define PSO_CONVERGED_MIN 95
#define ABC_PAPER_M 5e-3
#define ABC_MEDIAN_M 1e-3
#define POINTS 100
#define PI 3.14159265358979323846
#define SEED 1
/* The demo's 100 workspace points (swarmik sample -n 100 --seed 2019); angles used, xyz recomputed. */
#define POINTS_CSV "data/targets100.csv"

static const double dh[7][3] = { /* a (m), alpha (deg), d (m) */
    {0.0, -90, 0.5}, {0.2, 90, 0.0}, {0.25, -90, 0.0}, {0.3, 90, 0.0},
    {0.2, -90, 0.0}, {0.2, 0, 0.0}, {0.1, 0, 0.05},
};
static const double limit_deg[7][2] = {
    {-180, 180}, {-90, 30}, {-90, 120}, {-90, 90}, {-90, 90}, {-90, 90}, {-30, 90},
};

static void fk_ref(const double q[7], double p[3])
{
    double T[4][4] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}};
    int i, r, c, k;
    for (i = 0; i < 7; i++) {
        double al = dh[i][1] * PI / 180.0, ct = cos(q[i]), st = sin(q[i]);
        double A[4][4] = {
            {ct, -st * cos(al), st * sin(al), dh[i][0] * ct},
            {st, ct * cos(al), -ct * sin(al), dh[i][0] * st},
            {0, sin(al), cos(al), dh[i][2]},
            {0, 0, 0, 1},
        };
        double R[4][4];
        for (r = 0; r < 4; r++)
            for (c = 0; c < 4; c++) {
                R[r][c] = 0;
                for (k = 0; k < 4; k++)
                    R[r][c] += T[r][k] * A[k][c];
            }
        for (r = 0; r < 4; r++)
            for (c = 0; c < 4; c++)
                T[r][c] = R[r][c];
    }
    p[0] = T[0][3];
    p[1] = T[1][3];
    p[2] = T[2][3];
}

static double dist(const double a[3], const double b[3])
{
    return sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                (a[2] - b[2]) * (a[2] - b[2]));
}

/* Reference error of a solver's answer x from the target t. */
static double true_error(const swarmik_real x[7], const double t[3])
{
    double q[7], p[3];
    int i;
    for (i = 0; i < 7; i++)
        q[i] = (double)x[i];
    fk_ref(q, p);
    return dist(p, t);
}

/*
 * The exact target of joint vector qd (radians): q is qd rounded to the
 * build's precision, t (for the solver) and td (for the reference) the
 * reference FK of exactly that q, rounded the same way, so t is reachable.
 */
static void target_of(const double qd_in[7], swarmik_real q[7], swarmik_real t[3], double td[3])
{
    double qd[7];
    int i;
    for (i = 0; i < 7; i++) {
        q[i] = (swarmik_real)qd_in[i];
        qd[i] = (double)q[i];
    }
    fk_ref(qd, td);
    for (i = 0; i < 3; i++) {
        t[i] = (swarmik_real)td[i];
        td[i] = (double)t[i];
    }
}

/* Point n: 0 is the paper's pose 45,0,45,0,45,0,0 deg, 1..100 the demo's set. */
static void point(int n, swarmik_real q[7], swarmik_real t[3], double td[3])
{
    static double set[POINTS + 1][7];
    static int loaded;
    if (!loaded) {
        FILE *f = fopen(POINTS_CSV, "r");
        char line[512];
        int rows = 0, i;
        ck_assert_msg(f != NULL, "cannot open %s (run from the source root)", POINTS_CSV);
        for (i = 0; i < 7; i++)
            set[0][i] = (i == 0 || i == 2 || i == 4) ? PI / 4 : 0;
        while (fgets(line, sizeof line, f) != NULL && rows < POINTS) {
            double x, y, z, d[7];
            int id;
            if (sscanf(line, "%d,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf", &id, &x, &y, &z,
                       &d[0], &d[1], &d[2], &d[3], &d[4], &d[5], &d[6]) != 11)
                continue; /* the header */
            rows++;
            for (i = 0; i < 7; i++) {
                ck_assert_msg(d[i] >= limit_deg[i][0] && d[i] <= limit_deg[i][1],
                              "%s: row %d: q%d outside its limits", POINTS_CSV, id, i + 1);
                set[rows][i] = d[i] * PI / 180.0;
            }
        }
        fclose(f);
        ck_assert_int_eq(rows, POINTS);
        loaded = 1;
    }
    target_of(set[n], q, t, td);
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

static swarmik_abc abc;
static swarmik_pso pso;

struct answer {
    double abc, pso;          /* reference errors */
    double abc_gap, pso_gap;  /* |reported f - reference error| */
};

static void solve(const swarmik_robot *robot, const swarmik_real t[3], const double td[3],
                  uint64_t seed, struct answer *a)
{
    swarmik_ik ik;
    swarmik_problem problem;
    swarmik_abc_config ac;
    swarmik_pso_config pc;
    ck_assert_int_eq(swarmik_ik_init(&ik, robot, t, &problem), SWARMIK_OK);
    swarmik_abc_config_default(&ac);
    swarmik_pso_config_default(&pc);
    ck_assert_int_eq(swarmik_abc_init(&abc, &ac, &problem, seed, NULL), SWARMIK_OK);
    ck_assert_int_eq(swarmik_abc_run(&abc), SWARMIK_DONE);
    ck_assert_int_eq(swarmik_pso_init(&pso, &pc, &problem, seed, NULL), SWARMIK_OK);
    ck_assert_int_eq(swarmik_pso_run(&pso), SWARMIK_DONE);
    a->abc = true_error(abc.result.x, td);
    a->pso = true_error(pso.result.x, td);
    a->abc_gap = fabs((double)abc.result.f - a->abc);
    a->pso_gap = fabs((double)pso.result.f - a->pso);
}

/* The library's FK and IK objective against the reference, over the 101 points. */
START_TEST(fk_rounding)
{
    swarmik_robot robot;
    double worst = 0, worst_f = 0;
    int n, i;
    swarmik_robot_paper(&robot);
    for (n = 0; n <= POINTS; n++) {
        swarmik_real q[7], t[3], p[3];
        double td[3], pd[3], e;
        swarmik_ik ik;
        swarmik_problem problem;
        point(n, q, t, td);
        swarmik_fk_position(&robot, q, p);
        for (i = 0; i < 3; i++)
            pd[i] = (double)p[i];
        e = dist(pd, td);
        worst = e > worst ? e : worst;
        /* At the exact answer the objective sees only rounding. */
        ck_assert_int_eq(swarmik_ik_init(&ik, &robot, t, &problem), SWARMIK_OK);
        e = (double)swarmik_ik_objective(&ik, q, 7);
        worst_f = e > worst_f ? e : worst_f;
    }
    printf("precision (%s): FK vs double reference, max over %d points: %.3g m; "
           "objective at the exact answer, max: %.3g m (bound %g)\n",
           SWARMIK_REAL_NAME, POINTS + 1, worst, worst_f, FLOOR_M);
    ck_assert_msg(worst <= FLOOR_M, "FK rounding %g m > %g m", worst, FLOOR_M);
    ck_assert_msg(worst_f <= FLOOR_M, "objective at the answer %g m > %g m", worst_f, FLOOR_M);
}
END_TEST

START_TEST(paper_target_floor)
{
    swarmik_robot robot;
    swarmik_real q[7], t[3];
    double td[3];
    struct answer a;
    swarmik_robot_paper(&robot);
    point(0, q, t, td);
    solve(&robot, t, td, swarmik_seed_derive(SEED, 0), &a);
    printf("precision (%s): paper target, error vs double reference: PSO %.3g m, ABC %.3g m\n",
           SWARMIK_REAL_NAME, a.pso, a.abc);
    ck_assert_msg(a.pso <= FLOOR_M, "PSO %g m > floor bound %g m", a.pso, FLOOR_M);
    ck_assert_msg(a.abc <= ABC_PAPER_M, "ABC %g m > %g m", a.abc, ABC_PAPER_M);
    ck_assert_msg(a.pso_gap <= FLOOR_M && a.abc_gap <= FLOOR_M,
                  "reported f off the reference by %g (PSO), %g (ABC)", a.pso_gap, a.abc_gap);
}
END_TEST

START_TEST(hundred_points_floor)
{
    swarmik_robot robot;
    double abc_err[POINTS], pso_err[POINTS], gap = 0, floor_m = 0;
    int n, converged;
    swarmik_robot_paper(&robot);
    for (n = 0; n <= POINTS; n++) {
        swarmik_real q[7], t[3];
        double td[3];
        struct answer a;
        point(n, q, t, td);
        if (n == 0)
            continue; /* the paper's target: its own test */
        solve(&robot, t, td, swarmik_seed_derive(SEED, (uint64_t)n), &a);
        abc_err[n - 1] = a.abc;
        pso_err[n - 1] = a.pso;
        gap = a.abc_gap > gap ? a.abc_gap : gap;
        gap = a.pso_gap > gap ? a.pso_gap : gap;
    }
    qsort(abc_err, POINTS, sizeof abc_err[0], cmp_double);
    qsort(pso_err, POINTS, sizeof pso_err[0], cmp_double);
    for (n = 0, converged = 0; n < POINTS; n++)
        if (pso_err[n] <= CONVERGED_M)
            floor_m = pso_err[converged++];
    printf("precision (%s): %d points, error vs double reference: PSO converged on %d, "
           "their median %.3g max %.3g m (worst of all %.3g m); ABC median %.3g max %.3g m; "
           "reported f off by at most %.3g m\n",
           SWARMIK_REAL_NAME, POINTS, converged, pso_err[converged / 2], floor_m,
           pso_err[POINTS - 1], abc_err[POINTS / 2], abc_err[POINTS - 1], gap);
    fflush(stdout);
    ck_assert_msg(converged >= PSO_CONVERGED_MIN, "PSO converged on %d of %d points only",
                  converged, POINTS);
    ck_assert_msg(floor_m <= FLOOR_M, "PSO floor %g m > bound %g m", floor_m, FLOOR_M);
    ck_assert_msg(abc_err[POINTS / 2] <= ABC_MEDIAN_M, "ABC median %g m > %g m",
                  abc_err[POINTS / 2], ABC_MEDIAN_M);
    ck_assert_msg(gap <= FLOOR_M, "reported f off the reference by %g m", gap);
}
END_TEST

Suite *precision_suite(void)
{
    Suite *s = suite_create("precision");
    TCase *tc = tcase_create("float vs double");
    tcase_add_test(tc, fk_rounding);
    tcase_add_test(tc, paper_target_floor);
    tcase_add_test(tc, hundred_points_floor);
    suite_add_tcase(s, tc);
    return s;
}
