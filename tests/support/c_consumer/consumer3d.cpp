// A C++ user of the installed library's 3-D model through flexjac.hpp (flexjac::threed;
// tests/runtime/test_cpp_interface.py).  Reads the lines consumer3d.c reads
//   x_w y_w z_w qx_w qy_w qz_w qw_w x_t y_t z_t qx_t qy_t qz_t qw_t L tol
// and prints what it prints (the path code, J[9] and W[9] row-major, world frame, %.17g), then
// "version MAJOR.MINOR.PATCH" and "checks N failed": the fast J path, the batch call, the
// estimate's fields and, built with Eigen (include <Eigen/Core> first: FLEXJAC_TEST_EIGEN), the
// Eigen overloads all give the std::array call's numbers, bit for bit.
#ifdef FLEXJAC_TEST_EIGEN
#include <Eigen/Core>
#endif
#include <cmath>
#include <cstdio>
#include <vector>

#include "flexjac.hpp"

namespace ft = flexjac::threed;

static int failed = 0;

static void same(double a, double b, const char *what) {
    if (!(a == b || (std::isnan(a) && std::isnan(b)))) {
        ++failed;
        std::printf("# mismatch %s: %.17g %.17g\n", what, a, b);
    }
}

int main() {
    std::vector<ft::Pose> wrists, tips;
    std::vector<ft::Result> results;
    ft::Pose w{}, t{};
    double L = 0.0, tol = 0.0;
    while (std::scanf("%lf %lf %lf %lf %lf %lf %lf %lf %lf %lf %lf %lf %lf %lf %lf %lf", &w[0], &w[1],
                      &w[2], &w[3], &w[4], &w[5], &w[6], &t[0], &t[1], &t[2], &t[3], &t[4], &t[5],
                      &t[6], &L, &tol) == 16) {
        ft::Result r = ft::flexion_jacobian(w, t, L, std::nullopt, std::nullopt, tol);
        std::printf("%d", r.status);
        for (double v : r.J) std::printf(" %.17g", v);
        for (double v : r.W) std::printf(" %.17g", v);
        std::printf("\n");
        ft::Jacobian fast = ft::jacobian(w, t, L, tol);
        if (fast.status != r.status) ++failed;
        for (int k = 0; k < 9; ++k)  // the fast path agrees to rounding, not bit for bit
            if (r.ok() && !(std::fabs(fast.J[k] - r.J[k]) <= 1e-12)) ++failed;
        ft::Estimate e = r.estimate();
        same(e.port_arc_length, r.raw_estimate[FLEXJAC_THREED_EST_PORT_ARC_LENGTH], "a");
        same(e.port_position[2], r.raw_estimate[FLEXJAC_THREED_EST_PORT_Z], "port z");
        same(e.in_plane_normal[0], r.raw_estimate[FLEXJAC_THREED_EST_IN_PLANE_NORMAL_X], "n x");
#ifdef EIGEN_WORLD_VERSION
        ft::EigenPose we, te;
        for (int k = 0; k < 7; ++k) we(k) = w[k], te(k) = t[k];
        ft::EigenResult er = ft::flexion_jacobian(we, te, L, std::nullopt, std::nullopt, tol);
        if (er.status != r.status) ++failed;
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) {
                same(er.J(i, j), r.J[3 * i + j], "eigen J");
                same(er.W(i, j), r.W[3 * i + j], "eigen W");
            }
        same(er.estimate.port_force_over_ei, e.port_force_over_ei, "eigen F");
        int code = 99;
        Eigen::Matrix3d Jf = ft::jacobian(we, te, L, &code, tol);
        if (code != fast.status) ++failed;
        for (int k = 0; k < 9; ++k) same(Jf(k / 3, k % 3), fast.J[k], "eigen fast J");
#endif
        wrists.push_back(w);
        tips.push_back(t);
        results.push_back(r);
    }
    if (!wrists.empty()) {  // the batch call gives every row's single-call numbers
        std::vector<ft::Result> batch = ft::flexion_jacobian(wrists, tips, L, {}, std::nullopt, tol);
        for (std::size_t i = 0; i < batch.size(); ++i) {
            if (batch[i].status != results[i].status) ++failed;
            for (int k = 0; k < 9; ++k) same(batch[i].J[k], results[i].J[k], "batch J");
        }
    }
    // bad input is a status, not a crash
    ft::Result bad = ft::flexion_jacobian(w, t, 0.0);
    std::printf("bad %d %s\n", bad.status, bad.reason());
    if (bad.refused() != true || static_cast<ft::Refusal>(bad.status) != ft::Refusal::BadLength) ++failed;
    std::printf("version %d.%d.%d %s\n", FLEXJAC_VERSION_MAJOR, FLEXJAC_VERSION_MINOR, FLEXJAC_VERSION_PATCH,
                FLEXJAC_VERSION_STRING);
    if (ft::version_major != flexjac::version_major) ++failed;
#ifdef EIGEN_WORLD_VERSION
    std::printf("eigen %d.%d.%d\n", EIGEN_WORLD_VERSION, EIGEN_MAJOR_VERSION, EIGEN_MINOR_VERSION);
#endif
    std::printf("checks %d failed\n", failed);
    return failed != 0;
}
