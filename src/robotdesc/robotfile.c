/* robotfile.c - read a robot from a robot file or a URDF (see robotfile.h). */
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "input.h"
#include "numtext.h"
#include "report.h"
#include "csv.h"
#include "output.h"
#include "robotfile.h"
#include "robotparts.h"
#include "urdf.h"

#define ROBOT_COLUMNS 6
/* and the optional seventh, the velocity limit vmax (degrees/s; m/s for a prismatic joint) */
#define VMAX_COLUMN 6
/* A robot has a few rows: past this many errors the file is not a robot file. */
#define CLI_ROBOT_MAX_ERRORS 20
/* Lengths beyond this (a, d, prismatic travel, frame offsets) are refused: the
 * positions of such an arm overflow (inf, nan); solve's targets have the same bound. */
#define CLI_MAX_LENGTH 1e15

static const char *const column_name[ROBOT_COLUMNS + 1] = {"a", "alpha", "d", "theta", "min", "max",
                                                           "vmax"};

/* The library's conversion of its Table 1 (robot.c's DEG), to the bit. */
swarmik_real cli_table_deg2rad(double degrees)
{
    return (swarmik_real)degrees * SWARMIK_R(3.14159265358979323846) / SWARMIK_R(180);
}

typedef struct robot_reader {
    cli_reader in;
    int order[ROBOT_COLUMNS + 1]; /* order[k]: field holding column k (vmax: -1 for none) */
    int header_seen;
    int bad;
    int n;                    /* joint rows read, may exceed the table */
    int modified;             /* dh,modified in force */
    int pending;              /* frame rows since the last joint */
    swarmik_real frame[12];   /* their product */
    swarmik_robot_def def;
    swarmik_real vmax[SWARMIK_MAX_JOINTS]; /* rad/s (m/s), 0 where not given */
    int nignore;
    cli_ignore_row ignore[CLI_MAX_IGNORE]; /* ignore rows, checked against the joints at the end */
} robot_reader;

static void default_order(robot_reader *rr)
{
    int k;
    for (k = 0; k <= ROBOT_COLUMNS; k++)
        rr->order[k] = k; /* a seventh field is vmax */
}

/* A header: each of the six names exactly once, maybe vmax, nothing else. */
static int read_header(robot_reader *rr, char *fields[], int nf)
{
    long line = rr->in.line;
    int i, k;
    if (nf != ROBOT_COLUMNS && nf != ROBOT_COLUMNS + 1) {
        cli_reader_report(&rr->in, line, "robot header has %d columns, expected %d (a,alpha,d,theta,min,max)"
                   " or %d (and vmax)", nf, ROBOT_COLUMNS, ROBOT_COLUMNS + 1);
        return -1;
    }
    for (k = 0; k <= ROBOT_COLUMNS; k++)
        rr->order[k] = -1;
    for (i = 0; i < nf; i++) {
        for (k = 0; k <= ROBOT_COLUMNS; k++)
            if (strcmp(fields[i], column_name[k]) == 0)
                break;
        if (k > ROBOT_COLUMNS) {
            cli_reader_report(&rr->in, line, "unknown robot column '%s' (expected a,alpha,d,theta,min,max"
                       " and maybe vmax)", fields[i]);
            return -1;
        }
        if (rr->order[k] >= 0) {
            cli_reader_report(&rr->in, line, "robot column '%s' appears twice", fields[i]);
            return -1;
        }
        rr->order[k] = i;
    }
    if (nf == ROBOT_COLUMNS + 1 && rr->order[VMAX_COLUMN] < 0) {
        cli_reader_report(&rr->in, line, "robot header has 7 columns without vmax");
        return -1;
    }
    return 0;
}

/* The kinds of joint row. */
enum { ROW_REVOLUTE, ROW_PRISMATIC, ROW_CONTINUOUS };
static const char *const row_kind_name[] = {"revolute", "prismatic", "continuous"};

/*
 * The optional vmax field into v[VMAX_COLUMN]: a velocity limit > 0, or 0
 * when the row has none (no such field, or it is empty).  0, or -1.
 */
static int vmax_number(robot_reader *rr, char *fields[], int nf, double v[])
{
    int col = rr->order[VMAX_COLUMN];
    const char *f;
    cli_num r;
    v[VMAX_COLUMN] = 0;
    if (col < 0 || col >= nf || fields[col][0] == '\0')
        return 0;
    f = fields[col];
    r = cli_parse_real(f, &v[VMAX_COLUMN]);
    if (r != CLI_NUM_OK || !(v[VMAX_COLUMN] > 0)) {
        cli_reader_report(&rr->in, rr->in.line, "robot column 'vmax': '%s' %s", f,
                          r != CLI_NUM_OK ? cli_num_phrase(r)
                                          : "is not a velocity limit > 0 (degrees/s; m/s for a prismatic joint)");
        return -1;
    }
    return 0;
}

