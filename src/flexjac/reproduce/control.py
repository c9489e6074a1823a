"""Closed-loop simulation of the inverse-Jacobian controller, eq. (4).

    theta_d = theta + (J_i J_r)^-1 (p_desired - p_t)                        (4)

The plant is the paper's beam model (:func:`planar.forward`) with a fixed
true port and a fixed true force: whichever of F_p/EI (``port_force_over_ei``)
or F_t/EI (``tip_force_over_ei``) is given is the one held while the wrist
moves.  Each cycle the controller sees the wrist and tip poses through the
sensors (optionally with noise on the six axes x_w, y_w, theta_w, x_t, y_t,
theta_t) and forms J_i in one of two ways:

- ``"flexion"``: the flexion Jacobian from the measured poses
  (:func:`planar.controller_step`, eqs. 5-14);
- ``"lever"``: the rigid lever Jacobian (eq. 17 in eq. 5) about the port
  estimated as the least-squares intersection of the measured shaft rays at
  the wrist (:func:`flexjac.planar.rays.port_from_rays`): a short pivoting
  calibration before the run, then one more ray per controller cycle.

p_t is the measured tip (tip tracking).  The robot is either a Cartesian
wrist (J_r = I, the joints are the wrist coordinates) or a planar two-link
arm (:class:`TwoLinkArm`, exact J_r); the joint angles are integrated and
the wrist follows the arm's forward kinematics.

The per-step diagnostic ``motion_error`` is ||I - J_i Jhat_i^-1|| (eqs.
15-16) with J_i the plant's true Jacobian at that step (the port and the
held force fixed) and Jhat_i the controller's; J_r cancels because it is
known exactly.  To first order the controller's error e = p_desired - p_t
(measured) obeys e_{k+1} = G_k e_k when the sensor noise is constant, so the
metric bounds each step's error ratio.

Units: SI (m, rad, 1/m^2); one planar world frame.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from flexjac import planar
from flexjac._runtime.errors import FlexionError
from flexjac.planar.rays import port_from_rays

CONTROLLERS = ("flexion", "lever")
NOISE_MODES = ("none", "uniform", "fixed")


@dataclass(frozen=True)
class TwoLinkArm:
    """A planar two-link arm whose end (the instrument wrist) is at

        p_w = base + l1 (cos q1, sin q1) + l2 (cos(q1 + q2), sin(q1 + q2)).

    link_lengths: (l1, l2), m.  base: (2,) m, world.  elbow: +1 or -1, the
    branch :meth:`inverse` returns (sign of q2).
    """

    link_lengths: tuple[float, float] = (0.35, 0.30)
    base: tuple[float, float] = (0.0, 0.0)
    elbow: int = 1

    def wrist_position(self, joints) -> np.ndarray:
        """Forward kinematics: joints (2,) rad -> wrist position (2,) m."""
        q1, q2 = np.asarray(joints, dtype=float)
        l1, l2 = self.link_lengths
        return np.asarray(self.base, dtype=float) + np.array(
            [l1 * np.cos(q1) + l2 * np.cos(q1 + q2), l1 * np.sin(q1) + l2 * np.sin(q1 + q2)])

    def jacobian(self, joints) -> np.ndarray:
        """J_r = d p_w / d q, (2, 2), m/rad."""
        q1, q2 = np.asarray(joints, dtype=float)
        l1, l2 = self.link_lengths
        s1, c1, s12, c12 = np.sin(q1), np.cos(q1), np.sin(q1 + q2), np.cos(q1 + q2)
        return np.array([[-l1 * s1 - l2 * s12, -l2 * s12], [l1 * c1 + l2 * c12, l2 * c12]])

    def inverse(self, wrist_position) -> np.ndarray:
        """Inverse kinematics: wrist position (2,) m -> joints (2,) rad on the ``elbow`` branch."""
        l1, l2 = self.link_lengths
        d = np.asarray(wrist_position, dtype=float) - np.asarray(self.base, dtype=float)
        cos_q2 = (d @ d - l1**2 - l2**2) / (2 * l1 * l2)
        if not -1.0 <= cos_q2 <= 1.0:
            raise ValueError(f"wrist position {tuple(wrist_position)} is out of the arm's reach "
                             f"({abs(l1 - l2):g} to {l1 + l2:g} m from the base)")
        q2 = self.elbow * np.arccos(cos_q2)
        q1 = np.arctan2(d[1], d[0]) - np.arctan2(l2 * np.sin(q2), l1 + l2 * np.cos(q2))
        return np.array([q1, q2])


@dataclass(frozen=True)
class Trajectory:
    """One closed-loop run; K steps were taken (arrays have K + 1 rows, or K).

    controller: "flexion" or "lever".  robot: "cartesian" or "two-link".
    target: (2,) p_desired, m.  tip, wrist: (K+1, 2) true positions, m.
    measured_tip: (K+1, 2) what the tip sensor reported, m.  joints: (K+1, 2)
    (m for the Cartesian wrist, rad for the arm).  error: (K+1,) |p_desired -
    p_t| with the true tip, m.  measured_error: (K+1,) the same with the
    measured tip: the error eq. (4) drives to zero.  motion_error: (K,)
    ||G_k||, eqs. (15)-(16).  error_ratio: (K,) measured_error[k+1] /
    measured_error[k].  port_estimate: (K, 2) the port the controller's J_i
    pivots about, m.  status: "converged" (measured error below
    converge_tol), "diverged" (it grew past diverge_factor times the
    initial error), "left_domain" (the plant left the model: wrist farther
    from the port than L, or at the port), "no_jacobian" (the controller
    could not form J_i), or "max_steps".  reason: text for the status.
    """

    controller: str
    robot: str
    target: np.ndarray
    tip: np.ndarray
    measured_tip: np.ndarray
    wrist: np.ndarray
    joints: np.ndarray
    error: np.ndarray
    measured_error: np.ndarray
    motion_error: np.ndarray
    error_ratio: np.ndarray
    port_estimate: np.ndarray
    status: str
    reason: str

    @property
    def steps(self) -> int:
        return len(self.motion_error)


def _lever_step(j_lever: np.ndarray, robot_jacobian: np.ndarray | None, error: np.ndarray):
    """Eq. (4) with a given J_i: (J_i J_r)^-1 (p_desired - p_t)."""
    J = j_lever if robot_jacobian is None else j_lever @ robot_jacobian
    return np.linalg.solve(J, error)  # eq. (4)


def simulate(wrist_position, port_position, length: float, target_position, *,
             port_force_over_ei: float | None = None, tip_force_over_ei: float | None = None,
             controller: str = "flexion", arm: TwoLinkArm | None = None,
             noise_half_widths=None, noise: str = "none", noise_unit=None,
             rng: np.random.Generator | None = None, n_steps: int = 30, gain: float = 1.0,
             calibration_rays: int = 5, calibration_half_angle_rad: float = 0.05,
             ray_parallel_tol: float = 1e-3, converge_tol: float = 1e-7,
             diverge_factor: float = 100.0) -> Trajectory:
    """Run eq. (4) from a start configuration towards a target tip position.

    wrist_position: (2,) initial wrist, m.  port_position: (2,) the true
    fixed port, m.  length: L, m.  target_position: (2,) p_desired, m.
    port_force_over_ei / tip_force_over_ei: the true force (1/m^2, flexjac's
    sign), exactly one; that one is held during the motion.
    controller: "flexion" or "lever" (see the module doc).  arm: None for a
    Cartesian wrist (J_r = I) or a :class:`TwoLinkArm` that holds the wrist.
    noise_half_widths: (6,) half-widths on (x_w, y_w, theta_w, x_t, y_t,
    theta_t), m and rad.  noise: "none", "uniform" (a fresh uniform draw in
    the box every cycle, from ``rng``) or "fixed" (a constant sensor bias
    noise_unit * noise_half_widths, noise_unit (6,) in [-1, 1]).
    gain: scales the eq. (4) increment (1 = the paper's controller).
    calibration_rays, calibration_half_angle_rad: the lever controller's
    pivot about the true port before the run (rays at angles spread over
    +-half angle).  ray_parallel_tol: rays with a smaller angular spread
    (rad) leave the previous port estimate in place.
    """
    if controller not in CONTROLLERS:
        raise ValueError(f"controller must be one of {CONTROLLERS}, not {controller!r}")
    if noise not in NOISE_MODES:
        raise ValueError(f"noise must be one of {NOISE_MODES}, not {noise!r}")
    if (port_force_over_ei is None) == (tip_force_over_ei is None):
        raise ValueError("give exactly one of port_force_over_ei and tip_force_over_ei")
    if not (n_steps >= 1 and gain > 0):
        raise ValueError("n_steps must be >= 1 and gain > 0")
    held = ({"port_force_over_ei": float(port_force_over_ei)} if port_force_over_ei is not None
            else {"tip_force_over_ei": float(tip_force_over_ei)})
    port = np.asarray(port_position, dtype=float)
    target = np.asarray(target_position, dtype=float)
    L = float(length)
    hw = np.zeros(6) if noise_half_widths is None else np.asarray(noise_half_widths, dtype=float)
    if hw.shape != (6,) or not np.all(hw >= 0):
        raise ValueError("noise_half_widths must be 6 numbers >= 0 (m, m, rad, m, m, rad)")
    if noise == "fixed":
        if noise_unit is None or np.shape(noise_unit) != (6,) or np.max(np.abs(noise_unit)) > 1:
            raise ValueError("noise='fixed' needs noise_unit: 6 numbers in [-1, 1]")
        bias = np.asarray(noise_unit, dtype=float) * hw
    rng = np.random.default_rng(0) if rng is None else rng

    def sense():
        if noise == "uniform":
            return rng.uniform(-1, 1, 6) * hw
        return bias if noise == "fixed" else np.zeros(6)

    def plant(wrist):
        f = planar.forward(wrist, port, L, allow_invalid=True, **held)
        return f, bool(f.valid)

    wrist = np.asarray(wrist_position, dtype=float)
    joints = wrist.copy() if arm is None else arm.inverse(wrist)
    if arm is not None:
        wrist = arm.wrist_position(joints)
    state, ok = plant(wrist)
    if not ok:
        raise ValueError(f"start configuration outside the model: {state.reason}")

    rays_p, rays_a = [], []
    port_est = np.full(2, np.nan)
    if controller == "lever":  # pivot about the true port: the successive cycles before the run
        for ang in np.linspace(-calibration_half_angle_rad, calibration_half_angle_rad,
                               max(calibration_rays, 0)):
            c, s = np.cos(ang), np.sin(ang)
            w = port + np.array([[c, -s], [s, c]]) @ (wrist - port)
            f, good = plant(w)
            if good:
                n = sense()
                rays_p.append(w + n[:2])
                rays_a.append(float(f.wrist_angle) + n[2])
        if rays_p:
            est = port_from_rays(np.array(rays_p), np.array(rays_a), parallel_tol=ray_parallel_tol)
            port_est = est.port_position if est.valid else port_est

    rec = {k: [] for k in ("tip", "mtip", "wrist", "joints", "me", "port")}
    status, reason = "max_steps", f"{n_steps} steps without converging or diverging"
    e0 = None
    for k in range(n_steps + 1):
        n = sense()
        w_meas = np.r_[wrist, state.wrist_angle] + n[:3]
        t_meas = np.asarray(state.tip_pose) + n[3:]
        rec["tip"].append(np.asarray(state.tip_pose)[:2])
        rec["mtip"].append(t_meas[:2])
        rec["wrist"].append(wrist.copy())
        rec["joints"].append(joints.copy())
        err = target - t_meas[:2]
        e0 = np.linalg.norm(err) if e0 is None else e0
        if np.linalg.norm(err) < converge_tol:
            status, reason = "converged", f"measured error below {converge_tol:g} m"
            break
        if np.linalg.norm(err) > diverge_factor * e0:
            status, reason = "diverged", f"measured error grew past {diverge_factor:g} x the initial"
            break
        if k == n_steps:
            break
        j_r = None if arm is None else arm.jacobian(joints)
        if controller == "flexion":
            try:
                step = planar.controller_step(w_meas, t_meas, target, L, robot_jacobian=j_r)
                j_hat, info = planar.flexion_jacobian(w_meas, t_meas, L, return_info=True)
            except FlexionError as exc:
                status, reason = "no_jacobian", str(exc)
                break
            used_port = info.port_position
        else:
            rays_p.append(w_meas[:2])
            rays_a.append(w_meas[2])
            est = port_from_rays(np.array(rays_p), np.array(rays_a), parallel_tol=ray_parallel_tol)
            if est.valid:
                port_est = est.port_position
            if not np.all(np.isfinite(port_est)):
                status, reason = "no_jacobian", f"no port estimate from the rays: {est.reason}"
                break
            try:
                j_hat = planar.lever_jacobian(w_meas[:2], port_est, L)
                step = _lever_step(j_hat, j_r, err)
            except (ValueError, np.linalg.LinAlgError) as exc:
                status, reason = "no_jacobian", str(exc)
                break
            used_port = port_est
        j_true = planar.fixed_port_jacobian(wrist, port, state.port_arc_length, L, **held)
        rec["me"].append(planar.motion_error(j_true, j_hat))  # eqs. (15)-(16)
        rec["port"].append(np.asarray(used_port, dtype=float).copy())
        joints = joints + gain * np.asarray(step)  # eq. (4)
        wrist = joints.copy() if arm is None else arm.wrist_position(joints)
        state, ok = plant(wrist)
        if not ok:
            status, reason = "left_domain", f"the plant left the model: {state.reason}"
            break
    tip, mtip = np.array(rec["tip"]), np.array(rec["mtip"])
    err_true = np.hypot(*(target - tip).T)
    err_meas = np.hypot(*(target - mtip).T)
    if status in ("no_jacobian", "left_domain") and err_meas[-1] > 2 * err_meas[0]:
        reason += f" (after the measured error grew {err_meas[-1] / err_meas[0]:.3g}x)"
    ratio = np.full(len(rec["me"]), np.nan)  # a step into the invalid domain has no ratio
    m = min(len(ratio), len(err_meas) - 1)
    ratio[:m] = err_meas[1:m + 1] / err_meas[:m]
    return Trajectory(controller, "cartesian" if arm is None else "two-link", target, tip, mtip,
                      np.array(rec["wrist"]), np.array(rec["joints"]), err_true, err_meas,
                      np.array(rec["me"]), ratio, np.array(rec["port"]).reshape(-1, 2), status,
                      reason)
