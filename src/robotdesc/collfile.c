/* collfile.c - the collision model from --collision, --obstacles and --srdf (collfile.h). */
#include <math.h>
#include <string.h>
#include "collfile.h"
#include "csv.h"
#include "input.h"
#include "numtext.h"
#include "output.h"
#include "report.h"

/* Past this many errors a file is not what it was given as. */
#define COLL_MAX_ERRORS 20
/* Coordinates and sizes beyond this (m) are refused: no scene is this large. */
#define COLL_HUGE 1e6

typedef struct coll_reader {
    cli_reader in;
    const swarmik_robot *robot;
    const cli_robot_parts *parts;
    swarmik_collision *c;
    int rows, bad;
} coll_reader;

/* n numbers from fields into v, each within COLL_HUGE: 0, or -1 after a message. */
static int numbers(coll_reader *cr, char *fields[], int n, const char *const names[], double v[])
{
    int k;
    for (k = 0; k < n; k++) {
        cli_num r = cli_parse_real(fields[k], &v[k]);
        if (r != CLI_NUM_OK) {
            cli_reader_report(&cr->in, cr->in.line, "%s: '%s' %s", names[k], fields[k], cli_num_phrase(r));
            return -1;
        }
        if (fabs(v[k]) > COLL_HUGE) {
            cli_reader_report(&cr->in, cr->in.line, "%s = %.9g is beyond %g m", names[k], v[k], COLL_HUGE);
            return -1;
        }
    }
    return 0;
}

static int not_negative(coll_reader *cr, const char *what, double v)
{
    if (v >= 0)
        return 0;
    cli_reader_report(&cr->in, cr->in.line, "%s %.9g is negative", what, v);
    return -1;
}

/*
 * A frame by number (0..n) or, for a URDF, by link name: its number, or -1
 * after a message; the link's pose in the frame into *T (NULL: not wanted;
 * the identity for a number).
 */
static int frame_of(coll_reader *cr, const char *word, const swarmik_real **T)
{
    const cli_robot_parts *p = cr->parts;
    long f;
    int l;
    if (T != NULL)
        *T = NULL;
    if (cli_parse_long(word, 0, 1000000, &f) == CLI_NUM_OK) {
        if (f <= cr->robot->n)
            return (int)f;
        cli_reader_report(&cr->in, cr->in.line, "frame %ld is beyond the chain (frames 0..%d, fk --frames)", f,
                          cr->robot->n);
        return -1;
    }
    l = p != NULL ? cli_robot_parts_link(p, word) : -1;
    if (l >= 0 && p->link[l].frame >= 0) {
        if (T != NULL)
            *T = p->link[l].T;
        return p->link[l].frame;
    }
    if (l >= 0)
        cli_reader_report(&cr->in, cr->in.line,
                          "link '%s' is not fixed to the chain (a moving joint off the chain, or above the base)",
                          word);
    else if (p != NULL && p->nlinks > 0)
        cli_reader_report(&cr->in, cr->in.line, "unknown link '%s': not in %s", word, p->name);
    else
        cli_reader_report(&cr->in, cr->in.line, "unknown frame '%s': a frame number 0..%d (fk --frames)", word,
                          cr->robot->n);
    return -1;
}

static int add_ignore(coll_reader *cr, char *fields[], int nf)
{
    int fa, fb;
    if (nf != 3) {
        cli_reader_report(&cr->in, cr->in.line, "an ignore row names two frames (ignore,FRAME,FRAME), not %d",
                          nf - 1);
        return -1;
    }
    if ((fa = frame_of(cr, fields[1], NULL)) < 0 || (fb = frame_of(cr, fields[2], NULL)) < 0)
        return -1;
    return swarmik_collision_ignore(cr->c, fa, fb) == SWARMIK_OK ? 0 : -1;
}

static int full(coll_reader *cr, const char *what, int max, const char *limit)
{
    cli_reader_report(&cr->in, cr->in.line, "more than %d %s (%s of this build)", max, what, limit);
    return -1;
}

