/*
 * report.h - exit codes and messages shared by every reader and command:
 * "swarmik: FILE:LINE: what" on the stream the caller passes down.
 */
#ifndef SWARMIK_IO_REPORT_H
#define SWARMIK_IO_REPORT_H

#include <stdarg.h>
#include <stdio.h>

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

#endif
