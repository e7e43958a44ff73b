/*
 * cmd_robot.c - `swarmik robot`: print the robot in use as a robot file.
 *
 * The output reads back with --robot and gives the same poses: lengths and
 * angles are printed with the digits that read back to the model's values
 * (9 when they do, as before, else up to 17), fixed transforms as frame rows.
 * --exact prints the library's own values (radians, C99 hex floats) so two
 * robots can be compared to the bit; --format c prints a C initializer of
 * the library's swarmik_robot_def, for firmware (swarmik_robot_build).
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "cli.h"
#include "commands.h"
#include "opts.h"
#include "robotfile.h"

enum { OPT_ROBOT = 1, OPT_BASE, OPT_TIP, OPT_EXACT, OPT_FORMAT, OPT_SPHERES, OPT_HELP, OPT_VERSION };

static const cli_option robot_options[] = {
    {"robot", 'r', 1, OPT_ROBOT},
    {"base", 0, 1, OPT_BASE},
    {"tip", 0, 1, OPT_TIP},
    {"exact", 0, 0, OPT_EXACT},
    {"format", 0, 1, OPT_FORMAT},
    {"spheres", 0, 0, OPT_SPHERES},
    CLI_KEEPOUT_FILE_OPTIONS,
    {"help", 'h', 0, OPT_HELP},
    {"version", 'V', 0, OPT_VERSION},
    {NULL, 0, 0, 0}
};

void cli_help_robot(FILE *out)
{
    fprintf(out,
            "usage: swarmik robot [--robot FILE [--base LINK] [--tip LINK]] [--exact | --format c]\n"
            "       swarmik robot --spheres [--robot FILE ...] [--collision FILE] [--srdf FILE]\n"
            "\n"
            "Print the robot in use as a robot file (docs/cli.md, \"Robot files\"): frame\n"
            "rows for the base, tool and fixed transforms, dh,modified where Craig's\n"
            "convention is used, and one row per joint, a,alpha,d,theta,min,max (metres\n"
            "and degrees; min and max in metres for a prismatic joint), and vmax\n"
            "(degrees/s, m/s) when the robot states velocity limits, with its reach bound\n"
            "as a comment.  It reads back with --robot and gives the same poses and limits.\n"
            "\n"
            "  -r, --robot FILE robot file or URDF (default: the paper's 7-DOF arm)\n"
            "      --base LINK, --tip LINK  URDF: the chain (default: root, only leaf)\n"
            "      --exact      the values as the library holds them: radians, hex floats\n"
            "      --format c   a C initializer of swarmik_robot_def (swarmik_robot_build)\n"
            "      --spheres    the collision model instead, as a --collision file: rows\n"
            "                   frame,x,y,z,r (the frame fk --frames numbers, centre in it,\n"
            "                   metres), each URDF <collision> shape's spheres after a\n"
            "                   comment with the shape and its overshoot (the farthest a\n"
            "                   point of the spheres lies outside it), then ignore,A,B rows\n"
            "                   for the frame pairs never checked (robot file, --srdf)\n"
            "      --collision FILE, --srdf FILE  the model's files, as fk and solve read\n"
            "                   them (--obstacles FILE: read and checked, not printed)\n"
            "  -h, --help       this help\n"
            "  -V, --version    the version\n");
}

/* Shortest of %.9g, %.15g..%.17g whose value read back by conv equals v. */
static void put_exact(char *buf, size_t cap, double v, int degrees, swarmik_real want)
{
    static const int digits[] = {9, 15, 16, 17};
    int k;
    if (v == 0.0)
        v = fabs(v); /* -0 prints as 0 */
    for (k = 0; k < 4; k++) {
        double back;
        snprintf(buf, cap, "%.*g", digits[k], v);
        back = strtod(buf, NULL);
        if ((degrees ? cli_table_deg2rad(back) : (swarmik_real)back) == want)
            return;
    }
}

static void print_len(swarmik_real v, const char *sep)
{
    char t[40];
    put_exact(t, sizeof t, (double)v, 0, v);
    printf("%s%s", t, sep);
}

static void print_deg(swarmik_real rad, const char *sep)
{
    char t[40];
    put_exact(t, sizeof t, (double)swarmik_rad2deg(rad), 1, rad);
    printf("%s%s", t, sep);
}

/*
 * A frame row: rpy in degrees when pitch is away from +-90 degrees (there
 * the angles are ill-conditioned), else the quaternion form.
 */
