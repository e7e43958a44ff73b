/*
 * shortest.c - reals as text: the bytes of "%.Ng" for the first N that
 * reads back, from exact integer arithmetic (see shortest.h).
 *
 * A finite v > 0 is c * 2^q exactly.  With eb = floor(log2 v) and
 * E = floor(log10 2^eb) - 17, F = floor(v * 10^-E) lies in [10^17, 2*10^18):
 * 18 or 19 digits, so the N-digit rounding of v (N <= 17) is F divided by
 * 10^(digits-N), rounded half-even with the knowledge of whether v * 10^-E
 * was an integer.  The reals that read back to v form an interval whose ends
 * are dyadic (half-way to the neighbours; for the float build also half a
 * double step beyond or short of the float half-way points, because the CLI
 * reads back through a double); their floors at the same scale decide
 * whether a candidate reads back.
 *
 * The scaling multiplies by T = ceil(10^-E * 2^s), 128 bits, so the product
 * P = b * T exceeds the exact b * 10^-E * 2^s by less than b: when the bits
 * of P below the result are >= b, the floor is certain and the product was
 * not an integer.  Otherwise the product is within b / 2^R of an integer
 * (R >= 64): an integer product is recognised by divisibility, anything
 * else is settled by comparing multi-word integers (never seen in practice:
 * it needs a value within 2^-60 of an 18-digit decimal without being one).
 */
#include "shortest.h"

#include <math.h>
#include <string.h>

struct pow10_entry {
    uint64_t hi, lo;
    int s;
};
#include "pow10_table.h"

int cli_pow10_min(void) { return POW10_MIN; }
int cli_pow10_max(void) { return POW10_MAX; }

void cli_pow10_entry(int E, uint64_t *hi, uint64_t *lo, int *s)
{
    const struct pow10_entry *t = &pow10_table[E - POW10_MIN];
    *hi = t->hi;
    *lo = t->lo;
    *s = t->s;
}

static const uint64_t pow10_u64[20] = {
    UINT64_C(1), UINT64_C(10), UINT64_C(100), UINT64_C(1000), UINT64_C(10000),
    UINT64_C(100000), UINT64_C(1000000), UINT64_C(10000000), UINT64_C(100000000),
    UINT64_C(1000000000), UINT64_C(10000000000), UINT64_C(100000000000),
    UINT64_C(1000000000000), UINT64_C(10000000000000), UINT64_C(100000000000000),
    UINT64_C(1000000000000000), UINT64_C(10000000000000000),
    UINT64_C(100000000000000000), UINT64_C(1000000000000000000),
    UINT64_C(10000000000000000000)
};

/* floor(eb * log10 2) for |eb| <= 1650 (mk/gen_pow10.py checks it): floor(eb * 78913 / 2^18),
 * shifted while positive (the bias 4096 * 2^18 is whole, and keeps the sum below 2^31). */
static int floor_log10_pow2(int eb)
{
    return (int)((((long)eb * 78913L) + (4096L << 18)) >> 18) - 4096;
}

/* 64 x 64 -> 128 bits: the compiler's 128-bit type where it has one (one
 * instruction on x86-64), else four 32-bit products (tests/numbers builds both). */
#if defined(__SIZEOF_INT128__) && !defined(SHORTEST_PORTABLE)
__extension__ typedef unsigned __int128 u128;
static void mul64(uint64_t a, uint64_t b, uint64_t *hi, uint64_t *lo)
{
    u128 p = (u128)a * b;
    *hi = (uint64_t)(p >> 64);
    *lo = (uint64_t)p;
}
#else
static void mul64(uint64_t a, uint64_t b, uint64_t *hi, uint64_t *lo)
{
    const uint64_t m = UINT64_C(0xffffffff);
    uint64_t a0 = a & m, a1 = a >> 32, b0 = b & m, b1 = b >> 32;
    uint64_t p00 = a0 * b0, p01 = a0 * b1, p10 = a1 * b0, p11 = a1 * b1;
    uint64_t mid = (p00 >> 32) + (p01 & m) + (p10 & m);
    *lo = (mid << 32) | (p00 & m);
    *hi = p11 + (p01 >> 32) + (p10 >> 32) + (mid >> 32);
}
#endif

