/*
 * solve_fields.h - the columns `swarmik solve` works out from an answer
 * beside the library's result: --print-preference's preference_value (the
 * keep-out column clearance_m is keepout.h's).
 */
#ifndef SWARMIK_CLI_SOLVE_FIELDS_H
#define SWARMIK_CLI_SOLVE_FIELDS_H

#include "swarmik.h"
#include "robotfile.h"

/*
 * The preference's value of answer r to request q (nullspace.h): for
 * nearest, the distance from the start in the output's joint units u;
 * otherwise the library's swarmik_preference_value.  0 with *v, or -1 for
 * an empty field (nearest without a start, a target the library refuses).
 */
int cli_preference_value(const swarmik_robot *robot, const swarmik_ik_request *q,
                         const swarmik_ik_result *r, cli_units u, double *v);

#endif
