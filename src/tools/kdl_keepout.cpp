// kdl_keepout.cpp - keep-out IK the way KDL users do it, and the outside check of swarmik's.
//
//   kdl_keepout URDF BASE TIP SPHERES OBSTACLES TARGETS.csv [--clearance M] [--tol T]
//               [--budget-ms MS] [--seed S] [--reps R] [--check ANSWERS.csv]
//
// The arm: the chain BASE -> TIP of the URDF (kdl_parser, limits from urdfdom).  Its volume:
// SPHERES, rows LINK,x,y,z,r (a sphere in the URDF link's own frame, placed by KDL's FK of
// that link) and ignore,LINK,LINK; OBSTACLES, rows sphere,x,y,z,r / capsule,x1,y1,z1,x2,y2,z2,r
// / box,x,y,z,hx,hy,hz,qx,qy,qz,qw in the base frame (the files of swarmik's --collision
// and --obstacles, link names only).  A link's frame number is the count of moving joints
// up to it (the base link 0); spheres of frames less than 2 apart, or ignored, are not
// checked against each other.  Distances and collisions are FCL's.
//
// Without --check: for every target (id,x,y,z,qx,qy,qz,qw) ChainIkSolverPos_LMA with all
// six task weights from uniform random starts within the limits, each answer within T
// (default 1e-9) m and rad and within the limits then checked by FCL (fcl::collide with
// every sphere grown by the clearance against the obstacles, and by half of it against each
// other), restarting until one is clear or the budget (default 5 ms) is spent (kdl_restarts.hpp:
// each restart, its check included, run R times from its start (--reps, default 1) and its least
// time counted; the budget spent by these times, no restart running past it).  Prints
//   kdl_lma_fcl,targets,ok_pct,median_us,mean_us,p99_us,max_us
// With --check ANSWERS.csv (keepout_bench --out: id,status,clearance_m,...,q1..qN in rad):
// each answer by KDL's FK and FCL's distances:
//   fcl_check,rows,ok_pct,worst_m,worst_rad,worst_clearance_diff_m
// ok_pct the share of rows whose status is ok, within T of their target by KDL, within the
// limits and at least the clearance (less 1e-6 m, FCL's GJK accuracy) from everything by
// FCL; worst_clearance_diff_m the largest |FCL's least distance - clearance_m| over rows
// where both are apart.  A benchmark, not a test; not a dependency of swarmik.
#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolverpos_lma.hpp>
#include <kdl/frames.hpp>
#include <kdl/tree.hpp>
#include <kdl_parser/kdl_parser.hpp>
#include <urdf_parser/urdf_parser.h>
#include <fcl/fcl.h>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <vector>
#include "kdl_restarts.hpp"
#include "kdl_stats.hpp"

