/*
 * solve_args.c - `swarmik solve`'s command line: one table of options.
 *
 * To add a solve option: one line in solve_options[] (its name, which
 * solvers it tunes, the library config fields it sets) and, for a tuning
 * option, its handler (tune_*), which parses the value into the library's
 * request (session.h); then its line in cli_help_solve and swarmik.1.
 * Tuning options are applied after the whole command line is read (the
 * solver may come last), in table order (so --pso-variant resets the PSO
 * constants before --c1 and the others override them); the library's
 * config check then has the last word, and its verdict names the field,
 * which the table turns back into the option.
 */
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "cli.h"
#include "commands.h"
#include "opts.h"

enum {
    OPT_SOLVER = 1, OPT_POP, OPT_ITERS, OPT_LIMIT, OPT_SELECTION, OPT_VARIANT, OPT_C1, OPT_C2,
    OPT_CHI, OPT_WSTART, OPT_WEND, OPT_VMAX, OPT_TOL, OPT_TOL_ROT, OPT_ROT_WEIGHT, OPT_STOP_AT_TOL,
    OPT_REFINE, OPT_SEED, OPT_ROBOT, OPT_BASE, OPT_TIP, OPT_TRACE,
    OPT_NO_TIMES, OPT_STRICT, OPT_PROGRESS, OPT_QUIET, OPT_HELP, OPT_VERSION,
    OPT_INIT, OPT_ROW_STARTS, OPT_FOLLOW, OPT_PREFER, OPT_MAX_STEP, OPT_DT, OPT_VSCALE,
    OPT_SOLUTIONS, OPT_DISTINCT, OPT_ALIASES, OPT_UNITS, OPT_PRINT_PREFERENCE, OPT_BUDGET,
    OPT_LOOKAHEAD
};

/* Which solvers an option tunes: one bit per swarmik_solver_kind. */
#define K_ABC (1u << SWARMIK_SOLVER_ABC)
#define K_PSO (1u << SWARMIK_SOLVER_PSO)
#define K_GABC (1u << SWARMIK_SOLVER_GABC)
#define K_HYBRID (1u << SWARMIK_SOLVER_HYBRID)
#define K_SWARMS (K_ABC | K_GABC)
#define K_ALL (K_ABC | K_PSO | K_GABC | K_HYBRID)

typedef int (*tune_fn)(swarmik_ik_request *req, const char *word, const char *arg, char *err,
                       size_t errlen);

typedef struct solve_option {
    cli_option opt;     /* name, short name, takes a value, id */
    unsigned solvers;   /* K_* of the solvers it tunes; 0: not a tuning option */
    tune_fn tune;       /* the handler of a tuning option */
    const char *fields; /* the config fields it sets, ' '-separated (the check's verdict) */
} solve_option;

static int tune_pop(swarmik_ik_request *req, const char *word, const char *arg, char *err, size_t errlen);
static int tune_iters(swarmik_ik_request *req, const char *word, const char *arg, char *err, size_t errlen);
static int tune_budget(swarmik_ik_request *req, const char *word, const char *arg, char *err, size_t errlen);
static int tune_limit(swarmik_ik_request *req, const char *word, const char *arg, char *err, size_t errlen);
static int tune_selection(swarmik_ik_request *req, const char *word, const char *arg, char *err, size_t errlen);
static int tune_variant(swarmik_ik_request *req, const char *word, const char *arg, char *err, size_t errlen);
static int tune_c1(swarmik_ik_request *req, const char *word, const char *arg, char *err, size_t errlen);
static int tune_c2(swarmik_ik_request *req, const char *word, const char *arg, char *err, size_t errlen);
static int tune_chi(swarmik_ik_request *req, const char *word, const char *arg, char *err, size_t errlen);
static int tune_wstart(swarmik_ik_request *req, const char *word, const char *arg, char *err, size_t errlen);
static int tune_wend(swarmik_ik_request *req, const char *word, const char *arg, char *err, size_t errlen);
static int tune_vmax(swarmik_ik_request *req, const char *word, const char *arg, char *err, size_t errlen);
static int tune_refine(swarmik_ik_request *req, const char *word, const char *arg, char *err, size_t errlen);

