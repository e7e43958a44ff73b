/*
 * cmd_reach.c - `swarmik reach`: a reachability map, voxel by voxel.
 *
 * The voxels are the points k * step (k whole) inside the box, so the
 * planes x = 0, y = 0 and z = 0 through the base are in every map; voxel v
 * (x slowest, z fastest) has poses v * P + 1 .. v * P + P (P = orientations
 * times rolls), pose id solved by the library's IK session with the seed
 * swarmik_seed_derive(seed, id), as `swarmik solve` seeds a row of that id,
 * and started from the answer of the voxel's nearest pose reached before it
 * (pose_start).  So a voxel's row depends on nothing but the voxel: --part I/N computes the
 * voxels with v % N == I - 1, and the parts, merged and sorted, are the map.
 * Memory is one session and one row, whatever the map's size.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "cli.h"
#include "commands.h"
#include "opts.h"
#include "output.h"
#include "progress.h"
#include "robotfile.h"

/* More voxels than this are refused (a typing error, not a map). */
#define REACH_MAX_VOXELS 1000000000.0
/* Orientations times rolls per voxel, at most. */
#define REACH_MAX_POSES 10000L
/* The hybrid's budget per pose unless --iters says otherwise: attempts (session.h). */
#define REACH_ATTEMPTS 4
/* Voxel rows are handed on at least this often (seconds). */
#define REACH_FLUSH_S 0.1

enum { OPT_BOX = CLI_SOLVE_EXTRA_ID, OPT_STEP, OPT_ORIENTATIONS, OPT_ROLLS, OPT_AXIS,
       OPT_ANSWERS, OPT_POSES, OPT_PART };

static const cli_option reach_options[] = {
    {"box", 0, 1, OPT_BOX},
    {"step", 0, 1, OPT_STEP},
    {"orientations", 'k', 1, OPT_ORIENTATIONS},
    {"rolls", 0, 1, OPT_ROLLS},
    {"axis", 0, 0, OPT_AXIS},
    {"answers", 0, 1, OPT_ANSWERS},
    {"poses", 0, 1, OPT_POSES},
    {"part", 0, 1, OPT_PART},
    {NULL, 0, 0, 0}
};

void cli_help_reach(FILE *out)
{
    fprintf(out,
            "usage: swarmik reach [--box X0,Y0,Z0,X1,Y1,Z1] [--step M] [-k K] [--rolls R | --axis]\n"
            "                     [--part I/N] [--answers FILE] [--poses FILE] [solve options]\n"
            "\n"
            "A reachability map: for each voxel of a grid, how many of a fixed set of tool\n"
            "orientations the arm reaches there.  The voxels are the points k * M (k whole)\n"
            "in the box, so the planes through the base are in the map; each voxel's poses\n"
            "are K directions spread evenly over the sphere (a Fibonacci sphere), each with\n"
            "R rolls about itself; each pose is solved with the seed of its number (as\n"
            "`swarmik solve` seeds a row), from the answer of the voxel's nearest pose\n"
            "reached before it, if any.\n"
            "Output: x,y,z,reached,tried,index  (one row per voxel, sorted: x, then y, then\n"
            "z; index = reached / tried).  A voxel beyond the arm's reach bound (the sphere\n"
            "of `swarmik robot`'s header) is not solved: 0,0,0.\n"
            "\n"
            "      --box X0,Y0,Z0,X1,Y1,Z1  the grid's bounds, m (default: the cube around\n"
            "                       the reach bound)\n"
            "      --step M         voxel size, m (default 0.1); at most %.0e voxels\n"
            "  -k, --orientations K tool directions per voxel (default 50)\n"
            "      --rolls R        turns about each direction, 2 pi r / R (default 1);\n"
            "                       K * R at most %ld\n"
            "      --axis           5-D: only the tool's z axis along each direction (the\n"
            "                       rotation about it free; no --rolls)\n"
            "      --part I/N       only the voxels v with v mod N = I - 1 (v counts from 0\n"
            "                       in output order), for N shards (GNU parallel, Slurm)\n"
            "      --answers FILE   write every pose reached, with its joints:\n"
            "                       id,x,y,z,qx,qy,qz,qw,q1..qN (--axis: ax,ay,az), a\n"
            "                       `swarmik fk --pose` input\n"
            "      --poses FILE     write every pose tried, as `swarmik solve` targets:\n"
            "                       id,x,y,z,qx,qy,qz,qw (--axis: ax,ay,az); id is the\n"
            "                       pose's number, its seed as a solve row's (solve starts\n"
            "                       each cold: other answers than the map's warm starts)\n"
            "\n"
            "Solve options (swarmik solve --help): --solver (default hybrid), --pop,\n"
            "--iters (the hybrid's attempts per pose, default %d here: a pose not reached\n"
            "within them counts as not reached), --budget, --tol, --tol-rot, --rot-weight,\n"
            "--stop-at-tol, --refine, --seed, --robot, --base, --tip and the swarm\n"
            "tunings; the keep-out options --collision, --obstacles, --srdf, --clearance\n"
            "(a pose counts as reached only when its answer keeps the clearance);\n"
            "--progress, -q/--quiet; -h/--help, -V/--version.\n"
            "\n"
            "Example: swarmik reach --robot data/robots/iiwa14.urdf --tip iiwa_link_ee > map.csv\n"
            "Exit status: 0 done, 2 usage error, 65 a bad robot file, 74 a failed write.\n",
            REACH_MAX_VOXELS, REACH_MAX_POSES, REACH_ATTEMPTS);
}

