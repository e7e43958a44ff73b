/*
 * main.c - swarmik on a Cortex-M4F: the paper's target solved by ABC and PSO.
 *
 * Dereli & Koker (2019): the target is the forward kinematics of the manual
 * pose 45, 0, 45, 0, 45, 0, 0 degrees of their 7-DOF arm; ABC with a colony
 * of 100 for 500 cycles, PSO with 300 particles for 500 iterations.  Every
 * state is static (no heap), the solvers advance one iteration per call of
 * the control loop, and the result goes out through semihosting.
 *
 * Each error is measured twice: by the float FK the solver used, and by an
 * independent double-precision FK of the paper's Table 1 (Eq. 1 as 4x4
 * products, soft-float on this FPU, once per solve).  The float FK cannot
 * see below its own rounding, about 1e-7 m; the double one can.
 *
 * Exit status 0 only when both double-checked errors are within the bounds:
 *   ABC <= 5e-3 m: ABC at the paper's settings does not reach the float
 *     floor; over seeds 0..199 on the host its error has median 4.8e-4 m
 *     (the paper's Table 3: 4.75e-4) and maximum 2.8e-3 m;
 *   PSO <= 1e-6 m: PSO reaches the float floor, the rounding of the float
 *     FK itself (below 5e-7 m, see tests/unit/test_precision.c).
 * A wrong solver lands decimetres away, so either bound catches it.
 *
 * Built with -DSWARMIK_FW_ROBOT (make firmware-run ROBOT=FILE [BASE=LINK
 * TIP=LINK]: a robot file or a URDF), the robot is instead the
 * swarmik_robot_def that `swarmik robot --format c` wrote into robot_def.h,
 * built with swarmik_robot_build; the target is the FK of the joint vector
 * at 37 % of every joint's range, and the hybrid solves it (errors by the
 * library's float FK: there is no second FK of an arbitrary chain here).
 */
#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include "swarmik.h"
#include "semihost.h"

#ifndef SWARMIK_REAL_FLOAT
#error "the firmware example is the float build (REAL=float)"
#endif

/* -DABC_BOUND_M=0 (or PSO_) shows the failure path: exit status 1. */
#ifndef ABC_BOUND_M
#define ABC_BOUND_M 5e-3
#endif
#ifndef PSO_BOUND_M
#define PSO_BOUND_M 1e-6
#endif
#ifndef HYBRID_BOUND_M
#define HYBRID_BOUND_M 2e-5
#endif
/* The 6-D solve: accepted at POSE_TOL m and POSE_TOL rad (float's floor is near 1e-6). */
#ifndef POSE_TOL
#define POSE_TOL 2e-5
#endif
#define SEED 1u

#ifdef SWARMIK_FW_ROBOT
#include "robot_def.h" /* swarmik robot --format c: static const swarmik_robot_def swarmik_robot_file */
#endif

/* Everything the solvers need, in .bss: sizes fixed by SWARMIK_MAX_* at build time. */
static swarmik_robot robot;
static swarmik_ik_request req;     /* what to solve and how (the session copies it) */
static swarmik_ik_session session; /* one solve at a time: the largest solver's state */

static long ticks;

/* Where a real control loop would read encoders and drive the motors. */
static void control_tick(void)
{
    ticks++;
}

/*
 * SysTick as a step meter, clocked by the core (CLKSOURCE = 1): on a board
 * it counts core cycles.  Under `qemu -icount shift=0` (make firmware-run)
 * an instruction takes 1 ns of virtual time and SysTick runs at the board's
 * 25 MHz, so one tick is 40 instructions (measured: a 2-instruction loop of
 * 10^6 turns reads 50000 ticks).  -DMETER_UNITS_PER_TICK=1 on a board.
 */
#ifndef METER_UNITS_PER_TICK
#define METER_UNITS_PER_TICK 40
#define METER_UNIT "instructions"
#else
#define METER_UNIT "cycles"
#endif
#define SYST_CSR (*(volatile uint32_t *)0xE000E010u)
#define SYST_RVR (*(volatile uint32_t *)0xE000E014u)
#define SYST_CVR (*(volatile uint32_t *)0xE000E018u)
#define SYST_MASK 0xFFFFFFu /* a 24-bit down-counter */

