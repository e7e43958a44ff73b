/* test_solver.c - the one solver interface (solver.h), the hybrid's steps, config faults, verdicts. */
#include <math.h>
#include <string.h>
#include "suites.h"

#ifdef SWARMIK_REAL_FLOAT
#define EXACT_TOL 2e-5 /* what float can resolve on a 1 m arm */
#else
#define EXACT_TOL 1e-9
#endif


static swarmik_solver s1;
static swarmik_abc abc;
static swarmik_pso pso;
static swarmik_hybrid hyb;

static void paper_problem(swarmik_robot *r, swarmik_ik *ik, swarmik_problem *p, swarmik_real target[3])
{
    swarmik_robot_paper(r);
    paper_target(target);
    ck_assert_int_eq(swarmik_ik_init(ik, r, target, p), SWARMIK_OK);
}

static void same_result(const swarmik_result *a, const swarmik_result *b)
{
    ck_assert(a->f == b->f);
    ck_assert(memcmp(a->x, b->x, sizeof a->x) == 0);
    ck_assert_int_eq(a->iterations, b->iterations);
    ck_assert_int_eq(a->best_iteration, b->best_iteration);
    ck_assert_int_eq(a->evaluations, b->evaluations);
    ck_assert_int_eq(a->stop, b->stop);
}

/* Through the interface, each kind gives the bits of its own solver called directly. */
START_TEST(interface_same_bits_as_direct)
{
    swarmik_robot r;
    swarmik_ik ik;
    swarmik_problem p;
    swarmik_real t[3];
    swarmik_solver_config c;
    swarmik_solver_kind kind = (swarmik_solver_kind)_i;
    paper_problem(&r, &ik, &p, t);
    swarmik_solver_config_default(&c, kind);
    ck_assert_int_eq(c.kind, kind);
    if (kind == SWARMIK_SOLVER_PSO)
        c.u.pso.max_iterations = 40;
    else if (kind != SWARMIK_SOLVER_HYBRID)
        c.u.abc.max_cycles = 40;
    ck_assert_int_eq(swarmik_solver_init(&s1, &c, &p, 77, NULL), SWARMIK_OK);
    ck_assert_int_eq(swarmik_solver_run(&s1), SWARMIK_DONE);
    ck_assert_int_eq(swarmik_solver_step(&s1), SWARMIK_DONE); /* done stays done */
    switch (kind) {
    case SWARMIK_SOLVER_PSO:
        ck_assert_int_eq(swarmik_pso_init(&pso, &c.u.pso, &p, 77, NULL), SWARMIK_OK);
        swarmik_pso_run(&pso);
        same_result(swarmik_solver_result(&s1), &pso.result);
        break;
    case SWARMIK_SOLVER_HYBRID:
        ck_assert_int_eq(swarmik_hybrid_init(&hyb, &c.u.hybrid, &p, 77, NULL), SWARMIK_OK);
        swarmik_hybrid_run(&hyb);
        same_result(swarmik_solver_result(&s1), &hyb.result);
        ck_assert_int_eq(hyb.result.stop, SWARMIK_STOP_TOLERANCE);
        break;
    default:
        ck_assert_int_eq(c.u.abc.variant,
                         kind == SWARMIK_SOLVER_GABC ? SWARMIK_ABC_GBEST : SWARMIK_ABC_STANDARD);
        ck_assert_int_eq(swarmik_abc_init(&abc, &c.u.abc, &p, 77, NULL), SWARMIK_OK);
        swarmik_abc_run(&abc);
        same_result(swarmik_solver_result(&s1), &abc.result);
        break;
    }
}
END_TEST

static int traced;
static long traced_iteration;
static int count_trace(void *ctx, const swarmik_result *r)
{
    (void)ctx;
    traced++;
    traced_iteration = r->iterations;
    return 0;
}

/* The hybrid steps: nothing at init, one attempt per step, each bounded, traced once. */
START_TEST(hybrid_one_attempt_per_step)
{
    swarmik_robot r;
    swarmik_ik ik;
    swarmik_problem p;
    swarmik_hybrid_config c;
    swarmik_hooks hooks = {NULL, NULL, count_trace, NULL};
    swarmik_real far[3] = {3, 3, 3};
    long k, before, bound;
    swarmik_status st;
    swarmik_robot_paper(&r);
    ck_assert_int_eq(swarmik_ik_init(&ik, &r, far, &p), SWARMIK_OK);
    swarmik_hybrid_config_default(&c);
    c.max_attempts = 5;
    /* hybrid.h: (colony/2 + colony/2 + 1) * (cycles + 1) objective calls + LM iterations + 2 */
    bound = (c.swarm.colony + 1) * (c.swarm.max_cycles + 1) + c.refine.max_iterations + 2;
    traced = 0;
    ck_assert_int_eq(swarmik_hybrid_init(&hyb, &c, &p, 3, &hooks), SWARMIK_OK);
    ck_assert_int_eq(hyb.result.iterations, 0);
    ck_assert_int_eq(hyb.result.evaluations, 0);
    ck_assert_int_eq(hyb.result.stop, SWARMIK_STOP_NONE);
    for (k = 1; k <= 5; k++) {
        before = hyb.result.evaluations;
        st = swarmik_hybrid_step(&hyb);
        ck_assert_int_eq(st, k < 5 ? SWARMIK_OK : SWARMIK_DONE);
        ck_assert_int_eq(hyb.result.iterations, k);
        ck_assert_int_eq(traced, k);
        ck_assert_int_eq(traced_iteration, k);
        ck_assert(hyb.result.evaluations > before && hyb.result.evaluations - before <= bound);
        ck_assert(swarmik_robot_within_limits(&r, hyb.result.x));
    }
    ck_assert_int_eq(hyb.result.stop, SWARMIK_STOP_ITERATIONS);
    ck_assert(hyb.result.f > 1); /* 3,3,3 is out of reach */
    ck_assert_int_eq(swarmik_hybrid_step(&hyb), SWARMIK_DONE);
    ck_assert_int_eq(hyb.result.iterations, 5);
    /* a problem without a refine hook cannot be hybrid-solved */
    p.refine = NULL;
    ck_assert_int_eq(swarmik_hybrid_init(&hyb, &c, &p, 3, NULL), SWARMIK_EINVAL);
}
END_TEST

