/*
 * parse.c - src/io/decimal.c (the CLI's number reading) against strtod.
 *
 *   check_parse [COUNT]     COUNT strings per family (default 100000)
 *
 * strtod is the reference: whenever cli_decimal_fast takes a string, its
 * double must have strtod's bits (the sign of zero too), and strtod must
 * read the whole string (up to trailing blanks) without ERANGE.  Families:
 * random digit strings (lengths 1..25, leading zeros, points, exponents
 * -350..350, blanks), every double's "%.15g".."%.17g" text from random bit
 * patterns, exact half-way points between neighbouring doubles and their
 * 19-digit neighbours above and below, 2^53's neighbours, the largest and
 * smallest values, and junk.  The fast path must also be used: it has to
 * take every printed double of the range it covers (a fast path that always
 * declined would otherwise pass).  Exits 1 after the first few failures.
 */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "decimal.h"

static long failures, checked, taken;

#define FAIL(...)                                                              \
    do {                                                                       \
        if (failures++ < 20) {                                                 \
            fprintf(stderr, "check_parse: " __VA_ARGS__);                     \
            fputc('\n', stderr);                                               \
        }                                                                      \
    } while (0)

#include "splitmix64.h" /* the test's own stream */

static uint64_t bits_of(double v)
{
    uint64_t b;
    memcpy(&b, &v, sizeof b);
    return b;
}

static int only_blanks(const char *s)
{
    while (*s == ' ' || *s == '\t')
        s++;
    return *s == '\0';
}

/* One string: the fast path agrees with strtod whenever it answers; returns 1 when it did. */
static int check(const char *s)
{
    double fast = 0, ref;
    char *end;
    int took = cli_decimal_fast(s, &fast);
    checked++;
    if (!took)
        return 0;
    taken++;
    errno = 0;
    ref = strtod(s, &end);
    if (end == s || !only_blanks(end))
        FAIL("'%s': taken as %a, but strtod stops at '%s'", s, fast, end);
    else if (errno == ERANGE)
        FAIL("'%s': taken as %a, but strtod says ERANGE", s, fast);
    else if (bits_of(fast) != bits_of(ref))
        FAIL("'%s': %a (%016llx), strtod %a (%016llx)", s, fast, (unsigned long long)bits_of(fast), ref,
             (unsigned long long)bits_of(ref));
    return 1;
}

/* Random digit strings: signs, leading zeros, a point anywhere, exponents, blanks. */
static void check_digit_strings(long count)
{
    char s[128];
    long i;
    for (i = 0; i < count; i++) {
        uint64_t r = next64();
        int n = 1 + (int)(r % 25), k, pos = 0, point = (int)((r >> 8) % (unsigned)(n + 2));
        int zeros = (r >> 16) % 4 == 0 ? (int)((r >> 20) % 12) : 0;
        if ((r >> 24) % 8 == 0)
            s[pos++] = ' ';
        if ((r >> 27) % 3 == 0)
            s[pos++] = (r >> 29) % 2 ? '-' : '+';
        for (k = 0; k < zeros; k++)
            s[pos++] = '0';
        for (k = 0; k < n; k++) {
            if (k == point)
                s[pos++] = '.';
            s[pos++] = (char)('0' + next64() % 10);
        }
        if ((r >> 32) % 2)
            pos += snprintf(s + pos, sizeof s - (size_t)pos, "%c%d", (r >> 33) % 2 ? 'e' : 'E',
                            (int)((r >> 34) % 701) - 350);
        if ((r >> 44) % 8 == 0)
            s[pos++] = '\t';
        s[pos] = '\0';
        check(s);
    }
}

static double from_bits(uint64_t b)
{
    double v;
    memcpy(&v, &b, sizeof v);
    return v;
}

/* Within the fast path's range for up to 19 digits (decimal.h): the last digit's
 * place 10^-290 or above. */
static int in_range(double v)
{
    return isfinite(v) && (v == 0 || fabs(v) >= 1e-271);
}

/* Printed doubles (the CLI's own output): every one in range must be taken. */
static void check_printed(long count)
{
    char s[64];
    long i, missed = 0;
    for (i = 0; i < count; i++) {
        uint64_t r = next64();
        /* half random bit patterns, half the magnitudes the CLI handles (1e-20 .. 1e4) */
        double v = r % 2 ? from_bits(next64())
                         : ldexp((double)(next64() >> 11) * 0x1p-53, (int)(r >> 1) % 80 - 66) *
                               ((r >> 9) % 2 ? -1 : 1);
        int digits = 15 + (int)((r >> 10) % 3);
        if (!isfinite(v))
            continue;
        snprintf(s, sizeof s, "%.*g", digits, v);
        if (!check(s) && in_range(strtod(s, NULL)))
            if (missed++ < 5)
                FAIL("'%s' (a printed double in range) declined by the fast path", s);
    }
}

/* The exact decimal text of h * 2^j (h odd, 54 bits; -3 <= j <= 10): a half-way point. */
static void halfway_text(char *s, size_t cap, uint64_t h, int j)
{
    char digits[40];
    int n, k, pos = 0;
    if (j >= 0) {
        snprintf(s, cap, "%llu", (unsigned long long)(h << j));
        return;
    }
    for (k = 0; k < -j; k++)
        h *= 5; /* h * 2^j = h * 5^-j / 10^-j; below 2^61 */
    n = snprintf(digits, sizeof digits, "%llu", (unsigned long long)h);
    for (k = 0; k < n; k++) {
        if (k == n + j)
            s[pos++] = '.';
        s[pos++] = digits[k];
    }
    s[pos] = '\0';
    (void)cap;
}

