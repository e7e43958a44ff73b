/* solve_rows.c - the columns and values of `swarmik solve`'s input (solve_rows.h). */
#include <math.h>
#include <string.h>
#include "cli.h"
#include "solve_rows.h"

/* Targets farther out would overflow squared distances in float; no arm is this large. */
#define CLI_MAX_COORD 1e15

/* How far from unit length a quaternion or axis may be (ROS's tolerance). */
#define CLI_UNIT_TOL 1e-6

/*
 * The optional orientation: all of qx,qy,qz,qw (pose) or all of ax,ay,az
 * (axis) or none of them; 0, or -1 after a message.
 */
static int map_orientation(cli_solve_columns *c, cli_table *t, FILE *msg)
{
    static const char *const names[2][4] = {{"qx", "qy", "qz", "qw"}, {"ax", "ay", "az", NULL}};
    int col[2][4], found[2] = {0, 0}, g, k;
    for (g = 0; g < 2; g++)
        for (k = 0; k < 4 && names[g][k] != NULL; k++) {
            col[g][k] = cli_table_column(t, names[g][k]);
            if (col[g][k] == -2)
                return -1;
            found[g] += col[g][k] >= 0;
        }
    c->mode = SWARMIK_IK_POSITION;
    if (found[0] > 0 && found[1] > 0) {
        cli_report(msg, t->in.name, t->header_line,
                   "both an orientation (qx,qy,qz,qw) and a tool axis (ax,ay,az): give one of them");
        return -1;
    }
    for (g = 0; g < 2; g++) {
        int n = g == 0 ? 4 : 3;
        if (found[g] == 0)
            continue;
        for (k = 0; k < n; k++)
            if (col[g][k] < 0) {
                cli_report(msg, t->in.name, t->header_line,
                           "missing column '%s' (%s needs all of %s)", names[g][k],
                           g == 0 ? "an orientation" : "a tool axis", g == 0 ? "qx,qy,qz,qw" : "ax,ay,az");
                return -1;
            }
        for (k = 0; k < n; k++)
            c->orient[k] = col[g][k];
        c->mode = g == 0 ? SWARMIK_IK_POSE : SWARMIK_IK_AXIS;
    }
    return 0;
}

/* row_starts: the q1..qN columns; follow: the optional `path` column.  0, or -1. */
static int map_path_columns(cli_solve_columns *c, cli_table *t, FILE *msg, int n, int follow,
                            int row_starts)
{
    char name[16];
    int j;
    c->path = -1;
    c->t = -1;
    if (follow && ((c->path = cli_table_column(t, "path")) == -2 ||
                   (c->t = cli_table_column(t, "t")) == -2))
        return -1;
    for (j = 0; j < n && row_starts; j++) {
        snprintf(name, sizeof name, "q%d", j + 1);
        c->q[j] = cli_table_column(t, name);
        if (c->q[j] == -1)
            cli_report(msg, t->in.name, t->header_line,
                       "missing column '%s' (--row-starts reads q1..q%d)", name, n);
        if (c->q[j] < 0)
            return -1;
    }
    return 0;
}

int cli_solve_columns_map(cli_solve_columns *c, cli_table *t, FILE *msg, int n, int follow,
                          int row_starts)
{
    static const char *const axis[3] = {"x", "y", "z"};
    int k;
    for (k = 0; k < 3; k++) {
        c->x[k] = cli_table_column(t, axis[k]);
        if (c->x[k] == -1) {
            cli_report(msg, t->in.name, t->header_line,
                       "missing column '%s' (targets need x,y,z)", axis[k]);
            cli_table_hint(t, axis[k]);
        }
        if (c->x[k] < 0)
            return -1;
    }
    c->id = cli_table_column(t, "id");
    if (c->id == -2)
        return -1;
    if (map_orientation(c, t, msg) != 0)
        return -1;
    return map_path_columns(c, t, msg, n, follow, row_starts);
}

