// kdl_check.cpp - an outside check of swarmik's URDF chains: Orocos KDL's FK.
//
//   kdl_check URDF BASE TIP JOINTS.csv POSES.csv [TOL_M TOL_RAD]
//
// JOINTS.csv has columns id and q1..qN (as `swarmik sample` writes them:
// degrees, metres for a prismatic joint); POSES.csv is what
// `swarmik fk --pose` made of it: id,x,y,z,qx,qy,qz,qw.  The URDF is read by
// kdl_parser (urdfdom) into a KDL::Tree, the chain BASE -> TIP taken from it
// and every row's pose computed by ChainFkSolverPos_recursive, then compared
// with swarmik's: the position difference |p - p_kdl| (m) and the rotation
// angle between the two orientations (rad), both computed exactly (no
// KDL::Norm, which is 0 below KDL::epsilon).  Prints one line with the count
// and the worst of both; exits 1 when a row differs by more than TOL_M or
// TOL_RAD (default 1e-12 each), when the row counts or ids differ, or the
// chain's joint count is not the files'.
#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/frames.hpp>
#include <kdl/tree.hpp>
#include <kdl_parser/kdl_parser.hpp>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

std::vector<std::string> split(const std::string &line)
{
    std::vector<std::string> out;
    std::stringstream ss(line);
    std::string f;
    while (std::getline(ss, f, ','))
        out.push_back(f);
    return out;
}

// A CSV file as rows of named columns; false when it cannot be read.
bool read_csv(const char *path, std::vector<std::string> &names,
              std::vector<std::vector<std::string>> &rows)
{
    std::ifstream in(path);
    std::string line;
    if (!in || !std::getline(in, line))
        return false;
    names = split(line);
    while (std::getline(in, line))
        if (!line.empty())
            rows.push_back(split(line));
    return true;
}

int column(const std::vector<std::string> &names, const std::string &name)
{
    for (size_t i = 0; i < names.size(); i++)
        if (names[i] == name)
            return static_cast<int>(i);
    return -1;
}

}  // namespace

