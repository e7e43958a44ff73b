// tests/fcl/scene.cpp - keep-out IK answers re-checked by FCL (tests/fcl/run.sh).
//
// The paper's arm (7 joints) with spheres on its frames (each origin and each link's middle)
// among a table top (a turned box), a post (a capsule) and a ball; self-collision on.
// Targets are the FK of joint vectors sampled within the limits and kept when clear (each
// has a collision-free solution).  Every solver solves them through the session with the
// model and a clearance; for every answer the arm's spheres (placed by the answer's frame
// poses) go to FCL: each obstacle and each pair of spheres of non-neighbour frames must be
// at least the clearance apart by FCL's distance (1e-6 m: its GJK's accuracy), wherever the
// answer is judged clear, and the least of those distances must be the answer's clearance_m.
// The hybrid must answer ok on pose and position targets; ABC, GABC and PSO (penalty, at a
// swarm's tolerance) must answer clear; each run solves the same targets without the model
// too, and some of those answers must collide (else the scene tests nothing).  One line per
// solver; exit 1 on any failure.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <vector>
#include <fcl/fcl.h>
extern "C" {
#include "swarmik.h"
}

namespace {

const double CLEARANCE = 0.01, ARM_R = 0.06;

swarmik_ik_session session;
swarmik_collision model;

struct Obstacle {
    std::shared_ptr<fcl::CollisionGeometryd> geom;
    fcl::Transform3d tf;
};
std::vector<Obstacle> obstacles;

void add_box(double cx, double cy, double cz, double hx, double hy, double hz, double yaw)
{
    swarmik_real c[3] = {cx, cy, cz}, h[3] = {hx, hy, hz};
    swarmik_real q[4] = {0, 0, std::sin(yaw / 2), std::cos(yaw / 2)};
    swarmik_obstacle o;
    if (swarmik_obstacle_box(&o, c, h, q) != SWARMIK_OK || swarmik_collision_add_obstacle(&model, &o) != SWARMIK_OK)
        std::exit(2);
    Obstacle b{std::make_shared<fcl::Boxd>(2 * hx, 2 * hy, 2 * hz), fcl::Transform3d::Identity()};
    b.tf.linear() = fcl::AngleAxisd(yaw, fcl::Vector3d::UnitZ()).toRotationMatrix();
    b.tf.translation() = fcl::Vector3d(cx, cy, cz);
    obstacles.push_back(b);
}

void add_capsule(const fcl::Vector3d &a, const fcl::Vector3d &b, double r)
{
    swarmik_real pa[3] = {a[0], a[1], a[2]}, pb[3] = {b[0], b[1], b[2]};
    swarmik_obstacle o;
    if (swarmik_obstacle_capsule(&o, pa, pb, r) != SWARMIK_OK || swarmik_collision_add_obstacle(&model, &o) != SWARMIK_OK)
        std::exit(2);
    Obstacle c{std::make_shared<fcl::Capsuled>(r, (b - a).norm()), fcl::Transform3d::Identity()};
    c.tf.linear() = fcl::Quaterniond::FromTwoVectors(fcl::Vector3d::UnitZ(), b - a).toRotationMatrix();
    c.tf.translation() = (a + b) / 2;
    obstacles.push_back(c);
}

void add_ball(double x, double y, double z, double r)
{
    swarmik_real c[3] = {x, y, z};
    swarmik_obstacle o;
    if (swarmik_obstacle_sphere(&o, c, r) != SWARMIK_OK || swarmik_collision_add_obstacle(&model, &o) != SWARMIK_OK)
        std::exit(2);
    Obstacle s{std::make_shared<fcl::Sphered>(r), fcl::Transform3d::Identity()};
    s.tf.translation() = fcl::Vector3d(x, y, z);
    obstacles.push_back(s);
}

void make_scene(const swarmik_robot &robot)
{
    swarmik_collision_init(&model);
    for (int i = 1; i <= robot.n; i++) {
        swarmik_real o[3] = {0, 0, 0}, mid[3] = {-robot.joint[i - 1].a / 2, 0, 0};
        swarmik_collision_add_sphere(&model, i, o, ARM_R);
        if (robot.joint[i - 1].a != 0)
            swarmik_collision_add_sphere(&model, i, mid, ARM_R);
    }
    add_box(0.55, 0.0, 0.3, 0.45, 0.7, 0.02, 0.17);
    add_capsule(fcl::Vector3d(0.35, -0.4, 0.0), fcl::Vector3d(0.35, -0.4, 1.2), 0.08);
    add_ball(0.45, 0.4, 0.85, 0.2);
}

double uniform(std::uint64_t &state, double lo, double hi)  // splitmix64
{
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    return lo + (hi - lo) * (double)(z >> 11) / 9007199254740992.0;
}

// FCL's distance between two geometries (negative when they overlap: -1, as FCL's
// collide says so; only the sign is used then).
double fcl_distance(const Obstacle &a, const Obstacle &b)
{
    fcl::CollisionObjectd oa(a.geom, a.tf), ob(b.geom, b.tf);
    fcl::CollisionRequestd creq;
    fcl::CollisionResultd cres;
    fcl::collide(&oa, &ob, creq, cres);
    if (cres.isCollision())
        return -1;
    fcl::DistanceRequestd req;
    req.gjk_solver_type = fcl::GST_INDEP;
    req.distance_tolerance = 1e-12;
    fcl::DistanceResultd res;
    fcl::distance(&oa, &ob, req, res);
    return res.min_distance;
}

// The least FCL distance of the arm at q: its spheres against every obstacle and each other.
double fcl_clearance(const swarmik_robot &robot, const swarmik_real q[])
{
    swarmik_real frames[SWARMIK_MAX_JOINTS + 1][12];
    swarmik_fk_frame_poses(&robot, q, frames);
    std::vector<Obstacle> arm;
    for (int i = 0; i < model.n_spheres; i++) {
        const swarmik_collision_sphere &s = model.sphere[i];
        const swarmik_real *T = frames[s.frame];
        Obstacle b{std::make_shared<fcl::Sphered>(s.r), fcl::Transform3d::Identity()};
        for (int k = 0; k < 3; k++)
            b.tf.translation()[k] = T[4 * k] * s.c[0] + T[4 * k + 1] * s.c[1] + T[4 * k + 2] * s.c[2] + T[4 * k + 3];
        arm.push_back(b);
    }
    double least = 1e30;
    for (int i = 0; i < model.n_spheres; i++) {
        for (const Obstacle &o : obstacles)
            least = std::fmin(least, fcl_distance(arm[i], o));
        for (int j = i + 1; j < model.n_spheres; j++)
            if (std::abs(model.sphere[i].frame - model.sphere[j].frame) >= 2)
                least = std::fmin(least, fcl_distance(arm[i], arm[j]));
    }
    return least;
}

struct Tally {
    int solved = 0, ok = 0, clear = 0, bad = 0, free_collides = 0;
    double worst = 0;  // |clearance_m - FCL's| where both are apart
};

void check_answer(const swarmik_robot &robot, const swarmik_ik_result &r, Tally &t, const char *name, int id)
{
    double f = fcl_clearance(robot, r.q);
    bool judged_clear = r.clearance_m >= CLEARANCE;
    t.solved++;
    t.ok += r.verdict == SWARMIK_IK_OK;
    t.clear += judged_clear;
    if (judged_clear && !(f >= CLEARANCE - 1e-6)) {
        if (t.bad++ < 5)
            std::fprintf(stderr, "fcl scene: %s target %d: clearance_m %.9g, FCL %.9g\n", name, id,
                         (double)r.clearance_m, f);
    }
    if (f > 0 && r.clearance_m > 0)
        t.worst = std::fmax(t.worst, std::fabs(f - (double)r.clearance_m));
    if (r.verdict == SWARMIK_IK_OK && !judged_clear)
        t.bad++;
}

}  // namespace