/* The fields a joint row may have: six, or seven when the seventh is vmax. */
static int row_fields_ok(const robot_reader *rr, int nf)
{
    return nf == ROBOT_COLUMNS || (nf == ROBOT_COLUMNS + 1 && rr->order[VMAX_COLUMN] >= 0);
}

/* Parse the six (or, continuous, four) numbers of a joint row into v, and its vmax. */
static int joint_numbers(robot_reader *rr, char *fields[], int nf, int kind, double v[])
{
    long line = rr->in.line;
    int k, nk = ROBOT_COLUMNS;
    if (kind == ROW_CONTINUOUS && nf == 4 && rr->order[4] == 4 && rr->order[5] == 5) {
        nk = 4; /* continuous,a,alpha,d,theta: no limits to give */
    } else if (kind == ROW_CONTINUOUS && row_fields_ok(rr, nf)) {
        if (fields[rr->order[4]][0] != '\0' || fields[rr->order[5]][0] != '\0') {
            cli_reader_report(&rr->in, line, "a continuous joint has no limits: leave min and max empty");
            return -1;
        }
        nk = 4;
    } else if (!row_fields_ok(rr, nf)) {
        cli_reader_report(&rr->in, line, "%s fields in a %s%srobot row: %d, expected %d (a,alpha,d,theta,min,max)%s",
                   nf < ROBOT_COLUMNS ? "too few" : "too many", kind == ROW_REVOLUTE ? "" : row_kind_name[kind],
                   kind == ROW_REVOLUTE ? "" : " ", nf, ROBOT_COLUMNS,
                   kind == ROW_CONTINUOUS ? " with min and max empty, or 4" : "");
        return -1;
    }
    for (k = 0; k < nk; k++) {
        const char *f = fields[rr->order[k]];
        cli_num r = cli_parse_real(f, &v[k]);
        if (r != CLI_NUM_OK) {
            cli_reader_report(&rr->in, line, "robot column '%s': '%s' %s", column_name[k], f, cli_num_phrase(r));
            return -1;
        }
    }
    return vmax_number(rr, fields, nf, v);
}

/* The pending frame rows become joint n's P (or the base before joint 1). */
static void take_frames(robot_reader *rr, swarmik_joint_def *j)
{
    if (!rr->pending)
        return;
    if (rr->n == 0) {
        rr->def.has_base = 1;
        memcpy(rr->def.base, rr->frame, sizeof rr->frame);
    } else {
        j->kind |= SWARMIK_JOINT_PRE;
        memcpy(j->pre, rr->frame, sizeof rr->frame);
    }
    rr->pending = 0;
}

/* A length of the robot within CLI_MAX_LENGTH: 0, or -1 after a message. */
static int length_ok(robot_reader *rr, const char *what, double v)
{
    if (fabs(v) <= CLI_MAX_LENGTH)
        return 0;
    cli_reader_report(&rr->in, rr->in.line, "%s = %.9g m is beyond %g m: no arm is this large", what, v,
                      CLI_MAX_LENGTH);
    return -1;
}