/* Half-way points between neighbouring doubles, written exactly; padded with zeros
 * to 19 significant digits and one unit in that digit above and below; and the
 * same digits through an exponent. */
static void check_halfway(long count)
{
    char s[80], t[96];
    long i;
    for (i = 0; i < count; i++) {
        uint64_t h = (UINT64_C(1) << 53) | (next64() >> 11) | 1; /* odd, 54 bits */
        int j = (int)(next64() % 14) - 3, point;
        size_t n, nd;
        halfway_text(s, sizeof s, h, j);
        check(s);
        point = strchr(s, '.') != NULL;
        n = (size_t)snprintf(t, sizeof t, "%s%s", s, point ? "" : ".");
        for (nd = n - 1; nd < 19; nd++) /* s starts with a non-zero digit */
            t[n++] = '0';
        t[n] = '\0';
        if (nd == 19) {
            check(t);
            if (t[n - 1] < '9') {
                t[n - 1]++;
                check(t);
                t[n - 1]--;
            }
            if (t[n - 1] > '0') {
                t[n - 1]--;
                check(t);
            }
        }
        snprintf(t, sizeof t, "%se-%d", s, (int)(next64() % 30));
        check(t);
    }
}

#if LDBL_MANT_DIG >= 64
/* Near half-way points of the whole range: the midpoint (exact in long double) to 19
 * digits, truncated and rounded up: within 1e-19 of half-way, on both sides. */
static void check_near_halfway(long count)
{
    char s[64];
    long i;
    for (i = 0; i < count; i++) {
        double v = from_bits(next64() >> 1), w = nextafter(v, HUGE_VAL);
        long double mid = ((long double)v + (long double)w) / 2;
        char *e;
        if (!isfinite(w))
            continue;
        snprintf(s, sizeof s, "%.18Le", mid); /* 19 digits, rounded */
        check(s);
        e = strchr(s, 'e');
        if (e != NULL && e[-1] > '0' && e[-1] <= '9') {
            e[-1]--;
            check(s);
        }
    }
}
#endif

/* Fixed cases: 2^53's neighbours, the ends of the range, zeros, junk. */
static void check_fixed(void)
{
    static const char *const cases[] = {
        "0", "-0", "+0", "0.0", "-0.0", "0e0", "-0e-999", "0e999999999999", "000000000000000000000000",
        "-000.000e+00", "1", "-1", "1.", ".5", "-.5", "1.e5", "1e", "1e+", "1e-", "e5", ".", "-", "+",
        "", "   ", " 1 ", "\t-2.5\t", "1 2", "1,", "0x10", "0x1p3", "inf", "-inf", "nan", "infinity",
        "1e308", "1.7976931348623157e308", "1.7976931348623158e308", "1.7976931348623159e308",
        "17976931348623157e292", "1e309", "9.9999999999999999e307", "1e-290", "1.0000000000000001e-290",
        "9.9999999999999999e-291", "2.2250738585072014e-308", "4.9406564584124654e-324", "1e-400",
        "9007199254740991", "9007199254740992", "9007199254740993", "9007199254740994",
        "9007199254740995", "9007199254740996", "9007199254740993.0000000001", "900719925474099.3e1",
        "90071992547409930e-1", "18014398509481985", "18014398509481987", "4503599627370496.5",
        "4503599627370497.5", "0.1", "0.2", "0.3", "123.456", "1234567890123456789",
        "12345678901234567890", "0.0000000000000000000000000000001234567890123456789",
        "00000000000000000000000000000000000000000000000000001.5", "1e-5", "3.14159265358979323846",
        "2.718281828459045", "179.99999999999997", "-179.99999999999997", "1e22", "1e23",
        "8.98846567431158e307", "1.5e+300", "1.5E-300", "0.5e-289", "5e-291",
        /* the edges of the exact path (w <= 2^53, |q| <= 22) and just past them */
        "9007199254740992e-22", "9007199254740993e-22", "9007199254740992e22", "9007199254740993e22",
        "9007199254740992e-23", "9007199254740992e23", "1e-22", "1e-23", "-1e22", "-1e23",
        "0.9007199254740992", "-9.007199254740993", "0.0052570148055887805", "131.82515325956047",
        "-0.000000000000000000000009007199254740991", "4.9e-324", "-0.0e5",
    };
    size_t i;
    for (i = 0; i < sizeof cases / sizeof cases[0]; i++)
        check(cases[i]);
}

/* Every double near 2^53 * 10^k and its integer neighbours. */
static void check_neighbours(void)
{
    char s[64];
    long d;
    int k;
    for (k = -20; k <= 20; k++)
        for (d = -40; d <= 40; d++) {
            snprintf(s, sizeof s, "%llde%d", (long long)((INT64_C(1) << 53) + d), k);
            check(s);
            snprintf(s, sizeof s, "%llde%d", (long long)((INT64_C(1) << 54) + d), k);
            check(s);
            snprintf(s, sizeof s, "%llde%d", (long long)(INT64_C(999999999999999999) + d), k);
            check(s);
        }
}

int main(int argc, char **argv)
{
    long count = argc > 1 ? strtol(argv[1], NULL, 10) : 100000;
    check_fixed();
    check_neighbours();
    check_digit_strings(4 * count);
    check_printed(4 * count);
    check_halfway(count / 4);
#if LDBL_MANT_DIG >= 64
    check_near_halfway(count);
#endif
    if (failures != 0) {
        fprintf(stderr, "check_parse: %ld failures\n", failures);
        return 1;
    }
    printf("check_parse: %ld strings, %ld of them taken by the fast path, all as strtod reads them\n",
           checked, taken);
    return 0;
}
