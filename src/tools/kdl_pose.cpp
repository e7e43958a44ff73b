// kdl_pose.cpp - the 6-D peer benchmark: Orocos KDL's LMA on the same pose targets.
//
//   kdl_pose (--paper | URDF BASE TIP) TARGETS.csv [--budget-ms MS] [--seed S] [--tol T]
//
// TARGETS.csv has the columns id,x,y,z,qx,qy,qz,qw (what `swarmik sample --pose`
// writes).  The arm: the paper's 7-DOF arm from its DH table (--paper, as
// kdl_peer.cpp), or the chain BASE -> TIP of a URDF (kdl_parser, limits from
// urdfdom).  For every target, ChainIkSolverPos_LMA with all six task weights
// L = (1,1,1,1,1,1) runs from uniform random starts within the limits,
// restarting until the pose is within T (default 1e-9) m and T rad with every
// joint (revolute ones wrapped to (-pi, pi]) within its limits, or the budget
// (default 5 ms per target) is spent: the way KDL users run it.  Set
// KDL::epsilon = 1e-15 first and compute the errors exactly, as the brief
// says: KDL's Norm() and diff() are blind below 1e-6 otherwise.  Prints
//   kdl_lma_restarts_6d,targets,ok,median_us,mean_us,p99_us
// A benchmark, not a test; not a dependency of swarmik.
#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolverpos_lma.hpp>
#include <kdl/frames.hpp>
#include <kdl/tree.hpp>
#include <kdl_parser/kdl_parser.hpp>
#include <urdf_parser/urdf_parser.h>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>
#include "kdl_stats.hpp"

namespace {

const double kPi = 3.14159265358979323846;
const double kDeg = kPi / 180.0;

struct Arm {
    KDL::Chain chain;
    std::vector<double> lo, hi;
    std::vector<bool> revolute;
};

void paper_arm(Arm &arm) {
    static const double t[7][6] = {
        {0.0, -90, 0.5, 0, -180, 180}, {0.2, 90, 0.0, 0, -90, 30}, {0.25, -90, 0.0, 0, -90, 120},
        {0.3, 90, 0.0, 0, -90, 90},    {0.2, -90, 0.0, 0, -90, 90}, {0.2, 0, 0.0, 0, -90, 90},
        {0.1, 0, 0.05, 0, -30, 90}};
    for (const auto &r : t) {
        arm.chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::RotZ),
                                          KDL::Frame::DH(r[0], r[1] * kDeg, r[2], r[3] * kDeg)));
        arm.lo.push_back(r[4] * kDeg);
        arm.hi.push_back(r[5] * kDeg);
        arm.revolute.push_back(true);
    }
}

bool urdf_arm(const char *path, const char *base, const char *tip, Arm &arm) {
    KDL::Tree tree;
    if (!kdl_parser::treeFromFile(path, tree) || !tree.getChain(base, tip, arm.chain))
        return false;
    urdf::ModelInterfaceSharedPtr model = urdf::parseURDFFile(path);
    if (!model)
        return false;
    for (unsigned s = 0; s < arm.chain.getNrOfSegments(); s++) {
        const KDL::Joint &j = arm.chain.getSegment(s).getJoint();
        if (j.getType() == KDL::Joint::None)
            continue;
        urdf::JointConstSharedPtr uj = model->getJoint(j.getName());
        bool prismatic = uj->type == urdf::Joint::PRISMATIC;
        bool continuous = uj->type == urdf::Joint::CONTINUOUS || !uj->limits;
        arm.lo.push_back(continuous ? -kPi : uj->limits->lower);
        arm.hi.push_back(continuous ? kPi : uj->limits->upper);
        arm.revolute.push_back(!prismatic);
    }
    return true;
}

bool read_targets(const char *path, std::vector<KDL::Frame> &goals) {
    std::ifstream in(path);
    std::string line;
    if (!std::getline(in, line))
        return false;
    std::vector<std::string> names;
    std::stringstream hs(line);
    for (std::string f; std::getline(hs, f, ',');)
        names.push_back(f);
    auto col = [&](const char *n) {
        return static_cast<int>(std::find(names.begin(), names.end(), n) - names.begin());
    };
    int c[7] = {col("x"), col("y"), col("z"), col("qx"), col("qy"), col("qz"), col("qw")};
    for (int k : c)
        if (k >= static_cast<int>(names.size()))
            return false;
    while (std::getline(in, line)) {
        std::vector<double> v;
        std::stringstream ls(line);
        for (std::string f; std::getline(ls, f, ',');)
            v.push_back(std::atof(f.c_str()));
        goals.emplace_back(KDL::Rotation::Quaternion(v[c[3]], v[c[4]], v[c[5]], v[c[6]]),
                           KDL::Vector(v[c[0]], v[c[1]], v[c[2]]));
    }
    return !goals.empty();
}