static const solve_option solve_options[] = {
    {{"solver", 'a', 1, OPT_SOLVER}, 0, NULL, NULL},
    {{"pop", 'p', 1, OPT_POP}, K_ALL, tune_pop, "colony particles swarm.colony"},
    {{"iters", 'i', 1, OPT_ITERS}, K_ALL, tune_iters, "max_cycles max_iterations max_attempts"},
    {{"budget", 0, 1, OPT_BUDGET}, K_HYBRID, tune_budget, "max_evaluations"},
    {{"limit", 0, 1, OPT_LIMIT}, K_SWARMS, tune_limit, "limit"},
    {{"selection", 0, 1, OPT_SELECTION}, K_SWARMS, tune_selection, "selection"},
    {{"pso-variant", 0, 1, OPT_VARIANT}, K_PSO, tune_variant, "variant"},
    {{"c1", 0, 1, OPT_C1}, K_PSO, tune_c1, "c1"},
    {{"c2", 0, 1, OPT_C2}, K_PSO, tune_c2, "c2"},
    {{"chi", 0, 1, OPT_CHI}, K_PSO, tune_chi, "chi"},
    {{"w-start", 0, 1, OPT_WSTART}, K_PSO, tune_wstart, "w_start"},
    {{"w-end", 0, 1, OPT_WEND}, K_PSO, tune_wend, "w_end"},
    {{"vmax", 0, 1, OPT_VMAX}, K_PSO, tune_vmax, "vmax_frac"},
    {{"tol", 't', 1, OPT_TOL}, 0, NULL, NULL},
    {{"tol-rot", 0, 1, OPT_TOL_ROT}, 0, NULL, NULL},
    {{"rot-weight", 0, 1, OPT_ROT_WEIGHT}, 0, NULL, NULL},
    {{"stop-at-tol", 0, 0, OPT_STOP_AT_TOL}, 0, NULL, NULL},
    {{"refine", 0, 0, OPT_REFINE}, K_ALL, tune_refine, "refine refine_cfg"},
    {{"seed", 's', 1, OPT_SEED}, 0, NULL, NULL},
    {{"robot", 'r', 1, OPT_ROBOT}, 0, NULL, NULL},
    {{"base", 0, 1, OPT_BASE}, 0, NULL, NULL},
    {{"tip", 0, 1, OPT_TIP}, 0, NULL, NULL},
    {{"trace", 'T', 1, OPT_TRACE}, 0, NULL, NULL},
    {{"no-times", 0, 0, OPT_NO_TIMES}, 0, NULL, NULL},
    {{"strict", 0, 0, OPT_STRICT}, 0, NULL, NULL},
    {{"progress", 0, 0, OPT_PROGRESS}, 0, NULL, NULL},
    {{"quiet", 'q', 0, OPT_QUIET}, 0, NULL, NULL},
    {{"help", 'h', 0, OPT_HELP}, 0, NULL, NULL},
    {{"version", 'V', 0, OPT_VERSION}, 0, NULL, NULL},
    /* paths: checked together in path_rules, the --init values in cmd_solve.c */
    {{"init", 0, 1, OPT_INIT}, 0, NULL, NULL},
    {{"row-starts", 0, 0, OPT_ROW_STARTS}, 0, NULL, NULL},
    {{"follow", 0, 0, OPT_FOLLOW}, 0, NULL, NULL},
    {{"prefer", 0, 1, OPT_PREFER}, 0, NULL, NULL},
    {{"print-preference", 0, 0, OPT_PRINT_PREFERENCE}, 0, NULL, NULL},
    {{"max-step", 0, 1, OPT_MAX_STEP}, 0, NULL, NULL},
    {{"dt", 0, 1, OPT_DT}, 0, NULL, NULL},
    {{"velocity-scale", 0, 1, OPT_VSCALE}, 0, NULL, NULL},
    {{"lookahead", 0, 1, OPT_LOOKAHEAD}, 0, NULL, NULL},
    /* solution sets: checked in solution_rules */
    {{"solutions", 0, 1, OPT_SOLUTIONS}, 0, NULL, NULL},
    {{"distinct", 0, 1, OPT_DISTINCT}, 0, NULL, NULL},
    {{"aliases", 0, 0, OPT_ALIASES}, 0, NULL, NULL},
    {{"units", 0, 1, OPT_UNITS}, 0, NULL, NULL},
    /* keep-out (keepout.h) */
    {{"clearance", 0, 1, CLI_KO_CLEARANCE}, 0, NULL, NULL},
    {{"collision", 0, 1, CLI_KO_COLLISION}, 0, NULL, NULL},
    {{"obstacles", 0, 1, CLI_KO_OBSTACLES}, 0, NULL, NULL},
    {{"srdf", 0, 1, CLI_KO_SRDF}, 0, NULL, NULL},
};
#define N_OPTIONS ((int)(sizeof solve_options / sizeof solve_options[0]))