/* One joint row into rr->def.joint[rr->n] (when there is room). */
static int read_joint(robot_reader *rr, char *fields[], int nf, int kind)
{
    long line = rr->in.line;
    double v[ROBOT_COLUMNS + 1] = {0, 0, 0, 0, 0, 0, 0};
    swarmik_joint_def *j;
    swarmik_dh *row;
    char what[40];
    if (joint_numbers(rr, fields, nf, kind, v) != 0)
        return -1;
    snprintf(what, sizeof what, "joint %d: a", rr->n + 1);
    if (length_ok(rr, what, v[0]) != 0)
        return -1;
    snprintf(what, sizeof what, "joint %d: d", rr->n + 1);
    if (length_ok(rr, what, v[2]) != 0)
        return -1;
    snprintf(what, sizeof what, "joint %d: min", rr->n + 1);
    if (kind == ROW_PRISMATIC && length_ok(rr, what, v[4]) != 0)
        return -1;
    snprintf(what, sizeof what, "joint %d: max", rr->n + 1);
    if (kind == ROW_PRISMATIC && length_ok(rr, what, v[5]) != 0)
        return -1;
    if (kind != ROW_CONTINUOUS && v[4] > v[5]) {
        cli_reader_report(&rr->in, line, "joint %d: min %.9g is above max %.9g", rr->n + 1, v[4], v[5]);
        return -1;
    }
    if (rr->n >= SWARMIK_MAX_JOINTS) {
        cli_reader_report(&rr->in, line, "more than %d joints (SWARMIK_MAX_JOINTS of this build)",
                   SWARMIK_MAX_JOINTS);
        return -1;
    }
    j = &rr->def.joint[rr->n];
    memset(j, 0, sizeof *j);
    row = &j->dh;
    row->a = (swarmik_real)v[0];
    row->alpha = cli_table_deg2rad(v[1]);
    row->d = (swarmik_real)v[2];
    row->theta_offset = cli_table_deg2rad(v[3]);
    if (kind == ROW_PRISMATIC) {
        j->kind = SWARMIK_JOINT_PRISMATIC;
        row->qmin = (swarmik_real)v[4];
        row->qmax = (swarmik_real)v[5];
    } else {
        j->kind = kind == ROW_CONTINUOUS ? SWARMIK_JOINT_UNLIMITED : 0u;
        row->qmin = cli_table_deg2rad(v[4]);
        row->qmax = cli_table_deg2rad(v[5]);
    }
    if (rr->modified)
        j->kind |= SWARMIK_JOINT_MODIFIED;
    rr->vmax[rr->n] = kind == ROW_PRISMATIC ? (swarmik_real)v[VMAX_COLUMN]
                                            : cli_table_deg2rad(v[VMAX_COLUMN]);
    if (!isfinite((double)(row->qmax - row->qmin))) {
        cli_reader_report(&rr->in, line, "joint %d: the range from min %.9g to max %.9g is too large",
                   rr->n + 1, v[4], v[5]);
        return -1;
    }
    take_frames(rr, j);
    return 0;
}

/*
 * frame,x,y,z,roll,pitch,yaw (metres, degrees: Trans Rz(yaw) Ry(pitch)
 * Rx(roll), URDF's origin) or frame,x,y,z,qx,qy,qz,qw (a quaternion, any
 * length but 0, normalised here).
 */
static int read_frame(robot_reader *rr, char *fields[], int nf)
{
    long line = rr->in.line;
    double v[7];
    swarmik_real T[12];
    int k;
    if (nf != 6 && nf != 7) {
        cli_reader_report(&rr->in, line,
                   "a frame row has 6 numbers (x,y,z,roll,pitch,yaw) or 7 (x,y,z,qx,qy,qz,qw), not %d", nf);
        return -1;
    }
    for (k = 0; k < nf; k++) {
        cli_num r = cli_parse_real(fields[k], &v[k]);
        if (r != CLI_NUM_OK) {
            cli_reader_report(&rr->in, line, "frame value %d: '%s' %s", k + 1, fields[k], cli_num_phrase(r));
            return -1;
        }
    }
    if (length_ok(rr, "frame x", v[0]) != 0 || length_ok(rr, "frame y", v[1]) != 0 ||
        length_ok(rr, "frame z", v[2]) != 0)
        return -1;
    if (cli_frame_from_values(v, nf, T) != 0) {
        cli_reader_report(&rr->in, line, "frame quaternion has length 0 (or too large)");
        return -1;
    }
    if (rr->pending)
        swarmik_transform_mul(rr->frame, rr->frame, T);
    else
        memcpy(rr->frame, T, sizeof T);
    rr->pending = 1;
    return 0;
}

int cli_frame_from_values(const double v[], int nv, swarmik_real T[12])
{
    swarmik_real xyz[3];
    int k;
    for (k = 0; k < 3; k++)
        xyz[k] = (swarmik_real)v[k];
    if (nv == 6) {
        swarmik_real rpy[3];
        for (k = 0; k < 3; k++)
            rpy[k] = cli_table_deg2rad(v[3 + k]);
        swarmik_transform_rpy(T, xyz, rpy);
        return 0;
    }
    {
        double x = v[3], y = v[4], z = v[5], w = v[6];
        double len = sqrt(x * x + y * y + z * z + w * w);
        if (!(len > 0) || !isfinite(len))
            return -1;
        x /= len;
        y /= len;
        z /= len;
        w /= len;
        T[0] = (swarmik_real)(1 - 2 * (y * y + z * z));
        T[1] = (swarmik_real)(2 * (x * y - z * w));
        T[2] = (swarmik_real)(2 * (x * z + y * w));
        T[4] = (swarmik_real)(2 * (x * y + z * w));
        T[5] = (swarmik_real)(1 - 2 * (x * x + z * z));
        T[6] = (swarmik_real)(2 * (y * z - x * w));
        T[8] = (swarmik_real)(2 * (x * z - y * w));
        T[9] = (swarmik_real)(2 * (y * z + x * w));
        T[10] = (swarmik_real)(1 - 2 * (x * x + y * y));
        T[3] = xyz[0];
        T[7] = xyz[1];
        T[11] = xyz[2];
    }
    return 0;
}

