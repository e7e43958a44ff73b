/*
 * cmd_fk.c - `swarmik fk`: joint angles (degrees) to positions (metres).
 *
 * From arguments (fk Q1 ... QN) or a CSV stream with columns q1..qN and an
 * optional id.  Angles outside the joint limits are bad input unless
 * --no-limits; the check allows CLI_LIMIT_SLACK_DEG for angles that were
 * rounded to 9 digits on the way (as `sample` prints them).
 */
#include <ctype.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "cli.h"
#include "commands.h"
#include "opts.h"
#include "output.h"
#include "robotfile.h"
#include "table.h"


enum { OPT_FRAMES = 1, OPT_POSE, OPT_NO_LIMITS, OPT_ROBOT, OPT_BASE, OPT_TIP, OPT_UNITS, OPT_HELP, OPT_VERSION };

static const cli_option fk_options[] = {
    {"frames", 'f', 0, OPT_FRAMES},
    {"pose", 'P', 0, OPT_POSE},
    {"base", 0, 1, OPT_BASE},
    {"tip", 0, 1, OPT_TIP},
    {"no-limits", 0, 0, OPT_NO_LIMITS},
    {"units", 0, 1, OPT_UNITS},
    {"robot", 'r', 1, OPT_ROBOT},
    {"clearance", 0, 0, CLI_KO_CLEARANCE},
    CLI_KEEPOUT_FILE_OPTIONS,
    {"help", 'h', 0, OPT_HELP},
    {"version", 'V', 0, OPT_VERSION},
    {NULL, 0, 0, 0}
};

void cli_help_fk(FILE *out)
{
    fprintf(out,
            "usage: swarmik fk [options] Q1 ... QN     angles from the command line\n"
            "       swarmik fk [options] [FILE]        angles from CSV (stdin without FILE or for -)\n"
            "\n"
            "Forward kinematics: joint values to the end-effector position in metres.\n"
            "Revolute joints in degrees, prismatic joints in metres.  CSV input needs\n"
            "columns q1..qN (any order, other columns ignored) and may have an id column,\n"
            "which is kept.\n"
            "Output: x,y,z from arguments; id,x,y,z (or x,y,z without id) from CSV.\n"
            "\n"
            "  -P, --pose       the whole pose: x,y,z,qx,qy,qz,qw (a unit quaternion,\n"
            "                   Hamilton convention, qw >= 0; the order of ROS and TUM)\n"
            "  -f, --frames     every frame origin instead: frame,x,y,z from arguments,\n"
            "                   id,frame,x,y,z from CSV (frame 0 is the base, N the end\n"
            "                   effector; without an id column the id is the data row's\n"
            "                   number); with --pose every frame's pose\n"
            "      --no-limits  accept values outside the joint limits\n"
            "      --units U    joint values in deg (default) or rad (prismatic: metres)\n"
            "  -r, --robot FILE robot file or URDF (default: the paper's 7-DOF arm)\n"
            "      --base LINK  URDF: the chain's first link (default: the root)\n"
            "      --tip LINK   URDF: its last link (default: the only leaf)\n"
            "      --clearance  a column clearance_m after the position: the least signed\n"
            "                   distance (m, negative when penetrating) of the arm's\n"
            "                   spheres to the obstacles and to each other (inf: no pair)\n"
            "      --collision FILE  the arm's spheres, rows FRAME,x,y,z,r (FRAME a URDF\n"
            "                   link or a frame number as --frames numbers them), and\n"
            "                   ignore,FRAME,FRAME rows (default: the URDF's <collision>)\n"
            "      --obstacles FILE  rows sphere,x,y,z,r  capsule,x1,y1,z1,x2,y2,z2,r\n"
            "                   box,x,y,z,hx,hy,hz,qx,qy,qz,qw (base frame, metres)\n"
            "      --srdf FILE  pairs of links never checked (<disable_collisions>)\n"
            "                   (any of these three implies --clearance)\n"
            "  -h, --help       this help\n"
            "  -V, --version    the version\n"
            "\n"
            "An angle outside its joint's limits, a missing q column or one beyond the\n"
            "robot's joints (q0, q8 on a 7-joint arm) is bad input: the row is reported on\n"
            "stderr and skipped, and the exit status is 65.\n");
}