struct meter {
    long steps;
    uint32_t init, max;
    uint64_t sum;
};

static void meter_start(void)
{
    SYST_RVR = SYST_MASK;
    SYST_CVR = 0;
    SYST_CSR = 5u; /* enable, core clock, no interrupt */
}

/* Ticks since `before` (one wrap at most: a step is far below 2^24 ticks). */
static uint32_t meter_since(uint32_t before)
{
    return (before - SYST_CVR) & SYST_MASK;
}

static void meter_step(struct meter *m, uint32_t before)
{
    uint32_t dt = meter_since(before);
    m->steps++;
    m->sum += dt;
    m->max = dt > m->max ? dt : m->max;
}

/* The meter against a loop of known length: 2 instructions per turn. */
static void meter_check(void)
{
    uint32_t turns = 100000, t = SYST_CVR;
    __asm__ volatile("1: subs %0, %0, #1\n\tbne 1b" : "+r"(turns) : : "cc");
    t = meter_since(t);
    fw_puts("meter check: a loop of 200000 instructions reads ");
    fw_put_long((long)t * METER_UNITS_PER_TICK);
    fw_puts(" " METER_UNIT "\n");
}

static void put_meter(const struct meter *m)
{
    fw_puts("  " METER_UNIT ": init ");
    fw_put_long((long)m->init * METER_UNITS_PER_TICK);
    fw_puts(", per step mean ");
    fw_put_long((long)(m->sum / (uint64_t)(m->steps > 0 ? m->steps : 1)) * METER_UNITS_PER_TICK);
    fw_puts(", max ");
    fw_put_long((long)m->max * METER_UNITS_PER_TICK);
    fw_puts(" (SysTick, +-");
    fw_put_long(METER_UNITS_PER_TICK);
    fw_puts(")\n");
}

static void put_vector(const char *name, const swarmik_real v[], int n, int degrees)
{
    int i;
    fw_puts(name);
    for (i = 0; i < n; i++) {
        fw_puts(i == 0 ? " " : ", ");
        fw_put_fixed(degrees ? swarmik_rad2deg(v[i]) : v[i], 4);
    }
    fw_puts("\n");
}

/* The paper's Table 1 in double: a, alpha (deg), d; the reference FK's own copy. */
#ifndef SWARMIK_FW_ROBOT
static const double paper_dh[SWARMIK_PAPER_JOINTS][3] = {
    {0.0, -90, 0.5}, {0.2, 90, 0.0}, {0.25, -90, 0.0}, {0.3, 90, 0.0},
    {0.2, -90, 0.0}, {0.2, 0, 0.0}, {0.1, 0, 0.05},
};

/* Position of Eq. 2, T = A1 ... A7 with A_i of Eq. 1, in double. */
static void fk_double(const double q[SWARMIK_PAPER_JOINTS], double p[3])
{
    double T[3][4] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}};
    int i, r, c;
    for (i = 0; i < SWARMIK_PAPER_JOINTS; i++) {
        double al = paper_dh[i][1] * (3.14159265358979323846 / 180.0);
        double ct = cos(q[i]), st = sin(q[i]), ca = cos(al), sa = sin(al);
        double A[3][4];
        A[0][0] = ct; A[0][1] = -st * ca; A[0][2] = st * sa;  A[0][3] = paper_dh[i][0] * ct;
        A[1][0] = st; A[1][1] = ct * ca;  A[1][2] = -ct * sa; A[1][3] = paper_dh[i][0] * st;
        A[2][0] = 0;  A[2][1] = sa;       A[2][2] = ca;       A[2][3] = paper_dh[i][2];
        for (r = 0; r < 3; r++) {
            double row[4];
            for (c = 0; c < 4; c++)
                row[c] = T[r][0] * A[0][c] + T[r][1] * A[1][c] + T[r][2] * A[2][c];
            row[3] += T[r][3];
            for (c = 0; c < 4; c++)
                T[r][c] = row[c];
        }
    }
    for (r = 0; r < 3; r++)
        p[r] = T[r][3];
}

