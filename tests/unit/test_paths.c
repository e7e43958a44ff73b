/* test_paths.c - warm starts, preferences and step bounds. */
#include <math.h>
#include <string.h>
#include "suites.h"

#ifdef SWARMIK_REAL_FLOAT
#define EXACT_TOL 2e-5  /* what float can resolve on a 1 m arm */
#define REL_SLACK 1e-4
#else
#define EXACT_TOL 1e-9
#define REL_SLACK 1e-9
#endif

/*
 * The end point by 4x4 products in double, written here from the DH table
 * (Eq. 1: Rz(theta) Tz(d) Tx(a) Rx(alpha)), apart from the library's FK.
 */
static void dh_position(const swarmik_robot *r, const swarmik_real q[], double p[3])
{
    double T[3][4] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}}, M[3][4], R[3][4];
    int i, a, b;
    for (i = 0; i < r->n; i++) {
        const swarmik_dh *j = &r->joint[i];
        double th = (double)q[i] + (double)j->theta_offset, ct = cos(th), st = sin(th);
        double ca = cos((double)j->alpha), sa = sin((double)j->alpha);
        M[0][0] = ct, M[0][1] = -st * ca, M[0][2] = st * sa, M[0][3] = (double)j->a * ct;
        M[1][0] = st, M[1][1] = ct * ca, M[1][2] = -ct * sa, M[1][3] = (double)j->a * st;
        M[2][0] = 0, M[2][1] = sa, M[2][2] = ca, M[2][3] = (double)j->d;
        for (a = 0; a < 3; a++)
            for (b = 0; b < 4; b++)
                R[a][b] = T[a][0] * M[0][b] + T[a][1] * M[1][b] + T[a][2] * M[2][b] + (b == 3 ? T[a][3] : 0);
        memcpy(T, R, sizeof T);
    }
    for (a = 0; a < 3; a++)
        p[a] = T[a][3];
}

/* The hybrid's defaults with st as its start: none, NONE (st is zeroed). */
static void path_default(swarmik_hybrid_config *c, swarmik_start *st)
{
    swarmik_hybrid_config_default(c);
    memset(st, 0, sizeof *st);
    st->prefer = SWARMIK_PREFER_NONE;
    c->start = st;
}

static double dh_error(const swarmik_robot *r, const swarmik_real q[], const swarmik_real t[3])
{
    double p[3], dx, dy, dz;
    dh_position(r, q, p);
    dx = p[0] - (double)t[0], dy = p[1] - (double)t[1], dz = p[2] - (double)t[2];
    return sqrt(dx * dx + dy * dy + dz * dz);
}

static int within_limits(const swarmik_robot *r, const swarmik_real q[])
{
    int j;
    for (j = 0; j < r->n; j++)
        if (!(q[j] >= r->joint[j].qmin && q[j] <= r->joint[j].qmax))
            return 0;
    return 1;
}

static double max_change(const swarmik_real a[], const swarmik_real b[], int n)
{
    double m = 0;
    int j;
    for (j = 0; j < n; j++)
        m = fmax(m, fabs((double)a[j] - (double)b[j]));
    return m;
}

/* A random joint vector away from the limits by margin (rad), its target by dh_position. */
static void random_pose(swarmik_rng *rng, const swarmik_robot *r, double margin, swarmik_real q[],
                        swarmik_real t[3])
{
    double p[3];
    int j;
    for (j = 0; j < r->n; j++)
        q[j] = swarmik_rng_range(rng, r->joint[j].qmin + (swarmik_real)margin,
                                 r->joint[j].qmax - (swarmik_real)margin);
    dh_position(r, q, p);
    for (j = 0; j < 3; j++)
        t[j] = (swarmik_real)p[j];
}

static swarmik_hybrid hyb;

