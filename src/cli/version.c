/* version.c - the version line, apart from main.c so every command (and a fuzz target) links alone. */
#include "cli.h"
#include "commands.h"

void cli_print_version(FILE *out)
{
    fprintf(out, "swarmik %s (%s; at most %d joints, population %d, %ld iterations)\n",
            SWARMIK_VERSION, SWARMIK_REAL_NAME, SWARMIK_MAX_JOINTS, SWARMIK_MAX_POP,
            (long)SWARMIK_MAX_ITERATIONS);
}