/* ---- the command line ---- */

/* --box X0,Y0,Z0,X1,Y1,Z1: six finite numbers, each min below its max. */
static int parse_box(const char *arg, double box[6], char *err, size_t errlen)
{
    const char *p = arg;
    char field[64];
    int k;
    for (k = 0; k < 6; k++) {
        size_t n = strcspn(p, ",");
        if (n >= sizeof field || (p[n] == '\0') != (k == 5))
            break;
        memcpy(field, p, n);
        field[n] = '\0';
        if (cli_parse_real(field, &box[k]) != CLI_NUM_OK)
            break;
        p += n + (p[n] == ',');
    }
    if (k < 6) {
        snprintf(err, errlen, "--box '%.60s': expected six numbers X0,Y0,Z0,X1,Y1,Z1 (m)", arg);
        return -1;
    }
    for (k = 0; k < 3; k++)
        if (!(box[k] < box[k + 3])) {
            snprintf(err, errlen, "--box '%.60s': %c0 = %g is not below %c1 = %g", arg, 'X' + k,
                     box[k], 'X' + k, box[k + 3]);
            return -1;
        }
    return 0;
}

/* --part I/N: 1 <= I <= N. */
static int parse_part(const char *arg, long *part, long *parts, char *err, size_t errlen)
{
    const char *slash = strchr(arg, '/');
    char head[32];
    size_t n = slash != NULL ? (size_t)(slash - arg) : 0;
    if (slash != NULL && n < sizeof head) {
        memcpy(head, arg, n);
        head[n] = '\0';
        if (cli_parse_long(head, 1, 1000000000L, part) == CLI_NUM_OK &&
            cli_parse_long(slash + 1, 1, 1000000000L, parts) == CLI_NUM_OK && *part <= *parts)
            return 0;
    }
    snprintf(err, errlen, "--part '%.40s': expected I/N with 1 <= I <= N (e.g. 3/8)", arg);
    return -1;
}

