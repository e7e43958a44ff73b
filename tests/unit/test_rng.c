/* test_rng.c - PCG32 against O'Neill's published pcg32-demo output. */
#include <math.h>
#include "suites.h"

/* pcg32-demo.c, round 1, pcg32_srandom_r(&rng, 42u, 54u). */
START_TEST(reference_stream)
{
    static const uint32_t want[6] = {0xa15c02b7u, 0x7b47f409u, 0xba1d3330u,
                                     0x83d2f293u, 0xbfa4784bu, 0xcbed606eu};
    swarmik_rng r;
    int i;
    swarmik_rng_seed(&r, 42u, 54u);
    for (i = 0; i < 6; i++)
        ck_assert_uint_eq(swarmik_rng_u32(&r), want[i]);
}
END_TEST

/* pcg32-demo's "Rolls" line: pcg32_boundedrand_r(&rng, 6) + 1, after the
 * six 32-bit outputs and the 65 coin flips of round 1. */
START_TEST(reference_bounded)
{
    static const int rolls[33] = {3, 4, 1, 1, 2, 2, 3, 2, 4, 3, 2, 4, 3, 3, 5, 2, 3,
                                  1, 3, 1, 5, 1, 4, 1, 5, 6, 4, 6, 6, 2, 6, 3, 3};
    static const char coins[] = "HHTTTHTHHHTHTTTHHHHHTTTHHHTHTHTHTTHTTTHHHHHHTTTTHHTTTTTHTTTTTTTHT";
    swarmik_rng r;
    int i;
    swarmik_rng_seed(&r, 42u, 54u);
    for (i = 0; i < 6; i++)
        (void)swarmik_rng_u32(&r);
    for (i = 0; coins[i] != '\0'; i++)
        ck_assert_int_eq(swarmik_rng_below(&r, 2) ? 'H' : 'T', coins[i]);
    for (i = 0; i < 33; i++)
        ck_assert_int_eq((int)swarmik_rng_below(&r, 6) + 1, rolls[i]);
}
END_TEST

START_TEST(unit_interval_and_ranges)
{
    swarmik_rng r;
    double sum = 0;
    int i;
    swarmik_rng_seed(&r, 7u, 1u);
    for (i = 0; i < 100000; i++) {
        swarmik_real u = swarmik_rng_unit(&r);
        swarmik_real v = swarmik_rng_range(&r, SWARMIK_R(-2), SWARMIK_R(3));
        uint32_t b = swarmik_rng_below(&r, 10u);
        ck_assert(u >= 0 && u < 1);
        ck_assert(v >= -2 && v <= 3);
        ck_assert_uint_lt(b, 10u);
        sum += (double)u;
    }
    /* mean of 1e5 uniforms: sd 0.0009, so 0.005 is over five sigma */
    ck_near(sum / 100000.0, 0.5, 0.005);
    ck_assert_uint_eq(swarmik_rng_below(&r, 0u), 0u);
    ck_assert_uint_eq(swarmik_rng_below(&r, 1u), 0u);
}
END_TEST

START_TEST(seed_derivation)
{
    uint64_t a = swarmik_seed_derive(1u, 0u), b = swarmik_seed_derive(1u, 1u);
    uint64_t c = swarmik_seed_derive(2u, 0u);
    ck_assert(a != b && a != c && b != c);
    ck_assert(a == swarmik_seed_derive(1u, 0u));
}
END_TEST

START_TEST(same_seed_same_stream)
{
    swarmik_rng a, b, c;
    int i, differ = 0;
    swarmik_rng_seed(&a, 123u, 9u);
    swarmik_rng_seed(&b, 123u, 9u);
    swarmik_rng_seed(&c, 124u, 9u);
    for (i = 0; i < 1000; i++) {
        uint32_t x = swarmik_rng_u32(&a);
        ck_assert_uint_eq(x, swarmik_rng_u32(&b));
        differ += x != swarmik_rng_u32(&c);
    }
    ck_assert_int_gt(differ, 990);
}
END_TEST

Suite *rng_suite(void)
{
    Suite *s = suite_create("rng");
    TCase *tc = tcase_create("pcg32");
    /* 3e5 ck_asserts each write to Check's pipe: seconds of wall time on a
     * loaded machine, hence no Check timeout at all (test_main.c). */
    tcase_add_test(tc, reference_stream);
    tcase_add_test(tc, reference_bounded);
    tcase_add_test(tc, unit_interval_and_ranges);
    tcase_add_test(tc, seed_derivation);
    tcase_add_test(tc, same_seed_same_stream);
    suite_add_tcase(s, tc);
    return s;
}