void cli_help_solve(FILE *out)
{
    int k;
    fprintf(out,
            "usage: swarmik solve [options] [FILE]\n"
            "\n"
            "Inverse kinematics for each target row of FILE (or stdin).  Input: CSV with\n"
            "columns x,y,z in metres and an optional id (other columns are ignored);\n"
            "with qx,qy,qz,qw (a unit quaternion, Hamilton, the ROS/TUM order) the tool's\n"
            "orientation too (6-D), with ax,ay,az the direction of the tool's z axis\n"
            "(5-D: the rotation about it is free).\n"
            "Without an id column a row's id is its data row number (1 = first row after\n"
            "the header; bad rows count).\n"
            "Output: id,solver,x,y,z,q1..qN,error_m,iterations,best_iteration,evaluations,\n"
            "        solution_time_s,compute_time_s,status\n"
            "  x,y,z is the target, q the answer in degrees, error_m the distance from it in\n"
            "  metres (the paper's Eq. 13), best_iteration the iteration that found it.  A\n"
            "  pose or axis target's qx,qy,qz,qw or ax,ay,az follow x,y,z, and\n"
            "  rot_error_rad (the geodesic angle; for an axis the angle between the axes)\n"
            "  follows error_m.\n"
            "\n"
            "  -a, --solver NAME    the algorithm (default abc):\n");
    for (k = 0; k < SWARMIK_SOLVER_KINDS; k++)
        fprintf(out, "                         %-5s %s\n", swarmik_solver_name((swarmik_solver_kind)k),
                swarmik_solver_summary((swarmik_solver_kind)k));
    fprintf(out,
            "  -p, --pop N          ABC colony size NP (even; NP/2 food sources) or PSO\n"
            "                       particles; default 100 (abc, gabc), 300 (pso); at most %d\n"
            "  -i, --iters N        iterations (ABC cycles), default 500; at most %ld\n"
            "      --budget N       hybrid: FK passes per row (objective and refinement\n"
            "                       evaluations), default %ld, then the attempt under way\n"
            "                       finishes; 0: none (--iters attempts alone)\n"
            "      --limit N        ABC abandonment limit, default (NP/2) * joints\n"
            "      --selection S    ABC onlookers: karaboga (0.9 fit/max + 0.1, default) or\n"
            "                       roulette (the paper's Eq. 10, fit/sum fit)\n"
            "      --pso-variant V  constriction (default: chi 0.7298, c1 = c2 = 1.49618) or\n"
            "                       inertia (w 0.9 -> 0.4, c1 = c2 = 2)\n"
            "      --c1 C, --c2 C   PSO acceleration constants\n"
            "      --chi X          PSO constriction factor\n"
            "      --w-start W, --w-end W   PSO inertia weight, first and last iteration\n"
            "      --vmax F         PSO velocity clamp, share of each joint's range (0.5)\n"
            "  -t, --tol T          acceptance: a row is ok when its error is <= T metres\n"
            "                       (default %g; 0: no criterion)\n"
            "      --tol-rot R      and its rotation error <= R radians (default %g)\n"
            "      --stop-at-tol    abc, pso, gabc: stop a row once it is ok; without it they\n"
            "                       run the whole budget, as the paper did (the hybrid always\n"
            "                       stops: its budget is one of restarts)\n"
            "      --rot-weight W   metres per radian of rotation error in the swarm solvers'\n"
            "                       objective for pose and axis targets (default %g)\n"
            "      --refine         polish each answer with bounded Levenberg-Marquardt\n"
            "                       (within the joint limits; solver column NAME+refine)\n"
            "  -s, --seed S         run seed, 0..2^64-1 (default 1)\n"
            "  -r, --robot FILE     robot file or URDF (default: the paper's 7-DOF arm);\n"
            "                       q of a prismatic joint in metres\n"
            "      --base LINK, --tip LINK  URDF: the chain (default: root, only leaf)\n"
            "  -T, --trace FILE     write id,solver,iteration,best_error_m,q1..qN,elapsed_s\n"
            "                       for every iteration (0 = initial population; the\n"
            "                       hybrid: one row per attempt) to FILE\n",
            SWARMIK_MAX_POP, (long)SWARMIK_MAX_ITERATIONS, (long)SWARMIK_HYBRID_BUDGET, SWARMIK_DEFAULT_TOL, SWARMIK_DEFAULT_TOL, SWARMIK_IK_ROT_WEIGHT);
    fputs(
            "\n"
            "Paths (each row starts where the arm is; see swarmik(1), PATHS):\n"
            "      --init Q1,...,QN start every row at these joint values (degrees, or\n"
            "                       radians with --units rad; metres for a prismatic joint)\n"
            "      --row-starts     each row's start is its q1..qN columns (without this\n"
            "                       option q columns are ignored, e.g. sample's\n"
            "                       generating angles)\n"
            "      --follow         start each row at the previous row's answer (the first\n"
            "                       at --init, or cold); a `path` column restarts the chain\n"
            "                       where its value changes\n"
            "      --prefer P       among exact answers: nearest (to the start; default\n"
            "                       with a start and the hybrid or --refine), center (away\n"
            "                       from the limits), manipulability (away from\n"
            "                       singularities: Yoshikawa's sqrt(det(J J^T)) of the\n"
            "                       target's rows) or none (default otherwise)\n"
            "      --print-preference  a column preference_value before status: the\n"
            "                       preference's value of the answer (nearest: the distance\n"
            "                       from the start in the joint units, center: from the\n"
            "                       middle of the limits in units of each range,\n"
            "                       manipulability: sqrt(det(J J^T)))\n"
            "      --max-step DEG   hybrid: an answer moving a joint more than DEG degrees\n"
            "                       (radians with --units rad; metres for a prismatic joint)\n"
            "                       from its start is retried\n"
            "                       from the start's neighbourhood; if still too far,\n"
            "                       status jump (the best answer written)\n"
            "      --dt SECONDS     hybrid with --follow: a timed path, each row SECONDS\n"
            "                       after the one before (without --dt, an input column t,\n"
            "                       seconds increasing within a path, times the rows): each\n"
            "                       joint moves at most its velocity limit times the step\n"
            "                       (URDF <limit velocity>, a robot file's vmax column),\n"
            "                       retried as for --max-step, else status too_fast; the\n"
            "                       output has a column speed_ratio before status: the\n"
            "                       largest |dq| / (vmax dt) of the row\n"
            "      --velocity-scale F  use F times each velocity limit (default 1)\n"
            "      --lookahead N    --follow of 6-D poses with a 7-joint arm (or tool axes\n"
            "                       with a 6-joint one), hybrid, nearest, untimed, no\n"
            "                       keep-out: hold N rows (default 32; 0: none) before\n"
            "                       writing them, and where a row jumps choose the held\n"
            "                       rows' answers along the self-motion for the smallest\n"
            "                       largest step (rows come out N rows late)\n",
          out);
    fputs(
            "\n"
            "Solutions (hybrid, or --refine):\n"
            "      --solutions K    up to K distinct answers per target, one row each, with a\n"
            "                       column solution (1..k) after id, the best first by the\n"
            "                       preference (nearest: dq_deg; center; manipulability),\n"
            "                       else the single solve's answer first; rows of a target\n"
            "                       together, ids repeated\n"
            "      --distinct DEG   answers differ by at least DEG degrees (metres for a\n"
            "                       prismatic joint) in some joint, angles modulo 360\n"
            "                       (default 10)\n"
            "      --aliases        answers a whole turn apart are distinct, and each\n"
            "                       answer's aliases within the limits are listed\n"
            "      With a start, the output has a column dq_deg (dq_rad with --units rad)\n"
            "      before status: the largest joint change from the row's start (empty for\n"
            "      a row without one).\n"
            "      --units U        joint values in and out - q1..qN, --init, start columns,\n"
            "                       --max-step, the trace - in deg (default) or rad\n"
            "\n",
          out);
    fputs(
            "Keep-out (see swarmik(1), KEEP-OUT; any of these adds a column clearance_m before\n"
            "status: the answer's least signed distance in metres, inf when nothing is checked):\n"
            "      --clearance M    the least distance an answer must keep (m, default 0)\n"
            "      --collision FILE the arm's spheres: rows FRAME,x,y,z,r (FRAME a frame number,\n"
            "                       0 the base, N the end effector, or a URDF link) and\n"
            "                       ignore,FRAME,FRAME (default: the URDF's <collision> shapes)\n"
            "      --obstacles FILE rows sphere,x,y,z,r  capsule,x1,y1,z1,x2,y2,z2,r\n"
            "                       box,x,y,z,hx,hy,hz,qx,qy,qz,qw (base frame, metres)\n"
            "      --srdf FILE      link pairs never checked (MoveIt's <disable_collisions>)\n"
            "\n"
            "      --no-times       leave out solution_time_s and compute_time_s (and the\n"
            "                       trace's elapsed_s), so that runs compare byte for byte\n"
            "      --strict         stop at the first bad row\n"
            "      --progress       show progress on stderr even when it is not a terminal\n"
            "  -q, --quiet          no progress\n"
            "  -h, --help           this help\n"
            "  -V, --version        the version\n"
            "\n"
            "status: ok             the answer meets --tol (and --tol-rot), for every solver\n"
            "        not_converged  it does not\n"
            "        unreachable    the target is farther from the first joint's axis point\n"
            "                       (0,0,d1) than |a1| + sum sqrt(a^2+d^2) of the other\n"
            "                       joints: no pose reaches it; solved best-effort anyway\n"
            "        jump           (--max-step) within the tolerance, but a joint moved\n"
            "                       more than --max-step from the row's start\n"
            "        too_fast       (timed paths) within the tolerance, but a joint moved\n"
            "                       faster than its velocity limit from the row's start\n"
            "        collision      (keep-out) within the tolerance, but clearance_m is below\n"
            "                       --clearance: the best answer found, written\n"
            "\n"
            "Exit status: 0 all rows good, 65 some input row was bad (reported on stderr\n"
            "as swarmik: FILE:LINE: what; the good rows are still solved), 2 usage error.\n",
          out);
}