/* dh,standard or dh,modified: the convention of the joint rows after it. */
static int read_convention(robot_reader *rr, char *fields[], int nf)
{
    if (nf == 1 && strcmp(fields[0], "standard") == 0) {
        rr->modified = 0;
        return 0;
    }
    if (nf == 1 && strcmp(fields[0], "modified") == 0) {
        rr->modified = 1;
        return 0;
    }
    cli_reader_report(&rr->in, rr->in.line,
               "a dh row is 'dh,standard' or 'dh,modified'");
    return -1;
}

/* ignore,FRAME,FRAME: two frame numbers (fk --frames'), checked against the chain at the end. */
static int read_ignore(robot_reader *rr, char *fields[], int nf)
{
    long line = rr->in.line;
    int k, f[2];
    if (nf != 2) {
        cli_reader_report(&rr->in, line, "an ignore row names two frames (ignore,FRAME,FRAME), not %d", nf);
        return -1;
    }
    for (k = 0; k < 2; k++) {
        double v;
        if (cli_parse_real(fields[k], &v) != CLI_NUM_OK || v != floor(v) || v < 0 ||
            v > SWARMIK_MAX_JOINTS) {
            cli_reader_report(&rr->in, line, "ignore: '%s' is not a frame number 0..%d (fk --frames)",
                              fields[k], SWARMIK_MAX_JOINTS);
            return -1;
        }
        f[k] = (int)v;
    }
    if (rr->nignore >= CLI_MAX_IGNORE) {
        cli_reader_report(&rr->in, line, "more than %d ignore rows", CLI_MAX_IGNORE);
        return -1;
    }
    rr->ignore[rr->nignore].fa = f[0];
    rr->ignore[rr->nignore].fb = f[1];
    rr->ignore[rr->nignore++].line = line;
    return 0;
}

/* The ignore rows name frames of the chain: 0, or -1 after a message per row. */
static int ignores_fit(robot_reader *rr)
{
    int i, bad = 0;
    for (i = 0; i < rr->nignore; i++)
        if (rr->ignore[i].fa > rr->n || rr->ignore[i].fb > rr->n) {
            cli_reader_report(&rr->in, rr->ignore[i].line,
                              "ignore: frame %d is beyond the chain (frames 0..%d)",
                              rr->ignore[i].fa > rr->n ? rr->ignore[i].fa : rr->ignore[i].fb, rr->n);
            bad = 1;
        }
    return bad ? -1 : 0;
}

/* The first field is not a number: the line is a header. */
static int looks_like_header(char *fields[], int nf)
{
    double v;
    return nf > 0 && cli_parse_real(fields[0], &v) == CLI_NUM_SYNTAX;
}

/* Cut a '#' comment off the end of a row (outside quotes). */
static void cut_comment(char *s)
{
    int quoted = 0;
    for (; *s != '\0'; s++) {
        if (*s == '"')
            quoted = !quoted;
        else if (*s == '#' && !quoted) {
            *s = '\0';
            return;
        }
    }
}

/* A keyword row: 0 done (or bad, then rr->bad is set), -1 not a keyword row. */
static int read_keyword_row(robot_reader *rr, char *fields[], int nf)
{
    static const char *const words[] = {"revolute", "prismatic", "continuous", "frame", "dh", "ignore"};
    int w, rc;
    for (w = 0; w < 6; w++)
        if (strcmp(fields[0], words[w]) == 0)
            break;
    if (w == 6)
        return -1;
    if (w < 3)
        rr->header_seen = 1; /* a header, if any, comes before the first joint */
    if (w == 3)
        rc = read_frame(rr, fields + 1, nf - 1);
    else if (w == 5)
        rc = read_ignore(rr, fields + 1, nf - 1);
    else if (w == 4)
        rc = read_convention(rr, fields + 1, nf - 1);
    else {
        rc = read_joint(rr, fields + 1, nf - 1, w);
        if (rc == 0 || rr->n >= SWARMIK_MAX_JOINTS)
            rr->n++;
    }
    if (rc != 0)
        rr->bad = 1;
    return 0;
}

