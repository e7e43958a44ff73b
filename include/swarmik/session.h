/*
 * swarmik/session.h - one IK request, solved by any solver: the front door.
 *
 * A request says what is wanted (a position, a pose or a tool axis), when an
 * answer is good enough (the tolerances), where the arm is (a start, a
 * preference, a step bound) and which solver to use with its settings.  A
 * session solves it, one iteration per step, and judges the answer:
 *
 *   static swarmik_ik_session s;          large (the solver's state): static
 *   swarmik_ik_request req;
 *   swarmik_ik_request_default(&req, SWARMIK_SOLVER_HYBRID);
 *   req.mode = SWARMIK_IK_POSE;  req.position[...] = ...;  req.orientation[...] = ...;
 *   if (swarmik_ik_session_init(&s, &robot, &req) == SWARMIK_OK)
 *       while (swarmik_ik_session_step(&s) == SWARMIK_OK) ;   one iteration a call
 *   r = swarmik_ik_session_result(&s);    r->q, r->error, r->rot_error, r->verdict
 *
 * The rules of a solve live here, once, for every caller:
 *  - acceptance: ok when error <= tol (m) and rot_error <= tol_rot (rad); a
 *    tolerance of 0 is no criterion for that error.  Defaults SWARMIK_DEFAULT_TOL;
 *  - stopping: the hybrid stops once the answer is ok (its budget is one of
 *    restarts); ABC, PSO and GABC run their whole budget, as the paper does,
 *    unless stop_at_tol is 1.  The stop value is the objective value at
 *    which both tolerances hold (swarmik_ik_objective_tol);
 *  - pose and axis targets with the hybrid: each attempt refines for up to
 *    200 iterations (hybrid.refine.max_iterations is set to 200: near a
 *    wrist singularity Levenberg-Marquardt converges linearly; a converging
 *    attempt stops at the tolerance, a stuck one at the damping limit);
 *  - a start is taken into the joint limits: a joint with limits is clamped
 *    to them, a continuous joint (SWARMIK_JOINT_UNLIMITED) is wrapped into
 *    -pi..pi (the same angle, never clamped);
 *  - without a start the solve is cold: prefer NEAREST and max_step have
 *    nothing to act on and are ignored;
 *  - jump: with the hybrid, a start and max_step > 0, an answer within the
 *    tolerances that moves a joint farther than its bound from the start
 *    (max_step rad for a revolute joint, max_step_m m for a prismatic one);
 *  - too_fast: with the hybrid, a start and dt > 0 (a timed path: the arm
 *    has dt seconds to get from the start to the answer), an answer within
 *    the tolerances, not a jump, that moves some joint j farther than
 *    vmax[j] * dt.  The hybrid looks for an answer within every bound (the
 *    smaller of max_step's and the velocity's per joint) as for max_step,
 *    retrying from the start's neighbourhood, and keeps the smallest
 *    excess otherwise; speed_ratio is the largest |q_j - start_j| /
 *    (vmax[j] dt) (at most 1 within the limits);
 *  - keep-out: with a collision model (collision, collision.h; checked
 *    against the robot at init) every solver solves the problem that
 *    keeps the clearance (keepout.h): ABC, PSO and GABC with the penalty
 *    in their objective, the hybrid with the constraint its refinement
 *    keeps (null-space steps on redundant arms, restarts otherwise), the
 *    same with a start (paths) and for the refine option.  Every
 *    answer's clearance_m is its least signed distance
 *    (swarmik_collision_clearance) and f, error and rot_error are the
 *    target's alone; an answer within the tolerances whose clearance_m is
 *    below the request's clearance is a collision (before the jump and
 *    too_fast rules: an answer through an obstacle is no answer however
 *    near it is).  Without a model clearance_m is SWARMIK_CLEARANCE_NONE
 *    and the solve is the same bits as before.
 */
#ifndef SWARMIK_SESSION_H
#define SWARMIK_SESSION_H

#include "swarmik/solver.h"
#include "swarmik/ik.h"
#include "swarmik/keepout.h"

