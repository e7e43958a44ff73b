/* progress.c - a progress line on the message stream (see progress.h). */
#define _POSIX_C_SOURCE 200809L
#include <sys/stat.h>
#include <unistd.h>
#include "cli.h"
#include "progress.h"

void cli_progress_begin(cli_progress *p, int mode, FILE *in, FILE *out)
{
    struct stat st;
    p->enabled = out != NULL && (mode > 0 || (mode == 0 && isatty(fileno(out))));
    p->out = out;
    p->in = in;
    p->size = -1;
    if (p->enabled && in != NULL && fstat(fileno(in), &st) == 0 && S_ISREG(st.st_mode) && st.st_size > 0)
        p->size = (long)st.st_size;
    p->t0 = cli_clock(NULL);
    p->last = p->t0;
    p->rows = 0;
    p->drawn = 0;
}

static void draw(cli_progress *p, double now)
{
    double dt = now - p->t0;
    double rate = dt > 0 ? (double)p->rows / dt : 0.0;
    fprintf(p->out, "\rswarmik: %ld rows, %.1f rows/s", p->rows, rate);
    if (p->size > 0) {
        long at = ftell(p->in);
        double share = at > 0 ? (double)at / (double)p->size : 0.0;
        if (share > 0 && share <= 1.0)
            fprintf(p->out, ", %.0f s left  ", dt * (1.0 - share) / share);
    }
    fflush(p->out);
    p->drawn = 1;
}

void cli_progress_row(cli_progress *p)
{
    double now;
    p->rows++;
    if (!p->enabled)
        return;
    now = cli_clock(NULL);
    if (now - p->last < 0.25)
        return;
    p->last = now;
    draw(p, now);
}

void cli_progress_end(cli_progress *p)
{
    if (!p->enabled)
        return;
    draw(p, cli_clock(NULL));
    fputc('\n', p->out);
}
