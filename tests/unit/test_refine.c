/* test_refine.c - bounded Levenberg-Marquardt and the hybrid (swarm + refine) solver. */
#include <math.h>
#include <string.h>
#include "suites.h"

#ifdef SWARMIK_REAL_FLOAT
#define EXACT_TOL 2e-5  /* what float can resolve on a 1 m arm */
#else
#define EXACT_TOL 1e-9  /* the brief's target */
#endif

static void random_q(swarmik_rng *rng, const swarmik_robot *r, swarmik_real q[])
{
    int j;
    for (j = 0; j < r->n; j++)
        q[j] = swarmik_rng_range(rng, r->joint[j].qmin, r->joint[j].qmax);
}

/* Distance by the 4x4 frame products, a path independent of the one refine uses. */

/* From a nearby start (the last joint +-0.3 rad off) LM converges, to the error it reports. */
START_TEST(converges_from_near_start)
{
    swarmik_robot r;
    swarmik_rng rng;
    swarmik_refine_config c;
    swarmik_refine_result res;
    swarmik_real q0[7], q[7], t[3];
    int i, j, ok = 0;
    swarmik_robot_paper(&r);
    swarmik_refine_config_default(&c);
    swarmik_rng_seed(&rng, 21, 22);
    for (i = 0; i < 200; i++) {
        random_q(&rng, &r, q0);
        swarmik_fk_position(&r, q0, t);
        for (j = 0; j < 7; j++)
            q[j] = q0[j] + swarmik_rng_range(&rng, SWARMIK_R(-0.1), SWARMIK_R(0.1));
        ck_assert_int_eq(swarmik_refine(&r, t, q, &c, &res), SWARMIK_OK);
        ck_assert(swarmik_robot_within_limits(&r, q));
        ck_near(res.error, frame_error(&r, q, t), 8 * TOL_POS);
        ok += (double)res.error <= EXACT_TOL;
    }
    ck_assert_msg(ok >= 195, "only %d of 200 near starts converged", ok);
}
END_TEST

/* Wherever it starts, even outside the limits and for unreachable targets, q ends within limits
 * and the error never rises above the (clamped) start's. */
START_TEST(never_leaves_limits)
{
    swarmik_robot r;
    swarmik_rng rng;
    swarmik_refine_config c;
    swarmik_refine_result res;
    swarmik_real q[7], t[3], before;
    int i, j;
    swarmik_robot_paper(&r);
    swarmik_refine_config_default(&c);
    swarmik_rng_seed(&rng, 31, 32);
    for (i = 0; i < 300; i++) {
        for (j = 0; j < 3; j++)
            t[j] = swarmik_rng_range(&rng, SWARMIK_R(-2.5), SWARMIK_R(2.5)); /* many unreachable */
        for (j = 0; j < 7; j++) {
            swarmik_real lo = r.joint[j].qmin, hi = r.joint[j].qmax;
            int kind = (int)swarmik_rng_below(&rng, 4);
            q[j] = kind == 0 ? lo : kind == 1 ? hi : kind == 2 ? lo - SWARMIK_R(1)
                                                              : swarmik_rng_range(&rng, lo, hi);
        }
        {
            swarmik_real qc[7], p[3];
            for (j = 0; j < 7; j++)
                qc[j] = q[j] < r.joint[j].qmin ? r.joint[j].qmin : q[j];
            swarmik_fk_position(&r, qc, p);
            before = swarmik_distance(p, t);
        }
        ck_assert_int_eq(swarmik_refine(&r, t, q, &c, &res), SWARMIK_OK);
        ck_assert_msg(swarmik_robot_within_limits(&r, q), "left the limits on case %d", i);
        ck_assert((double)res.error <= (double)before * (1 + 1e-6) + 1e-12);
        ck_assert_int_le(res.iterations, c.max_iterations);
    }
}
END_TEST

/* A target at a joint limit: the solution needs a joint held at its bound. */
START_TEST(target_needing_a_limit)
{
    swarmik_robot r;
    swarmik_refine_config c;
    swarmik_refine_result res;
    swarmik_real q0[7] = {0}, q[7], t[3];
    int j;
    swarmik_robot_paper(&r);
    swarmik_refine_config_default(&c);
    for (j = 0; j < 7; j++)
        q0[j] = r.joint[j].qmax; /* every joint on its upper limit */
    swarmik_fk_position(&r, q0, t);
    for (j = 0; j < 7; j++)
        q[j] = r.joint[j].qmax - SWARMIK_R(0.05);
    ck_assert_int_eq(swarmik_refine(&r, t, q, &c, &res), SWARMIK_OK);
    ck_assert(swarmik_robot_within_limits(&r, q));
    ck_assert_msg((double)res.error <= EXACT_TOL, "error %g", (double)res.error);
}
END_TEST

