// GENERATED FILE - do not edit. Generated from derive/ by `make regenerate`.
// Header-only C++17 wrapper of flexjac_threed_api.h (derive/threed/c_api.py): the 3-D model.
// std::array in and out, the path codes as enum class Path, refusals as enum class Refusal;
// flexjac.hpp includes it where it is installed beside it.  Same units, frames and layouts as
// flexjac_threed_api.h: SI, world frame; a pose is {x, y, z, qx, qy, qz, qw} (position m, unit
// quaternion scalar last, sensor -> world, sensor +z along the shaft toward the tip); 3x3
// matrices row-major, J[3*i + j] = d p_tip[i] / d p_wrist[j], port fixed.
//
// Eigen: define FLEXJAC_WITH_EIGEN (CMake: link flexjac::eigen, which find_package(flexjac)
// gives where Eigen3 is found), or include <Eigen/Core> before this header, for overloads
// taking Eigen vectors and returning Eigen::Matrix3d.  Without it nothing of Eigen is used.
#ifndef FLEXJAC_THREED_HPP_INCLUDED
#define FLEXJAC_THREED_HPP_INCLUDED

#include <array>
#include <cstddef>
#include <optional>
#include <vector>

#include "flexjac_threed_api.h"

#if defined(FLEXJAC_WITH_EIGEN) && !defined(EIGEN_WORLD_VERSION)
#include <Eigen/Core>
#endif

