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

/* Where the compiler takes them: the fast path in one function (no calls, a
 * small frame), the general path apart from it. */
#if defined(__GNUC__)
#define SHORTEST_INLINE __attribute__((always_inline)) inline
#define SHORTEST_NOINLINE __attribute__((noinline))
#else
#define SHORTEST_INLINE inline
#define SHORTEST_NOINLINE
#endif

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
    lo->inclusive = hi->inclusive = 0; /* read only when present; -O3's flow analysis cannot see that */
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

static const char digit_pairs[] =
    "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
    "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
    "8081828384858687888990919293949596979899";

static size_t put_exponent(char *p, int x)
{
    unsigned e = (unsigned)(x < 0 ? -x : x); /* |x| <= 324 */
    p[0] = 'e';
    p[1] = x < 0 ? '-' : '+';
    if (e >= 100) {
        p[2] = (char)('0' + e / 100);
        memcpy(p + 3, digit_pairs + 2 * (e % 100), 2);
        return 5;
    }
    memcpy(p + 2, digit_pairs + 2 * e, 2);
    return 4;
}

/*
 * The 8 decimal digits of v < 10^8 (leading zeros included) as the values 0..9
 * of the bytes of a word, the LAST digit in the lowest byte, by splitting lanes
 * in place: v into two 4-digit halves (32-bit lanes), each into two pairs
 * (16-bit lanes), each pair into two digits (8-bit lanes).  A lane n becomes
 * n mod m + (n / m) * 2^b as n + (n / m) * (2^b - m); the quotients come from a
 * multiplication by a reciprocal and a shift: n * 10486 >> 20 is n / 100 for
 * n < 10^4 (the error, n * 2.3e-7, stays below the 0.01 between the
 * quotient's steps) and n * 103 >> 10 is n / 10 for n < 100; the products stay
 * inside their lanes, and the mask drops the bits a higher lane shifts into a
 * lower one.  The word lets the caller count trailing zero digits at once (its
 * low zero bytes).
 */
static SHORTEST_INLINE uint64_t digits8(uint32_t v)
{
    uint64_t x = v + (uint64_t)(v / 10000u) * ((UINT64_C(1) << 32) - 10000u);
    uint64_t y = x + (((x * 10486u) >> 20) & UINT64_C(0x0000007f0000007f)) * ((1u << 16) - 100u);
    return y + (((y * 103u) >> 10) & UINT64_C(0x000f000f000f000f)) * ((1u << 8) - 10u);
}

uint64_t cli_digits8(uint32_t v)
{
    return digits8(v);
}

/* The bytes of w in the other order (digits8's last digit becomes the highest byte). */
static SHORTEST_INLINE uint64_t byte_swap(uint64_t w)
{
#if defined(__GNUC__) && !defined(SHORTEST_PORTABLE)
    return __builtin_bswap64(w);
#else
    uint64_t r = 0;
    int i;
    for (i = 0; i < 8; i++)
        r |= ((w >> (8 * i)) & 0xffu) << (56 - 8 * i);
    return r;
#endif
}

/* Zero bytes below the lowest nonzero byte of w != 0. */
static int low_zero_bytes(uint64_t w)
{
#if defined(__GNUC__) && !defined(SHORTEST_PORTABLE)
    return __builtin_ctzll(w) / 8; /* unsigned long long: at least 64 bits, w fits */
#else
    return trailing_zeros(w) / 8;
#endif
}

/* The 8 bytes of w at p, its lowest byte first (one store where bytes are
 * little-endian; the portable build tests the other way). */
static void store8(char *p, uint64_t w)
{
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__ && !defined(SHORTEST_PORTABLE)
    memcpy(p, &w, 8);
#else
    int i;
    for (i = 0; i < 8; i++)
        p[i] = (char)(w >> (8 * i));
#endif
}

/* w with the byte '.' inserted at byte s / 8 (s = 0, 8, .., 56): the bytes
 * from there up move one byte higher, the highest drops out. */
static uint64_t insert_point(uint64_t w, int s)
{
    uint64_t below = (UINT64_C(1) << s) - 1;
    return (w & below) | ((uint64_t)'.' << s) | ((w << 8) & (~below << 8));
}

/*
 * The text of "%.Pg" for the 17-digit decimal q * 10^(x - 16), q in
 * [10^16, 10^17): P digits (P <= 17) with the rest zeros, so that every
 * precision shares one layout (no offsets, no branch on P).  The digits are
 * built in registers and stored at their final places, a few fixed-size stores
 * that may run past the text (out has CLI_REAL_TEXT_MAX - 1 bytes); nothing is
 * read back from memory.
 */
