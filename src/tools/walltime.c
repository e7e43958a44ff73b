/*
 * walltime.c - walltime FILE CMD [ARG...]: run CMD (standard streams shared)
 * and write its wall time in seconds, from just before the fork to the end of
 * the wait, to FILE.  Exits with CMD's status (128 + the signal that ended it).
 *
 * mk/bench_cli.sh times whole processes with it: two date(1) calls around a
 * command add the second date's own start-up to the figure, tens of
 * milliseconds when the machine is loaded, on runs of a few hundred.
 */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

static double now(void)
{
    struct timespec ts;
    if (clock_gettime(CLOCK_MONOTONIC, &ts) != 0)
        return 0.0;
    return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

int main(int argc, char **argv)
{
    FILE *out;
    double t0, t1;
    pid_t pid;
    int status = 0;
    if (argc < 3) {
        fputs("usage: walltime FILE CMD [ARG...]\n", stderr);
        return 2;
    }
    t0 = now();
    pid = fork();
    if (pid < 0) {
        perror("walltime: fork");
        return 71;
    }
    if (pid == 0) {
        execvp(argv[2], argv + 2);
        perror("walltime: exec");
        _exit(127);
    }
    if (waitpid(pid, &status, 0) < 0) {
        perror("walltime: waitpid");
        return 71;
    }
    t1 = now();
    out = fopen(argv[1], "w");
    if (out == NULL) {
        perror(argv[1]);
        return 74;
    }
    if (fprintf(out, "%.6f\n", t1 - t0) < 0 || fclose(out) != 0) {
        perror(argv[1]);
        return 74;
    }
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}
