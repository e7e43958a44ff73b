/*
 * robotfile.h - robot files: a DH table as CSV, one row per joint.
 *
 *   # comments and blank lines are allowed anywhere
 *   a,alpha,d,theta,min,max        <- optional header, columns in any order
 *   0,-90,0.5,0,-180,180           <- a and d in metres, the rest in degrees
 *
 * Without a header the six columns are in the order above.  Angles are
 * converted exactly as the library converts its built-in table, so
 * data/paper_arm.csv gives bit for bit the built-in arm.
 */
#ifndef SWARMIK_CLI_ROBOTFILE_H
#define SWARMIK_CLI_ROBOTFILE_H

#include <stdio.h>
#include "swarmik.h"

/*
 * Read a robot from fp (name is for messages, which go to msg; NULL: none).
 * Returns 0, or CLI_EXIT_DATAERR after one message per bad line (robot->n
 * is then 0).
 */
int cli_robot_read(FILE *fp, const char *name, FILE *msg, swarmik_robot *robot);

/* --robot PATH, or the paper's arm for NULL; returns 0 or an exit code (messages to msg). */
int cli_robot_load(FILE *msg, const char *path, swarmik_robot *robot);

#endif
