// kdl_path.cpp - the path peer benchmark: Orocos KDL's LMA warm-started along a path.
//
//   kdl_path TARGETS.csv Q1,...,Q7 [--budget-ms MS] [--seed S]
//
// The paper's arm (Table 1, standard DH, as kdl_peer.cpp); TARGETS.csv has id,x,y,z rows
// along a path; Q1..Q7 (degrees) is the start.  Each row's LMA (position-only weights
// L = (1,1,1,0,0,0), KDL::epsilon = 1e-15) starts from the previous row's answer, the way
// KDL users follow a path; when that does not reach 1e-9 m within the limits (exact error,
// revolute joints wrapped to (-pi, pi]) it restarts from uniform random joints until the
// budget (default 5 ms per point) is spent.  Prints
//   kdl_lma_warm,points,ok_1e-9,max_step_deg,median_us,mean_us
// A benchmark, not a test; not a dependency of swarmik.
#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolverpos_lma.hpp>
#include <kdl/frames.hpp>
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
const double kTable[7][6] = {
    {0.0, -90, 0.5, 0, -180, 180}, {0.2, 90, 0.0, 0, -90, 30}, {0.25, -90, 0.0, 0, -90, 120},
    {0.3, 90, 0.0, 0, -90, 90},    {0.2, -90, 0.0, 0, -90, 90}, {0.2, 0, 0.0, 0, -90, 90},
    {0.1, 0, 0.05, 0, -30, 90}};

bool within(KDL::JntArray &q) {
    for (unsigned i = 0; i < 7; i++) {
        q(i) = std::remainder(q(i), 2 * kPi);
        if (q(i) < kTable[i][4] * kDeg || q(i) > kTable[i][5] * kDeg)
            return false;
    }
    return true;
}
}  // namespace

int main(int argc, char **argv) {
    if (argc < 3) {
        std::fprintf(stderr, "usage: kdl_path TARGETS.csv Q1,...,Q7 [--budget-ms MS] [--seed S]\n");
        return 2;
    }
    double budget = 5e-3;
    unsigned seed = 1;
    for (int i = 3; i + 1 < argc; i += 2) {
        if (std::strcmp(argv[i], "--budget-ms") == 0)
            budget = std::atof(argv[i + 1]) * 1e-3;
        else if (std::strcmp(argv[i], "--seed") == 0)
            seed = static_cast<unsigned>(std::atol(argv[i + 1]));
    }
    KDL::Chain chain;
    for (const auto &r : kTable)
        chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::RotZ),
                                      KDL::Frame::DH(r[0], r[1] * kDeg, r[2], r[3] * kDeg)));
    KDL::JntArray prev(7), q(7), q0(7);
    {
        std::stringstream ss(argv[2]);
        std::string f;
        for (unsigned j = 0; j < 7 && std::getline(ss, f, ','); j++)
            prev(j) = std::atof(f.c_str()) * kDeg;
    }
    std::ifstream in(argv[1]);
    std::string line;
    std::getline(in, line);  // header id,x,y,z
    std::vector<KDL::Vector> goals;
    while (std::getline(in, line)) {
        double v[4] = {0, 0, 0, 0};
        std::stringstream ls(line);
        std::string f;
        for (int k = 0; k < 4 && std::getline(ls, f, ','); k++)
            v[k] = std::atof(f.c_str());
        goals.emplace_back(v[1], v[2], v[3]);
    }
    if (goals.empty()) {
        std::fprintf(stderr, "kdl_path: no targets in %s\n", argv[1]);
        return 1;
    }
    KDL::epsilon = 1e-15;
    Eigen::Matrix<double, 6, 1> L;
    L << 1, 1, 1, 0, 0, 0;
    KDL::ChainIkSolverPos_LMA ik(chain, L, 1e-15, 500, 1e-15);
    KDL::ChainFkSolverPos_recursive fk(chain);
    std::mt19937_64 rng(seed);
    std::vector<double> us;
    int ok = 0;
    double max_step = 0;
    for (const KDL::Vector &p : goals) {
        KDL::Frame goal(p);
        auto t0 = std::chrono::steady_clock::now();
        double spent = 0;
        bool done = false;
        q0 = prev;
        for (int attempt = 0; !done && (attempt == 0 || spent < budget); attempt++) {
            if (attempt > 0)
                for (unsigned j = 0; j < 7; j++)
                    q0(j) = std::uniform_real_distribution<double>(kTable[j][4] * kDeg, kTable[j][5] * kDeg)(rng);
            ik.CartToJnt(q0, goal, q);
            if (within(q)) {
                KDL::Frame f;
                fk.JntToCart(q, f);
                KDL::Vector d = f.p - p;
                done = std::sqrt(d.x() * d.x() + d.y() * d.y() + d.z() * d.z()) <= 1e-9;
            }
            spent = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        }
        ok += done;
        for (unsigned j = 0; j < 7; j++)
            max_step = std::max(max_step, std::fabs(q(j) - prev(j)) / kDeg);
        prev = q;
        us.push_back(spent * 1e6);
    }
    kdl_stats st = kdl_summarize(us);
    std::printf("kdl_lma_warm,%zu,%.1f%%,%.4g,%.3g,%.3g\n", us.size(),
                100.0 * ok / static_cast<double>(us.size()), max_step, st.median, st.mean);
    return 0;
}
