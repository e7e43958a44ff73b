/*
 * keepout.h - the keep-out options every command that runs the arm shares:
 * --collision FILE, --obstacles FILE, --srdf FILE (collfile.h) and solve's
 * --clearance M, and the clearance_m column.
 */
#ifndef SWARMIK_CLI_KEEPOUT_H
#define SWARMIK_CLI_KEEPOUT_H

#include <stdio.h>
#include "swarmik.h"
#include "collfile.h"
#include "opts.h"

/* Option ids, above every command's own. */
enum { CLI_KO_COLLISION = 900, CLI_KO_OBSTACLES, CLI_KO_SRDF, CLI_KO_CLEARANCE };

/* The three file options, for a command's option table. */
#define CLI_KEEPOUT_FILE_OPTIONS                                                                   \
    {"collision", 0, 1, CLI_KO_COLLISION}, {"obstacles", 0, 1, CLI_KO_OBSTACLES},                  \
        {"srdf", 0, 1, CLI_KO_SRDF}

typedef struct cli_keepout {
    cli_collision_files files;
    int clearance_given;   /* --clearance (fk: the flag; solve: with a value) */
    double clearance;      /* solve's --clearance M (m, >= 0; default 0) */
} cli_keepout;

/*
 * One of the options above (id), with its value arg: 1 taken, 0 not one of
 * them, -1 bad (the reason in err).  value_clearance: --clearance takes M.
 */
int cli_keepout_take(cli_keepout *k, int id, const char *arg, int value_clearance, char *err,
                     size_t errlen);

/* Any keep-out option given: the command builds a model. */
int cli_keepout_wanted(const cli_keepout *k);

/*
 * The robot (as cli_robot_load_speeds; vmax may be NULL) and, when wanted,
 * its collision model on the heap into *model (NULL when not wanted; free()
 * it).  0, or an exit code after messages.
 */
int cli_keepout_load(FILE *msg, const cli_keepout *k, const char *path, const char *base,
                     const char *tip, swarmik_robot *robot, swarmik_real vmax[],
                     swarmik_collision **model);

/* Append a clearance (m) to row: the shortest digits that read back, "inf" for none. */
int cli_put_clearance(char *row, size_t cap, size_t *pos, swarmik_real clearance);

/* With a model, ",clearance" (cli_put_clearance); without one, nothing.  1 when it did not fit. */
int cli_put_clearance_field(char *row, size_t cap, size_t *pos, const swarmik_collision *model,
                            swarmik_real clearance);

#endif
