/*
 * swarmik/testfn.h - standard benchmark functions for validating solvers.
 *
 * Each has the swarmik_objective_fn signature (ctx unused, may be NULL), a
 * global minimum of 0, and the usual domain given by swarmik_testfn_bound.
 */
#ifndef SWARMIK_TESTFN_H
#define SWARMIK_TESTFN_H

#include "swarmik/problem.h"

#ifdef __cplusplus
extern "C" {
#endif

swarmik_real swarmik_sphere(void *ctx, const swarmik_real x[], int dim);     /* [-100,100] */
swarmik_real swarmik_rosenbrock(void *ctx, const swarmik_real x[], int dim); /* [-30,30] */
swarmik_real swarmik_rastrigin(void *ctx, const swarmik_real x[], int dim);  /* [-5.12,5.12] */
swarmik_real swarmik_griewank(void *ctx, const swarmik_real x[], int dim);   /* [-600,600] */
swarmik_real swarmik_ackley(void *ctx, const swarmik_real x[], int dim);     /* [-32,32] */

/* The half-width of the usual symmetric domain of fn, or 0 for another function. */
swarmik_real swarmik_testfn_bound(swarmik_objective_fn fn);

#ifdef __cplusplus
}
#endif

#endif /* SWARMIK_TESTFN_H */