int main(int argc, char **argv)
{
    if (argc != 6 && argc != 8) {
        std::fprintf(stderr, "usage: kdl_check URDF BASE TIP JOINTS.csv POSES.csv [TOL_M TOL_RAD]\n");
        return 2;
    }
    double tol_m = argc == 8 ? std::atof(argv[6]) : 1e-12;
    double tol_rad = argc == 8 ? std::atof(argv[7]) : 1e-12;
    KDL::epsilon = 1e-15;  // see the brief: KDL's own tests are blind below 1e-6 otherwise
    KDL::Tree tree;
    if (!kdl_parser::treeFromFile(argv[1], tree)) {
        std::fprintf(stderr, "kdl_check: kdl_parser could not read %s\n", argv[1]);
        return 1;
    }
    KDL::Chain chain;
    if (!tree.getChain(argv[2], argv[3], chain)) {
        std::fprintf(stderr, "kdl_check: no chain %s -> %s in %s\n", argv[2], argv[3], argv[1]);
        return 1;
    }
    const unsigned n = chain.getNrOfJoints();
    std::vector<bool> prismatic;
    for (unsigned s = 0; s < chain.getNrOfSegments(); s++) {
        const KDL::Joint &j = chain.getSegment(s).getJoint();
        if (j.getType() != KDL::Joint::None)
            prismatic.push_back(j.getType() == KDL::Joint::TransAxis || j.getType() == KDL::Joint::TransX ||
                                j.getType() == KDL::Joint::TransY || j.getType() == KDL::Joint::TransZ);
    }
    std::vector<std::string> qn, pn;
    std::vector<std::vector<std::string>> qrows, prows;
    if (!read_csv(argv[4], qn, qrows) || !read_csv(argv[5], pn, prows)) {
        std::fprintf(stderr, "kdl_check: cannot read %s or %s\n", argv[4], argv[5]);
        return 1;
    }
    if (qrows.size() != prows.size() || qrows.empty()) {
        std::fprintf(stderr, "kdl_check: %zu joint rows but %zu pose rows\n", qrows.size(), prows.size());
        return 1;
    }
    std::vector<int> qc(n);
    for (unsigned k = 0; k < n; k++)
        qc[k] = column(qn, "q" + std::to_string(k + 1));
    if (column(qn, "q" + std::to_string(n + 1)) >= 0 || (n > 0 && qc[n - 1] < 0)) {
        std::fprintf(stderr, "kdl_check: KDL's chain has %u joints, %s has other q columns\n", n, argv[4]);
        return 1;
    }
    const char *pose_names[] = {"x", "y", "z", "qx", "qy", "qz", "qw"};
    int pc[7];
    for (int k = 0; k < 7; k++)
        if ((pc[k] = column(pn, pose_names[k])) < 0) {
            std::fprintf(stderr, "kdl_check: %s has no column %s\n", argv[5], pose_names[k]);
            return 1;
        }
    int qid = column(qn, "id"), pid = column(pn, "id");
    KDL::ChainFkSolverPos_recursive fk(chain);
    double worst_m = 0, worst_rad = 0;
    long bad = 0;
    for (size_t r = 0; r < qrows.size(); r++) {
        if (qid >= 0 && pid >= 0 && qrows[r][qid] != prows[r][pid]) {
            std::fprintf(stderr, "kdl_check: row %zu: id %s vs %s\n", r + 1, qrows[r][qid].c_str(),
                         prows[r][pid].c_str());
            return 1;
        }
        KDL::JntArray q(n);
        for (unsigned k = 0; k < n; k++) {
            double v = std::strtod(qrows[r][qc[k]].c_str(), nullptr);
            q(k) = prismatic[k] ? v : v * (3.14159265358979323846 / 180.0);
        }
        KDL::Frame f;
        if (fk.JntToCart(q, f) < 0) {
            std::fprintf(stderr, "kdl_check: KDL's FK failed on row %zu\n", r + 1);
            return 1;
        }
        double v[7];
        for (int k = 0; k < 7; k++)
            v[k] = std::strtod(prows[r][pc[k]].c_str(), nullptr);
        double dx = v[0] - f.p.x(), dy = v[1] - f.p.y(), dz = v[2] - f.p.z();
        double dm = std::sqrt(dx * dx + dy * dy + dz * dz);
        // The angle between the rotations: of q_kdl^-1 q (both unit), 2 atan2(|vec|, |w|).
        double kx, ky, kz, kw;
        f.M.GetQuaternion(kx, ky, kz, kw);
        double x = v[3], y = v[4], z = v[5], w = v[6];
        double rw = kw * w + kx * x + ky * y + kz * z;
        double rx = kw * x - kx * w - ky * z + kz * y;
        double ry = kw * y + kx * z - ky * w - kz * x;
        double rz = kw * z - kx * y + ky * x - kz * w;
        double drad = 2 * std::atan2(std::sqrt(rx * rx + ry * ry + rz * rz), std::fabs(rw));
        double qlen = std::sqrt(x * x + y * y + z * z + w * w);
        if (!(dm <= tol_m) || !(drad <= tol_rad) || !(std::fabs(qlen - 1) <= 1e-12) || !(w >= 0)) {
            if (bad < 5)
                std::fprintf(stderr, "kdl_check: row %zu: %.3g m, %.3g rad off KDL (|q| %.17g, qw %.3g)\n",
                             r + 1, dm, drad, qlen, w);
            bad++;
        }
        if (dm > worst_m)
            worst_m = dm;
        if (drad > worst_rad)
            worst_rad = drad;
    }
    std::printf("%zu joint vectors, %u joints: worst %.3g m, %.3g rad against KDL%s\n", qrows.size(), n,
                worst_m, worst_rad, bad ? " -- ABOVE TOLERANCE" : "");
    return bad ? 1 : 0;
}