/* FRAME,x,y,z,r or ignore,FRAME,FRAME (or the header). */
static int sphere_row(coll_reader *cr, char *fields[], int nf)
{
    static const char *const names[] = {"x", "y", "z", "r"};
    double v[4];
    swarmik_real c[3];
    const swarmik_real *T;
    int f, k;
    if (strcmp(fields[0], "ignore") == 0 && nf != 5)
        return add_ignore(cr, fields, nf);
    if (nf == 5 && cr->rows == 0 && strcmp(fields[0], "frame") == 0 && strcmp(fields[1], "x") == 0)
        return 0; /* the header */
    if (nf != 5) {
        cli_reader_report(&cr->in, cr->in.line, "a sphere row has 5 fields (frame,x,y,z,r), not %d", nf);
        return -1;
    }
    if ((f = frame_of(cr, fields[0], &T)) < 0 || numbers(cr, fields + 1, 4, names, v) != 0 ||
        not_negative(cr, "radius", v[3]) != 0)
        return -1;
    for (k = 0; k < 3; k++) /* a link's centre into its frame */
        c[k] = T == NULL ? (swarmik_real)v[k]
                         : (swarmik_real)((double)T[4 * k] * v[0] + (double)T[4 * k + 1] * v[1] +
                                          (double)T[4 * k + 2] * v[2] + (double)T[4 * k + 3]);
    if (cr->c->n_spheres >= SWARMIK_MAX_SPHERES)
        return full(cr, "spheres", SWARMIK_MAX_SPHERES, "SWARMIK_MAX_SPHERES");
    return swarmik_collision_add_sphere(cr->c, f, c, (swarmik_real)v[3]) == SWARMIK_OK ? 0 : -1;
}

static int box_row(coll_reader *cr, const double v[], swarmik_obstacle *o)
{
    swarmik_real c[3], h[3], q[4];
    double len = sqrt(v[6] * v[6] + v[7] * v[7] + v[8] * v[8] + v[9] * v[9]);
    int k;
    for (k = 0; k < 3; k++) {
        c[k] = (swarmik_real)v[k];
        h[k] = (swarmik_real)v[3 + k];
        if (not_negative(cr, "half size", v[3 + k]) != 0)
            return -1;
    }
    if (!(fabs(len - 1) <= CLI_QUAT_UNIT_TOL)) {
        cli_reader_report(&cr->in, cr->in.line, "box quaternion (qx,qy,qz,qw) has length %.9g, not 1", len);
        return -1;
    }
    for (k = 0; k < 4; k++)
        q[k] = (swarmik_real)v[6 + k];
    return swarmik_obstacle_box(o, c, h, q) == SWARMIK_OK ? 0 : -1;
}

/* sphere,x,y,z,r | capsule,x1,y1,z1,x2,y2,z2,r | box,x,y,z,hx,hy,hz,qx,qy,qz,qw */
static int obstacle_row(coll_reader *cr, char *fields[], int nf)
{
    static const char *const kinds[] = {"sphere", "capsule", "box"};
    static const int want[] = {5, 8, 11};
    static const char *const sn[] = {"x", "y", "z", "r"};
    static const char *const cn[] = {"x1", "y1", "z1", "x2", "y2", "z2", "r"};
    static const char *const bn[] = {"x", "y", "z", "hx", "hy", "hz", "qx", "qy", "qz", "qw"};
    static const char *const *const names[] = {sn, cn, bn};
    swarmik_obstacle o;
    swarmik_real a[3], b[3];
    double v[10];
    int k, i, rc;
    for (k = 0; k < 3; k++)
        if (strcmp(fields[0], kinds[k]) == 0)
            break;
    if (k == 3) {
        cli_reader_report(&cr->in, cr->in.line, "unknown obstacle '%s' (sphere, capsule or box)", fields[0]);
        return -1;
    }
    if (nf != want[k]) {
        cli_reader_report(&cr->in, cr->in.line, "a %s row has %d fields, not %d", kinds[k], want[k], nf);
        return -1;
    }
    if (numbers(cr, fields + 1, nf - 1, names[k], v) != 0)
        return -1;
    for (i = 0; i < 3; i++) {
        a[i] = (swarmik_real)v[i];
        b[i] = (swarmik_real)v[3 + i];
    }
    if (k == 0)
        rc = not_negative(cr, "radius", v[3]) != 0 ? -1
             : swarmik_obstacle_sphere(&o, a, (swarmik_real)v[3]) == SWARMIK_OK ? 0 : -1;
    else if (k == 1)
        rc = not_negative(cr, "radius", v[6]) != 0 ? -1
             : swarmik_obstacle_capsule(&o, a, b, (swarmik_real)v[6]) == SWARMIK_OK ? 0 : -1;
    else
        rc = box_row(cr, v, &o);
    if (rc != 0)
        return -1;
    if (cr->c->n_obstacles >= SWARMIK_MAX_OBSTACLES)
        return full(cr, "obstacles", SWARMIK_MAX_OBSTACLES, "SWARMIK_MAX_OBSTACLES");
    return swarmik_collision_add_obstacle(cr->c, &o) == SWARMIK_OK ? 0 : -1;
}