static SHORTEST_INLINE size_t put_g(char *out, uint64_t q, int prec, int x)
{
    const uint64_t ascii = UINT64_C(0x3030303030303030);
    uint64_t hi = q / 100000000u; /* < 10^9 */
    uint32_t d0 = (uint32_t)(q / UINT64_C(10000000000000000)); /* from q: in parallel with hi */
    uint64_t w1 = digits8((uint32_t)(hi - (uint64_t)d0 * 100000000u));
    uint64_t w2 = digits8((uint32_t)(q - hi * 100000000u));
    /* %g drops trailing zeros: digits 1..8 are w1's bytes, 9..16 w2's, the last
     * ones lowest; d0 != 0 */
    int k = 17 - (w2 != 0 ? low_zero_bytes(w2) : w1 != 0 ? 8 + low_zero_bytes(w1) : 16);
    size_t n;
    w1 = byte_swap(w1) + ascii; /* the first digit lowest: the order of the text */
    w2 = byte_swap(w2) + ascii;
    out[0] = (char)('0' + d0);
    if ((unsigned)x < 8u && x < prec) { /* the commonest: the point within w1 */
        store8(out + 1, insert_point(w1, 8 * x));
        store8(out + 9, (w2 << 8) | (w1 >> 56));
        out[17] = (char)(w2 >> 56);
        return k <= x + 1 ? (size_t)x + 1 : (size_t)k + 1;
    }
    if (x < -4 || x >= prec) {
        out[1] = '.';
        store8(out + 2, w1);
        store8(out + 10, w2);
        n = k > 1 ? (size_t)k + 1 : 1;
        return n + put_exponent(out + n, x);
    }
    if (x < 0) {
        static const char lead[5] = {'0', '.', '0', '0', '0'}; /* not a string: no NUL */
        n = (size_t)(1 - x); /* "0." and -x - 1 zeros */
        memcpy(out, lead, sizeof lead); /* over out[0] */
        out[n] = (char)('0' + d0);
        store8(out + n + 1, w1);
        store8(out + n + 9, w2);
        return n + (size_t)k;
    }
    if (x == 16) { /* 17 integer digits (prec 17), no point */
        store8(out + 1, w1);
        store8(out + 9, w2);
        return 17;
    }
    {
        /* x in [8, 16) here (or [0, 8) for a short prec): the point goes
         * after digit x, byte x of w1:w2 */
        int low = x < 8;
        uint64_t p = insert_point(low ? w1 : w2, 8 * (x & 7));
        store8(out + 1, low ? p : w1);
        store8(out + 9, low ? (w2 << 8) | (w1 >> 56) : p);
        out[17] = (char)(w2 >> 56);
        return k <= x + 1 ? (size_t)x + 1 : (size_t)k + 1;
    }
}

static size_t put_special(char *out, double v)
{
    const char *s = isnan(v) ? (signbit(v) ? "-nan" : "nan") : (v < 0 ? "-inf" : "inf");
    size_t n = strlen(s);
    memcpy(out, s, n + 1);
    return n;
}

/*
 * The double build's common case, a normal v = c * 2^q (c >= 2^52), settled by
 * one product.  With T = ceil(10^-E * 2^s) and k = 128 - s + q (3..11: c * 2^k
 * fits 64 bits), the 192-bit P = (c * 2^k) * T is v * 10^-E * 2^128 plus less
 * than c * 2^k < 2^64, so W = floor(P / 2^64) is X = v * 10^-E in 64.64 fixed
 * point within 1 unit: its high word is F, no shift needed.  The half-steps to
 * the neighbours, 10^-E * 2^s * 2^(k-65) at that scale (half of it below a
 * power of two, where the step below is narrow), are T.hi * 2^(k-1) (2^(k-2))
 * within 2^10 units.  So X and the ends of the interval of reals that read back
 * to v are W, W + D and W - D within 2^11 units: when each one's fraction word
 * stays 2^12 units from an integer, its floor is its high word, certain, and it
 * is no integer (the ends then need no inclusive or exclusive rule, F no
 * rounding tie).  Otherwise (about 2^-50 of the values) 0: the general path
 * decides.  k is 5..8 for every normal double (the table's s and E by be).
 */