static void print_frame(const swarmik_real T[12], const char *why)
{
    double r00 = (double)T[0], r10 = (double)T[4], r20 = (double)T[8];
    double cp = sqrt(r00 * r00 + r10 * r10);
    int k;
    printf("frame,");
    for (k = 0; k < 3; k++)
        print_len(T[4 * k + 3], ",");
    if (cp > 1e-3) {
        double rpy[3];
        rpy[0] = atan2((double)T[9], (double)T[10]);
        rpy[1] = atan2(-r20, cp);
        rpy[2] = atan2(r10, r00);
        for (k = 0; k < 3; k++)
            print_deg((swarmik_real)rpy[k], k < 2 ? "," : "");
    } else {
        swarmik_real q[4];
        swarmik_transform_quat(T, q);
        for (k = 0; k < 4; k++)
            print_len(q[k], k < 3 ? "," : "");
    }
    printf("  # %s\n", why);
}

/* A joint's velocity limit as the vmax column has it (degrees/s, m/s), or nothing. */
static void print_vmax(const swarmik_robot *robot, int i, const swarmik_real vmax[])
{
    if (vmax == NULL)
        return;
    printf(",");
    if (vmax[i] > 0) {
        if (robot->kind[i] & SWARMIK_JOINT_PRISMATIC)
            print_len(vmax[i], "");
        else
            print_deg(vmax[i], "");
    }
}

static void print_joint(const swarmik_robot *robot, int i, const swarmik_real vmax[])
{
    const swarmik_dh *j = &robot->joint[i];
    unsigned kind = robot->kind[i];
    if (kind & SWARMIK_JOINT_PRISMATIC)
        printf("prismatic,");
    else if (kind & SWARMIK_JOINT_UNLIMITED)
        printf("continuous,");
    print_len(j->a, ",");
    print_deg(j->alpha, ",");
    print_len(j->d, ",");
    if (kind & SWARMIK_JOINT_UNLIMITED) {
        print_deg(j->theta_offset, vmax != NULL ? ",," : "");
    } else {
        print_deg(j->theta_offset, ",");
        if (kind & SWARMIK_JOINT_PRISMATIC) {
            print_len(j->qmin, ",");
            print_len(j->qmax, "");
        } else {
            print_deg(j->qmin, ",");
            print_deg(j->qmax, "");
        }
    }
    print_vmax(robot, i, vmax);
    printf("\n");
}

/* The robot file; vmax (NULL: no joint has a velocity limit) as a seventh column. */
static void print_file(const swarmik_robot *robot, const swarmik_real vmax[])
{
    int i, modified = 0;
    printf("# a_m,alpha_deg,d_m,theta_deg,min_deg,max_deg%s\n", vmax != NULL ? ",vmax_deg_s" : "");
    printf("a,alpha,d,theta,min,max%s\n", vmax != NULL ? ",vmax" : "");
    if (robot->has_base)
        print_frame(robot->base, "base");
    for (i = 0; i < robot->n; i++) {
        int m = (robot->kind[i] & SWARMIK_JOINT_MODIFIED) != 0;
        if (robot->kind[i] & SWARMIK_JOINT_PRE)
            print_frame(robot->pre[i], "fixed, before the next joint");
        if (m != modified)
            printf("dh,%s\n", m ? "modified" : "standard");
        modified = m;
        print_joint(robot, i, vmax);
    }
    if (robot->has_tool)
        print_frame(robot->tool, "tool");
}

static void print_hex(const swarmik_real *v, int n, const char *sep)
{
    int k;
    for (k = 0; k < n; k++)
        printf("%a%s", (double)v[k], k + 1 < n ? "," : sep);
}

static void print_exact(const swarmik_robot *robot)
{
    int i;
    printf("# exact: radians as C99 hex floats\n");
    if (robot->has_base) {
        printf("# base,");
        print_hex(robot->base, 12, "\n");
    }
    for (i = 0; i < robot->n; i++) {
        const swarmik_dh *j = &robot->joint[i];
        if (robot->kind[i] & SWARMIK_JOINT_PRE) {
            printf("# pre,");
            print_hex(robot->pre[i], 12, "\n");
        }
        if (robot->kind[i] != 0)
            printf("# kind %u\n", robot->kind[i]);
        printf("%a,%a,%a,%a,%a,%a\n", (double)j->a, (double)j->alpha, (double)j->d,
               (double)j->theta_offset, (double)j->qmin, (double)j->qmax);
    }
    if (robot->has_tool) {
        printf("# tool,");
        print_hex(robot->tool, 12, "\n");
    }
}

static void print_c_reals(const swarmik_real *v, int n)
{
    int k;
    printf("{");
    for (k = 0; k < n; k++)
        printf("SWARMIK_R(%.17g)%s", (double)v[k] == 0.0 ? 0.0 : (double)v[k], k + 1 < n ? ", " : "");
    printf("}");
}

