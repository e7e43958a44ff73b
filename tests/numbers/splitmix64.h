/*
 * splitmix64.h - the number tests' own random stream (Vigna's splitmix64),
 * independent of the library's PCG32, shared by numbers.c, parse.c and
 * bench.c.  Each program has one stream, started at SPLITMIX64_SEED (define
 * it before the include for another start).
 */
#ifndef SPLITMIX64_H
#define SPLITMIX64_H

#include <stdint.h>

#ifndef SPLITMIX64_SEED
#define SPLITMIX64_SEED UINT64_C(0x2545f4914f6cdd1d)
#endif

static uint64_t rng_state = SPLITMIX64_SEED;

static uint64_t next64(void)
{
    uint64_t z = (rng_state += UINT64_C(0x9e3779b97f4a7c15));
    z = (z ^ (z >> 30)) * UINT64_C(0xbf58476d1ce4e5b9);
    z = (z ^ (z >> 27)) * UINT64_C(0x94d049bb133111eb);
    return z ^ (z >> 31);
}

#endif
