"""``stream_lag``: the tip tracker's stream lags the wrist's by a constant time tau.

Each recorded tip pose belongs to the configuration a time tau earlier
(shared/spec/dataset.md).  That configuration is not recorded: it lies between
rows, so it is interpolated from them, linearly in the time column ``t``
(tau in s) or, without one, in the row index (tau in samples, rows in time
order).  Rows whose t - tau falls before the first row take the first row's
configuration (and after the last, the last's): the ends are held, not
extrapolated.

Why this is not in the generated code: every other effect is a function of one
row (derive/effects/effects.py, compiled per row); a lag couples each row to its
neighbours, so it is applied here, on the inputs of the per-row model, once,
for both `flexjac diagnose` (flexjac.diagnose.candidates.Evaluator) and
:meth:`flexjac.effects.model.EffectModel.predict`.
"""

from __future__ import annotations

import numpy as np


def times(t: np.ndarray | None, n: int) -> np.ndarray:
    """The time axis of ``n`` rows: ``t`` (s) if given, else the row index (samples)."""
    return np.arange(n, dtype=float) if t is None else np.asarray(t, dtype=float)


def lagged(columns: np.ndarray, t: np.ndarray | None, tau: float,
           angles: tuple[int, ...] = ()) -> np.ndarray:
    """The per-row quantities ``columns`` (N, k) at the times t_i - tau (N, k).

    Linear interpolation in ``t`` (s; None: the row index, tau in samples); the
    columns listed in ``angles`` (rad) are unwrapped along the rows first, so an
    angle crossing +-pi interpolates through the short way.
    """
    columns = np.asarray(columns, dtype=float)
    if tau == 0 or len(columns) < 2:
        return columns
    axis = times(t, len(columns))
    values = columns.copy()
    for j in angles:
        values[:, j] = np.unwrap(values[:, j])
    at = axis - tau
    return np.stack([np.interp(at, axis, values[:, j]) for j in range(values.shape[1])], axis=1)


def lagged_inputs(wrist: np.ndarray, port: np.ndarray, force: np.ndarray, t: np.ndarray | None,
                  tau: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(wrist pose (N, 3), port (N, 2), tip force (N, 2)) of the configuration each recorded
    tip pose belongs to: the rows' inputs at t - tau (:func:`lagged`); inputs of one row
    broadcast over the ``len(wrist)`` rows first."""
    n = max(len(wrist), len(port), len(force))
    stacked = np.c_[np.broadcast_to(wrist, (n, 3)), np.broadcast_to(port, (n, 2)),
                    np.broadcast_to(force, (n, 2))]
    out = lagged(stacked, t, tau, angles=(2,))
    return (np.ascontiguousarray(out[:, :3]), np.ascontiguousarray(out[:, 3:5]),
            np.ascontiguousarray(out[:, 5:7]))


def combine(tip_source: np.ndarray, wrist_source: np.ndarray) -> np.ndarray:
    """Predictions (N, >= 4: tip pose, wrist angle, ...) of the lagged configuration with the
    wrist angle (column 3) of the unlagged one: the wrist stream is not late."""
    out = np.array(tip_source, dtype=float, copy=True)
    out[:, 3] = wrist_source[:, 3]
    return out


__all__ = ["combine", "lagged", "lagged_inputs", "times"]