static void expect_fault(const swarmik_solver_config *c, swarmik_status st, const char *field)
{
    swarmik_config_fault f = {NULL, NULL};
    ck_assert_int_eq(swarmik_solver_config_check(c, &f), st);
    ck_assert_str_eq(f.field, field);
    ck_assert_ptr_nonnull(f.rule);
}

/* The checks say which field is wrong; the colony rule is ABC's, also inside the hybrid. */
START_TEST(config_check_names_the_field)
{
    swarmik_solver_config c;
    swarmik_config_fault f = {NULL, NULL};
    swarmik_solver_kind k;
    swarmik_solver_config_default(&c, SWARMIK_SOLVER_ABC);
    ck_assert_int_eq(swarmik_solver_config_check(&c, &f), SWARMIK_OK);
    c.u.abc.colony = 11;
    expect_fault(&c, SWARMIK_EINVAL, "colony");
    ck_assert_int_eq(swarmik_solver_config_check(&c, &f), SWARMIK_EINVAL);
    ck_assert(strstr(f.rule, "even") != NULL);
    c.u.abc.colony = SWARMIK_MAX_POP + 2;
    expect_fault(&c, SWARMIK_ETOOBIG, "colony");
    swarmik_solver_config_default(&c, SWARMIK_SOLVER_GABC);
    c.u.abc.variant = SWARMIK_ABC_STANDARD;
    expect_fault(&c, SWARMIK_EINVAL, "variant");
    swarmik_solver_config_default(&c, SWARMIK_SOLVER_PSO);
    c.u.pso.max_iterations = SWARMIK_MAX_ITERATIONS + 1;
    expect_fault(&c, SWARMIK_ETOOBIG, "max_iterations");
    swarmik_solver_config_default(&c, SWARMIK_SOLVER_PSO);
    c.u.pso.vmax_frac = 0;
    expect_fault(&c, SWARMIK_EINVAL, "vmax_frac");
    swarmik_solver_config_default(&c, SWARMIK_SOLVER_HYBRID);
    c.u.hybrid.swarm.colony = 5;
    expect_fault(&c, SWARMIK_EINVAL, "swarm.colony");
    swarmik_solver_config_default(&c, SWARMIK_SOLVER_HYBRID);
    c.u.hybrid.max_attempts = 0;
    expect_fault(&c, SWARMIK_EINVAL, "max_attempts");
    swarmik_solver_config_default(&c, SWARMIK_SOLVER_ABC);
    c.refine = 1;
    c.refine_cfg.lambda0 = 0;
    expect_fault(&c, SWARMIK_EINVAL, "refine_cfg");
    c.refine_cfg.lambda0 = SWARMIK_R(1e-3);
    c.kind = (swarmik_solver_kind)7;
    expect_fault(&c, SWARMIK_EINVAL, "kind");
    ck_assert_int_eq(swarmik_solver_config_check(NULL, &f), SWARMIK_EINVAL);
    ck_assert_ptr_null(f.field);
    /* names: a round trip through the table, and an unknown name */
    for (k = SWARMIK_SOLVER_ABC; (int)k < SWARMIK_SOLVER_KINDS; k = (swarmik_solver_kind)(k + 1)) {
        swarmik_solver_kind back = SWARMIK_SOLVER_ABC;
        ck_assert_int_eq(swarmik_solver_find(swarmik_solver_name(k), &back), SWARMIK_OK);
        ck_assert_int_eq(back, k);
        ck_assert_ptr_nonnull(swarmik_solver_summary(k));
    }
    ck_assert_str_eq(swarmik_solver_name(SWARMIK_SOLVER_HYBRID), "hybrid");
    ck_assert_int_eq(swarmik_solver_find("ga", &k), SWARMIK_EINVAL);
    ck_assert_int_eq(swarmik_solver_find("abcd", &k), SWARMIK_EINVAL);
    ck_assert_ptr_null(swarmik_solver_name((swarmik_solver_kind)9));
}
END_TEST