/*
 * A file name inside a C comment: printable ASCII as it is, other bytes as
 * \xNN, a backslash as \x5c, and a slash next to a star as \x2f, so no name
 * can end the comment (a crafted path would otherwise put code into the
 * output) or open one inside it (-Wcomment).
 */
static void print_c_comment_text(const char *s)
{
    const unsigned char *p = (const unsigned char *)s;
    for (; *p != '\0'; p++) {
        int star = (p > (const unsigned char *)s && p[-1] == '*') || p[1] == '*';
        if (*p >= 0x20 && *p < 0x7f && *p != '\\' && !(*p == '/' && star))
            putchar(*p);
        else
            printf("\\x%02x", *p);
    }
}

/* The robot as `static const swarmik_robot_def swarmik_robot_file = {...};`. */
static void print_c(const swarmik_robot *robot, const char *source)
{
    int i;
    printf("/* swarmik robot --format c: ");
    print_c_comment_text(source != NULL ? source : "the paper's arm");
    printf(".  Build with swarmik_robot_build(). */\n");
    printf("#include \"swarmik.h\"\n\n");
    printf("#if SWARMIK_MAX_JOINTS < %d\n#error \"this robot has %d joints\"\n#endif\n\n", robot->n,
           robot->n);
    printf("static const swarmik_robot_def swarmik_robot_file = {\n");
    printf("    .n = %d,\n    .has_base = %d,\n    .has_tool = %d,\n", robot->n, robot->has_base,
           robot->has_tool);
    printf("    .base = ");
    print_c_reals(robot->base, 12);
    printf(",\n    .tool = ");
    print_c_reals(robot->tool, 12);
    printf(",\n    .joint = {\n");
    for (i = 0; i < robot->n; i++) {
        const swarmik_dh *j = &robot->joint[i];
        swarmik_real dh[6];
        dh[0] = j->a;
        dh[1] = j->alpha;
        dh[2] = j->d;
        dh[3] = j->theta_offset;
        dh[4] = j->qmin;
        dh[5] = j->qmax;
        printf("        {.dh = ");
        print_c_reals(dh, 6);
        printf(",\n         .kind = %uu", robot->kind[i]);
        if (robot->kind[i] & SWARMIK_JOINT_PRE) {
            printf(",\n         .pre = ");
            print_c_reals(robot->pre[i], 12);
        }
        printf("},\n");
    }
    printf("    },\n};\n");
}

static const char *const shape_name[] = {"sphere", "box", "cylinder", "capsule", "mesh"};

/* The model as a --collision file (robot --spheres). */
static void print_spheres(const swarmik_collision *c, const cli_robot_parts *p, int from_urdf)
{
    int i, k, a, b;
    printf("# collision model: %d spheres (reads back with --collision)\nframe,x,y,z,r\n", c->n_spheres);
    for (i = 0; from_urdf && i < p->nshapes; i++) {
        const cli_shape *sh = &p->shape[i];
        printf("# link %s: %s", p->link[sh->link].name, shape_name[sh->kind]);
        if (sh->kind == CLI_SHAPE_BOX)
            printf(" size %.9g %.9g %.9g", sh->dims[0], sh->dims[1], sh->dims[2]);
        else
            printf(" radius %.9g", sh->dims[0]);
        if (sh->kind == CLI_SHAPE_CYLINDER || sh->kind == CLI_SHAPE_CAPSULE)
            printf(" length %.9g", sh->dims[1]);
        printf(": %d sphere%s, overshoot %.3g m\n", sh->count, sh->count == 1 ? "" : "s", sh->overshoot);
        for (k = sh->first; k < sh->first + sh->count; k++) {
            printf("%d,", c->sphere[k].frame);
            print_len(c->sphere[k].c[0], ",");
            print_len(c->sphere[k].c[1], ",");
            print_len(c->sphere[k].c[2], ",");
            print_len(c->sphere[k].r, "\n");
        }
    }
    for (k = 0; !from_urdf && k < c->n_spheres; k++) {
        printf("%d,", c->sphere[k].frame);
        print_len(c->sphere[k].c[0], ",");
        print_len(c->sphere[k].c[1], ",");
        print_len(c->sphere[k].c[2], ",");
        print_len(c->sphere[k].r, "\n");
    }
    for (a = 0; a <= SWARMIK_MAX_JOINTS; a++)
        for (b = a + 1; b <= SWARMIK_MAX_JOINTS; b++)
            if (c->ignore[a][b])
                printf("ignore,%d,%d\n", a, b);
}