static int take_reach_option(void *ctx, int id, const char *word, const char *arg, char *err,
                             size_t errlen)
{
    cli_reach_args *r = ctx;
    switch (id) {
    case OPT_BOX:
        r->has_box = 1;
        return parse_box(arg, r->box, err, errlen);
    case OPT_STEP:
        if (cli_parse_real(arg, &r->step) != CLI_NUM_OK || !(r->step > 0)) {
            snprintf(err, errlen, "%.20s '%.40s': expected a voxel size > 0 (m)", word, arg);
            return -1;
        }
        return 0;
    case OPT_ORIENTATIONS:
    case OPT_ROLLS:
        if (cli_parse_long(arg, 1, REACH_MAX_POSES, id == OPT_ROLLS ? &r->rolls : &r->orientations) !=
            CLI_NUM_OK) {
            snprintf(err, errlen, "%.20s '%.40s': expected a count from 1 to %ld", word, arg,
                     REACH_MAX_POSES);
            return -1;
        }
        r->rolls_given |= id == OPT_ROLLS;
        return 0;
    case OPT_AXIS: r->axis = 1; return 0;
    case OPT_ANSWERS: r->answers = arg; return 0;
    case OPT_POSES: r->poses = arg; return 0;
    case OPT_PART: return parse_part(arg, &r->part, &r->parts, err, errlen);
    default:
        snprintf(err, errlen, "unknown option '%.40s'", word);
        return -1;
    }
}

/* reach's own defaults of a solve: the hybrid, a small budget of attempts. */
static void reach_defaults(void *ctx, swarmik_ik_request *req)
{
    (void)ctx;
    req->solver = SWARMIK_SOLVER_HYBRID;
    req->hybrid.max_attempts = REACH_ATTEMPTS;
}

/* The solve options that mean nothing for a map. */
static int refuse_solve_options(const cli_solve_args *s, char *err, size_t errlen)
{
    const char *opt = s->trace != NULL ? "--trace" : s->init != NULL ? "--init"
                      : s->row_starts ? "--row-starts" : s->follow ? "--follow"
                      : s->prefer != NULL ? "--prefer" : s->max_step != NULL ? "--max-step"
                      : s->strict ? "--strict" : s->no_times ? "--no-times" : NULL;
    if (s->input != NULL) {
        snprintf(err, errlen, "reach reads no input (got '%.40s')", s->input);
        return -1;
    }
    if (opt != NULL) {
        snprintf(err, errlen, "%s does not apply to reach (its poses have no start and "
                 "its rows no times)", opt);
        return -1;
    }
    return 0;
}

int cli_reach_parse(int argc, char **argv, cli_reach_args *r, char *err, size_t errlen)
{
    cli_solve_extra extra;
    int rc;
    memset(r, 0, sizeof *r);
    r->step = 0.1;
    r->orientations = 50;
    r->rolls = 1;
    r->part = r->parts = 1;
    extra.options = reach_options;
    extra.take = take_reach_option;
    extra.defaults = reach_defaults;
    extra.ctx = r;
    rc = cli_solve_parse_with(argc, argv, &extra, &r->s, err, errlen);
    if (rc != CLI_PARSE_OK)
        return rc;
    if (refuse_solve_options(&r->s, err, errlen) != 0)
        return CLI_PARSE_USAGE;
    if (r->axis && r->rolls_given) {
        snprintf(err, errlen, "--rolls with --axis: an axis target leaves the roll free");
        return CLI_PARSE_USAGE;
    }
    if (r->orientations * r->rolls > REACH_MAX_POSES) {
        snprintf(err, errlen, "--orientations %ld times --rolls %ld is %ld poses per voxel: at "
                 "most %ld", r->orientations, r->rolls, r->orientations * r->rolls, REACH_MAX_POSES);
        return CLI_PARSE_USAGE;
    }
    r->s.req.mode = r->axis ? SWARMIK_IK_AXIS : SWARMIK_IK_POSE;
    return CLI_PARSE_OK;
}

/* ---- the grid ---- */

/*
 * Grid coordinates k * step, printed as the decimals they are: a step that
 * is a short decimal m / 10^d is kept as (m, d), and k * step computed as
 * (k m) / 10^d, one correctly rounded division, so 3 * 0.1 prints as 0.3.
 */
typedef struct reach_grid {
    double step, m, scale; /* scale 10^d; 0: the step is no short decimal */
    long k0[3], n[3];      /* per axis: the first k and the count */
    double voxels;
} reach_grid;

static double grid_coord(const reach_grid *g, long k)
{
    double km = (double)k * g->m;
    if (g->scale > 0 && fabs(km) < 9007199254740992.0) /* 2^53: k m is exact */
        return km / g->scale;
    return (double)k * g->step;
}

