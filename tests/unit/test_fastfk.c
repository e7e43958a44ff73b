/* test_fastfk.c - the fast FK paths against the reference path and libm. */
#include <math.h>
#include <string.h>
#include "suites.h"
/* The private fast sin/cos and the cached chain of the library (white-box tests). */
#include "../../src/lib/fasttrig.h"
#include "../../src/lib/chain.h"
#include "../../src/lib/rng_inline.h"

static void random_q(swarmik_rng *rng, const swarmik_robot *r, swarmik_real q[])
{
    int j;
    for (j = 0; j < r->n; j++)
        q[j] = swarmik_rng_range(rng, r->joint[j].qmin, r->joint[j].qmax);
}

/* Error of v against the double-precision libm value in units of the
 * build's epsilon times max(|ref|, 2^-10), the measure kinematics.h states. */
static double ulps(swarmik_real v, double ref)
{
    double scale = fabs(ref) > 1.0 / 1024 ? fabs(ref) : 1.0 / 1024;
    return fabs((double)v - ref) / (scale * (double)SWARMIK_REAL_EPSILON);
}

static double worst_ulps(double x)
{
    swarmik_real s, c, xr = (swarmik_real)x;
    double es, ec;
    swarmik_sincos_fast(xr, &s, &c);
    /* the truth for the argument the build actually holds */
    es = ulps(s, sin((double)xr));
    ec = ulps(c, cos((double)xr));
    return es > ec ? es : ec;
}

/* A dense sweep of |x| <= 4 pi, the multiples of pi/2 and their neighbours, and random points. */
START_TEST(sincos_fast_ulp_bound)
{
    const double pi = 3.14159265358979323846;
    swarmik_rng rng;
    double worst = 0, w;
    long i;
    int k;
    for (i = -200000; i <= 200000; i++) {
        w = worst_ulps(4 * pi * (double)i / 200000.0);
        if (w > worst)
            worst = w;
    }
    for (k = -8; k <= 8; k++) {
        double x = k * pi / 2;
        swarmik_real xr = (swarmik_real)x;
        int step;
        for (step = -50; step <= 50; step++) {
            w = worst_ulps((double)xr + step * (double)SWARMIK_REAL_EPSILON * (fabs(x) + 1));
            if (w > worst)
                worst = w;
        }
    }
    swarmik_rng_seed(&rng, 11, 12);
    for (i = 0; i < 200000; i++) {
        w = worst_ulps((double)swarmik_rng_range(&rng, SWARMIK_R(-100), SWARMIK_R(100)));
        if (w > worst)
            worst = w;
    }
    ck_assert_msg(worst <= SWARMIK_FAST_TRIG_ULP, "worst error %.3f ulp > %d", worst,
                  SWARMIK_FAST_TRIG_ULP);
}
END_TEST

/* Beyond the fast range and for NaN/inf it is libm. */
START_TEST(sincos_fast_outside_range_is_libm)
{
    swarmik_real s, c, x = SWARMIK_R(1e6);
    swarmik_sincos_fast(x, &s, &c);
    ck_assert(s == (swarmik_real)sin((double)x) || fabs((double)s - sin((double)x)) < 1e-6);
    swarmik_sincos_fast((swarmik_real)NAN, &s, &c);
    ck_assert(s != s && c != c);
    swarmik_sincos_fast((swarmik_real)INFINITY, &s, &c);
    ck_assert(s != s && c != c);
}
END_TEST

/* Fast FK equals reference FK to rounding; frames (4x4 products) agree with both. */
START_TEST(fast_fk_matches_reference)
{
    swarmik_robot r;
    swarmik_rng rng;
    swarmik_real q[7], a[3], b[3], o[8][3];
    double worst = 0, worst_frames = 0;
    int i, k;
    swarmik_robot_paper(&r);
    swarmik_rng_seed(&rng, 3, 4);
    for (i = 0; i < 20000; i++) {
        random_q(&rng, &r, q);
        swarmik_fk_position(&r, q, a);
        swarmik_fk_position_fast(&r, q, b);
        swarmik_fk_frames(&r, q, o);
        for (k = 0; k < 3; k++) {
            double d = fabs((double)a[k] - (double)b[k]), e = fabs((double)a[k] - (double)o[7][k]);
            worst = d > worst ? d : worst;
            worst_frames = e > worst_frames ? e : worst_frames;
        }
    }
    ck_assert_msg(worst <= 8 * TOL_POS, "fast FK off by %g m", worst);
    ck_assert_msg(worst_frames <= 8 * TOL_POS, "frames off by %g m", worst_frames);
}
END_TEST