/* A start 0.05 rad off an answer: one attempt, no swarm, on target, near the start. */
START_TEST(warm_start_one_attempt)
{
    swarmik_robot r;
    swarmik_rng rng;
    swarmik_hybrid_config c;
    swarmik_start st;
    swarmik_real q[SWARMIK_MAX_JOINTS], t[3];
    long warm = 0, cold = 0;
    int k, j;
    swarmik_robot_paper(&r);
    swarmik_rng_seed(&rng, 13, 1);
    for (k = 0; k < 20; k++) {
        const swarmik_result *res;
        random_pose(&rng, &r, 0.1, q, t);
        path_default(&c, &st);
        ck_assert_int_eq(hybrid_solve(&hyb, &c, &r, t, (uint64_t)k), SWARMIK_DONE);
        cold += hyb.result.evaluations;
        st.has_start = 1;
        for (j = 0; j < r.n; j++)
            st.q[j] = q[j] + swarmik_rng_range(&rng, SWARMIK_R(-0.05), SWARMIK_R(0.05));
        ck_assert_int_eq(hybrid_solve(&hyb, &c, &r, t, (uint64_t)k), SWARMIK_DONE);
        res = swarmik_hybrid_result(&hyb);
        ck_assert_int_eq(res->stop, SWARMIK_STOP_TOLERANCE);
        ck_assert_int_eq(res->iterations, 1);
        ck_assert(dh_error(&r, res->x, t) <= EXACT_TOL);
        ck_assert(within_limits(&r, res->x));
        ck_assert_msg(max_change(res->x, st.q, r.n) < 0.2, "moved %g rad",
                      max_change(res->x, st.q, r.n));
        warm += res->evaluations;
    }
    ck_assert_msg(warm * 2 < cold, "warm %ld, cold %ld evaluations", warm, cold);
}
END_TEST

/* Following a smooth joint path: each answer warm from the previous one stays near it. */
START_TEST(follow_a_path)
{
    swarmik_robot r;
    swarmik_hybrid_config c;
    swarmik_start st;
    swarmik_real q[SWARMIK_MAX_JOINTS] = {0}, prev[SWARMIK_MAX_JOINTS] = {0}, t[3];
    double p[3], gen = 0, worst = 0;
    static const double center[7] = {0.7, -0.5, 0.7, 0.35, 0.5, 0.35, 0.5};
    int i, j;
    swarmik_robot_paper(&r);
    path_default(&c, &st);
    for (i = 0; i < 100; i++) {
        swarmik_real qprev_gen[SWARMIK_MAX_JOINTS];
        for (j = 0; j < r.n; j++) {
            qprev_gen[j] = q[j];
            q[j] = (swarmik_real)(center[j] + 0.35 * sin(2 * 3.14159265358979323846 * i / 100 + j));
        }
        if (i > 0)
            gen = fmax(gen, max_change(q, qprev_gen, r.n));
        dh_position(&r, q, p);
        for (j = 0; j < 3; j++)
            t[j] = (swarmik_real)p[j];
        st.has_start = 1;
        for (j = 0; j < r.n; j++)
            st.q[j] = i == 0 ? q[j] : prev[j];
        st.prefer = SWARMIK_PREFER_NEAREST;
        ck_assert_int_eq(hybrid_solve(&hyb, &c, &r, t, (uint64_t)i), SWARMIK_DONE);
        ck_assert(dh_error(&r, hyb.result.x, t) <= EXACT_TOL);
        ck_assert(within_limits(&r, hyb.result.x));
        if (i > 0)
            worst = fmax(worst, max_change(hyb.result.x, prev, r.n));
        memcpy(prev, hyb.result.x, sizeof prev);
    }
    ck_assert_msg(worst <= 3 * gen, "largest step %g rad, the motion's %g", worst, gen);
}
END_TEST