static void grid_step(reach_grid *g, double step)
{
    double scale = 1;
    int d;
    g->step = step;
    g->m = step;
    g->scale = 0;
    for (d = 0; d <= 9; d++) {
        double m = floor(step * scale + 0.5);
        if (m >= 1 && m < 9007199254740992.0 && m / scale == step) {
            g->m = m;
            g->scale = scale;
            return;
        }
        scale *= 10;
    }
}

/* The k range of one axis within [lo, hi]: 0, or -1 when it is too long or empty. */
static int grid_axis(reach_grid *g, int a, double lo, double hi)
{
    double first = ceil(lo / g->step), last = floor(hi / g->step);
    long k0, k1;
    int i;
    if (!(fabs(first) < 1e15 && fabs(last) < 1e15) || last - first + 1 > REACH_MAX_VOXELS) {
        g->n[a] = -1;
        g->voxels = (hi - lo) / g->step;
        return -1;
    }
    k0 = (long)first;
    k1 = (long)last;
    /* lo / step rounds: move to the first and last coordinates within the bounds */
    for (i = 0; i < 2 && grid_coord(g, k0 - 1) >= lo; i++)
        k0--;
    for (i = 0; i < 2 && grid_coord(g, k0) < lo; i++)
        k0++;
    for (i = 0; i < 2 && grid_coord(g, k1 + 1) <= hi; i++)
        k1++;
    for (i = 0; i < 2 && grid_coord(g, k1) > hi; i++)
        k1--;
    g->k0[a] = k0;
    g->n[a] = k1 >= k0 ? k1 - k0 + 1 : 0;
    return 0;
}

/* The grid of the box: 0, or -1 with the reason (naming the option) in err. */
static int grid_make(reach_grid *g, const cli_reach_args *r, const double box[6], char *err,
                     size_t errlen)
{
    int a;
    grid_step(g, r->step);
    g->voxels = 1;
    for (a = 0; a < 3; a++) {
        if (grid_axis(g, a, box[a], box[a + 3]) != 0) {
            snprintf(err, errlen, "--step %g: the box is %.3g voxels long in %c: at most %.0e "
                     "voxels in all", r->step, g->voxels, 'x' + a, REACH_MAX_VOXELS);
            return -1;
        }
        g->voxels *= (double)g->n[a];
    }
    if (g->voxels > REACH_MAX_VOXELS) {
        snprintf(err, errlen, "--step %g: %.0f voxels (%ld x %ld x %ld): at most %.0e", r->step,
                 g->voxels, g->n[0], g->n[1], g->n[2], REACH_MAX_VOXELS);
        return -1;
    }
    if (g->voxels < 1) {
        snprintf(err, errlen, "%s: the box holds no point of the %g m grid", r->has_box ? "--box"
                 : "--step", r->step);
        return -1;
    }
    return 0;
}

/* ---- the map ---- */

/* One reach command's working state: large (the session's), so allocated once. */
typedef struct reach_run {
    const cli_reach_args *a;
    const swarmik_robot *robot;
    FILE *msg;
    reach_grid g;
    long poses;                 /* per voxel: orientations * rolls */
    swarmik_ik_request req;     /* each pose sets its target and seed */
    cli_out out, answers, tried;
    int with_answers, with_poses;
    double flushed;
    /* the voxel's poses so far: orientation, reached, answer (the next poses' starts) */
    swarmik_real orient[REACH_MAX_POSES][4];
    unsigned char reached[REACH_MAX_POSES];
    swarmik_real answer[REACH_MAX_POSES][SWARMIK_MAX_JOINTS];
    swarmik_ik_session session;
} reach_run;

static void put_field(cli_row_text *t, double v, int first)
{
    if (first)
        t->bad |= cli_put_real(t->buf, sizeof t->buf, &t->pos, v);
    else
        cli_row_real(t, v);
}

/* "id,x,y,z,<orientation>" of the current request. */
static void put_pose(cli_row_text *t, const swarmik_ik_request *req, uint64_t id)
{
    int k, n = req->mode == SWARMIK_IK_AXIS ? 3 : 4;
    t->pos = 0;
    t->bad = cli_put_u64(t->buf, sizeof t->buf, &t->pos, id);
    for (k = 0; k < 3; k++)
        put_field(t, (double)req->position[k], 0);
    for (k = 0; k < n; k++)
        put_field(t, (double)req->orientation[k], 0);
}

