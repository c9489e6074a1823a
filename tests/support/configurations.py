"""Random bent configurations made by the paper's forward model, and a relative comparison
per row (the ``bent`` fixture of tests/conftest.py draws from here)."""

from __future__ import annotations

import numpy as np

import flexjac


def bent_configurations(n: int, seed: int = 0, *, force_range=(0.5, 10.0), depth=(0.15, 0.85)):
    """Random configurations satisfying the paper's model exactly.

    Returns a dict: wrist_pose (n,3), tip_pose (n,3), port (n,2), length (scalar),
    port_arc_length (n,), port_force_over_ei (n,).  The port is fixed, the
    wrist is at a random direction and distance d = r_w (depth of the wrist
    side) from it, F_p/EI random in magnitude and sign.
    """
    rng = np.random.default_rng(seed)
    length = 0.355
    d = rng.uniform(*depth, n) * length
    ang = rng.uniform(-np.pi, np.pi, n)
    port = rng.uniform(-0.05, 0.05, (n, 2))
    wrist = port - d[:, None] * np.c_[np.cos(ang), np.sin(ang)]
    force = rng.choice([-1.0, 1.0], n) * rng.uniform(*force_range, n)
    fw = flexjac.forward(wrist, port, length, port_force_over_ei=force)
    return {
        "wrist_pose": np.c_[wrist, fw.wrist_angle],
        "tip_pose": fw.tip_pose,
        "port": port,
        "length": length,
        "port_arc_length": fw.port_arc_length,
        "port_force_over_ei": force,
    }


def assert_close_rel(actual, expected, rtol, what=""):
    """|actual - expected| <= rtol * max(|expected| per row, tiny): relative to the row's scale."""
    actual, expected = np.atleast_2d(actual), np.atleast_2d(expected)
    scale = np.maximum(np.abs(expected).max(axis=-1, keepdims=True), 1e-300)
    err = np.abs(actual - expected) / scale
    worst = np.unravel_index(np.argmax(err), err.shape)
    assert err.max() <= rtol, f"{what}: relative error {err.max():.3g} at {worst}"