/* Null-space steps: nearer the reference, never less accurate, within the limits. */
START_TEST(toward_never_less_accurate)
{
    swarmik_robot r;
    swarmik_rng rng;
    swarmik_hybrid_config c;
    swarmik_start st;
    swarmik_refine_config rc;
    swarmik_refine_result rr;
    swarmik_real q[SWARMIK_MAX_JOINTS], x[SWARMIK_MAX_JOINTS], t[3], scale[SWARMIK_MAX_JOINTS];
    int k, j, nearer = 0;
    swarmik_robot_paper(&r);
    swarmik_rng_seed(&rng, 7, 2);
    swarmik_refine_config_default(&rc);
    for (j = 0; j < r.n; j++)
        scale[j] = 1;
    for (k = 0; k < 20; k++) {
        double e0, h0 = 0, h1 = 0;
        random_pose(&rng, &r, 0.05, q, t);
        path_default(&c, &st);
        ck_assert_int_eq(hybrid_solve(&hyb, &c, &r, t, (uint64_t)k + 100), SWARMIK_DONE);
        memcpy(x, hyb.result.x, sizeof x);
        e0 = dh_error(&r, x, t);
        for (j = 0; j < r.n; j++)
            h0 += ((double)x[j] - (double)q[j]) * ((double)x[j] - (double)q[j]);
        ck_assert_int_eq(swarmik_refine_toward(&r, t, x, q, scale, &rc, &rr), SWARMIK_OK);
        for (j = 0; j < r.n; j++)
            h1 += ((double)x[j] - (double)q[j]) * ((double)x[j] - (double)q[j]);
        ck_assert_msg(h1 <= h0 * (1 + REL_SLACK), "h %g -> %g", h0, h1);
        ck_assert_msg(dh_error(&r, x, t) <= fmax(e0, (double)rc.tol) + EXACT_TOL * 0.01 + 1e-15,
                      "error %g -> %g", e0, dh_error(&r, x, t));
        ck_assert(within_limits(&r, x));
        nearer += h1 < 0.5 * h0;
    }
    ck_assert_msg(nearer > 0, "never moved nearer");
}
END_TEST

/* --prefer as the hybrid does it: nearest no farther than none; center no nearer the limits. */
START_TEST(hybrid_preferences)
{
    swarmik_robot r;
    swarmik_rng rng;
    swarmik_hybrid_config c;
    swarmik_start st;
    swarmik_real q[SWARMIK_MAX_JOINTS], none[SWARMIK_MAX_JOINTS], t[3];
    int k, j;
    swarmik_robot_paper(&r);
    swarmik_rng_seed(&rng, 9, 3);
    for (k = 0; k < 10; k++) {
        double dn = 0, dp = 0, cn = 0, cp = 0;
        random_pose(&rng, &r, 0.05, q, t);
        path_default(&c, &st);
        st.has_start = 1; /* all zeros: far from most answers */
        ck_assert_int_eq(hybrid_solve(&hyb, &c, &r, t, 5), SWARMIK_DONE);
        memcpy(none, hyb.result.x, sizeof none);
        st.prefer = SWARMIK_PREFER_NEAREST;
        ck_assert_int_eq(hybrid_solve(&hyb, &c, &r, t, 5), SWARMIK_DONE);
        ck_assert(dh_error(&r, hyb.result.x, t) <= EXACT_TOL);
        for (j = 0; j < r.n; j++) {
            dn += (double)none[j] * (double)none[j];
            dp += (double)hyb.result.x[j] * (double)hyb.result.x[j];
        }
        ck_assert_msg(dp <= dn * (1 + REL_SLACK), "nearest %g, none %g", dp, dn);
        st.prefer = SWARMIK_PREFER_CENTER;
        ck_assert_int_eq(hybrid_solve(&hyb, &c, &r, t, 5), SWARMIK_DONE);
        ck_assert(dh_error(&r, hyb.result.x, t) <= EXACT_TOL);
        ck_assert(within_limits(&r, hyb.result.x));
        for (j = 0; j < r.n; j++) {
            double mid = ((double)r.joint[j].qmin + (double)r.joint[j].qmax) / 2;
            double w = (double)r.joint[j].qmax - (double)r.joint[j].qmin;
            cn += pow(((double)none[j] - mid) / w, 2);
            cp += pow(((double)hyb.result.x[j] - mid) / w, 2);
        }
        ck_assert_msg(cp <= cn * (1 + REL_SLACK), "center %g, none %g", cp, cn);
    }
}
END_TEST