static void end_line(cli_row_text *t, cli_out *o)
{
    t->bad |= cli_put_char(t->buf, sizeof t->buf, &t->pos, '\n');
    if (!t->bad)
        (void)cli_out_write(o, t->buf, t->pos);
}

/* The orientation of pose o of a voxel into the request (and kept for the later poses). */
static void pose_orientation(reach_run *run, long o)
{
    const cli_reach_args *a = run->a;
    int k;
    if (a->axis) {
        (void)swarmik_sphere_direction(o, a->orientations, run->req.orientation);
        run->req.orientation[3] = 0;
    } else {
        (void)swarmik_orientation(o, a->orientations, a->rolls, run->req.orientation);
    }
    for (k = 0; k < 4; k++)
        run->orient[o][k] = run->req.orientation[k];
}

/* Pose c as pose o's start, if reached and nearer than *best (by *most, the |dot|). */
static void consider(const reach_run *run, long o, long c, long *best, swarmik_real *most)
{
    swarmik_real dot = 0;
    int k;
    if (!run->reached[c])
        return;
    for (k = 0; k < 4; k++)
        dot += run->orient[c][k] * run->orient[o][k];
    dot = dot < 0 ? -dot : dot;
    if (dot > *most) {
        *most = dot;
        *best = c;
    }
}

/*
 * Where pose o starts: the answer of the nearest pose of the voxel reached
 * so far, or none (cold).  On a Fibonacci sphere the nearest neighbours of
 * direction i are i - F for Fibonacci numbers F; with rolls, the same
 * direction's previous roll too.  Nearest: the largest |dot| of the
 * quaternions (of the axes for --axis).
 */
static void pose_start(reach_run *run, long o)
{
    long rolls = run->a->rolls, i = o / rolls, f0 = 1, f1 = 2, best = -1;
    swarmik_real most = -1;
    int k;
    if (o % rolls != 0)
        consider(run, o, o - 1, &best, &most);
    for (; f0 <= i; f1 += f0, f0 = f1 - f0)
        consider(run, o, (i - f0) * rolls + o % rolls, &best, &most);
    run->req.start.has_start = best >= 0;
    for (k = 0; k < run->robot->n && best >= 0; k++)
        run->req.start.q[k] = run->answer[best][k];
}

/* Solve every pose of voxel v at p: the number reached, or -1 when the session refused one. */
static long solve_voxel(reach_run *run, uint64_t v, const double p[3])
{
    cli_row_text t;
    long o, reached = 0;
    int k;
    for (k = 0; k < 3; k++)
        run->req.position[k] = (swarmik_real)p[k];
    for (o = 0; o < run->poses; o++) {
        uint64_t id = v * (uint64_t)run->poses + (uint64_t)o + 1;
        const swarmik_ik_result *res;
        pose_orientation(run, o);
        pose_start(run, o);
        run->reached[o] = 0;
        run->req.seed = swarmik_seed_derive(run->a->s.seed, id);
        if (run->with_poses) {
            put_pose(&t, &run->req, id);
            end_line(&t, &run->tried);
        }
        if (swarmik_ik_session_init(&run->session, run->robot, &run->req) != SWARMIK_OK ||
            swarmik_ik_session_run(&run->session) != SWARMIK_DONE)
            return -1;
        res = swarmik_ik_session_result(&run->session);
        if (res->verdict != SWARMIK_IK_OK)
            continue;
        reached++;
        run->reached[o] = 1;
        for (k = 0; k < run->robot->n; k++)
            run->answer[o][k] = res->q[k];
        if (run->with_answers) {
            put_pose(&t, &run->req, id);
            for (k = 0; k < run->robot->n; k++)
                put_field(&t, cli_joint_to_user(run->robot, k, res->q[k], CLI_UNITS_DEG), 0);
            end_line(&t, &run->answers);
        }
    }
    return reached;
}