int main(int argc, char **argv)
{
    int count = argc > 1 ? std::atoi(argv[1]) : 200;
    swarmik_robot robot;
    swarmik_robot_paper(&robot);
    make_scene(robot);
    // targets: clear joint samples' FK
    std::vector<std::vector<swarmik_real>> qs;
    std::uint64_t state = 12345;
    for (int tries = 0; (int)qs.size() < count && tries < 1000 * count; tries++) {
        std::vector<swarmik_real> q(robot.n);
        for (int j = 0; j < robot.n; j++)
            q[j] = uniform(state, robot.joint[j].qmin, robot.joint[j].qmax);
        if (swarmik_collision_clearance(&model, &robot, q.data(), nullptr) >= CLEARANCE)
            qs.push_back(q);
    }
    struct Run {
        const char *name;
        swarmik_solver_kind kind;
        swarmik_ik_mode mode;
        int targets;
        double min_ok;  // share that must be ok
    } runs[] = {{"hybrid pose", SWARMIK_SOLVER_HYBRID, SWARMIK_IK_POSE, count, 0.97},
                {"hybrid position", SWARMIK_SOLVER_HYBRID, SWARMIK_IK_POSITION, count, 0.99},
                {"abc position", SWARMIK_SOLVER_ABC, SWARMIK_IK_POSITION, 20, 0.0},
                {"gabc position", SWARMIK_SOLVER_GABC, SWARMIK_IK_POSITION, 20, 0.0},
                {"pso position", SWARMIK_SOLVER_PSO, SWARMIK_IK_POSITION, 20, 0.0}};
    int failed = 0;
    for (const Run &run : runs) {
        Tally t;
        for (int i = 0; i < run.targets && i < (int)qs.size(); i++) {
            swarmik_real P[16];
            swarmik_ik_request req;
            swarmik_fk_pose(&robot, qs[i].data(), P);
            swarmik_ik_request_default(&req, run.kind);
            req.mode = run.mode;
            req.position[0] = P[3], req.position[1] = P[7], req.position[2] = P[11];
            swarmik_transform_quat(P, req.orientation);
            req.collision = &model;
            req.clearance = CLEARANCE;
            req.seed = (std::uint64_t)i + 1;
            if (run.kind != SWARMIK_SOLVER_HYBRID) {
                req.tol = 1e-2;  // a swarm's accuracy: the clearance is the test
                req.abc.max_cycles = 200;
                req.pso.max_iterations = 200;
            }
            if (swarmik_ik_session_init(&session, &robot, &req) != SWARMIK_OK ||
                swarmik_ik_session_run(&session) != SWARMIK_DONE)
                return 2;
            check_answer(robot, *swarmik_ik_session_result(&session), t, run.name, i + 1);
            // the same target without the model: does its answer collide (by FCL)?
            req.collision = nullptr;
            if (swarmik_ik_session_init(&session, &robot, &req) != SWARMIK_OK ||
                swarmik_ik_session_run(&session) != SWARMIK_DONE)
                return 2;
            t.free_collides += fcl_clearance(robot, swarmik_ik_session_result(&session)->q) < CLEARANCE;
        }
        bool pass = t.bad == 0 && t.solved > 0 && t.ok >= run.min_ok * t.solved && t.free_collides > 0 &&
                    (run.kind == SWARMIK_SOLVER_HYBRID || t.clear == t.solved) && t.worst < 1e-6;
        std::printf("fcl scene: %s: %d targets (the answer without the model collides on %d), "
                    "%d ok, %d clear, %d disagree with FCL (worst clearance difference %.2g m)%s\n",
                    run.name, t.solved, t.free_collides, t.ok, t.clear, t.bad, t.worst,
                    pass ? "" : ": FAIL");
        failed += !pass;
    }
    return failed == 0 ? 0 : 1;
}
