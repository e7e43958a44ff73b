/*
 * numbers.c - src/io/shortest.c against independent references.
 *
 *   check_numbers [COUNT]     COUNT random values per family (default 100000)
 *
 * The reference for the bytes is the CLI's former cli_put_real (legacy_text
 * below: printf with 15, 16, 17 digits, read back with strtod; 6..9 digits
 * read back with (float)strtod in the float build).  Every text must be the
 * same bytes and must read back to the value.  The 128-bit table and the
 * exact scaling are checked with this file's own multi-word arithmetic.
 * Exits 1 after printing the first few failures.
 */
#define _POSIX_C_SOURCE 200809L
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "shortest.h"

static long failures;

#define FAIL(...)                                                              \
    do {                                                                       \
        if (failures++ < 20) {                                                 \
            fprintf(stderr, "check_numbers: " __VA_ARGS__);                   \
            fputc('\n', stderr);                                               \
        }                                                                      \
    } while (0)

/* ---- the former cli_put_real, both precisions ---- */
static void legacy_text(char *out, size_t cap, double v, cli_readback mode)
{
    int lo = mode == CLI_READBACK_FLOAT ? 6 : 15, hi = mode == CLI_READBACK_FLOAT ? 9 : 17;
    char tmp[40];
    int digits;
    if (v == 0.0)
        v = 0.0;
    for (digits = lo; digits < hi; digits++) {
        snprintf(tmp, sizeof tmp, "%.*g", digits, v);
        if (!isfinite(v))
            break;
        if (mode == CLI_READBACK_FLOAT ? (float)strtod(tmp, NULL) == (float)v : strtod(tmp, NULL) == v)
            break;
    }
    snprintf(out, cap, "%.*g", digits, v);
}

/* ---- the test's own stream ---- */
#define SPLITMIX64_SEED UINT64_C(0x9e3779b97f4a7c15)
#include "splitmix64.h"

static double from_bits(uint64_t b)
{
    double d;
    memcpy(&d, &b, sizeof d);
    return d;
}

static float from_bits32(uint32_t b)
{
    float f;
    memcpy(&f, &b, sizeof f);
    return f;
}

/* One value: same bytes as the reference, and it reads back. */
static void check_value(double v, cli_readback mode)
{
    char got[CLI_REAL_TEXT_MAX + 8], want[64];
    size_t n, k;
    memset(got, 'X', sizeof got);
    n = cli_real_text(got, v, mode);
    legacy_text(want, sizeof want, v, mode);
    if (n > CLI_REAL_TEXT_LEN || got[n] != '\0' || strlen(got) != n) {
        FAIL("%a: bad length %zu", v, n);
        return;
    }
    for (k = CLI_REAL_TEXT_MAX; k < sizeof got; k++)
        if (got[k] != 'X') {
            FAIL("%a: wrote past CLI_REAL_TEXT_MAX bytes", v);
            return;
        }
    if (strcmp(got, want) != 0) {
        FAIL("%a (%s mode): wrote '%s', printf/strtod reference '%s'", v,
             mode == CLI_READBACK_FLOAT ? "float" : "double", got, want);
        return;
    }
    if (isnan(v) || isinf(v))
        return;
    if (mode == CLI_READBACK_DOUBLE) {
        if (strtod(got, NULL) != v)
            FAIL("%a: '%s' does not read back through strtod", v, got);
    } else if ((double)(float)v == v) {
        /* A double that is no float (the float build's times) may not read
         * back: 9 digits of the double are written, as always. */
        if ((float)strtod(got, NULL) != (float)v)
            FAIL("%a: '%s' does not read back through (float)strtod", v, got);
        if (strtof(got, NULL) != (float)v)
            FAIL("%a: '%s' does not read back through strtof", v, got);
    }
}

static void check_both(double v)
{
    check_value(v, CLI_READBACK_DOUBLE);
    check_value(v, CLI_READBACK_FLOAT);
    check_value(-v, CLI_READBACK_DOUBLE);
}

/* ---- the test's own multi-word integers (base 2^32, little end first) ---- */
#define W 64
typedef struct {
    uint32_t d[W];
} num;

static void num_set(num *x, uint64_t v)
{
    memset(x, 0, sizeof *x);
    x->d[0] = (uint32_t)v;
    x->d[1] = (uint32_t)(v >> 32);
}