/* Every data row of fp through row(); 0, or CLI_EXIT_DATAERR after messages. */
static int read_rows(coll_reader *cr, int (*row)(coll_reader *, char *[], int))
{
    char *fields[CLI_MAX_FIELDS];
    cli_line st;
    while ((st = cli_reader_next_data(&cr->in)) != CLI_LINE_EOF) {
        int nf;
        if (st != CLI_LINE_OK) {
            cr->bad = 1;
            if (st == CLI_LINE_IOERR)
                break;
            continue;
        }
        nf = cli_csv_split(cr->in.buf, fields, CLI_MAX_FIELDS);
        if (nf < 0 || nf > CLI_MAX_FIELDS) {
            cli_reader_report(&cr->in, cr->in.line, "%s",
                              nf < 0 ? cli_csv_split_error(nf) : "too many fields");
            cr->bad = 1;
        } else if (row(cr, fields, nf) != 0) {
            cr->bad = 1;
        }
        cr->rows++;
        if (cr->in.reports >= COLL_MAX_ERRORS) {
            cli_report(cr->in.msg, cr->in.name, 0, "stopped reading after %d errors", COLL_MAX_ERRORS);
            break;
        }
    }
    cli_reader_summary(&cr->in);
    return cr->bad ? CLI_EXIT_DATAERR : 0;
}

static void reader_init(coll_reader *cr, FILE *fp, const char *name, FILE *msg, const swarmik_robot *robot,
                        const cli_robot_parts *parts, swarmik_collision *c)
{
    memset(cr, 0, sizeof *cr);
    cli_reader_init(&cr->in, fp, name, msg);
    cr->robot = robot;
    cr->parts = parts;
    cr->c = c;
}

int cli_spheres_read(FILE *fp, const char *name, FILE *msg, const swarmik_robot *robot,
                     const cli_robot_parts *parts, swarmik_collision *c)
{
    coll_reader cr; /* 20 KiB of line buffers: fine on the CLI's stack */
    int rc;
    reader_init(&cr, fp, name, msg, robot, parts, c);
    rc = read_rows(&cr, sphere_row);
    if (rc == 0 && c->n_spheres == 0) {
        cli_report(msg, name, 0, "no spheres (rows frame,x,y,z,r)");
        rc = CLI_EXIT_DATAERR;
    }
    return rc;
}

int cli_obstacles_read(FILE *fp, const char *name, FILE *msg, swarmik_collision *c)
{
    coll_reader cr;
    int rc;
    reader_init(&cr, fp, name, msg, NULL, NULL, c);
    rc = read_rows(&cr, obstacle_row);
    if (rc == 0 && c->n_obstacles == 0) {
        cli_report(msg, name, 0, "no obstacles (rows sphere,..., capsule,... or box,...)");
        rc = CLI_EXIT_DATAERR;
    }
    return rc;
}