/* The row's quaternion or axis, checked for unit length: 0, or -1 after a message. */
static int parse_orientation(const cli_solve_columns *c, cli_table *t, swarmik_real orient[4])
{
    static const char *const names[2][4] = {{"qx", "qy", "qz", "qw"}, {"ax", "ay", "az", ""}};
    int k, n = c->mode == SWARMIK_IK_POSE ? 4 : 3, which = c->mode == SWARMIK_IK_POSE ? 0 : 1;
    double v[4] = {0, 0, 0, 1}, norm = 0;
    orient[0] = orient[1] = orient[2] = 0;
    orient[3] = 1;
    if (c->mode == SWARMIK_IK_POSITION)
        return 0;
    for (k = 0; k < n; k++) {
        const char *f = t->fields[c->orient[k]];
        cli_num r = cli_parse_real(f, &v[k]);
        if (r != CLI_NUM_OK) {
            cli_reader_report(&t->in, t->in.line, "%s: '%s' %s", names[which][k], f,
                              cli_num_phrase(r));
            return -1;
        }
        norm += v[k] * v[k];
    }
    norm = sqrt(norm);
    if (!(norm > 0) || fabs(norm - 1) > CLI_UNIT_TOL) {
        cli_reader_report(&t->in, t->in.line,
                   "%s has length %.9g, not 1 (within %g): %s", which == 0 ? "the quaternion qx,qy,qz,qw"
                   : "the axis ax,ay,az", norm, CLI_UNIT_TOL,
                   norm > 0 ? "normalise it" : "a zero vector has no direction");
        return -1;
    }
    for (k = 0; k < n; k++)
        orient[k] = (swarmik_real)v[k];
    return 0;
}

int cli_solve_row_target(const cli_solve_columns *c, cli_table *t, uint64_t *id,
                         swarmik_ik_request *req)
{
    static const char *const axis[3] = {"x", "y", "z"};
    int k;
    *id = (uint64_t)t->ordinal;
    if (c->id >= 0 && cli_parse_u64(t->fields[c->id], id) != CLI_NUM_OK) {
        cli_reader_report(&t->in, t->in.line, "id '%s' is not a non-negative integer",
                          t->fields[c->id]);
        return -1;
    }
    for (k = 0; k < 3; k++) {
        const char *f = t->fields[c->x[k]];
        double v;
        cli_num r = cli_parse_real(f, &v);
        if (r != CLI_NUM_OK) {
            cli_reader_report(&t->in, t->in.line, "%s: '%s' %s", axis[k], f, cli_num_phrase(r));
            return -1;
        }
        if (v > CLI_MAX_COORD || v < -CLI_MAX_COORD) {
            cli_reader_report(&t->in, t->in.line, "%s: '%s' is beyond %g m", axis[k], f,
                              CLI_MAX_COORD);
            return -1;
        }
        req->position[k] = (swarmik_real)v;
    }
    req->mode = c->mode;
    return parse_orientation(c, t, req->orientation);
}

int cli_solve_row_time(const cli_solve_columns *c, cli_table *t, double *seconds)
{
    const char *f = t->fields[c->t];
    cli_num r = cli_parse_real(f, seconds);
    if (r != CLI_NUM_OK) {
        cli_reader_report(&t->in, t->in.line, "t: '%s' %s", f, cli_num_phrase(r));
        return -1;
    }
    return 0;
}

int cli_solve_row_start(const cli_solve_columns *c, cli_table *t, const swarmik_robot *robot,
                        cli_units u, swarmik_real q[])
{
    char err[200];
    int j;
    for (j = 0; j < robot->n; j++) {
        const char *f = t->fields[c->q[j]];
        double v;
        cli_num r = cli_parse_real(f, &v);
        if (r != CLI_NUM_OK) {
            cli_reader_report(&t->in, t->in.line, "start q%d: '%s' %s", j + 1, f,
                              cli_num_phrase(r));
            return -1;
        }
        if (cli_joint_value(robot, j, v, 0, u, &q[j], err, sizeof err) != 0) {
            cli_reader_report(&t->in, t->in.line, "start %s", err);
            return -1;
        }
    }
    return 0;
}

