/* suites.h - one Check suite per library module. */
#ifndef SWARMIK_TEST_SUITES_H
#define SWARMIK_TEST_SUITES_H

#include <check.h>
#include "swarmik.h"

Suite *rng_suite(void);
Suite *robot_suite(void);
Suite *kinematics_suite(void);
Suite *problem_suite(void);
Suite *testfn_suite(void);
Suite *abc_suite(void);
Suite *pso_suite(void);
Suite *fastfk_suite(void);
Suite *refine_suite(void);
Suite *precision_suite(void);
Suite *model_suite(void);
Suite *solver_suite(void);
Suite *pose_suite(void);
Suite *paths_suite(void);
Suite *solutions_suite(void);
Suite *session_suite(void);
Suite *orient_suite(void);
Suite *collision_suite(void);
Suite *nullspace_suite(void);
Suite *selfmotion_suite(void);
Suite *keepout_suite(void);
Suite *lookahead_suite(void);

/* Comparison slack for the build's precision: tight in double, loose in float. */
#ifdef SWARMIK_REAL_FLOAT
#define TOL_POS 2e-6
#else
#define TOL_POS 1e-12
#endif

#define ck_near(a, b, tol) ck_assert_msg(fabs((double)(a) - (double)(b)) <= (tol), \
    "%s = %.17g, expected %.17g (tol %g)", #a, (double)(a), (double)(b), (double)(tol))



/* fixtures.c: shared by the solver suites. */
void paper_target(swarmik_real target[3]);            /* FK of 45,0,45,0,45,0,0 deg */
int inside_box(const swarmik_problem *p, const swarmik_real x[]);
/* The end point's distance from t by fk_frames (a path apart from the solvers' FK), in double. */
double frame_error(const swarmik_robot *r, const swarmik_real q[], const swarmik_real t[3]);
/* IK of target by the hybrid in one call: ik_init, hybrid_init, hybrid_run. */
swarmik_status hybrid_solve(swarmik_hybrid *h, const swarmik_hybrid_config *c, const swarmik_robot *r,
                            const swarmik_real target[3], uint64_t seed);
void sphere_problem(swarmik_problem *p, swarmik_real lo[], swarmik_real hi[], int dim,
                    swarmik_real bound);
double fake_clock(void *ctx);  /* ctx: double*, advances 1 ms per read */

/* A trace hook that checks the result stays sane; ctx: struct trace_log. */
struct trace_log {
    long calls;
    long last_iteration;
    double last_f;
    long stop_after;  /* ask to stop at this iteration (0: never) */
    int monotone;     /* 1 while best f never rose and iterations rose by one */
};
int trace_check(void *ctx, const swarmik_result *sofar);
#endif