static void read_line(robot_reader *rr)
{
    char *fields[CLI_MAX_FIELDS];
    int nf;
    cut_comment(rr->in.buf);
    if (cli_line_is_skippable(rr->in.buf))
        return;
    nf = cli_csv_split(rr->in.buf, fields, CLI_MAX_FIELDS);
    if (nf < 0) {
        cli_reader_report(&rr->in, rr->in.line, "%s", cli_csv_split_error(nf));
        rr->bad = 1;
        return;
    }
    if (nf > CLI_MAX_FIELDS)
        nf = CLI_MAX_FIELDS + 1; /* too many for any row: only the count is looked at */
    if (nf <= CLI_MAX_FIELDS && read_keyword_row(rr, fields, nf) == 0)
        return;
    if (!rr->header_seen && looks_like_header(fields, nf <= CLI_MAX_FIELDS ? nf : 0)) {
        rr->header_seen = 1;
        if (read_header(rr, fields, nf) != 0) {
            rr->bad = 1;
            default_order(rr);
        }
        return;
    }
    rr->header_seen = 1;
    if (read_joint(rr, fields, nf, ROW_REVOLUTE) != 0) {
        rr->bad = 1;
        if (rr->n < SWARMIK_MAX_JOINTS)
            return;
    }
    rr->n++;
}

static int robot_read(FILE *fp, const char *name, FILE *msg, long line0, swarmik_robot *robot,
                      swarmik_real vmax[], cli_robot_parts *parts)
{
    robot_reader rr; /* 4 KiB of line buffer, 3 KiB of def: fine on the CLI's stack, and reentrant */
    cli_line st;
    swarmik_status ss;
    memset(&rr, 0, sizeof rr);
    cli_reader_init(&rr.in, fp, name, msg);
    rr.in.line = line0;
    default_order(&rr);
    robot->n = 0;
    while ((st = cli_reader_next_data(&rr.in)) != CLI_LINE_EOF) {
        if (st == CLI_LINE_OK)
            read_line(&rr);
        else
            rr.bad = 1;
        if (st == CLI_LINE_IOERR)
            break;
        if (rr.in.reports >= CLI_ROBOT_MAX_ERRORS) {
            cli_report(msg, name, 0, "stopped reading after %d errors: is this a robot file?",
                       CLI_ROBOT_MAX_ERRORS);
            break;
        }
    }
    if (!rr.bad && rr.n > 0 && ignores_fit(&rr) != 0)
        rr.bad = 1;
    cli_reader_summary(&rr.in);
    if (rr.n == 0 && !rr.bad) {
        cli_report(msg, name, 0, "robot file has no joints");
        return CLI_EXIT_DATAERR;
    }
    if (rr.bad)
        return CLI_EXIT_DATAERR;
    if (rr.pending) { /* frames after the last joint: the tool */
        rr.def.has_tool = 1;
        memcpy(rr.def.tool, rr.frame, sizeof rr.frame);
    }
    rr.def.n = rr.n;
    ss = swarmik_robot_build(robot, &rr.def);
    if (ss != SWARMIK_OK) {
        cli_report(msg, name, 0, "robot rejected: %s", swarmik_status_name(ss));
        return CLI_EXIT_DATAERR;
    }
    if (vmax != NULL)
        memcpy(vmax, rr.vmax, sizeof rr.vmax);
    if (parts != NULL) {
        parts->nignore = rr.nignore;
        memcpy(parts->ignore, rr.ignore, sizeof rr.ignore);
    }
    return 0;
}

int cli_robot_read(FILE *fp, const char *name, FILE *msg, swarmik_robot *robot)
{
    return robot_read(fp, name, msg, 0, robot, NULL, NULL);
}

/*
 * A URDF starts with '<' after blanks and maybe a UTF-8 byte order mark; a
 * robot file cannot.  The first cap bytes read to tell are kept in prefix
 * (*len bytes), so either reader sees the file whole; blanks past them are
 * skipped (as many as there are), their line ends counted in *more_lines.
 */