int cli_fk_parse(int argc, char **argv, cli_fk_args *a, char *err, size_t errlen)
{
    cli_opts s;
    int id;
    memset(a, 0, sizeof *a);
    cli_opts_init(&s, argc, argv);
    while ((id = cli_opts_next(&s, fk_options)) != CLI_OPT_END) {
        switch (id) {
        case OPT_FRAMES: a->frames = 1; break;
        case OPT_POSE: a->pose = 1; break;
        case OPT_BASE: a->base = s.arg; break;
        case OPT_TIP: a->tip = s.arg; break;
        case OPT_NO_LIMITS: a->no_limits = 1; break;
        case OPT_UNITS:
            if (cli_parse_units(s.arg, &a->units) != 0) {
                snprintf(err, errlen, "--units '%.40s': expected deg or rad", s.arg);
                return CLI_PARSE_USAGE;
            }
            break;
        case OPT_ROBOT: a->robot = s.arg; break;
        case CLI_KO_CLEARANCE:
        case CLI_KO_COLLISION:
        case CLI_KO_OBSTACLES:
        case CLI_KO_SRDF: (void)cli_keepout_take(&a->ko, id, s.arg, 0, err, errlen); break;
        case OPT_HELP: return CLI_PARSE_HELP;
        case OPT_VERSION: return CLI_PARSE_VERSION;
        case CLI_OPT_OPERAND:
            if (a->noperands == CLI_FK_MAX_OPERANDS) {
                snprintf(err, errlen, "too many operands (this build has at most %d joints)",
                         SWARMIK_MAX_JOINTS);
                return CLI_PARSE_USAGE;
            }
            a->operands[a->noperands++] = (char *)s.arg;
            break;
        default:
            snprintf(err, errlen, "%s", s.err);
            return CLI_PARSE_USAGE;
        }
    }
    return CLI_PARSE_OK;
}

int cli_joint_value(const swarmik_robot *robot, int j, double v, int no_limits, cli_units u,
                       swarmik_real *q, char *err, size_t errlen)
{
    int prismatic = cli_joint_is_prismatic(robot, j);
    double lo = cli_joint_to_user(robot, j, robot->joint[j].qmin, u);
    double hi = cli_joint_to_user(robot, j, robot->joint[j].qmax, u);
    /* metres: the slack scaled as degrees' 1e-6 is to a degree's radians; and a
     * few units in the last place of the build's precision, so that a float
     * answer printed at its limit (9 digits) still reads as within it */
    double slack = prismatic ? CLI_LIMIT_SLACK_DEG * 1e-3
                   : u == CLI_UNITS_RAD ? CLI_LIMIT_SLACK_DEG * 0.017453292519943295 : CLI_LIMIT_SLACK_DEG;
    double ulps = 4.0 * (double)SWARMIK_REAL_EPSILON * fmax(fabs(lo), fabs(hi));
    if (slack < ulps)
        slack = ulps;
    if (!no_limits && !(robot->kind[j] & SWARMIK_JOINT_UNLIMITED) &&
        (v < lo - slack || v > hi + slack)) {
        snprintf(err, errlen, "q%d = %.9g is outside the joint's limits [%.9g, %.9g] %s",
                 j + 1, v, lo, hi, prismatic ? "metres" : u == CLI_UNITS_RAD ? "radians" : "degrees");
        return -1;
    }
    *q = cli_joint_from_user(robot, j, v, u);
    return 0;
}

