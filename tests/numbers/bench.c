/*
 * bench.c - ns per number of cli_real_text (src/io/shortest.c), beside a
 * reference build of the same function from an earlier commit when there is
 * one (make bench-numbers).
 *
 *   bench_numbers [-r REPS] [FILE]
 *
 * The values: every real of FILE (CSV, e.g. a `solve --solver hybrid` output:
 * angles, positions, errors, times; integers and words are skipped), finite
 * random bit patterns, and random values of the CLI's range (2^-60 .. 2^20).
 * Each set is formatted REPS times by the code under test and by the
 * reference in turn (A B A B ...), so a ratio is measured while the machine is
 * the same; the figure of each is its fastest pass, the ratio the median of
 * the passes' ratios.  The reference must write the same bytes: any
 * difference is reported and the exit status is 1.
 */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "shortest.h"

#ifdef BENCH_REF
/* mk/numbers.mk builds the reference's shortest.c with its names prefixed */
size_t ref_cli_real_text(char *out, double v, cli_readback mode);
#endif

#define MAX_VALUES 200000
#define MAX_REPS 101

typedef size_t (*text_fn)(char *, double, cli_readback);

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

#include "splitmix64.h" /* the values' own stream */

/* The reals of a CSV file: fields that strtod takes whole and that hold a '.' or an 'e'. */
static size_t read_reals(const char *path, double *v, size_t cap)
{
    FILE *in = fopen(path, "r");
    char line[4096];
    size_t n = 0;
    if (in == NULL) {
        perror(path);
        exit(2);
    }
    while (n < cap && fgets(line, sizeof line, in) != NULL) {
        char *field = line, *end;
        while (n < cap && field != NULL) {
            char *comma = strchr(field, ',');
            size_t len;
            if (comma != NULL)
                *comma = '\0';
            len = strcspn(field, "\r\n");
            field[len] = '\0';
            if (strpbrk(field, ".e") != NULL) {
                double x = strtod(field, &end);
                if (end != field && *end == '\0')
                    v[n++] = x;
            }
            field = comma != NULL ? comma + 1 : NULL;
        }
    }
    fclose(in);
    return n;
}

static double from_bits(uint64_t b)
{
    double d;
    memcpy(&d, &b, sizeof d);
    return d;
}

/* Seconds for one pass over v; the lengths' sum into *sink keeps the calls. */
static double pass(text_fn fn, const double *v, size_t n, cli_readback mode, size_t *sink)
{
    char out[CLI_REAL_TEXT_MAX];
    size_t i, s = 0;
    double t0 = now();
    for (i = 0; i < n; i++)
        s += fn(out, v[i], mode) + (unsigned char)out[0];
    *sink += s;
    return now() - t0;
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static int same_bytes(text_fn a, text_fn b, const double *v, size_t n, cli_readback mode)
{
    char ta[CLI_REAL_TEXT_MAX], tb[CLI_REAL_TEXT_MAX];
    size_t i;
    for (i = 0; i < n; i++) {
        size_t la = a(ta, v[i], mode), lb = b(tb, v[i], mode);
        if (la != lb || memcmp(ta, tb, la) != 0) {
            fprintf(stderr, "bench_numbers: %a: '%.*s', reference '%.*s'\n", v[i], (int)la, ta,
                    (int)lb, tb);
            return 0;
        }
    }
    return 1;
}

/* One set: ns per number of the code and of the reference, and their ratio. */
static int bench_set(const char *name, const double *v, size_t n, cli_readback mode, int reps)
{
    double best = HUGE_VAL, ratios[MAX_REPS];
    size_t sink = 0;
    int r, ok = 1;
    (void)ratios;
    if (n == 0)
        return 1;
#ifdef BENCH_REF
    {
        double best_ref = HUGE_VAL;
        ok = same_bytes(cli_real_text, ref_cli_real_text, v, n, mode);
        for (r = 0; r < reps; r++) {
            double a = pass(cli_real_text, v, n, mode, &sink);
            double b = pass(ref_cli_real_text, v, n, mode, &sink);
            best = a < best ? a : best;
            best_ref = b < best_ref ? b : best_ref;
            ratios[r] = b / a;
        }
        qsort(ratios, (size_t)reps, sizeof ratios[0], cmp_double);
        printf("%s,%s,%zu,%.2f,%.2f,%.3f\n", name, mode == CLI_READBACK_FLOAT ? "float" : "double",
               n, best / (double)n * 1e9, best_ref / (double)n * 1e9, ratios[reps / 2]);
    }
#else
    (void)same_bytes;
    (void)cmp_double;
    for (r = 0; r < reps; r++) {
        double a = pass(cli_real_text, v, n, mode, &sink);
        best = a < best ? a : best;
    }
    printf("%s,%s,%zu,%.2f,,\n", name, mode == CLI_READBACK_FLOAT ? "float" : "double", n,
           best / (double)n * 1e9);
#endif
    if (sink == 0)
        printf("(no output)\n");
    return ok;
}

int main(int argc, char **argv)
{
    static double file_v[MAX_VALUES], bits_v[MAX_VALUES], range_v[MAX_VALUES];
    size_t nfile = 0, nbits = 0, i;
    int reps = 11, a = 1, ok = 1;
    if (a + 1 < argc && strcmp(argv[a], "-r") == 0) {
        reps = atoi(argv[a + 1]);
        a += 2;
    }
    if (reps < 1 || reps > MAX_REPS) {
        fprintf(stderr, "bench_numbers: -r takes 1..%d\n", MAX_REPS);
        return 2;
    }
    if (a < argc)
        nfile = read_reals(argv[a], file_v, MAX_VALUES);
    while (nbits < MAX_VALUES / 4) {
        double x = from_bits(next64());
        if (isfinite(x))
            bits_v[nbits++] = x;
    }
    for (i = 0; i < MAX_VALUES / 4; i++)
        range_v[i] = ldexp((double)(next64() >> 11) / 9007199254740992.0, (int)(next64() % 80) - 60);
    printf("set,mode,values,ns_per_number,ref_ns_per_number,speedup\n");
    ok &= bench_set("file", file_v, nfile, CLI_READBACK_DOUBLE, reps);
    ok &= bench_set("random_bits", bits_v, nbits, CLI_READBACK_DOUBLE, reps);
    ok &= bench_set("cli_range", range_v, MAX_VALUES / 4, CLI_READBACK_DOUBLE, reps);
    ok &= bench_set("file", file_v, nfile, CLI_READBACK_FLOAT, reps);
    return ok ? 0 : 1;
}