void cli_mul64(uint64_t a, uint64_t b, uint64_t *hi, uint64_t *lo)
{
    mul64(a, b, hi, lo);
}

/* p[0..2] (p[2] most significant) >> r as 64 bits; -1 when it does not fit. */
static int shr192(const uint64_t p[3], int r, uint64_t *out)
{
    /* a zero word above p, so that every index below is within q */
    const uint64_t q[4] = {p[0], p[1], p[2], 0};
    int w, sh;
    if (r < 0)
        return -1;
    if (r >= 192) {
        *out = 0;
        return 0;
    }
    w = r / 64; /* 0..2 */
    sh = r % 64;
    if (w == 0 && q[2] != 0)
        return -1;
    if ((sh != 0 ? q[w + 1] >> sh : q[w + 1]) != 0)
        return -1;
    *out = sh != 0 ? (q[w] >> sh) | (q[w + 1] << (64 - sh)) : q[w];
    return 0;
}

/* (p mod 2^r) < b, for 64 <= r < 192. */
static int low_below(const uint64_t p[3], int r, uint64_t b)
{
    int w = r / 64, sh = r % 64, i;
    if (sh != 0 && (p[w] & ((UINT64_C(1) << sh) - 1)) != 0)
        return 0;
    for (i = w - 1; i >= 1; i--)
        if (p[i] != 0)
            return 0;
    return p[0] < b;
}

/* Bits in c > 0 (the compiler's count of leading zeros where it has one, else a
 * binary search of at most six steps). */
static int bit_length(uint64_t c)
{
#if defined(__GNUC__) && !defined(SHORTEST_PORTABLE)
    return 64 - __builtin_clzll(c); /* unsigned long long: at least 64 bits, c fits */
#else
    int n = 0, step;
    for (step = 32; step > 0; step /= 2)
        if ((c >> (n + step - 1)) > 1) /* c >= 2^(n+step) */
            n += step;
    return n + 1;
#endif
}

static int trailing_zeros(uint64_t b)
{
    int n = 0;
    while (n < 63 && ((b >> n) & 1) == 0)
        n++;
    return n;
}

/* Whether b * 2^e * 10^-E is an integer (b > 0). */
static int is_integer(uint64_t b, int e, int E)
{
    if (E <= 0)
        return trailing_zeros(b) + e - E >= 0;
    /* 5^28 > 2^64: no b is a multiple of a higher power of five.  5^E by
     * multiplication: pow10_u64 holds only 10^0..10^19. */
    if (E > 27)
        return 0;
    {
        uint64_t p5 = 1;
        int k;
        for (k = 0; k < E; k++)
            p5 *= 5;
        if (b % p5 != 0)
            return 0;
    }
    return trailing_zeros(b) + e - E >= 0;
}

/* ---- multi-word integers, only to settle products next to an integer ---- */

#define BIG_WORDS 48 /* 1536 bits: b * 10^341 and F * 2^1140 fit */

typedef struct {
    uint32_t w[BIG_WORDS];
    int n; /* words in use */
} big;

static void big_set(big *x, uint64_t v)
{
    x->w[0] = (uint32_t)v;
    x->w[1] = (uint32_t)(v >> 32);
    x->n = 2;
}

static void big_mul_small(big *x, uint32_t m)
{
    uint64_t carry = 0;
    int i;
    for (i = 0; i < x->n; i++) {
        uint64_t t = (uint64_t)x->w[i] * m + carry;
        x->w[i] = (uint32_t)t;
        carry = t >> 32;
    }
    if (carry != 0 && x->n < BIG_WORDS)
        x->w[x->n++] = (uint32_t)carry;
}

static void big_shl(big *x, int bits)
{
    int words = bits / 32, sh = bits % 32, i;
    int n = x->n + words + 1;
    if (n > BIG_WORDS)
        n = BIG_WORDS;
    for (i = n - 1; i >= 0; i--) {
        int j = i - words;
        uint32_t hi = (j >= 0 && j < x->n) ? x->w[j] : 0;
        uint32_t lo = (j - 1 >= 0 && j - 1 < x->n) ? x->w[j - 1] : 0;
        x->w[i] = sh != 0 ? (uint32_t)((hi << sh) | (lo >> (32 - sh))) : hi;
    }
    x->n = n;
}