namespace {

const double kPi = 3.14159265358979323846;

struct Arm {
    KDL::Chain chain;
    std::vector<double> lo, hi;
    std::vector<bool> revolute;
    std::map<std::string, int> segment;  // link name -> segment index (-1: the base link)
    std::vector<int> frame;              // segment -> frame number
};

bool urdf_arm(const char *path, const char *base, const char *tip, Arm &arm) {
    KDL::Tree tree;
    if (!kdl_parser::treeFromFile(path, tree) || !tree.getChain(base, tip, arm.chain))
        return false;
    urdf::ModelInterfaceSharedPtr model = urdf::parseURDFFile(path);
    if (!model)
        return false;
    arm.segment[base] = -1;
    int moving = 0;
    for (unsigned s = 0; s < arm.chain.getNrOfSegments(); s++) {
        const KDL::Segment &seg = arm.chain.getSegment(s);
        const KDL::Joint &j = seg.getJoint();
        arm.segment[seg.getName()] = static_cast<int>(s);
        if (j.getType() != KDL::Joint::None) {
            urdf::JointConstSharedPtr uj = model->getJoint(j.getName());
            bool continuous = uj->type == urdf::Joint::CONTINUOUS || !uj->limits;
            arm.lo.push_back(continuous ? -kPi : uj->limits->lower);
            arm.hi.push_back(continuous ? kPi : uj->limits->upper);
            arm.revolute.push_back(uj->type != urdf::Joint::PRISMATIC);
            moving++;
        }
        arm.frame.push_back(moving);
    }
    return true;
}

std::vector<std::string> split(const std::string &line) {
    std::vector<std::string> f;
    std::string s = line.substr(0, line.find('#'));
    std::stringstream ss(s);
    for (std::string x; std::getline(ss, x, ',');)
        f.push_back(x);
    return f;
}

struct Sphere {
    int segment, frame;
    KDL::Vector c;
    double r;
};

struct Scene {
    std::vector<Sphere> spheres;
    std::vector<std::pair<int, int>> ignore;  // frame pairs
    std::vector<std::shared_ptr<fcl::CollisionGeometryd>> geom;
    std::vector<fcl::Transform3d> tf;
    double clearance = 0;
};

int frame_of(const Arm &arm, int segment) {
    return segment < 0 ? 0 : arm.frame[static_cast<size_t>(segment)];
}

bool read_spheres(const char *path, const Arm &arm, Scene &sc) {
    std::ifstream in(path);
    std::string line;
    while (std::getline(in, line)) {
        std::vector<std::string> f = split(line);
        if (f.empty() || f[0] == "frame" || f[0].find_first_not_of(" \t\r") == std::string::npos)
            continue;
        if (f[0] == "ignore" && f.size() == 3) {
            if (!arm.segment.count(f[1]) || !arm.segment.count(f[2]))
                return false;
            sc.ignore.emplace_back(frame_of(arm, arm.segment.at(f[1])), frame_of(arm, arm.segment.at(f[2])));
            continue;
        }
        if (f.size() != 5 || !arm.segment.count(f[0]))
            return false;
        int s = arm.segment.at(f[0]);
        sc.spheres.push_back({s, frame_of(arm, s),
                              KDL::Vector(std::atof(f[1].c_str()), std::atof(f[2].c_str()), std::atof(f[3].c_str())),
                              std::atof(f[4].c_str())});
    }
    return !sc.spheres.empty();
}

bool read_obstacles(const char *path, Scene &sc) {
    std::ifstream in(path);
    std::string line;
    while (std::getline(in, line)) {
        std::vector<std::string> f = split(line);
        if (f.empty())
            continue;
        std::vector<double> v;
        for (size_t k = 1; k < f.size(); k++)
            v.push_back(std::atof(f[k].c_str()));
        fcl::Transform3d t = fcl::Transform3d::Identity();
        if (f[0] == "sphere" && v.size() == 4) {
            sc.geom.push_back(std::make_shared<fcl::Sphered>(v[3]));
            t.translation() = fcl::Vector3d(v[0], v[1], v[2]);
        } else if (f[0] == "capsule" && v.size() == 7) {
            fcl::Vector3d a(v[0], v[1], v[2]), b(v[3], v[4], v[5]);
            sc.geom.push_back(std::make_shared<fcl::Capsuled>(v[6], (b - a).norm()));
            t.linear() = fcl::Quaterniond::FromTwoVectors(fcl::Vector3d::UnitZ(), b - a).toRotationMatrix();
            t.translation() = (a + b) / 2;
        } else if (f[0] == "box" && v.size() == 10) {
            sc.geom.push_back(std::make_shared<fcl::Boxd>(2 * v[3], 2 * v[4], 2 * v[5]));
            t.linear() = fcl::Quaterniond(v[9], v[6], v[7], v[8]).normalized().toRotationMatrix();
            t.translation() = fcl::Vector3d(v[0], v[1], v[2]);
        } else {
            return false;
        }
        sc.tf.push_back(t);
    }
    return !sc.geom.empty();
}

bool checked(const Scene &sc, int fa, int fb) {
    if (std::abs(fa - fb) < 2)
        return false;
    for (const auto &p : sc.ignore)
        if ((p.first == fa && p.second == fb) || (p.first == fb && p.second == fa))
            return false;
    return true;
}

// The spheres' centres at q (KDL's FK of each sphere's link).
std::vector<fcl::Vector3d> centres(const Arm &arm, const Scene &sc, KDL::ChainFkSolverPos_recursive &fk,
                                   const KDL::JntArray &q) {
    std::vector<KDL::Frame> seg(arm.chain.getNrOfSegments());
    for (unsigned s = 0; s < seg.size(); s++)
        fk.JntToCart(q, seg[s], static_cast<int>(s) + 1);
    std::vector<fcl::Vector3d> c;
    for (const Sphere &s : sc.spheres) {
        KDL::Vector p = s.segment < 0 ? s.c : seg[static_cast<size_t>(s.segment)] * s.c;
        c.emplace_back(p.x(), p.y(), p.z());
    }
    return c;
}

fcl::Transform3d at(const fcl::Vector3d &p) {
    fcl::Transform3d t = fcl::Transform3d::Identity();
    t.translation() = p;
    return t;
}

// Clear by FCL's collide: every sphere grown by the clearance against the obstacles, by half
// of it against the other spheres it is checked against.
bool fcl_clear(const Arm &arm, const Scene &sc, KDL::ChainFkSolverPos_recursive &fk, const KDL::JntArray &q) {
    std::vector<fcl::Vector3d> c = centres(arm, sc, fk, q);
    fcl::CollisionRequestd req;
    for (size_t i = 0; i < sc.spheres.size(); i++) {
        fcl::CollisionObjectd a(std::make_shared<fcl::Sphered>(sc.spheres[i].r + sc.clearance), at(c[i]));
        for (size_t k = 0; k < sc.geom.size(); k++) {
            fcl::CollisionObjectd o(sc.geom[k], sc.tf[k]);
            fcl::CollisionResultd res;
            if (fcl::collide(&a, &o, req, res) > 0)
                return false;
        }
        fcl::CollisionObjectd ah(std::make_shared<fcl::Sphered>(sc.spheres[i].r + sc.clearance / 2), at(c[i]));
        for (size_t j = i + 1; j < sc.spheres.size(); j++) {
            if (!checked(sc, sc.spheres[i].frame, sc.spheres[j].frame))
                continue;
            fcl::CollisionObjectd b(std::make_shared<fcl::Sphered>(sc.spheres[j].r + sc.clearance / 2), at(c[j]));
            fcl::CollisionResultd res;
            if (fcl::collide(&ah, &b, req, res) > 0)
                return false;
        }
    }
    return true;
}

double fcl_distance(fcl::CollisionObjectd &a, fcl::CollisionObjectd &b) {
    fcl::CollisionRequestd creq;
    fcl::CollisionResultd cres;
    if (fcl::collide(&a, &b, creq, cres) > 0)
        return -1;  // overlapping: only the sign is used
    fcl::DistanceRequestd req;
    req.gjk_solver_type = fcl::GST_INDEP;
    req.distance_tolerance = 1e-12;
    fcl::DistanceResultd res;
    fcl::distance(&a, &b, req, res);
    return res.min_distance;
}

// The least FCL distance of the arm at q.
double fcl_least(const Arm &arm, const Scene &sc, KDL::ChainFkSolverPos_recursive &fk, const KDL::JntArray &q) {
    std::vector<fcl::Vector3d> c = centres(arm, sc, fk, q);
    double least = 1e30;
    for (size_t i = 0; i < sc.spheres.size(); i++) {
        fcl::CollisionObjectd a(std::make_shared<fcl::Sphered>(sc.spheres[i].r), at(c[i]));
        for (size_t k = 0; k < sc.geom.size(); k++) {
            fcl::CollisionObjectd o(sc.geom[k], sc.tf[k]);
            least = std::min(least, fcl_distance(a, o));
        }
        for (size_t j = i + 1; j < sc.spheres.size(); j++)
            if (checked(sc, sc.spheres[i].frame, sc.spheres[j].frame)) {
                fcl::CollisionObjectd b(std::make_shared<fcl::Sphered>(sc.spheres[j].r), at(c[j]));
                least = std::min(least, fcl_distance(a, b));
            }
    }
    return least;
}

bool read_table(const char *path, std::vector<std::string> &names, std::vector<std::vector<std::string>> &rows) {
    std::ifstream in(path);
    std::string line;
    if (!std::getline(in, line))
        return false;
    names = split(line);
    while (std::getline(in, line)) {
        std::vector<std::string> f = split(line);
        if (f.size() == names.size())
            rows.push_back(f);
    }
    return !rows.empty();
}

int column(const std::vector<std::string> &names, const std::string &n) {
    auto it = std::find(names.begin(), names.end(), n);
    return it == names.end() ? -1 : static_cast<int>(it - names.begin());
}

}  // namespace

