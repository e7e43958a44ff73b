/* session.c - one IK request solved and judged (session.h): the rules of a solve. */
#include <stddef.h>
#include "swarmik/session.h"
#include "rmath.h"
#include "solver_internal.h"

/* Refinement iterations of the hybrid's attempts on pose and axis targets (session.h). */
#define POSE_REFINE_ITERATIONS 200

void swarmik_ik_request_default(swarmik_ik_request *req, swarmik_solver_kind kind)
{
    swarmik_solver_config cfg;
    int j;
    swarmik_solver_config_default(&cfg, kind);
    req->mode = SWARMIK_IK_POSITION;
    for (j = 0; j < 3; j++)
        req->position[j] = 0;
    req->orientation[0] = req->orientation[1] = req->orientation[2] = 0;
    req->orientation[3] = 1;
    req->tol = SWARMIK_R(SWARMIK_DEFAULT_TOL);
    req->tol_rot = SWARMIK_R(SWARMIK_DEFAULT_TOL);
    req->rot_weight = SWARMIK_R(SWARMIK_IK_ROT_WEIGHT);
    req->stop_at_tol = 0;
    req->start = cfg.start; /* none, NONE */
    req->max_step = 0;
    req->max_step_m = 0;
    req->dt = 0;
    for (j = 0; j < SWARMIK_MAX_JOINTS; j++)
        req->vmax[j] = 0;
    req->collision = NULL;
    req->clearance = 0;
    req->solver = cfg.kind;
    swarmik_abc_config_default(&req->abc);
    swarmik_pso_config_default(&req->pso);
    swarmik_hybrid_config_default(&req->hybrid);
    req->refine = 0;
    swarmik_refine_config_default(&req->refine_cfg);
    req->seed = 1;
    req->hooks.clock = NULL;
    req->hooks.clock_ctx = NULL;
    req->hooks.trace = NULL;
    req->hooks.trace_ctx = NULL;
}

/* A tolerance: finite and >= 0. */
static int valid_tol(swarmik_real t)
{
    return r_finite(t) && t >= 0;
}

/*
 * The solver's config for req: the chosen kind's settings, the stop value
 * and the path rules (a cold solve drops NEAREST and max_step).  stop is
 * the objective value at which the request is ok; start[n] the start as
 * used (read when req->start.has_start); pose: the target is a pose or an axis;
 * bounds: each joint's step bound, or NULL for max_step's alone.
 */
static void solver_config(const swarmik_ik_request *req, swarmik_real stop, int pose,
                          const swarmik_real start[], int n, const swarmik_real *bounds,
                          swarmik_solver_config *cfg)
{
    swarmik_real stop_swarm = req->stop_at_tol ? stop : 0;
    int j;
    cfg->kind = req->solver;
    switch (req->solver) {
    case SWARMIK_SOLVER_PSO:
        cfg->u.pso = req->pso;
        cfg->u.pso.tol = stop_swarm;
        break;
    case SWARMIK_SOLVER_HYBRID:
        cfg->u.hybrid = req->hybrid;
        cfg->u.hybrid.tol = stop; /* its budget is one of restarts: it always stops */
        if (pose) /* near a wrist singularity LM converges linearly: give it room */
            cfg->u.hybrid.refine.max_iterations = POSE_REFINE_ITERATIONS;
        cfg->u.hybrid.max_step = req->start.has_start ? req->max_step : 0;
        cfg->u.hybrid.max_steps = req->start.has_start ? bounds : NULL;
        break;
    case SWARMIK_SOLVER_ABC:
    case SWARMIK_SOLVER_GABC:
    default:
        cfg->u.abc = req->abc;
        cfg->u.abc.variant = req->solver == SWARMIK_SOLVER_GABC ? SWARMIK_ABC_GBEST
                                                                 : SWARMIK_ABC_STANDARD;
        cfg->u.abc.tol = stop_swarm;
        break;
    }
    cfg->refine = req->refine;
    cfg->refine_cfg = req->refine_cfg;
    cfg->start.has_start = req->start.has_start;
    /* the solver reads n values (the public check all of them: n SWARMIK_MAX_DIM there) */
    for (j = 0; j < n && req->start.has_start; j++)
        cfg->start.q[j] = start[j];
    cfg->start.prefer = req->start.has_start || req->start.prefer != SWARMIK_PREFER_NEAREST
                            ? req->start.prefer : SWARMIK_PREFER_NONE;
}

