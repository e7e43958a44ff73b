// kdl_pose.cpp - the 6-D peer benchmark: Orocos KDL's LMA on the same pose targets.
//
//   kdl_pose (--paper | URDF BASE TIP) TARGETS.csv [--budget-ms MS] [--seed S] [--tol T]
//            [--reps R] [--position] [--times FILE] [--check ANSWERS.csv]
//            [--all K [--answers FILE] [--distinct DEG]]
//
// TARGETS.csv has the columns id,x,y,z,qx,qy,qz,qw (what `swarmik sample --pose`
// writes; with --position only x,y,z are read).  The arm: the paper's 7-DOF arm from
// its DH table (--paper, as kdl_peer.cpp), or the chain BASE -> TIP of a URDF
// (kdl_parser, limits from urdfdom).  For every target, ChainIkSolverPos_LMA with
// all six task weights L = (1,1,1,1,1,1) (--position: L = (1,1,1,0,0,0)) runs from
// uniform random starts within the limits, restarting until the pose is within T
// (default 1e-9) m and T rad (--position: the position alone) with every joint
// (revolute ones wrapped to (-pi, pi]) within its limits, or the budget (default
// 5 ms per target) is spent: the way KDL users run it (kdl_restarts.hpp).  Set KDL::epsilon = 1e-15
// first and compute the errors exactly: KDL's Norm() and diff() are blind below 1e-6
// otherwise.  Each target's random starts come from its own stream (seed, target
// index); each restart runs R times (--reps, default 1) from its start, the same work
// each time, and counts the least of its R times (the run least disturbed by other
// load); the budget is spent by the sum of these times, and a restart that the time
// left cannot hold whole runs capped at the LMA iterations that fit; that sum is the
// target's time.  FK passes: LMA computes the pose and the Jacobian once per iteration,
// so a target costs the sum over its restarts of (iterations + 1).  Prints
//   kdl_lma_restarts_6d,targets,ok,median_us,mean_us,p99_us,max_us,
//       median_passes,mean_passes,p99_passes,max_passes
// (kdl_lma_restarts_3d with --position); --times FILE gets one line per target:
// index,us,passes,ok.
// --check ANSWERS.csv (swarmik solve's output for the same targets: id, q1..qN in
// degrees or metres, status) checks every answer by KDL's FK instead of solving:
//   kdl_check,rows,ok,worst_m,worst_rad,within_limits
// ok counting the rows within T m (and T rad) of their target and within the limits.
// --all K: every distinct answer from K random seeds per target instead (solve_all below):
//   kdl_lma_all_K,targets,targets_with_an_answer,answers_per_target,median_us,mean_us,p99_us,
//       max_us,median_passes,mean_passes,p99_passes,max_passes
// and --answers FILE the answers as id,solution,q1..qN (rad, m).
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
#include "kdl_restarts.hpp"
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

bool read_targets(const char *path, bool position, std::vector<KDL::Frame> &goals) {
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
    for (int k = 0; k < (position ? 3 : 7); k++)
        if (c[k] >= static_cast<int>(names.size()))
            return false;
    while (std::getline(in, line)) {
        std::vector<double> v;
        std::stringstream ls(line);
        for (std::string f; std::getline(ls, f, ',');)
            v.push_back(std::atof(f.c_str()));
        if (v.size() < names.size())
            return false;
        KDL::Vector p(v[c[0]], v[c[1]], v[c[2]]);
        if (position)
            goals.emplace_back(KDL::Rotation::Identity(), p);
        else
            goals.emplace_back(KDL::Rotation::Quaternion(v[c[3]], v[c[4]], v[c[5]], v[c[6]]), p);
    }
    return !goals.empty();
}

struct Options {
    double budget = 5e-3, tol = 1e-9;
    unsigned long seed = 1;
    int reps = 1, all = 0;
    double distinct = 10;
    bool position = false;
    const char *targets = nullptr, *times = nullptr, *check = nullptr, *answers = nullptr;
};

