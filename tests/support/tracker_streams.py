"""Noisy tracker streams for the 3-D pipeline: what a real electromagnetic tracker delivers.

A stream is N rows of (wrist_pose, tip_pose) of one bent shaft (the forward model,
flexjac.forward_3d, at random depths and load planes), with a sensor's noise
(flexjac.TrackerNoise: position in world axes, orientation as a rotation vector in world
axes, Gaussian), then what the tracker's output does to the numbers: quaternions rounded to
a number of decimals (its ASCII output) or stored as float32, and a fixed mounting roll of a
sensor about its own +z (the shaft tangent).  Used by tests/threed/test_tracker_gates.py and
tools/measure/tracker_gates.py (the figures of docs/noise.md).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

import flexjac
from flexjac._runtime import quaternion as Q

L = 0.355


@dataclass(frozen=True)
class Stream:
    wrist: np.ndarray  # (N, 7) as the tracker outputs them
    tip: np.ndarray
    exact_wrist: np.ndarray  # (N, 7) noise-free (the forward model's)
    exact_tip: np.ndarray
    noisy_wrist: np.ndarray  # (N, 7) with noise, before rounding/roll (float64 unit quaternions)
    noisy_tip: np.ndarray
    length: float


def _noisy(pose: np.ndarray, err: np.ndarray) -> np.ndarray:
    """pose (N, 7) with the error (N, 6): position + err[:3], orientation exp(err[3:]) R."""
    out = pose.copy()
    out[:, :3] += err[:, :3]
    out[:, 3:] = Q.multiply(Q.from_rotvec(err[:, 3:]), pose[:, 3:])
    return out


def rolled(pose: np.ndarray, angle: float) -> np.ndarray:
    """pose with its sensor turned by ``angle`` (rad) about its own +z (a mounting roll)."""
    out = pose.copy()
    roll = Q.from_rotvec(np.tile([0.0, 0.0, angle], (len(pose), 1)))
    out[:, 3:] = Q.multiply(pose[:, 3:], roll)  # sensor-frame rotation: right multiplication
    return out


def bent_shaft(n: int, seed: int, force: float = 3.0, length: float = L) -> tuple[np.ndarray, np.ndarray]:
    """(wrist, tip) (n, 7) of a bent shaft through a port at depths 0.35-0.65 L, random planes."""
    rng = np.random.default_rng(seed)
    wrist, tip = np.empty((n, 7)), np.empty((n, 7))
    for i in range(n):
        w = rng.uniform(-0.05, 0.05, 3)
        u = rng.normal(size=3)
        port = w + rng.uniform(0.35, 0.65) * length * u / np.linalg.norm(u)
        fr = flexjac.forward_3d(w, port, rng.normal(size=3), force, length,
                                wrist_roll=rng.uniform(-3, 3))
        wrist[i], tip[i] = fr.wrist_pose, fr.tip_pose
    return wrist, tip


#: The Liberty's published RMS figures (flexjac.TrackerNoise.preset("liberty")): m, rad.
LIBERTY = (0.76e-3, np.radians(0.15))


def stream(n: int = 200, seed: int = 0, noise=LIBERTY,
           decimals: int | None = None, float32: bool = False, tip_roll: float = 0.0,
           force: float = 3.0) -> Stream:
    """A tracker stream of ``n`` rows (see the module docstring).  ``noise``: a
    flexjac.TrackerNoise or preset name, (position sd m, orientation sd rad), or None."""
    wrist, tip = bent_shaft(n, seed, force)
    rng = np.random.default_rng(seed + 10_000)
    if noise is None:
        nw, nt = wrist.copy(), tip.copy()
    elif isinstance(noise, tuple):  # (position sd m, orientation sd rad), isotropic: a checkout
        sd = np.repeat(noise, 3)     # without flexjac.TrackerNoise draws the same numbers
        nw = _noisy(wrist, rng.normal(size=(n, 6)) * sd)
        nt = _noisy(tip, rng.normal(size=(n, 6)) * sd)
    else:
        tn = flexjac.TrackerNoise.preset(noise) if isinstance(noise, str) else noise
        nw = _noisy(wrist, tn.sample(n, rng, "wrist"))
        nt = _noisy(tip, tn.sample(n, rng, "tip"))
    ow, ot = nw.copy(), rolled(nt, tip_roll) if tip_roll else nt.copy()
    if decimals is not None:
        ow[:, 3:], ot[:, 3:] = np.round(ow[:, 3:], decimals), np.round(ot[:, 3:], decimals)
    if float32:
        ow, ot = ow.astype(np.float32), ot.astype(np.float32)
    return Stream(ow, ot, wrist, tip, nw, nt, L)