/* ---- the handlers of the tuning options ---- */

/* A count option: a whole number, at most 2e9 here (the library has the real limits). */
static int parse_count(const char *word, const char *arg, long min, long *out, char *err, size_t errlen)
{
    if (cli_parse_long(arg, min, 2000000000L, out) != CLI_NUM_OK) {
        snprintf(err, errlen, "%.30s '%.40s': expected an integer >= %ld", word, arg, min);
        return -1;
    }
    return 0;
}

/* The least normal number of the build's real. */
#ifdef SWARMIK_REAL_FLOAT
#define REAL_MIN_NORMAL FLT_MIN
#else
#define REAL_MIN_NORMAL DBL_MIN
#endif

/* 1 when the text of a number has a nonzero digit before its exponent. */
static int text_nonzero(const char *s)
{
    for (; *s != '\0' && *s != 'e' && *s != 'E'; s++)
        if (*s >= '1' && *s <= '9')
            return 1;
    return 0;
}

/*
 * A nonzero value v (from text) that this build's real cannot hold as a
 * normal number: it would read as 0 - for a tolerance or a bound, "no
 * criterion", the opposite of what was asked - or lose its precision.
 * 0, or -1 with the reason naming word.
 */
static int check_underflow(const char *word, const char *text, double v, char *err, size_t errlen)
{
    double r = (double)(swarmik_real)v;
    if (v == 0 ? !text_nonzero(text) : fabs(r) >= (double)REAL_MIN_NORMAL)
        return 0;
    snprintf(err, errlen, "%.30s '%.40s': too small for this build's %s (below %g, it would read as %s)",
             word, text, SWARMIK_REAL_NAME, (double)REAL_MIN_NORMAL, r == 0 ? "0" : "a denormal");
    return -1;
}

/* A real option: finite, >= 0, and nonzero values a normal number of the build's real. */
static int parse_nonneg(const char *word, const char *arg, swarmik_real *out, char *err, size_t errlen)
{
    double v;
    if (cli_parse_real(arg, &v) != CLI_NUM_OK || v < 0) {
        snprintf(err, errlen, "%.30s '%.40s': expected a finite number >= 0", word, arg);
        return -1;
    }
    if (check_underflow(word, arg, v, err, errlen) != 0)
        return -1;
    *out = (swarmik_real)v;
    return 0;
}

/* An int field of the library's config from a long, saturated (the check then refuses it). */
static int saturate(long v)
{
    return v > SWARMIK_MAX_POP ? SWARMIK_MAX_POP + 1 : (int)v;
}

static int tune_pop(swarmik_ik_request *req, const char *word, const char *arg, char *err, size_t errlen)
{
    long v;
    if (parse_count(word, arg, 1, &v, err, errlen) != 0)
        return -1;
    if (req->solver == SWARMIK_SOLVER_PSO)
        req->pso.particles = saturate(v);
    else if (req->solver == SWARMIK_SOLVER_HYBRID)
        req->hybrid.swarm.colony = saturate(v);
    else
        req->abc.colony = saturate(v);
    return 0;
}

static int tune_iters(swarmik_ik_request *req, const char *word, const char *arg, char *err, size_t errlen)
{
    long v;
    if (parse_count(word, arg, 0, &v, err, errlen) != 0)
        return -1;
    if (req->solver == SWARMIK_SOLVER_PSO)
        req->pso.max_iterations = v;
    else if (req->solver == SWARMIK_SOLVER_HYBRID)
        req->hybrid.max_attempts = v;
    else
        req->abc.max_cycles = v;
    return 0;
}

