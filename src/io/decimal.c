/*
 * decimal.c - the fast path of reading a decimal number (see decimal.h).
 *
 * The text gives w * 10^q with w < 10^19 < 2^64.  With w normalised to
 * W = w * 2^z in [2^63, 2^64) and T = ceil(10^q * 2^s) in [2^127, 2^128)
 * from shortest.c's table, the 192-bit product P = W * T lies in
 * [2^190, 2^192) and exceeds the exact P* = w * 10^q * 2^(z+s) by
 * delta = W * (T - 10^q * 2^s), 0 <= delta < 2^64.
 *
 * The double nearest to P* keeps its top 53 bits: m = P >> r (r = 139 or
 * 138, by P's length), and the rest R = P mod 2^r decides the rounding
 * against half = 2^(r-1).  Since P* = P - delta:
 *   R <  half:            P*'s rest is below half too (or, borrowing, just
 *                         below a whole step above m - 1): the answer is m;
 *   R >= half + 2^64:     P*'s rest is above half: the answer is m + 1;
 *   in between:           P* may be at or just below half-way: declined,
 *                         unless T is exact (0 <= q <= 27: delta = 0), where
 *                         R decides, a tie (R = half) to the even neighbour.
 * A change of P's length between P and P* (P within 2^64 of a power of
 * two) gives the same double either way.  The declined band is 2^64 wide
 * out of 2^139: only a value within ~2^-74 relative of half-way between two
 * doubles lands there (in practice: the exact half-way cases).
 */
#include "decimal.h"

#include <float.h>
#include <stdint.h>
#include <string.h>
#include "shortest.h"

/* The table's decimal exponents are q = -E for E in [cli_pow10_min(), cli_pow10_max()]
 * (10^-290 .. 10^341); above 10^308 every w overflows. */
#define Q_MIN (-290)
#define Q_MAX 308
#define MAX_DIGITS 19
/* For 0 <= q <= 27 the table's T = 10^q * 2^s = 5^q * 2^(q+s) exactly (5^27 < 2^63,
 * s >= 127 - 90): then delta = 0, and a tie is a tie. */
#define EXACT_Q_MAX 27

static int blank(char c)
{
    return c == ' ' || c == '\t';
}

/* c - '0' as unsigned: below 10 for a digit and far above for anything else,
 * so one comparison tests and the same value is added. */
static unsigned digit_value(char c)
{
    return (unsigned)(unsigned char)c - '0';
}

/* The run of digits at p appended to *v (in a local: see scan); returns its end.
 * Two a step: p[1] may be read once p[0] is a digit (the string goes on to its NUL
 * at least), and half the steps are half the loop's own work. */
static const char *take_digits(const char *p, uint64_t *v)
{
    uint64_t w = *v;
    unsigned d0, d1;
    while ((d0 = digit_value(p[0])) < 10) {
        if ((d1 = digit_value(p[1])) >= 10) {
            *v = w * 10 + d0;
            return p + 1;
        }
        w = (w * 10 + d0) * 10 + d1;
        p += 2;
    }
    *v = w;
    return p;
}

/* Leading zero bits of w > 0 (the compiler's count where it has one, else a
 * binary search of six steps). */
static int leading_zeros(uint64_t w)
{
#if defined(__GNUC__) && !defined(SHORTEST_PORTABLE)
    return __builtin_clzll(w); /* unsigned long long: at least 64 bits, w fits */
#else
    int n = 0, k;
    for (k = 32; k > 0; k /= 2)
        if ((w >> (64 - k)) == 0) {
            w <<= k;
            n += k;
        }
    return n;
#endif
}

/* The exponent after an 'e' at *p, added to *q: 1, or 0 when no digit follows (strtod
 * then stops before the 'e': junk, declined). */
static int take_exponent(const char **p, long *q)
{
    const char *x = *p + 1;
    long e = 0;
    unsigned d;
    int eneg = *x == '-';
    if (*x == '+' || *x == '-')
        x++;
    if (digit_value(*x) >= 10)
        return 0;
    for (; (d = digit_value(*x)) < 10; x++)
        if (e < 100000) /* beyond the range anyway: declined below */
            e = e * 10 + (long)d;
    *q += eneg ? -e : e;
    *p = x;
    return 1;
}

/*
 * The digits and exponent of s: 1 when s is a plain decimal number of at most
 * MAX_DIGITS significant digits (blanks around it), else 0.  One pass, in
 * locals (stores through the out pointers would make the compiler reload the
 * text after each one); past MAX_DIGITS the digits wrap w, and the count
 * declines them after the run.
 */
