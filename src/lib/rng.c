/* rng.c - PCG32 (PCG-XSH-RR 64/32), after O'Neill's pcg32_random_r. */
#include "swarmik/rng.h"
#include "rng_inline.h"

uint32_t swarmik_rng_u32(swarmik_rng *rng)
{
    return swarmik_pcg32_next(rng);
}

void swarmik_rng_seed(swarmik_rng *rng, uint64_t initstate, uint64_t initseq)
{
    rng->state = 0u;
    rng->inc = (initseq << 1u) | 1u;
    (void)swarmik_rng_u32(rng);
    rng->state += initstate;
    (void)swarmik_rng_u32(rng);
}

/* pcg32_boundedrand_r: reject draws below 2^32 mod bound, so no value is favoured. */
uint32_t swarmik_rng_below(swarmik_rng *rng, uint32_t bound)
{
    uint32_t threshold = 0u, r = 0u;
    int tries;
    if (bound == 0u)
        return 0u;
    /* Each try fails with probability < 1/2; 64 misses in a row is < 2^-64. */
    for (tries = 0; tries < 64; tries++) {
        r = swarmik_rng_u32(rng);
        /* threshold < bound, so r >= bound is accepted without dividing for it */
        if (r >= bound)
            return r % bound;
        if (threshold == 0u)
            threshold = (uint32_t)(-bound) % bound;
        if (r >= threshold)
            return r % bound;
    }
    return r % bound;
}

swarmik_real swarmik_rng_unit(swarmik_rng *rng)
{
    return swarmik_pcg32_unit(rng);
}

swarmik_real swarmik_rng_range(swarmik_rng *rng, swarmik_real lo, swarmik_real hi)
{
    swarmik_real v = lo + swarmik_rng_unit(rng) * (hi - lo);
    return v > hi ? hi : v;
}

static uint64_t splitmix64(uint64_t z)
{
    z += 0x9e3779b97f4a7c15ULL;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}

uint64_t swarmik_seed_derive(uint64_t run_seed, uint64_t id)
{
    return splitmix64(splitmix64(run_seed) ^ id);
}