/* robot --spheres: 0 or an exit code. */
static int spheres_command(FILE *msg, const char *path, const char *base, const char *tip,
                           const cli_keepout *ko)
{
    cli_robot_parts parts;
    swarmik_collision *c = malloc(sizeof *c);
    swarmik_robot robot;
    int rc;
    if (c == NULL) {
        cli_error(msg, "robot: out of memory");
        return CLI_EXIT_OSERR;
    }
    cli_robot_parts_init(&parts);
    rc = cli_robot_load_parts(msg, path, base, tip, &robot, NULL, &parts);
    if (rc == 0)
        rc = cli_collision_load(msg, &ko->files, &robot, &parts, c);
    if (rc == 0) {
        print_spheres(c, &parts, ko->files.spheres == NULL);
        rc = cli_finish_output(msg);
    }
    cli_robot_parts_free(&parts);
    free(c);
    return rc;
}

int cli_cmd_robot(int argc, char **argv, FILE *msg)
{
    swarmik_robot robot;
    cli_opts s;
    const char *path = NULL, *base = NULL, *tip = NULL, *format = NULL;
    swarmik_real center[3], radius, vmax[SWARMIK_MAX_JOINTS];
    cli_keepout ko;
    cli_robot_parts parts;
    char err[160];
    int id, exact = 0, spheres = 0, rc, i, timed = 0;
    memset(&ko, 0, sizeof ko);
    cli_opts_init(&s, argc, argv);
    while ((id = cli_opts_next(&s, robot_options)) != CLI_OPT_END) {
        if (cli_keepout_take(&ko, id, s.arg, 0, err, sizeof err) == 1) {
            continue;
        } else if (id == OPT_SPHERES) {
            spheres = 1;
        } else if (id == OPT_ROBOT) {
            path = s.arg;
        } else if (id == OPT_BASE) {
            base = s.arg;
        } else if (id == OPT_TIP) {
            tip = s.arg;
        } else if (id == OPT_EXACT) {
            exact = 1;
        } else if (id == OPT_FORMAT && (strcmp(s.arg, "c") == 0 || strcmp(s.arg, "robot") == 0)) {
            format = s.arg;
        } else if (id == OPT_HELP) {
            cli_help_robot(stdout);
            return cli_finish_output(msg);
        } else if (id == OPT_VERSION) {
            cli_print_version(stdout);
            return cli_finish_output(msg);
        } else {
            cli_error(msg, "robot: %s", id == CLI_OPT_OPERAND ? "takes no operands" :
                      id == OPT_FORMAT ? "--format: 'c' or 'robot'" : s.err);
            if (msg != NULL)
                cli_help_robot(msg);
            return CLI_EXIT_USAGE;
        }
    }
    if (cli_keepout_wanted(&ko) && !spheres) {
        cli_error(msg, "robot: --collision and --srdf go with --spheres");
        return CLI_EXIT_USAGE;
    }
    if (spheres && (exact || format != NULL)) {
        cli_error(msg, "robot: --spheres prints the collision model, not the chain (no --exact, --format)");
        return CLI_EXIT_USAGE;
    }
    if (spheres)
        return spheres_command(msg, path, base, tip, &ko);
    cli_robot_parts_init(&parts); /* a robot file's ignore rows, printed after the chain */
    rc = cli_robot_load_parts(msg, path, base, tip, &robot, vmax, &parts);
    if (rc != 0) {
        cli_robot_parts_free(&parts);
        return rc;
    }
    for (i = 0; i < robot.n; i++)
        timed |= vmax[i] > 0;
    if (format != NULL && strcmp(format, "c") == 0) {
        print_c(&robot, path);
        cli_robot_parts_free(&parts);
        return cli_finish_output(msg);
    }
    swarmik_robot_reach(&robot, center, &radius);
    if (robot.general)
        printf("# %d joints; reach: within %.9g m of (%.9g,%.9g,%.9g)\n", robot.n, (double)radius,
               center[0] == 0 ? 0.0 : (double)center[0], center[1] == 0 ? 0.0 : (double)center[1],
               center[2] == 0 ? 0.0 : (double)center[2]);
    else
        printf("# %d joints; reach: within %.9g m of (0,0,%.9g)\n", robot.n, (double)radius,
               (double)center[2]);
    if (exact)
        print_exact(&robot);
    else
        print_file(&robot, timed ? vmax : NULL);
    for (i = 0; i < parts.nignore; i++)
        printf("ignore,%d,%d\n", parts.ignore[i].fa, parts.ignore[i].fb);
    cli_robot_parts_free(&parts);
    return cli_finish_output(msg);
}