/* The URDF's spheres, or a message for each link of the chain with a mesh; 0 or an exit code. */
static int urdf_spheres(FILE *msg, const swarmik_robot *robot, const cli_robot_parts *p, swarmik_collision *c)
{
    int i, k, bad = 0;
    for (i = 0; i < p->nshapes; i++)
        if (p->shape[i].kind == CLI_SHAPE_MESH) {
            cli_report(msg, p->name, p->shape[i].line,
                       "link '%s': its <collision> is a mesh: give the link's spheres with --collision FILE",
                       p->link[p->shape[i].link].name);
            bad = 1;
        }
    if (bad)
        return CLI_EXIT_DATAERR;
    if (p->nspheres > SWARMIK_MAX_SPHERES) {
        cli_report(msg, p->name, 0,
                   "its <collision> shapes make %d spheres, more than %d (SWARMIK_MAX_SPHERES of this build):"
                   " give fewer with --collision FILE", p->nspheres, SWARMIK_MAX_SPHERES);
        return CLI_EXIT_DATAERR;
    }
    if (p->nspheres == 0) {
        cli_report(msg, p->name != NULL ? p->name : "the paper's arm", 0,
                   "no collision spheres: give them with --collision FILE");
        return CLI_EXIT_DATAERR;
    }
    for (k = 0; k < p->nspheres; k++)
        if (swarmik_collision_add_sphere(c, p->sphere[k].frame, p->sphere[k].c, p->sphere[k].r) != SWARMIK_OK) {
            cli_report(msg, p->name, 0, "a <collision> shape is not a sphere model (a size too large?)");
            return CLI_EXIT_DATAERR;
        }
    (void)robot;
    return 0;
}

/* Open path and run the reader on it. */
static int read_file(FILE *msg, const char *path, const swarmik_robot *robot, const cli_robot_parts *parts,
                     swarmik_collision *c, int which)
{
    const char *name;
    FILE *fp;
    int rc = cli_open_input(msg, path, &name, &fp);
    if (rc != 0)
        return rc;
    rc = which == 0   ? cli_spheres_read(fp, name, msg, robot, parts, c)
         : which == 1 ? cli_obstacles_read(fp, name, msg, c)
                      : cli_srdf_read(fp, name, msg, parts, c);
    cli_close_input(fp);
    return rc;
}

int cli_collision_load(FILE *msg, const cli_collision_files *files, const swarmik_robot *robot,
                       const cli_robot_parts *parts, swarmik_collision *c)
{
    int i, rc;
    swarmik_collision_init(c);
    if (files->srdf != NULL && (parts == NULL || parts->nlinks == 0)) {
        cli_error(msg, "--srdf names the links of a URDF: give the robot as a URDF with --robot");
        return CLI_EXIT_USAGE;
    }
    rc = files->spheres != NULL ? read_file(msg, files->spheres, robot, parts, c, 0)
                                : urdf_spheres(msg, robot, parts, c);
    if (rc == 0 && files->obstacles != NULL)
        rc = read_file(msg, files->obstacles, robot, parts, c, 1);
    if (rc == 0 && files->srdf != NULL)
        rc = read_file(msg, files->srdf, robot, parts, c, 2);
    for (i = 0; rc == 0 && i < parts->nignore; i++)
        (void)swarmik_collision_ignore(c, parts->ignore[i].fa, parts->ignore[i].fb);
    if (rc == 0 && swarmik_collision_check(c, robot) != SWARMIK_OK) {
        cli_error(msg, "the collision model does not fit the robot");
        rc = CLI_EXIT_DATAERR;
    }
    return rc;
}

/* --- SRDF ----------------------------------------------------------------- */

#if !defined(SWARMIK_URDF) || SWARMIK_URDF

#include "urdf.h"

typedef struct srdf_doc {
    XML_Parser parser;
    const char *name;
    FILE *msg;
    const cli_robot_parts *parts;
    swarmik_collision *c;
    int depth, bad, pairs;
} srdf_doc;