namespace flexjac {
namespace threed {

inline constexpr int version_major = FLEXJAC_VERSION_MAJOR;
inline constexpr int version_minor = FLEXJAC_VERSION_MINOR;
inline constexpr int version_patch = FLEXJAC_VERSION_PATCH;

using Pose = std::array<double, 7>;    // {x, y, z, qx, qy, qz, qw}
using Vector3 = std::array<double, 3>;  // m or unit, world
using Matrix3 = std::array<double, 9>;  // row-major

enum class Path : int {
    Flexion = 0,  // flexion model: bending plane, port and force located from the poses
    HintStraight = 1,  // straight shaft (|slope difference| <= bending_tol): 3-D lever about port_hint
    HintOutside = 2,  // port estimate outside the shaft (a not in (0, L)): 3-D lever about port_hint
    HintNonfinite = 3,  // flexion Jacobian not finite (deflection beyond the model): 3-D lever about port_hint
    NoPortStraight = 4,  // straight shaft (|slope difference| <= bending_tol): the poses cannot locate the port; pass port_hint
    NoPortOutside = 5,  // port estimate outside the shaft (a not in (0, L)); pass port_hint
    NoPortNonfinite = 6,  // flexion Jacobian not finite (deflection beyond the model); pass port_hint
    HintAtWrist = 7,  // port_hint coincides with the wrist: no lever Jacobian
    TipBehind = 8,  // a tangent points away from the tip (t . chord <= 0): the tip is behind the wrist along the shaft, the end slopes (eqs. 13-14) are undefined
    PlaneResidual = 9,  // the chord and the tangents disagree with one bending plane (plane residual lam_1 > 0.0025, ~0.05 rad out of plane): beyond what the model absorbs
    Twist = 10,  // retired, never returned: the relative roll of the sensors (Estimate3D.twist) enters neither J, W nor the estimate, so no row is refused for it
    HintLeverNonfinite = 11,  // lever Jacobian about port_hint not finite (port_hint too far from the wrist)
};

enum class Refusal : int {
    NullArgument = -1,  // a required pointer argument is NULL
    BadLength = -2,  // length must be a finite number > 0 (m)
    BadBendingTol = -3,  // bending_tol must be a finite number >= 0
    NonfiniteInput = -4,  // an input (pose, port_hint, sign_hint) is Inf or NaN
    PosesCoincide = -5,  // wrist and tip closer than 1e-12 of length: the chord is undefined (is length in m?)
    WristQuaternion = -6,  // the wrist quaternion's norm is not 1 within 0.001 (columns 3-6: qx, qy, qz, qw, scalar last; within it the quaternion is renormalized)
    TipQuaternion = -7,  // the tip quaternion's norm is not 1 within 0.001 (columns 3-6: qx, qy, qz, qw, scalar last; within it the quaternion is renormalized)
    HintAlongShaft = -8,  // sign_hint is zero or along the shaft (sine to the shaft axis < 0.001): it cannot choose the sign of the plane normal
};

inline constexpr double default_bending_tol = FLEXJAC_THREED_DEFAULT_BENDING_TOL;

// The estimate by field (flexjac.Estimate3D's names; world frame, SI).
struct Estimate {
    double port_arc_length = 0.0;  // m
    double port_force_over_ei = 0.0;  // 1/m^2
    Vector3 port_position{};  // m, world
    Vector3 plane_normal{};  // 1, world
    Vector3 chord_direction{};  // 1, world
    Vector3 in_plane_normal{};  // 1, world
    double plane_residual = 0.0;  // 1
    double plane_definition = 0.0;  // 1
    double twist = 0.0;  // rad
    double slope_difference = 0.0;  // 1
    double port_deflection = 0.0;  // m
};

struct Result {
    Matrix3 J{};               // d p_tip / d p_wrist, F_p/EI held (the paper's reading)
    Matrix3 W{};               // tip angular velocity (rad/m, world) per unit wrist velocity
    Matrix3 W_registration{};  // the same, only the registration turning
    Matrix3 J_tip_held{};      // J with F_t/EI held
    Matrix3 W_tip_held{};      // W with F_t/EI held
    std::array<double, FLEXJAC_THREED_N_ESTIMATE> raw_estimate{};  // FLEXJAC_THREED_EST_* order
    int status = FLEXJAC_THREED_ERR_NULL_ARGUMENT;  // a path code (>= 0) or a refusal (< 0)
    bool ok() const { return flexjac_threed_path_valid(status) != 0; }
    bool refused() const { return status < 0; }
    Path path() const { return static_cast<Path>(status); }  // meaningful when !refused()
    const char *reason() const { return flexjac_threed_status_reason(status); }
    Estimate estimate() const {
        const double *e = raw_estimate.data();
        Estimate r;
        r.port_arc_length = e[FLEXJAC_THREED_EST_PORT_ARC_LENGTH];
        r.port_force_over_ei = e[FLEXJAC_THREED_EST_PORT_FORCE_OVER_EI];
        r.port_position = {e[FLEXJAC_THREED_EST_PORT_X], e[FLEXJAC_THREED_EST_PORT_Y], e[FLEXJAC_THREED_EST_PORT_Z]};
        r.plane_normal = {e[FLEXJAC_THREED_EST_PLANE_NORMAL_X], e[FLEXJAC_THREED_EST_PLANE_NORMAL_Y], e[FLEXJAC_THREED_EST_PLANE_NORMAL_Z]};
        r.chord_direction = {e[FLEXJAC_THREED_EST_CHORD_DIRECTION_X], e[FLEXJAC_THREED_EST_CHORD_DIRECTION_Y], e[FLEXJAC_THREED_EST_CHORD_DIRECTION_Z]};
        r.in_plane_normal = {e[FLEXJAC_THREED_EST_IN_PLANE_NORMAL_X], e[FLEXJAC_THREED_EST_IN_PLANE_NORMAL_Y], e[FLEXJAC_THREED_EST_IN_PLANE_NORMAL_Z]};
        r.plane_residual = e[FLEXJAC_THREED_EST_PLANE_RESIDUAL];
        r.plane_definition = e[FLEXJAC_THREED_EST_PLANE_DEFINITION];
        r.twist = e[FLEXJAC_THREED_EST_TWIST];
        r.slope_difference = e[FLEXJAC_THREED_EST_SLOPE_DIFFERENCE];
        r.port_deflection = e[FLEXJAC_THREED_EST_PORT_DEFLECTION];
        return r;
    }
};

struct Jacobian {
    Matrix3 J{};
    int status = FLEXJAC_THREED_ERR_NULL_ARGUMENT;
    bool ok() const { return flexjac_threed_path_valid(status) != 0; }
    const char *reason() const { return flexjac_threed_status_reason(status); }
};

namespace detail {
inline void copy3x3(const double *from, Matrix3 &to) {
    for (int k = 0; k < 9; ++k) to[static_cast<std::size_t>(k)] = from[k];
}
inline Result unpack(const double *out, int status) {
    Result r;
    copy3x3(out + FLEXJAC_THREED_OUT_J, r.J);
    copy3x3(out + FLEXJAC_THREED_OUT_W, r.W);
    copy3x3(out + FLEXJAC_THREED_OUT_W_REG, r.W_registration);
    copy3x3(out + FLEXJAC_THREED_OUT_J_TIP_HELD, r.J_tip_held);
    copy3x3(out + FLEXJAC_THREED_OUT_W_TIP_HELD, r.W_tip_held);
    for (int k = 0; k < FLEXJAC_THREED_N_ESTIMATE; ++k)
        r.raw_estimate[static_cast<std::size_t>(k)] = out[FLEXJAC_THREED_OUT_ESTIMATE + k];
    r.status = status;
    return r;
}
}  // namespace detail

// The 3-D pipeline (flexjac_threed_flexion_jacobian): J, the orientation Jacobians and the
// estimate; port_hint: the port (m, world) for the lever paths 1-3; sign_hint: the direction
// choosing the plane normal's sign (default +z, +x where +z is along the shaft).
inline Result flexion_jacobian(const Pose &wrist, const Pose &tip, double length,
                               const std::optional<Vector3> &port_hint = std::nullopt,
                               const std::optional<Vector3> &sign_hint = std::nullopt,
                               double bending_tol = default_bending_tol) {
    std::array<double, FLEXJAC_THREED_N_OUT> out{};
    int status = flexjac_threed_flexion_jacobian(wrist.data(), tip.data(), length,
                                                 port_hint ? port_hint->data() : nullptr,
                                                 sign_hint ? sign_hint->data() : nullptr,
                                                 bending_tol, out.data());
    return detail::unpack(out.data(), status);
}

// J only (flexjac_threed_jacobian: the fast path, no hints); the same path code.
inline Jacobian jacobian(const Pose &wrist, const Pose &tip, double length,
                         double bending_tol = default_bending_tol) {
    Jacobian r;
    r.status = flexjac_threed_jacobian(wrist.data(), tip.data(), length, bending_tol, r.J.data());
    return r;
}

// Over n configurations (flexjac_threed_flexion_jacobian_batch); wrist and tip of equal size,
// port_hint empty (none), one hint for all or one per row.
inline std::vector<Result> flexion_jacobian(const std::vector<Pose> &wrist, const std::vector<Pose> &tip,
                                            double length, const std::vector<Vector3> &port_hint = {},
                                            const std::optional<Vector3> &sign_hint = std::nullopt,
                                            double bending_tol = default_bending_tol) {
    const std::size_t n = wrist.size() < tip.size() ? wrist.size() : tip.size();
    std::vector<double> out(n * FLEXJAC_THREED_N_OUT);
    std::vector<int> codes(n);
    const long stride = port_hint.size() > 1 ? 3 : 0;
    flexjac_threed_flexion_jacobian_batch(
        static_cast<long>(n), wrist.empty() ? nullptr : wrist[0].data(),
        tip.empty() ? nullptr : tip[0].data(), length,
        port_hint.empty() ? nullptr : port_hint[0].data(), stride,
        sign_hint ? sign_hint->data() : nullptr, bending_tol, out.data(), codes.data());
    std::vector<Result> results;
    results.reserve(n);
    for (std::size_t i = 0; i < n; ++i)
        results.push_back(detail::unpack(out.data() + i * FLEXJAC_THREED_N_OUT, codes[i]));
    return results;
}

inline const char *reason(int code) { return flexjac_threed_status_reason(code); }

#if defined(EIGEN_WORLD_VERSION)
// Eigen overloads: poses as 7-vectors, hints as 3-vectors, matrices as Eigen::Matrix3d (the
// same numbers as the std::array functions: they call them).
using EigenPose = Eigen::Matrix<double, 7, 1>;

inline Eigen::Matrix3d to_eigen(const Matrix3 &m) {
    return Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(m.data());
}

struct EigenResult {
    Eigen::Matrix3d J, W, W_registration, J_tip_held, W_tip_held;
    Estimate estimate;
    int status;
    bool ok() const { return flexjac_threed_path_valid(status) != 0; }
    bool refused() const { return status < 0; }
    const char *reason() const { return flexjac_threed_status_reason(status); }
};

namespace detail {
inline Pose pose(const EigenPose &p) {
    Pose q;
    for (int k = 0; k < 7; ++k) q[static_cast<std::size_t>(k)] = p(k);
    return q;
}
inline std::optional<Vector3> vector3(const std::optional<Eigen::Vector3d> &v) {
    if (!v) return std::nullopt;
    return Vector3{(*v)(0), (*v)(1), (*v)(2)};
}
}  // namespace detail

inline EigenResult flexion_jacobian(const EigenPose &wrist, const EigenPose &tip, double length,
                                    const std::optional<Eigen::Vector3d> &port_hint = std::nullopt,
                                    const std::optional<Eigen::Vector3d> &sign_hint = std::nullopt,
                                    double bending_tol = default_bending_tol) {
    Result r = flexion_jacobian(detail::pose(wrist), detail::pose(tip), length,
                                detail::vector3(port_hint), detail::vector3(sign_hint), bending_tol);
    return EigenResult{to_eigen(r.J), to_eigen(r.W), to_eigen(r.W_registration),
                       to_eigen(r.J_tip_held), to_eigen(r.W_tip_held), r.estimate(), r.status};
}

inline Eigen::Matrix3d jacobian(const EigenPose &wrist, const EigenPose &tip, double length,
                                int *status = nullptr, double bending_tol = default_bending_tol) {
    Jacobian r = jacobian(detail::pose(wrist), detail::pose(tip), length, bending_tol);
    if (status) *status = r.status;
    return to_eigen(r.J);
}
#endif  // EIGEN_WORLD_VERSION

}  // namespace threed
}  // namespace flexjac
#endif  // FLEXJAC_THREED_HPP_INCLUDED
