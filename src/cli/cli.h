/*
 * cli.h - what every command of the swarmik command line shares: the text
 * and file modules (src/io), the robot readers' joint conventions, the clock.
 * The library knows nothing of this.
 */
#ifndef SWARMIK_CLI_H
#define SWARMIK_CLI_H

#include <stdio.h>
#include <stdint.h>
#include "swarmik.h"
#include "input.h"
#include "numtext.h"
#include "output.h"
#include "report.h"
#include "robotfile.h"

/* Joint limits are checked with this slack (degrees), for angles printed and read back. */
#define CLI_LIMIT_SLACK_DEG 1e-6

/*
 * Joint j's value as the user gives it (degrees; metres for a prismatic
 * joint) -> the library's, checked against the joint's limits (unless
 * no_limits); 0, or -1 with the reason in err ("q2 = 400 is outside ...").
 * fk's angles, solve's --init and start columns (cmd_fk.c).
 */
int cli_joint_value(const swarmik_robot *robot, int j, double v, int no_limits, cli_units u,
                    swarmik_real *q, char *err, size_t errlen);

/* Seconds on CLOCK_MONOTONIC; the library's clock hook (ctx unused). */
double cli_clock(void *ctx);

#endif