static void srdf_fail(srdf_doc *d, const char *fmt, const char *a, const char *b)
{
    if (!d->bad)
        cli_report(d->msg, d->name, (long)XML_GetCurrentLineNumber(d->parser), fmt, a, b);
    d->bad = 1;
    XML_StopParser(d->parser, XML_FALSE);
}

static const char *srdf_attr(const char **atts, const char *key)
{
    int i;
    for (i = 0; atts[i] != NULL; i += 2)
        if (strcmp(atts[i], key) == 0)
            return atts[i + 1];
    return NULL;
}

static void XMLCALL srdf_start(void *ud, const XML_Char *el, const XML_Char **atts)
{
    srdf_doc *d = (srdf_doc *)ud;
    const char *n1, *n2;
    int l1, l2;
    d->depth++;
    if (d->bad)
        return;
    if (d->depth == 1 && strcmp(el, "robot") != 0) {
        srdf_fail(d, "the root element is <%s>, not <robot>: not an SRDF%s", el, "");
        return;
    }
    if (strcmp(el, "disable_collisions") != 0)
        return;
    n1 = srdf_attr(atts, "link1");
    n2 = srdf_attr(atts, "link2");
    if (n1 == NULL || n2 == NULL) {
        srdf_fail(d, "<disable_collisions> needs link1 and link2%s%s", "", "");
        return;
    }
    l1 = cli_robot_parts_link(d->parts, n1);
    l2 = cli_robot_parts_link(d->parts, n2);
    if (l1 < 0 || l2 < 0) {
        srdf_fail(d, "<disable_collisions>: no link '%s' in %s", l1 < 0 ? n1 : n2, d->parts->name);
        return;
    }
    d->pairs++;
    if (d->parts->link[l1].frame >= 0 && d->parts->link[l2].frame >= 0)
        (void)swarmik_collision_ignore(d->c, d->parts->link[l1].frame, d->parts->link[l2].frame);
}

static void XMLCALL srdf_end(void *ud, const XML_Char *el)
{
    (void)el;
    ((srdf_doc *)ud)->depth--;
}

static int srdf_parse(srdf_doc *d, FILE *fp)
{
    int fed = cli_xml_feed(d->parser, fp, d->msg, d->name);
    if (fed < 0 || d->bad)
        return -1;
    if (fed == 1) {
        cli_report(d->msg, d->name, (long)XML_GetCurrentLineNumber(d->parser), "not well-formed XML: %s",
                   XML_ErrorString(XML_GetErrorCode(d->parser)));
        return -1;
    }
    return 0;
}

int cli_srdf_read(FILE *fp, const char *name, FILE *msg, const cli_robot_parts *parts, swarmik_collision *c)
{
    srdf_doc d;
    int rc;
    memset(&d, 0, sizeof d);
    d.name = name;
    d.msg = msg;
    d.parts = parts;
    d.c = c;
    d.parser = XML_ParserCreate(NULL);
    if (d.parser == NULL) {
        cli_report(msg, name, 0, "out of memory");
        return CLI_EXIT_OSERR;
    }
    XML_SetUserData(d.parser, &d);
    XML_SetElementHandler(d.parser, srdf_start, srdf_end);
    rc = srdf_parse(&d, fp);
    XML_ParserFree(d.parser);
    if (rc == 0 && d.pairs == 0) {
        cli_report(msg, name, 0, "no <disable_collisions> in this SRDF");
        rc = -1;
    }
    return rc == 0 ? 0 : CLI_EXIT_DATAERR;
}

#else /* URDF=0: no expat */

int cli_srdf_read(FILE *fp, const char *name, FILE *msg, const cli_robot_parts *parts, swarmik_collision *c)
{
    (void)fp;
    (void)parts;
    (void)c;
    cli_report(msg, name, 0, "an SRDF is XML, and this swarmik was built without XML support (make URDF=0)");
    return CLI_EXIT_DATAERR;
}

#endif