/* Voxel v at grid point p: solved (or skipped beyond the reach bound) and its row written. */
static int map_voxel(reach_run *run, uint64_t v, const double p[3])
{
    swarmik_real pr[3] = {(swarmik_real)p[0], (swarmik_real)p[1], (swarmik_real)p[2]};
    long reached = 0, tried = 0;
    cli_row_text t;
    int k;
    if (!swarmik_robot_beyond_reach(run->robot, pr)) {
        reached = solve_voxel(run, v, p);
        if (reached < 0)
            return -1;
        tried = run->poses;
    }
    t.pos = 0;
    t.bad = 0;
    for (k = 0; k < 3; k++)
        put_field(&t, p[k], k == 0);
    t.bad |= cli_put_char(t.buf, sizeof t.buf, &t.pos, ',');
    t.bad |= cli_put_long(t.buf, sizeof t.buf, &t.pos, reached);
    t.bad |= cli_put_char(t.buf, sizeof t.buf, &t.pos, ',');
    t.bad |= cli_put_long(t.buf, sizeof t.buf, &t.pos, tried);
    put_field(&t, tried > 0 ? (double)reached / (double)tried : 0.0, 0);
    end_line(&t, &run->out);
    if (cli_clock(NULL) - run->flushed >= REACH_FLUSH_S) {
        (void)cli_out_flush(&run->out);
        run->flushed = cli_clock(NULL);
    }
    return 0;
}

static int output_failed(const reach_run *run)
{
    return cli_out_failed(&run->out) || (run->with_answers && cli_out_failed(&run->answers)) ||
           (run->with_poses && cli_out_failed(&run->tried));
}

/* Every voxel of this part, in output order: 0, or -1 after a message. */
static int map_voxels(reach_run *run)
{
    const reach_grid *g = &run->g;
    const cli_reach_args *a = run->a;
    cli_progress prog;
    uint64_t v = 0;
    long i[3];
    int rc = 0;
    cli_progress_begin(&prog, a->s.progress, NULL, run->msg);
    for (i[0] = 0; i[0] < g->n[0] && rc == 0; i[0]++)
        for (i[1] = 0; i[1] < g->n[1] && rc == 0; i[1]++)
            for (i[2] = 0; i[2] < g->n[2] && rc == 0 && !output_failed(run); i[2]++, v++) {
                double p[3];
                int k;
                if (v % (uint64_t)a->parts != (uint64_t)(a->part - 1))
                    continue;
                for (k = 0; k < 3; k++)
                    p[k] = grid_coord(g, g->k0[k] + i[k]);
                rc = map_voxel(run, v, p);
                if (rc != 0)
                    cli_error(run->msg, "reach: the IK session refused the poses at %g,%g,%g",
                              p[0], p[1], p[2]);
                cli_progress_row(&prog);
            }
    cli_progress_end(&prog);
    return rc;
}

static void write_headers(reach_run *run)
{
    const char *orient = run->a->axis ? "ax,ay,az" : "qx,qy,qz,qw";
    int j;
    (void)cli_out_puts(&run->out, "x,y,z,reached,tried,index\n");
    if (run->with_poses)
        (void)cli_out_printf(&run->tried, "id,x,y,z,%s\n", orient);
    if (run->with_answers) {
        (void)cli_out_printf(&run->answers, "id,x,y,z,%s", orient);
        for (j = 0; j < run->robot->n; j++)
            (void)cli_out_printf(&run->answers, ",q%d", j + 1);
        (void)cli_out_puts(&run->answers, "\n");
    }
}

/* --answers and --poses: opened (never the robot file), 0; or the exit status. */
static int open_files(reach_run *run)
{
    cli_file_id robot = cli_file_id_path(run->a->s.robot);
    int rc;
    if (run->a->answers != NULL) {
        rc = cli_out_open_file(&run->answers, run->a->answers, "--answers", &robot, 1, run->msg);
        if (rc != 0)
            return rc;
        run->with_answers = 1;
    }
    if (run->a->poses != NULL) {
        cli_file_id both[2];
        both[0] = robot;
        both[1] = cli_file_id_path(run->a->answers);
        rc = cli_out_open_file(&run->tried, run->a->poses, "--poses", both,
                               run->a->answers != NULL ? 2 : 1, run->msg);
        if (rc != 0)
            return rc;
        run->with_poses = 1;
    }
    return 0;
}

