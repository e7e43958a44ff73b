/*
 * progress.h - "rows done, rows per second, time left" on the message stream.
 *
 * Shown only when enabled (stderr is a terminal, or --progress) and redrawn
 * at most four times a second.  Time left is known only for a regular input
 * file, from the share of its bytes read so far.
 */
#ifndef SWARMIK_CLI_PROGRESS_H
#define SWARMIK_CLI_PROGRESS_H

#include <stdio.h>

typedef struct cli_progress {
    int enabled;
    FILE *out;       /* where it is drawn: the command's message stream */
    FILE *in;        /* the input, for the share read */
    long size;       /* its size in bytes, or -1 */
    double t0, last;
    long rows;
    int drawn;
} cli_progress;

/*
 * mode: 1 forced on (--progress), -1 off (--quiet), 0 when out is a terminal.
 * out NULL (messages dropped) is always off.
 */
void cli_progress_begin(cli_progress *p, int mode, FILE *in, FILE *out);
void cli_progress_row(cli_progress *p);
void cli_progress_end(cli_progress *p);

#endif