/* dt and vmax: the joints' values are checked against the robot at init. */
static swarmik_status check_timing(const swarmik_ik_request *req, swarmik_config_fault *fault)
{
    int j;
    if (!valid_tol(req->dt))
        return swarmik_fault(fault, "dt", "a finite number >= 0 (0: untimed)", SWARMIK_EINVAL);
    if (req->dt > 0 && req->solver != SWARMIK_SOLVER_HYBRID)
        return swarmik_fault(fault, "dt", "0 unless the solver is the hybrid", SWARMIK_EINVAL);
    for (j = 0; j < SWARMIK_MAX_JOINTS; j++)
        if (!valid_tol(req->vmax[j]))
            return swarmik_fault(fault, "vmax", "finite numbers >= 0 (> 0 for the robot's "
                                 "joints when dt > 0)", SWARMIK_EINVAL);
    return SWARMIK_OK;
}

/* The request's own fields (the solver's are checked by swarmik_solver_config_check). */
static swarmik_status check_fields(const swarmik_ik_request *req, swarmik_config_fault *fault)
{
    if (req->mode != SWARMIK_IK_POSITION && req->mode != SWARMIK_IK_POSE &&
        req->mode != SWARMIK_IK_AXIS)
        return swarmik_fault(fault, "mode", "a swarmik_ik_mode", SWARMIK_EINVAL);
    if (!valid_tol(req->tol))
        return swarmik_fault(fault, "tol", "a finite number >= 0 (0: none)", SWARMIK_EINVAL);
    if (!valid_tol(req->tol_rot))
        return swarmik_fault(fault, "tol_rot", "a finite number >= 0 (0: none)", SWARMIK_EINVAL);
    if (!r_finite(req->rot_weight) || !(req->rot_weight > 0))
        return swarmik_fault(fault, "rot_weight", "a finite number > 0", SWARMIK_EINVAL);
    if (req->stop_at_tol != 0 && req->stop_at_tol != 1)
        return swarmik_fault(fault, "stop_at_tol", "0 or 1", SWARMIK_EINVAL);
    if (!valid_tol(req->max_step))
        return swarmik_fault(fault, "max_step", "a finite number >= 0 (0: none)", SWARMIK_EINVAL);
    if (req->max_step > 0 && req->solver != SWARMIK_SOLVER_HYBRID)
        return swarmik_fault(fault, "max_step", "0 unless the solver is the hybrid",
                             SWARMIK_EINVAL);
    if (!valid_tol(req->max_step_m))
        return swarmik_fault(fault, "max_step_m", "a finite number >= 0 (0: max_step)",
                             SWARMIK_EINVAL);
    if (!valid_tol(req->clearance))
        return swarmik_fault(fault, "clearance", "a finite number >= 0 (m)", SWARMIK_EINVAL);
    return check_timing(req, fault);
}

swarmik_status swarmik_ik_request_check(const swarmik_ik_request *req, swarmik_config_fault *fault)
{
    swarmik_solver_config cfg;
    swarmik_status st;
    if (req == NULL)
        return swarmik_fault(fault, NULL, "a request", SWARMIK_EINVAL);
    st = check_fields(req, fault);
    if (st != SWARMIK_OK)
        return st;
    solver_config(req, req->tol, 0, req->start.q, SWARMIK_MAX_DIM, NULL, &cfg);
    return swarmik_solver_config_check(&cfg, fault);
}

/* The problem of req's target. */
static swarmik_status make_problem(swarmik_ik_session *s, const swarmik_ik_request *req)
{
    if (req->mode == SWARMIK_IK_POSE)
        return swarmik_ik_init_pose(&s->ik, s->robot, req->position, req->orientation,
                                    req->rot_weight, &s->problem);
    if (req->mode == SWARMIK_IK_AXIS)
        return swarmik_ik_init_axis(&s->ik, s->robot, req->position, req->orientation,
                                    req->rot_weight, &s->problem);
    return swarmik_ik_init(&s->ik, s->robot, req->position, &s->problem);
}

/* Turns beyond which a continuous joint's start is clamped: no angle is left in its bits. */
#define MAX_TURNS SWARMIK_R(1e9)

/*
 * A start value within joint j's limits: clamped, or for a continuous joint
 * the same angle in -pi..pi (its bounds, to within the rounding of the
 * whole turns taken off).  Values within the limits are kept as they are
 * (a NaN too: the solver's init refuses it).
 */
static swarmik_real start_within(const swarmik_robot *robot, int j, swarmik_real v)
{
    swarmik_real lo = robot->joint[j].qmin, hi = robot->joint[j].qmax, turn = 2 * R_PI;
    if (!(v < lo || v > hi))
        return v;
    if ((robot->kind[j] & SWARMIK_JOINT_UNLIMITED) && v / turn > -MAX_TURNS && v / turn < MAX_TURNS) {
        /* whole turns off (no fmod: not every C library a firmware links declares fmodf) */
        swarmik_real w = v - turn * (swarmik_real)(long)(v / turn);
        if (w > R_PI)
            w -= turn;
        else if (w < -R_PI)
            w += turn;
        v = w; /* pi itself may round past a bound: clamped below */
    }
    return v < lo ? lo : (v > hi ? hi : v);
}

