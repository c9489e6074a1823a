// GENERATED FILE - do not edit. Generated from derive/ by `make regenerate`.
// Header-only C++17 wrapper of flexjac_api.h (derive/emit_c_api.py): std::array in and
// out, the path codes as enum class Path, refusals as enum class Refusal. Same units,
// pose order and layouts as flexjac_api.h (SI; pose {x, y, theta}; J row-major,
// J[2*i + j] = d tip_i / d wrist_j; estimate: port_arc_length, port_force_over_ei, port_deflection, port_x, port_y, chord_angle, slope_difference).
// Where flexjac_threed.hpp is installed beside it (the library: include/flexjac/), this header
// includes it: the 3-D model as flexjac::threed (std::array, optional Eigen overloads).
#ifndef FLEXJAC_HPP_INCLUDED
#define FLEXJAC_HPP_INCLUDED

#include <array>
#include <optional>

#include "flexjac_api.h"

namespace flexjac {

// flexjac's release (FLEXJAC_VERSION_MAJOR, ... of the C headers; pyproject.toml's version).
inline constexpr int version_major = FLEXJAC_VERSION_MAJOR;
inline constexpr int version_minor = FLEXJAC_VERSION_MINOR;
inline constexpr int version_patch = FLEXJAC_VERSION_PATCH;

using Pose = std::array<double, 3>;
using Point = std::array<double, 2>;
using Matrix2 = std::array<double, 4>;  // row-major

enum class Path : int {
    Flexion = 0,  // flexion model: port located from the endpoint poses
    HintStraight = 1,  // straight shaft (|slope difference| <= bending_tol): lever about port_hint
    HintOutside = 2,  // port estimate outside the shaft (a not in (0, L)): lever about port_hint
    HintNonfinite = 3,  // flexion Jacobian not finite (deflection beyond the model): lever about port_hint
    NoPortStraight = 4,  // straight shaft (|slope difference| <= bending_tol): the poses cannot locate the port; pass port_hint
    NoPortOutside = 5,  // port estimate outside the shaft (a not in (0, L)); pass port_hint
    NoPortNonfinite = 6,  // flexion Jacobian not finite (deflection beyond the model); pass port_hint
    HintAtWrist = 7,  // port_hint coincides with the wrist: no lever Jacobian
    NeedsPort = 8,  // this model (clamped wrist) cannot locate the port from the poses; pass port_hint
    HintLeverNonfinite = 9,  // lever Jacobian about port_hint not finite (port_hint too far from the wrist)
};

enum class Refusal : int {
    NullArgument = -1,  // a required pointer argument is NULL
    BadLength = -2,  // length must be a finite number > 0 (m)
    BadBendingTol = -3,  // bending_tol must be a finite number >= 0
    NonfiniteInput = -4,  // an input (pose, port_hint, target or robot Jacobian) is Inf or NaN
    PosesCoincide = -5,  // wrist and tip closer than 1e-12 of length: the chord angle (eq. 9) is undefined (is length in m?)
    StepSingular = -6,  // J_i J_r is singular: eq. (4) has no step
};

inline constexpr double default_bending_tol = FLEXJAC_DEFAULT_BENDING_TOL;

struct Result {
    Matrix2 J{};
    std::array<double, FLEXJAC_N_ESTIMATE> estimate{};
    int status = FLEXJAC_ERR_NULL_ARGUMENT;  // a path code (>= 0) or a refusal (< 0)
    bool ok() const { return flexjac_path_valid(status) != 0; }
    bool refused() const { return status < 0; }
    Path path() const { return static_cast<Path>(status); }  // meaningful when !refused()
    const char *reason() const { return flexjac_status_reason(status); }
};

struct Step {
    Point step{};
    Matrix2 J{};
    int status = FLEXJAC_ERR_NULL_ARGUMENT;
    bool ok() const { return flexjac_path_valid(status) != 0; }
    const char *reason() const { return flexjac_status_reason(status); }
};

inline Result flexion_jacobian(const Pose &wrist, const Pose &tip, double length,
                               const std::optional<Point> &port_hint = std::nullopt,
                               double bending_tol = default_bending_tol) {
    Result r;
    r.status = flexjac_pipeline(wrist.data(), tip.data(), length,
                                port_hint ? port_hint->data() : nullptr, bending_tol,
                                r.J.data(), r.estimate.data());
    return r;
}

inline Step controller_step(const Pose &wrist, const Pose &tip, const Point &target,
                            double length, const std::optional<Point> &port_hint = std::nullopt,
                            const std::optional<Matrix2> &robot_jacobian = std::nullopt,
                            double bending_tol = default_bending_tol) {
    Step s;
    s.status = flexjac_step(wrist.data(), tip.data(), target.data(), length,
                            port_hint ? port_hint->data() : nullptr, bending_tol,
                            robot_jacobian ? robot_jacobian->data() : nullptr, s.step.data(),
                            s.J.data());
    return s;
}

}  // namespace flexjac

#if defined(__has_include)
#if __has_include("flexjac_threed.hpp")
#include "flexjac_threed.hpp"
#endif
#endif
#endif  // FLEXJAC_HPP_INCLUDED