static double error_double(const swarmik_real q[], const swarmik_real target_q[])
{
    double a[SWARMIK_PAPER_JOINTS], b[SWARMIK_PAPER_JOINTS], pa[3], pb[3];
    int i;
    for (i = 0; i < SWARMIK_PAPER_JOINTS; i++) {
        a[i] = (double)q[i];
        b[i] = (double)target_q[i];
    }
    fk_double(a, pa);
    fk_double(b, pb);
    return sqrt((pa[0] - pb[0]) * (pa[0] - pb[0]) + (pa[1] - pb[1]) * (pa[1] - pb[1]) +
                (pa[2] - pb[2]) * (pa[2] - pb[2]));
}
#else
/* An arbitrary chain: the library's own FK (float) of the answer and of the target's joints. */
static double error_double(const swarmik_real q[], const swarmik_real target_q[])
{
    swarmik_real pa[3], pb[3];
    swarmik_fk_position(&robot, q, pa);
    swarmik_fk_position(&robot, target_q, pb);
    return (double)swarmik_distance(pa, pb);
}
#endif

/* " <= BOUND ok" when ok, else " > BOUND FAIL" (within, beyond: the comparison's words). */
static void put_verdict(int ok, const char *within, const char *beyond, double bound)
{
    fw_puts(ok ? within : beyond);
    fw_put_sci((float)bound, 1);
    fw_puts(ok ? " ok\n" : " FAIL\n");
}

/* The hybrid's answer to the target of what: its attempts and evaluations, the
 * angles and the meter. */
static void put_hybrid(const char *what, const swarmik_ik_result *r, const struct meter *m)
{
    fw_puts("hybrid, ");
    fw_puts(what);
    fw_puts(": ");
    fw_put_long(r->iterations);
    fw_puts(" attempts, ");
    fw_put_long(r->evaluations);
    fw_puts(" evaluations\n");
    put_vector("  q (deg):", r->q, robot.n, 1);
    put_meter(m);
}

/* Print one solver's answer; 1 when its double-checked error is within bound. */
static int report(const char *name, const swarmik_ik_result *r, const struct meter *m,
                  const swarmik_real target[3], const swarmik_real target_q[], double bound)
{
    swarmik_real p[3];
    double err;
    swarmik_fk_position(&robot, r->q, p);
    err = error_double(r->q, target_q);
    fw_puts(name);
    fw_puts(": ");
    fw_put_long(r->iterations);
    fw_puts(" iterations in ");
    fw_put_long(ticks);
    fw_puts(" control ticks, best at iteration ");
    fw_put_long(r->best_iteration);
    fw_puts(", ");
    fw_put_long(r->evaluations);
    fw_puts(" evaluations\n");
    put_vector("  q (deg):", r->q, r->n, 1);
    put_vector("  x,y,z (m):", p, 3, 0);
    put_meter(m);
    fw_puts("  error_m: ");
    fw_put_sci(swarmik_distance(p, target), 3);
    fw_puts(" (float FK), ");
    fw_put_sci((float)err, 3);
#ifdef SWARMIK_FW_ROBOT
    fw_puts(" (FK of the target's joints)");
#else
    fw_puts(" (double FK)");
#endif
    put_verdict(err <= bound, " <= ", " > ", bound);
    return err <= bound;
}

/*
 * One solve of the request through the IK session, one step per control tick;
 * the meter reads init and every step.  The result, or NULL when init failed.
 */
static const swarmik_ik_result *solve_stepwise(struct meter *m)
{
    uint32_t t = SYST_CVR;
    swarmik_status st = swarmik_ik_session_init(&session, &robot, &req);
    if (st != SWARMIK_OK)
        return NULL;
    m->init = meter_since(t);
    ticks = 0;
    do { /* one iteration per control tick */
        t = SYST_CVR;
        st = swarmik_ik_session_step(&session);
        meter_step(m, t);
        control_tick();
    } while (st == SWARMIK_OK);
    return swarmik_ik_session_result(&session);
}

