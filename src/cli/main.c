/* main.c - the swarmik command line (minimal: fk from arguments). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <errno.h>
#include <math.h>
#include "swarmik.h"

#define EXIT_USAGE 2
#define EXIT_DATAERR 65

static void usage(FILE *out)
{
    fprintf(out, "usage: swarmik fk Q1 ... QN     joint angles (degrees) -> x,y,z (m)\n"
                 "       swarmik --help | --version\n");
}

static int parse_real(const char *s, double *out)
{
    char *end;
    errno = 0;
    *out = strtod(s, &end);
    return end != s && *end == '\0' && errno == 0 && isfinite(*out);
}

static int cmd_fk(int argc, char **argv)
{
    swarmik_robot robot;
    swarmik_real q[SWARMIK_MAX_JOINTS], p[3];
    int i;
    swarmik_robot_paper(&robot);
    if (argc != robot.n) {
        fprintf(stderr, "swarmik: fk: expected %d joint angles, got %d\n", robot.n, argc);
        return EXIT_USAGE;
    }
    for (i = 0; i < robot.n; i++) {
        double v;
        if (!parse_real(argv[i], &v)) {
            fprintf(stderr, "swarmik: fk: '%s' is not a finite number\n", argv[i]);
            return EXIT_USAGE;
        }
        q[i] = swarmik_deg2rad((swarmik_real)v);
    }
    swarmik_fk_position(&robot, q, p);
    printf("x,y,z\n%.9g,%.9g,%.9g\n", (double)p[0], (double)p[1], (double)p[2]);
    return 0;
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        usage(stderr);
        return EXIT_USAGE;
    }
    if (strcmp(argv[1], "--help") == 0 || strcmp(argv[1], "-h") == 0) {
        usage(stdout);
        return 0;
    }
    if (strcmp(argv[1], "--version") == 0) {
        printf("swarmik %s (%s)\n", SWARMIK_VERSION, SWARMIK_REAL_NAME);
        return 0;
    }
    if (strcmp(argv[1], "fk") == 0)
        return cmd_fk(argc - 2, argv + 2);
    fprintf(stderr, "swarmik: unknown command '%s'\n", argv[1]);
    usage(stderr);
    return EXIT_USAGE;
}