// One target: restarts until solved or the budget is spent (kdl_restarts.hpp: each restart's
// least time of o.reps runs, the budget spent by these times, no restart running past it).
// The answer check (FK, errors) is not timed.
kdl_outcome solve_one(const Arm &arm, const Options &o, kdl_lma &lma, KDL::ChainFkSolverPos_recursive &fk,
                      const KDL::Frame &goal, size_t index) {
    std::seed_seq sq{static_cast<unsigned long>(o.seed), static_cast<unsigned long>(index)};
    std::mt19937_64 rng(sq);
    return kdl_restarts(arm, lma, goal, rng, o.budget, o.reps, false, [&](KDL::JntArray &q) {
        if (!kdl_wrap_within_limits(arm, q))
            return false;
        KDL::Frame f;
        double pe, re;
        fk.JntToCart(q, f);
        kdl_errors(goal, f, pe, re);
        return pe <= o.tol && (o.position || re <= o.tol);
    });
}

// --check: swarmik's answers through KDL's FK.
int check_answers(const Arm &arm, const Options &o, const std::vector<KDL::Frame> &goals) {
    std::ifstream in(o.check);
    std::string line;
    if (!std::getline(in, line))
        return 2;
    std::vector<std::string> names;
    std::stringstream hs(line);
    for (std::string f; std::getline(hs, f, ',');)
        names.push_back(f);
    const unsigned n = arm.chain.getNrOfJoints();
    std::vector<int> qc;
    int idc = -1;
    for (unsigned j = 0; j < n; j++)
        qc.push_back(static_cast<int>(
            std::find(names.begin(), names.end(), "q" + std::to_string(j + 1)) - names.begin()));
    idc = static_cast<int>(std::find(names.begin(), names.end(), "id") - names.begin());
    for (int k : qc)
        if (k >= static_cast<int>(names.size()) || idc >= static_cast<int>(names.size()))
            return 2;
    KDL::ChainFkSolverPos_recursive fk(arm.chain);
    size_t rows = 0, ok = 0, within = 0;
    double worst_m = 0, worst_rad = 0;
    while (std::getline(in, line)) {
        std::vector<std::string> v;
        std::stringstream ls(line);
        for (std::string f; std::getline(ls, f, ',');)
            v.push_back(f);
        if (v.size() < names.size())
            continue;
        size_t id = static_cast<size_t>(std::atol(v[idc].c_str()));
        if (id < 1 || id > goals.size())
            continue;
        KDL::JntArray q(n);
        bool in_limits = true;
        for (unsigned j = 0; j < n; j++) {
            double x = std::atof(v[qc[j]].c_str());
            q(j) = arm.revolute[j] ? x * kDeg : x;
            // the printed degrees, read back, must lie within the limits (a few ulp of the conversion)
            if (q(j) < arm.lo[j] - 1e-12 || q(j) > arm.hi[j] + 1e-12)
                in_limits = false;
        }
        KDL::Frame f;
        double pe, re;
        fk.JntToCart(q, f);
        kdl_errors(goals[id - 1], f, pe, re);
        if (o.position)
            re = 0;
        rows++;
        within += in_limits;
        ok += in_limits && pe <= o.tol && re <= o.tol;
        worst_m = std::max(worst_m, pe);
        worst_rad = std::max(worst_rad, re);
    }
    std::printf("kdl_check,%zu,%.1f%%,%.3g,%.3g,%.1f%%\n", rows,
                rows ? 100.0 * static_cast<double>(ok) / static_cast<double>(rows) : 0.0, worst_m,
                worst_rad, rows ? 100.0 * static_cast<double>(within) / static_cast<double>(rows) : 0.0);
    return rows == goals.size() ? 0 : 1;
}

// --all K: every answer from K random seeds.  Each seed's LMA answer that is within T m and T
// rad of the target and (revolute joints wrapped to (-pi, pi]) within the limits is kept when
// it is distinct from those kept: some joint differs by at least --distinct degrees (modulo
// 360 for a revolute joint; metres for a prismatic one), as swarmik solve --solutions counts
// them.  The time of a target is the time of all K solves (the least of the repetitions).
struct Cluster {
    double us;
    long passes;
    std::vector<std::vector<double>> q;
};