int cli_solve_parse_init(const swarmik_robot *robot, const char *arg, cli_units u, swarmik_real q[],
                         char *err, size_t errlen)
{
    char buf[CLI_LINE_MAX + 1], *p, *comma;
    int n = 0;
    if (strlen(arg) >= sizeof buf) {
        snprintf(err, errlen, "--init: too long");
        return -1;
    }
    memcpy(buf, arg, strlen(arg) + 1); /* fits: checked above */
    for (p = buf; p != NULL; p = comma != NULL ? comma + 1 : NULL) {
        double v;
        cli_num r;
        comma = strchr(p, ',');
        if (comma != NULL)
            *comma = '\0';
        if (n >= robot->n) {
            n++;
            continue; /* counted for the message */
        }
        r = cli_parse_real(p, &v);
        if (r != CLI_NUM_OK) {
            snprintf(err, errlen, "--init: q%d '%.40s' %s", n + 1, p, cli_num_phrase(r));
            return -1;
        }
        if (cli_joint_value(robot, n, v, 0, u, &q[n], err, errlen) != 0) {
            char why[200];
            snprintf(why, sizeof why, "%s", err);
            snprintf(err, errlen, "--init: %.150s", why);
            return -1;
        }
        n++;
    }
    if (n != robot->n) {
        snprintf(err, errlen, "--init: %d value%s for a robot of %d joints (one per joint, "
                 "comma-separated)", n, n == 1 ? "" : "s", robot->n);
        return -1;
    }
    return 0;
}

/* A timed path's step for this row into req->dt (after_prev: the start is the last answer). */
static int row_time(cli_solve_path *p, const cli_solve_columns *c, cli_table *t, int after_prev,
                    swarmik_ik_request *req)
{
    req->dt = 0;
    if (!p->timed)
        return 0;
    if (c->t >= 0 && !(p->dt > 0)) {
        if (cli_solve_row_time(c, t, &p->row_t) != 0)
            return -1;
        if (after_prev && !(p->row_t > p->prev_t)) {
            cli_reader_report(&t->in, t->in.line, "t %.17g is not after the previous "
                              "answer's t %.17g (t increases within a path)", p->row_t,
                              p->prev_t);
            return -1;
        }
        if (after_prev)
            req->dt = (swarmik_real)(p->row_t - p->prev_t);
        return 0;
    }
    req->dt = (swarmik_real)p->dt;
    return 0;
}

int cli_solve_row_path(cli_solve_path *p, const cli_solve_columns *c, cli_table *t,
                       const swarmik_robot *robot, cli_units u, swarmik_ik_request *req)
{
    swarmik_real q[SWARMIK_MAX_JOINTS];
    const swarmik_real *from = NULL;
    int j;
    if (p->row_starts) {
        if (cli_solve_row_start(c, t, robot, u, q) != 0)
            return -1;
        from = q;
    } else if (p->follow) {
        if (c->path >= 0) {
            const char *v = t->fields[c->path];
            if (strcmp(v, p->prev_path) != 0)
                p->have_prev = 0; /* a new path: its chain starts afresh */
            snprintf(p->prev_path, sizeof p->prev_path, "%s", v);
        }
        from = p->have_prev ? p->prev : NULL;
    }
    if (from == NULL && p->has_init)
        from = p->init;
    if (row_time(p, c, t, from != NULL && from == p->prev, req) != 0)
        return -1;
    req->start.has_start = from != NULL;
    for (j = 0; j < robot->n && from != NULL; j++)
        req->start.q[j] = from[j];
    return 0;
}

void cli_solve_path_answer(cli_solve_path *p, const swarmik_real q[], int n)
{
    int j;
    for (j = 0; j < n; j++)
        p->prev[j] = q[j];
    p->have_prev = 1;
    p->prev_t = p->row_t;
}

int cli_solve_path_timing(cli_solve_path *p, const cli_solve_columns *c, cli_table *t, FILE *msg,
                          double velocity_scale, int hybrid, const swarmik_real vmax[], int n,
                          const char *robot_name)
{
    int j;
    p->timed = p->dt > 0 || c->t >= 0;
    if (!p->timed && velocity_scale > 0) {
        cli_report(msg, t->in.name, t->header_line,
                   "--velocity-scale: the path is not timed (give --dt or a t column)");
        return -1;
    }
    if (p->timed && !hybrid) {
        cli_report(msg, t->in.name, t->header_line,
                   "a t column times the path: that needs --solver hybrid (its retries from the start)");
        return -1;
    }
    for (j = 0; j < n && p->timed; j++)
        if (!(vmax[j] > 0)) {
            cli_error(msg, "solve: %s: joint %d has no velocity limit (a URDF's <limit "
                      "velocity>, a robot file's vmax column): a timed path needs one per joint",
                      robot_name != NULL ? robot_name : "the built-in arm", j + 1);
            return -1;
        }
    return 0;
}
