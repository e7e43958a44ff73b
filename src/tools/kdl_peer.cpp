// kdl_peer.cpp - the peer benchmark: the same arm and targets in Orocos KDL.
//
//   kdl_peer TARGETS.csv [--reps N] [--seed S] [--max-attempts N]
//
// Builds the paper's 7-DOF arm (Table 1, standard DH: Frame::DH(a, alpha,
// d, theta) after a RotZ joint) and prints KDL's FK of the manual pose
// 45,0,45,0,45,0,0 deg, to be read beside swarmik's (-0.247487, 1.009619,
// 0.5): the same arm.  Then, for every target of the
// file bench wrote (id,x,y,z), it runs ChainIkSolverPos_LMA with
// position-only weights L = (1,1,1,0,0,0) from uniform random starts within
// the joint limits, restarting until the position error (by KDL's own FK)
// is <= 1e-9 m with every joint, wrapped to (-pi, pi], within its limits,
// or --max-attempts (200, as swarmik's hybrid) is spent.  Prints the same ik
// columns as bench.  A benchmark, not a test; not a dependency of swarmik.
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
#include <random>
#include <string>
#include <vector>

namespace {

const double kPi = 3.14159265358979323846;
const double kDeg = kPi / 180.0;

struct Dh {
    double a, alpha, d, offset, qmin, qmax;
};

// Dereli & Koker 2019, Table 1 (as src/lib/robot.c).
const Dh kTable[7] = {
    {0.0, -90 * kDeg, 0.5, 0, -180 * kDeg, 180 * kDeg},
    {0.2, 90 * kDeg, 0.0, 0, -90 * kDeg, 30 * kDeg},
    {0.25, -90 * kDeg, 0.0, 0, -90 * kDeg, 120 * kDeg},
    {0.3, 90 * kDeg, 0.0, 0, -90 * kDeg, 90 * kDeg},
    {0.2, -90 * kDeg, 0.0, 0, -90 * kDeg, 90 * kDeg},
    {0.2, 0 * kDeg, 0.0, 0, -90 * kDeg, 90 * kDeg},
    {0.1, 0 * kDeg, 0.05, 0, -30 * kDeg, 90 * kDeg},
};

double now_s() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double percentile(const std::vector<double> &sorted, double p) {
    long n = (long)sorted.size(), k = (long)std::ceil(p / 100.0 * n) - 1;
    return sorted[k < 0 ? 0 : (k >= n ? n - 1 : k)];
}

struct Target {
    double x, y, z;
};

bool read_targets(const char *path, std::vector<Target> &out) {
    FILE *fp = std::fopen(path, "r");
    char line[512];
    if (!fp) {
        std::perror(path);
        return false;
    }
    while (std::fgets(line, sizeof line, fp)) {
        long id;
        Target t;
        if (std::sscanf(line, "%ld,%lf,%lf,%lf", &id, &t.x, &t.y, &t.z) == 4)
            out.push_back(t);
    }
    std::fclose(fp);
    return !out.empty();
}

struct Peer {
    KDL::Chain chain;
    Eigen::Matrix<double, 6, 1> L;
    KDL::ChainIkSolverPos_LMA *ik;
    KDL::ChainFkSolverPos_recursive *fk;
    std::mt19937_64 rng;
    long max_attempts;

    Peer(unsigned long seed, long attempts) : rng(seed), max_attempts(attempts) {
        for (const Dh &j : kTable)
            chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::RotZ),
                                          KDL::Frame::DH(j.a, j.alpha, j.d, j.offset)));
        L << 1, 1, 1, 0, 0, 0;
        ik = new KDL::ChainIkSolverPos_LMA(chain, L, 1e-9, 500, 1e-15);
        fk = new KDL::ChainFkSolverPos_recursive(chain);
    }
    ~Peer() {
        delete ik;
        delete fk;
    }

    double error(const KDL::JntArray &q, const KDL::Vector &goal) {
        KDL::Frame f;
        fk->JntToCart(q, f);
        return (f.p - goal).Norm();
    }

    // Revolute joints are periodic: wrap to (-pi, pi] and check the limits.
    bool wrap_within_limits(KDL::JntArray &q) {
        bool ok = true;
        for (unsigned i = 0; i < 7; i++) {
            double v = std::atan2(std::sin(q(i)), std::cos(q(i)));
            q(i) = v;
            ok = ok && v >= kTable[i].qmin && v <= kTable[i].qmax;
        }
        return ok;
    }

    // One target: restarts until 1e-9 m within limits; returns the best error, *inlim.
    double solve(const Target &t, long *attempts, bool *inlim) {
        KDL::Frame goal(KDL::Rotation::Identity(), KDL::Vector(t.x, t.y, t.z));
        KDL::JntArray q0(7), q(7);
        double best = HUGE_VAL;
        *inlim = false;
        for (long a = 1; a <= max_attempts; a++) {
            for (unsigned i = 0; i < 7; i++)
                q0(i) = std::uniform_real_distribution<double>(kTable[i].qmin, kTable[i].qmax)(rng);
            ik->CartToJnt(q0, goal, q);
            bool in = wrap_within_limits(q);
            double e = error(q, goal.p);
            *attempts = a;
            if (in && e < best) {
                best = e;
                *inlim = true;
            }
            if (in && e <= 1e-9)
                break;
        }
        return best;
    }
};

