/*
 * simd.h - what the lane loops and chains may assume of the core (private).
 *
 * The default x86-64 build assumes SSE2 only.  The lane loops (ik.c's batch
 * FK, pso.c's block moves) are also compiled a second time for AVX2 (4
 * doubles or 8 floats a register) and taken when the CPU has it
 * (__builtin_cpu_supports, which also checks that the OS saves the AVX
 * registers).  The same C, the same IEEE operations lane by lane, no FMA
 * (target "avx2" does not enable it, and C99 mode contracts nothing): the
 * same bits either way; make test's simd-test checks the SSE2 copy against
 * tests/golden.  -DSWARMIK_NO_DISPATCH builds the SSE2 copy only; a build
 * for AVX2 itself (-mavx2, -march=...) needs no second copy.
 */
#ifndef SWARMIK_SIMD_H
#define SWARMIK_SIMD_H

#if defined(__GNUC__) && defined(__x86_64__) && !defined(__AVX2__) && !defined(SWARMIK_NO_DISPATCH)
#define SWARMIK_DISPATCH_AVX2 1
/* Every helper of a lane loop is inlined into each copy, so each is
 * compiled (and vectorised) for its copy's target. */
#define SWARMIK_LANES_INLINE static inline __attribute__((always_inline))
#define SWARMIK_TARGET_AVX2 __attribute__((target("avx2")))
static inline int swarmik_cpu_avx2(void)
{
    return __builtin_cpu_supports("avx2");
}
#else
#define SWARMIK_DISPATCH_AVX2 0
#define SWARMIK_LANES_INLINE static inline
#endif

/*
 * A core that predicts branches and runs ahead (x86-64, AArch64): there a
 * branch that goes one way or the other at random costs more than a few
 * arithmetic steps done always.  On a microcontroller (Cortex-M) the fewest
 * instructions are the fastest.  -DSWARMIK_BIG_CORE=0 or 1 overrides.
 */
#ifndef SWARMIK_BIG_CORE
#if defined(__x86_64__) || defined(__aarch64__)
#define SWARMIK_BIG_CORE 1
#else
#define SWARMIK_BIG_CORE 0
#endif
#endif

#endif
