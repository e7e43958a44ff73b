/* keepout.c - the keep-out options and the clearance column (keepout.h). */
#include <stdlib.h>
#include <string.h>
#include "cli.h"
#include "keepout.h"
#include "robotparts.h"

int cli_keepout_take(cli_keepout *k, int id, const char *arg, int value_clearance, char *err,
                     size_t errlen)
{
    switch (id) {
    case CLI_KO_COLLISION: k->files.spheres = arg; return 1;
    case CLI_KO_OBSTACLES: k->files.obstacles = arg; return 1;
    case CLI_KO_SRDF: k->files.srdf = arg; return 1;
    case CLI_KO_CLEARANCE:
        k->clearance_given = 1;
        if (!value_clearance)
            return 1;
        if (cli_parse_real(arg, &k->clearance) != CLI_NUM_OK || !(k->clearance >= 0) ||
            k->clearance > 1e6) {
            snprintf(err, errlen, "--clearance '%.40s': expected metres, 0 or more", arg);
            return -1;
        }
        return 1;
    default: return 0;
    }
}

int cli_keepout_wanted(const cli_keepout *k)
{
    return k->clearance_given || k->files.spheres != NULL || k->files.obstacles != NULL ||
           k->files.srdf != NULL;
}

int cli_keepout_load(FILE *msg, const cli_keepout *k, const char *path, const char *base,
                     const char *tip, swarmik_robot *robot, swarmik_real vmax[],
                     swarmik_collision **model)
{
    cli_robot_parts parts;
    int rc;
    *model = NULL;
    if (!cli_keepout_wanted(k))
        return cli_robot_load_speeds(msg, path, base, tip, robot, vmax);
    cli_robot_parts_init(&parts);
    rc = cli_robot_load_parts(msg, path, base, tip, robot, vmax, &parts);
    if (rc == 0) {
        *model = malloc(sizeof **model);
        if (*model == NULL) {
            cli_error(msg, "out of memory");
            rc = CLI_EXIT_OSERR;
        }
    }
    if (rc == 0)
        rc = cli_collision_load(msg, &k->files, robot, &parts, *model);
    cli_robot_parts_free(&parts);
    if (rc != 0) {
        free(*model);
        *model = NULL;
    }
    return rc;
}

int cli_put_clearance(char *row, size_t cap, size_t *pos, swarmik_real clearance)
{
    if (clearance >= SWARMIK_CLEARANCE_NONE)
        return cli_put_str(row, cap, pos, "inf");
    return cli_put_real(row, cap, pos, (double)clearance);
}

int cli_put_clearance_field(char *row, size_t cap, size_t *pos, const swarmik_collision *model,
                            swarmik_real clearance)
{
    if (model == NULL)
        return 0;
    return cli_put_char(row, cap, pos, ',') | cli_put_clearance(row, cap, pos, clearance);
}
