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

import csv
import json
import math
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .catalogue import EFFECTS, MAX_SAMPLES  # noqa: F401  (re-exported)
from .elastica import solve_elastica_batch
from .paths import DIRECTION_HALF_WIDTH_RAD, configurations_of, shaft_point  # noqa: F401

# default F L^2 / EI: small enough that the elastica's departure from the small-deflection
# beam stays ~1/100 of the noise floor, so that a `none` session is "nothing significant
# beyond sensor noise" as the contract says (at 0.3 it reached ~0.1 and diagnose named
# large_deflection in 1-5 of 20 sessions; docs/diagnose.md)
NORMAL_LOAD_RANGE = (0.03, 0.1)
LARGE_LOAD_RANGE = (1.0, 2.5)  # F L^2 / EI for large_deflection
PORT_BOX_HALF_WIDTH_M = 0.1
CHUNK = 250  # samples solved per batch (progress granularity)
CSV_COLUMNS = ("sample", "t", "x_w", "y_w", "theta_w", "x_t", "y_t", "theta_t",
               "x_p", "y_p", "fx_t", "fy_t")
WRENCH_COLUMNS = ("fx_w", "fy_w", "mz_w")  # written after CSV_COLUMNS when config.wrench
# the wrist F/T sensor's default noise (docs/sensing.md): the force resolution of the ATI
# Gamma SI-32-2.5, 1/160 N; the moment figure is the project's stated assumption, 0.5 mN m
FORCE_NOISE_N = 1.0 / 160.0
MOMENT_NOISE_N_M = 5e-4


# as flexjac.dataset's bounds (this module imports no flexjac): a dataset written here loads
LENGTH_BOUNDS_M = (1e-6, 1e3)
EI_BOUNDS_N_M2 = (1e-15, 1e12)


class SimulationError(ValueError):
    """A bad simulation request or an unsolvable session (a user mistake)."""


def resolve_effects(pairs: list[tuple[str, float | None]]) -> dict[str, float | None]:
    """Validate (name, value) pairs; fill defaults.  Returns name -> value (None if none)."""
    resolved: dict[str, float | None] = {}
    for name, value in pairs:
        if name not in EFFECTS:
            raise SimulationError(
                f"unknown effect {name!r} (expected one of: {', '.join(EFFECTS)})")
        if name in resolved:
            raise SimulationError(f"effect {name!r} given twice")
        spec = EFFECTS[name]
        if spec is None:
            if value is not None:
                raise SimulationError(f"effect {name!r} takes no --value")
            resolved[name] = None
            continue
        value = spec[1] if value is None else float(value)
        if not math.isfinite(value):
            raise SimulationError(f"--value for {name!r} must be a finite number")
        if name in ("stiffness_scale", "port_compliance") and value <= 0:
            raise SimulationError(f"--value for {name!r} must be > 0, got {value:g}")
        if name == "tip_sensor_offset" and value < 0:
            raise SimulationError(f"--value for {name!r} must be >= 0 m, got {value:g}")
        if name == "wrist_angle_scale" and not -0.5 < value < 0.5:
            raise SimulationError(f"--value for {name!r} must lie in (-0.5, 0.5), got {value:g}")
        resolved[name] = value
    if not resolved:
        resolved["none"] = None
    if "none" in resolved and len(resolved) > 1:
        raise SimulationError("effect 'none' cannot be combined with other effects")
    return resolved


