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
 * count calls of swarmik_pcg32_unit at once: the same values in the same
 * order, the same final state.  The states are a linear congruence,
 * s' = a s + c, so four consecutive ones come from one by the constants of
 * 1..4 steps (s + k = a^k s + c (a^(k-1) + ... + 1)), side by side: the
 * 64-bit multiply chain, the cost of one draw after another, shrinks to one
 * link per four draws.  PSO takes its draws for a block of particles so.
 */
static inline void swarmik_pcg32_fill_unit(swarmik_rng *rng, swarmik_real out[], int count)
{
    const uint64_t a = SWARMIK_PCG32_MULT, c = rng->inc;
    const uint64_t m2 = a * a, m3 = m2 * a, m4 = m2 * m2;
    const uint64_t c2 = a * c + c, c3 = a * c2 + c, c4 = a * c3 + c;
    uint64_t st = rng->state;
    int k = 0;
    for (; k + 4 <= count; k += 4) {
        uint64_t s1 = a * st + c, s2 = m2 * st + c2, s3 = m3 * st + c3;
        out[k] = swarmik_pcg32_to_unit(swarmik_pcg32_output(st));
        out[k + 1] = swarmik_pcg32_to_unit(swarmik_pcg32_output(s1));
        out[k + 2] = swarmik_pcg32_to_unit(swarmik_pcg32_output(s2));
        out[k + 3] = swarmik_pcg32_to_unit(swarmik_pcg32_output(s3));
        st = m4 * st + c4;
    }
    for (; k < count; k++) {
        out[k] = swarmik_pcg32_to_unit(swarmik_pcg32_output(st));
        st = a * st + c;
    }
    rng->state = st;
}

#endif