/* A general twist (not a multiple of 90 deg) takes the general branch: check it by hand. */
START_TEST(general_twist_by_hand)
{
    /* one joint, a = 1, alpha = 30 deg, d = 0.5, then a second link a = 1 along x:
     * frame 1 rotates y into (0, cos30, sin30); the end (1,0,0) of link 2 at q2 = 90 deg
     * lies along frame 1's y: (1, 0, 0.5) + (0, cos30, sin30). */
    swarmik_dh t[2] = {{1, (swarmik_real)(30 * 3.14159265358979323846 / 180), SWARMIK_R(0.5), 0, -4, 4},
                       {1, 0, 0, 0, -4, 4}};
    swarmik_robot r;
    swarmik_real q[2] = {0, (swarmik_real)(3.14159265358979323846 / 2)}, p[3], pf[3];
    ck_assert_int_eq(swarmik_robot_init(&r, 2, t), SWARMIK_OK);
    swarmik_fk_position(&r, q, p);
    swarmik_fk_position_fast(&r, q, pf);
    ck_near(p[0], 1.0, TOL_POS);
    ck_near(p[1], cos(30 * 3.14159265358979323846 / 180), TOL_POS);
    ck_near(p[2], 0.5 + 0.5, TOL_POS);
    ck_near(pf[0], p[0], TOL_POS);
    ck_near(pf[1], p[1], TOL_POS);
    ck_near(pf[2], p[2], TOL_POS);
}
END_TEST

/* The chain restarted at joint j from the recorded P_{j+1} gives exactly the full FK's bits. */
START_TEST(one_joint_move_is_bit_exact)
{
    swarmik_robot r;
    swarmik_rng rng;
    swarmik_real q[7], cs[14], cs2[14], pts[8][3], pts2[8][3], b[3];
    int i, j;
    swarmik_robot_paper(&r);
    swarmik_rng_seed(&rng, 5, 6);
    for (i = 0; i < 5000; i++) {
        random_q(&rng, &r, q);
        swarmik_fk_trig(&r, q, cs);
        pts[7][0] = pts[7][1] = pts[7][2] = 0;
        swarmik_fk_chain(&r, cs, 6, NULL, pts[7], pts);
        swarmik_fk_position(&r, q, b);
        ck_assert(memcmp(pts[0], b, sizeof b) == 0);
        j = (int)swarmik_rng_below(&rng, 7);
        q[j] = swarmik_rng_range(&rng, r.joint[j].qmin, r.joint[j].qmax);
        swarmik_fk_trig(&r, q, cs2);
        swarmik_fk_chain(&r, cs, j, &cs2[2 * j], pts[j + 1], pts2);
        swarmik_fk_position(&r, q, b);
        ck_assert(memcmp(pts2[0], b, sizeof b) == 0);
    }
}
END_TEST

/* A long random walk of accepted and rejected one-joint moves keeps the cache
 * exact, for the fast objective (_i = 0) and for libm's (_i = 1). */
