"""Random simulated 3-D instrument sessions, written as datasets by the contract's "3-D sessions".

A session is one port (a random fixed world point in a 0.2 m box), one shaft, and N static
samples in time order.  Per sample: the shaft direction (wrist toward port) within 0.5 rad of
a random session direction (uniform on the sphere), the insertion depth r = L - |p_p - p_w|
uniform in [depth_min, depth_max] L, the tip force uniform in direction on the sphere and in
magnitude in the planar sessions' range, and the wrist sensor's roll about the shaft uniform
in [-pi, pi) (a spherical pin and a frictionless port leave that spin free: the robot sets it).
The 3-D elastica (:mod:`flexjac_truth.elastica3d`) gives the true shape; the sensors' frames
follow the contract (unit quaternions scalar last, sensor to world, +z along the tangent from
wrist toward tip) and the tip frame is the wrist frame parallel transported along the
torsion-free shaft.  Noise: Gaussian on each position axis (``position_noise_m``) and a
rotation vector of Gaussian components (``angle_noise_rad``, in the sensor's own frame:
recorded R = R_true Rot(delta)) on each orientation; never on the port or the tip force.

The contract's effects carried over to 3-D (names and parameters as in the planar sessions):

- ``none``; ``distributed_load`` (q, N/m): along world -z, solved in 3-D (it bends the shaft out
  of the plane of the tip force); ``stiffness_scale`` (kappa); ``port_compliance`` (k, N/m);
  ``large_deflection`` (the large tip force range); ``wrist_clamp`` (the wrist held aiming at
  the calibrated port, transmitting a moment); ``tip_sensor_offset`` (d, m: the tip tracker
  reads the shaft pose at s = L - d).
- ``tip_angle_bias`` (beta, rad): the tip sensor's mounting is off by a rotation beta about the
  sensor's own y axis (recorded R_t = R_true Rot_y(beta)): a fixed frame offset.  With zero roll
  in a session in the world x-y plane the sensor's y axis is the plane's normal +z, and the
  bias is the planar one (theta_t + beta).
- ``stream_lag`` and ``wrist_angle_scale`` are not simulated in 3-D (refused): the first needs
  the smooth 3-D path, the second an encoder model of a 6-DoF wrist.

The wrist force/torque sensor (``SessionConfig.wrench``): ``fx_w, fy_w, fz_w, mx_w, my_w,
mz_w``, the force and the moment about the wrist point that the robot applies to the shaft
(world frame), plus Gaussian noise ``force_noise_n``, ``moment_noise_n_m``, drawn last.

Imports only the standard library, numpy and flexjac_truth.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .catalogue import EFFECTS
from .elastica3d import solve_elastica3d_batch
from .frames3d import frame_quaternions, rotation_matrices, shape_point
from .sessions import (
    PORT_BOX_HALF_WIDTH_M,
    SessionConfig,
    SimulationError,
    draw_split,
    require_converged,
    shaft_keywords,
    solve_in_chunks,
    write_dataset,
)

DIRECTION_HALF_ANGLE_RAD = 0.5
POSE_COLUMNS_3D = ("x_w", "y_w", "z_w", "qx_w", "qy_w", "qz_w", "qw_w",
                   "x_t", "y_t", "z_t", "qx_t", "qy_t", "qz_t", "qw_t",
                   "x_p", "y_p", "z_p", "fx_t", "fy_t", "fz_t")
WRENCH_COLUMNS_3D = ("fx_w", "fy_w", "fz_w", "mx_w", "my_w", "mz_w")
NOT_IN_3D = ("stream_lag", "wrist_angle_scale", "wrench_scale")


@dataclass(frozen=True)
class Session3D:
    """A simulated 3-D session: recorded columns, hidden truth (all (N,) arrays), metadata."""

    config: SessionConfig
    recorded: dict[str, np.ndarray]
    split: np.ndarray | None
    truth: dict[str, np.ndarray]
    port_calibrated: tuple[float, float, float]
    direction_center: tuple[float, float, float]


def _frames(tangent: np.ndarray, x_axis: np.ndarray) -> np.ndarray:
    """Sensor-to-world matrices (N, 3, 3) with columns (x, z x x, z = tangent)."""
    y = np.cross(tangent, x_axis)
    return np.stack([x_axis, y, tangent], axis=2)


def _directions(rng: np.random.Generator, center: np.ndarray, n: int) -> np.ndarray:
    """Unit vectors within DIRECTION_HALF_ANGLE_RAD of ``center`` (uniform over the cap)."""
    cos_max = math.cos(DIRECTION_HALF_ANGLE_RAD)
    cos_tilt = rng.uniform(cos_max, 1.0, n)
    azimuth = rng.uniform(-math.pi, math.pi, n)
    helper = np.array([1.0, 0.0, 0.0]) if abs(center[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    v1 = np.cross(center, helper)
    v1 /= np.linalg.norm(v1)
    v2 = np.cross(center, v1)
    sin_tilt = np.sqrt(1 - cos_tilt**2)
    return (cos_tilt[:, None] * center + (sin_tilt * np.cos(azimuth))[:, None] * v1
            + (sin_tilt * np.sin(azimuth))[:, None] * v2)


def _check_effects(config: SessionConfig) -> None:
    refused = [name for name in NOT_IN_3D if name in config.effects]
    if refused:
        raise SimulationError(
            f"effect {refused[0]!r} is not simulated in 3-D sessions (--3d); 3-D sessions take: "
            + ", ".join(name for name in EFFECTS if name not in NOT_IN_3D))
    if config.smooth:
        raise SimulationError("3-D sessions are independent draws per sample (no smooth path)")


def simulate_session_3d(config: SessionConfig,
                        progress: Callable[[int, int], None] | None = None) -> Session3D:
    """Draw and solve one 3-D session; ``progress(done, total)`` is called per chunk."""
    config.validate()
    _check_effects(config)
    rng = np.random.default_rng(config.seed)
    n, length, effects = config.n_samples, config.length_m, config.effects
    port = rng.uniform(-PORT_BOX_HALF_WIDTH_M, PORT_BOX_HALF_WIDTH_M, 3)
    center = rng.normal(size=3)
    center /= np.linalg.norm(center)
    times = np.arange(n) * config.sample_period_s
    direction = _directions(rng, center, n)
    depth = rng.uniform(config.depth_min, config.depth_max, n) * length
    f_dir = rng.normal(size=(n, 3))
    f_dir /= np.linalg.norm(f_dir, axis=1, keepdims=True)
    force = rng.uniform(*config.force_range(), n)[:, None] * f_dir
    roll = rng.uniform(-math.pi, math.pi, n)
    wrist = port - (length - depth)[:, None] * direction
    clamp = direction if "wrist_clamp" in effects else None
    parts = solve_in_chunks(lambda sl: solve_elastica3d_batch(
        wrist[sl], port, force[sl], clamp_direction=None if clamp is None else clamp[sl],
        wrist_roll=roll[sl], **shaft_keywords(config)), n, progress)
    sol = {k: np.concatenate([getattr(part, k) for part in parts])
           for k in ("tip", "tip_tangent", "wrist_tangent", "wrist_x_axis", "tip_x_axis", "a",
                     "port_force", "port_position", "wrist_force", "wrist_moment", "converged")}
    require_converged(sol["converged"], force)
    offset = effects.get("tip_sensor_offset") or 0.0
    if offset:
        pieces = [shape_point(part, length - offset) for part in parts]
        sensor_r, sensor_t, sensor_x = (np.concatenate([pc[i] for pc in pieces]) for i in range(3))
    else:
        sensor_r, sensor_t, sensor_x = sol["tip"], sol["tip_tangent"], sol["tip_x_axis"]
    rot_w = _frames(sol["wrist_tangent"], sol["wrist_x_axis"])
    rot_t = _frames(sensor_t, sensor_x)
    q_w_true, q_t_true = frame_quaternions(sol["wrist_tangent"], sol["wrist_x_axis"]), \
        frame_quaternions(sensor_t, sensor_x)
    sp, sa = config.position_noise_m, config.angle_noise_rad
    noise_pw, noise_rw = rng.normal(0, sp, (n, 3)), rng.normal(0, sa, (n, 3))
    noise_pt, noise_rt = rng.normal(0, sp, (n, 3)), rng.normal(0, sa, (n, 3))
    bias = effects.get("tip_angle_bias") or 0.0
    rec_w = rot_w @ rotation_matrices(noise_rw)
    rec_t = rot_t @ rotation_matrices(np.tile([0.0, bias, 0.0], (n, 1))) @ rotation_matrices(noise_rt)
    q_w = frame_quaternions(rec_w[:, :, 2], rec_w[:, :, 0])
    q_t = frame_quaternions(rec_t[:, :, 2], rec_t[:, :, 0])
    pw_rec, pt_rec = wrist + noise_pw, sensor_r + noise_pt
    recorded = {"t": times}
    for prefix, pos, quat in (("w", pw_rec, q_w), ("t", pt_rec, q_t)):
        for i, axis in enumerate("xyz"):
            recorded[f"{axis}_{prefix}"] = pos[:, i]
        for i, axis in enumerate("xyzw"):
            recorded[f"q{axis}_{prefix}"] = quat[:, i]
    for i, axis in enumerate("xyz"):
        recorded[f"{axis}_p"] = np.full(n, port[i])
        recorded[f"f{axis}_t"] = force[:, i]
    truth = {"t": times, "a_m": sol["a"], "roll_w_rad": roll}
    for name, arr in (("p_w", wrist), ("p_t", sol["tip"]), ("tangent_w", sol["wrist_tangent"]),
                      ("tangent_t", sol["tip_tangent"]), ("q_w", q_w_true),
                      ("p_t_sensor", sensor_r), ("q_t_sensor", q_t_true),
                      ("f_p", sol["port_force"]), ("p_p_actual", sol["port_position"]),
                      ("f_w", sol["wrist_force"]), ("m_w", sol["wrist_moment"]), ("f_t", force)):
        for i in range(arr.shape[1]):
            truth[f"{name}_{'xyzw'[i]}"] = arr[:, i]
    split = draw_split(config, rng, n)
    if config.wrench:  # drawn last: the other columns of a seeded session do not depend on it
        wf = sol["wrist_force"] + rng.normal(0.0, config.force_noise_n, (n, 3))
        wm = sol["wrist_moment"] + rng.normal(0.0, config.moment_noise_n_m, (n, 3))
        for i, axis in enumerate("xyz"):
            recorded[f"f{axis}_w"], recorded[f"m{axis}_w"] = wf[:, i], wm[:, i]
    return Session3D(config=config, recorded=recorded, split=split, truth=truth,
                     port_calibrated=tuple(float(v) for v in port),
                     direction_center=tuple(float(v) for v in center))


def write_session_3d(session: Session3D, out_dir: Path, name: str,
                     overwrite: bool = False) -> tuple[Path, Path, Path]:
    """Write NAME.csv + NAME.json (the contract's 3-D columns) and NAME.answers.json."""
    cfg, n = session.config, session.config.n_samples
    numeric = ["t", *POSE_COLUMNS_3D] + (list(WRENCH_COLUMNS_3D) if cfg.wrench else [])
    description = (f"Simulated 3-D instrument session: {n} static samples in time order, "
                   f"{cfg.sample_period_s:g} s apart; 6-DoF wrist and tip poses (unit "
                   "quaternions scalar last, sensor to world, +z along the shaft) carry "
                   "Gaussian sensor noise" + (", and so does the wrist force/torque sensor."
                                              if cfg.wrench else "."))
    fields = {
        "distributed_load_direction": [0.0, 0.0, -1.0],
        "tip_angle_bias_axis": "tip sensor y",
        "sample_period_s": cfg.sample_period_s,
        "wrist": "clamp" if "wrist_clamp" in cfg.effects else "spherical pin",
        "port_calibrated_m": list(session.port_calibrated),
        "direction_center": list(session.direction_center),
        "direction_half_angle_rad": DIRECTION_HALF_ANGLE_RAD,
        "depth_range_fraction": [cfg.depth_min, cfg.depth_max],
        "force_range_n": list(cfg.force_range()),
        "orientation_noise": "rotation vector in the sensor frame, each component N(0, angle_rad)",
    }
    return write_dataset(session, out_dir, name, overwrite, numeric=numeric,
                         description=description, fields=fields, dimension=3)
