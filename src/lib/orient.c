/* orient.c - the Fibonacci sphere of tool directions and their rolls (orient.h). */
#include <stddef.h>
#include <stdint.h>
#include "swarmik/orient.h"
#include "rmath.h"

/*
 * 2 - phi = 0.38196601125... (phi the golden ratio) in 64-bit fixed point,
 * rounded to nearest: the golden angle is 2 pi times it.  The azimuth of
 * direction i is 2 pi frac(i (2 - phi)); the fraction is taken in integer
 * arithmetic (wrapping mod 2^64), so it keeps its precision for every i
 * instead of losing the bits a large i * 2.39996 would in a real.
 */
#define GOLDEN_FRACTION 0x61c8864680b583eaULL

/* frac(i (2 - phi)) in [0, 1), to the precision of a real. */
static swarmik_real golden_turns(long i)
{
    uint64_t f = (uint64_t)i * GOLDEN_FRACTION;
#ifdef SWARMIK_REAL_FLOAT
    return (swarmik_real)(f >> 40) * SWARMIK_R(5.9604644775390625e-08); /* 2^-24 */
#else
    return (swarmik_real)(f >> 11) * SWARMIK_R(1.1102230246251565e-16); /* 2^-53 */
#endif
}

/*
 * Direction i of n and 1 + its z: from whole numbers, z = (n - 2i - 1) / n,
 * 1 + z = (2n - 2i - 1) / n and 1 - z^2 = (2i + 1)(2n - 2i - 1) / n^2, so
 * that neither the poles' radius nor 1 + z (the arc's cosine) cancels.
 */
static swarmik_real fibonacci_point(long i, long n, swarmik_real d[3])
{
    swarmik_real fn = (swarmik_real)n, below = (swarmik_real)(2 * i + 1);
    swarmik_real above = (swarmik_real)(2 * (n - i) - 1);
    swarmik_real r = r_sqrt(below * above) / fn, a = 2 * R_PI * golden_turns(i);
    d[0] = r * r_cos(a);
    d[1] = r * r_sin(a);
    d[2] = (swarmik_real)(n - 2 * i - 1) / fn;
    return above / fn;
}

swarmik_status swarmik_sphere_direction(long i, long n, swarmik_real d[3])
{
    if (d == NULL || n < 1 || n > SWARMIK_MAX_ORIENTATIONS || i < 0 || i >= n)
        return SWARMIK_EINVAL;
    (void)fibonacci_point(i, n, d);
    return SWARMIK_OK;
}

swarmik_status swarmik_orientation(long k, long n, long rolls, swarmik_real q[4])
{
    swarmik_real d[3], a[4], s, c, half, w, up;
    long i, r;
    if (q == NULL || n < 1 || rolls < 1 || n > SWARMIK_MAX_ORIENTATIONS ||
        rolls > SWARMIK_MAX_ORIENTATIONS / n || k < 0 || k >= n * rolls)
        return SWARMIK_EINVAL;
    i = k / rolls;
    r = k % rolls;
    up = fibonacci_point(i, n, d);
    /* The shortest arc from z to d: axis z x d = (-dy, dx, 0), cos(angle/2)
     * proportional to up = 1 + dz; |(-dy, dx, 0, up)|^2 = 2 up.  A Fibonacci
     * direction has up >= 1/n > 0: never the antipode of z. */
    s = r_sqrt(2 * up);
    a[0] = -d[1] / s;
    a[1] = d[0] / s;
    a[2] = 0;
    a[3] = up / s;
    /* then the roll about z first: q = a (x) (0, 0, sin h, cos h), h = pi r / rolls */
    half = R_PI * (swarmik_real)r / (swarmik_real)rolls;
    s = r_sin(half);
    c = r_cos(half);
    w = a[3] * c;
    q[0] = c * a[0] + s * a[1];
    q[1] = c * a[1] - s * a[0];
    q[2] = a[3] * s;
    q[3] = w;
    if (w < 0) {
        for (i = 0; i < 4; i++)
            q[i] = -q[i];
    }
    return SWARMIK_OK;
}
