/* rmath.h - libm in the build's precision (private to the library). */
#ifndef SWARMIK_RMATH_H
#define SWARMIK_RMATH_H

#include <math.h>
#include "swarmik/config.h"

#ifdef SWARMIK_REAL_FLOAT
#define r_sin sinf
#define r_cos cosf
#define r_sqrt sqrtf
#define r_fabs fabsf
#define r_exp expf
#define r_atan2 atan2f
#define r_pow powf
#define R_HUGE HUGE_VALF
#else
#define r_sin sin
#define r_cos cos
#define r_sqrt sqrt
#define r_fabs fabs
#define r_exp exp
#define r_atan2 atan2
#define r_pow pow
#define R_HUGE HUGE_VAL
#endif

#define R_PI SWARMIK_R(3.14159265358979323846)

/* Finite without isfinite's double promotion warnings in float builds: v - v
 * is 0 for every finite v and NaN for an infinity or a NaN. */
static inline int r_finite(swarmik_real v)
{
    return v - v == SWARMIK_R(0);
}

/* Every v[0..n-1] finite: the same test summed (zeros, or a NaN that stays)
 * without a branch per entry (a warm solve checks a SWARMIK_MAX_DIM start twice). */
static inline int r_all_finite(const swarmik_real v[], int n)
{
    swarmik_real zero = 0;
    int i;
    for (i = 0; i < n; i++)
        zero += v[i] - v[i];
    return zero == SWARMIK_R(0);
}

/* |a - b|, modulo a turn when wrap (the shorter way round): the joint metric of
 * the answers' comparisons (solutions.c) and of a family's samples (selfmotion.c).
 * A difference within half a turn is its own reduction, without the division
 * (the same bits: d / turn <= 1/2 truncates to 0); the joint values lie within
 * limits of finite width, a few whole turns apart at most. */
static inline swarmik_real r_turn_distance(swarmik_real a, swarmik_real b, int wrap)
{
    const swarmik_real full = 2 * R_PI; /* a turn */
    swarmik_real d = r_fabs(a - b);
    if (!wrap || d <= R_PI)
        return d;
    d -= full * (swarmik_real)(long)(d / full);
    return d > R_PI ? full - d : d;
}

#endif
