"""What the 3-D pipeline's gates do to a real tracker's stream (docs/noise.md's figures).

    python tools/measure/tracker_gates.py            # this checkout's flexjac
    /path/to/other/.venv/bin/python tools/measure/tracker_gates.py   # another checkout's

Streams of tests/support/tracker_streams.py: a bent shaft (L = 0.355 m) at 200 random
configurations, Liberty-class Gaussian noise (0.76 mm, 0.15 deg per axis), then the output's
quantization (quaternions rounded to 5 or 4 decimals, float32) or a mounting roll of the tip
sensor about its tangent (3 and 5 deg).  For each stream: the rows refused (a ValueError for
the batch, or negative path codes with return_info where the checkout has them), the rows
refused for the twist (path code 10), and for the quantized streams the largest change of J
against the unquantized poses' J relative to the noise's own spread of J at that row (20
noise draws about the unquantized poses).  Then a scalar-first stream and one NaN row in 10^4.
The flexjac imported is
the interpreter's (its checkout's editable install); the streams come from this file's tree.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))  # tests.support

import flexjac  # noqa: E402
from tests.support import tracker_streams as T  # noqa: E402

N, SEEDS = 200, (1, 2, 3)


def _call(wrist, tip, length):
    """(J (N, 3, 3), codes (N,)) or the ValueError's text where the batch is refused."""
    try:
        J, info = flexjac.flexion_jacobian_3d(wrist, tip, length, return_info=True)
    except ValueError as exc:
        return None, str(exc)
    return J, np.asarray(info.path_code)


def _refused_rows(wrist, tip, length) -> int:
    """Rows refused: one call per row where the batch raises (today), else codes < 0."""
    J, codes = _call(wrist, tip, length)
    if J is not None:
        return int((codes < 0).sum())
    refused = 0
    for w, t in zip(wrist, tip):
        try:
            flexjac.flexion_jacobian_3d(w, t, length, return_info=True)
        except ValueError:
            refused += 1
    return refused


def _noise_spread(s: T.Stream, draws: int = 20) -> np.ndarray:
    """Per row, the Frobenius sd of J over ``draws`` Liberty-noise draws about the unquantized
    noisy poses: the noise of the unrounded answer, at its own configuration (where the noise
    has thrown the port estimate near the wrist, J ~ 1/a is that sensitive to both)."""
    Js = []
    for k in range(draws):
        rng = np.random.default_rng(500 + k)
        sd = np.repeat(T.LIBERTY, 3)
        w = T._noisy(s.noisy_wrist, rng.normal(size=(len(s.noisy_wrist), 6)) * sd)
        t = T._noisy(s.noisy_tip, rng.normal(size=(len(s.noisy_tip), 6)) * sd)
        J, codes = _call(w, t, s.length)
        Js.append(np.where((codes == 0)[:, None, None], J, np.nan))
    Js = np.array(Js)
    return np.sqrt(np.nanmean(np.sum((Js - np.nanmean(Js, axis=0)) ** 2, axis=(2, 3)), axis=0))


def main() -> dict:
    out: dict = {"flexjac": str(Path(flexjac.__file__).parent), "rows_per_stream": N,
                 "seeds": list(SEEDS)}
    for name, kw in (("5 decimals", {"decimals": 5}), ("4 decimals", {"decimals": 4}),
                     ("float32", {"float32": True}), ("3 deg roll", {"tip_roll": np.radians(3)}),
                     ("5 deg roll", {"tip_roll": np.radians(5)})):
        refused, twist, ratio = [], [], []
        for seed in SEEDS:
            s = T.stream(N, seed, **kw)
            refused.append(_refused_rows(s.wrist, s.tip, s.length))
            J, codes = _call(s.wrist, s.tip, s.length)
            twist.append(int((codes == 10).sum()) if J is not None else None)
            if J is not None and "roll" not in name:
                J0, c0 = _call(s.noisy_wrist, s.noisy_tip, s.length)
                both = (codes == 0) & (c0 == 0)
                dJ = np.linalg.norm(J - J0, axis=(1, 2))
                a = flexjac.estimate_3d(s.noisy_wrist, s.noisy_tip, s.length).port_arc_length
                inside = both & (a > 0.05 * s.length) & (a < 0.95 * s.length)
                r = dJ / _noise_spread(s)
                ratio.append((float(np.median(r[both])), float(np.max(r[both])),
                              float(np.max(r[inside]))))
        out[name] = {"refused_rows": refused, "twist_rows": twist,
                     # median and max over the rows with a J both ways, then the max over the
                     # rows whose unrounded port estimate is in (0.05 L, 0.95 L): nearer the
                     # wrist J ~ 1/a and the noisy answer is no answer (docs/noise.md)
                     "dJ_over_noise_spread_median_max_max_inside": (
                         [max(r[k] for r in ratio) for k in range(3)] if ratio else None)}
    s = T.stream(50, 7)
    sf = [0, 1, 2, 6, 3, 4, 5]
    J, codes = _call(s.wrist[:, sf], s.tip[:, sf], s.length)
    out["scalar first"] = (codes if isinstance(codes, str) else
                           f"not refused: path codes {sorted(set(codes.tolist()))}")
    s = T.stream(100, 8, noise=None)
    w, t = np.tile(s.wrist, (100, 1)), np.tile(s.tip, (100, 1))
    w[4321, 2] = np.nan
    J, codes = _call(w, t, s.length)
    out["one NaN row in 10^4"] = (codes if isinstance(codes, str) else
                                  {"flagged": int((codes < 0).sum()),
                                   "answers": int(np.isfinite(J).all(axis=(1, 2)).sum())})
    return out


if __name__ == "__main__":
    print(json.dumps(main(), indent=1))