/* Append one pose: x,y,z and, with quat, qx,qy,qz,qw; then tail (the clearance) and the line end. */
static int put_pose(char *row, size_t cap, size_t *pos, const swarmik_real T[12], int quat,
                    const char *tail)
{
    swarmik_real qv[4];
    int bad = 0, k;
    for (k = 0; k < 3; k++) {
        bad |= cli_put_real(row, cap, pos, (double)T[4 * k + 3]);
        if (k < 2 || quat)
            bad |= cli_put_char(row, cap, pos, ',');
    }
    if (quat) {
        swarmik_transform_quat(T, qv);
        for (k = 0; k < 4; k++) {
            bad |= cli_put_real(row, cap, pos, (double)qv[k]);
            if (k < 3)
                bad |= cli_put_char(row, cap, pos, ',');
        }
    }
    bad |= cli_put_str(row, cap, pos, tail);
    return bad | cli_put_char(row, cap, pos, '\n');
}

/* One output row (the end effector, or every frame), built whole before it is written. */
static int write_position(cli_out *out, const swarmik_robot *robot, const swarmik_real q[],
                          int frames, int pose, const char *id, const swarmik_collision *model)
{
    char row[8192], tail[48];
    swarmik_real F[SWARMIK_MAX_JOINTS + 1][12], P[16], p[3];
    size_t pos = 0, tpos = 0;
    int bad = 0, f, k, nf = frames ? robot->n + 1 : 1;
    tail[0] = '\0';
    if (model != NULL) {
        bad |= cli_put_char(tail, sizeof tail, &tpos, ',');
        bad |= cli_put_clearance(tail, sizeof tail, &tpos,
                                 swarmik_collision_clearance(model, robot, q, NULL));
    }
    if (frames) {
        swarmik_fk_frame_poses(robot, q, F);
        /* The tip row says what fk without --frames says, to the bit. */
        if (pose) {
            swarmik_fk_pose(robot, q, P);
            memcpy(F[robot->n], P, sizeof F[robot->n]);
        } else {
            swarmik_fk_position(robot, q, p);
            F[robot->n][3] = p[0];
            F[robot->n][7] = p[1];
            F[robot->n][11] = p[2];
        }
    } else if (pose)
        swarmik_fk_pose(robot, q, P);
    else
        swarmik_fk_position(robot, q, p);
    if (!frames) {
        for (k = 0; k < 12; k++)
            F[0][k] = pose ? P[k] : 0;
        if (!pose) { /* the position path: its own bits, as before */
            F[0][3] = p[0];
            F[0][7] = p[1];
            F[0][11] = p[2];
        }
    }
    for (f = 0; f < nf; f++) {
        if (id != NULL) {
            bad |= cli_put_str(row, sizeof row, &pos, id);
            bad |= cli_put_char(row, sizeof row, &pos, ',');
        }
        if (frames) {
            bad |= cli_put_long(row, sizeof row, &pos, f);
            bad |= cli_put_char(row, sizeof row, &pos, ',');
        }
        bad |= put_pose(row, sizeof row, &pos, F[f], pose, tail);
    }
    if (bad)
        return -1;
    (void)cli_out_write(out, row, pos);
    return 0;
}

static void write_header(cli_out *out, int with_id, int frames, int pose, int clearance)
{
    (void)cli_out_printf(out, "%s%sx,y,z%s%s\n", with_id ? "id," : "", frames ? "frame," : "",
                         pose ? ",qx,qy,qz,qw" : "", clearance ? ",clearance_m" : "");
}