static void big_mul_pow5(big *x, int k)
{
    while (k >= 13) {
        big_mul_small(x, 1220703125u); /* 5^13 */
        k -= 13;
    }
    if (k > 0)
        big_mul_small(x, (uint32_t)(pow10_u64[k] >> k));
}

static int big_cmp(const big *x, const big *y)
{
    int n = x->n > y->n ? x->n : y->n, i;
    for (i = n - 1; i >= 0; i--) {
        uint32_t a = i < x->n ? x->w[i] : 0, c = i < y->n ? y->w[i] : 0;
        if (a != c)
            return a < c ? -1 : 1;
    }
    return 0;
}

/* The sign of b * 2^e * 10^-E - f, exactly. */
static int cmp_exact(uint64_t b, int e, int E, uint64_t f)
{
    big x, y;
    big_set(&x, b);
    big_set(&y, f);
    if (e > 0)
        big_shl(&x, e);
    else
        big_shl(&y, -e);
    if (E > 0) {
        big_mul_pow5(&y, E);
        big_shl(&y, E);
    } else {
        big_mul_pow5(&x, -E);
        big_shl(&x, -E);
    }
    return big_cmp(&x, &y);
}

/* P = b * T(E) and the shift R with floor = P >> R. */
static int scaled_product(uint64_t b, int e, int E, uint64_t p[3])
{
    const struct pow10_entry *t;
    uint64_t h1, l1, h2, l2;
    if (E < POW10_MIN || E > POW10_MAX) { /* never for a double's E: a shift out of range */
        p[0] = p[1] = p[2] = 0;
        return 0;
    }
    t = &pow10_table[E - POW10_MIN];
    mul64(b, t->lo, &h1, &l1);
    mul64(b, t->hi, &h2, &l2);
    p[0] = l1;
    p[1] = h1 + l2;
    p[2] = h2 + (p[1] < l2);
    return t->s - e;
}

/* A shift outside [64, 192): the floor is 0 (tiny) or does not fit (huge). */
static uint64_t out_of_range(int r, uint64_t b, int *exact)
{
    *exact = b == 0;
    return r >= 192 ? 0 : UINT64_MAX;
}

uint64_t cli_scaled_floor(uint64_t b, int e, int E, int *exact)
{
    uint64_t p[3], f;
    int r = scaled_product(b, e, E, p);
    if (r < 64 || r >= 192 || b == 0)
        return out_of_range(r, b, exact);
    if (shr192(p, r, &f) != 0) {
        *exact = 0;
        return UINT64_MAX;
    }
    *exact = 0;
    if (!low_below(p, r, b))
        return f;
    if (is_integer(b, e, E)) {
        *exact = 1;
        return f;
    }
    return cmp_exact(b, e, E, f) >= 0 ? f : f - 1;
}

uint64_t cli_scaled_floor_slow(uint64_t b, int e, int E, int *exact)
{
    uint64_t p[3], f;
    int r = scaled_product(b, e, E, p), c;
    if (r < 64 || r >= 192 || b == 0)
        return out_of_range(r, b, exact);
    if (shr192(p, r, &f) != 0) {
        *exact = 0;
        return UINT64_MAX;
    }
    /* The estimate is the floor or one above it. */
    c = cmp_exact(b, e, E, f);
    if (c < 0 && f > 0) {
        f--;
        c = cmp_exact(b, e, E, f);
    }
    *exact = c == 0;
    return f;
}

/* ---- the interval of reals that read back to the value ---- */

/* One end: b * 2^e, inside or not; absent ends bound nothing. */
typedef struct {
    uint64_t b;
    int e;
    int inclusive;
    int present;
} bound;

/* x = c * 2^q, c < 2^53; *narrow_below when the step below x is half the step above. */
static void decompose(double x, uint64_t *c, int *q, int *narrow_below)
{
    uint64_t bits;
    unsigned be;
    memcpy(&bits, &x, sizeof bits);
    be = (unsigned)(bits >> 52) & 0x7ffu;
    *c = bits & ((UINT64_C(1) << 52) - 1);
    *narrow_below = *c == 0 && be > 1;
    if (be == 0) {
        *q = -1074;
    } else {
        *c |= UINT64_C(1) << 52;
        *q = (int)be - 1075;
    }
}

