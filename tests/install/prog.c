/*
 * tests/install/prog.c - a user's program, compiled against the installed
 * headers with no -D flag (tests/install/run.sh): it prints the precision
 * it sees and the library's answer in it.
 */
#include <stdio.h>
#include "swarmik.h"

int main(void)
{
    swarmik_real r = swarmik_deg2rad(SWARMIK_R(180));
    printf("%s %u %.9g\n", SWARMIK_REAL_NAME, (unsigned)sizeof(swarmik_real), (double)r);
    return 0;
}
