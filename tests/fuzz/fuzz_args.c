/*
 * fuzz_args.c - the command-line options of sample, fk, solve and reach: the option
 * scanner (src/cli/opts.c) and each command's parse function.
 *
 * The input is one word per line; the first word picks the command (solve
 * when it is none of them).  Any words: parsing returns without a crash and
 * an error message ends inside its buffer.  When solve accepts the options,
 * the library must accept them too: the chosen solver starts on the paper's
 * arm and runs one iteration (the hybrid only starts).  This is what makes a
 * huge --pop or --iters a clear usage error and never a library failure or
 * an endless run.
 */
#define _POSIX_C_SOURCE 200809L
#include <string.h>
#include "fuzz.h"
#include "cli.h"
#include "commands.h"

#define MAX_WORDS 64
#define TEXT_MAX 4096

/* main.c's; the parse functions never call it, but cmd_solve.o refers to it. */
__attribute__((weak)) void cli_print_version(FILE *out)
{
    (void)out;
}

static void check_err(const char *err, size_t errlen)
{
    fuzz_check(memchr(err, '\0', errlen) != NULL);
}

static void check_solve(int argc, char **argv)
{
    static cli_solve_args a;
    static swarmik_robot robot;
    static swarmik_ik_session session;
    swarmik_status st;
    char err[256];
    err[0] = '\0';
    if (cli_solve_parse(argc, argv, &a, err, sizeof err) != CLI_PARSE_OK) {
        check_err(err, sizeof err);
        return;
    }
    /* A parsed command line is a request the library accepts. */
    fuzz_check(swarmik_ik_request_check(&a.req, NULL) == SWARMIK_OK);
    swarmik_robot_paper(&robot);
    a.req.position[0] = SWARMIK_R(0.4);
    a.req.position[1] = SWARMIK_R(0.2);
    a.req.position[2] = SWARMIK_R(0.6);
    fuzz_check(swarmik_ik_session_init(&session, &robot, &a.req) == SWARMIK_OK);
    /* One step: one cycle, iteration or hybrid attempt (the whole solve is too long here). */
    st = swarmik_ik_session_step(&session);
    fuzz_check(st == SWARMIK_OK || st == SWARMIK_DONE);
    fuzz_check(swarmik_robot_within_limits(&robot, swarmik_solver_result(&session.solver)->x));
}

static void check_fk(int argc, char **argv)
{
    static cli_fk_args a;
    char err[256];
    err[0] = '\0';
    if (cli_fk_parse(argc, argv, &a, err, sizeof err) != CLI_PARSE_OK) {
        check_err(err, sizeof err);
        return;
    }
    fuzz_check(a.noperands >= 0 && a.noperands <= CLI_FK_MAX_OPERANDS);
}

static void check_sample(int argc, char **argv)
{
    cli_sample_args a;
    char err[256];
    err[0] = '\0';
    if (cli_sample_parse(argc, argv, &a, err, sizeof err) != CLI_PARSE_OK) {
        check_err(err, sizeof err);
        return;
    }
    fuzz_check(a.n >= 0 && a.n <= 1000000000L);
}

/* reach: a parsed command line is a pose (or axis) request the library accepts, and sane counts. */
static void check_reach(int argc, char **argv)
{
    static cli_reach_args a;
    char err[256];
    err[0] = '\0';
    if (cli_reach_parse(argc, argv, &a, err, sizeof err) != CLI_PARSE_OK) {
        check_err(err, sizeof err);
        return;
    }
    fuzz_check(swarmik_ik_request_check(&a.s.req, NULL) == SWARMIK_OK);
    fuzz_check(a.s.req.mode == (a.axis ? SWARMIK_IK_AXIS : SWARMIK_IK_POSE));
    fuzz_check(a.step > 0 && a.orientations >= 1 && a.rolls >= 1 && a.orientations * a.rolls <= 10000);
    fuzz_check(a.part >= 1 && a.part <= a.parts);
    fuzz_check(!a.has_box || (a.box[0] < a.box[3] && a.box[1] < a.box[4] && a.box[2] < a.box[5]));
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static char text[TEXT_MAX + 1];
    char *argv[MAX_WORDS + 1];
    size_t n = size < TEXT_MAX ? size : TEXT_MAX;
    char *p = text, *nl;
    int argc = 0, first = 0;
    memcpy(text, data, n);
    text[n] = '\0';
    /* One word per line (a NUL also ends a word, as it would in argv). */
    argv[argc++] = p;
    while (argc < MAX_WORDS && (nl = memchr(p, '\n', n - (size_t)(p - text))) != NULL) {
        *nl = '\0';
        p = nl + 1;
        argv[argc++] = p;
    }
    argv[argc] = NULL;
    if (strcmp(argv[0], "fk") == 0 || strcmp(argv[0], "sample") == 0 || strcmp(argv[0], "solve") == 0)
        first = 1;
    if (strcmp(argv[0], "reach") == 0)
        check_reach(argc - 1, argv + 1);
    else if (first && argv[0][1] == 'k')
        check_fk(argc - 1, argv + 1);
    else if (first && argv[0][1] == 'a')
        check_sample(argc - 1, argv + 1);
    else
        check_solve(argc - first, argv + first);
    return 0;
}