/* Half-way from double x > 0 to its neighbour below (up = 0) or above. */
static void halfway(double x, int up, bound *out)
{
    uint64_t c;
    int q, narrow;
    decompose(x, &c, &q, &narrow);
    out->e = q - 2;
    out->b = up ? 4 * c + 2 : (narrow ? 4 * c - 1 : 4 * c - 2);
    out->present = 1;
}

/* strtod reads back v > 0: the round-to-nearest-even interval of v. */
static void double_interval(double v, bound *lo, bound *hi)
{
    uint64_t c;
    int q, narrow;
    decompose(v, &c, &q, &narrow);
    halfway(v, 0, lo);
    halfway(v, 1, hi);
    lo->inclusive = hi->inclusive = (c & 1) == 0;
}

/*
 * (float)strtod reads back f = (float)v, v > 0: the doubles that round to f
 * lie between the float half-way points m- and m+ (both doubles, with an even
 * last bit), the ends included when f is even; a decimal reaches those
 * doubles when it lies within half a double step of them.
 */
static void float_interval(double v, bound *lo, bound *hi)
{
    float f = (float)v, below, above;
    uint32_t bits, nb;
    int odd;
    lo->present = hi->present = 0;
    if (f == 0.0f)
        return; /* every positive decimal of v's digits reads back to 0 */
    memcpy(&bits, &f, sizeof bits);
    odd = !isinf(f) && (bits & 1u) != 0;
    nb = bits - 1;
    memcpy(&below, &nb, sizeof below);
    /* Past FLT_MAX the half-way point to the next power of two reads as inf. */
    halfway(isinf(f) ? (double)below + ldexp(1.0, 103) : ((double)below + (double)f) / 2, odd, lo);
    lo->inclusive = !odd;
    if (isinf(f))
        return;
    nb = bits + 1;
    memcpy(&above, &nb, sizeof above);
    halfway(isinf(above) ? (double)f + ldexp(1.0, 103) : ((double)f + (double)above) / 2, !odd, hi);
    hi->inclusive = !odd;
}

/* ---- candidates and text ---- */

typedef struct {
    uint64_t f; /* floor at the scale 10^-E */
    int exact;
    int present;
} scaled_bound;

static int reads_back(uint64_t cand, const scaled_bound *lo, const bound *blo,
                      const scaled_bound *hi, const bound *bhi)
{
    if (blo->present) {
        int above = cand > lo->f || (blo->inclusive && cand == lo->f && lo->exact);
        if (!above)
            return 0;
    }
    if (bhi->present) {
        int below = bhi->inclusive ? cand <= hi->f : (cand < hi->f || (cand == hi->f && !hi->exact));
        if (!below)
            return 0;
    }
    return 1;
}

/* f / 10^k and (in *r) f % 10^k, 0 <= k <= 19: the double build's k (1..4) by
 * constants, which the compiler turns into multiplications. */
static uint64_t div_pow10(uint64_t f, int k, uint64_t *r)
{
    switch (k) {
    case 1: *r = f % 10u; return f / 10u;
    case 2: *r = f % 100u; return f / 100u;
    case 3: *r = f % 1000u; return f / 1000u;
    case 4: *r = f % 10000u; return f / 10000u;
    case 5: *r = f % 100000u; return f / 100000u;
    default: *r = f % pow10_u64[k]; return f / pow10_u64[k];
    }
}

/* Digits of x >= 1 (f is 18 or 19 digits long: start there). */
static int digit_count(uint64_t x)
{
    int n = x >= pow10_u64[17] ? 18 : 1;
    while (n < 20 && x >= pow10_u64[n])
        n++;
    return n;
}

static size_t put_exponent(char *p, int x)
{
    size_t n = 0;
    p[n++] = 'e';
    p[n++] = x < 0 ? '-' : '+';
    if (x < 0)
        x = -x;
    if (x >= 100)
        p[n++] = (char)('0' + x / 100);
    p[n++] = (char)('0' + x / 10 % 10);
    p[n++] = (char)('0' + x % 10);
    return n;
}

static const char digit_pairs[] =
    "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
    "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
    "8081828384858687888990919293949596979899";

/* The n digits of v < 10^n (leading zeros included) into the n bytes before end,
 * two at a time (32-bit divisions by a constant: multiplications). */