/* max_step: from all zeros the answers are far; retries, then the smallest jump. */
START_TEST(max_step_jump)
{
    swarmik_robot r;
    swarmik_hybrid_config c;
    swarmik_start st;
    swarmik_real t[3];
    swarmik_robot_paper(&r);
    paper_target(t);
    t[0] += SWARMIK_R(0.1);
    path_default(&c, &st);
    st.has_start = 1;
    c.max_step = SWARMIK_R(0.035); /* 2 degrees */
    ck_assert_int_eq(hybrid_solve(&hyb, &c, &r, t, 1), SWARMIK_DONE);
    ck_assert_int_eq(hyb.result.stop, SWARMIK_STOP_TOLERANCE);
    ck_assert_int_eq(hyb.result.iterations, 1 + c.step_retries);
    ck_assert(swarmik_max_change(hyb.result.x, st.q, r.n) > c.max_step);
    ck_assert(dh_error(&r, hyb.result.x, t) <= EXACT_TOL);
    c.max_step = SWARMIK_R(1.6); /* 90 degrees: the first answer will do */
    ck_assert_int_eq(hybrid_solve(&hyb, &c, &r, t, 1), SWARMIK_DONE);
    ck_assert(swarmik_max_change(hyb.result.x, st.q, r.n) <= c.max_step);
    ck_assert(dh_error(&r, hyb.result.x, t) <= EXACT_TOL);
}
END_TEST

/* The path fields are checked, naming the field. */
START_TEST(path_config_faults)
{
    swarmik_hybrid_config c;
    swarmik_start st;
    swarmik_solver_config sc;
    swarmik_config_fault f;
    swarmik_robot r;
    swarmik_real t[3];
    swarmik_robot_paper(&r);
    paper_target(t);
    path_default(&c, &st);
    st.prefer = SWARMIK_PREFER_NEAREST;
    ck_assert_int_eq(swarmik_hybrid_config_check(&c, &f), SWARMIK_EINVAL);
    ck_assert_str_eq(f.field, "prefer");
    path_default(&c, &st);
    c.max_step = SWARMIK_R(0.1);
    ck_assert_int_eq(swarmik_hybrid_config_check(&c, &f), SWARMIK_EINVAL);
    ck_assert_str_eq(f.field, "max_step");
    st.has_start = 1;
    ck_assert_int_eq(swarmik_hybrid_config_check(&c, &f), SWARMIK_OK);
    c.max_step = (swarmik_real)NAN;
    ck_assert_int_eq(swarmik_hybrid_config_check(&c, &f), SWARMIK_EINVAL);
    ck_assert_str_eq(f.field, "max_step");
    c.max_step = 0;
    st.q[2] = (swarmik_real)INFINITY;
    ck_assert_int_eq(swarmik_hybrid_config_check(&c, &f), SWARMIK_ENOTFINITE);
    ck_assert_str_eq(f.field, "start");
    st.q[2] = SWARMIK_R(4); /* beyond q3's 120 degrees */
    ck_assert_int_eq(hybrid_solve(&hyb, &c, &r, t, 1), SWARMIK_EBOUNDS);
    swarmik_solver_config_default(&sc, SWARMIK_SOLVER_ABC);
    sc.start.prefer = SWARMIK_PREFER_CENTER;
    ck_assert_int_eq(swarmik_solver_config_check(&sc, &f), SWARMIK_EINVAL);
    ck_assert_str_eq(f.field, "prefer");
    sc.refine = 1;
    ck_assert_int_eq(swarmik_solver_config_check(&sc, &f), SWARMIK_OK);
    swarmik_solver_config_default(&sc, SWARMIK_SOLVER_HYBRID);
    sc.u.hybrid.max_step = SWARMIK_R(0.1);
    ck_assert_int_eq(swarmik_solver_config_check(&sc, &f), SWARMIK_EINVAL);
    sc.start.has_start = 1; /* the solver's start counts for the hybrid's step bound */
    ck_assert_int_eq(swarmik_solver_config_check(&sc, &f), SWARMIK_OK);
    path_default(&c, &st);
    c.warm_lambda0 = 0;
    ck_assert_int_eq(swarmik_hybrid_config_check(&c, &f), SWARMIK_EINVAL);
    ck_assert_str_eq(f.field, "warm_lambda0");
    c.warm_lambda0 = (swarmik_real)NAN;
    ck_assert_int_eq(swarmik_hybrid_config_check(&c, &f), SWARMIK_EINVAL);
    ck_assert_str_eq(f.field, "warm_lambda0");
}
END_TEST

