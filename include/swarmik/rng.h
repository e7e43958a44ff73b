/*
 * swarmik/rng.h - the one random number generator of swarmik: PCG32.
 *
 * PCG-XSH-RR 64/32 (O'Neill 2014, pcg-random.org, pcg32_random_r).  Seeded
 * only by the caller, never from a clock.  With the reference seeding
 * swarmik_rng_seed(&r, 42, 54) the first outputs are 0xa15c02b7,
 * 0x7b47f409, 0xba1d3330.  Size: 16 bytes.
 */
#ifndef SWARMIK_RNG_H
#define SWARMIK_RNG_H

#include "swarmik/config.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct swarmik_rng {
    uint64_t state; /* current state */
    uint64_t inc;   /* stream selector, always odd */
} swarmik_rng;

/* pcg32_srandom_r: initial state and stream (sequence) number. */
void swarmik_rng_seed(swarmik_rng *rng, uint64_t initstate, uint64_t initseq);

/* The next 32 random bits. */
uint32_t swarmik_rng_u32(swarmik_rng *rng);

/* A uniform integer in [0, bound), without modulo bias; 0 when bound is 0. */
uint32_t swarmik_rng_below(swarmik_rng *rng, uint32_t bound);

/* A uniform real in [0, 1) from one 32-bit draw: 32 random bits in double, 24 in float. */
swarmik_real swarmik_rng_unit(swarmik_rng *rng);

/* A uniform real in [lo, hi]. */
swarmik_real swarmik_rng_range(swarmik_rng *rng, swarmik_real lo, swarmik_real hi);

/*
 * A 64-bit seed for one task derived from a run seed and the task's id
 * (splitmix64 finaliser over both), so that a row solves the same whatever
 * process or shard it lands in.
 */
uint64_t swarmik_seed_derive(uint64_t run_seed, uint64_t id);

#ifdef __cplusplus
}
#endif

#endif /* SWARMIK_RNG_H */
