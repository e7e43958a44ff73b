/* robotfile.c - read a DH table from CSV (see robotfile.h). */
#include <math.h>
#include <string.h>
#include "cli.h"
#include "csv.h"
#include "robotfile.h"

#define ROBOT_COLUMNS 6

static const char *const column_name[ROBOT_COLUMNS] = {"a", "alpha", "d", "theta", "min", "max"};

/* The library's conversion of its Table 1 (robot.c's DEG), to the bit. */
static swarmik_real table_deg2rad(double degrees)
{
    return (swarmik_real)degrees * SWARMIK_R(3.14159265358979323846) / SWARMIK_R(180);
}

typedef struct robot_reader {
    cli_reader in;
    int order[ROBOT_COLUMNS]; /* order[k]: field holding column k */
    int header_seen;
    int bad;
    int n;                    /* rows read, may exceed the table */
    swarmik_dh table[SWARMIK_MAX_JOINTS];
} robot_reader;

static void default_order(robot_reader *rr)
{
    int k;
    for (k = 0; k < ROBOT_COLUMNS; k++)
        rr->order[k] = k;
}

/* A header: each of the six names exactly once, nothing else. */
static int read_header(robot_reader *rr, char *fields[], int nf)
{
    const char *name = rr->in.name;
    FILE *msg = rr->in.msg;
    long line = rr->in.line;
    int i, k;
    if (nf != ROBOT_COLUMNS) {
        cli_report(msg, name, line, "robot header has %d columns, expected %d (a,alpha,d,theta,min,max)",
                   nf, ROBOT_COLUMNS);
        return -1;
    }
    for (k = 0; k < ROBOT_COLUMNS; k++)
        rr->order[k] = -1;
    for (i = 0; i < nf; i++) {
        for (k = 0; k < ROBOT_COLUMNS; k++)
            if (strcmp(fields[i], column_name[k]) == 0)
                break;
        if (k == ROBOT_COLUMNS) {
            cli_report(msg, name, line, "unknown robot column '%s' (expected a,alpha,d,theta,min,max)",
                       fields[i]);
            return -1;
        }
        if (rr->order[k] >= 0) {
            cli_report(msg, name, line, "robot column '%s' appears twice", fields[i]);
            return -1;
        }
        rr->order[k] = i;
    }
    return 0;
}

/* One joint row into rr->table[rr->n] (when there is room). */
static int read_joint(robot_reader *rr, char *fields[], int nf)
{
    const char *name = rr->in.name;
    FILE *msg = rr->in.msg;
    long line = rr->in.line;
    double v[ROBOT_COLUMNS];
    int k;
    if (nf != ROBOT_COLUMNS) {
        cli_report(msg, name, line, "%s fields in a robot row: %d, expected %d (a,alpha,d,theta,min,max)",
                   nf < ROBOT_COLUMNS ? "too few" : "too many", nf, ROBOT_COLUMNS);
        return -1;
    }
    for (k = 0; k < ROBOT_COLUMNS; k++) {
        const char *f = fields[rr->order[k]];
        cli_num r = cli_parse_real(f, &v[k]);
        if (r != CLI_NUM_OK) {
            cli_report(msg, name, line, "robot column '%s': '%s' %s", column_name[k], f, cli_num_phrase(r));
            return -1;
        }
    }
    if (v[4] > v[5]) {
        cli_report(msg, name, line, "joint %d: min %.9g is above max %.9g", rr->n + 1, v[4], v[5]);
        return -1;
    }
    if (rr->n >= SWARMIK_MAX_JOINTS) {
        cli_report(msg, name, line, "more than %d joints (SWARMIK_MAX_JOINTS of this build)",
                   SWARMIK_MAX_JOINTS);
        return -1;
    }
    rr->table[rr->n].a = (swarmik_real)v[0];
    rr->table[rr->n].alpha = table_deg2rad(v[1]);
    rr->table[rr->n].d = (swarmik_real)v[2];
    rr->table[rr->n].theta_offset = table_deg2rad(v[3]);
    rr->table[rr->n].qmin = table_deg2rad(v[4]);
    rr->table[rr->n].qmax = table_deg2rad(v[5]);
    if (!isfinite((double)(rr->table[rr->n].qmax - rr->table[rr->n].qmin))) {
        cli_report(msg, name, line, "joint %d: the range from min %.9g to max %.9g is too large",
                   rr->n + 1, v[4], v[5]);
        return -1;
    }
    return 0;
}

/* The first field is not a number: the line is a header. */
static int looks_like_header(char *fields[], int nf)
{
    double v;
    return nf > 0 && cli_parse_real(fields[0], &v) == CLI_NUM_SYNTAX;
}

static void read_line(robot_reader *rr)
{
    char *fields[CLI_MAX_FIELDS];
    int nf = cli_csv_split(rr->in.buf, fields, CLI_MAX_FIELDS);
    if (nf < 0) {
        cli_report(rr->in.msg, rr->in.name, rr->in.line, "unterminated quoted field");
        rr->bad = 1;
        return;
    }
    /* nf may exceed CLI_MAX_FIELDS: only rows of exactly six fields are read further. */
    if (!rr->header_seen && looks_like_header(fields, nf)) {
        rr->header_seen = 1;
        if (read_header(rr, fields, nf) != 0) {
            rr->bad = 1;
            default_order(rr);
        }
        return;
    }
    rr->header_seen = 1;
    if (read_joint(rr, fields, nf) != 0) {
        rr->bad = 1;
        if (rr->n < SWARMIK_MAX_JOINTS)
            return;
    }
    rr->n++;
}

int cli_robot_read(FILE *fp, const char *name, FILE *msg, swarmik_robot *robot)
{
    robot_reader rr; /* 4 KiB of line buffer: fine on the CLI's stack, and reentrant */
    cli_line st;
    swarmik_status ss;
    memset(&rr, 0, sizeof rr);
    cli_reader_init(&rr.in, fp, name, msg);
    default_order(&rr);
    robot->n = 0;
    while ((st = cli_reader_next_data(&rr.in)) != CLI_LINE_EOF) {
        if (st == CLI_LINE_OK)
            read_line(&rr);
        else
            rr.bad = 1;
        if (st == CLI_LINE_IOERR)
            break;
    }
    if (rr.n == 0 && !rr.bad) {
        cli_report(msg, name, 0, "robot file has no joints");
        return CLI_EXIT_DATAERR;
    }
    if (rr.bad)
        return CLI_EXIT_DATAERR;
    ss = swarmik_robot_init(robot, rr.n, rr.table);
    if (ss != SWARMIK_OK) {
        cli_report(msg, name, 0, "robot rejected: %s", swarmik_status_name(ss));
        return CLI_EXIT_DATAERR;
    }
    return 0;
}

int cli_robot_load(FILE *msg, const char *path, swarmik_robot *robot)
{
    const char *name;
    FILE *fp;
    int rc;
    if (path == NULL) {
        swarmik_robot_paper(robot);
        return 0;
    }
    fp = cli_open_input(msg, path, &name);
    if (fp == NULL)
        return CLI_EXIT_NOINPUT;
    rc = cli_robot_read(fp, name, msg, robot);
    cli_close_input(fp);
    return rc;
}