/* A position target solved by one solver at its defaults. */
static int solve(swarmik_solver_kind kind, const char *name, const swarmik_real target[3],
                 const swarmik_real target_q[], double bound)
{
    struct meter m = {0, 0, 0, 0};
    const swarmik_ik_result *r;
    int i;
    swarmik_ik_request_default(&req, kind);
    for (i = 0; i < 3; i++)
        req.position[i] = target[i];
    req.seed = swarmik_seed_derive(SEED, 0);
    r = solve_stepwise(&m);
    if (r == NULL) {
        fw_puts("swarmik-fw: solver init failed: ");
        fw_puts(name);
        fw_puts("\n");
        return 0;
    }
    return report(name, r, &m, target, target_q, bound);
}

/*
 * A 6-D target: the pose (position and orientation) of the joints q, solved by
 * the hybrid (Levenberg-Marquardt on the 6-D residual), one attempt per control
 * tick; both errors printed, the library's own (float).  The solve itself is
 * four calls: request defaults, session init, step, result.
 */
static int solve_pose(const swarmik_real q[])
{
    struct meter m = {0, 0, 0, 0};
    const swarmik_ik_result *r;
    swarmik_real P[16];
    int ok;
    swarmik_fk_pose(&robot, q, P);
    swarmik_ik_request_default(&req, SWARMIK_SOLVER_HYBRID);
    req.mode = SWARMIK_IK_POSE;
    req.position[0] = P[3], req.position[1] = P[7], req.position[2] = P[11];
    swarmik_transform_quat(P, req.orientation);
    req.tol = req.tol_rot = SWARMIK_R(POSE_TOL);
    req.seed = swarmik_seed_derive(SEED, 1);
    put_vector("6-D target: x,y,z (m):", req.position, 3, 0);
    put_vector("  qx,qy,qz,qw:", req.orientation, 4, 0);
    r = solve_stepwise(&m);
    if (r == NULL) {
        fw_puts("swarmik-fw: 6-D solver init failed\n");
        return 0;
    }
    ok = r->verdict == SWARMIK_IK_OK && swarmik_robot_within_limits(&robot, r->q);
    put_hybrid("6-D", r, &m);
    fw_puts("  error_m: ");
    fw_put_sci(r->error, 3);
    fw_puts(", rot_error_rad: ");
    fw_put_sci(r->rot_error, 3);
    put_verdict(ok, " <= ", " > ", POSE_TOL);
    return ok;
}

/*
 * Keep-out: the target among two obstacles.  The arm's volume is spheres of
 * KEEPOUT_ARM_R on its frames (every origin, and the middle of each link
 * without an offset d); the obstacles are two balls of KEEPOUT_BALL_R put
 * at the elbow and the wrist (frames 3 and 5) of the obstacle-free answer,
 * which therefore collides.  The hybrid with the model (keepout.h: LM, then
 * null-space steps that push the arm clear, restarts otherwise) must answer
 * ok with its clearance at least KEEPOUT_CLEARANCE; the instructions of the
 * keep-out solve are metered.
 */
#define KEEPOUT_ARM_R 0.04
#define KEEPOUT_BALL_R 0.06
#define KEEPOUT_CLEARANCE 0.01
static swarmik_collision keepout_model; /* about 2 KiB with the default tables: static */

