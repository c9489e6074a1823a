"""Helpers of the diagnose tests (not a test module): random sessions from the truth
simulator (flexjac_truth), the size of a hidden effect in noise sigmas, and what the true
generating model leaves on the same noisy inputs.

Geometry is drawn at random (seeded): shaft length L in [0.2, 0.5] m, stiffness
EI in [0.3, 3] N m^2, the port anywhere in the simulator's +-0.1 m box, sensor
noise sigma_p in [1e-4, 5e-4] m and sigma_a in [1e-3, 4e-3] rad.  Loads are given
as F L^2 / EI, so that one range means the same bending for every shaft.
"""

from __future__ import annotations

import math
from dataclasses import replace
from pathlib import Path

import numpy as np

from flexjac.diagnose.candidates import Candidate, Evaluator, Rows
from flexjac.diagnose.noise import Noise, noise_floor, tip_covariance
from flexjac_truth.elastica import solve_elastica_batch
from flexjac_truth.sessions import SessionConfig, simulate_session, write_session

#: F L^2 / EI of the "none" sessions and of the parametric effects: the elastica departs
#: from the linear beam by < 0.1 noise floor there (measured in tests/diagnose/test_none.py)
SMALL_LOAD = (0.02, 0.25)


def random_config(seed: int, n_samples: int = 400, load=SMALL_LOAD, noise_scale: float = 1.0,
                  effects: dict | None = None) -> SessionConfig:
    """A session of random geometry and noise (module docstring); loads in F L^2 / EI."""
    rng = np.random.default_rng(10_000 + seed)
    length = float(rng.uniform(0.2, 0.5))
    ei = float(np.exp(rng.uniform(np.log(0.3), np.log(3.0))))
    scale = ei / length**2
    return SessionConfig(n_samples=n_samples, seed=seed, effects=effects or {"none": None},
                         length_m=length, ei_n_m2=ei, force_min=load[0] * scale, force_max=load[1] * scale,
                         position_noise_m=noise_scale * float(rng.uniform(1e-4, 5e-4)),
                         angle_noise_rad=noise_scale * float(rng.uniform(1e-3, 4e-3)))


def _rows(session, tip) -> Rows:
    r = session.recorded
    t = session.truth
    return Rows(np.c_[t["x_w"], t["y_w"], t["theta_w"]], np.c_[r["x_p"], r["y_p"]],
                np.c_[r["fx_t"], r["fy_t"]], tip, session.config.length_m, session.config.ei_n_m2)


def floors(session) -> tuple[float, float]:
    """Noise floor (position m, angle rad) of the paper's model at the noise-free inputs."""
    cfg = session.config
    t = session.truth
    rows = _rows(session, np.c_[t["x_t"], t["y_t"], t["theta_t"]])
    ev = Evaluator(rows)
    S, s = ev.sensitivity(Candidate())
    return noise_floor(tip_covariance(S, s, Noise(cfg.position_noise_m, cfg.angle_noise_rad, False)))


def effect_size(config: SessionConfig) -> float:
    """How many noise sigmas the hidden effects move the tip: max over position and angle
    of RMS(truth with the effects - truth without) / noise floor, noise-free inputs."""
    with_effect = simulate_session(config)
    without = simulate_session(replace(config, effects={"none": None}))
    a, b = with_effect.truth, without.truth
    bias = config.effects.get("tip_angle_bias") or 0.0
    d_pos = np.hypot(a["x_t"] - b["x_t"], a["y_t"] - b["y_t"])
    d_ang = (a["theta_t"] + bias - b["theta_t"] + math.pi) % (2 * math.pi) - math.pi
    fp, fa = floors(without)
    return max(math.sqrt(np.mean(d_pos**2)) / fp, math.sqrt(np.mean(d_ang**2)) / fa)


