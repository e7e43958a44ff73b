/*
 * bench_targets.c - the sampled targets and their files, for the benchmarks
 * (bench_targets.h).
 */
#define _POSIX_C_SOURCE 200809L
#include "bench_targets.h"
#include <time.h>

double bench_now_s(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

int bench_cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

void bench_rng_seed(swarmik_rng *rng, uint64_t seed)
{
    swarmik_rng_seed(rng, seed, 0x5851f42d4c957f2dULL);
}

void bench_draw(swarmik_rng *rng, const swarmik_robot *robot, bench_target *t)
{
    int j;
    for (j = 0; j < robot->n; j++)
        t->q[j] = swarmik_rng_range(rng, robot->joint[j].qmin, robot->joint[j].qmax);
}

void bench_pose(const swarmik_robot *robot, bench_target *t)
{
    swarmik_real P[16];
    swarmik_fk_pose(robot, t->q, P);
    t->p[0] = P[3], t->p[1] = P[7], t->p[2] = P[11];
    swarmik_transform_quat(P, t->quat);
}

int bench_open(const char *prog, const char *out_path, FILE **out, const char *targets_path, FILE **tout)
{
    *out = *tout = NULL;
    if (out_path != NULL && (*out = fopen(out_path, "w")) == NULL) {
        fprintf(stderr, "%s: cannot write %s\n", prog, out_path);
        return 73;
    }
    if (targets_path != NULL && (*tout = fopen(targets_path, "w")) == NULL) {
        fprintf(stderr, "%s: cannot write %s\n", prog, targets_path);
        return 73;
    }
    return 0;
}

void bench_targets_header(FILE *tout, int joints)
{
    int j;
    fprintf(tout, "id,x,y,z,qx,qy,qz,qw");
    for (j = 0; j < joints; j++)
        fprintf(tout, ",q%d", j + 1);
    fprintf(tout, "\n");
}

void bench_targets_row(FILE *tout, int id, const bench_target *t, int joints)
{
    int j;
    fprintf(tout, "%d", id);
    for (j = 0; j < 3; j++)
        fprintf(tout, ",%.17g", (double)t->p[j]);
    for (j = 0; j < 4; j++)
        fprintf(tout, ",%.17g", (double)t->quat[j]);
    for (j = 0; j < joints; j++)
        fprintf(tout, ",%.17g", (double)t->q[j]);
    fprintf(tout, "\n");
}