static void put_digits32(char *end, uint32_t v, int n)
{
    for (; n >= 2; n -= 2) {
        uint32_t r = v % 100u;
        v /= 100u;
        end -= 2;
        memcpy(end, digit_pairs + 2 * r, 2);
    }
    if (n == 1)
        end[-1] = (char)('0' + v);
}

/*
 * The 8 digits of v < 10^8 at p, two at a time without divisions: y = v * M / 2^47
 * with M = ceil(2^47 / 10^6) is v / 10^6 in fixed point, off by less than
 * v * 0.65 / 2^47 < 5e-7, below the 1e-6 that separates the fractions of v / 10^6:
 * the integer part is the first pair, and each step keeps the fraction exactly
 * and multiplies it by 100 (the error too: 100^3 * 5e-7 < 1 at the last pair).
 * Checked against printf for all 10^8 values.
 */
static inline void put_digits8(char *p, uint32_t v)
{
    const uint64_t mask = (UINT64_C(1) << 47) - 1;
    uint64_t y = (uint64_t)v * UINT64_C(140737489);
    memcpy(p, digit_pairs + 2 * (y >> 47), 2);
    y = (y & mask) * 100u;
    memcpy(p + 2, digit_pairs + 2 * (y >> 47), 2);
    y = (y & mask) * 100u;
    memcpy(p + 4, digit_pairs + 2 * (y >> 47), 2);
    y = (y & mask) * 100u;
    memcpy(p + 6, digit_pairs + 2 * (y >> 47), 2);
}

/*
 * The text of "%.Pg" for the decimal q (exactly prec digits, prec <= 17) *
 * 10^(x - prec + 1), into out, which has CLI_REAL_TEXT_MAX - 1 bytes: the
 * digits go by fixed-size copies (no call, no loop) that may run past the
 * text into that room.
 */
static size_t put_g(char *out, uint64_t q, int prec, int x)
{
    /* buf[0]: room for the leading zero of 15 digits; the 16-byte copies below read up to
     * dig[31] (the fraction of "d.ddd" starts at most at dig[16]) */
    char buf[48] = {0}, *dig = buf + 1;
    int k = prec;
    size_t n;
    if (prec >= 15) { /* the double build: 8 + 8 digits, and one more for 17 */
        uint32_t hi = (uint32_t)(q / 100000000u);
        put_digits8(dig + prec - 8, (uint32_t)(q % 100000000u));
        if (prec == 17) {
            dig[0] = (char)('0' + hi / 100000000u);
            put_digits8(dig + 1, hi % 100000000u);
        } else
            put_digits8(dig + prec - 16, hi); /* 15 digits: a zero into buf[0] */
    } else if (prec > 8) { /* q < 10^17: the digits above the last eight fit 32 bits */
        put_digits32(dig + prec, (uint32_t)(q % 100000000u), 8);
        put_digits32(dig + prec - 8, (uint32_t)(q / 100000000u), prec - 8);
    } else
        put_digits32(dig + prec, (uint32_t)q, prec);
    while (k > 1 && dig[k - 1] == '0')
        k--; /* %g drops trailing zeros */
    if (x < -4 || x >= prec) {
        out[0] = dig[0];
        out[1] = '.';
        memcpy(out + 2, dig + 1, 16);
        n = k > 1 ? (size_t)k + 1 : 1;
        return n + put_exponent(out + n, x);
    }
    if (x < 0) {
        static const char lead[5] = {'0', '.', '0', '0', '0'}; /* not a string: no NUL */
        memcpy(out, lead, sizeof lead);
        n = (size_t)(1 - x); /* "0." and -x - 1 zeros */
        memcpy(out + n, dig, 17);
        return n + (size_t)k;
    }
    memcpy(out, dig, 17); /* the integer digits, dig[0..x] (x < prec: trailing zeros there are digits) */
    if (k <= x + 1)
        return (size_t)x + 1;
    out[x + 1] = '.';
    memcpy(out + x + 2, dig + x + 1, 16);
    return (size_t)k + 1;
}

static size_t put_special(char *out, double v)
{
    const char *s = isnan(v) ? (signbit(v) ? "-nan" : "nan") : (v < 0 ? "-inf" : "inf");
    size_t n = strlen(s);
    memcpy(out, s, n + 1);
    return n;
}