/* swarmik_solver_init refuses what swarmik_solver_config_check refuses, kind by kind. */
START_TEST(solver_init_checks_kinds)
{
    static const swarmik_solver_kind kinds[4] = {SWARMIK_SOLVER_ABC, SWARMIK_SOLVER_GABC,
                                                 SWARMIK_SOLVER_PSO, SWARMIK_SOLVER_HYBRID};
    static swarmik_solver s;
    swarmik_solver_config sc;
    swarmik_problem pb;
    swarmik_ik ik;
    swarmik_robot r;
    swarmik_real t[3];
    int k;
    swarmik_robot_paper(&r);
    paper_target(t);
    ck_assert_int_eq(swarmik_ik_init(&ik, &r, t, &pb), SWARMIK_OK);
    for (k = 0; k < 4; k++) {
        swarmik_solver_config_default(&sc, kinds[k]);
        ck_assert_int_eq(swarmik_solver_init(&s, &sc, &pb, 1, NULL), SWARMIK_OK);
        switch (kinds[k]) {
        case SWARMIK_SOLVER_PSO: sc.u.pso.particles = 1; break;
        case SWARMIK_SOLVER_HYBRID: sc.u.hybrid.warm_lambda0 = -1; break;
        case SWARMIK_SOLVER_ABC:
        case SWARMIK_SOLVER_GABC:
        default: sc.u.abc.colony = 1; break;
        }
        ck_assert_int_eq(swarmik_solver_config_check(&sc, NULL), SWARMIK_EINVAL);
        ck_assert_int_eq(swarmik_solver_init(&s, &sc, &pb, 1, NULL), SWARMIK_EINVAL);
        ck_assert_int_eq(swarmik_solver_step(&s), SWARMIK_EINVAL); /* unusable after a refused init */
    }
}
END_TEST

static swarmik_solver solver;

/* ABC, PSO: one member starts at the start (an exact answer: found at iteration 0). */
START_TEST(swarm_member_at_start)
{
    static const swarmik_solver_kind kinds[3] = {SWARMIK_SOLVER_ABC, SWARMIK_SOLVER_PSO,
                                                 SWARMIK_SOLVER_GABC};
    swarmik_robot r;
    swarmik_rng rng;
    swarmik_ik ik;
    swarmik_problem p;
    swarmik_solver_config c;
    swarmik_real q[SWARMIK_MAX_JOINTS], t[3];
    int k, j;
    swarmik_robot_paper(&r);
    swarmik_rng_seed(&rng, 3, 4);
    random_pose(&rng, &r, 0.05, q, t);
    ck_assert_int_eq(swarmik_ik_init(&ik, &r, t, &p), SWARMIK_OK);
    for (k = 0; k < 3; k++) {
        swarmik_solver_config_default(&c, kinds[k]);
        c.start.has_start = 1;
        for (j = 0; j < r.n; j++)
            c.start.q[j] = q[j];
        ck_assert_int_eq(swarmik_solver_init(&solver, &c, &p, 1, NULL), SWARMIK_OK);
        ck_assert_msg((double)swarmik_solver_result(&solver)->f <= 10 * TOL_POS + 1e-15,
                      "%s: f %g after init", swarmik_solver_name(kinds[k]),
                      (double)swarmik_solver_result(&solver)->f);
        ck_assert(max_change(swarmik_solver_result(&solver)->x, q, r.n) == 0);
        c.start.q[0] = r.joint[0].qmax + 1;
        ck_assert_int_eq(swarmik_solver_init(&solver, &c, &p, 1, NULL), SWARMIK_EBOUNDS);
    }
}
END_TEST

Suite *paths_suite(void)
{
    Suite *s = suite_create("paths");
    TCase *tc = tcase_create("warm starts");
    tcase_add_test(tc, warm_start_one_attempt);
    tcase_add_test(tc, follow_a_path);
    tcase_add_test(tc, swarm_member_at_start);
    suite_add_tcase(s, tc);
    tc = tcase_create("preferences");
    tcase_add_test(tc, toward_never_less_accurate);
    tcase_add_test(tc, hybrid_preferences);
    suite_add_tcase(s, tc);
    tc = tcase_create("continuity");
    tcase_add_test(tc, max_step_jump);
    tcase_add_test(tc, path_config_faults);
    tcase_add_test(tc, solver_init_checks_kinds);
    suite_add_tcase(s, tc);
    return s;
}