@dataclass(frozen=True)
class SessionConfig:
    """What to simulate.  Lengths m, angles rad, forces N, EI N m^2."""

    n_samples: int
    seed: int
    effects: dict[str, float | None] = field(default_factory=lambda: {"none": None})
    length_m: float = 0.355
    ei_n_m2: float = 1.15
    depth_min: float = 0.2  # insertion depth r / L
    depth_max: float = 0.8
    force_min: float | None = None  # None: from NORMAL_/LARGE_LOAD_RANGE
    force_max: float | None = None
    position_noise_m: float = 3e-4
    angle_noise_rad: float = 2e-3
    split: bool = True
    test_fraction: float = 0.3
    sample_period_s: float = 0.05  # dt of the t column
    smooth: bool | None = None  # a smooth path in time; None: only with stream_lag
    wrench: bool = True  # write the wrist F/T sensor's fx_w, fy_w, mz_w
    force_noise_n: float = FORCE_NOISE_N
    moment_noise_n_m: float = MOMENT_NOISE_N_M

    @property
    def smooth_path(self) -> bool:
        return ("stream_lag" in self.effects) if self.smooth is None else bool(self.smooth)

    def force_range(self) -> tuple[float, float]:
        """Tip force magnitude range [N] actually used."""
        table = LARGE_LOAD_RANGE if "large_deflection" in self.effects else NORMAL_LOAD_RANGE
        scale = self.ei_n_m2 / self.length_m**2
        low = table[0] * scale if self.force_min is None else self.force_min
        high = table[1] * scale if self.force_max is None else self.force_max
        return low, high

    def validate(self) -> None:
        """Raise SimulationError for inconsistent or unusable options (each names its option).

        Every number must be finite, and L and EI within the bounds the dataset loader
        accepts (flexjac.dataset.LENGTH_BOUNDS_M, EI_BOUNDS_N_M2), checked before anything
        is computed from them (EI / L^2 divided by zero for --length 0)."""
        numbers = [("--length", self.length_m), ("--ei", self.ei_n_m2),
                   ("--depth-min", self.depth_min), ("--depth-max", self.depth_max),
                   ("--force-min", self.force_min), ("--force-max", self.force_max),
                   ("--position-noise", self.position_noise_m),
                   ("--angle-noise", self.angle_noise_rad),
                   ("--force-noise", self.force_noise_n), ("--moment-noise", self.moment_noise_n_m)]
        for option, value in numbers:
            if value is not None and not math.isfinite(value):
                raise SimulationError(f"{option} must be a finite number, got {value}")
        checks = [
            (self.n_samples >= 1, f"--samples must be >= 1, got {self.n_samples}"),
            (self.n_samples <= MAX_SAMPLES,
             f"--samples must be <= {MAX_SAMPLES} (a 212 MB file), got {self.n_samples}"),
            (self.seed >= 0, f"--seed must be >= 0, got {self.seed}"),
            (LENGTH_BOUNDS_M[0] <= self.length_m <= LENGTH_BOUNDS_M[1],
             f"--length must lie in [{LENGTH_BOUNDS_M[0]:g}, {LENGTH_BOUNDS_M[1]:g}] m, "
             f"got {self.length_m:g}"),
            (EI_BOUNDS_N_M2[0] <= self.ei_n_m2 <= EI_BOUNDS_N_M2[1],
             f"--ei must lie in [{EI_BOUNDS_N_M2[0]:g}, {EI_BOUNDS_N_M2[1]:g}] N m^2, "
             f"got {self.ei_n_m2:g}"),
            (0 < self.depth_min <= self.depth_max < 1,
             "need 0 < --depth-min <= --depth-max < 1 (fractions of the length)"),
            (self.position_noise_m >= 0 and self.angle_noise_rad >= 0
             and self.force_noise_n >= 0 and self.moment_noise_n_m >= 0,
             "noise standard deviations must be >= 0"),
            (math.isfinite(self.sample_period_s) and self.sample_period_s > 0,
             f"the sample period must be > 0 s, got {self.sample_period_s}"),
            ((self.effects.get("tip_sensor_offset") or 0.0) < self.length_m / 2,
             "--value for 'tip_sensor_offset' must be below half the --length"),
        ]
        for ok, message in checks:
            if not ok:
                raise SimulationError(message)
        low, high = self.force_range()
        if not 0 <= low <= high:
            raise SimulationError(f"need 0 <= --force-min <= --force-max, got {low:g} and "
                                  f"{high:g} N")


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