static int tune_budget(swarmik_ik_request *req, const char *word, const char *arg, char *err, size_t errlen)
{
    return parse_count(word, arg, 0, &req->hybrid.max_evaluations, err, errlen);
}

static int tune_limit(swarmik_ik_request *req, const char *word, const char *arg, char *err, size_t errlen)
{
    return parse_count(word, arg, 0, &req->abc.limit, err, errlen);
}

static int tune_selection(swarmik_ik_request *req, const char *word, const char *arg, char *err,
                          size_t errlen)
{
    if (strcmp(arg, "karaboga") == 0)
        req->abc.selection = SWARMIK_ABC_SELECT_KARABOGA;
    else if (strcmp(arg, "roulette") == 0)
        req->abc.selection = SWARMIK_ABC_SELECT_ROULETTE;
    else {
        snprintf(err, errlen, "%.30s '%.40s': expected karaboga or roulette", word, arg);
        return -1;
    }
    return 0;
}

static int tune_variant(swarmik_ik_request *req, const char *word, const char *arg, char *err,
                        size_t errlen)
{
    if (strcmp(arg, "constriction") == 0)
        swarmik_pso_config_default(&req->pso);
    else if (strcmp(arg, "inertia") == 0)
        swarmik_pso_config_inertia(&req->pso);
    else {
        snprintf(err, errlen, "%.30s '%.40s': expected constriction or inertia", word, arg);
        return -1;
    }
    return 0;
}

static int tune_c1(swarmik_ik_request *req, const char *word, const char *arg, char *err, size_t errlen)
{
    return parse_nonneg(word, arg, &req->pso.c1, err, errlen);
}

static int tune_c2(swarmik_ik_request *req, const char *word, const char *arg, char *err, size_t errlen)
{
    return parse_nonneg(word, arg, &req->pso.c2, err, errlen);
}

static int tune_chi(swarmik_ik_request *req, const char *word, const char *arg, char *err, size_t errlen)
{
    return parse_nonneg(word, arg, &req->pso.chi, err, errlen);
}

static int tune_wstart(swarmik_ik_request *req, const char *word, const char *arg, char *err,
                       size_t errlen)
{
    return parse_nonneg(word, arg, &req->pso.w_start, err, errlen);
}

static int tune_wend(swarmik_ik_request *req, const char *word, const char *arg, char *err, size_t errlen)
{
    return parse_nonneg(word, arg, &req->pso.w_end, err, errlen);
}

static int tune_vmax(swarmik_ik_request *req, const char *word, const char *arg, char *err, size_t errlen)
{
    return parse_nonneg(word, arg, &req->pso.vmax_frac, err, errlen);
}

static int tune_refine(swarmik_ik_request *req, const char *word, const char *arg, char *err,
                       size_t errlen)
{
    (void)word, (void)arg;
    if (errlen > 0)
        err[0] = '\0'; /* a flag: nothing can be wrong with it */
    req->refine = 1;
    return 0;
}

/* ---- the parse ---- */

static const solve_option *option_with_id(int id)
{
    int k;
    for (k = 0; k < N_OPTIONS; k++)
        if (solve_options[k].opt.id == id)
            return &solve_options[k];
    return NULL;
}

/* The tuning option that sets a config field, or NULL. */
static const solve_option *option_of_field(const char *field)
{
    size_t len = field != NULL ? strlen(field) : 0;
    int k;
    for (k = 0; k < N_OPTIONS && len > 0; k++) {
        const char *f = solve_options[k].fields;
        while (f != NULL && *f != '\0') {
            size_t n = strcspn(f, " ");
            if (n == len && strncmp(f, field, n) == 0)
                return &solve_options[k];
            f += n + (f[n] == ' ');
        }
    }
    return NULL;
}

/* "--solver 'x': expected one of abc, pso, ..." from the library's table. */
static void unknown_solver(const char *name, char *err, size_t errlen)
{
    size_t pos;
    int k;
    snprintf(err, errlen, "--solver '%.40s': expected one of", name);
    for (k = 0; k < SWARMIK_SOLVER_KINDS; k++) {
        pos = strlen(err);
        if (pos + 1 < errlen)
            snprintf(err + pos, errlen - pos, "%s %s", k == 0 ? "" : ",",
                     swarmik_solver_name((swarmik_solver_kind)k));
    }
}

/* The library's verdict on the finished config, in the words of the command line. */
static int check_config(const cli_solve_args *a, const char *const value[], char *err, size_t errlen)
{
    swarmik_config_fault fault = {NULL, NULL};
    const solve_option *o;
    if (swarmik_ik_request_check(&a->req, &fault) == SWARMIK_OK)
        return 0;
    o = option_of_field(fault.field);
    if (o != NULL && value[o - solve_options] != NULL)
        snprintf(err, errlen, "--%s %.40s: %s must be %s", o->opt.name, value[o - solve_options],
                 fault.field, fault.rule);
    else
        snprintf(err, errlen, "the %s settings are not valid: %s must be %s",
                 swarmik_solver_name(a->req.solver), fault.field != NULL ? fault.field : "config",
                 fault.rule);
    return -1;
}