// The exact errors: position by the square root of the components, the angle by
// atan2 of the skew part and the trace of R_goal^T R (not KDL's thresholded diff).
void errors(const KDL::Frame &a, const KDL::Frame &b, double &pos, double &rot) {
    KDL::Vector d = a.p - b.p;
    pos = std::sqrt(d.x() * d.x() + d.y() * d.y() + d.z() * d.z());
    KDL::Rotation e = a.M.Inverse() * b.M;
    double vx = e(2, 1) - e(1, 2), vy = e(0, 2) - e(2, 0), vz = e(1, 0) - e(0, 1);
    rot = std::atan2(0.5 * std::sqrt(vx * vx + vy * vy + vz * vz), 0.5 * (e(0, 0) + e(1, 1) + e(2, 2) - 1));
}

bool wrap_within_limits(const Arm &arm, KDL::JntArray &q) {
    for (unsigned i = 0; i < q.rows(); i++) {
        if (arm.revolute[i])
            q(i) = std::remainder(q(i), 2 * kPi);
        if (q(i) < arm.lo[i] || q(i) > arm.hi[i])
            return false;
    }
    return true;
}

}  // namespace

int main(int argc, char **argv) {
    Arm arm;
    const char *targets = nullptr;
    double budget = 5e-3, tol = 1e-9;
    unsigned seed = 1;
    int i = 1;
    if (argc > 1 && std::strcmp(argv[1], "--paper") == 0) {
        paper_arm(arm);
        i = 2;
    } else if (argc > 4) {
        if (!urdf_arm(argv[1], argv[2], argv[3], arm)) {
            std::fprintf(stderr, "kdl_pose: no chain %s -> %s in %s\n", argv[2], argv[3], argv[1]);
            return 1;
        }
        i = 4;
    }
    for (; i < argc; i++) {
        if (std::strcmp(argv[i], "--budget-ms") == 0 && i + 1 < argc)
            budget = std::atof(argv[++i]) * 1e-3;
        else if (std::strcmp(argv[i], "--seed") == 0 && i + 1 < argc)
            seed = static_cast<unsigned>(std::atol(argv[++i]));
        else if (std::strcmp(argv[i], "--tol") == 0 && i + 1 < argc)
            tol = std::atof(argv[++i]);
        else if (targets == nullptr)
            targets = argv[i];
        else
            targets = "";
    }
    std::vector<KDL::Frame> goals;
    if (arm.lo.empty() || targets == nullptr || !read_targets(targets, goals)) {
        std::fprintf(stderr, "usage: kdl_pose (--paper | URDF BASE TIP) TARGETS.csv [--budget-ms MS] "
                             "[--seed S] [--tol T]\n");
        return 2;
    }
    KDL::epsilon = 1e-15;
    const unsigned n = arm.chain.getNrOfJoints();
    Eigen::Matrix<double, 6, 1> L;
    L << 1, 1, 1, 1, 1, 1;
    KDL::ChainIkSolverPos_LMA ik(arm.chain, L, 1e-15, 500, 1e-15);
    KDL::ChainFkSolverPos_recursive fk(arm.chain);
    std::mt19937_64 rng(seed);
    std::vector<double> us;
    int ok = 0;
    for (const KDL::Frame &goal : goals) {
        auto t0 = std::chrono::steady_clock::now();
        double spent = 0;
        bool done = false;
        KDL::JntArray q0(n), q(n);
        while (!done && spent < budget) {
            for (unsigned j = 0; j < n; j++)
                q0(j) = std::uniform_real_distribution<double>(arm.lo[j], arm.hi[j])(rng);
            ik.CartToJnt(q0, goal, q);
            if (wrap_within_limits(arm, q)) {
                KDL::Frame f;
                double pe, re;
                fk.JntToCart(q, f);
                errors(goal, f, pe, re);
                done = pe <= tol && re <= tol;
            }
            spent = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        }
        ok += done;
        us.push_back(spent * 1e6);
    }
    kdl_stats st = kdl_summarize(us);
    std::printf("kdl_lma_restarts_6d,%zu,%.1f%%,%.1f,%.1f,%.1f\n", us.size(),
                100.0 * ok / static_cast<double>(us.size()), st.median, st.mean, st.p99);
    return 0;
}
