/*
 * fuzz_table.c - the CSV reader under `solve` and `fk FILE`: src/io/csv.c
 * (bounded lines, quoted fields) and src/io/table.c (header, rows).
 *
 * Any bytes: the reader must return, each call consume input, every row
 * have exactly the header's field count, and each numeric field parse to a
 * finite number or be refused.
 */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <string.h>
#include "fuzz.h"
#include "cli.h"
#include "table.h"

static void check_row(const cli_table *t, const int col[4])
{
    int k;
    for (k = 0; k < 4; k++) {
        const char *f;
        if (col[k] < 0)
            continue;
        f = t->fields[col[k]];
        fuzz_check(strlen(f) <= CLI_LINE_MAX);
        if (k == 0) {
            uint64_t id;
            (void)cli_parse_u64(f, &id);
        } else {
            double v = 0;
            if (cli_parse_real(f, &v) == CLI_NUM_OK)
                fuzz_check(isfinite(v));
        }
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static cli_table t;
    static const char *const names[4] = {"id", "x", "y", "z"};
    int col[4], k, r;
    size_t rows = 0;
    FILE *fp = fuzz_stream(data, size);
    if (fp == NULL)
        return 0;
    if (cli_table_begin(&t, fp, "fuzz", NULL) != 0) {
        fclose(fp);
        return 0;
    }
    fuzz_check(t.ncols >= 1 && t.ncols <= CLI_MAX_FIELDS);
    for (k = 0; k < 4; k++)
        col[k] = cli_table_column(&t, names[k]);
    for (k = 0; k < 4; k++)
        if (col[k] == -2)
            col[k] = -1;
    /* Every call reads at least one line end or the end, so at most size + 1 calls. */
    while ((r = cli_table_next(&t)) != 0) {
        fuzz_check(++rows <= size + 1);
        if (r == 1) {
            fuzz_check(t.in.len <= CLI_LINE_MAX);
            check_row(&t, col);
        }
    }
    fuzz_check(t.good <= t.ordinal && (size_t)t.ordinal <= size + 1);
    (void)cli_table_end(&t);
    fclose(fp);
    return 0;
}