/* Every tuning option given, in table order: refused if it does not tune this solver. */
static int apply_tuning(cli_solve_args *a, const char *const value[], char *err, size_t errlen)
{
    const char *name = swarmik_solver_name(a->req.solver);
    int k;
    for (k = 0; k < N_OPTIONS; k++) {
        const solve_option *o = &solve_options[k];
        char word[40];
        if (value[k] == NULL || o->tune == NULL)
            continue;
        if (!(o->solvers & (1u << a->req.solver))) {
            snprintf(err, errlen, "--%s does not apply to --solver %s", o->opt.name, name);
            return -1;
        }
        snprintf(word, sizeof word, "--%s", o->opt.name);
        if (o->tune(&a->req, word, value[k], err, errlen) != 0)
            return -1;
    }
    return 0;
}

/* A tolerance or weight: finite, >= 0 (> 0 when positive is set). */
static int parse_setting(const cli_opts *s, int positive, swarmik_real *out, char *err, size_t errlen)
{
    double v;
    int num = cli_parse_real(s->arg, &v) == CLI_NUM_OK;
    if (num && v >= 0 && check_underflow(s->word, s->arg, v, err, errlen) != 0)
        return -1;
    if (!num || v < 0 || (positive && !(v > 0))) {
        snprintf(err, errlen, "%.30s '%.40s': expected a finite number %s 0", s->word, s->arg,
                 positive ? ">" : ">=");
        return -1;
    }
    *out = (swarmik_real)v;
    return 0;
}

/* A number of the paths' options (--dt, --velocity-scale): finite and > 0. */
static int parse_positive(const cli_opts *s, double *out, char *err, size_t errlen)
{
    if (cli_parse_real(s->arg, out) != CLI_NUM_OK || !(*out > 0)) {
        snprintf(err, errlen, "%.30s '%.40s': expected a finite number > 0", s->word, s->arg);
        return -1;
    }
    return 0;
}

/*
 * PSO options the chosen variant ignores are refused (the output would be the
 * same bytes without them): the inertia weights under constriction, chi
 * under inertia.
 */
static int check_variant(const cli_solve_args *a, const char *const value[], char *err, size_t errlen)
{
    static const struct { int id; swarmik_pso_variant uses; } only[] = {
        {OPT_CHI, SWARMIK_PSO_CONSTRICTION}, {OPT_WSTART, SWARMIK_PSO_INERTIA},
        {OPT_WEND, SWARMIK_PSO_INERTIA}
    };
    swarmik_pso_variant v = a->req.pso.variant;
    size_t i;
    if (a->req.solver != SWARMIK_SOLVER_PSO)
        return 0;
    for (i = 0; i < sizeof only / sizeof only[0]; i++) {
        const solve_option *o = option_with_id(only[i].id);
        if (value[o - solve_options] == NULL || v == only[i].uses)
            continue;
        snprintf(err, errlen, "--%s does nothing under --pso-variant %s%s: it is a parameter of "
                 "--pso-variant %s", o->opt.name, v == SWARMIK_PSO_INERTIA ? "inertia" : "constriction",
                 value[option_with_id(OPT_VARIANT) - solve_options] != NULL ? "" : " (the default)",
                 only[i].uses == SWARMIK_PSO_INERTIA ? "inertia" : "constriction");
        return -1;
    }
    return 0;
}

/* The non-tuning options: 0, 1 to stop with rc in *rc, or -1 for a usage error. */
static int take_option(cli_solve_args *a, const cli_opts *s, int id, int *rc, char *err, size_t errlen)
{
    long count;
    switch (id) {
    case OPT_TOL: return parse_setting(s, 0, &a->req.tol, err, errlen);
    case OPT_TOL_ROT: return parse_setting(s, 0, &a->req.tol_rot, err, errlen);
    case OPT_ROT_WEIGHT: return parse_setting(s, 1, &a->req.rot_weight, err, errlen);
    case OPT_STOP_AT_TOL: a->req.stop_at_tol = 1; return 0;
    case OPT_SOLVER:
        if (swarmik_solver_find(s->arg, &a->req.solver) != SWARMIK_OK) {
            unknown_solver(s->arg, err, errlen);
            return -1;
        }
        return 0;
    case OPT_SEED: return cli_parse_seed(s->arg, &a->seed, err, errlen) != 0 ? -1 : 0;
    case OPT_ROBOT: a->robot = s->arg; return 0;
    case OPT_BASE: a->base = s->arg; return 0;
    case OPT_TIP: a->tip = s->arg; return 0;
    case OPT_TRACE: a->trace = s->arg; return 0;
    case OPT_NO_TIMES: a->no_times = 1; return 0;
    case OPT_STRICT: a->strict = 1; return 0;
    case OPT_PROGRESS: a->progress = 1; return 0;
    case OPT_QUIET: a->progress = -1; return 0;
    case OPT_INIT: a->init = s->arg; return 0;
    case OPT_ROW_STARTS: a->row_starts = 1; return 0;
    case OPT_FOLLOW: a->follow = 1; return 0;
    case OPT_PREFER: a->prefer = s->arg; return 0;
    case OPT_PRINT_PREFERENCE: a->print_preference = 1; return 0;
    case OPT_MAX_STEP: a->max_step = s->arg; return 0;
    case OPT_UNITS:
        if (cli_parse_units(s->arg, &a->units) != 0) {
            snprintf(err, errlen, "--units '%.40s': expected deg or rad", s->arg);
            return -1;
        }
        return 0;
    case OPT_DT: return parse_positive(s, &a->dt, err, errlen);
    case OPT_VSCALE: return parse_positive(s, &a->velocity_scale, err, errlen);
    case OPT_SOLUTIONS:
        if (cli_parse_long(s->arg, 1, SWARMIK_MAX_SOLUTIONS, &count) != CLI_NUM_OK) {
            snprintf(err, errlen, "--solutions '%.40s': expected a whole number from 1 to %d",
                     s->arg, SWARMIK_MAX_SOLUTIONS);
            return -1;
        }
        a->solutions = (int)count;
        return 0;
    case OPT_LOOKAHEAD:
        if (cli_parse_long(s->arg, 0, SWARMIK_LOOKAHEAD_ROWS, &count) != CLI_NUM_OK || count == 1) {
            snprintf(err, errlen, "--lookahead '%.40s': expected 0 (none) or a whole number of rows "
                     "from 2 to %d", s->arg, SWARMIK_LOOKAHEAD_ROWS);
            return -1;
        }
        a->lookahead = (int)count;
        return 0;
    case OPT_DISTINCT: a->distinct = s->arg; return 0;
    case OPT_ALIASES: a->aliases = 1; return 0;
    case OPT_HELP: *rc = CLI_PARSE_HELP; return 1;
    case OPT_VERSION: *rc = CLI_PARSE_VERSION; return 1;
    case CLI_OPT_OPERAND:
        if (a->input != NULL) {
            snprintf(err, errlen, "solve reads one FILE (got '%.40s' and '%.40s')", a->input, s->arg);
            return -1;
        }
        a->input = s->arg;
        return 0;
    default:
        if (id > 0 && (count = cli_keepout_take(&a->ko, id, s->arg, 1, err, errlen)) != 0)
            return count > 0 ? 0 : -1;
        snprintf(err, errlen, "%s", s->err);
        return -1;
    }
}

