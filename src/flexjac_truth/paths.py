"""How a simulated session moves, and where on the shaft its tip tracker sits.

Samples are either independent draws (the default: each sample's shaft direction, depth
and tip force drawn afresh) or a smooth path in time (sessions with ``stream_lag``:
a lag is a shift along the path, so consecutive samples must be nearby
configurations).  :func:`shaft_point` reads an elastica solution at any arc length
(``tip_sensor_offset``).  Imports only the standard library, numpy and flexjac_truth.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    from .config import SessionConfig

#: times [s] (n,) -> (shaft direction [rad] (n,), depth [m] (n,), tip force [N] (n, 2))
Configurations = Callable[[np.ndarray], tuple[np.ndarray, np.ndarray, np.ndarray]]

DIRECTION_HALF_WIDTH_RAD = 0.5
PERIODS_S = (4.0, 20.0)  # the smooth path's sinusoid periods


def _smooth(rng: np.random.Generator):
    """A smooth random function of time with values in [-1, 1]: three sinusoids."""
    periods = rng.uniform(*PERIODS_S, 3)
    phases = rng.uniform(0, 2 * math.pi, 3)
    weights = rng.uniform(0.5, 1.0, 3)

    def g(t: np.ndarray) -> np.ndarray:
        waves = np.sin(2 * math.pi * np.asarray(t)[:, None] / periods + phases)
        return waves @ weights / weights.sum()

    return g


def configurations_of(config: SessionConfig, rng: np.random.Generator, center: float,
                      n: int) -> Configurations:
    """f(times) -> (direction rad, depth m, tip force (n, 2) N) of the session's samples:
    independent draws per sample (times only count them), or a smooth path in time."""
    length = config.length_m
    f_low, f_high = config.force_range()
    if not config.smooth_path:  # the draws in a fixed order: a seeded session depends on it
        direction = center + rng.uniform(-DIRECTION_HALF_WIDTH_RAD, DIRECTION_HALF_WIDTH_RAD, n)
        depth = rng.uniform(config.depth_min, config.depth_max, n) * length
        f_angle = rng.uniform(0, 2 * math.pi, n)
        f_mag = rng.uniform(f_low, f_high, n)

        def draws(times):
            return direction, depth, f_mag[:, None] * np.stack([np.cos(f_angle), np.sin(f_angle)], 1)
        return draws
    g_dir, g_depth, g_angle, g_mag = (_smooth(rng) for _ in range(4))
    f_angle0 = rng.uniform(0, 2 * math.pi)
    mid, half = (config.depth_min + config.depth_max) / 2, (config.depth_max - config.depth_min) / 2

    def path(times):
        f_angle = f_angle0 + math.pi * g_angle(times)
        f_mag = (f_low + f_high) / 2 + (f_high - f_low) / 2 * g_mag(times)
        return (center + DIRECTION_HALF_WIDTH_RAD * g_dir(times), (mid + half * g_depth(times)) * length,
                f_mag[:, None] * np.stack([np.cos(f_angle), np.sin(f_angle)], axis=1))
    return path


def shaft_point(sol: dict, s: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(x, y, theta) of every solution's shaft at arc length ``s`` (m): cubic Hermite
    positions (the nodes' tangents are the derivatives), tangents linear between nodes."""
    nodes = sol["shape_s"]
    rows = np.arange(len(nodes))
    i = np.clip((nodes <= s).sum(axis=1) - 1, 0, nodes.shape[1] - 2)
    s0, s1 = nodes[rows, i], nodes[rows, i + 1]
    h = s1 - s0
    u = np.where(h > 0, (s - s0) / np.where(h > 0, h, 1.0), 0.0)
    th0, th1 = sol["shape_theta"][rows, i], sol["shape_theta"][rows, i + 1]
    h00, h10, h01, h11 = 2 * u**3 - 3 * u**2 + 1, u**3 - 2 * u**2 + u, -2 * u**3 + 3 * u**2, u**3 - u**2
    x = (h00 * sol["shape_x"][rows, i] + h10 * h * np.cos(th0)
         + h01 * sol["shape_x"][rows, i + 1] + h11 * h * np.cos(th1))
    y = (h00 * sol["shape_y"][rows, i] + h10 * h * np.sin(th0)
         + h01 * sol["shape_y"][rows, i + 1] + h11 * h * np.sin(th1))
    return x, y, th0 + u * (th1 - th0)
