/* numtext.c - strict number parsing and the number text of the output (see numtext.h). */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <float.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "decimal.h"
#include "numtext.h"
#include "shortest.h"

const char *cli_num_phrase(cli_num r)
{
    switch (r) {
    case CLI_NUM_OK: return "is a number";
    case CLI_NUM_EMPTY: return "is empty";
    case CLI_NUM_SYNTAX: return "is not a number";
    case CLI_NUM_NOTFINITE: return "is not a finite number";
    case CLI_NUM_RANGE: return "is out of range";
    case CLI_NUM_FLOAT: return "is out of range for float (at most 3.40282347e+38)";
    }
    return "is bad";
}

static int blank(char c)
{
    return c == ' ' || c == '\t';
}

/* Skip blanks; 1 when only blanks remain. */
static int only_blanks(const char *s)
{
    while (blank(*s))
        s++;
    return *s == '\0';
}

/* Letters strtod would take as nan/inf: reported as not finite, not as junk. */
static int names_nonfinite(const char *s)
{
    while (blank(*s))
        s++;
    if (*s == '+' || *s == '-')
        s++;
    return (s[0] == 'n' || s[0] == 'N' || s[0] == 'i' || s[0] == 'I');
}

cli_num cli_parse_real(const char *s, double *out)
{
    char *end;
    double v;
    if (s == NULL)
        return CLI_NUM_EMPTY;
    /* Most numbers: strtod's value without strtod (decimal.c), ~10x faster. */
    if (cli_decimal_fast(s, &v)) {
#ifdef SWARMIK_REAL_FLOAT
        if (fabs(v) > (double)FLT_MAX)
            return CLI_NUM_FLOAT;
#endif
        *out = v;
        return CLI_NUM_OK;
    }
    if (only_blanks(s))
        return CLI_NUM_EMPTY;
    errno = 0;
    v = strtod(s, &end);
    if (end == s || !only_blanks(end))
        return names_nonfinite(s) ? CLI_NUM_NOTFINITE : CLI_NUM_SYNTAX;
    if (!isfinite(v) || (errno == ERANGE && fabs(v) > 1.0))
        return CLI_NUM_NOTFINITE;
#ifdef SWARMIK_REAL_FLOAT
    if (fabs(v) > (double)FLT_MAX)
        return CLI_NUM_FLOAT;
#endif
    *out = v;
    return CLI_NUM_OK;
}

cli_num cli_parse_long(const char *s, long min, long max, long *out)
{
    char *end;
    long v;
    if (s == NULL || only_blanks(s))
        return CLI_NUM_EMPTY;
    errno = 0;
    v = strtol(s, &end, 10);
    if (end == s || !only_blanks(end))
        return CLI_NUM_SYNTAX;
    if (errno == ERANGE || v < min || v > max)
        return CLI_NUM_RANGE;
    *out = v;
    return CLI_NUM_OK;
}

cli_num cli_parse_u64(const char *s, uint64_t *out)
{
    const char *p = s, *first;
    uint64_t v = 0;
    size_t n;
    if (s == NULL)
        return CLI_NUM_EMPTY;
    while (blank(*p))
        p++;
    if (*p == '\0')
        return CLI_NUM_EMPTY;
    /* digits only (no sign: "-1" is no id), every one read, then only blanks */
    if (*p < '0' || *p > '9')
        return CLI_NUM_SYNTAX;
    while (*p == '0')
        p++;
    /* Past 20 digits v wraps: the count tells, and the text of 2^64-1 decides 20 of them. */
    for (first = p; *p >= '0' && *p <= '9'; p++)
        v = v * 10 + (unsigned)(*p - '0');
    n = (size_t)(p - first);
    if (!only_blanks(p))
        return CLI_NUM_SYNTAX;
    if (n > 20 || (n == 20 && memcmp(first, "18446744073709551615", 20) > 0))
        return CLI_NUM_RANGE;
    *out = v;
    return CLI_NUM_OK;
}