/* --prefer's word: 0, or -1 with the reason. */
static int parse_prefer(const char *arg, swarmik_prefer *p, char *err, size_t errlen)
{
    if (strcmp(arg, "nearest") == 0)
        *p = SWARMIK_PREFER_NEAREST;
    else if (strcmp(arg, "center") == 0)
        *p = SWARMIK_PREFER_CENTER;
    else if (strcmp(arg, "manipulability") == 0)
        *p = SWARMIK_PREFER_MANIPULABILITY;
    else if (strcmp(arg, "none") == 0)
        *p = SWARMIK_PREFER_NONE;
    else {
        snprintf(err, errlen, "--prefer '%.40s': expected nearest, center, manipulability or none",
                 arg);
        return -1;
    }
    return 0;
}

/*
 * --dt and --velocity-scale: a timed path is followed (--follow) by the
 * hybrid (its retries from the start).  The rows set req.dt, the robot's
 * limits req.vmax (cmd_solve.c).
 */
static int timing_rules(const cli_solve_args *a, int hybrid, char *err, size_t errlen)
{
    const char *opt = a->dt > 0 ? "--dt" : "--velocity-scale";
    if (!(a->dt > 0) && !(a->velocity_scale > 0))
        return 0;
    if (!a->follow) {
        snprintf(err, errlen, "%s times a path that --follow follows: give --follow", opt);
        return -1;
    }
    if (!hybrid) {
        snprintf(err, errlen, "%s needs --solver hybrid (its retries from the start)", opt);
        return -1;
    }
    return 0;
}

/*
 * --solutions K, --distinct DEG (degrees for a revolute joint, metres for a
 * prismatic one) and --aliases into a->sol: answers that are exact need a
 * refinement (the hybrid, or --refine).
 */
static int solution_rules(cli_solve_args *a, int refines, char *err, size_t errlen)
{
    double deg;
    swarmik_solutions_config_default(&a->sol);
    if (a->solutions == 0) {
        if (a->distinct != NULL || a->aliases) {
            snprintf(err, errlen, "%s needs --solutions K", a->aliases ? "--aliases" : "--distinct");
            return -1;
        }
        return 0;
    }
    if (!refines) {
        snprintf(err, errlen, "--solutions: distinct answers are exact ones: use --solver hybrid "
                 "or --refine");
        return -1;
    }
    if (a->distinct != NULL) {
        if (cli_parse_real(a->distinct, &deg) != CLI_NUM_OK || !(deg > 0)) {
            snprintf(err, errlen, "--distinct '%.40s': expected a number of degrees > 0", a->distinct);
            return -1;
        }
        a->sol.distinct = swarmik_deg2rad((swarmik_real)deg);
        a->sol.distinct_m = (swarmik_real)deg;
    }
    a->sol.max_solutions = a->solutions;
    a->sol.aliases = a->aliases;
    return 0;
}

/*
 * The path options together (the --init values need the robot: cmd_solve.c).
 * Rows get a start from --init, --follow or --row-starts; the preference
 * defaults to nearest when they do and the solver refines (the hybrid, or
 * --refine), else none.  The request then says has_start 1 (the rows fill
 * the start in; a row without one clears it) so the library's check sees
 * the combination the rows will have.
 */