/*
 * Each joint's bounds: max_step's (jump_bound; prismatic joints take
 * max_step_m) and, timed, the velocity's (vel_bound = vmax dt); the
 * hybrid's (step_bound) is the smaller.  1 when the hybrid needs them per
 * joint (a prismatic joint's bound differs, or timed), 0 when max_step
 * alone bounds every joint (or nothing does).  Timed: dt > 0 with a start.
 */
static int step_bounds(swarmik_ik_session *s, const swarmik_ik_request *req)
{
    int j, differ = 0;
    for (j = 0; j < s->robot->n && req->max_step > 0; j++) {
        int prismatic = (s->robot->kind[j] & SWARMIK_JOINT_PRISMATIC) != 0;
        s->jump_bound[j] = prismatic && req->max_step_m > 0 ? req->max_step_m : req->max_step;
        s->step_bound[j] = s->jump_bound[j];
        differ |= s->jump_bound[j] != req->max_step;
    }
    for (j = 0; j < s->robot->n && s->timed; j++) {
        s->vel_bound[j] = req->vmax[j] * req->dt;
        if (!(req->max_step > 0) || s->vel_bound[j] < s->step_bound[j])
            s->step_bound[j] = s->vel_bound[j];
    }
    return differ || s->timed;
}

/* The largest joint bound of the hybrid's (its max_step: > 0 says "bounded"). */
static swarmik_real largest_bound(const swarmik_ik_session *s)
{
    swarmik_real m = 0;
    int j;
    for (j = 0; j < s->robot->n; j++)
        m = s->step_bound[j] > m ? s->step_bound[j] : m;
    return m;
}

/* The jump rule: ok, but some joint moved farther than its bound from the start. */
static int jumped(const swarmik_ik_session *s, const swarmik_ik_result *r)
{
    int j, far = 0;
    if (!(s->max_step > 0))
        return 0;
    if (!s->per_joint)
        return r->step > s->max_step;
    for (j = 0; j < r->n; j++)
        far |= r_fabs(r->q[j] - r->start[j]) > s->jump_bound[j];
    return far;
}

/* Timed: the largest |q_j - start_j| / (vmax_j dt) of r (above 1: too fast). */
static swarmik_real speed_ratio(const swarmik_ik_session *s, const swarmik_ik_result *r)
{
    swarmik_real m = 0;
    int j;
    for (j = 0; j < r->n && s->timed; j++) {
        swarmik_real v = r_fabs(r->q[j] - r->start[j]) / s->vel_bound[j];
        m = v > m ? v : m;
    }
    return m;
}

/* Timed: each of the robot's joints has a velocity limit (finite, > 0; dt checked before). */
static swarmik_status check_vmax(const swarmik_robot *robot, const swarmik_ik_request *req)
{
    int j;
    for (j = 0; j < robot->n && req->dt > 0 && req->start.has_start; j++)
        if (!(req->vmax[j] > 0) || !r_finite(req->vmax[j] * req->dt))
            return SWARMIK_EINVAL;
    return SWARMIK_OK;
}

/*
 * The solver on the target's problem, or with a collision model on the one
 * that keeps the clearance (keepout.h: the swarms' objective carries the
 * penalty; the hybrid's swarm only seeds its refinement, which keeps it).
 */
static swarmik_status solver_init(swarmik_ik_session *s, const swarmik_solver_config *cfg,
                                  const swarmik_ik_request *req)
{
    swarmik_problem kept;
    swarmik_status st;
    if (s->collision == NULL)
        return swarmik_solver_init(&s->solver, cfg, &s->problem, req->seed, &req->hooks);
    st = swarmik_keepout_init(&s->keepout, &s->problem, &s->ik, s->collision, s->clearance,
                              swarmik_ik_objective_tol(&s->ik, req->tol, req->tol_rot),
                              cfg->kind != SWARMIK_SOLVER_HYBRID, &kept);
    if (st != SWARMIK_OK)
        return st;
    return swarmik_solver_init(&s->solver, cfg, &kept, req->seed, &req->hooks);
}