START_TEST(already_solved_and_bad_input)
{
    swarmik_robot r;
    swarmik_refine_config c;
    swarmik_refine_result res;
    swarmik_real q[7] = {0, 0, 0, 0, 0, 0, 0}, t[3];
    swarmik_robot_paper(&r);
    swarmik_refine_config_default(&c);
    swarmik_fk_position(&r, q, t);
    ck_assert_int_eq(swarmik_refine(&r, t, q, &c, &res), SWARMIK_OK);
    ck_assert_int_eq(res.iterations, 0);
    ck_assert(res.converged);
    ck_assert_int_eq(swarmik_refine(NULL, t, q, &c, &res), SWARMIK_EINVAL);
    ck_assert_int_eq(swarmik_refine(&r, t, q, NULL, &res), SWARMIK_EINVAL);
    t[1] = (swarmik_real)NAN;
    ck_assert_int_eq(swarmik_refine(&r, t, q, &c, &res), SWARMIK_ENOTFINITE);
    t[1] = 0;
    q[2] = (swarmik_real)INFINITY;
    ck_assert_int_eq(swarmik_refine(&r, t, q, &c, &res), SWARMIK_ENOTFINITE);
    q[2] = 0;
    c.lambda0 = 0;
    ck_assert_int_eq(swarmik_refine(&r, t, q, &c, &res), SWARMIK_EINVAL);
}
END_TEST

static swarmik_hybrid h1, h2;

/* The combined mode reaches the tolerance on every sampled reachable target, within limits. */
/* The abandon hook: asked after accepted steps only, with the iterate; nonzero stops there. */
typedef struct abandon_probe {
    int calls, stop_at;
    swarmik_real last[7];
} abandon_probe;

static int abandon_at(void *ctx, const swarmik_real q[], int dim)
{
    abandon_probe *p = (abandon_probe *)ctx;
    int j;
    for (j = 0; j < dim && j < 7; j++)
        p->last[j] = q[j];
    return ++p->calls >= p->stop_at;
}

START_TEST(abandon_stops_where_asked)
{
    static swarmik_ik ik;
    static swarmik_problem prob;
    swarmik_robot r;
    swarmik_refine_config c;
    swarmik_refine_result res, full;
    swarmik_real q0[7], q[7], qf[7], t[3], quat[4] = {0, 0, 0, 1}, P[16];
    abandon_probe probe;
    int j, pose;
    swarmik_robot_paper(&r);
    for (j = 0; j < 7; j++)
        q0[j] = SWARMIK_R(0.3) * (swarmik_real)(j % 3) - SWARMIK_R(0.2);
    swarmik_fk_pose(&r, q0, P);
    t[0] = P[3], t[1] = P[7], t[2] = P[11];
    swarmik_transform_quat(P, quat);
    ck_assert_int_eq(swarmik_ik_init_pose(&ik, &r, t, quat, SWARMIK_R(0.2), &prob), SWARMIK_OK);
    for (pose = 0; pose < 2; pose++) {
        swarmik_refine_config_default(&c);
        for (j = 0; j < 7; j++)
            qf[j] = q[j] = q0[j] + SWARMIK_R(0.6);
        /* without the hook: converges in more than 2 accepted steps */
        ck_assert_int_eq(pose ? swarmik_refine_pose(&ik, qf, &c, &full)
                              : swarmik_refine(&r, t, qf, &c, &full), SWARMIK_OK);
        ck_assert(full.converged);
        ck_assert_int_gt(full.iterations, 2);
        probe.calls = 0, probe.stop_at = 2;
        c.abandon = abandon_at;
        c.abandon_ctx = &probe;
        ck_assert_int_eq(pose ? swarmik_refine_pose(&ik, q, &c, &res)
                              : swarmik_refine(&r, t, q, &c, &res), SWARMIK_OK);
        ck_assert_int_eq(probe.calls, 2);
        ck_assert(!res.converged);
        ck_assert_int_lt(res.iterations, full.iterations);
        for (j = 0; j < 7; j++) /* q is the iterate the hook saw last */
            ck_assert(q[j] == probe.last[j]);
    }
}
END_TEST