long arg_long(const char *s, long lo, long hi, const char *what) {
    char *end;
    long v = std::strtol(s, &end, 10);
    if (*s == '\0' || *end != '\0' || v < lo || v > hi) {
        std::fprintf(stderr, "kdl_peer: %s must be an integer in %ld..%ld\n", what, lo, hi);
        std::exit(2);
    }
    return v;
}

}  // namespace

int main(int argc, char **argv) {
    const char *path = nullptr;
    long reps = 5, seed = 1, attempts = 200;
    for (int i = 1; i < argc; i++) {
        if (!std::strcmp(argv[i], "--reps") && i + 1 < argc)
            reps = arg_long(argv[++i], 1, 101, "--reps");
        else if (!std::strcmp(argv[i], "--seed") && i + 1 < argc)
            seed = arg_long(argv[++i], 0, 2147483647L, "--seed");
        else if (!std::strcmp(argv[i], "--max-attempts") && i + 1 < argc)
            attempts = arg_long(argv[++i], 1, 1000000, "--max-attempts");
        else if (!path && argv[i][0] != '-')
            path = argv[i];
        else {
            std::fprintf(stderr, "usage: kdl_peer TARGETS.csv [--reps N] [--seed S] [--max-attempts N]\n");
            return 2;
        }
    }
    std::vector<Target> targets;
    if (!path || !read_targets(path, targets)) {
        std::fprintf(stderr, "kdl_peer: no targets (give the file bench --targets-out wrote)\n");
        return 2;
    }
    Peer peer((unsigned long)seed, attempts);
    {
        KDL::JntArray q(7);
        KDL::Frame f;
        const double deg[7] = {45, 0, 45, 0, 45, 0, 0};
        for (unsigned i = 0; i < 7; i++)
            q(i) = deg[i] * kDeg;
        peer.fk->JntToCart(q, f);
        std::printf("kdl_fk_manual_pose,%.9f,%.9f,%.9f\n", f.p.x(), f.p.y(), f.p.z());
    }
    size_t n = targets.size();
    std::vector<double> us(n), scratch((size_t)reps);
    int ok6 = 0, ok9 = 0, inl = 0;
    long total_attempts = 0, worst = 0;
    for (size_t k = 0; k < n; k++) {
        double err = HUGE_VAL;
        bool in = false;
        long att = 0;
        for (long r = 0; r < reps; r++) {
            // The same random starts each repetition, so every repetition does the same work.
            peer.rng.seed((unsigned long)seed * 1000003UL + k);
            double t = now_s();
            err = peer.solve(targets[k], &att, &in);
            scratch[(size_t)r] = (now_s() - t) * 1e6;
        }
        us[k] = median(scratch);
        ok6 += in && err <= 1e-6;
        ok9 += in && err <= 1e-9;
        inl += in;
        total_attempts += att;
        worst = std::max(worst, att);
    }
    double mean = 0;
    for (double v : us)
        mean += v;
    mean /= (double)n;
    std::sort(us.begin(), us.end());
    std::printf("kdl_lma_restarts,%zu,%.1f%%,%.1f%%,%.1f%%,%.2f,%.2f,%.2f\n", n, 100.0 * ok6 / n,
                100.0 * ok9 / n, 100.0 * inl / n, percentile(us, 50), mean, percentile(us, 99));
    std::printf("kdl_attempts_mean,%.2f\nkdl_attempts_max,%ld\n", (double)total_attempts / n, worst);
    return 0;
}