/* Close an output file: 0, or CLI_EXIT_IOERR after a message. */
static int close_file(cli_out *o, int open, FILE *msg)
{
    int rc;
    if (!open)
        return 0;
    rc = cli_out_close(o, msg) != 0 ? CLI_EXIT_IOERR : 0;
    cli_out_close_file(o);
    return rc;
}

static int reach_map(reach_run *run)
{
    int rc = open_files(run), files;
    if (rc != 0) {
        (void)close_file(&run->answers, run->with_answers, run->msg);
        return rc;
    }
    cli_out_stdout(&run->out);
    write_headers(run);
    run->flushed = cli_clock(NULL);
    rc = map_voxels(run) != 0 ? CLI_EXIT_DATAERR : CLI_EXIT_OK;
    files = close_file(&run->answers, run->with_answers, run->msg);
    files |= close_file(&run->tried, run->with_poses, run->msg);
    if (cli_out_close(&run->out, run->msg) != 0 || files != 0)
        return CLI_EXIT_IOERR;
    return rc;
}

/* The hook of every pose: a signal ends the process after an iteration, with whole lines out. */
static int watch_signals(void *ctx, const swarmik_result *r)
{
    (void)ctx;
    (void)r;
    cli_signal_check();
    return 0;
}

/* The box: --box, or the cube around the reach bound. */
static void map_box(const cli_reach_args *a, const swarmik_robot *robot, double box[6])
{
    swarmik_real c[3], radius;
    int k;
    if (a->has_box) {
        for (k = 0; k < 6; k++)
            box[k] = a->box[k];
        return;
    }
    swarmik_robot_reach(robot, c, &radius);
    for (k = 0; k < 3; k++) {
        box[k] = (double)c[k] - (double)radius;
        box[k + 3] = (double)c[k] + (double)radius;
    }
}

int cli_cmd_reach(int argc, char **argv, FILE *msg)
{
    cli_reach_args a;
    swarmik_robot robot;
    swarmik_collision *model;
    reach_run *run;
    double box[6];
    char err[200];
    int rc = cli_reach_parse(argc, argv, &a, err, sizeof err);
    if (rc == CLI_PARSE_HELP) {
        cli_help_reach(stdout);
        return cli_finish_output(msg);
    }
    if (rc == CLI_PARSE_VERSION) {
        cli_print_version(stdout);
        return cli_finish_output(msg);
    }
    if (rc != CLI_PARSE_OK) {
        cli_error(msg, "reach: %s", err);
        if (msg != NULL)
            fputs("usage: swarmik reach [options]   (swarmik reach --help for more)\n", msg);
        return CLI_EXIT_USAGE;
    }
    rc = cli_keepout_load(msg, &a.s.ko, a.s.robot, a.s.base, a.s.tip, &robot, NULL, &model);
    if (rc != 0)
        return rc;
    /* Hundreds of KiB (the session's state): once per command, zeroed, freed below. */
    run = calloc(1, sizeof *run);
    if (run == NULL) {
        cli_error(msg, "reach: out of memory (%lu bytes)", (unsigned long)sizeof *run);
        free(model);
        return CLI_EXIT_OSERR;
    }
    map_box(&a, &robot, box);
    if (grid_make(&run->g, &a, box, err, sizeof err) != 0) {
        cli_error(msg, "reach: %s", err);
        free(run);
        free(model);
        return CLI_EXIT_USAGE;
    }
    run->a = &a;
    run->robot = &robot;
    run->msg = msg;
    run->poses = a.orientations * a.rolls;
    run->req = a.s.req;
    run->req.hooks.trace = watch_signals;
    run->req.collision = model; /* keep-out: a pose is reached only when its answer is clear */
    run->req.clearance = (swarmik_real)a.s.ko.clearance;
    rc = reach_map(run);
    free(run);
    free(model);
    return rc;
}