static int solve_keepout(const swarmik_real target[3])
{
    struct meter m = {0, 0, 0, 0};
    const swarmik_ik_result *r;
    swarmik_real origin[SWARMIK_PAPER_JOINTS + 1][3];
    swarmik_obstacle o;
    int i, ok;
    swarmik_ik_request_default(&req, SWARMIK_SOLVER_HYBRID);
    for (i = 0; i < 3; i++)
        req.position[i] = target[i];
    req.tol = SWARMIK_R(HYBRID_BOUND_M);
    req.seed = swarmik_seed_derive(SEED, 2);
    r = solve_stepwise(&m);
    if (r == NULL)
        return 0;
    swarmik_fk_frames(&robot, r->q, origin);
    swarmik_collision_init(&keepout_model);
    for (i = 1; i <= robot.n; i++) {
        swarmik_real at[3] = {0, 0, 0}, mid[3] = {0, 0, 0};
        mid[0] = -robot.joint[i - 1].a / 2;
        ok = swarmik_collision_add_sphere(&keepout_model, i, at, SWARMIK_R(KEEPOUT_ARM_R));
        if (ok == SWARMIK_OK && robot.joint[i - 1].d == 0 && robot.joint[i - 1].a != 0)
            ok = swarmik_collision_add_sphere(&keepout_model, i, mid, SWARMIK_R(KEEPOUT_ARM_R));
        if (ok != SWARMIK_OK)
            return 0;
    }
    for (i = 3; i <= 5; i += 2)
        if (swarmik_obstacle_sphere(&o, origin[i], SWARMIK_R(KEEPOUT_BALL_R)) != SWARMIK_OK ||
            swarmik_collision_add_obstacle(&keepout_model, &o) != SWARMIK_OK)
            return 0;
    put_vector("keep-out: balls at the obstacle-free answer's elbow", origin[3], 3, 0);
    put_vector("  and wrist", origin[5], 3, 0);
    fw_puts("  the obstacle-free answer's clearance_m: ");
    fw_put_sci(swarmik_collision_clearance(&keepout_model, &robot, r->q, NULL), 3);
    fw_puts("\n");
    req.collision = &keepout_model;
    req.clearance = SWARMIK_R(KEEPOUT_CLEARANCE);
    m.steps = 0, m.init = m.max = 0, m.sum = 0;
    r = solve_stepwise(&m);
    if (r == NULL)
        return 0;
    ok = r->verdict == SWARMIK_IK_OK && r->clearance_m >= req.clearance &&
         swarmik_robot_within_limits(&robot, r->q);
    put_hybrid("keep-out", r, &m);
    fw_puts("  " METER_UNIT " of the whole keep-out solve (init and steps): ");
    fw_put_long((long)(m.init + m.sum) * METER_UNITS_PER_TICK);
    fw_puts("\n  error_m: ");
    fw_put_sci(r->error, 3);
    fw_puts(", clearance_m: ");
    fw_put_sci(r->clearance_m, 3);
    put_verdict(ok, " >= ", " < ", KEEPOUT_CLEARANCE);
    return ok;
}

/*
 * Streaming IK: a closed path of `points` targets, the FK of a
 * smooth joint motion around q0 (amplitude 0.1 rad per joint), one
 * warm-started hybrid solve per control tick: the start is the previous
 * answer (the first: q0), so attempt 1 refines it with LM and no swarm runs.
 * The joints' peak speed at a 1 kHz tick is 0.1 rad * 2 pi * 1000 / points:
 * 100 points is 6.3 rad/s, beyond any joint of the iiwa 14 (1.5-3.1 rad/s)
 * or the Panda (2.2-2.6 rad/s); 400 points is 1.6 rad/s, within them.
 * Prints the instructions per solve (init + run: median, mean, max), the FK
 * passes per solve, the largest error against the double FK and the largest
 * joint step.  timed: a timed path (session.h), one tick of PATH_DT seconds
 * per target and each joint's velocity limit PATH_VMAX (the Panda's URDF
 * limits, rad/s): a row beyond them would be too_fast (and FAIL); prints the
 * largest speed_ratio.
 */
#define PATH_MAX_POINTS 400
#define PATH_DT 0.001
static const swarmik_real PATH_VMAX[SWARMIK_PAPER_JOINTS] = {
    SWARMIK_R(2.3925), SWARMIK_R(2.3925), SWARMIK_R(2.3925), SWARMIK_R(2.3925),
    SWARMIK_R(2.871), SWARMIK_R(2.871), SWARMIK_R(2.871)};
static uint32_t path_cost[PATH_MAX_POINTS];

