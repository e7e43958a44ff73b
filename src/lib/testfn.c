/* testfn.c - the benchmark functions of Karaboga & Akay (2009), minimum 0. */
#include <stddef.h>
#include "swarmik/testfn.h"
#include "rmath.h"

swarmik_real swarmik_sphere(void *ctx, const swarmik_real x[], int dim)
{
    swarmik_real s = 0;
    int i;
    (void)ctx;
    for (i = 0; i < dim; i++)
        s += x[i] * x[i];
    return s;
}

swarmik_real swarmik_rosenbrock(void *ctx, const swarmik_real x[], int dim)
{
    swarmik_real s = 0;
    int i;
    (void)ctx;
    for (i = 0; i + 1 < dim; i++) {
        swarmik_real a = x[i + 1] - x[i] * x[i], b = x[i] - SWARMIK_R(1);
        s += SWARMIK_R(100) * a * a + b * b;
    }
    return s;
}

swarmik_real swarmik_rastrigin(void *ctx, const swarmik_real x[], int dim)
{
    swarmik_real s = 0;
    int i;
    (void)ctx;
    for (i = 0; i < dim; i++)
        s += x[i] * x[i] - SWARMIK_R(10) * r_cos(SWARMIK_R(2) * R_PI * x[i]) + SWARMIK_R(10);
    return s;
}

swarmik_real swarmik_griewank(void *ctx, const swarmik_real x[], int dim)
{
    swarmik_real s = 0, p = 1;
    int i;
    (void)ctx;
    for (i = 0; i < dim; i++) {
        s += x[i] * x[i];
        p *= r_cos(x[i] / r_sqrt((swarmik_real)(i + 1)));
    }
    return s / SWARMIK_R(4000) - p + SWARMIK_R(1);
}

swarmik_real swarmik_ackley(void *ctx, const swarmik_real x[], int dim)
{
    swarmik_real s2 = 0, sc = 0, n = (swarmik_real)dim, f;
    int i;
    (void)ctx;
    for (i = 0; i < dim; i++) {
        s2 += x[i] * x[i];
        sc += r_cos(SWARMIK_R(2) * R_PI * x[i]);
    }
    f = SWARMIK_R(20) + r_exp(SWARMIK_R(1)) - SWARMIK_R(20) * r_exp(SWARMIK_R(-0.2) * r_sqrt(s2 / n)) -
        r_exp(sc / n);
    /* Rounding can leave -4e-16 at the optimum; the minimum is 0. */
    return f < 0 ? SWARMIK_R(0) : f;
}

swarmik_real swarmik_testfn_bound(swarmik_objective_fn fn)
{
    if (fn == swarmik_sphere) return SWARMIK_R(100);
    if (fn == swarmik_rosenbrock) return SWARMIK_R(30);
    if (fn == swarmik_rastrigin) return SWARMIK_R(5.12);
    if (fn == swarmik_griewank) return SWARMIK_R(600);
    if (fn == swarmik_ackley) return SWARMIK_R(32);
    return 0;
}
