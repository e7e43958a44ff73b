/*
 * cli.h - what every part of the swarmik command line shares: exit codes,
 * messages, number parsing and printing.  The library knows nothing of this.
 */
#ifndef SWARMIK_CLI_H
#define SWARMIK_CLI_H

#include <stdarg.h>
#include <stdio.h>
#include <stdint.h>
#include "swarmik.h"

/* Exit codes (sysexits.h values, so scripts can tell them apart). */
#define CLI_EXIT_OK 0
#define CLI_EXIT_USAGE 2     /* bad command line; usage on stderr */
#define CLI_EXIT_DATAERR 65  /* some input row (or the robot file) was bad */
#define CLI_EXIT_NOINPUT 66  /* an input file could not be opened */
#define CLI_EXIT_OSERR 71    /* out of memory for a command's working buffers */
#define CLI_EXIT_IOERR 74    /* writing the output failed */

/* The name messages give standard input. */
#define CLI_STDIN_NAME "<stdin>"

/*
 * Messages go to the stream msg the caller passes down (stderr in the tool);
 * msg NULL drops them (the fuzz targets).  No switch of its own: whoever
 * runs a command or a parser decides where its messages go.
 */

/*
 * "swarmik: FILE:LINE: what" (line 0 leaves out the line), written in one
 * piece; control bytes (a stray CR, an escape sequence from the input) are
 * shown as \r, \x1b, ... so they never reach a terminal raw.
 */
void cli_report(FILE *msg, const char *file, long line, const char *fmt, ...)
#ifdef __GNUC__
    __attribute__((format(printf, 4, 5)))
#endif
    ;

/* cli_report with a va_list. */
void cli_vreport(FILE *msg, const char *file, long line, const char *fmt, va_list ap);

/* "swarmik: what" */
void cli_error(FILE *msg, const char *fmt, ...)
#ifdef __GNUC__
    __attribute__((format(printf, 2, 3)))
#endif
    ;

/* Outcome of parsing one number. */
typedef enum cli_num {
    CLI_NUM_OK = 0,
    CLI_NUM_EMPTY,     /* nothing there */
    CLI_NUM_SYNTAX,    /* not a number, or junk after it */
    CLI_NUM_NOTFINITE, /* nan, inf, or beyond double */
    CLI_NUM_RANGE,     /* outside the range asked for (integers) */
    CLI_NUM_FLOAT      /* finite, but beyond float in the float build */
} cli_num;

/* A short phrase for a cli_num ("is not a number", ...). */
const char *cli_num_phrase(cli_num r);

/*
 * A finite decimal number, the whole string (leading and trailing blanks
 * allowed), that also fits the build's swarmik_real.
 */
cli_num cli_parse_real(const char *s, double *out);

/* An integer in [min, max], the whole string. */
cli_num cli_parse_long(const char *s, long min, long max, long *out);

/* An unsigned 64-bit integer (ids and seeds), decimal, no sign. */
cli_num cli_parse_u64(const char *s, uint64_t *out);

/* The --seed option's value: 0, or -1 with the usage message in err. */
int cli_parse_seed(const char *arg, uint64_t *seed, char *err, size_t errlen);

/*
 * Numbers in the output: the fewest significant digits (15..17 in double,
 * 6..9 in float) that read back to exactly the value written, so answers
 * keep their precision through a CSV (the text of "%.Ng", made by
 * shortest.c without printf or strtod).  Appends to buf at *pos (bounded by
 * cap); returns 0, or -1 when buf is full.
 */
int cli_put_real(char *buf, size_t cap, size_t *pos, double v);
int cli_put_str(char *buf, size_t cap, size_t *pos, const char *s);

/* One byte, as cli_put_str would append it: a row's separators, inline (a
 * row has a score of them, and a call cost a third of a short field). */
static inline int cli_put_char(char *buf, size_t cap, size_t *pos, char c)
{
    if (*pos >= cap || cap - *pos < 2) {
        if (*pos < cap)
            buf[*pos] = '\0';
        return -1;
    }
    buf[*pos] = c;
    buf[++*pos] = '\0';
    return 0;
}
int cli_put_u64(char *buf, size_t cap, size_t *pos, uint64_t v);
int cli_put_long(char *buf, size_t cap, size_t *pos, long v);


/* Joint limits are checked with this slack (degrees), for angles printed and read back. */
#define CLI_LIMIT_SLACK_DEG 1e-6

/*
 * Joint j's value as the user gives it (degrees; metres for a prismatic
 * joint) -> the library's, checked against the joint's limits (unless
 * no_limits); 0, or -1 with the reason in err ("q2 = 400 is outside ...").
 * fk's angles, solve's --init and start columns (cmd_fk.c).
 */
int cli_joint_value(const swarmik_robot *robot, int j, double v, int no_limits,
                    swarmik_real *q, char *err, size_t errlen);

/*
 * Open FILE for reading ("-" or NULL is stdin) into *fp: 0, or after a
 * message on msg CLI_EXIT_NOINPUT (cannot open, a directory, stdin closed)
 * or CLI_EXIT_USAGE (the file is also standard output or error: reading
 * what it writes would never end, or read an emptied file).
 */
int cli_open_input(FILE *msg, const char *path, const char **name, FILE **fp);
void cli_close_input(FILE *fp);

/* Seconds on CLOCK_MONOTONIC; the library's clock hook (ctx unused). */
double cli_clock(void *ctx);

/* Flush stdout and report a write error on msg: returns 0 or CLI_EXIT_IOERR. */
int cli_finish_output(FILE *msg);

#endif