static int looks_like_xml(FILE *fp, char prefix[], size_t cap, size_t *len, long *more_lines)
{
    int c;
    *len = 0;
    *more_lines = 0;
    for (;;) {
        c = getc(fp);
        if (c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == 0xEF || c == 0xBB || c == 0xBF) {
            if (*len < cap)
                prefix[(*len)++] = (char)c;
            else
                *more_lines += c == '\n';
            continue;
        }
        if (c == EOF && ferror(fp) && errno == EINTR) {
            clearerr(fp); /* a signal: it acts now, else reading goes on */
            cli_signal_check();
            continue;
        }
        if (c != EOF)
            ungetc(c, fp);
        return c == '<';
    }
}

int cli_robot_read_any(FILE *fp, const char *name, FILE *msg, const char *base, const char *tip,
                       swarmik_robot *robot, swarmik_real vmax[])
{
    return cli_robot_read_parts(fp, name, msg, base, tip, robot, vmax, NULL);
}

int cli_robot_read_parts(FILE *fp, const char *name, FILE *msg, const char *base, const char *tip,
                         swarmik_robot *robot, swarmik_real vmax[], cli_robot_parts *parts)
{
    char prefix[256];
    size_t len, k;
    long lines;
    if (looks_like_xml(fp, prefix, sizeof prefix, &len, &lines))
        return cli_urdf_read(fp, name, msg, prefix, len, lines, base, tip, robot, vmax, parts);
    robot->n = 0;
    if (base != NULL || tip != NULL) {
        cli_report(msg, name, 0, "--base and --tip need a URDF; this is a robot file");
        return CLI_EXIT_USAGE;
    }
    for (k = 0; k < len; k++) /* the blank lines skipped still count */
        lines += prefix[k] == '\n';
    return robot_read(fp, name, msg, lines, robot, vmax, parts);
}

int cli_robot_load_chain(FILE *msg, const char *path, const char *base, const char *tip,
                         swarmik_robot *robot)
{
    return cli_robot_load_speeds(msg, path, base, tip, robot, NULL);
}

int cli_robot_load_speeds(FILE *msg, const char *path, const char *base, const char *tip,
                          swarmik_robot *robot, swarmik_real vmax[])
{
    return cli_robot_load_parts(msg, path, base, tip, robot, vmax, NULL);
}

int cli_robot_load_parts(FILE *msg, const char *path, const char *base, const char *tip,
                         swarmik_robot *robot, swarmik_real vmax[], cli_robot_parts *parts)
{
    const char *name;
    FILE *fp;
    int rc;
    if (vmax != NULL)
        memset(vmax, 0, SWARMIK_MAX_JOINTS * sizeof vmax[0]); /* the paper's arm states none */
    if (path == NULL) {
        if (base != NULL || tip != NULL) {
            cli_error(msg, "--base and --tip name links of a URDF given with --robot");
            return CLI_EXIT_USAGE;
        }
        swarmik_robot_paper(robot);
        return 0;
    }
    rc = cli_open_input(msg, path, &name, &fp);
    if (rc != 0)
        return rc;
    if (parts != NULL) {
        size_t n = strlen(name) + 1;
        parts->name = malloc(n);
        if (parts->name == NULL) {
            cli_close_input(fp);
            cli_error(msg, "out of memory");
            return CLI_EXIT_OSERR;
        }
        memcpy(parts->name, name, n);
    }
    rc = cli_robot_read_parts(fp, name, msg, base, tip, robot, vmax, parts);
    cli_close_input(fp);
    return rc;
}

int cli_robot_load(FILE *msg, const char *path, swarmik_robot *robot)
{
    return cli_robot_load_chain(msg, path, NULL, NULL, robot);
}

int cli_joint_is_prismatic(const swarmik_robot *robot, int j)
{
    return (robot->kind[j] & SWARMIK_JOINT_PRISMATIC) != 0;
}

int cli_parse_units(const char *word, cli_units *u)
{
    if (strcmp(word, "deg") == 0)
        *u = CLI_UNITS_DEG;
    else if (strcmp(word, "rad") == 0)
        *u = CLI_UNITS_RAD;
    else
        return -1;
    return 0;
}

double cli_joint_to_user(const swarmik_robot *robot, int j, swarmik_real q, cli_units u)
{
    return cli_joint_is_prismatic(robot, j) || u == CLI_UNITS_RAD ? (double)q : (double)swarmik_rad2deg(q);
}

swarmik_real cli_joint_from_user(const swarmik_robot *robot, int j, double v, cli_units u)
{
    return cli_joint_is_prismatic(robot, j) || u == CLI_UNITS_RAD ? (swarmik_real)v
                                                                   : swarmik_deg2rad((swarmik_real)v);
}