def departure(config: SessionConfig) -> tuple[float, float]:
    """Elastica minus the paper's linear model on noise-free "none" inputs, RMS / noise floor
    (position, angle)."""
    s = simulate_session(replace(config, effects={"none": None}))
    t = s.truth
    rows = _rows(s, np.c_[t["x_t"], t["y_t"], t["theta_t"]])
    r, _ = Evaluator(rows).residual(Candidate())
    fp, fa = floors(s)
    return math.sqrt(np.mean(r[:, 0] ** 2 + r[:, 1] ** 2)) / fp, math.sqrt(np.mean(r[:, 2] ** 2)) / fa


#: a reference value per effect, scaled by calibrate() to the wanted size
REFERENCE = {"distributed_load": 1.0, "tip_angle_bias": 0.003, "stiffness_scale": 0.9,
             "port_compliance": 5000.0}


def calibrate(config: SessionConfig, name: str, sigmas: float) -> float:
    """The value of effect ``name`` that, alone in ``config``'s session, moves the tip by
    ``sigmas`` noise sigmas (linear scaling of a reference; q scaled by EI/L^3, k by L^3/EI)."""
    load = config.ei_n_m2 / config.length_m**3
    ref = REFERENCE[name] * {"distributed_load": load,
                             "port_compliance": load * 0.355**3 / 1.15}.get(name, 1.0)
    size = effect_size(replace(config, effects={name: ref}))
    if name == "stiffness_scale":
        return 1.0 + (ref - 1.0) * sigmas / size
    if name == "port_compliance":
        return ref * size / sigmas
    return ref * sigmas / size


def write(config: SessionConfig, folder: Path, name: str = "session"):
    """Simulate and write NAME.csv / NAME.json (and the answers) into folder."""
    session = simulate_session(config)
    csv_path, _, _ = write_session(session, folder, name, overwrite=True)
    return csv_path, session


def truth_rms(session, test: np.ndarray) -> dict:
    """Held-out RMS that the true generating model (the simulator, true parameters) leaves on
    the same rows, fed the recorded (noisy) wrist pose: tip position m and angle rad."""
    cfg, r = session.config, session.recorded
    eff = cfg.effects
    clamp = r["theta_w"] if "wrist_clamp" in eff else None
    sol = solve_elastica_batch(np.c_[r["x_w"], r["y_w"]], np.c_[r["x_p"], r["y_p"]],
                               np.c_[r["fx_t"], r["fy_t"]], length=cfg.length_m, ei=cfg.ei_n_m2,
                               stiffness_scale=eff.get("stiffness_scale") or 1.0, clamp_angle=clamp,
                               distributed_load=eff.get("distributed_load") or 0.0,
                               port_stiffness=eff.get("port_compliance"))
    assert sol.converged.all()
    bias = eff.get("tip_angle_bias") or 0.0
    d_ang = (r["theta_t"] - sol.theta_t - bias + math.pi) % (2 * math.pi) - math.pi
    dx, dy = r["x_t"] - sol.x_t, r["y_t"] - sol.y_t
    return {"tip_position_rms_m": float(np.sqrt(np.mean(dx[test] ** 2 + dy[test] ** 2))),
            "tip_angle_rms_rad": float(np.sqrt(np.mean(d_ang[test] ** 2)))}


def scale_load(config: SessionConfig, factor: float) -> SessionConfig:
    """``config`` with the tip force range multiplied by ``factor``."""
    return replace(config, force_min=config.force_min * factor, force_max=config.force_max * factor)


def load_for(config: SessionConfig, name: str, sigmas: float) -> SessionConfig:
    """For an effect without parameter (wrist_clamp, large_deflection), ``config`` with the
    effect and the force range scaled so that it moves the tip by about ``sigmas`` sigmas
    (wrist_clamp grows like F, the elastica's departure like F^2; one correction pass)."""
    power = 1.0 if name == "wrist_clamp" else 2.0

    def size(cfg):
        return effect_size(cfg) if name == "wrist_clamp" else max(departure(cfg))

    cfg = replace(config, effects={name: None})
    for _ in range(2):
        cfg = scale_load(cfg, (sigmas / size(cfg)) ** (1.0 / power))
    return cfg