static int path_rules(cli_solve_args *a, char *err, size_t errlen)
{
    swarmik_ik_request *r = &a->req;
    int hybrid = r->solver == SWARMIK_SOLVER_HYBRID, refines = hybrid || r->refine;
    int starts = a->init != NULL || a->follow || a->row_starts;
    swarmik_prefer p = starts && refines ? SWARMIK_PREFER_NEAREST : SWARMIK_PREFER_NONE;
    double step;
    swarmik_real rad;
    if (a->row_starts && a->follow) {
        snprintf(err, errlen, "--row-starts and --follow both choose each row's start: give one");
        return -1;
    }
    if (a->row_starts && a->init != NULL) {
        snprintf(err, errlen, "--init does nothing with --row-starts: each row starts at its own "
                 "q1..qN columns (give one)");
        return -1;
    }
    if (a->req.stop_at_tol && hybrid) {
        snprintf(err, errlen, "--stop-at-tol does nothing under --solver hybrid: the hybrid always "
                 "stops at the tolerance");
        return -1;
    }
    if (a->prefer != NULL && parse_prefer(a->prefer, &p, err, errlen) != 0)
        return -1;
    if (p != SWARMIK_PREFER_NONE && !refines) {
        snprintf(err, errlen, "--prefer %s: the preference acts after a local refinement: "
                 "use --solver hybrid or --refine", a->prefer);
        return -1;
    }
    if (p == SWARMIK_PREFER_NEAREST && !starts) {
        snprintf(err, errlen, "--prefer nearest needs a start: --init, --follow or --row-starts");
        return -1;
    }
    if ((p == SWARMIK_PREFER_CENTER || p == SWARMIK_PREFER_MANIPULABILITY) && a->follow) {
        snprintf(err, errlen, "--prefer %s with --follow: the preference would pull each row "
                 "away from the previous answer that --follow starts from (use nearest or none)",
                 p == SWARMIK_PREFER_CENTER ? "center" : "manipulability");
        return -1;
    }
    if (a->max_step != NULL) {
        if (cli_parse_real(a->max_step, &step) != CLI_NUM_OK || !(step > 0)) {
            snprintf(err, errlen, "--max-step '%.40s': expected a number of degrees > 0", a->max_step);
            return -1;
        }
        /* kept in radians (revolute) and metres (prismatic): neither may underflow */
        rad = a->units == CLI_UNITS_RAD ? (swarmik_real)step : swarmik_deg2rad((swarmik_real)step);
        if (check_underflow("--max-step", a->max_step, (double)rad, err, errlen) != 0 ||
            check_underflow("--max-step", a->max_step, step, err, errlen) != 0)
            return -1;
        if (!hybrid) {
            snprintf(err, errlen, "--max-step needs --solver hybrid (its retries from the start)");
            return -1;
        }
        if (!starts) {
            snprintf(err, errlen, "--max-step needs a start: --init, --follow or --row-starts");
            return -1;
        }
        r->max_step = rad;                  /* revolute joints: degrees, or radians (--units rad) */
        r->max_step_m = (swarmik_real)step; /* prismatic: metres, as --init */
    }
    if (a->lookahead >= 0 && !a->follow) {
        snprintf(err, errlen, "--lookahead: only --follow holds rows (give --follow)");
        return -1;
    }
    if (a->lookahead < 0) /* not given: the window of a followed path (cmd_solve.c says when) */
        a->lookahead = a->follow ? CLI_LOOKAHEAD_ROWS : 0;
    if (a->print_preference && p == SWARMIK_PREFER_NONE) {
        snprintf(err, errlen, "--print-preference: the solve prefers none (give --prefer nearest, "
                 "center or manipulability)");
        return -1;
    }
    if (timing_rules(a, hybrid, err, errlen) != 0 || solution_rules(a, refines, err, errlen) != 0)
        return -1;
    r->start.has_start = starts;
    r->start.prefer = p;
    return 0;
}

/* The table of solve's options followed by extra's (ended by a zero id) into opts. */
static void option_table(const cli_solve_extra *extra, cli_option opts[])
{
    int k, m = 0;
    for (k = 0; k < N_OPTIONS; k++)
        opts[k] = solve_options[k].opt;
    for (; extra != NULL && m < CLI_SOLVE_EXTRA_MAX && extra->options[m].id != 0; m++)
        opts[N_OPTIONS + m] = extra->options[m];
    opts[N_OPTIONS + m].name = NULL; /* the end of the table */
    opts[N_OPTIONS + m].short_name = 0;
    opts[N_OPTIONS + m].has_arg = 0;
    opts[N_OPTIONS + m].id = 0;
}

int cli_solve_parse_with(int argc, char **argv, const cli_solve_extra *extra, cli_solve_args *a,
                         char *err, size_t errlen)
{
    cli_option opts[N_OPTIONS + CLI_SOLVE_EXTRA_MAX + 1];
    const char *value[N_OPTIONS];
    cli_opts s;
    int id, k, rc = CLI_PARSE_OK;
    memset(a, 0, sizeof *a);
    a->seed = 1;
    a->lookahead = -1;
    swarmik_ik_request_default(&a->req, SWARMIK_SOLVER_ABC); /* --solver sets req.solver */
    if (extra != NULL && extra->defaults != NULL)
        extra->defaults(extra->ctx, &a->req);
    for (k = 0; k < N_OPTIONS; k++)
        value[k] = NULL;
    option_table(extra, opts);
    cli_opts_init(&s, argc, argv);
    while ((id = cli_opts_next(&s, opts)) != CLI_OPT_END) {
        const solve_option *o = option_with_id(id);
        if (extra != NULL && id >= CLI_SOLVE_EXTRA_ID) {
            if (extra->take(extra->ctx, id, s.word, s.arg, err, errlen) != 0)
                return CLI_PARSE_USAGE;
            continue;
        }
        if (o != NULL && o->tune != NULL) {
            value[o - solve_options] = o->opt.has_arg ? s.arg : ""; /* the last one counts */
            continue;
        }
        k = take_option(a, &s, id, &rc, err, errlen);
        if (k < 0)
            return CLI_PARSE_USAGE;
        if (k > 0)
            return rc;
    }
    if (apply_tuning(a, value, err, errlen) != 0 || check_variant(a, value, err, errlen) != 0 ||
        path_rules(a, err, errlen) != 0 ||
        check_config(a, value, err, errlen) != 0)
        return CLI_PARSE_USAGE;
    return CLI_PARSE_OK;
}

int cli_solve_parse(int argc, char **argv, cli_solve_args *a, char *err, size_t errlen)
{
    return cli_solve_parse_with(argc, argv, NULL, a, err, errlen);
}
