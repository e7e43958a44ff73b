/* fixtures.c - helpers shared by the solver suites. */
#include <math.h>
#include "suites.h"

void paper_target(swarmik_real target[3])
{
    target[0] = SWARMIK_R(-0.24748737341529142);
    target[1] = SWARMIK_R(1.009619407771256);
    target[2] = SWARMIK_R(0.5);
}

int inside_box(const swarmik_problem *p, const swarmik_real x[])
{
    int j;
    for (j = 0; j < p->dim; j++)
        if (!(x[j] >= p->lo[j] && x[j] <= p->hi[j]))
            return 0;
    return 1;
}

void sphere_problem(swarmik_problem *p, swarmik_real lo[], swarmik_real hi[], int dim,
                    swarmik_real bound)
{
    int j;
    for (j = 0; j < dim; j++) {
        lo[j] = -bound;
        hi[j] = bound;
    }
    swarmik_problem_init(p, swarmik_sphere, NULL, dim, lo, hi);
}

double fake_clock(void *ctx)
{
    double *t = (double *)ctx;
    *t += 0.001;
    return *t;
}

int trace_check(void *ctx, const swarmik_result *sofar)
{
    struct trace_log *log = (struct trace_log *)ctx;
    if (sofar->iterations != log->last_iteration + 1 || (double)sofar->f > log->last_f)
        log->monotone = 0;
    log->calls++;
    log->last_iteration = sofar->iterations;
    log->last_f = (double)sofar->f;
    return log->stop_after > 0 && sofar->iterations >= log->stop_after;
}

swarmik_status hybrid_solve(swarmik_hybrid *h, const swarmik_hybrid_config *c, const swarmik_robot *r,
                            const swarmik_real target[3], uint64_t seed)
{
    /* The problem outlives the solve: h keeps it by pointer until the next call. */
    static swarmik_ik ik;
    static swarmik_problem p;
    swarmik_status st = swarmik_ik_init(&ik, r, target, &p);
    if (st != SWARMIK_OK)
        return st;
    st = swarmik_hybrid_init(h, c, &p, seed, NULL);
    if (st != SWARMIK_OK)
        return st;
    return swarmik_hybrid_run(h);
}

double frame_error(const swarmik_robot *r, const swarmik_real q[], const swarmik_real t[3])
{
    swarmik_real o[SWARMIK_MAX_JOINTS + 1][3];
    double dx, dy, dz;
    swarmik_fk_frames(r, q, o);
    dx = (double)o[r->n][0] - (double)t[0];
    dy = (double)o[r->n][1] - (double)t[1];
    dz = (double)o[r->n][2] - (double)t[2];
    return sqrt(dx * dx + dy * dy + dz * dz);
}
