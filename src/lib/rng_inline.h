/* rng_inline.h - PCG32 steps inlined into the solvers' loops (private). */
#ifndef SWARMIK_RNG_INLINE_H
#define SWARMIK_RNG_INLINE_H

#include "swarmik/rng.h"

/* pcg32_random_r; swarmik_rng_u32 is this. */
static inline uint32_t swarmik_pcg32_next(swarmik_rng *rng)
{
    uint64_t old = rng->state;
    uint32_t xorshifted, rot;
    rng->state = old * 6364136223846793005ULL + rng->inc;
    xorshifted = (uint32_t)(((old >> 18u) ^ old) >> 27u);
    rot = (uint32_t)(old >> 59u);
    return (xorshifted >> rot) | (xorshifted << ((32u - rot) & 31u));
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

#endif