static void num_mul(num *x, uint32_t m)
{
    uint64_t c = 0;
    int i;
    for (i = 0; i < W; i++) {
        c += (uint64_t)x->d[i] * m;
        x->d[i] = (uint32_t)c;
        c >>= 32;
    }
    if (c != 0) {
        fprintf(stderr, "check_numbers: multi-word overflow\n");
        exit(2);
    }
}

static void num_pow10(num *x, int k)
{
    for (; k >= 9; k -= 9)
        num_mul(x, 1000000000u);
    while (k-- > 0)
        num_mul(x, 10);
}

static void num_pow2(num *x, int k)
{
    while (k >= 16) {
        num_mul(x, 65536);
        k -= 16;
    }
    if (k > 0)
        num_mul(x, (uint32_t)1 << k);
}

static int num_cmp(const num *a, const num *b)
{
    int i;
    for (i = W - 1; i >= 0; i--)
        if (a->d[i] != b->d[i])
            return a->d[i] < b->d[i] ? -1 : 1;
    return 0;
}

static void num_add1(num *x, uint64_t v)
{
    uint64_t c = v;
    int i;
    for (i = 0; i < W && c != 0; i++) {
        c += x->d[i];
        x->d[i] = (uint32_t)c;
        c >>= 32;
    }
}

/* sign(b * 2^e - f * 10^E) */
static int ref_cmp(uint64_t b, int e, int E, uint64_t f)
{
    num x, y;
    num_set(&x, b);
    num_set(&y, f);
    num_pow2(e >= 0 ? &x : &y, e >= 0 ? e : -e);
    num_pow10(E >= 0 ? &y : &x, E >= 0 ? E : -E);
    return num_cmp(&x, &y);
}

/* Every table entry T for 10^-E: 2^127 <= T < 2^128 and T - 1 < 10^-E * 2^s <= T. */
static void check_table(void)
{
    int E;
    for (E = cli_pow10_min(); E <= cli_pow10_max(); E++) {
        uint64_t hi, lo;
        int s;
        num t, t1, p;
        cli_pow10_entry(E, &hi, &lo, &s);
        if ((hi >> 63) == 0)
            FAIL("table 1e%d: not normalised", -E);
        /* compare T * 10^E with 2^s, both scaled to integers */
        num_set(&t, hi);
        num_pow2(&t, 64);
        num_add1(&t, lo);
        t1 = t;
        if (lo == 0 && hi == 0)
            FAIL("table 1e%d: zero", -E);
        /* t1 = T - 1 */
        {
            int i;
            for (i = 0; i < W; i++) {
                if (t1.d[i]-- != 0)
                    break;
            }
        }
        num_set(&p, 1);
        if (E >= 0) {
            num_pow10(&t, E);
            num_pow10(&t1, E);
        } else {
            num_pow10(&p, -E);
        }
        if (s >= 0) {
            num_pow2(&p, s);
        } else {
            num_pow2(&t, -s);
            num_pow2(&t1, -s);
        }
        /* now: p = 10^-E * 2^s scaled alike; want t1 < p <= t */
        if (!(num_cmp(&t1, &p) < 0 && num_cmp(&p, &t) <= 0))
            FAIL("table 1e%d: entry is not the ceiling", -E);
    }
}

/* The fast scaling, the slow one and this file's arithmetic agree. */
static void check_floor(uint64_t b, int e, int E)
{
    int ex1, ex2, c0, c1;
    uint64_t f1 = cli_scaled_floor(b, e, E, &ex1), f2 = cli_scaled_floor_slow(b, e, E, &ex2);
    if (f1 != f2 || ex1 != ex2) {
        FAIL("floor(%llu * 2^%d * 10^%d): fast %llu/%d, slow %llu/%d", (unsigned long long)b, e,
             -E, (unsigned long long)f1, ex1, (unsigned long long)f2, ex2);
        return;
    }
    if (f1 == UINT64_MAX)
        return;
    c0 = ref_cmp(b, e, E, f1);
    c1 = f1 == UINT64_MAX - 1 ? -1 : ref_cmp(b, e, E, f1 + 1);
    if (c0 < 0 || c1 >= 0 || ex1 != (c0 == 0))
        FAIL("floor(%llu * 2^%d * 10^%d) = %llu (exact %d) is wrong", (unsigned long long)b, e, -E,
             (unsigned long long)f1, ex1);
}