#ifdef __cplusplus
extern "C" {
#endif

/*
 * What a caller asks for, and how.  Fill it with swarmik_ik_request_default,
 * then set the target and whatever else differs.  Size: under 1 KiB with
 * the default limits (976 bytes in double; sizeof tells); the session
 * copies what it needs, so one request can serve many solves.
 */
typedef struct swarmik_ik_request {
    /* The target. */
    swarmik_ik_mode mode;          /* POSITION (default), POSE or AXIS */
    swarmik_real position[3];      /* the tool's position, m */
    swarmik_real orientation[4];   /* POSE: unit quaternion x, y, z, w (Hamilton, the ROS
                                      order); AXIS: [0..2] the direction of the tool's z
                                      axis; normalised at init; unused for POSITION */
    /* Acceptance and the swarm objective. */
    swarmik_real tol;              /* ok: error <= tol, m; default SWARMIK_DEFAULT_TOL; 0: none */
    swarmik_real tol_rot;          /* and rot_error <= tol_rot, rad; default SWARMIK_DEFAULT_TOL */
    swarmik_real rot_weight;       /* POSE, AXIS: m per rad in the swarm objective;
                                      default SWARMIK_IK_ROT_WEIGHT */
    int stop_at_tol;               /* ABC, PSO, GABC: 1 stop once ok; 0 (default) run the
                                      whole budget; the hybrid always stops once ok */
    /* Paths: where the arm is, which answer to prefer, how far it may move. */
    swarmik_start start;                  /* has_start, q[] (rad; m for a prismatic joint)
                                             and prefer (problem.h); default: no start,
                                             NONE; a preference needs the hybrid or refine */
    swarmik_real max_step;                /* hybrid with a start: > 0 bounds each revolute
                                             joint's move from the start (rad); 0 (default):
                                             no bound for any joint */
    swarmik_real max_step_m;              /* with max_step > 0: the bound of a prismatic
                                             joint (m); 0 (default): max_step's number */
    swarmik_real dt;                      /* hybrid with a start: > 0, the seconds the arm
                                             has from the start to the answer (a timed
                                             path); 0 (default): untimed */
    swarmik_real vmax[SWARMIK_MAX_JOINTS]; /* with dt > 0: joint j's velocity limit, rad/s
                                             (m/s for a prismatic joint), finite and > 0
                                             for each of the robot's joints (checked at
                                             init); default 0 */
    /* Keep-out: the arm's spheres and the obstacles, and the distance to keep. */
    const swarmik_collision *collision;   /* NULL (default): none; else read by pointer
                                             during the solve (keep it alive), checked with
                                             swarmik_collision_check at init */
    swarmik_real clearance;               /* m, finite >= 0 (default 0): the least signed
                                             distance an answer must keep */
    /* The solver: its kind and the settings of each kind (only the chosen one is read). */
    swarmik_solver_kind solver;          /* default ABC */
    swarmik_abc_config abc;              /* ABC and GABC (the variant follows solver) */
    swarmik_pso_config pso;              /* PSO */
    swarmik_hybrid_config hybrid;        /* HYBRID (its tol is set from tol and tol_rot) */
    int refine;                          /* 1: polish the final answer (solver.h) */
    swarmik_refine_config refine_cfg;    /* its settings */
    uint64_t seed;                       /* the solve's seed; default 1 */
    swarmik_hooks hooks;                 /* clock and trace (result.h); default none */
} swarmik_ik_request;

/* The defaults above, with solver kind's settings (an unknown kind: ABC). */
void swarmik_ik_request_default(swarmik_ik_request *req, swarmik_solver_kind kind);

/*
 * Check a request without a robot: SWARMIK_OK, SWARMIK_EINVAL or
 * SWARMIK_ETOOBIG (SWARMIK_ENOTFINITE for a non-finite start); with fault
 * non-NULL, the field at fault and its rule: "mode", "tol", "tol_rot",
 * "rot_weight", "stop_at_tol", "has_start", "start", "max_step", "dt",
 * "vmax", "clearance", or the
 * chosen solver's field as swarmik_solver_config_check names it ("colony",
 * "swarm.colony", "prefer", ...).
 */
swarmik_status swarmik_ik_request_check(const swarmik_ik_request *req, swarmik_config_fault *fault);

/* One answer, judged. */
typedef struct swarmik_ik_result {
    int n;                               /* the robot's joints */
    swarmik_real q[SWARMIK_MAX_JOINTS];  /* the answer: rad (m for a prismatic joint) */
    swarmik_real f;                      /* its objective value */
    swarmik_real error;                  /* position error, m (Euclidean) */
    swarmik_real rot_error;              /* rad: the geodesic angle (POSE), the angle
                                            between the axes (AXIS), 0 (POSITION) */
    swarmik_ik_verdict verdict;          /* ok, not_converged, unreachable, jump, too_fast,
                                            collision */
    int has_start;                       /* the solve had a start: */
    swarmik_real start[SWARMIK_MAX_JOINTS]; /* the start as used (within the limits) */
    swarmik_real step;                   /* the largest |q_j - start_j|; 0 without a start */
    swarmik_real speed_ratio;            /* timed (dt > 0, a start): the largest
                                            |q_j - start_j| / (vmax[j] dt); else 0 */
    swarmik_real clearance_m;            /* with a collision model: the answer's least
                                            signed distance (m, negative when penetrating);
                                            SWARMIK_CLEARANCE_NONE without one */
    long iterations;                     /* as swarmik_result (result.h) */
    long best_iteration;
    long evaluations;
    double solution_time_s;              /* -1 without a clock hook */
    double compute_time_s;
    swarmik_stop stop;                   /* why the solver stopped */
} swarmik_ik_result;

/*
 * One solve, caller-owned.  Large (it holds a swarmik_solver: 277 KiB in
 * double, 139 KiB in float with the default limits; sizeof tells): static
 * or pooled memory, not a small stack.  The robot is kept by pointer.
 */
typedef struct swarmik_ik_session {
    const swarmik_robot *robot;
    swarmik_ik ik;
    swarmik_problem problem;
    swarmik_real tol, tol_rot;       /* the request's acceptance */
    swarmik_real max_step;           /* the jump rule's bound (0: none) */
    int per_joint;                   /* 1: step_bound[] holds each joint's (prismatic ones,
                                        or timed: the smaller of jump_bound and vel_bound) */
    swarmik_real step_bound[SWARMIK_MAX_JOINTS]; /* the hybrid's bounds */
    swarmik_real jump_bound[SWARMIK_MAX_JOINTS]; /* max_step's, per joint (with max_step) */
    int timed;                       /* 1: a start, the hybrid and dt > 0 */
    swarmik_real vel_bound[SWARMIK_MAX_JOINTS];  /* timed: vmax[j] * dt */
    const swarmik_collision *collision; /* the request's model (NULL: none) */
    swarmik_real clearance;          /* the request's clearance (m) */
    swarmik_keepout keepout;         /* with a model: the problem the solver solves */
    int phase;                       /* 0 not initialised, 1 running, 2 finished */
    swarmik_ik_result result;
    swarmik_solver solver;
} swarmik_ik_session;

/*
 * Set up a solve of req for robot (kept by pointer: it must outlive the
 * session); the request is not kept.  The errors of swarmik_ik_request_check
 * and of the ik and solver inits: SWARMIK_EINVAL for NULLs or an empty
 * robot, SWARMIK_ETOOBIG for too many joints, SWARMIK_ENOTFINITE for a
 * non-finite target, SWARMIK_EINVAL for a zero or non-finite orientation,
 * with dt > 0 for a vmax[j] of the robot's joints that is not finite and
 * > 0, and for a collision model that does not fit the robot
 * (swarmik_collision_check).
 */
swarmik_status swarmik_ik_session_init(swarmik_ik_session *s, const swarmik_robot *robot,
                                       const swarmik_ik_request *req);

/*
 * One iteration of the solver (an ABC cycle, a PSO iteration, a hybrid
 * attempt); the last one also judges the answer.  SWARMIK_OK: more to do;
 * SWARMIK_DONE: finished (the result is final); SWARMIK_EINVAL for NULL or
 * a session whose init failed.
 */
swarmik_status swarmik_ik_session_step(swarmik_ik_session *s);

/* Steps until done: SWARMIK_DONE, or the error of a step. */
swarmik_status swarmik_ik_session_run(swarmik_ik_session *s);

/*
 * The judged answer once a step returned SWARMIK_DONE; NULL for a NULL
 * session or one that has not finished.  During a solve the solver's own
 * answer so far is swarmik_solver_result(&s->solver) (or the trace hook's).
 */
const swarmik_ik_result *swarmik_ik_session_result(const swarmik_ik_session *s);

#ifdef __cplusplus
}
#endif

#endif /* SWARMIK_SESSION_H */
