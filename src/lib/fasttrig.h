/*
 * fasttrig.h - a fast sine and cosine over the joint range (private to the
 * library: the IK objective's fast path and swarmik_fk_position_fast).
 *
 * Error bound, checked by tests/unit/test_fastfk.c against libm over
 * |x| <= 4 pi, at multiples of pi/2 and at random points in [-100, 100]:
 *   |fast - libm| <= SWARMIK_FAST_TRIG_ULP * SWARMIK_REAL_EPSILON * max(|libm|, 2^-10)
 * (about 2 ulp; the 2^-10 floor judges values near a zero of sin or cos by
 * absolute error).  Measured worst: 1.27 (double), 1.40 (float).
 */
#ifndef SWARMIK_FASTTRIG_H
#define SWARMIK_FASTTRIG_H

#include "rmath.h"

#define SWARMIK_FAST_TRIG_ULP 2

/*
 * Fast sine and cosine together, by a table: x = k pi/32 + r with |r| <=
 * pi/64 (Cody-Waite reduction in three parts, exact products for the
 * range below), sin and cos of k pi/32 from a 64-entry table (correctly
 * rounded, made with mpmath), and short Taylor polynomials in r:
 *   sin x = S + (S (cos r - 1) + C sin r),  cos x = C + (C (cos r - 1) - S sin r).
 * No data-dependent branches: swarm angles are random, so a branch on the
 * quadrant would mispredict; k is rounded with the 1.5 * 2^52 shifter
 * (IEEE round-to-nearest; not valid under -ffast-math).  Outside
 * +-FT_RANGE, and for NaN or infinity, libm.  tests/unit/test_fastfk.c
 * measures the error against libm (the bound: SWARMIK_FAST_TRIG_ULP below).
 */
extern const swarmik_real swarmik_ft_table[64][2]; /* sin, cos of k pi/32 (fasttrig.c) */
#ifdef SWARMIK_REAL_FLOAT
#define FT_RANGE SWARMIK_R(4096)
#define FT_SHIFTER SWARMIK_R(12582912.0)      /* 1.5 * 2^23 */
#define FT_P1 SWARMIK_R(0.09814453125)        /* pi/32 in 8 + 24 + 24 bits (Cephes' DP1..3 / 8) */
#define FT_P2 SWARMIK_R(3.0234456062316894531e-05)
#define FT_P3 SWARMIK_R(4.7186187218074263e-09)
static inline swarmik_real poly_sin(swarmik_real r, swarmik_real z)
{
    return r + r * z * (SWARMIK_R(-1.0 / 6.0) + z * SWARMIK_R(1.0 / 120.0));
}
static inline swarmik_real poly_cos_m1(swarmik_real z)
{
    return z * (SWARMIK_R(-0.5) + z * SWARMIK_R(1.0 / 24.0));
}
#else
#define FT_RANGE 65536.0
#define FT_SHIFTER 6755399441055744.0          /* 1.5 * 2^52 */
#define FT_P1 (1.57079632673412561417e+00 / 16) /* pi/32 in 33 + 33 + 53 bits (fdlibm's pio2 / 16) */
#define FT_P2 (6.07710050630396597660e-11 / 16)
#define FT_P3 (2.02226624879595063154e-21 / 16)
static inline double poly_sin(double r, double z)
{
    return r + r * z * (-1.0 / 6.0 + z * (1.0 / 120.0 + z * (-1.0 / 5040.0 + z * (1.0 / 362880.0))));
}
static inline double poly_cos_m1(double z)
{
    return z * (-0.5 + z * (1.0 / 24.0 + z * (-1.0 / 720.0 + z * (1.0 / 40320.0))));
}
#endif
#define FT_32OPI SWARMIK_R(10.185916357881301489) /* 32 / pi */

static inline void swarmik_sincos_fast(swarmik_real x, swarmik_real *s, swarmik_real *c)
{
    swarmik_real fk, r, z, sr, cm1, ts, tc;
    unsigned long k;
    if (!(x >= -FT_RANGE && x <= FT_RANGE)) {
        *s = r_sin(x);
        *c = r_cos(x);
        return;
    }
    fk = (x * FT_32OPI + FT_SHIFTER) - FT_SHIFTER;
    k = (unsigned long)(long)fk & 63u;
    r = ((x - fk * FT_P1) - fk * FT_P2) - fk * FT_P3;
    z = r * r;
    sr = poly_sin(r, z);
    cm1 = poly_cos_m1(z);
    ts = swarmik_ft_table[k][0];
    tc = swarmik_ft_table[k][1];
    *s = ts + (ts * cm1 + tc * sr);
    *c = tc + (tc * cm1 - ts * sr);
}

#endif