START_TEST(hybrid_solves_every_reachable_target)
{
    swarmik_robot r;
    swarmik_rng rng;
    swarmik_hybrid_config c;
    swarmik_real q[7], t[3];
    int i;
    swarmik_robot_paper(&r);
    swarmik_hybrid_config_default(&c);
    swarmik_rng_seed(&rng, 41, 42);
    for (i = 0; i < 200; i++) {
        random_q(&rng, &r, q);
        swarmik_fk_position(&r, q, t);
        ck_assert_int_eq(hybrid_solve(&h1, &c, &r, t, (uint64_t)i), SWARMIK_DONE);
        ck_assert_int_eq(h1.result.stop, SWARMIK_STOP_TOLERANCE);
        ck_assert(swarmik_robot_within_limits(&r, h1.result.x));
        ck_assert_msg((double)h1.result.f <= EXACT_TOL, "target %d: %g", i, (double)h1.result.f);
        ck_assert_msg(frame_error(&r, h1.result.x, t) <= EXACT_TOL + 8 * TOL_POS, "target %d", i);
    }
}
END_TEST

/* Random 6-joint arms with general twists, theta offsets and asymmetric limits: the
 * Jacobian and the limit handling are not tuned to the paper's arm. */
START_TEST(hybrid_on_random_arms)
{
    swarmik_rng rng;
    swarmik_hybrid_config c;
    int arm, i, j;
    swarmik_hybrid_config_default(&c);
    swarmik_rng_seed(&rng, 51, 52);
    for (arm = 0; arm < 6; arm++) {
        swarmik_dh t[6];
        swarmik_robot r;
        for (j = 0; j < 6; j++) {
            t[j].a = swarmik_rng_range(&rng, 0, SWARMIK_R(0.4));
            t[j].alpha = swarmik_rng_range(&rng, -3, 3);
            t[j].d = swarmik_rng_range(&rng, SWARMIK_R(-0.2), SWARMIK_R(0.3));
            t[j].theta_offset = swarmik_rng_range(&rng, -1, 1);
            t[j].qmin = swarmik_rng_range(&rng, -3, SWARMIK_R(-0.5));
            t[j].qmax = swarmik_rng_range(&rng, SWARMIK_R(0.5), 3);
        }
        ck_assert_int_eq(swarmik_robot_init(&r, 6, t), SWARMIK_OK);
        for (i = 0; i < 25; i++) {
            swarmik_real q[6], p[3];
            random_q(&rng, &r, q);
            swarmik_fk_position(&r, q, p);
            ck_assert_int_eq(hybrid_solve(&h1, &c, &r, p, (uint64_t)i), SWARMIK_DONE);
            ck_assert(swarmik_robot_within_limits(&r, h1.result.x));
            ck_assert_msg((double)h1.result.f <= EXACT_TOL, "arm %d target %d: %g", arm, i,
                          (double)h1.result.f);
            ck_assert(frame_error(&r, h1.result.x, p) <= EXACT_TOL + 8 * TOL_POS);
        }
    }
}
END_TEST

START_TEST(hybrid_deterministic_and_bounded)
{
    swarmik_robot r;
    swarmik_hybrid_config c;
    swarmik_real t[3] = {3, 3, 3}; /* out of reach: best effort, then the attempt budget */
    swarmik_robot_paper(&r);
    swarmik_hybrid_config_default(&c);
    c.max_attempts = 4;
    ck_assert_int_eq(hybrid_solve(&h1, &c, &r, t, 7), SWARMIK_DONE);
    ck_assert_int_eq(h1.result.stop, SWARMIK_STOP_ITERATIONS);
    ck_assert_int_eq(h1.result.iterations, 4);
    ck_assert(swarmik_robot_within_limits(&r, h1.result.x));
    ck_assert(h1.result.f > 1);
    paper_target(t);
    ck_assert_int_eq(hybrid_solve(&h1, &c, &r, t, 7), SWARMIK_DONE);
    ck_assert_int_eq(hybrid_solve(&h2, &c, &r, t, 7), SWARMIK_DONE);
    ck_assert(h1.result.f == h2.result.f);
    ck_assert(memcmp(h1.result.x, h2.result.x, sizeof h1.result.x) == 0);
    c.max_attempts = 0;
    ck_assert_int_eq(hybrid_solve(&h1, &c, &r, t, 7), SWARMIK_EINVAL);
}
END_TEST

Suite *refine_suite(void)
{
    Suite *s = suite_create("refine");
    TCase *tc = tcase_create("refine");
    tcase_add_test(tc, converges_from_near_start);
    tcase_add_test(tc, never_leaves_limits);
    tcase_add_test(tc, target_needing_a_limit);
    tcase_add_test(tc, already_solved_and_bad_input);
    tcase_add_test(tc, abandon_stops_where_asked);
    tcase_add_test(tc, hybrid_solves_every_reachable_target);
    tcase_add_test(tc, hybrid_on_random_arms);
    tcase_add_test(tc, hybrid_deterministic_and_bounded);
    suite_add_tcase(s, tc);
    return s;
}
