/* rng_inline.h - PCG32 steps inlined into the solvers' loops (private). */
#ifndef SWARMIK_RNG_INLINE_H
#define SWARMIK_RNG_INLINE_H

#include "swarmik/rng.h"

#define SWARMIK_PCG32_MULT 6364136223846793005ULL

/* PCG32's output of a state (XSH RR). */
static inline uint32_t swarmik_pcg32_output(uint64_t old)
{
    uint32_t xorshifted = (uint32_t)(((old >> 18u) ^ old) >> 27u);
    uint32_t rot = (uint32_t)(old >> 59u);
    return (xorshifted >> rot) | (xorshifted << ((32u - rot) & 31u));
}

/* pcg32_random_r; swarmik_rng_u32 is this. */
static inline uint32_t swarmik_pcg32_next(swarmik_rng *rng)
{
    uint64_t old = rng->state;
    rng->state = old * SWARMIK_PCG32_MULT + rng->inc;
    return swarmik_pcg32_output(old);
}

/* swarmik_rng_unit is this. */
static inline swarmik_real swarmik_pcg32_unit(swarmik_rng *rng)
{
#ifdef SWARMIK_REAL_FLOAT
    return (swarmik_real)(swarmik_pcg32_next(rng) >> 8) * SWARMIK_R(5.9604644775390625e-08); /* 2^-24 */
#else
    /* One draw, not two for 53 bits: the solvers take several of these per
     * evaluation, and a 2^-32 grid is finer than any search step they make
     * (Karaboga's reference code uses rand()/RAND_MAX, 31 bits). */
    return (swarmik_real)swarmik_pcg32_next(rng) * 2.3283064365386963e-10; /* 2^-32 */
#endif
}

/* A 32-bit draw as swarmik_pcg32_unit makes it a real. */
static inline swarmik_real swarmik_pcg32_to_unit(uint32_t u)
{
#ifdef SWARMIK_REAL_FLOAT
    return (swarmik_real)(u >> 8) * SWARMIK_R(5.9604644775390625e-08);
#else
    return (swarmik_real)u * 2.3283064365386963e-10;
#endif
}

/*
 * r % d for every 32-bit r by two multiplies, given c = swarmik_mod_magic(d)
 * (Lemire, Kaser, Kurz 2019, "Faster remainder by direct computation": with
 * c = ceil(2^64 / d), r mod d = ((c r mod 2^64) d) >> 64 for all r < 2^32).
 * The high word of the 96-bit product is put together from 32-bit halves.
 */
static inline uint64_t swarmik_mod_magic(uint32_t d)
{
    return UINT64_MAX / d + 1u; /* d = 1: wraps to 0, and every r mod 1 is 0 */
}

static inline uint32_t swarmik_mod_fast(uint32_t r, uint32_t d, uint64_t c)
{
    uint64_t low = c * r;
    return (uint32_t)(((low >> 32) * d + (((low & 0xffffffffu) * d) >> 32)) >> 32);
}

/* swarmik_rng_below (rng.c) with its bound's swarmik_mod_magic: the same
 * draws, the same values, no division but in the rare rejection test. */
static inline uint32_t swarmik_rng_below_magic(swarmik_rng *rng, uint32_t bound, uint64_t c)
{
    uint32_t threshold = 0u, r = 0u;
    int tries;
    if (bound == 0u)
        return 0u;
    for (tries = 0; tries < 64; tries++) {
        r = swarmik_pcg32_next(rng);
        if (r >= bound)
            return swarmik_mod_fast(r, bound, c);
        if (threshold == 0u)
            threshold = (uint32_t)(-bound) % bound;
        if (r >= threshold)
            return swarmik_mod_fast(r, bound, c);
    }
    return swarmik_mod_fast(r, bound, c);
}

/*
 * 2 * dim * points calls of swarmik_pcg32_unit at once (the same values in
 * the same order, the same final state), point k's pair j (its draws 2j and
 * 2j + 1) into r1[j * stride + k] and r2[j * stride + k].  The states are a
 * linear congruence, s' = a s + c, so four consecutive ones come from one
 * by the constants of 1..4 steps (s + k = a^k s + c (a^(k-1) + ... + 1)),
 * side by side: the 64-bit multiply chain, the cost of one draw after
 * another, shrinks to one link per four draws.  PSO takes the draws of a
 * block of particles so.
 */
static inline void swarmik_pcg32_fill_pairs(swarmik_rng *rng, swarmik_real r1[], swarmik_real r2[],
                                            int stride, int dim, int points)
{
    const uint64_t a = SWARMIK_PCG32_MULT, c = rng->inc;
    const uint64_t m2 = a * a, m3 = m2 * a, m4 = m2 * m2;
    const uint64_t c2 = a * c + c, c3 = a * c2 + c, c4 = a * c3 + c;
    uint64_t st = rng->state;
    int k, j;
    for (k = 0; k < points; k++) {
        swarmik_real *o1 = r1 + k, *o2 = r2 + k;
        for (j = 0; j + 2 <= dim; j += 2) {
            uint64_t s1 = a * st + c, s2 = m2 * st + c2, s3 = m3 * st + c3;
            o1[(long)j * stride] = swarmik_pcg32_to_unit(swarmik_pcg32_output(st));
            o2[(long)j * stride] = swarmik_pcg32_to_unit(swarmik_pcg32_output(s1));
            o1[(long)(j + 1) * stride] = swarmik_pcg32_to_unit(swarmik_pcg32_output(s2));
            o2[(long)(j + 1) * stride] = swarmik_pcg32_to_unit(swarmik_pcg32_output(s3));
            st = m4 * st + c4;
        }
        if (j < dim) {
            uint64_t s1 = a * st + c;
            o1[(long)j * stride] = swarmik_pcg32_to_unit(swarmik_pcg32_output(st));
            o2[(long)j * stride] = swarmik_pcg32_to_unit(swarmik_pcg32_output(s1));
            st = m2 * st + c2;
        }
    }
    rng->state = st;
}

#endif
