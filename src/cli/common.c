/* common.c - what the commands share beyond text and files: the clock. */
#define _POSIX_C_SOURCE 200809L
#include <time.h>
#include "cli.h"

double cli_clock(void *ctx)
{
    struct timespec ts;
    (void)ctx;
    if (clock_gettime(CLOCK_MONOTONIC, &ts) != 0)
        return -1.0;
    return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}