bool distinct_from(const Arm &arm, const Options &o, const std::vector<double> &a,
                   const std::vector<double> &b) {
    for (size_t j = 0; j < a.size(); j++) {
        double d = std::fabs(a[j] - b[j]);
        if (arm.revolute[j]) {
            d = std::fmod(d, 2 * kPi);
            d = std::min(d, 2 * kPi - d);
            if (d >= o.distinct * kDeg)
                return true;
        } else if (d >= o.distinct) {
            return true;
        }
    }
    return false;
}

Cluster solve_all(const Arm &arm, const Options &o, KDL::ChainIkSolverPos_LMA &ik,
                  KDL::ChainFkSolverPos_recursive &fk, const KDL::Frame &goal, size_t index) {
    const unsigned n = arm.chain.getNrOfJoints();
    std::seed_seq sq{static_cast<unsigned long>(o.seed), static_cast<unsigned long>(index)};
    std::mt19937_64 rng(sq);
    Cluster c{0, 0, {}};
    KDL::JntArray q0(n), q(n);
    auto t0 = std::chrono::steady_clock::now();
    for (int k = 0; k < o.all; k++) {
        for (unsigned j = 0; j < n; j++)
            q0(j) = std::uniform_real_distribution<double>(arm.lo[j], arm.hi[j])(rng);
        ik.CartToJnt(q0, goal, q);
        c.passes += ik.lastNrOfIter + 1;
        if (!kdl_wrap_within_limits(arm, q))
            continue;
        KDL::Frame f;
        double pe, re;
        fk.JntToCart(q, f);
        kdl_errors(goal, f, pe, re);
        if (pe > o.tol || (!o.position && re > o.tol))
            continue;
        std::vector<double> v(q.data.data(), q.data.data() + n);
        bool fresh = true;
        for (const auto &w : c.q)
            fresh = fresh && distinct_from(arm, o, v, w);
        if (fresh)
            c.q.push_back(v);
    }
    c.us = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() * 1e6;
    return c;
}

int run_all(const Arm &arm, const Options &o, KDL::ChainIkSolverPos_LMA &ik,
            KDL::ChainFkSolverPos_recursive &fk, const std::vector<KDL::Frame> &goals) {
    std::vector<Cluster> best(goals.size());
    for (int rep = 0; rep < o.reps; rep++)
        for (size_t k = 0; k < goals.size(); k++) {
            Cluster c = solve_all(arm, o, ik, fk, goals[k], k);
            if (rep == 0 || c.us < best[k].us)
                best[k] = c;
        }
    FILE *af = o.answers != nullptr ? std::fopen(o.answers, "w") : nullptr;
    if (af != nullptr) {
        std::fprintf(af, "id,solution");
        for (unsigned j = 0; j < arm.chain.getNrOfJoints(); j++)
            std::fprintf(af, ",q%u", j + 1);
        std::fprintf(af, "\n");
    }
    std::vector<double> us, passes;
    size_t answers = 0, found = 0;
    for (size_t k = 0; k < best.size(); k++) {
        us.push_back(best[k].us);
        passes.push_back(static_cast<double>(best[k].passes));
        answers += best[k].q.size();
        found += !best[k].q.empty();
        for (size_t m = 0; m < best[k].q.size() && af != nullptr; m++) {
            std::fprintf(af, "%zu,%zu", k + 1, m + 1);
            for (double x : best[k].q[m])
                std::fprintf(af, ",%.17g", x);
            std::fprintf(af, "\n");
        }
    }
    if (af != nullptr)
        std::fclose(af);
    kdl_stats st = kdl_summarize(us), sp = kdl_summarize(passes);
    std::printf("kdl_lma_all_%d,%zu,%zu,%.2f,%.1f,%.1f,%.1f,%.1f,%.1f,%.1f,%.1f,%.1f\n", o.all, us.size(),
                found, static_cast<double>(answers) / static_cast<double>(us.size()), st.median, st.mean,
                st.p99, st.max, sp.median, sp.mean, sp.p99, sp.max);
    return 0;
}

