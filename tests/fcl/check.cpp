// tests/fcl/check.cpp - swarmik's sphere-obstacle distances against FCL, the collision
// library MoveIt uses, as an outside check (tests/fcl/run.sh builds and runs it).
//
// For N random pairs (a seeded generator: the same cases every run) of an arm sphere and
// an obstacle (sphere, capsule or box at a random pose), it compares
// swarmik_obstacle_distance with FCL's distance where the two are apart, and its sign
// with FCL's collide where they overlap.  Prints one summary line; exit 1 on any mismatch.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstdint>
#include <memory>
#include <fcl/fcl.h>
extern "C" {
#include "swarmik.h"
}

namespace {

std::uint64_t state = 0x9E3779B97F4A7C15ull;
double uniform(double lo, double hi)  // splitmix64
{
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    return lo + (hi - lo) * (double)(z >> 11) / 9007199254740992.0;
}

fcl::Quaterniond random_quat(double q[4])
{
    double n = 0;
    for (int k = 0; k < 4; k++) {
        q[k] = uniform(-1, 1);
        n += q[k] * q[k];
    }
    n = std::sqrt(n);
    for (int k = 0; k < 4; k++)
        q[k] /= n;
    return fcl::Quaterniond(q[3], q[0], q[1], q[2]);  // Eigen: w, x, y, z
}

}  // namespace

int main(int argc, char **argv)
{
    long n = argc > 1 ? std::atol(argv[1]) : 3000;
    long apart = 0, overlap = 0, bad = 0;
    double worst = 0;
    for (long i = 0; i < n; i++) {
        int kind = (int)(i % 3);
        swarmik_real p[3], r = (swarmik_real)uniform(0.01, 0.3);
        for (int k = 0; k < 3; k++)
            p[k] = (swarmik_real)uniform(-1, 1);
        swarmik_obstacle o;
        std::shared_ptr<fcl::CollisionGeometryd> geom;
        fcl::Transform3d tf = fcl::Transform3d::Identity();
        if (kind == 0) {
            swarmik_real c[3] = {(swarmik_real)uniform(-1, 1), (swarmik_real)uniform(-1, 1),
                                 (swarmik_real)uniform(-1, 1)};
            swarmik_real rr = (swarmik_real)uniform(0.01, 0.5);
            swarmik_obstacle_sphere(&o, c, rr);
            geom = std::make_shared<fcl::Sphered>(rr);
            tf.translation() = fcl::Vector3d(c[0], c[1], c[2]);
        } else if (kind == 1) {
            swarmik_real a[3], b[3], rr = (swarmik_real)uniform(0.01, 0.3);
            for (int k = 0; k < 3; k++) {
                a[k] = (swarmik_real)uniform(-1, 1);
                b[k] = (swarmik_real)uniform(-1, 1);
            }
            swarmik_obstacle_capsule(&o, a, b, rr);
            fcl::Vector3d va(a[0], a[1], a[2]), vb(b[0], b[1], b[2]);
            double len = (vb - va).norm();
            geom = std::make_shared<fcl::Capsuled>(rr, len);
            tf.linear() = fcl::Quaterniond::FromTwoVectors(fcl::Vector3d::UnitZ(), vb - va).toRotationMatrix();
            tf.translation() = (va + vb) / 2;
        } else {
            swarmik_real c[3], h[3], q[4];
            double qd[4];
            for (int k = 0; k < 3; k++) {
                c[k] = (swarmik_real)uniform(-1, 1);
                h[k] = (swarmik_real)uniform(0.02, 0.6);
            }
            fcl::Quaterniond fq = random_quat(qd);
            for (int k = 0; k < 4; k++)
                q[k] = (swarmik_real)qd[k];
            swarmik_obstacle_box(&o, c, h, q);
            geom = std::make_shared<fcl::Boxd>(2.0 * h[0], 2.0 * h[1], 2.0 * h[2]);
            tf.linear() = fq.toRotationMatrix();
            tf.translation() = fcl::Vector3d(c[0], c[1], c[2]);
        }
        fcl::Transform3d ts = fcl::Transform3d::Identity();
        ts.translation() = fcl::Vector3d(p[0], p[1], p[2]);
        fcl::CollisionObjectd obj(geom, tf), ball(std::make_shared<fcl::Sphered>(r), ts);
        double ours = (double)swarmik_obstacle_distance(&o, p, r);
        if (std::fabs(ours) < 1e-6)
            continue;  // touching: either answer is right
        if (ours > 0) {
            fcl::DistanceRequestd req;
            req.gjk_solver_type = fcl::GST_INDEP;
            req.distance_tolerance = 1e-12;
            fcl::DistanceResultd res;
            fcl::distance(&obj, &ball, req, res);
            double err = std::fabs(res.min_distance - ours);
            // FCL's GJK is iterative: agreement to 1e-6 m (its own accuracy), not to the bit.
            if (err > 1e-6 * (1 + ours)) {
                if (bad < 5)
                    std::fprintf(stderr, "fcl check: case %ld (kind %d): swarmik %.12g, FCL %.12g\n",
                                 i, kind, ours, res.min_distance);
                bad++;
            }
            if (err > worst)
                worst = err;
            apart++;
        } else {
            fcl::CollisionRequestd req;
            fcl::CollisionResultd res;
            fcl::collide(&obj, &ball, req, res);
            if (!res.isCollision()) {
                if (bad < 5)
                    std::fprintf(stderr, "fcl check: case %ld (kind %d): swarmik %.12g (overlap), FCL apart\n",
                                 i, kind, ours);
                bad++;
            }
            overlap++;
        }
    }
    std::printf("fcl check: %ld pairs apart (worst distance difference %.2g m), %ld overlapping; %ld disagree\n",
                apart, worst, overlap, bad);
    return bad == 0 && apart > 0 && overlap > 0 ? 0 : 1;
}
