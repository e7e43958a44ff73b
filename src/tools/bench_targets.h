/*
 * bench_targets.h - what the benchmarks of sampled targets share (keepout_bench.c,
 * solutions_bench.c): the clock, the joint samples and their FK as 6-D targets, the
 * output files and the targets file's rows.
 */
#ifndef SWARMIK_BENCH_TARGETS_H
#define SWARMIK_BENCH_TARGETS_H

#include <stdio.h>
#include "swarmik.h"

/* A target: the joint sample q and its FK, position p and quaternion quat. */
typedef struct bench_target {
    swarmik_real q[SWARMIK_MAX_JOINTS];
    swarmik_real p[3], quat[4];
} bench_target;

/* The monotonic clock in seconds. */
double bench_now_s(void);
/* qsort's comparison of doubles, ascending. */
int bench_cmp_double(const void *a, const void *b);
/* The sample stream of seed (the same stream in every benchmark). */
void bench_rng_seed(swarmik_rng *rng, uint64_t seed);
/* t->q uniform within the robot's limits, from rng. */
void bench_draw(swarmik_rng *rng, const swarmik_robot *robot, bench_target *t);
/* t->p and t->quat: the FK of t->q. */
void bench_pose(const swarmik_robot *robot, bench_target *t);
/* Opens out_path into *out and targets_path into *tout (a NULL path: a NULL file): 0,
 * or 73 after a message naming the file that cannot be written (prog: the tool's name). */
int bench_open(const char *prog, const char *out_path, FILE **out, const char *targets_path, FILE **tout);
/* The targets file's header id,x,y,z,qx,qy,qz,qw, then q1..qJ for joints J > 0. */
void bench_targets_header(FILE *tout, int joints);
/* Target t's row as id,x,y,z,qx,qy,qz,qw[,q1..qJ] (%.17g; J = joints). */
void bench_targets_row(FILE *tout, int id, const bench_target *t, int joints);

#endif