swarmik_status swarmik_ik_session_init(swarmik_ik_session *s, const swarmik_robot *robot,
                                       const swarmik_ik_request *req)
{
    swarmik_solver_config cfg;
    swarmik_status st;
    int j, n;
    if (s == NULL)
        return SWARMIK_EINVAL;
    s->phase = 0; /* unusable until init succeeds */
    if (robot == NULL || req == NULL)
        return SWARMIK_EINVAL;
    st = check_fields(req, NULL);
    if (st == SWARMIK_OK && robot->n >= 1 && robot->n <= SWARMIK_MAX_JOINTS)
        st = check_vmax(robot, req);
    if (st == SWARMIK_OK && req->collision != NULL)
        st = swarmik_collision_check(req->collision, robot);
    if (st != SWARMIK_OK)
        return st;
    s->robot = robot;
    st = make_problem(s, req);
    if (st != SWARMIK_OK)
        return st;
    n = robot->n;
    s->result.n = n;
    s->result.has_start = req->start.has_start;
    for (j = 0; j < n; j++)
        s->result.start[j] = req->start.has_start ? start_within(robot, j, req->start.q[j]) : 0;
    s->timed = req->dt > 0 && req->start.has_start && req->solver == SWARMIK_SOLVER_HYBRID;
    s->per_joint = step_bounds(s, req);
    solver_config(req, swarmik_ik_objective_tol(&s->ik, req->tol, req->tol_rot),
                  req->mode != SWARMIK_IK_POSITION, s->result.start, n,
                  s->per_joint ? s->step_bound : NULL, &cfg);
    s->tol = req->tol;
    s->tol_rot = req->tol_rot;
    s->collision = req->collision;
    s->clearance = req->clearance;
    s->max_step = cfg.kind == SWARMIK_SOLVER_HYBRID ? cfg.u.hybrid.max_step : 0;
    if (s->timed && !(s->max_step > 0))
        cfg.u.hybrid.max_step = largest_bound(s); /* the bounds are max_steps' */
    st = solver_init(s, &cfg, req);
    if (st == SWARMIK_OK)
        s->phase = 1;
    return st;
}

/*
 * The answer's objective value for the target alone: the solver's own when
 * it carries no penalty (no model, or an answer that keeps the clearance),
 * else the target's objective at it.
 */
static swarmik_real target_value(const swarmik_ik_session *s, const swarmik_result *r,
                                 swarmik_real clearance_m)
{
    if (s->collision == NULL || !(clearance_m < s->clearance))
        return r->f;
    return swarmik_problem_eval(&s->problem, r->x);
}

/* The solver's answer, judged: the verdict, both errors, the move from the start. */
static void judge(swarmik_ik_session *s)
{
    const swarmik_result *r = swarmik_solver_result(&s->solver);
    swarmik_ik_result *out = &s->result;
    int j;
    for (j = 0; j < out->n; j++)
        out->q[j] = r->x[j];
    out->clearance_m = s->collision != NULL
                           ? swarmik_collision_clearance(s->collision, s->robot, r->x, NULL)
                           : SWARMIK_CLEARANCE_NONE;
    out->f = target_value(s, r, out->clearance_m);
    out->verdict = swarmik_ik_assess(&s->ik, r->x, out->f, s->tol, s->tol_rot, &out->error,
                                     &out->rot_error);
    out->step = out->has_start ? swarmik_max_change(r->x, out->start, out->n) : 0;
    out->speed_ratio = speed_ratio(s, out);
    if (out->verdict == SWARMIK_IK_OK && out->clearance_m < s->clearance)
        out->verdict = SWARMIK_IK_COLLISION;
    else if (out->verdict == SWARMIK_IK_OK && jumped(s, out))
        out->verdict = SWARMIK_IK_JUMP;
    else if (out->verdict == SWARMIK_IK_OK && out->speed_ratio > 1)
        out->verdict = SWARMIK_IK_TOO_FAST;
    out->iterations = r->iterations;
    out->best_iteration = r->best_iteration;
    out->evaluations = r->evaluations;
    out->solution_time_s = r->solution_time_s;
    out->compute_time_s = r->compute_time_s;
    out->stop = r->stop;
}

swarmik_status swarmik_ik_session_step(swarmik_ik_session *s)
{
    swarmik_status st;
    if (s == NULL || s->phase == 0)
        return SWARMIK_EINVAL;
    if (s->phase == 2)
        return SWARMIK_DONE;
    st = swarmik_solver_step(&s->solver);
    if (st == SWARMIK_DONE) {
        judge(s);
        s->phase = 2;
    }
    return st;
}

swarmik_status swarmik_ik_session_run(swarmik_ik_session *s)
{
    swarmik_status st = SWARMIK_OK;
    long guard;
    if (s == NULL)
        return SWARMIK_EINVAL;
    /* The solver stops within its own budget; the guard only makes the bound visible. */
    for (guard = 0; guard <= SWARMIK_MAX_ITERATIONS + 1 && st == SWARMIK_OK; guard++)
        st = swarmik_ik_session_step(s);
    return st;
}

const swarmik_ik_result *swarmik_ik_session_result(const swarmik_ik_session *s)
{
    return s != NULL && s->phase == 2 ? &s->result : NULL;
}
