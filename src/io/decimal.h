/*
 * decimal.h - decimal text to double, correctly rounded, without strtod for
 * the common case.
 *
 * The CLI reads numbers with strtod (numtext.c: cli_parse_real).  This is its
 * fast path: a plain decimal number - blanks, an optional sign, at most 19
 * significant digits with an optional point, an optional exponent, blanks -
 * whose last digit's place is 10^-290 or above (so every number above 1e-271)
 * and whose value is a finite double is converted here, to the double strtod
 * gives (round to nearest, ties to even).  For
 * everything else (more digits, hex, inf, nan, junk, values near the ends of
 * the range, and the rare value too close to half-way between two doubles to
 * decide from 128 bits of 10^q) it declines and the caller uses strtod.
 */
#ifndef SWARMIK_CLI_DECIMAL_H
#define SWARMIK_CLI_DECIMAL_H

/*
 * The whole of s as a number: 1 and *v set when the fast path decides it
 * (then *v is exactly strtod(s, NULL), -0 included, and strtod would end at
 * the trailing blanks without ERANGE); 0 when strtod must decide (*v untouched).
 */
int cli_decimal_fast(const char *s, double *v);

#endif