static int solve_path(const swarmik_real q0[], int points, int timed)
{
    swarmik_real C, S; /* cos and sin of 2 pi / points: the motion turns by one step per tick */
    swarmik_real c = 1, s0 = 0, qt[SWARMIK_PAPER_JOINTS];
    double worst = 0, step = 0, ratio = 0;
    uint64_t sum = 0;
    uint32_t mx = 0;
    long evals = 0;
    int i, j, k, ok = 1;
    if (points < 1 || points > PATH_MAX_POINTS)
        return 0;
    swarmik_cos_sin(SWARMIK_R(6.283185307179586) / (swarmik_real)points, &C, &S);
    swarmik_ik_request_default(&req, SWARMIK_SOLVER_HYBRID);
    req.start.has_start = 1; /* where the arm is: the previous answer */
    for (j = 0; j < SWARMIK_PAPER_JOINTS; j++) {
        req.start.q[j] = q0[j];
        req.vmax[j] = PATH_VMAX[j];
    }
    req.dt = timed ? SWARMIK_R(PATH_DT) : SWARMIK_R(0);
    for (i = 0; i < points; i++) {
        const swarmik_ik_result *r;
        swarmik_real cn = c * C - s0 * S;
        uint32_t t;
        s0 = s0 * C + c * S;
        c = cn;
        for (j = 0; j < SWARMIK_PAPER_JOINTS; j++) /* within the paper arm's limits around q0 */
            qt[j] = q0[j] + SWARMIK_R(0.1) * ((j & 1) ? s0 : c - 1);
        swarmik_fk_position(&robot, qt, req.position);
        req.seed = swarmik_seed_derive(SEED, (uint64_t)i);
        t = SYST_CVR;
        if (swarmik_ik_session_init(&session, &robot, &req) != SWARMIK_OK ||
            swarmik_ik_session_run(&session) != SWARMIK_DONE)
            return 0;
        path_cost[i] = meter_since(t);
        control_tick();
        r = swarmik_ik_session_result(&session);
        evals += r->evaluations;
        ratio = (double)r->speed_ratio > ratio ? (double)r->speed_ratio : ratio;
        sum += path_cost[i];
        mx = path_cost[i] > mx ? path_cost[i] : mx;
        worst = error_double(r->q, qt) > worst ? error_double(r->q, qt) : worst;
        for (j = 0; j < SWARMIK_PAPER_JOINTS; j++) {
            double d = (double)r->q[j] - (double)req.start.q[j];
            d = d < 0 ? -d : d;
            step = d > step ? d : step;
            req.start.q[j] = r->q[j];
        }
        ok = ok && r->verdict == SWARMIK_IK_OK && swarmik_robot_within_limits(&robot, r->q);
    }
    for (i = 1; i < points; i++) { /* insertion sort, for the median */
        uint32_t v = path_cost[i];
        for (k = i - 1; k >= 0 && path_cost[k] > v; k--)
            path_cost[k + 1] = path_cost[k];
        path_cost[k + 1] = v;
    }
    fw_puts("path: ");
    fw_put_long(points);
    fw_puts(" targets, one warm-started hybrid solve per tick (start: the previous answer), peak joint speed ");
    fw_put_fixed(SWARMIK_R(628.3185307179586) / (swarmik_real)points, 2);
    fw_puts(" rad/s at 1 kHz\n");
    if (timed) {
        fw_puts("  timed: dt 1 ms, velocity limits 2.39-2.87 rad/s (the Panda's URDF), largest speed_ratio ");
        fw_put_fixed((swarmik_real)ratio, 3);
        fw_puts("\n");
    }
    fw_puts("  " METER_UNIT " per solve (one tick): median ");
    fw_put_long((long)path_cost[points / 2] * METER_UNITS_PER_TICK);
    fw_puts(", mean ");
    fw_put_long((long)(sum / (uint64_t)points) * METER_UNITS_PER_TICK);
    fw_puts(", max ");
    fw_put_long((long)mx * METER_UNITS_PER_TICK);
    fw_puts(" (SysTick, +-");
    fw_put_long(METER_UNITS_PER_TICK);
    fw_puts("), FK passes per solve: mean ");
    fw_put_fixed((swarmik_real)evals / (swarmik_real)points, 2);
    fw_puts("\n  largest error (double FK): ");
    fw_put_sci((float)worst, 3);
    fw_puts(", largest joint step (deg): ");
    fw_put_fixed(swarmik_rad2deg((swarmik_real)step), 4);
    ok = ok && worst <= HYBRID_BOUND_M;
    fw_puts(ok ? "\n  ok\n" : "\n  FAIL\n");
    return ok;
}

