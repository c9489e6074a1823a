"""Helpers of the diagnose tests (not a test module): sessions hiding a fault that no effect
of the catalogue describes (issue 11, "diagnosis in an open world").

The answers stay here, in tests/: the code under test never sees how a session was made.
Each fault is applied to a session of the truth simulator (flexjac_truth, an elastica
with a pinned wrist and a rigid port at small loads, tests/support/diagnose_sessions.py): the
physics is the catalogue's plain case, what is recorded is not.

- ``tip_position_bias``: the tip tracker reads every position a constant world-frame
  offset (b_x, b_y) off (a miscalibrated tracker base);
- ``tip_position_scale``: the tip tracker reads positions (1 + e) times their distance
  from its origin (the world origin): a scale error of the tracker;
- ``port_offset``: the port is a constant distance d beside where it was calibrated, normal
  to the session's mean shaft direction (the elastica goes through the true port, the
  file records the calibrated one);
- ``tip_angle_gain``: the tip angle is read (1 + e) times its departure from the session's
  mean shaft direction (an encoder scale error about its zero);
- ``lateral_load`` (physics): a uniform load q along world +x, across the catalogue's
  gravity load (world -y): a tracker frame tilted against gravity, or tissue drag.  The
  elastica of flexjac_truth carries a load along -y only, so the session is solved in a
  frame turned by -90 degrees and turned back; the recorded columns keep the session's
  own noise draws.

- ``tapered_ei`` (physics, new mechanics): the shaft's bending stiffness varies along it,
  EI(s) = EI (1 + g (1/2 - s / L)) (a shaft thicker at the wrist than at the tip, its mean
  the nominal EI): the compliance each row sees depends on where the port and the load
  sit along the shaft, which no constant stiffness scale follows.  The session is re-solved
  by flexjac_truth's elastica with that stiffness profile (its ``ei_profile``).

None is a catalogue effect (nor the tip sensor offset, stream lag or wrist angle scale
that are becoming ones).  Each is sized by its *gap*: the RMS of what the fault moves the
recorded tip pose away from the paper's model (noise-free inputs) over the noise floor,
the larger of position and angle.
"""

from __future__ import annotations

import math
from dataclasses import replace
from pathlib import Path

import numpy as np

from flexjac.diagnose.candidates import Candidate, Evaluator, Rows
from flexjac_truth.elastica import solve_elastica_batch
from flexjac_truth.sessions import simulate_session, write_session
from tests.support import diagnose_sessions as D

FAULTS = ("tip_position_bias", "tip_position_scale", "port_offset", "tip_angle_gain", "lateral_load",
          "tapered_ei")
#: a reference amplitude per fault (m, -, m, -, q L^3 / EI, g), scaled to the wanted gap
REFERENCE = {"tip_position_bias": 1e-3, "tip_position_scale": 5e-3, "port_offset": 1e-3,
             "tip_angle_gain": 0.01, "lateral_load": 0.05, "tapered_ei": 0.5}
#: |g| of the taper stays below it (EI(s) > 0 with a margin: 1/4 to 7/4 of the nominal)
MAX_TAPER = 1.5
PHYSICS = ("lateral_load", "tapered_ei")
#: the taper a tapered_ei session is drawn for (its noise and load scaled to the gap wanted)
TAPER_DESIGN = 1.0


def lateral(cfg, q_scaled: float, wrist_xy, port, force) -> dict:
    """Tip pose and wrist angle of the elastica under a uniform load q = q_scaled EI / L^3
    along world +x: solved where that load is the simulator's -y, p' = (y, -x), and turned
    back, p = (-y', x'), theta = theta' + pi / 2."""
    def turn(p):
        p = np.atleast_2d(p)
        return np.c_[p[:, 1], -p[:, 0]]

    q = q_scaled * cfg.ei_n_m2 / cfg.length_m**3
    sol = solve_elastica_batch(turn(wrist_xy), turn(port), turn(force), length=cfg.length_m,
                               ei=cfg.ei_n_m2, distributed_load=q)
    assert sol.converged.all()
    return {"x_t": -sol.y_t, "y_t": sol.x_t, "theta_t": _wrap(sol.theta_t + math.pi / 2),
            "theta_w": _wrap(sol.theta_w + math.pi / 2)}