/*
 * The double build's three floors at once (v = c * 2^q, c >= 2^52): F of v and
 * the floors of its interval's ends b * 2^(q-2), b = 4c - 2 (4c - 1 when the
 * step below is narrow) and 4c + 2, as cli_scaled_floor gives them when it is
 * certain (the bits below the floor are >= b: no integer, exact = 0), by one
 * multiplication: b * T = 4 * (c * T) -+ 2T (or T), integer identities, so the
 * same products.  1, or 0 when any floor is uncertain or out of the usual
 * shifts (then cli_scaled_floor decides each).
 */
static uint64_t take_floor(uint64_t p2, uint64_t p1, uint64_t p0, int r, uint64_t b, int *ok)
{
    int sh = r - 64; /* r in [65, 127]: the floor is within p2:p1 */
    uint64_t mask = (UINT64_C(1) << sh) - 1;
    /* fits (p2 < 2^sh), and the bits below are >= b */
    *ok &= (p2 <= mask) & (((p1 & mask) != 0) | (p0 >= b));
    return (p2 << (64 - sh)) | (p1 >> sh);
}

static int three_floors(uint64_t c, int q, int E, int narrow, uint64_t *f, uint64_t *flo, uint64_t *fhi)
{
    const struct pow10_entry *t;
    uint64_t p0, p1, p2, x0, x1, x2, h1, l1, h2, l2, t0, t1, t2, s0, s1, s2, borrow;
    int r, ok = 1;
    if (E < POW10_MIN || E > POW10_MAX || c < (UINT64_C(1) << 52))
        return 0;
    t = &pow10_table[E - POW10_MIN];
    r = t->s - q;
    if (r < 65 || r + 2 > 127)
        return 0;
    mul64(c, t->lo, &h1, &l1);
    mul64(c, t->hi, &h2, &l2);
    p0 = l1;
    p1 = h1 + l2;
    p2 = h2 + (p1 < l2); /* c * T < 2^181 */
    *f = take_floor(p2, p1, p0, r, c, &ok);
    /* 4 * c * T, and T or 2T to take from it and add to it */
    x0 = p0 << 2;
    x1 = (p1 << 2) | (p0 >> 62);
    x2 = (p2 << 2) | (p1 >> 62);
    t0 = t->lo << 1;
    t1 = (t->hi << 1) | (t->lo >> 63);
    t2 = t->hi >> 63;
    s0 = x0 + t0;
    s1 = x1 + t1;
    s2 = x2 + t2 + (s1 < t1);
    s1 += s0 < t0;
    s2 += s1 == 0 && s0 < t0; /* the carry into s1 went on */
    *fhi = take_floor(s2, s1, s0, r + 2, 4 * c + 2, &ok);
    t0 = narrow ? t->lo : t0; /* selects, not branches: narrow is data */
    t1 = narrow ? t->hi : t1;
    t2 = narrow ? 0 : t2;
    s0 = x0 - t0;
    borrow = x0 < t0;
    s1 = x1 - t1 - borrow;
    borrow = (uint64_t)(x1 < t1) | ((uint64_t)(x1 == t1) & borrow);
    s2 = x2 - t2 - borrow;
    *flo = take_floor(s2, s1, s0, r + 2, narrow ? 4 * c - 1 : 4 * c - 2, &ok);
    return ok;
}

/*
 * The double build's "%.Ng" from three certain floors (three_floors: none is
 * an integer, so F's rounding at half-way goes up, and a candidate reads back
 * exactly when flo < it <= fhi, whichever ends the interval includes).  The
 * three candidates are computed together, without branches on their digits.
 */