START_TEST(incremental_cache_stays_exact)
{
    swarmik_robot r;
    swarmik_ik ik;
    swarmik_problem p;
    swarmik_rng rng;
    swarmik_real target[3] = {SWARMIK_R(0.2), SWARMIK_R(0.5), SWARMIK_R(0.6)}, q[7], qc[7];
    swarmik_real cache[SWARMIK_INC_CACHE(7)], scratch[SWARMIK_INC_CACHE(7)];
    const swarmik_incremental *inc;
    int i, j;
    swarmik_robot_paper(&r);
    ck_assert_int_eq(swarmik_ik_init(&ik, &r, target, &p), SWARMIK_OK);
    ck_assert(p.objective == swarmik_ik_objective_fast);
    if (_i == 1) {
        swarmik_ik_use_libm(&p);
        ck_assert(p.objective == swarmik_ik_objective);
    }
    inc = p.incremental;
    ck_assert_ptr_nonnull(inc);
    swarmik_rng_seed(&rng, 8, 9);
    random_q(&rng, &r, q);
    ck_assert(inc->full(&ik, q, 7, cache) == swarmik_problem_eval(&p, q));
    for (i = 0; i < 20000; i++) {
        swarmik_real f;
        memcpy(qc, q, sizeof q);
        j = (int)swarmik_rng_below(&rng, 7);
        qc[j] = swarmik_rng_range(&rng, r.joint[j].qmin, r.joint[j].qmax);
        f = inc->move(&ik, qc, 7, cache, j, scratch);
        ck_assert(f == swarmik_problem_eval(&p, qc));
        if (swarmik_rng_below(&rng, 3) == 0) {
            inc->accept(&ik, 7, j, scratch, cache);
            memcpy(q, qc, sizeof q);
        }
    }
}
END_TEST

static void ik_problem(swarmik_robot *r, swarmik_ik *ik, swarmik_problem *p)
{
    swarmik_real target[3];
    swarmik_robot_paper(r);
    paper_target(target);
    ck_assert_int_eq(swarmik_ik_init(ik, r, target, p), SWARMIK_OK);
}

static swarmik_abc a1, a2;

/* ABC with incremental evaluation gives the same bits as without, both variants. */
START_TEST(abc_incremental_same_bits)
{
    swarmik_robot r;
    swarmik_ik ik;
    swarmik_problem p;
    swarmik_abc_config c;
    int v;
    ik_problem(&r, &ik, &p);
    ck_assert_ptr_nonnull(p.incremental);
    for (v = 0; v < 2; v++) {
        swarmik_abc_config_default(&c);
        c.variant = v ? SWARMIK_ABC_GBEST : SWARMIK_ABC_STANDARD;
        c.max_cycles = 150;
        ck_assert_int_eq(swarmik_abc_init(&a1, &c, &p, 99, NULL), SWARMIK_OK);
        c.incremental = 0;
        ck_assert_int_eq(swarmik_abc_init(&a2, &c, &p, 99, NULL), SWARMIK_OK);
        ck_assert_ptr_nonnull(a1.inc);
        ck_assert_ptr_null(a2.inc);
        swarmik_abc_run(&a1);
        swarmik_abc_run(&a2);
        ck_assert(a1.result.f == a2.result.f);
        ck_assert(memcmp(a1.result.x, a2.result.x, sizeof a1.result.x) == 0);
        ck_assert(memcmp(a1.f, a2.f, sizeof a1.f) == 0);
        ck_assert_int_eq(a1.result.evaluations, a2.result.evaluations);
        ck_assert_int_eq(a1.result.best_iteration, a2.result.best_iteration);
    }
}
END_TEST

/* Bitwise equality, NaN equal to NaN. */
static int same_real(swarmik_real a, swarmik_real b)
{
    return memcmp(&a, &b, sizeof a) == 0 || (a != a && b != b);
}

static swarmik_real bq[200][SWARMIK_MAX_DIM], bt[SWARMIK_MAX_DIM][200], bf[200];

/*
 * The batch hook gives each point the objective's own bits: random joints,
 * offsets, angles beyond the fast range (libm there) and NaN, every lane
 * count of a block (1..IK_LANES and beyond, idle lanes included).
 */