int main(int argc, char **argv) {
    if (argc < 7) {
        std::fprintf(stderr, "usage: kdl_keepout URDF BASE TIP SPHERES OBSTACLES TARGETS.csv [--clearance M] "
                             "[--tol T] [--budget-ms MS] [--seed S] [--reps R] [--check ANSWERS.csv]\n");
        return 2;
    }
    Arm arm;
    Scene sc;
    double tol = 1e-9, budget = 5e-3;
    unsigned long seed = 1;
    int reps = 1;
    const char *check = nullptr;
    for (int i = 7; i + 1 < argc; i += 2) {
        if (std::strcmp(argv[i], "--clearance") == 0) sc.clearance = std::atof(argv[i + 1]);
        else if (std::strcmp(argv[i], "--tol") == 0) tol = std::atof(argv[i + 1]);
        else if (std::strcmp(argv[i], "--budget-ms") == 0) budget = std::atof(argv[i + 1]) * 1e-3;
        else if (std::strcmp(argv[i], "--seed") == 0) seed = std::strtoul(argv[i + 1], nullptr, 10);
        else if (std::strcmp(argv[i], "--reps") == 0) reps = std::max(1, std::atoi(argv[i + 1]));
        else if (std::strcmp(argv[i], "--check") == 0) check = argv[i + 1];
    }
    if (!urdf_arm(argv[1], argv[2], argv[3], arm) || !read_spheres(argv[4], arm, sc) ||
        !read_obstacles(argv[5], sc)) {
        std::fprintf(stderr, "kdl_keepout: cannot read the chain, %s or %s\n", argv[4], argv[5]);
        return 2;
    }
    std::vector<std::string> tn;
    std::vector<std::vector<std::string>> tr;
    if (!read_table(argv[6], tn, tr))
        return 2;
    std::vector<KDL::Frame> goals;
    int c[7] = {column(tn, "x"), column(tn, "y"), column(tn, "z"), column(tn, "qx"), column(tn, "qy"),
                column(tn, "qz"), column(tn, "qw")};
    for (int k : c)
        if (k < 0)
            return 2;
    for (const auto &r : tr) {
        double v[7];
        for (int k = 0; k < 7; k++)
            v[k] = std::atof(r[static_cast<size_t>(c[k])].c_str());
        goals.emplace_back(KDL::Rotation::Quaternion(v[3], v[4], v[5], v[6]), KDL::Vector(v[0], v[1], v[2]));
    }
    KDL::epsilon = 1e-15;
    KDL::ChainFkSolverPos_recursive fk(arm.chain);
    const unsigned n = arm.chain.getNrOfJoints();
    if (check != nullptr) {
        std::vector<std::string> an;
        std::vector<std::vector<std::string>> ar;
        if (!read_table(check, an, ar))
            return 2;
        int id = column(an, "id"), st = column(an, "status"), cl = column(an, "clearance_m");
        std::vector<int> qc;
        for (unsigned j = 0; j < n; j++)
            qc.push_back(column(an, "q" + std::to_string(j + 1)));
        if (id < 0 || st < 0 || cl < 0 || *std::min_element(qc.begin(), qc.end()) < 0)
            return 2;
        size_t ok = 0;
        double worst_m = 0, worst_rad = 0, worst_c = 0;
        for (const auto &r : ar) {
            size_t k = static_cast<size_t>(std::atol(r[static_cast<size_t>(id)].c_str()));
            if (k < 1 || k > goals.size())
                return 2;
            KDL::JntArray q(n);
            bool within = true;
            for (unsigned j = 0; j < n; j++) {
                q(j) = std::atof(r[static_cast<size_t>(qc[j])].c_str());
                within = within && q(j) >= arm.lo[j] && q(j) <= arm.hi[j];
            }
            KDL::Frame f;
            double pe, re;
            fk.JntToCart(q, f);
            kdl_errors(goals[k - 1], f, pe, re);
            double least = fcl_least(arm, sc, fk, q), ours = std::atof(r[static_cast<size_t>(cl)].c_str());
            bool good = r[static_cast<size_t>(st)] == "ok" && within && pe <= tol && re <= tol &&
                        least >= sc.clearance - 1e-6;
            ok += good;
            if (r[static_cast<size_t>(st)] == "ok") {
                worst_m = std::max(worst_m, pe);
                worst_rad = std::max(worst_rad, re);
            }
            if (least > 0 && ours > 0)
                worst_c = std::max(worst_c, std::fabs(least - ours));
        }
        std::printf("fcl_check,%zu,%.2f,%.3g,%.3g,%.3g\n", ar.size(), 100.0 * static_cast<double>(ok) / static_cast<double>(ar.size()),
                    worst_m, worst_rad, worst_c);
        return 0;
    }
    Eigen::Matrix<double, 6, 1> L;
    L << 1, 1, 1, 1, 1, 1;
    kdl_lma lma(arm.chain, L);
    std::vector<double> us;
    size_t ok = 0;
    for (size_t k = 0; k < goals.size(); k++) {
        std::seed_seq sq{seed, static_cast<unsigned long>(k)};
        std::mt19937_64 rng(sq);
        // the answer's check, FCL's included, is part of each restart's time
        kdl_outcome r = kdl_restarts(arm, lma, goals[k], rng, budget, reps, true, [&](KDL::JntArray &q) {
            if (!kdl_wrap_within_limits(arm, q))
                return false;
            KDL::Frame f;
            double pe, re;
            fk.JntToCart(q, f);
            kdl_errors(goals[k], f, pe, re);
            return pe <= tol && re <= tol && fcl_clear(arm, sc, fk, q);
        });
        us.push_back(r.s * 1e6);
        ok += r.ok;
    }
    kdl_stats s = kdl_summarize(us);
    std::printf("kdl_lma_fcl,%zu,%.2f,%.1f,%.1f,%.1f,%.1f\n", goals.size(),
                100.0 * static_cast<double>(ok) / static_cast<double>(goals.size()), s.median, s.mean, s.p99, s.max);
    return 0;
}