def _solve(config: SessionConfig, port, direction, depth, force, progress, done=0, total=None):
    """The elastica of every configuration; a dict of (N, ...) arrays of ElasticaBatch."""
    n, length, effects = len(direction), config.length_m, config.effects
    total = n if total is None else total
    e = np.stack([np.cos(direction), np.sin(direction)], axis=1)
    wrist = port - (length - depth)[:, None] * e
    clamp = direction if "wrist_clamp" in effects else None  # the robot aims at the port
    parts = []
    for start in range(0, n, CHUNK):
        sl = slice(start, min(n, start + CHUNK))
        parts.append(solve_elastica_batch(
            wrist[sl], port, force[sl], length=length, ei=config.ei_n_m2,
            stiffness_scale=effects.get("stiffness_scale") or 1.0,
            clamp_angle=None if clamp is None else clamp[sl],
            distributed_load=effects.get("distributed_load") or 0.0,
            port_stiffness=effects.get("port_compliance")))
        if progress is not None:
            progress(done + sl.stop, total)
    keys = ("converged", "theta_w", "theta_t", "x_t", "y_t", "port_force", "port_position",
            "wrist_force", "wrist_moment", "a", "shape_s", "shape_x", "shape_y", "shape_theta")
    out = {k: np.concatenate([getattr(part, k) for part in parts]) for k in keys}
    out["wrist"] = wrist
    if not out["converged"].all():
        bad = np.flatnonzero(~out["converged"])
        raise SimulationError(
            f"{bad.size} of {n} samples have no static equilibrium (first: sample {bad[0]}, "
            f"tip force {np.hypot(*force[bad[0]]):.3g} N); lower --force-max or change the "
            "effect value")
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
    split = None
    if config.split:
        n_test = int(round(config.test_fraction * n))
        n_test = min(max(n_test, 1), n - 1) if n >= 2 else 0
        split = np.full(n, "train", dtype=object)
        split[rng.permutation(n)[:n_test]] = "test"
    if config.wrench:
        # drawn after everything else, so the other columns of a seeded session are the same
        # with or without the wrench.  The elastica's wrist reaction is the load on the shaft
        # at the wrist point: the robot's force and moment (CCW) on the shaft, the contract's
        # fx_w, fy_w, mz_w (pinned: mz_w = 0 + noise; clamped: the clamp moment).
        sf, sm = config.force_noise_n, config.moment_noise_n_m
        recorded["fx_w"] = wrist_force[:, 0] + rng.normal(0.0, sf, n)
        recorded["fy_w"] = wrist_force[:, 1] + rng.normal(0.0, sf, n)
        recorded["mz_w"] = sol["wrist_moment"] + rng.normal(0.0, sm, n)
    return Session(config=config, recorded=recorded, split=split, truth=truth,
                   port_calibrated=(float(port[0]), float(port[1])),
                   direction_center_rad=center)


def output_paths(out_dir: Path, name: str) -> tuple[Path, Path, Path]:
    """(NAME.csv, NAME.json, NAME.answers.json) inside ``out_dir``."""
    out_dir = Path(out_dir)
    return (out_dir / f"{name}.csv", out_dir / f"{name}.json",
            out_dir / f"{name}.answers.json")


def write_csv(csv_path: Path, session, numeric: list[str], overwrite: bool) -> None:
    """The session's rows: sample, the ``numeric`` columns of session.recorded at full precision
    (repr), then split if there is one (never over an existing file unless ``overwrite``)."""
    csv_path.parent.mkdir(parents=True, exist_ok=True)
    columns = ["sample", *numeric] + (["split"] if session.split is not None else [])
    with open(csv_path, "w" if overwrite else "x", newline="", encoding="utf-8") as handle:
        writer = csv.writer(handle, lineterminator="\n")
        writer.writerow(columns)
        for i in range(session.config.n_samples):
            row = [str(i)] + [repr(float(session.recorded[c][i])) for c in numeric]
            if session.split is not None:
                row.append(session.split[i])
            writer.writerow(row)


def check_writable(out_dir: Path, name: str, overwrite: bool = False) -> None:
    """Raise SimulationError if the outputs cannot or must not be written."""
    out_dir = Path(out_dir)
    if not name or any(ch in name for ch in "/\\") or name in (".", ".."):
        raise SimulationError(f"--name must be a plain file name, got {name!r}")
    if out_dir.exists() and not out_dir.is_dir():
        raise SimulationError(f"--out {out_dir} exists and is not a directory")
    existing = [str(p) for p in output_paths(out_dir, name) if p.exists()]
    if existing and not overwrite:
        raise SimulationError(f"refusing to overwrite existing {', '.join(existing)}")


def sensor_noise(cfg: SessionConfig) -> dict:
    """The sidecar's noise block (planar and 3-D sessions): the poses' standard deviations, and
    the wrist force/torque sensor's where the session has one."""
    noise = {"position_m": cfg.position_noise_m, "angle_rad": cfg.angle_noise_rad}
    if cfg.wrench:
        noise.update(force_n=cfg.force_noise_n, moment_n_m=cfg.moment_noise_n_m)
    return noise


