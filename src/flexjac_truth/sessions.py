"""Random simulated instrument sessions, written as datasets by the contract.

A *session* is one port (a random fixed world point), one shaft, and N
static samples in time order.  For each sample the shaft direction (wrist
toward port) is drawn within +-0.5 rad of a random session direction, the
nominal insertion depth r (tip to port, r = L - |p_p - p_w| for a straight
shaft) uniformly in [depth_min, depth_max] * L, and the tip force with a
uniform random direction (so both its normal and axial components vary)
and a magnitude uniform in [force_min, force_max].  The elastica
(:mod:`flexjac_truth.elastica`) gives the true poses; Gaussian sensor noise
is added to the wrist pose and the tip pose (never to the port position
or the tip force), and the recorded angles are wrapped to [-pi, pi).

How each missing effect (names from the dataset contract) is realised:

- ``none``: the plain elastica with a pinned wrist and rigid port.
- ``distributed_load`` (q, N/m): the elastica carries q in world -y.
- ``wrist_clamp``: the wrist is clamped at the angle pointing from the
  wrist to the calibrated port (the robot aims the shaft at the port).
- ``tip_angle_bias`` (beta, rad): recorded theta_t = true angle + beta.
- ``stiffness_scale`` (kappa): the elastica has kappa*EI; the sidecar keeps
  the nominal EI.
- ``port_compliance`` (k, N/m): the port yields to p_p + F_on_port / k; the
  recorded x_p, y_p stay the calibrated position.
- ``large_deflection``: the same simulator in the large-load regime: the
  default tip force range becomes F L^2 / EI in [1, 2.5] (9.1-22.8 N for
  the ZEUS shaft) instead of [0.03, 0.1] (0.27-0.91 N).  Explicit force
  options take precedence.
- ``tip_sensor_offset`` (d, m): the tip tracker sits on the shaft at
  s = L - d: its recorded pose is the elastica's position and tangent there.
- ``stream_lag`` (tau, s): the recorded tip pose of the sample at time t is
  the elastica tip of the configuration at t - tau (the path is a smooth
  function of time, evaluated there exactly); everything else is recorded at t.
- ``wrist_angle_scale`` (epsilon): the wrist encoder reads (1 + epsilon)
  theta_w, theta_w in the branch within pi of the wrist-to-tip chord angle
  (the one the dataset loader puts recorded angles in); written unwrapped.
- ``wrench_scale`` (gain): the wrist force/torque sensor reads gain times the
  true wrench, plus ``SessionConfig.wrench_offset`` (N, N, N m; zero unless
  given); the poses are untouched.

Every session has a time column ``t`` = i dt (dt = ``sample_period_s``).  A
session with ``stream_lag`` follows a smooth path in time (``smooth``; the
default then) instead of independent draws per sample: the shaft direction,
depth and tip force each follow a sum of three sinusoids (periods 4-20 s)
spanning the same ranges, so that consecutive samples are nearby
configurations and a lag is a shift along the path.

The wrist force/torque sensor (``SessionConfig.wrench``, on by default; ``--no-wrench``
omits it): columns ``fx_w, fy_w, mz_w`` are the elastica's wrist reaction (the force and
the CCW moment about the wrist point that the robot applies to the shaft, world frame; the
distributed load's share and a clamp's moment included) plus Gaussian noise of
``force_noise_n`` (default 1/160 N, the ATI Gamma's resolution) and ``moment_noise_n_m``
(default 0.5 mN m, an assumption; docs/sensing.md), written into the sidecar as
``noise.force_n`` and ``noise.moment_n_m``.  Its noise is drawn last, so every other column of
a seeded session is byte-identical with or without it.

This module imports only the standard library, numpy and flexjac_truth.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import TypeVar

import numpy as np

from .catalogue import EFFECTS, MAX_SAMPLES  # noqa: F401  (re-exported)
from .config import (  # noqa: F401  (re-exported: callers import them from here)
    EI_BOUNDS_N_M2,
    FORCE_NOISE_N,
    LARGE_LOAD_RANGE,
    LENGTH_BOUNDS_M,
    MOMENT_NOISE_N_M,
    NORMAL_LOAD_RANGE,
    SessionConfig,
    SimulationError,
    resolve_effects,
)
from .elastica import solve_elastica_batch
from .paths import DIRECTION_HALF_WIDTH_RAD, configurations_of, shaft_point  # noqa: F401
from .session_files import check_writable, output_paths, write_dataset  # noqa: F401

PORT_BOX_HALF_WIDTH_M = 0.1
CHUNK = 250  # samples solved per batch (progress granularity)
CSV_COLUMNS = ("sample", "t", "x_w", "y_w", "theta_w", "x_t", "y_t", "theta_t",
               "x_p", "y_p", "fx_t", "fy_t")
WRENCH_COLUMNS = ("fx_w", "fy_w", "mz_w")  # written after CSV_COLUMNS when config.wrench
_Batch = TypeVar("_Batch")


@dataclass(frozen=True)
class Session:
    """A simulated session: recorded columns, hidden truth, metadata (all (N,) arrays)."""

    config: SessionConfig
    recorded: dict[str, np.ndarray]  # the contract's required columns
    split: np.ndarray | None  # 'train'/'test'
    truth: dict[str, np.ndarray]  # noise-free, bias-free physical state
    port_calibrated: tuple[float, float]
    direction_center_rad: float


def _wrap(angle: np.ndarray) -> np.ndarray:
    return (np.asarray(angle) + math.pi) % (2 * math.pi) - math.pi


def shaft_keywords(config: SessionConfig) -> dict:
    """The solver keywords planar and 3-D sessions share: L [m], nominal EI [N m^2] and the
    effects on the shaft (stiffness scale, distributed load [N/m], port stiffness [N/m])."""
    effects = config.effects
    return {"length": config.length_m, "ei": config.ei_n_m2,
            "stiffness_scale": effects.get("stiffness_scale") or 1.0,
            "distributed_load": effects.get("distributed_load") or 0.0,
            "port_stiffness": effects.get("port_compliance")}


def solve_in_chunks(solve_chunk: Callable[[slice], _Batch], n: int,
                    progress: Callable[[int, int], None] | None, done: int = 0,
                    total: int | None = None) -> list[_Batch]:
    """``solve_chunk`` of the samples 0..n in slices of CHUNK; ``progress(done + solved,
    total)`` (total: n unless given) after each."""
    parts = []
    for start in range(0, n, CHUNK):
        sl = slice(start, min(n, start + CHUNK))
        parts.append(solve_chunk(sl))
        if progress is not None:
            progress(done + sl.stop, n if total is None else total)
    return parts


def require_converged(converged: np.ndarray, force: np.ndarray) -> None:
    """Raise SimulationError naming the first sample without a static solution: ``converged``
    (N,) bool, ``force`` (N, 2) or (N, 3) the tip forces [N]."""
    if not converged.all():
        bad = np.flatnonzero(~converged)
        raise SimulationError(
            f"{bad.size} of {len(converged)} samples have no static equilibrium (first: sample "
            f"{bad[0]}, tip force {np.linalg.norm(force[bad[0]]):.3g} N); lower --force-max or "
            "change the effect value")


def draw_split(config: SessionConfig, rng: np.random.Generator, n: int) -> np.ndarray | None:
    """The train/test column (n,) of 'train'/'test' (test_fraction of the samples, at least one
    of each when n >= 2), or None without a split."""
    if not config.split:
        return None
    n_test = int(round(config.test_fraction * n))
    n_test = min(max(n_test, 1), n - 1) if n >= 2 else 0
    split = np.full(n, "train", dtype=object)
    split[rng.permutation(n)[:n_test]] = "test"
    return split


def _solve(config: SessionConfig, port, direction, depth, force, progress, done=0, total=None):
    """The elastica of every configuration; a dict of (N, ...) arrays of ElasticaBatch."""
    n, length, effects = len(direction), config.length_m, config.effects
    e = np.stack([np.cos(direction), np.sin(direction)], axis=1)
    wrist = port - (length - depth)[:, None] * e
    clamp = direction if "wrist_clamp" in effects else None  # the robot aims at the port
    parts = solve_in_chunks(lambda sl: solve_elastica_batch(
        wrist[sl], port, force[sl], clamp_angle=None if clamp is None else clamp[sl],
        **shaft_keywords(config)), n, progress, done, total)
    keys = ("converged", "theta_w", "theta_t", "x_t", "y_t", "port_force", "port_position",
            "wrist_force", "wrist_moment", "a", "shape_s", "shape_x", "shape_y", "shape_theta")
    out = {k: np.concatenate([getattr(part, k) for part in parts]) for k in keys}
    out["wrist"] = wrist
    require_converged(out["converged"], force)
    return out


def simulate_session(config: SessionConfig,
                     progress: Callable[[int, int], None] | None = None) -> Session:
    """Draw and solve one session; ``progress(done, total)`` is called per chunk."""
    config.validate()
    rng = np.random.default_rng(config.seed)
    n, length, effects = config.n_samples, config.length_m, config.effects
    port = rng.uniform(-PORT_BOX_HALF_WIDTH_M, PORT_BOX_HALF_WIDTH_M, 2)
    center = float(rng.uniform(-math.pi, math.pi))
    times = np.arange(n) * config.sample_period_s
    configurations = configurations_of(config, rng, center, n)
    direction, depth, force = configurations(times)
    tau = effects.get("stream_lag") or 0.0
    total = 2 * n if tau else n
    sol = _solve(config, port, direction, depth, force, progress, 0, total)
    # what the tip tracker sees: the configuration tau earlier (stream_lag), at s = L - d
    seen = sol if not tau else _solve(config, port, *configurations(times - tau), progress, n, total)
    offset = effects.get("tip_sensor_offset") or 0.0
    if offset:
        sensor_x, sensor_y, sensor_theta = shaft_point(seen, length - offset)
    else:
        sensor_x, sensor_y, sensor_theta = seen["x_t"], seen["y_t"], seen["theta_t"]
    wrist = sol["wrist"]
    theta_w, theta_t = sol["theta_w"], sol["theta_t"]
    x_t, y_t = sol["x_t"], sol["y_t"]
    port_force, port_actual = sol["port_force"], sol["port_position"]
    wrist_force = sol["wrist_force"]
    truth = {
        "t": times,
        "x_w": wrist[:, 0], "y_w": wrist[:, 1], "theta_w": _wrap(theta_w),
        "x_t": x_t, "y_t": y_t, "theta_t": _wrap(theta_t),
        "fx_t": force[:, 0], "fy_t": force[:, 1],
        "a_m": sol["a"], "fx_p": port_force[:, 0], "fy_p": port_force[:, 1],
        "x_p_actual": port_actual[:, 0], "y_p_actual": port_actual[:, 1],
        "fx_w": wrist_force[:, 0], "fy_w": wrist_force[:, 1], "m_w": sol["wrist_moment"],
        "depth_r_m": np.hypot(x_t - port_actual[:, 0], y_t - port_actual[:, 1]),
        # the pose the tip tracker sees, before its noise and bias
        "x_t_sensor": sensor_x, "y_t_sensor": sensor_y, "theta_t_sensor": _wrap(sensor_theta),
    }
    # the wrist encoder's reading: theta_w in the branch of the wrist-to-tip chord, scaled
    chord = np.arctan2(y_t - wrist[:, 1], x_t - wrist[:, 0])
    encoder = (1.0 + (effects.get("wrist_angle_scale") or 0.0)) * (chord + _wrap(theta_w - chord))
    sp, sa = config.position_noise_m, config.angle_noise_rad
    noise = {key: rng.normal(0.0, sigma, n) for key, sigma in
             (("x_w", sp), ("y_w", sp), ("theta_w", sa), ("x_t", sp), ("y_t", sp),
              ("theta_t", sa))}
    bias = effects.get("tip_angle_bias") or 0.0
    scaled = "wrist_angle_scale" in effects  # written unwrapped: the scale needs its branch
    recorded = {
        "t": times,
        "x_w": wrist[:, 0] + noise["x_w"], "y_w": wrist[:, 1] + noise["y_w"],
        "theta_w": encoder + noise["theta_w"] if scaled else _wrap(theta_w + noise["theta_w"]),
        "x_t": sensor_x + noise["x_t"], "y_t": sensor_y + noise["y_t"],
        "theta_t": _wrap(sensor_theta + bias + noise["theta_t"]),
        "x_p": np.full(n, port[0]), "y_p": np.full(n, port[1]),
        "fx_t": force[:, 0], "fy_t": force[:, 1],
    }
    split = draw_split(config, rng, n)
    if config.wrench:
        # drawn after everything else, so the other columns of a seeded session are the same
        # with or without the wrench.  The elastica's wrist reaction is the load on the shaft
        # at the wrist point: the robot's force and moment (CCW) on the shaft, the contract's
        # fx_w, fy_w, mz_w (pinned: mz_w = 0 + noise; clamped: the clamp moment).
        # A miscalibrated sensor (wrench_scale, SessionConfig.wrench_offset) reads gain * true +
        # offset; the noise is drawn as before, so only the reading's scale changes.
        sf, sm = config.force_noise_n, config.moment_noise_n_m
        gain, (ox, oy, om) = effects.get("wrench_scale") or 1.0, config.wrench_offset
        recorded["fx_w"] = gain * wrist_force[:, 0] + ox + rng.normal(0.0, sf, n)
        recorded["fy_w"] = gain * wrist_force[:, 1] + oy + rng.normal(0.0, sf, n)
        recorded["mz_w"] = gain * sol["wrist_moment"] + om + rng.normal(0.0, sm, n)
    return Session(config=config, recorded=recorded, split=split, truth=truth,
                   port_calibrated=(float(port[0]), float(port[1])),
                   direction_center_rad=center)


def write_session(session: Session, out_dir: Path, name: str,
                  overwrite: bool = False) -> tuple[Path, Path, Path]:
    """Write NAME.csv + NAME.json (the contract) and NAME.answers.json (the truth)."""
    cfg, n = session.config, session.config.n_samples
    numeric = list(CSV_COLUMNS[1:]) + (list(WRENCH_COLUMNS) if cfg.wrench else [])
    description = (f"Simulated planar instrument session: {n} static samples in time "
                   f"order, {cfg.sample_period_s:g} s apart; wrist and tip poses carry "
                   "Gaussian sensor noise" + (", and so does the wrist force/torque sensor "
                                              "(fx_w, fy_w, mz_w)." if cfg.wrench else "."))
    fields = {
        "stream_lag_s": cfg.effects.get("stream_lag") or 0.0,
        "wrist_angle_scale": cfg.effects.get("wrist_angle_scale") or 0.0,
        "wrench_gain": cfg.effects.get("wrench_scale") or 1.0,
        "wrench_offset": list(cfg.wrench_offset),
        "sample_period_s": cfg.sample_period_s,
        "path": "smooth" if cfg.smooth_path else "independent draws",
        "wrist": "clamp" if "wrist_clamp" in cfg.effects else "pin",
        "port_calibrated_m": list(session.port_calibrated),
        "direction_center_rad": session.direction_center_rad,
        "direction_half_width_rad": DIRECTION_HALF_WIDTH_RAD,
        "depth_range_fraction": [cfg.depth_min, cfg.depth_max],
        "force_range_n": list(cfg.force_range()),
    }
    return write_dataset(session, out_dir, name, overwrite, numeric=numeric,
                         description=description, fields=fields)