START_TEST(batch_fk_same_bits)
{
    static const double odd[] = {0, 1e5, -1e5, 4095.9, 4096.1, 65535.9, 65536.5, -70000, 1e30};
    swarmik_robot r;
    swarmik_ik ik;
    swarmik_problem p;
    swarmik_rng rng;
    int i, j, count, start, k;
    ik_problem(&r, &ik, &p);
    ck_assert(p.batch != NULL);
    for (j = 0; j < r.n; j++)
        r.joint[j].theta_offset = SWARMIK_R(0.1) * (swarmik_real)(j - 3); /* still the paper's chain */
    swarmik_rng_seed(&rng, 17, 3);
    for (i = 0; i < 200; i++)
        for (j = 0; j < r.n; j++)
            bq[i][j] = swarmik_rng_range(&rng, -4, 4);
    for (i = 0; i < 9; i++)
        bq[3 * i + 1][i % 7] = (swarmik_real)odd[i];
    bq[100][2] = (swarmik_real)NAN;
    bq[101][0] = (swarmik_real)INFINITY;
    for (i = 0; i < 200; i++) /* the hook's structure of arrays */
        for (j = 0; j < r.n; j++)
            bt[j][i] = bq[i][j];
    for (start = 0, count = 1; start + count <= 200; start += count, count++) {
        memset(bf, 0, sizeof bf);
        p.batch(p.ctx, &bt[0][start], 200, count, r.n, &bf[start]);
        for (k = start; k < start + count; k++)
            ck_assert_msg(same_real(bf[k], p.objective(p.ctx, bq[k], r.n)), "point %d of %d", k - start, count);
    }
    /* libm's objective has no batch form; a general robot none either */
    swarmik_ik_use_libm(&p);
    ck_assert(p.batch == NULL);
}
END_TEST

static swarmik_pso pb, ps;

/* PSO with the batch hook: the same bits as one particle after the other. */
START_TEST(pso_batch_same_bits)
{
    swarmik_robot r;
    swarmik_ik ik;
    swarmik_problem p, scalar;
    swarmik_pso_config c;
    int v;
    ik_problem(&r, &ik, &p);
    scalar = p;
    scalar.batch = NULL;
    for (v = 0; v < 3; v++) {
        swarmik_pso_config_default(&c);
        if (v == 1)
            swarmik_pso_config_inertia(&c);
        c.max_iterations = 120;
        c.particles = v == 2 ? 45 : 300; /* 45: a short last block */
        if (v == 2)
            c.tol = SWARMIK_R(1e-4);
        ck_assert_int_eq(swarmik_pso_init(&pb, &c, &p, 7 + (uint64_t)v, NULL), SWARMIK_OK);
        ck_assert_int_eq(swarmik_pso_init(&ps, &c, &scalar, 7 + (uint64_t)v, NULL), SWARMIK_OK);
        swarmik_pso_run(&pb);
        swarmik_pso_run(&ps);
        ck_assert(same_real(pb.result.f, ps.result.f));
        ck_assert(memcmp(pb.result.x, ps.result.x, sizeof pb.result.x) == 0);
        ck_assert(memcmp(pb.x, ps.x, sizeof pb.x) == 0);
        ck_assert(memcmp(pb.v, ps.v, sizeof pb.v) == 0);
        ck_assert(memcmp(pb.p, ps.p, sizeof pb.p) == 0);
        ck_assert(memcmp(pb.pf, ps.pf, sizeof pb.pf) == 0);
        ck_assert_int_eq(pb.result.evaluations, ps.result.evaluations);
        ck_assert_int_eq(pb.result.best_evaluation, ps.result.best_evaluation);
        ck_assert_int_eq(pb.result.best_iteration, ps.result.best_iteration);
        ck_assert_int_eq(pb.result.iterations, ps.result.iterations);
        ck_assert_int_eq(pb.result.stop, ps.result.stop);
    }
}
END_TEST

/* ABC's bounded draws: the remainder by multiplies is r % d for every r
 * tried (edges and random), and the draws are swarmik_rng_below's. */
START_TEST(mod_fast_is_the_remainder)
{
    static const uint32_t ds[] = {1u, 2u, 3u, 6u, 7u, 49u, 64u, 99u, 1000003u, 0x7fffffffu,
                                  0x80000000u, 0x80000001u, 0xfffffffeu, 0xffffffffu};
    swarmik_rng rng, a, b;
    size_t n;
    int t;
    swarmik_rng_seed(&rng, 5u, 9u);
    for (n = 0; n < sizeof ds / sizeof ds[0] + 200; n++) {
        uint32_t d = n < sizeof ds / sizeof ds[0] ? ds[n] : swarmik_rng_u32(&rng) >> (n % 32);
        uint64_t c;
        if (d == 0u)
            d = 1u;
        c = swarmik_mod_magic(d);
        ck_assert_uint_eq(swarmik_mod_fast(0u, d, c), 0u);
        ck_assert_uint_eq(swarmik_mod_fast(d - 1u, d, c), (d - 1u) % d);
        ck_assert_uint_eq(swarmik_mod_fast(d, d, c), 0u);
        ck_assert_uint_eq(swarmik_mod_fast(0xffffffffu, d, c), 0xffffffffu % d);
        for (t = 0; t < 2000; t++) {
            uint32_t r = swarmik_rng_u32(&rng);
            ck_assert_uint_eq(swarmik_mod_fast(r, d, c), r % d);
        }
        swarmik_rng_seed(&a, 40u + n, 54u);
        b = a;
        for (t = 0; t < 50; t++)
            ck_assert_uint_eq(swarmik_rng_below_magic(&a, d, c), swarmik_rng_below(&b, d));
        ck_assert(a.state == b.state);
    }
}
END_TEST