/* fk Q1 ... QN */
static int fk_from_arguments(const swarmik_robot *robot, const cli_fk_args *a, FILE *msg,
                             const swarmik_collision *model)
{
    swarmik_real q[SWARMIK_MAX_JOINTS];
    cli_out out;
    char err[200];
    int j;
    for (j = 0; j < robot->n; j++) {
        double v;
        cli_num r = cli_parse_real(a->operands[j], &v);
        if (r != CLI_NUM_OK) {
            cli_error(msg, "fk: q%d: '%s' %s", j + 1, a->operands[j], cli_num_phrase(r));
            return CLI_EXIT_USAGE;
        }
        if (cli_joint_value(robot, j, v, a->no_limits, a->units, &q[j], err, sizeof err) != 0) {
            cli_error(msg, "fk: %s", err);
            return CLI_EXIT_DATAERR;
        }
    }
    cli_out_stdout(&out);
    write_header(&out, 0, a->frames, a->pose, model != NULL);
    j = write_position(&out, robot, q, a->frames, a->pose, NULL, model);
    return cli_out_close(&out, msg) != 0 ? CLI_EXIT_IOERR : (j != 0 ? CLI_EXIT_DATAERR : CLI_EXIT_OK);
}

/* Columns named like joint angles: q followed by digits only. */
static long q_number(const char *name)
{
    long k = 0;
    if (name[0] != 'q' || name[1] == '\0')
        return -1;
    for (name++; *name != '\0'; name++) {
        if (!isdigit((unsigned char)*name) || k > 100000)
            return -1;
        k = k * 10 + (*name - '0');
    }
    return k;
}

/* Map q1..qN to columns; 0, or -1 after a message. */
static int map_joint_columns(cli_table *t, const swarmik_robot *robot, int col[])
{
    char name[16];
    int i, j;
    for (i = 0; i < t->ncols; i++) {
        long k = q_number(t->names[i]);
        if (k == 0 || k > robot->n) {
            cli_report(t->in.msg, t->in.name, t->header_line,
                       "unknown column '%s': the robot has joints q1..q%d", t->names[i], robot->n);
            return -1;
        }
    }
    for (j = 0; j < robot->n; j++) {
        snprintf(name, sizeof name, "q%d", j + 1);
        col[j] = cli_table_column(t, name);
        if (col[j] == -1) {
            cli_report(t->in.msg, t->in.name, t->header_line,
                       "missing column '%s' (the robot has %d joints)", name, robot->n);
            cli_table_hint(t, name);
        }
        if (col[j] < 0)
            return -1;
    }
    return 0;
}

typedef struct fk_stream {
    cli_table t;
    cli_out out;
    const swarmik_collision *model; /* NULL: no clearance column */
    int col[SWARMIK_MAX_JOINTS];
    int id_col;
} fk_stream;

/* One data row: 0 written, -1 bad (reported). */
static int fk_row(fk_stream *s, const swarmik_robot *robot, const cli_fk_args *a)
{
    swarmik_real q[SWARMIK_MAX_JOINTS];
    char err[200], idtext[32];
    const char *id = NULL;
    uint64_t idv = (uint64_t)s->t.ordinal;
    int j;
    if (s->id_col >= 0 && cli_parse_u64(s->t.fields[s->id_col], &idv) != CLI_NUM_OK) {
        cli_reader_report(&s->t.in, s->t.in.line, "id '%s' is not a non-negative integer",
                   s->t.fields[s->id_col]);
        return -1;
    }
    if (s->id_col >= 0 || a->frames) {
        snprintf(idtext, sizeof idtext, "%llu", (unsigned long long)idv);
        id = idtext;
    }
    for (j = 0; j < robot->n; j++) {
        const char *f = s->t.fields[s->col[j]];
        double v;
        cli_num r = cli_parse_real(f, &v);
        if (r != CLI_NUM_OK) {
            cli_reader_report(&s->t.in, s->t.in.line, "q%d: '%s' %s", j + 1, f,
                       cli_num_phrase(r));
            return -1;
        }
        if (cli_joint_value(robot, j, v, a->no_limits, a->units, &q[j], err, sizeof err) != 0) {
            cli_reader_report(&s->t.in, s->t.in.line, "%s", err);
            return -1;
        }
    }
    if (write_position(&s->out, robot, q, a->frames, a->pose, id, s->model) != 0) {
        cli_reader_report(&s->t.in, s->t.in.line, "output row too long");
        return -1;
    }
    return 0;
}

