// tests/fcl/clearance.cpp - `swarmik fk --clearance` against FCL, the collision library
// MoveIt uses (tests/fcl/run.sh runs it on random joint vectors of the iiwa 14 in a cell).
//
//   clearance SPHERES OBSTACLES FK
//
// SPHERES: `swarmik robot --spheres` (frame,x,y,z,r rows in each frame, ignore,A,B rows);
// OBSTACLES: an --obstacles file (sphere, capsule and box rows); FK: the output of
// `fk --frames --pose --clearance` (id,frame,x,y,z,qx,qy,qz,qw,clearance_m) for the same
// model.  For every joint vector it places each sphere by its frame's printed pose, builds
// the pairs the clearance is defined over (every sphere against every obstacle; spheres of
// frames two or more apart that are not ignored) as FCL objects, and requires: when FCL finds
// no pair in contact, clearance_m equal to the least of FCL's distances within 1e-9 m;
// when it finds one, clearance_m negative.  Prints one summary line; exit 1 on any
// disagreement (or no vector of either kind).
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <utility>
#include <vector>
#include <fcl/fcl.h>

namespace {

struct Sphere {
    int frame;
    double c[3], r;
};

struct Vector {
    std::map<int, fcl::Transform3d> frame;
    double clearance = 0;
};

std::vector<std::string> split(const std::string &line)
{
    std::vector<std::string> f;
    std::string cur;
    for (char ch : line) {
        if (ch == ',') {
            f.push_back(cur);
            cur.clear();
        } else if (ch != '\r' && ch != ' ') {
            cur += ch;
        }
    }
    f.push_back(cur);
    return f;
}

bool lines(const char *path, std::vector<std::vector<std::string>> &rows)
{
    FILE *fp = std::fopen(path, "r");
    char buf[4096];
    if (fp == nullptr)
        return false;
    while (std::fgets(buf, sizeof buf, fp) != nullptr) {
        std::string s(buf);
        while (!s.empty() && (s.back() == '\n' || s.back() == '\r'))
            s.pop_back();
        if (s.empty() || s[0] == '#')
            continue;
        rows.push_back(split(s));
    }
    std::fclose(fp);
    return true;
}

double num(const std::string &s) { return std::strtod(s.c_str(), nullptr); }

std::shared_ptr<fcl::CollisionObjectd> obstacle(const std::vector<std::string> &f)
{
    fcl::Transform3d tf = fcl::Transform3d::Identity();
    std::shared_ptr<fcl::CollisionGeometryd> g;
    if (f[0] == "sphere" && f.size() == 5) {
        g = std::make_shared<fcl::Sphered>(num(f[4]));
        tf.translation() = fcl::Vector3d(num(f[1]), num(f[2]), num(f[3]));
    } else if (f[0] == "capsule" && f.size() == 8) {
        fcl::Vector3d a(num(f[1]), num(f[2]), num(f[3])), b(num(f[4]), num(f[5]), num(f[6]));
        g = std::make_shared<fcl::Capsuled>(num(f[7]), (b - a).norm());
        tf.linear() = fcl::Quaterniond::FromTwoVectors(fcl::Vector3d::UnitZ(), b - a).toRotationMatrix();
        tf.translation() = (a + b) / 2;
    } else if (f[0] == "box" && f.size() == 11) {
        g = std::make_shared<fcl::Boxd>(2 * num(f[4]), 2 * num(f[5]), 2 * num(f[6]));
        tf.linear() = fcl::Quaterniond(num(f[10]), num(f[7]), num(f[8]), num(f[9])).normalized().toRotationMatrix();
        tf.translation() = fcl::Vector3d(num(f[1]), num(f[2]), num(f[3]));
    } else {
        return nullptr;
    }
    return std::make_shared<fcl::CollisionObjectd>(g, tf);
}

// FCL's verdict on one pair: in contact, or apart by *d.
bool contact(fcl::CollisionObjectd &a, fcl::CollisionObjectd &b, double *d)
{
    fcl::CollisionRequestd creq;
    fcl::CollisionResultd cres;
    fcl::collide(&a, &b, creq, cres);
    if (cres.isCollision())
        return true;
    fcl::DistanceRequestd req;
    req.gjk_solver_type = fcl::GST_INDEP;
    req.distance_tolerance = 1e-12;
    fcl::DistanceResultd res;
    fcl::distance(&a, &b, req, res);
    *d = res.min_distance;
    return false;
}

}  // namespace