static SHORTEST_INLINE int floors_fast(uint64_t bits, int *E, uint64_t *f, uint64_t *flo, uint64_t *fhi)
{
    const uint64_t m52 = (UINT64_C(1) << 52) - 1, edge = UINT64_C(1) << 12;
    const struct pow10_entry *t;
    uint64_t c, h1, l1, h2, l2, fr, xh, xl, dh, dl, nh, nl, hl, ll;
    unsigned be = (unsigned)(bits >> 52) & 0x7ffu, idx;
    int k;
    if (be - 1u >= 0x7feu)
        return 0; /* zero, subnormal, inf, nan */
    /* E - POW10_MIN = floor_log10_pow2(be - 1023) - 17 - POW10_MIN, folded into one
     * positive sum (be >= 1): no sign extension before the table's address */
    idx = (be * 78913u + 4206657u) >> 18;
    if (idx > (unsigned)(POW10_MAX - POW10_MIN))
        return 0; /* never for a normal double (E is -325..290) */
    t = &pow10_table[idx];
    k = 128 - t->s + (int)be - 1075;
    if (k < 3 || k > 11)
        return 0;
    c = ((bits & m52) | (m52 + 1)) << k;
    mul64(c, t->lo, &h1, &l1);
    mul64(c, t->hi, &h2, &l2);
    fr = l2 + h1;
    *f = h2 + (fr < h1);
    /* T.hi * 2^k, 128 bits; the half-step is half of it, a quarter below a power of two */
    xl = t->hi << k;
    xh = t->hi >> (64 - k);
    dl = (xl >> 1) | (xh << 63);
    dh = xh >> 1;
    hl = fr + dl;
    *fhi = *f + dh + (hl < dl);
    if ((bits & m52) == 0 && be > 1) { /* rare: a power of two */
        nl = (xl >> 2) | (xh << 62);
        nh = xh >> 2;
    } else {
        nl = dl;
        nh = dh;
    }
    ll = fr - nl;
    *flo = *f - nh - (fr < nl);
    /* each fraction 2^12 units or more from an integer */
    if (fr + edge < 2 * edge || hl + edge < 2 * edge || ll + edge < 2 * edge)
        return 0;
    *E = (int)idx + POW10_MIN;
    return 1;
}

/*
 * The double build's "%.Ng" from certain floors (floors_fast): the first of 15,
 * 16, 17 digits whose rounding of v lies in (flo, fhi].  F has 18 or 19 digits
 * and v is no integer at this scale (no ties), so rounding to the first m of
 * them is (F + 5 * 10^j) / 10^(j+1) with j = digits - m - 1, half up.  The
 * candidates are computed together, without branches on their digits.
 */
static SHORTEST_INLINE int text_fast(char *out, double v, size_t *len)
{
    uint64_t bits, f, flo, fhi, m19, a1, a2, a3, a4, q17, q16, q15, p16, width, qd;
    int E, x, ok15, ok16, n;
    size_t sign;
    memcpy(&bits, &v, sizeof bits);
    if (!floors_fast(bits, &E, &f, &flo, &fhi))
        return 0;
    /* masks, not branches: which length wins is data (the compiler turns
     * conditional expressions here into jumps that mispredict).  F's roundings
     * to 17, 16, 15 digits are a1, a2, a3 (18 digits) or a2, a3, a4 (19), all
     * from F at once (none waits for the digit count) */
    m19 = (uint64_t)0 - (uint64_t)(f >= pow10_u64[18]);
    a1 = (f + 5u) / 10u;
    a2 = (f + 50u) / 100u;
    a3 = (f + 500u) / 1000u;
    a4 = (f + 5000u) / 10000u;
    q17 = a1 ^ ((a1 ^ a2) & m19);
    q16 = a2 ^ ((a2 ^ a3) & m19);
    q15 = a3 ^ ((a3 ^ a4) & m19);
    p16 = 100u + (900u & m19); /* F's units in a unit of the 16th digit */
    width = fhi - flo; /* flo < c <= fhi: c - flo - 1 < width, unsigned */
    ok15 = q15 * p16 * 10u - flo - 1 < width;
    ok16 = q16 * p16 - flo - 1 < width;
    /* as 17 digits, the shorter candidates with zeros appended (put_g); 15
     * digits win over 16 */
    qd = q17 ^ ((q17 ^ q16 * 10u) & ((uint64_t)0 - (uint64_t)ok16));
    qd = qd ^ ((qd ^ q15 * 100u) & ((uint64_t)0 - (uint64_t)ok15));
    n = 17 - (ok15 | ok16) - ok15;
    x = E + 17 + (int)(m19 & 1);
    if (qd == pow10_u64[17]) { /* rare: rounded up to one digit more */
        qd = pow10_u64[16];
        x++;
    }
    out[0] = '-'; /* kept or written over: the sign is data, no branch */
    sign = (size_t)(bits >> 63);
    *len = sign + put_g(out + sign, qd, n, x);
    out[*len] = '\0';
    return 1;
}

/* Every other value and the float build: each end's floor by cli_scaled_floor,
 * each length in turn.  Kept out of line, so that the fast path's frame stays
 * small. */
static SHORTEST_NOINLINE size_t text_general(char *out, double v, cli_readback mode)
{
    int nmin = mode == CLI_READBACK_FLOAT ? 6 : 15, nmax = mode == CLI_READBACK_FLOAT ? 9 : 17;
    uint64_t c, f;
    int q, narrow, E, d, n, exact;
    size_t len = 0;
    bound blo, bhi;
    scaled_bound slo, shi;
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
            len += put_g(out + len, qd * pow10_u64[17 - n], n, x);
            break;
        }
    }
    out[len] = '\0';
    return len;
}

size_t cli_real_text(char *out, double v, cli_readback mode)
{
    size_t len;
    if (mode == CLI_READBACK_DOUBLE && text_fast(out, v, &len))
        return len;
    return text_general(out, v, mode);
}