int cli_parse_seed(const char *arg, uint64_t *seed, char *err, size_t errlen)
{
    if (cli_parse_u64(arg, seed) == CLI_NUM_OK)
        return 0;
    snprintf(err, errlen, "--seed '%.40s': expected an integer from 0 to 2^64-1", arg);
    return -1;
}

/* The build's own precision: a value read back must be the value written. */
#ifdef SWARMIK_REAL_FLOAT
#define READBACK CLI_READBACK_FLOAT
#else
#define READBACK CLI_READBACK_DOUBLE
#endif

/* Append n bytes of s and a NUL; -1 (buf as it was, NUL at *pos) when they do not fit. */
static int put_bytes(char *buf, size_t cap, size_t *pos, const char *s, size_t n)
{
    if (*pos >= cap)
        return -1;
    if (n >= cap - *pos) {
        buf[*pos] = '\0';
        return -1;
    }
    memcpy(buf + *pos, s, n);
    *pos += n;
    buf[*pos] = '\0';
    return 0;
}

/* Near the end of buf: through a buffer of its own, then only if it fits.  Out
 * of line, so that cli_put_real's common case needs no frame for it. */
#if defined(__GNUC__)
__attribute__((noinline))
#endif
static int put_real_near_end(char *buf, size_t cap, size_t *pos, double v)
{
    char tmp[CLI_REAL_TEXT_MAX];
    size_t n = cli_real_text(tmp, v, READBACK);
    return put_bytes(buf, cap, pos, tmp, n);
}

int cli_put_real(char *buf, size_t cap, size_t *pos, double v)
{
    size_t p = *pos;
    /* The fewest digits that read back to the same value (shortest.c), so a
     * 1e-9 m answer survives the CSV and short values stay short; written in
     * place when the room it needs is there (rows have kilobytes of it). */
    if (p < cap && cap - p > CLI_REAL_TEXT_MAX) {
        *pos = p + cli_real_text(buf + p, v, READBACK);
        return 0;
    }
    return put_real_near_end(buf, cap, pos, v);
}

int cli_put_str(char *buf, size_t cap, size_t *pos, const char *s)
{
    /* Byte by byte: separators and short words, no strlen and memcpy calls. */
    size_t p = *pos;
    if (p >= cap)
        return -1;
    for (; *s != '\0'; s++) {
        if (p + 1 >= cap) {
            buf[*pos] = '\0';
            return -1;
        }
        buf[p++] = *s;
    }
    buf[p] = '\0';
    *pos = p;
    return 0;
}

/* Decimal digits of v into out (room for 20), no printf (these run for every
 * field of every row): the count first, then the digits from the last, in place. */
static size_t u64_text(char *out, uint64_t v)
{
    uint64_t rest = v;
    size_t n = 1, k;
    while (n < 20 && rest >= 10) {
        rest /= 10;
        n++;
    }
    for (k = n; k > 0; k--) {
        out[k - 1] = (char)('0' + v % 10);
        v /= 10;
    }
    return n;
}

/* An integer's text: in place when the room is there (as cli_put_real). */
static int put_integer(char *buf, size_t cap, size_t *pos, int negative, uint64_t m)
{
    char tmp[24];
    size_t n = 0;
    if (*pos < cap && cap - *pos > sizeof tmp) {
        char *p = buf + *pos;
        if (negative)
            p[n++] = '-';
        n += u64_text(p + n, m);
        p[n] = '\0';
        *pos += n;
        return 0;
    }
    if (negative)
        tmp[n++] = '-';
    n += u64_text(tmp + n, m);
    return put_bytes(buf, cap, pos, tmp, n);
}

int cli_put_u64(char *buf, size_t cap, size_t *pos, uint64_t v)
{
    return put_integer(buf, cap, pos, 0, v);
}

int cli_put_long(char *buf, size_t cap, size_t *pos, long v)
{
    /* The magnitude as unsigned: -LONG_MIN does not fit a long. */
    unsigned long m = v < 0 ? (unsigned long)(-(v + 1)) + 1u : (unsigned long)v;
    return put_integer(buf, cap, pos, v < 0, (uint64_t)m);
}
