// consumer.cpp - the library from C++: every public header through swarmik.h,
// compiled as C++ with all warnings, linked with the C library (extern "C"
// guards and the ABI-tagged link names), one pose solved by an IK session.
// Exit status 0 only when the answer is ok within the joint limits and its
// errors, recomputed here from the library's FK, meet the tolerances.
#include <cmath>
#include <cstdio>
#include "swarmik.h"

static swarmik_ik_session session; // large: static, as in C

int main()
{
    swarmik_robot robot;
    swarmik_ik_request req;
    swarmik_real q[SWARMIK_PAPER_JOINTS], pose[16], got[16];
    const double deg[SWARMIK_PAPER_JOINTS] = {30, -20, 40, 10, 50, -30, 20};
    swarmik_robot_paper(&robot);
    for (int j = 0; j < SWARMIK_PAPER_JOINTS; j++)
        q[j] = swarmik_deg2rad(static_cast<swarmik_real>(deg[j]));
    swarmik_fk_pose(&robot, q, pose);

    swarmik_ik_request_default(&req, SWARMIK_SOLVER_HYBRID);
    req.mode = SWARMIK_IK_POSE;
    req.position[0] = pose[3];
    req.position[1] = pose[7];
    req.position[2] = pose[11];
    swarmik_transform_quat(pose, req.orientation);
    if (swarmik_ik_session_init(&session, &robot, &req) != SWARMIK_OK ||
        swarmik_ik_session_run(&session) != SWARMIK_DONE) {
        std::fprintf(stderr, "c++ consumer: the session failed\n");
        return 1;
    }
    const swarmik_ik_result *r = swarmik_ik_session_result(&session);
    swarmik_fk_pose(&robot, r->q, got);
    double dp = 0, tr = 0;
    for (int k = 0; k < 3; k++) {
        double d = static_cast<double>(got[4 * k + 3]) - static_cast<double>(pose[4 * k + 3]);
        dp += d * d;
        for (int c = 0; c < 3; c++) // trace of R_target^T R_got: cos of the angle between them
            tr += static_cast<double>(pose[4 * c + k]) * static_cast<double>(got[4 * c + k]);
    }
    double angle = std::acos(std::fmin(1.0, std::fmax(-1.0, (tr - 1) / 2)));
    bool ok = r->verdict == SWARMIK_IK_OK && swarmik_robot_within_limits(&robot, r->q) &&
              std::sqrt(dp) <= static_cast<double>(req.tol) * 1.01 &&
              angle <= 1e-3; // acos near 1 resolves only ~sqrt(epsilon): a coarse outside check
    std::printf("c++ consumer (%s): %s, error_m %.3g, rot_error_rad %.3g, %ld attempts\n",
                SWARMIK_REAL_NAME, swarmik_ik_verdict_name(r->verdict),
                static_cast<double>(r->error), static_cast<double>(r->rot_error), r->iterations);
    return ok ? 0 : 1;
}