/* PSO's block draws: the values and the state of one draw after another,
 * point by point, r1 and r2 of each coordinate. */
START_TEST(pcg32_fill_is_the_stream)
{
    swarmik_real r1[10][8], r2[10][8];
    swarmik_rng a, b;
    int dim, pts, k, j;
    for (dim = 0; dim <= 9; dim++)
        for (pts = 0; pts <= 8; pts++) {
            swarmik_rng_seed(&a, 42u + (uint64_t)(dim * 9 + pts), 54u);
            b = a;
            swarmik_pcg32_fill_pairs(&a, r1[0], r2[0], 8, dim, pts);
            for (k = 0; k < pts; k++)
                for (j = 0; j < dim; j++) {
                    ck_assert(same_real(r1[j][k], swarmik_pcg32_unit(&b)));
                    ck_assert(same_real(r2[j][k], swarmik_pcg32_unit(&b)));
                }
            ck_assert(a.state == b.state && a.inc == b.inc);
        }
}
END_TEST

/* The fast objective solves too, and a caller's objective has no incremental form. */
START_TEST(fast_objective_and_caller_objectives)
{
    swarmik_robot r;
    swarmik_ik ik;
    swarmik_problem p, sp;
    swarmik_abc_config c;
    swarmik_real lo[3], hi[3], q[7];
    ik_problem(&r, &ik, &p);
    ck_assert(p.objective == swarmik_ik_objective_fast);
    ck_assert_ptr_nonnull(p.incremental);
    ck_assert(p.refine != NULL);
    swarmik_abc_config_default(&c);
    c.max_cycles = 300;
    ck_assert_int_eq(swarmik_abc_init(&a1, &c, &p, 5, NULL), SWARMIK_OK);
    swarmik_abc_run(&a1);
    memcpy(q, a1.result.x, sizeof q);
    /* its reported error is the reference objective's, to rounding */
    ck_near(a1.result.f, swarmik_ik_objective(&ik, q, 7), 8 * TOL_POS);
    ck_assert(a1.result.f < 0.05);
    sphere_problem(&sp, lo, hi, 3, 10);
    ck_assert_ptr_null(sp.incremental);
    ck_assert(sp.refine == NULL);
    ck_assert_int_eq(swarmik_abc_init(&a1, &c, &sp, 5, NULL), SWARMIK_OK);
    ck_assert_ptr_null(a1.inc);
    c.incremental = 2;
    ck_assert_int_eq(swarmik_abc_config_check(&c, NULL), SWARMIK_EINVAL);
}
END_TEST

Suite *fastfk_suite(void)
{
    Suite *s = suite_create("fastfk");
    TCase *tc = tcase_create("fastfk");
    tcase_add_test(tc, sincos_fast_ulp_bound);
    tcase_add_test(tc, sincos_fast_outside_range_is_libm);
    tcase_add_test(tc, fast_fk_matches_reference);
    tcase_add_test(tc, general_twist_by_hand);
    tcase_add_test(tc, one_joint_move_is_bit_exact);
    tcase_add_loop_test(tc, incremental_cache_stays_exact, 0, 2);
    tcase_add_test(tc, abc_incremental_same_bits);
    tcase_add_test(tc, fast_objective_and_caller_objectives);
    tcase_add_test(tc, batch_fk_same_bits);
    tcase_add_test(tc, pso_batch_same_bits);
    tcase_add_test(tc, pcg32_fill_is_the_stream);
    tcase_add_test(tc, mod_fast_is_the_remainder);
    suite_add_tcase(s, tc);
    return s;
}