static int floor_log10_2(int eb)
{
    return (int)floor(eb * 0.30102999566398119521);
}

static void check_floors(long count)
{
    long i;
    for (i = 0; i < count; i++) {
        uint64_t b = next64() >> (7 + next64() % 56);
        int e, E;
        if (b == 0)
            b = 1;
        e = (int)(next64() % 2100) - 1130;
        {
            int bl = 0;
            while (bl < 64 && (b >> bl) != 0)
                bl++;
            E = floor_log10_2(bl - 1 + e) - 17 + (int)(next64() % 3) - 1;
        }
        if (E < cli_pow10_min() || E > cli_pow10_max())
            continue;
        check_floor(b, e, E);
    }
    /* products that are integers or half-way: powers of two and five */
    for (i = 0; i < 20000; i++) {
        uint64_t b = (UINT64_C(1) << (i % 20)) * (uint64_t)(i % 97 + 1);
        int e = (int)(i % 61) - 30, bl = 0, E;
        while (bl < 64 && (b >> bl) != 0)
            bl++;
        E = floor_log10_2(bl - 1 + e) - 17 + (int)(i % 5) - 2;
        check_floor(b, e, E);
        check_floor(b * 5, e, E);
        check_floor(b * 125, e - 3, E);
    }
}

static void check_edges(void)
{
    static const double fixed[] = {
        0.0, 1.0, 0.5, 0.1, 0.2, 0.3, 1.5, 2.0, 3.0, 7.0, 10.0, 45.0, 90.0, 100.0, 123.456,
        1e-9, 3.6e-4, 2.5e-5, 1e-5, 1e-4, 1e-3, 9.5, 0.05, 1e15, 1e16, 1e17, 1e21, 1e22, 1e23,
        123456789012345.0, 1234567890123456.0, 12345678901234567.0, 9007199254740991.0,
        9007199254740992.0, 9007199254740993.0, 4503599627370496.5, 0.1 + 0.2,
        DBL_MAX, DBL_MIN, 4.9406564584124654e-324 /* DBL_TRUE_MIN (C11) */, DBL_EPSILON, (double)FLT_MAX,
        (double)FLT_MIN, 1.40129846e-45 /* FLT_TRUE_MIN */,
        (double)FLT_EPSILON, 2.2250738585072009e-308, 2.2250738585072014e-308, 4.9406564584124654e-324,
        9.8813129168249309e-324, 1.7976931348623157e308, 5e-324, 1e-323, 1e308, 1e-307, 1e-308,
        1e-310, 1e-320, 16777216.0, 16777217.0, 3.4028234663852886e38, 1.401298464324817e-45,
        2.802596928649634e-45, 7.006492321624085e-46, 7.0064923216240854e-46, 1e-50, 1e300,
        4.0e38, 3.5e38, 0.000123456789, 299792458.0, 6.02214076e23, 1.602176634e-19
    };
    size_t i;
    int k;
    for (i = 0; i < sizeof fixed / sizeof fixed[0]; i++)
        check_both(fixed[i]);
    check_value(-0.0, CLI_READBACK_DOUBLE);
    check_value(-0.0, CLI_READBACK_FLOAT);
    check_value(HUGE_VAL, CLI_READBACK_DOUBLE);
    check_value(-HUGE_VAL, CLI_READBACK_FLOAT);
    check_value((double)NAN, CLI_READBACK_DOUBLE);
    check_value(-(double)NAN, CLI_READBACK_FLOAT);
    /* every power of ten and of two, and their neighbours */
    for (k = -325; k <= 308; k++) {
        char t[32];
        double p;
        snprintf(t, sizeof t, "1e%d", k);
        p = strtod(t, NULL);
        check_both(p);
        check_both(nextafter(p, 0.0));
        check_both(nextafter(p, HUGE_VAL));
    }
    for (k = -1074; k <= 1023; k++) {
        double p = ldexp(1.0, k);
        check_both(p);
        check_both(nextafter(p, 0.0));
        check_both(nextafter(p, HUGE_VAL));
        check_both(3.0 * p);
    }
    /* integers, exact and beyond 2^53 */
    for (k = 0; k < 20000; k++)
        check_both((double)k);
    for (k = 0; k < 20000; k++)
        check_both((double)(next64() >> (k % 64)));
    /* every float power of ten and two, as floats */
    for (k = -46; k <= 38; k++) {
        char t[32];
        float p;
        snprintf(t, sizeof t, "1e%d", k);
        p = strtof(t, NULL);
        check_value((double)p, CLI_READBACK_FLOAT);
        check_value((double)nextafterf(p, 0.0f), CLI_READBACK_FLOAT);
        check_value((double)nextafterf(p, HUGE_VALF), CLI_READBACK_FLOAT);
    }
    for (k = -149; k <= 127; k++) {
        float p = ldexpf(1.0f, k);
        check_value((double)p, CLI_READBACK_FLOAT);
        check_value((double)nextafterf(p, 0.0f), CLI_READBACK_FLOAT);
        check_value((double)nextafterf(p, HUGE_VALF), CLI_READBACK_FLOAT);
    }
}