def taper(g: float):
    """The EI multiplier of the tapered shaft, w(s / L) = 1 + g (1/2 - s / L) (its mean 1)."""
    return lambda u: 1.0 + g * (0.5 - u)


def tapered(cfg, g: float, wrist_xy, port, force) -> dict:
    """Tip pose and wrist angle of the elastica with the tapered stiffness (pinned wrist,
    rigid port, no distributed load: the plain case the sessions are made in)."""
    sol = solve_elastica_batch(wrist_xy, port, force, length=cfg.length_m, ei=cfg.ei_n_m2,
                               ei_profile=taper(g))
    assert sol.converged.all()
    return {"x_t": sol.x_t, "y_t": sol.y_t, "theta_t": sol.theta_t, "theta_w": sol.theta_w}


def _physics(session, fault: str, amplitude: float) -> dict:
    t, r = session.truth, session.recorded
    solve = lateral if fault == "lateral_load" else tapered
    return solve(session.config, amplitude, np.c_[t["x_w"], t["y_w"]], np.c_[r["x_p"], r["y_p"]],
                 np.c_[r["fx_t"], r["fy_t"]])


def _physics_session(session, fault: str, amplitude: float):
    """``session`` re-solved with the physics fault; recorded = new truth + the same noise."""
    t, r = session.truth, session.recorded
    new = _physics(session, fault, amplitude)
    truth = {**t, **new}
    recorded = dict(r)
    for key in ("x_t", "y_t"):
        recorded[key] = new[key] + (r[key] - t[key])
    for key in ("theta_t", "theta_w"):
        recorded[key] = _wrap(new[key] + _wrap(r[key] - t[key]))
    return replace(session, truth=truth, recorded=recorded)


def _wrap(a):
    return (np.asarray(a) + math.pi) % (2 * math.pi) - math.pi


def _center(session) -> float:
    return session.direction_center_rad


def apply(session, fault: str, amplitude: float, columns: dict) -> dict:
    """``columns`` (the recorded ones, or the noise-free truth in the same names) with the
    fault of size ``amplitude`` applied; the port columns are the calibrated port."""
    out = {k: np.array(v, dtype=float, copy=True) for k, v in columns.items()}
    c = _center(session)
    normal = np.array([-math.sin(c), math.cos(c)])
    if fault == "tip_position_bias":
        out["x_t"] += amplitude * math.cos(c + 0.7)
        out["y_t"] += amplitude * math.sin(c + 0.7)
    elif fault == "tip_position_scale":
        out["x_t"] *= 1.0 + amplitude
        out["y_t"] *= 1.0 + amplitude
    elif fault == "port_offset":  # the file's port is the calibrated one, off the true port
        out["x_p"] = out["x_p"] - amplitude * normal[0]
        out["y_p"] = out["y_p"] - amplitude * normal[1]
    elif fault == "tip_angle_gain":
        out["theta_t"] = _wrap(out["theta_t"] + amplitude * _wrap(out["theta_t"] - c))
    else:
        raise ValueError(f"unknown fault {fault!r}")
    return out


def _noise_free(session) -> dict:
    t, r = session.truth, session.recorded
    return {"x_w": t["x_w"], "y_w": t["y_w"], "theta_w": t["theta_w"], "x_t": t["x_t"],
            "y_t": t["y_t"], "theta_t": t["theta_t"], "x_p": r["x_p"], "y_p": r["y_p"],
            "fx_t": r["fx_t"], "fy_t": r["fy_t"]}


def _rows(cols: dict, cfg) -> Rows:
    return Rows(np.c_[cols["x_w"], cols["y_w"], cols["theta_w"]], np.c_[cols["x_p"], cols["y_p"]],
                np.c_[cols["fx_t"], cols["fy_t"]], np.c_[cols["x_t"], cols["y_t"], cols["theta_t"]],
                cfg.length_m, cfg.ei_n_m2)


def gap(session, fault: str, amplitude: float) -> float:
    """The fault's gap: RMS of the paper model's residual on the noise-free faulted record
    over the noise floor, max of position and angle."""
    if fault in PHYSICS:
        cols = _noise_free(_physics_session(session, fault, amplitude))
    else:
        cols = apply(session, fault, amplitude, _noise_free(session))
    r, _ = Evaluator(_rows(cols, session.config)).residual(Candidate())
    fp, fa = D.floors(session)
    return max(math.sqrt(np.mean(r[:, 0] ** 2 + r[:, 1] ** 2)) / fp, math.sqrt(np.mean(r[:, 2] ** 2)) / fa)