static size_t text_double(char *out, uint64_t f, uint64_t flo, uint64_t fhi, int E)
{
    int d19 = f >= pow10_u64[18]; /* f in [10^17, 2 * 10^18): 18 or 19 digits */
    uint64_t f1 = f / 10u, f2 = f / 100u, f3 = f / 1000u, f4 = f / 10000u;
    uint64_t q17 = d19 ? f2 : f1, q16 = d19 ? f3 : f2, q15 = d19 ? f4 : f3;
    uint64_t p17 = d19 ? 100u : 10u, p16 = p17 * 10u, p15 = p17 * 100u;
    uint64_t c15, c16, m15, m16, qd;
    int n, ok15, ok16, x = E + 17 + d19;
    q17 += f - q17 * p17 >= p17 / 2;
    q16 += f - q16 * p16 >= p16 / 2;
    q15 += f - q15 * p15 >= p15 / 2;
    c15 = q15 * p15;
    c16 = q16 * p16;
    ok15 = (c15 > flo) & (c15 <= fhi);
    ok16 = (c16 > flo) & (c16 <= fhi) & (ok15 ^ 1);
    /* the first that reads back: 15 digits, else 16, else 17 (masks: the outcome is data) */
    m15 = (uint64_t)0 - (uint64_t)ok15;
    m16 = (uint64_t)0 - (uint64_t)ok16;
    qd = (q15 & m15) | (q16 & m16) | (q17 & ~(m15 | m16));
    n = 17 - 2 * ok15 - ok16;
    if (qd == pow10_u64[n]) { /* rounded up to one digit more */
        qd /= 10;
        x++;
    }
    return put_g(out, qd, n, x);
}

/* The double build's common case, a normal value with certain floors, first and
 * alone (no frame for the general path's bounds): 1 with the length, or 0. */
static int text_fast(char *out, double v, size_t *len)
{
    const uint64_t m52 = (UINT64_C(1) << 52) - 1;
    uint64_t bits, f, flo, fhi;
    int be, q, E;
    size_t n = 0;
    memcpy(&bits, &v, sizeof bits);
    be = (int)((bits >> 52) & 0x7ffu);
    if (be == 0 || be == 0x7ff)
        return 0; /* zero, subnormal, inf, nan */
    q = be - 1075;
    E = floor_log10_pow2(52 + q) - 17; /* c has 53 bits */
    if (!three_floors((bits & m52) | (m52 + 1), q, E, (bits & m52) == 0 && be > 1, &f, &flo, &fhi))
        return 0;
    if ((bits >> 63) != 0)
        out[n++] = '-';
    n += text_double(out + n, f, flo, fhi, E);
    out[n] = '\0';
    *len = n;
    return 1;
}

size_t cli_real_text(char *out, double v, cli_readback mode)
{
    int nmin = mode == CLI_READBACK_FLOAT ? 6 : 15, nmax = mode == CLI_READBACK_FLOAT ? 9 : 17;
    uint64_t c, f;
    int q, narrow, E, d, n, exact;
    size_t len = 0;
    bound blo, bhi;
    scaled_bound slo, shi;
    if (mode == CLI_READBACK_DOUBLE && text_fast(out, v, &len))
        return len;
    if (!isfinite(v))
        return put_special(out, v);
    if (v == 0.0) {
        memcpy(out, "0", 2);
        return 1;
    }
    if (v < 0) {
        out[len++] = '-';
        v = -v;
    }
    decompose(v, &c, &q, &narrow);
    E = floor_log10_pow2(bit_length(c) - 1 + q) - 17;
    if (mode == CLI_READBACK_FLOAT)
        float_interval(v, &blo, &bhi);
    else
        double_interval(v, &blo, &bhi);
    slo.present = blo.present;
    shi.present = bhi.present;
    {
        f = cli_scaled_floor(c, q, E, &exact);
        if (blo.present)
            slo.f = cli_scaled_floor(blo.b, blo.e, E, &slo.exact);
        if (bhi.present)
            shi.f = cli_scaled_floor(bhi.b, bhi.e, E, &shi.exact);
    }
    d = digit_count(f);
    for (n = nmin; n <= nmax; n++) {
        uint64_t pw, qd, r, half;
        if (d - n < 0 || d - n > 19)
            break; /* f has 18..20 digits and n <= 17: never (pow10_u64 has 10^0..10^19) */
        pw = pow10_u64[d - n], qd = div_pow10(f, d - n, &r), half = pw / 2;
        int x = E + d - 1;
        if (r > half || (r == half && (!exact || (qd & 1) != 0)))
            qd++;
        if (n == nmax || reads_back(qd * pw, &slo, &blo, &shi, &bhi)) {
            if (qd == pow10_u64[n]) {
                qd /= 10;
                x++;
            }
            len += put_g(out + len, qd, n, x);
            break;
        }
    }
    out[len] = '\0';
    return len;
}
