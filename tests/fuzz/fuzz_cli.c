/*
 * fuzz_cli.c - `swarmik solve FILE` and `swarmik fk FILE` end to end on any
 * input file: the CSV reader, the row checks of each command (ids, numbers,
 * joint limits, reach) and the output rows, with a tiny solver budget.
 *
 * The first byte picks the command (solve with abc, pso, gabc or hybrid; fk
 * with or without --frames); the rest is the file.  Properties: the exit
 * status is 0 or 65 (bad rows), never anything else; every output line has
 * the header's number of fields; a status of 0 comes with at least one row.
 */
#define _POSIX_C_SOURCE 200809L
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include "fuzz.h"
#include "cli.h"
#include "commands.h"

/* main.c's; --version is never passed here, but cmd_solve.o refers to it. */
__attribute__((weak)) void cli_print_version(FILE *out)
{
    (void)out;
}

static char in_path[64] = "", out_path[64] = "";

static void remove_files(void)
{
    if (in_path[0] != '\0')
        (void)unlink(in_path);
    if (out_path[0] != '\0')
        (void)unlink(out_path);
}

/* Once: a file for the input, and stdout sent to a file we read back. */
static int setup(void)
{
    int fd;
    if (out_path[0] != '\0')
        return 0;
    strcpy(in_path, "/tmp/swarmik-fuzz-in.XXXXXX");
    strcpy(out_path, "/tmp/swarmik-fuzz-out.XXXXXX");
    if ((fd = mkstemp(in_path)) < 0)
        return -1;
    close(fd);
    if ((fd = mkstemp(out_path)) < 0)
        return -1;
    close(fd);
    atexit(remove_files);
    return freopen(out_path, "w", stdout) != NULL ? 0 : -1;
}

/* Fields in a line: commas + 1 (the CLI's output never quotes). */
static int fields(const char *line)
{
    int n = 1;
    for (; *line != '\0' && *line != '\n'; line++)
        n += *line == ',';
    return n;
}

static void check_output(int rc)
{
    static char line[16384];
    FILE *fp = fopen(out_path, "r");
    int want = -1;
    long rows = 0;
    fuzz_check(fp != NULL);
    while (fgets(line, sizeof line, fp) != NULL) {
        fuzz_check(strchr(line, '\n') != NULL);
        if (want < 0)
            want = fields(line);
        else {
            fuzz_check(fields(line) == want);
            rows++;
        }
    }
    fclose(fp);
    if (rc == 0)
        fuzz_check(rows >= 1);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static char *solve_argv[] = {"--solver", "abc", "--iters", "2", "--pop", "4", "-q",
                                 "--no-times", "--seed", "3", NULL, NULL};
    static char *fk_argv[] = {NULL, "--frames", NULL};
    static char *solver[] = {"abc", "pso", "gabc", "hybrid"};
    unsigned pick = size > 0 ? data[0] : 0;
    FILE *fp;
    int rc;
    if (setup() != 0)
        return 0;
    fp = fopen(in_path, "wb");
    if (fp == NULL)
        return 0;
    if (size > 1)
        (void)fwrite(data + 1, 1, size - 1, fp);
    fclose(fp);
    fflush(stdout);
    if (ftruncate(fileno(stdout), 0) != 0)
        return 0;
    rewind(stdout);
    if (pick % 6 < 4) {
        solve_argv[1] = solver[pick % 6];
        solve_argv[10] = in_path;
        rc = cli_cmd_solve(11, solve_argv, NULL);
    } else {
        fk_argv[0] = in_path;
        rc = cli_cmd_fk(pick % 6 == 4 ? 1 : 2, fk_argv, NULL);
    }
    fflush(stdout);
    fuzz_check(rc == 0 || rc == CLI_EXIT_DATAERR);
    check_output(rc);
    return 0;
}