def common_answers(cfg: SessionConfig) -> dict:
    """The answer-file fields planar and 3-D sessions share: the seed, the shaft and the
    parameters of the effects both simulate (0, 1 or None where the effect is absent)."""
    return {
        "seed": cfg.seed, "n_samples": cfg.n_samples, "length_m": cfg.length_m,
        "ei_nominal_n_m2": cfg.ei_n_m2,
        "stiffness_scale": cfg.effects.get("stiffness_scale") or 1.0,
        "distributed_load_n_per_m": cfg.effects.get("distributed_load") or 0.0,
        "port_stiffness_n_per_m": cfg.effects.get("port_compliance"),
        "tip_angle_bias_rad": cfg.effects.get("tip_angle_bias") or 0.0,
        "tip_sensor_offset_m": cfg.effects.get("tip_sensor_offset") or 0.0,
    }


def write_session(session: Session, out_dir: Path, name: str,
                  overwrite: bool = False) -> tuple[Path, Path, Path]:
    """Write NAME.csv + NAME.json (the contract) and NAME.answers.json (the truth)."""
    check_writable(out_dir, name, overwrite)
    csv_path, json_path, answers_path = output_paths(out_dir, name)
    mode = "w" if overwrite else "x"
    cfg, n = session.config, session.config.n_samples
    numeric = list(CSV_COLUMNS[1:]) + (list(WRENCH_COLUMNS) if cfg.wrench else [])
    write_csv(csv_path, session, numeric, overwrite)
    sidecar = {
        "length_m": cfg.length_m, "ei_n_m2": cfg.ei_n_m2, "noise": sensor_noise(cfg),
        "description": (f"Simulated planar instrument session: {n} static samples in time "
                        f"order, {cfg.sample_period_s:g} s apart; wrist and tip poses carry "
                        "Gaussian sensor noise" + (", and so does the wrist force/torque sensor "
                                                   "(fx_w, fy_w, mz_w)." if cfg.wrench else ".")),
    }
    _write_json(json_path, sidecar, mode)
    fields = {
        **common_answers(cfg),
        "stream_lag_s": cfg.effects.get("stream_lag") or 0.0,
        "wrist_angle_scale": cfg.effects.get("wrist_angle_scale") or 0.0,
        "sample_period_s": cfg.sample_period_s,
        "path": "smooth" if cfg.smooth_path else "independent draws",
        "wrist": "clamp" if "wrist_clamp" in cfg.effects else "pin",
        "port_calibrated_m": list(session.port_calibrated),
        "direction_center_rad": session.direction_center_rad,
        "direction_half_width_rad": DIRECTION_HALF_WIDTH_RAD,
        "depth_range_fraction": [cfg.depth_min, cfg.depth_max],
        "force_range_n": list(cfg.force_range()),
        "noise": sidecar["noise"],
    }
    write_answers(answers_path, mode, csv_path.name, cfg, fields, session.truth)
    return csv_path, json_path, answers_path


def write_answers(answers_path: Path, mode: str, dataset: str, config: SessionConfig,
                  session_fields: dict, truth: dict[str, np.ndarray],
                  dimension: int | None = None) -> None:
    """NAME.answers.json (planar and 3-D sessions): the format, the dataset it answers, its
    ``dimension`` (3-D only), the simulated effects with their parameters, ``session_fields``
    (what the session was drawn from) and the ``truth`` columns; ``mode`` "x" or "w"."""
    answers: dict = {"format": "flexjac-simulation-answers/1", "dataset": dataset}
    if dimension is not None:
        answers["dimension"] = dimension
    answers["effects"] = [{"name": effect,
                           "parameter": None if EFFECTS[effect] is None else EFFECTS[effect][0],
                           "value": value} for effect, value in config.effects.items()]
    answers.update(session=session_fields, truth="@TRUTH@")
    # one compact line per truth column keeps the file small and still readable
    lines = ",\n".join(f"  {json.dumps(key)}: {json.dumps([float(v) for v in arr])}"
                        for key, arr in truth.items())
    text = json.dumps(answers, indent=1).replace('"@TRUTH@"', "{\n" + lines + "\n }")
    with open(answers_path, mode, encoding="utf-8") as handle:
        handle.write(text + "\n")


def _write_json(path: Path, payload: dict, mode: str) -> None:
    with open(path, mode, encoding="utf-8") as handle:
        json.dump(payload, handle, indent=1)
        handle.write("\n")