int main(int argc, char **argv)
{
    if (argc != 4) {
        std::fprintf(stderr, "usage: clearance SPHERES OBSTACLES FK\n");
        return 2;
    }
    std::vector<std::vector<std::string>> srows, orows, frows;
    if (!lines(argv[1], srows) || !lines(argv[2], orows) || !lines(argv[3], frows)) {
        std::fprintf(stderr, "clearance: cannot read the inputs\n");
        return 2;
    }
    std::vector<Sphere> spheres;
    std::set<std::pair<int, int>> ignored;
    for (const auto &f : srows) {
        if (f[0] == "ignore" && f.size() == 3) {
            int a = std::atoi(f[1].c_str()), b = std::atoi(f[2].c_str());
            ignored.insert(std::make_pair(a < b ? a : b, a < b ? b : a));
        } else if (f.size() == 5 && f[0] != "frame") {
            spheres.push_back(Sphere{std::atoi(f[0].c_str()), {num(f[1]), num(f[2]), num(f[3])}, num(f[4])});
        }
    }
    std::vector<std::shared_ptr<fcl::CollisionObjectd>> obstacles;
    for (const auto &f : orows) {
        auto o = obstacle(f);
        if (o == nullptr) {
            std::fprintf(stderr, "clearance: not an obstacle row: %s\n", f[0].c_str());
            return 2;
        }
        obstacles.push_back(o);
    }
    std::map<std::string, Vector> vectors;  // by id
    for (size_t i = 1; i < frows.size(); i++) {
        const auto &f = frows[i];
        if (f.size() != 10)
            continue;
        Vector &v = vectors[f[0]];
        fcl::Transform3d tf = fcl::Transform3d::Identity();
        tf.linear() = fcl::Quaterniond(num(f[8]), num(f[5]), num(f[6]), num(f[7])).toRotationMatrix();
        tf.translation() = fcl::Vector3d(num(f[2]), num(f[3]), num(f[4]));
        v.frame[std::atoi(f[1].c_str())] = tf;
        v.clearance = num(f[9]);
    }
    long clear = 0, touching = 0, bad = 0;
    double worst = 0;
    for (auto &kv : vectors) {
        Vector &v = kv.second;
        std::vector<std::shared_ptr<fcl::CollisionObjectd>> arm;
        for (const auto &s : spheres) {
            fcl::Transform3d ts = fcl::Transform3d::Identity();
            ts.translation() = v.frame[s.frame] * fcl::Vector3d(s.c[0], s.c[1], s.c[2]);
            arm.push_back(std::make_shared<fcl::CollisionObjectd>(std::make_shared<fcl::Sphered>(s.r), ts));
        }
        double least = 1e30, d = 0;
        bool any_contact = false;
        for (size_t i = 0; i < arm.size(); i++) {
            for (auto &o : obstacles) {
                if (contact(*arm[i], *o, &d))
                    any_contact = true;
                else if (d < least)
                    least = d;
            }
            for (size_t j = i + 1; j < arm.size(); j++) {
                int a = spheres[i].frame, b = spheres[j].frame;
                if (std::abs(a - b) < 2 || ignored.count(std::make_pair(a < b ? a : b, a < b ? b : a)))
                    continue;
                if (contact(*arm[i], *arm[j], &d))
                    any_contact = true;
                else if (d < least)
                    least = d;
            }
        }
        if (any_contact) {
            touching++;
            if (!(v.clearance < 1e-6)) {
                if (bad < 5)
                    std::fprintf(stderr, "clearance: id %s: FCL finds a contact, fk --clearance says %.12g\n",
                                 kv.first.c_str(), v.clearance);
                bad++;
            }
            continue;
        }
        clear++;
        double err = std::fabs(least - v.clearance);
        if (err > 1e-9 * (1 + std::fabs(least))) {
            if (bad < 5)
                std::fprintf(stderr, "clearance: id %s: fk --clearance %.12g, FCL %.12g\n", kv.first.c_str(),
                             v.clearance, least);
            bad++;
        }
        if (err > worst)
            worst = err;
    }
    std::printf("fcl clearance: %zu spheres, %zu obstacles; %ld joint vectors clear (worst difference %.2g m), "
                "%ld in contact; %ld disagree\n",
                spheres.size(), obstacles.size(), clear, worst, touching, bad);
    return bad == 0 && clear > 0 && touching > 0 ? 0 : 1;
}
