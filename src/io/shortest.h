/*
 * shortest.h - the CLI's numbers as text, without printf or strtod.
 *
 * The CLI has always written a real as the first of "%.15g", "%.16g",
 * "%.17g" that strtod reads back to the same double ("%.6g" .. "%.9g" read
 * back through (float)strtod in the REAL=float build).  This module writes
 * exactly those bytes from exact integer arithmetic: one 128-bit fixed-point
 * multiplication scales the value (and the two ends of the interval of reals
 * that read back to it) to an 18-19 digit integer; every candidate length is
 * then a division by a power of ten and two integer comparisons.
 */
#ifndef SWARMIK_CLI_SHORTEST_H
#define SWARMIK_CLI_SHORTEST_H

#include <stddef.h>
#include <stdint.h>

/* Bytes of out cli_real_text uses: the text, at most CLI_REAL_TEXT_LEN bytes
 * ("-1.2345678901234567e-308"), its NUL, and room the digits' fixed-size
 * copies may run into past the text. */
#define CLI_REAL_TEXT_LEN 24
#define CLI_REAL_TEXT_MAX 48

/* How the written text is read back (the build's precision). */
typedef enum {
    CLI_READBACK_DOUBLE, /* 15..17 digits, strtod gives back v */
    CLI_READBACK_FLOAT   /* 6..9 digits, (float)strtod gives back (float)v */
} cli_readback;

/*
 * Writes v into out (CLI_REAL_TEXT_MAX bytes) as "%.Ng" would for the
 * smallest N of the read-back mode whose text reads back (the largest N
 * unconditionally), -0 as "0", inf/nan as printf spells them.  Returns the
 * length written (without the NUL).
 */
size_t cli_real_text(char *out, double v, cli_readback mode);

/*
 * The exact scaling behind it, for the tests: floor(b * 2^e * 10^-E) with
 * *exact set when that product is an integer.  E in [cli_pow10_min(),
 * cli_pow10_max()]; saturates at UINT64_MAX when the floor does not fit.
 * cli_scaled_floor_slow() decides with multi-word integers only.
 */
uint64_t cli_scaled_floor(uint64_t b, int e, int E, int *exact);
uint64_t cli_scaled_floor_slow(uint64_t b, int e, int E, int *exact);
int cli_pow10_min(void);
int cli_pow10_max(void);
/* The table entry for 10^-E: ceil(10^-E * 2^s) = hi * 2^64 + lo. */
void cli_pow10_entry(int E, uint64_t *hi, uint64_t *lo, int *s);

/* The 8 decimal digits of v < 10^8 as the bytes of a word (values 0..9), the
 * last digit in the lowest byte: the digit code of the fast path, for the tests. */
uint64_t cli_digits8(uint32_t v);

/* a * b = hi * 2^64 + lo (decimal.c shares the table and this product). */
void cli_mul64(uint64_t a, uint64_t b, uint64_t *hi, uint64_t *lo);

#endif