/* Rows of the table in s, already begun; returns the exit status. */
static int fk_rows(fk_stream *s, const swarmik_robot *robot, const cli_fk_args *a)
{
    int bad = 0, r;
    if (map_joint_columns(&s->t, robot, s->col) != 0)
        return CLI_EXIT_DATAERR;
    s->id_col = cli_table_column(&s->t, "id");
    if (s->id_col == -2)
        return CLI_EXIT_DATAERR;
    write_header(&s->out, s->id_col >= 0 || a->frames, a->frames, a->pose, s->model != NULL);
    /* Stop at the first failed write: nobody receives the rows after it. */
    while (!cli_out_failed(&s->out) && (r = cli_table_next(&s->t)) != 0)
        if (r < 0 || fk_row(s, robot, a) != 0)
            bad = 1;
    if (!cli_out_failed(&s->out) && cli_table_end(&s->t) != 0)
        bad = 1;
    return bad ? CLI_EXIT_DATAERR : CLI_EXIT_OK;
}

static int fk_from_stream(const swarmik_robot *robot, const cli_fk_args *a, const char *path, FILE *msg,
                          const swarmik_collision *model)
{
    fk_stream *s;
    const char *name;
    FILE *fp;
    int rc;
    /* About 9 KiB of line buffers: on the heap, once per command. */
    s = malloc(sizeof *s);
    if (s == NULL) {
        cli_error(msg, "fk: out of memory");
        return CLI_EXIT_OSERR;
    }
    rc = cli_open_input(msg, path, &name, &fp);
    if (rc != 0) {
        free(s);
        return rc;
    }
    cli_out_stdout(&s->out);
    s->model = model;
    rc = cli_table_begin(&s->t, fp, name, msg);
    if (rc == 0)
        rc = fk_rows(s, robot, a);
    if (cli_out_close(&s->out, msg) != 0)
        rc = CLI_EXIT_IOERR;
    cli_close_input(fp);
    free(s);
    return rc;
}

static int looks_numeric(const char *s)
{
    double v;
    return cli_parse_real(s, &v) != CLI_NUM_SYNTAX;
}

int cli_cmd_fk(int argc, char **argv, FILE *msg)
{
    cli_fk_args a;
    swarmik_robot robot;
    swarmik_collision *model;
    char err[200];
    int rc = cli_fk_parse(argc, argv, &a, err, sizeof err);
    if (rc == CLI_PARSE_HELP) {
        cli_help_fk(stdout);
        return cli_finish_output(msg);
    }
    if (rc == CLI_PARSE_VERSION) {
        cli_print_version(stdout);
        return cli_finish_output(msg);
    }
    if (rc != CLI_PARSE_OK) {
        cli_error(msg, "fk: %s", err);
        if (msg != NULL)
            cli_help_fk(msg);
        return CLI_EXIT_USAGE;
    }
    rc = cli_keepout_load(msg, &a.ko, a.robot, a.base, a.tip, &robot, NULL, &model);
    if (rc != 0)
        return rc;
    /* N angles, unless N is 1 and the one operand reads as a file name. */
    if (a.noperands == robot.n && (robot.n > 1 || looks_numeric(a.operands[0])))
        rc = fk_from_arguments(&robot, &a, msg, model);
    else if (a.noperands <= 1)
        rc = fk_from_stream(&robot, &a, a.noperands == 1 ? a.operands[0] : NULL, msg, model);
    else {
        cli_error(msg, "fk: expected %d joint angles or one FILE, got %d operands", robot.n, a.noperands);
        if (msg != NULL)
            cli_help_fk(msg);
        rc = CLI_EXIT_USAGE;
    }
    free(model);
    return rc;
}