def sized(session, fault: str, target: float) -> float:
    """The amplitude whose gap is ``target`` (linear in the amplitude: one correction pass)."""
    amp = REFERENCE[fault]
    for _ in range(2):
        amp *= target / gap(session, fault, amp)
        if fault == "tapered_ei":
            amp = float(np.clip(amp, -MAX_TAPER, MAX_TAPER))
    return amp


def faulty_session(seed: int, fault: str, target: float, n_samples: int = 400):
    """(session with the fault in its recorded columns, amplitude, gap): a random small-load
    "none" session (diagnose_sessions.random_config) and the fault sized to ``target``."""
    cfg = D.random_config(seed, n_samples=n_samples)
    session = simulate_session(cfg)
    if fault == "tapered_ei":  # a taper bends little at the sessions' small loads: see below
        session = _taper_scaled(cfg, session, target)
    amp = sized(session, fault, target)
    if fault in PHYSICS:
        faulted = _physics_session(session, fault, amp)
    else:
        faulted = replace(session, recorded=apply(session, fault, amp, session.recorded))
    return faulted, amp, gap(session, fault, amp)


def _taper_scaled(cfg, session, target: float):
    """The session redrawn so that a taper of g = TAPER_DESIGN reaches the gap ``target``:
    at the sessions' small loads it moves the tip by less than the floor.  A taper's gap grows
    like F / sigma, the elastica's departure (large_deflection, a catalogue effect) like
    F^3 / sigma: the noise is scaled by G^-1.5 and the force by G^-0.5 (G the gap wanted over
    the gap at the session's own noise and load), which keeps the departure's gap where it
    was (a more precise tracker, a gentler load)."""
    G = target / gap(session, "tapered_ei", TAPER_DESIGN)
    if G <= 1.0:
        return session
    cfg = D.scale_load(D.random_config(cfg.seed, n_samples=cfg.n_samples, noise_scale=G ** -1.5),
                       G ** -0.5)
    return simulate_session(cfg)


def write(session, folder: Path, name: str = "session") -> Path:
    csv_path, _, _ = write_session(session, folder, name, overwrite=True)
    return csv_path


def oracle_rms(session, fault: str, amplitude: float, test: np.ndarray) -> dict:
    """Held-out RMS the true generating model leaves (the elastica through the true port,
    fed the recorded noisy wrist, the fault applied to its prediction)."""
    cfg, r = session.config, session.recorded
    port = np.c_[r["x_p"], r["y_p"]]
    if fault in PHYSICS:
        solve = lateral if fault == "lateral_load" else tapered
        pred = solve(cfg, amplitude, np.c_[r["x_w"], r["y_w"]], port, np.c_[r["fx_t"], r["fy_t"]])
        dx, dy = r["x_t"] - pred["x_t"], r["y_t"] - pred["y_t"]
        da = _wrap(r["theta_t"] - pred["theta_t"])
        return {"tip_position_rms_m": float(np.sqrt(np.mean(dx[test] ** 2 + dy[test] ** 2))),
                "tip_angle_rms_rad": float(np.sqrt(np.mean(da[test] ** 2)))}
    if fault == "port_offset":  # the truth went through the true port
        c = _center(session)
        port = port + amplitude * np.array([-math.sin(c), math.cos(c)])
    sol = solve_elastica_batch(np.c_[r["x_w"], r["y_w"]], port, np.c_[r["fx_t"], r["fy_t"]],
                               length=cfg.length_m, ei=cfg.ei_n_m2)
    pred = {"x_t": sol.x_t, "y_t": sol.y_t, "theta_t": sol.theta_t, "x_p": r["x_p"], "y_p": r["y_p"]}
    if fault != "port_offset":
        pred = apply(session, fault, amplitude, pred)
    dx, dy = r["x_t"] - pred["x_t"], r["y_t"] - pred["y_t"]
    da = _wrap(r["theta_t"] - pred["theta_t"])
    return {"tip_position_rms_m": float(np.sqrt(np.mean(dx[test] ** 2 + dy[test] ** 2))),
            "tip_angle_rms_rad": float(np.sqrt(np.mean(da[test] ** 2)))}