bool parse_options(int argc, char **argv, int i, Options &o) {
    for (; i < argc; i++) {
        if (std::strcmp(argv[i], "--budget-ms") == 0 && i + 1 < argc)
            o.budget = std::atof(argv[++i]) * 1e-3;
        else if (std::strcmp(argv[i], "--seed") == 0 && i + 1 < argc)
            o.seed = std::strtoul(argv[++i], nullptr, 10);
        else if (std::strcmp(argv[i], "--tol") == 0 && i + 1 < argc)
            o.tol = std::atof(argv[++i]);
        else if (std::strcmp(argv[i], "--reps") == 0 && i + 1 < argc)
            o.reps = std::max(1, std::atoi(argv[++i]));
        else if (std::strcmp(argv[i], "--times") == 0 && i + 1 < argc)
            o.times = argv[++i];
        else if (std::strcmp(argv[i], "--check") == 0 && i + 1 < argc)
            o.check = argv[++i];
        else if (std::strcmp(argv[i], "--all") == 0 && i + 1 < argc)
            o.all = std::max(1, std::atoi(argv[++i]));
        else if (std::strcmp(argv[i], "--answers") == 0 && i + 1 < argc)
            o.answers = argv[++i];
        else if (std::strcmp(argv[i], "--distinct") == 0 && i + 1 < argc)
            o.distinct = std::atof(argv[++i]);
        else if (std::strcmp(argv[i], "--position") == 0)
            o.position = true;
        else if (o.targets == nullptr)
            o.targets = argv[i];
        else
            return false;
    }
    return o.targets != nullptr;
}

}  // namespace

int main(int argc, char **argv) {
    Arm arm;
    Options o;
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
    std::vector<KDL::Frame> goals;
    if (arm.lo.empty() || !parse_options(argc, argv, i, o) || !read_targets(o.targets, o.position, goals)) {
        std::fprintf(stderr, "usage: kdl_pose (--paper | URDF BASE TIP) TARGETS.csv [--budget-ms MS] "
                             "[--seed S] [--tol T] [--reps R] [--position] [--times FILE] "
                             "[--check ANSWERS.csv] [--all K [--answers FILE] [--distinct DEG]]\n");
        return 2;
    }
    KDL::epsilon = 1e-15;
    if (o.check != nullptr)
        return check_answers(arm, o, goals);
    Eigen::Matrix<double, 6, 1> L;
    if (o.position)
        L << 1, 1, 1, 0, 0, 0;
    else
        L << 1, 1, 1, 1, 1, 1;
    kdl_lma lma(arm.chain, L);
    KDL::ChainFkSolverPos_recursive fk(arm.chain);
    if (o.all > 0)
        return run_all(arm, o, lma.capped(kdl_lma::kMaxIter), fk, goals);
    std::vector<kdl_outcome> best(goals.size());
    for (size_t k = 0; k < goals.size(); k++)
        best[k] = solve_one(arm, o, lma, fk, goals[k], k);
    std::vector<double> us, passes;
    int ok = 0;
    FILE *tf = o.times != nullptr ? std::fopen(o.times, "w") : nullptr;
    for (size_t k = 0; k < best.size(); k++) {
        us.push_back(best[k].s * 1e6);
        passes.push_back(static_cast<double>(best[k].passes));
        ok += best[k].ok;
        if (tf != nullptr)
            std::fprintf(tf, "%zu,%.3f,%ld,%d\n", k + 1, best[k].s * 1e6, best[k].passes, best[k].ok ? 1 : 0);
    }
    if (tf != nullptr)
        std::fclose(tf);
    kdl_stats st = kdl_summarize(us), sp = kdl_summarize(passes);
    std::printf("kdl_lma_restarts_%s,%zu,%.1f%%,%.1f,%.1f,%.1f,%.1f,%.1f,%.1f,%.1f,%.1f\n",
                o.position ? "3d" : "6d", us.size(), 100.0 * ok / static_cast<double>(us.size()),
                st.median, st.mean, st.p99, st.max, sp.median, sp.mean, sp.p99, sp.max);
    return 0;
}