/* The final refinement is part of the solve: never worse, its work counted. */
START_TEST(refine_option_counts_its_work)
{
    swarmik_robot r;
    swarmik_ik ik;
    swarmik_problem p, sp;
    swarmik_real t[3], lo[3], hi[3];
    swarmik_solver_config c;
    const swarmik_result *res;
    paper_problem(&r, &ik, &p, t);
    swarmik_solver_config_default(&c, SWARMIK_SOLVER_ABC);
    c.u.abc.max_cycles = 30;
    ck_assert_int_eq(swarmik_abc_init(&abc, &c.u.abc, &p, 5, NULL), SWARMIK_OK);
    swarmik_abc_run(&abc);
    c.refine = 1;
    ck_assert_int_eq(swarmik_solver_init(&s1, &c, &p, 5, NULL), SWARMIK_OK);
    ck_assert_int_eq(swarmik_solver_run(&s1), SWARMIK_DONE);
    res = swarmik_solver_result(&s1);
    ck_assert(res->f <= abc.result.f);
    ck_assert(res->f <= EXACT_TOL);
    ck_assert(res->evaluations > abc.result.evaluations);
    ck_assert(res->evaluations <= abc.result.evaluations + c.refine_cfg.max_iterations + 2);
    ck_assert_int_eq(res->iterations, abc.result.iterations);
    ck_assert(swarmik_robot_within_limits(&r, res->x));
    ck_near(res->f, frame_error(&r, res->x, t), EXACT_TOL);
    /* a problem without a refine hook: refine is refused at init */
    sphere_problem(&sp, lo, hi, 3, 5);
    ck_assert_int_eq(swarmik_solver_init(&s1, &c, &sp, 5, NULL), SWARMIK_EINVAL);
    ck_assert_int_eq(swarmik_solver_step(&s1), SWARMIK_EINVAL);
    c.refine = 0;
    ck_assert_int_eq(swarmik_solver_init(&s1, &c, &sp, 5, NULL), SWARMIK_OK);
}
END_TEST

/* The verdict: the reach of Table 1 from (0,0,0.5), worked by hand, and the tolerance. */
START_TEST(verdict_and_reach)
{
    swarmik_robot r;
    swarmik_ik ik;
    swarmik_problem p;
    swarmik_real c[3], radius, t[3];
    /* 0 + 0.2 + 0.25 + 0.3 + 0.2 + 0.2 + sqrt(0.1^2 + 0.05^2) */
    double want = 1.15 + sqrt(0.0125);
    swarmik_robot_paper(&r);
    swarmik_robot_reach(&r, c, &radius);
    ck_assert(c[0] == 0 && c[1] == 0);
    ck_near(c[2], 0.5, TOL_POS);
    ck_assert((double)radius >= want * (1 - 4 * (double)SWARMIK_REAL_EPSILON));
    ck_assert((double)radius <= want * (1 + 16 * (double)SWARMIK_REAL_EPSILON));
    t[0] = SWARMIK_R(1.27), t[1] = 0, t[2] = SWARMIK_R(0.5);
    ck_assert_int_eq(swarmik_ik_init(&ik, &r, t, &p), SWARMIK_OK);
    ck_assert_int_eq(swarmik_ik_judge(&ik, 0, 0), SWARMIK_IK_UNREACHABLE);
    t[0] = SWARMIK_R(1.25);
    ck_assert_int_eq(swarmik_ik_init(&ik, &r, t, &p), SWARMIK_OK);
    ck_assert_int_eq(swarmik_ik_judge(&ik, SWARMIK_R(1e-3), 0), SWARMIK_IK_OK);
    ck_assert_int_eq(swarmik_ik_judge(&ik, SWARMIK_R(1e-3), SWARMIK_R(1e-4)), SWARMIK_IK_NOT_CONVERGED);
    ck_assert_int_eq(swarmik_ik_judge(&ik, SWARMIK_R(1e-5), SWARMIK_R(1e-4)), SWARMIK_IK_OK);
    ck_assert_str_eq(swarmik_ik_verdict_name(SWARMIK_IK_OK), "ok");
    ck_assert_str_eq(swarmik_ik_verdict_name(SWARMIK_IK_NOT_CONVERGED), "not_converged");
    ck_assert_str_eq(swarmik_ik_verdict_name(SWARMIK_IK_UNREACHABLE), "unreachable");
}
END_TEST

Suite *solver_suite(void)
{
    Suite *s = suite_create("solver");
    TCase *tc = tcase_create("solver");
    tcase_add_loop_test(tc, interface_same_bits_as_direct, 0, SWARMIK_SOLVER_KINDS);
    tcase_add_test(tc, hybrid_one_attempt_per_step);
    tcase_add_test(tc, config_check_names_the_field);
    tcase_add_test(tc, refine_option_counts_its_work);
    tcase_add_test(tc, verdict_and_reach);
    suite_add_tcase(s, tc);
    return s;
}