static void check_random(long count)
{
    long i;
    for (i = 0; i < count; i++) {
        uint64_t r = next64();
        double v;
        /* any bit pattern (NaNs and infinities included) */
        check_value(from_bits(r), CLI_READBACK_DOUBLE);
        /* the CLI's own range: metres, degrees, seconds, errors */
        v = ldexp((double)(next64() >> 11) / 9007199254740992.0, (int)(next64() % 80) - 60);
        check_value(v, CLI_READBACK_DOUBLE);
        /* short decimals (what a user types) */
        v = (double)(long)(next64() % 2000001 - 1000000) / pow(10.0, (double)(next64() % 12));
        check_value(v, CLI_READBACK_DOUBLE);
        /* floats: any bit pattern, the CLI's range, short decimals */
        check_value((double)from_bits32((uint32_t)(r >> 32)), CLI_READBACK_FLOAT);
        check_value((double)(float)ldexp((double)(next64() >> 40) / 16777216.0,
                                         (int)(next64() % 60) - 40), CLI_READBACK_FLOAT);
        check_value((double)(float)v, CLI_READBACK_FLOAT);
        /* doubles printed by the float build (times are doubles there) */
        if (i % 4 == 0) {
            check_value(from_bits(next64()), CLI_READBACK_FLOAT);
            check_value(ldexp((double)(next64() >> 11) / 9007199254740992.0,
                              (int)(next64() % 60) - 40), CLI_READBACK_FLOAT);
        }
    }
}

/* Read back only (no reference: cheaper, so five times as many bit patterns). */
static void check_roundtrip(long count)
{
    long i;
    char t[CLI_REAL_TEXT_MAX];
    for (i = 0; i < count; i++) {
        uint64_t r = next64();
        double v = from_bits(r);
        float f = from_bits32((uint32_t)r);
        if (isfinite(v)) {
            cli_real_text(t, v, CLI_READBACK_DOUBLE);
            if (strtod(t, NULL) != v)
                FAIL("%a: '%s' does not read back through strtod", v, t);
        }
        if (isfinite(f)) {
            cli_real_text(t, (double)f, CLI_READBACK_FLOAT);
            if (strtof(t, NULL) != f || (float)strtod(t, NULL) != f)
                FAIL("%a: '%s' does not read back through strtof", (double)f, t);
        }
    }
}

/* The digit code on every value it takes (10^8 of them, well under a second),
 * against digits by division. */
static void check_digits8(void)
{
    uint32_t v;
    for (v = 0; v < 100000000u; v++) {
        uint64_t w = cli_digits8(v), want = 0;
        uint32_t m = v;
        int k;
        for (k = 0; k < 8; k++) {
            want |= (uint64_t)(m % 10) << (8 * k);
            m /= 10;
        }
        if (w != want) {
            FAIL("digits of %lu: %016llx, want %016llx", (unsigned long)v, (unsigned long long)w,
                 (unsigned long long)want);
            return;
        }
    }
}

int main(int argc, char **argv)
{
    long count = argc > 1 ? strtol(argv[1], NULL, 10) : 100000;
    check_table();
    check_floors(count / 4 + 1000);
    check_edges();
    check_random(count);
    check_roundtrip(5 * count);
    check_digits8();
    if (failures != 0) {
        fprintf(stderr, "check_numbers: %ld failures\n", failures);
        return 1;
    }
    printf("check_numbers: table, %ld scalings, edge cases, %ld x 8 random values with the same "
           "bytes as printf/strtod, %ld x 2 random bit patterns read back, all 10^8 8-digit groups\n",
           count / 4 + 1000, count, 5 * count);
    return 0;
}