static int scan(const char *s, int *neg, uint64_t *w, long *q)
{
    const char *p = s, *first, *start;
    uint64_t v = 0;
    long nd, e = 0;
    while (blank(*p))
        p++;
    *neg = *p == '-';
    if (*p == '+' || *p == '-')
        p++;
    start = p;
    while (*p == '0')
        p++; /* leading zeros: not significant */
    first = p;
    p = take_digits(p, &v);
    nd = (long)(p - first);
    if (*p == '.') {
        const char *frac = ++p;
        if (nd == 0)
            while (*p == '0')
                p++; /* 0.000ddd: zeros that only place the digits */
        e = (long)(frac - p);
        first = p;
        p = take_digits(p, &v);
        e -= (long)(p - first);
        nd += (long)(p - first);
        if (p == start + 1)
            return 0; /* a point and no digit */
    } else if (p == start)
        return 0; /* no digit */
    if (nd > MAX_DIGITS)
        return 0;
    if ((*p == 'e' || *p == 'E') && !take_exponent(&p, &e))
        return 0;
    while (blank(*p))
        p++;
    *w = v;
    *q = e;
    return *p == '\0';
}

/* w * 10^q for w > 0, q in [Q_MIN, Q_MAX], as the bits of a double: 1, or 0 when declined. */
static int convert(uint64_t w, long q, uint64_t *bits)
{
    uint64_t hi, lo, h1, l1, h0, l0, p1, p2, m, rest, half;
    int z = leading_zeros(w), s, sh, e2;
    cli_pow10_entry((int)-q, &hi, &lo, &s);
    w <<= z;
    cli_mul64(w, hi, &h1, &l1);
    cli_mul64(w, lo, &h0, &l0);
    p1 = l1 + h0;
    p2 = h1 + (p1 < l1);
    sh = 10 + (int)(p2 >> 63); /* r - 128 */
    m = p2 >> sh;
    rest = p2 & ((UINT64_C(1) << sh) - 1);
    half = UINT64_C(1) << (sh - 1);
    if (rest == half && p1 == 0) {
        /* P* may be at or just below half-way: known only when P is exact */
        if (q < 0 || q > EXACT_Q_MAX)
            return 0; /* strtod decides */
        if (l0 != 0 || (m & 1) != 0)
            m++; /* above half-way, or a tie that rounds to the even m + 1 */
    } else if (rest >= half)
        m++;
    e2 = 52 + 128 + sh - z - s; /* P / 2^(z+s) = m * 2^(e2 - 52) */
    if (m == UINT64_C(1) << 53) {
        m >>= 1;
        e2++;
    }
    if (e2 < -1022 || e2 > 1023)
        return 0;
    *bits = ((uint64_t)(e2 + 1023) << 52) | (m & ((UINT64_C(1) << 52) - 1));
    return 1;
}

#if defined(FLT_EVAL_METHOD) && FLT_EVAL_METHOD == 0
/* w <= 2^53 and 10^|q| for |q| <= 22 are doubles exactly, so one IEEE multiplication or
 * division rounds w * 10^q correctly, as strtod does (Clinger's fast path); only where
 * double arithmetic is done in double (FLT_EVAL_METHOD 0: no extended registers). */
#define EXACT_POW10_MAX 22
static const double exact_pow10[EXACT_POW10_MAX + 1] = {
    1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11,
    1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22
};

static int exact_product(uint64_t w, long q, uint64_t *bits)
{
    double x;
    if (w > (UINT64_C(1) << 53) || q < -EXACT_POW10_MAX || q > EXACT_POW10_MAX)
        return 0;
    x = q < 0 ? (double)w / exact_pow10[-q] : (double)w * exact_pow10[q];
    memcpy(bits, &x, sizeof x);
    return 1;
}
#else
static int exact_product(uint64_t w, long q, uint64_t *bits)
{
    (void)w;
    (void)q;
    (void)bits;
    return 0;
}
#endif

int cli_decimal_fast(const char *s, double *v)
{
    uint64_t w, bits = 0;
    long q;
    int neg;
    if (!scan(s, &neg, &w, &q))
        return 0;
    if (w != 0 && !exact_product(w, q, &bits) && (q < Q_MIN || q > Q_MAX || !convert(w, q, &bits)))
        return 0;
    /* the sign as a bit, not a branch: it is as often one way as the other */
    bits |= (uint64_t)neg << 63;
    memcpy(v, &bits, sizeof *v);
    return 1;
}
