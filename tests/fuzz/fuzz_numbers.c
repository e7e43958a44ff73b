/*
 * fuzz_numbers.c - the number parsers and printers of src/io/numtext.c,
 * which every value on the command line and in every CSV field goes through.
 *
 * Any string: a parser accepts it only with a finite value that fits the
 * build's precision (reals) or lies in the asked range (integers); printing
 * never writes past the buffer and never reports success for a cut value.
 */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <float.h>
#include <limits.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "fuzz.h"
#include "cli.h"

#define TEXT_MAX 512

/* Print v into a buffer of cap bytes (inside a larger one, to catch overruns). */
static void check_put(double v, long lv, uint64_t uv, size_t cap)
{
    char buf[96];
    size_t pos = 0;
    int rc;
    memset(buf, 'X', sizeof buf);
    rc = cli_put_real(buf, cap, &pos, v);
    if (rc == 0)
        rc = cli_put_str(buf, cap, &pos, ",");
    if (rc == 0)
        rc = cli_put_long(buf, cap, &pos, lv);
    if (rc == 0)
        rc = cli_put_u64(buf, cap, &pos, uv);
    fuzz_check(pos < cap && buf[pos] == '\0' && strlen(buf) == pos);
    fuzz_check(buf[cap] == 'X');
    if (rc == 0)
        fuzz_check(strchr(buf, ',') != NULL);
}

/*
 * The real parser's verdict r (and value v when r is OK) agrees with what the
 * text is, seen through strtod directly: only blank text is empty; a syntax
 * verdict means strtod cannot read the whole text; an accepted text is one
 * strtod reads whole, to v (the same value and sign); and a text strtod reads whole to a
 * finite value the build can hold is accepted.  The phrase the messages
 * quote names the verdict: "is a number" for OK alone, never the fallback
 * for a value outside the enum.
 */
static void check_real_verdict(const char *text, cli_num r, double v)
{
    const char *phrase = cli_num_phrase(r), *end_ok;
    char *end;
    double w;
    int whole;
    size_t blanks = strspn(text, " \t");
    fuzz_check(phrase != NULL && strncmp(phrase, "is ", 3) == 0 && strcmp(phrase, "is bad") != 0);
    fuzz_check((r == CLI_NUM_OK) == (strcmp(phrase, "is a number") == 0));
    fuzz_check((r == CLI_NUM_EMPTY) == (text[blanks] == '\0'));
    if (r == CLI_NUM_EMPTY)
        return;
    w = strtod(text, &end);
    end_ok = end + strspn(end, " \t");
    whole = end != text && *end_ok == '\0';
    if (r == CLI_NUM_SYNTAX)
        fuzz_check(!whole);
    if (r == CLI_NUM_OK)
        fuzz_check(whole && w == v && !signbit(w) == !signbit(v));
#ifdef SWARMIK_REAL_FLOAT
    if (whole && isfinite(w) && fabs(w) <= (double)FLT_MAX)
#else
    if (whole && isfinite(w))
#endif
        fuzz_check(r == CLI_NUM_OK);
}

/*
 * The id parser's verdict against strtoull: accepted exactly when the text is
 * blanks, digits and blanks whose value fits 64 bits, with strtoull's value; out of
 * range exactly for such digits that do not fit; else empty (blanks only) or not a
 * number.
 */
static void check_u64_verdict(const char *text)
{
    uint64_t v = 0;
    cli_num r = cli_parse_u64(text, &v);
    size_t b = strspn(text, " \t"), nd = strspn(text + b, "0123456789");
    unsigned long long ref;
    if (nd == 0 || text[b + nd + strspn(text + b + nd, " \t")] != '\0') {
        fuzz_check(r == (text[b] == '\0' ? CLI_NUM_EMPTY : CLI_NUM_SYNTAX));
        return;
    }
    errno = 0;
    ref = strtoull(text + b, NULL, 10);
#if ULLONG_MAX == UINT64_MAX
    if (errno == ERANGE)
        fuzz_check(r == CLI_NUM_RANGE);
    else
        fuzz_check(r == CLI_NUM_OK && v == ref);
#else
    (void)ref;
#endif
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char text[TEXT_MAX + 1];
    size_t n = size < TEXT_MAX ? size : TEXT_MAX;
    double v = 0;
    long lv = 0;
    uint64_t uv = 0;
    cli_num r;
    memcpy(text, data, n);
    text[n] = '\0';
    r = cli_parse_real(text, &v);
    if (r == CLI_NUM_OK) {
        fuzz_check(isfinite(v));
#ifdef SWARMIK_REAL_FLOAT
        fuzz_check(fabs(v) <= (double)FLT_MAX);
#endif
    }
    check_real_verdict(text, r, v);
    if (r != CLI_NUM_OK)
        v = 0;
    r = cli_parse_long(text, -1000, SWARMIK_MAX_ITERATIONS, &lv);
    if (r == CLI_NUM_OK)
        fuzz_check(lv >= -1000 && lv <= SWARMIK_MAX_ITERATIONS);
    else
        lv = 0;
    if (cli_parse_u64(text, &uv) == CLI_NUM_OK)
        fuzz_check(text[strspn(text, " \t")] >= '0' && text[strspn(text, " \t")] <= '9');
    check_u64_verdict(text);
    check_put(v, lv, uv, 1 + (size > 0 ? data[0] % 64 : 0));
    return 0;
}
