// kdl_restarts.hpp - the restarts of the KDL peers (kdl_pose.cpp, kdl_keepout.cpp): Orocos KDL's
// LMA from uniform random starts within the joint limits until an answer is accepted or the
// budget is spent, the way KDL users run it, and the exact errors both peers judge answers by.
//
// The budget holds: a restart the time left cannot hold whole runs capped at the LMA iterations
// that fit (LMA's first k iterations do not depend on its cap, so a capped run is the whole run
// cut short), at the pace of the restarts run so far (the first restart of a run has no pace
// yet and runs whole), and one that runs past the budget all the same is cut after the fact
// (kdl_restarts below).  A restart within the budget runs exactly as it did before the cap
// existed, so targets solved within the budget cost what they did.
#ifndef SWARMIK_KDL_RESTARTS_HPP
#define SWARMIK_KDL_RESTARTS_HPP

#include <kdl/chain.hpp>
#include <kdl/chainiksolverpos_lma.hpp>
#include <kdl/frames.hpp>
#include <kdl/jntarray.hpp>
#include <chrono>
#include <cmath>
#include <map>
#include <memory>
#include <random>

// The exact errors of b against a: the position by the square root of the components, the angle
// by atan2 of the skew part and the trace of R_a^T R_b (not KDL's diff, blind below
// KDL::epsilon).
static inline void kdl_errors(const KDL::Frame &a, const KDL::Frame &b, double &pos, double &rot)
{
    KDL::Vector d = a.p - b.p;
    pos = std::sqrt(d.x() * d.x() + d.y() * d.y() + d.z() * d.z());
    KDL::Rotation e = a.M.Inverse() * b.M;
    double vx = e(2, 1) - e(1, 2), vy = e(0, 2) - e(2, 0), vz = e(1, 0) - e(0, 1);
    rot = std::atan2(0.5 * std::sqrt(vx * vx + vy * vy + vz * vz), 0.5 * (e(0, 0) + e(1, 1) + e(2, 2) - 1));
}

// Revolute joints wrapped to (-pi, pi]; true when every joint is then within its limits.  Arm has
// per joint lo, hi and revolute.
template <class Arm>
bool kdl_wrap_within_limits(const Arm &arm, KDL::JntArray &q)
{
    const double two_pi = 6.283185307179586;
    for (unsigned i = 0; i < q.rows(); i++) {
        if (arm.revolute[i])
            q(i) = std::remainder(q(i), two_pi);
        if (q(i) < arm.lo[i] || q(i) > arm.hi[i])
            return false;
    }
    return true;
}

// ChainIkSolverPos_LMA with the peers' settings (task weights L, eps 1e-15, eps_joints 1e-15) at
// 500 iterations, and capped at fewer, each made when first asked for.  Passes: LMA computes
// the pose and the Jacobian once per iteration, so a run costs its iterations + 1.
class kdl_lma {
public:
    static const int kMaxIter = 500;
    kdl_lma(const KDL::Chain &chain, const Eigen::Matrix<double, 6, 1> &L) : chain_(chain), L_(L) {}
    KDL::ChainIkSolverPos_LMA &capped(int iters)
    {
        std::unique_ptr<KDL::ChainIkSolverPos_LMA> &s = solvers_[iters];
        if (!s)
            s.reset(new KDL::ChainIkSolverPos_LMA(chain_, L_, 1e-15, iters, 1e-15));
        return *s;
    }
    // The iterations that fit in left seconds at the pace so far (with a margin for the
    // spread of one pass's time), at most kMaxIter; 0 when not even one fits.
    int iters_within(double left) const
    {
        if (passes_ == 0)
            return kMaxIter;
        double k = left / (kMargin * time_ / static_cast<double>(passes_)) - 1;
        return k >= kMaxIter ? kMaxIter : k < 1 ? 0 : static_cast<int>(k);
    }
    void learn(double seconds, long passes)
    {
        time_ += seconds;
        passes_ += passes;
    }

private:
    static constexpr double kMargin = 1.25;
    KDL::Chain chain_;
    Eigen::Matrix<double, 6, 1> L_;
    std::map<int, std::unique_ptr<KDL::ChainIkSolverPos_LMA>> solvers_;
    double time_ = 0;
    long passes_ = 0;
};

struct kdl_outcome {
    double s;     // the time spent: the sum of the restarts' least times
    long passes;  // FK passes over all restarts
    bool ok;      // a restart's answer was accepted
};

// One restart from q0 by ik, reps times: its least time (s), accept's verdict.
template <class Accept>
double kdl_restart_least(KDL::ChainIkSolverPos_LMA &ik, const KDL::JntArray &q0, const KDL::Frame &goal,
                         KDL::JntArray &q, int reps, bool timed_accept, Accept &accept, bool &ok)
{
    double least = 0;
    for (int rep = 0; rep < reps; rep++) {
        auto t0 = std::chrono::steady_clock::now();
        ik.CartToJnt(q0, goal, q);
        if (timed_accept)
            ok = accept(q);
        double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        least = rep == 0 || t < least ? t : least;
    }
    if (!timed_accept)
        ok = accept(q);
    return least;
}

// One target: restarts from uniform random starts (from rng) within the limits until accept(q)
// takes an answer (q as LMA left it; accept may wrap it) or budget seconds are spent.  Each
// restart runs reps times from its start (the same iterations, the same answer) and counts its
// least time, so that other load preempting a run neither cuts the restarts short nor
// lengthens the time; timed_accept counts accept's time in the restart's (and runs it every
// repeat).  A restart that still runs past the budget (its iterations slower than the pace: LMA
// wandering to huge joint values, where sin and cos are slow) is run again from its start, cut
// at the iterations that fit at its own pace: what a watchdog stopping it at the budget would
// have left (the same first iterations), and that run is the one counted.
template <class Arm, class Accept>
kdl_outcome kdl_restarts(const Arm &arm, kdl_lma &lma, const KDL::Frame &goal, std::mt19937_64 &rng,
                         double budget, int reps, bool timed_accept, Accept accept)
{
    const unsigned n = arm.chain.getNrOfJoints();
    kdl_outcome r{0, 0, false};
    KDL::JntArray q0(n), q(n);
    while (!r.ok && r.s < budget) {
        int iters = lma.iters_within(budget - r.s);
        if (iters == 0)
            break;
        for (unsigned j = 0; j < n; j++)
            q0(j) = std::uniform_real_distribution<double>(arm.lo[j], arm.hi[j])(rng);
        bool ok = false;
        double least = 0;
        long passes = 0;
        for (int cut = 0; cut < 4; cut++) {
            KDL::ChainIkSolverPos_LMA &ik = lma.capped(iters);
            least = kdl_restart_least(ik, q0, goal, q, reps, timed_accept, accept, ok);
            passes = ik.lastNrOfIter + 1;
            if (r.s + least <= budget || iters == 1)
                break;
            double fit = (budget - r.s) / (least / static_cast<double>(passes)) - 1;
            iters = fit >= iters ? iters - 1 : fit < 1 ? 1 : static_cast<int>(fit);
        }
        lma.learn(least, passes);
        r.passes += passes;
        r.s += least;
        r.ok = ok;
    }
    return r;
}

#endif