#ifdef SWARMIK_FW_ROBOT
/* The robot of robot_def.h: the hybrid on the FK of the joints at 37 % of their ranges. */
static int main_robot_file(void)
{
    swarmik_real q[SWARMIK_MAX_JOINTS], target[3];
    int i;
    if (swarmik_robot_build(&robot, &swarmik_robot_file) != SWARMIK_OK) {
        fw_puts("swarmik-fw: the robot of robot_def.h is refused\n");
        return 2;
    }
    for (i = 0; i < robot.n; i++)
        q[i] = robot.joint[i].qmin + SWARMIK_R(0.37) * (robot.joint[i].qmax - robot.joint[i].qmin);
    swarmik_fk_position(&robot, q, target);
    fw_puts("robot: ");
    fw_put_long(robot.n);
    fw_puts(" joints, from robot_def.h\n");
    put_vector("target (m), FK of the joints at 37 % of their ranges:", target, 3, 0);
    if (!solve(SWARMIK_SOLVER_HYBRID, "hybrid (ABC + Levenberg-Marquardt, attempts)", target, q,
               HYBRID_BOUND_M)) {
        fw_puts("swarmik-fw: FAIL\n");
        return 1;
    }
    fw_puts("swarmik-fw: PASS\n");
    return 0;
}
#endif

int main(void)
{
    static const swarmik_real pose_deg[SWARMIK_PAPER_JOINTS] = {45, 0, 45, 0, 45, 0, 0};
    swarmik_real q[SWARMIK_PAPER_JOINTS], target[3];
    int i, ok;

    fw_puts("swarmik " SWARMIK_VERSION " firmware example: Cortex-M4F, " SWARMIK_REAL_NAME "\n");
    meter_start();
    meter_check();
#ifdef SWARMIK_FW_ROBOT
    return main_robot_file(); /* the paper's path below stays compiled, and checked */
#endif
    swarmik_robot_paper(&robot);
    for (i = 0; i < SWARMIK_PAPER_JOINTS; i++)
        q[i] = swarmik_deg2rad(pose_deg[i]);
    swarmik_fk_position(&robot, q, target);
    put_vector("target (m), FK of 45,0,45,0,45,0,0 deg:", target, 3, 0);
    /* The defaults: NP 100, 500 cycles, limit (NP/2)*D; 300 particles, 500 iterations,
     * constriction; the hybrid's colony 10, one cycle per attempt, up to 200 attempts. */
    ok = solve(SWARMIK_SOLVER_ABC, "ABC (NP 100, 500 cycles)", target, q, ABC_BOUND_M);
    ok = solve(SWARMIK_SOLVER_PSO, "PSO (300 particles, 500 iterations)", target, q, PSO_BOUND_M) && ok;
    ok = solve(SWARMIK_SOLVER_HYBRID, "hybrid (ABC + Levenberg-Marquardt, attempts)", target, q,
               HYBRID_BOUND_M) && ok;
    ok = solve_pose(q) && ok;
    ok = solve_keepout(target) && ok;
    ok = solve_path(q, 400, 1) && ok; /* timed, within real arms' joint speeds at 1 kHz */
    ok = solve_path(q, 100, 0) && ok; /* 4x faster: beyond them, the harder case (untimed) */
    fw_puts(ok ? "swarmik-fw: PASS\n" : "swarmik-fw: FAIL\n");
    return ok ? 0 : 1;
}
