"""Reproduce the paper's evaluation (Figs. 6-10, the Discussion's Liberty band, eq. (4) in
closed loop) and put the numbers beside the paper's claims.

``run_reproduction(out_dir)`` writes, for every figure, ``<name>.png`` and
``<name>.csv`` into out_dir, and returns (and optionally writes as JSON)
the key numbers.  ``flexjac reproduce`` and ``make demo`` call it.  See
docs/reproduction.md for the figures beside the paper's claims.
"""

from __future__ import annotations

import json
import time
from collections.abc import Callable
from pathlib import Path

import numpy as np

from flexjac.reproduce import figures as F
from flexjac.reproduce import studies as S
from flexjac.reproduce.geometry import PAPER_FORCE_SIGN, PAPER_LENGTH_M, PAPER_TIP_FORCE_OVER_EI
from flexjac.reproduce.noise import LIBERTY

__all__ = ["depth_grid", "run_reproduction"]


def depth_grid(step: float = 0.01, lo: float = 0.05, hi: float = 0.95) -> np.ndarray:
    """Insertion depths r/L from lo to hi inclusive in steps of ``step``."""
    n = int(round((hi - lo) / step)) + 1
    return np.round(np.linspace(lo, hi, n), 12)


def _jsonable(obj):
    """Numbers as plain floats, non-finite ones as null (JSON has no inf)."""
    if isinstance(obj, dict):
        return {str(k): _jsonable(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple, np.ndarray)):
        return [_jsonable(v) for v in obj]
    if isinstance(obj, (bool, np.bool_)):
        return bool(obj)
    if isinstance(obj, (int, np.integer)):
        return int(obj)
    if isinstance(obj, (float, np.floating)):
        return float(obj) if np.isfinite(obj) else None
    return obj


def finished(summary: dict, t0: float, json_path) -> dict:
    """The summary with its run time (s, since ``t0``) as plain JSON types, also written to
    ``json_path`` unless that is None."""
    summary = _jsonable({**summary, "runtime_s": time.perf_counter() - t0})
    if json_path is not None:
        from flexjac._runtime.outputs import write_text

        Path(json_path).parent.mkdir(parents=True, exist_ok=True)
        write_text(json_path, json.dumps(summary, indent=1))
    return summary


def run_reproduction(out_dir, json_path=None, progress: Callable[[str], None] | None = print, *,
                     quick: bool = False, seed: int = 7) -> dict:
    """Run the whole evaluation; PNG + CSV per figure into out_dir; return the key numbers.

    out_dir: folder (created).  json_path: where to write the summary (None:
    not written).  progress: receives one line per stage (None: silent).
    quick: a coarse grid (r/L step 0.05) and small sample counts, for tests.
    Non-finite numbers (||G|| = inf: unresolvable noise) are null in the JSON.
    """
    say = progress or (lambda _msg: None)
    t0 = time.perf_counter()
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    grid = depth_grid(0.05 if quick else 0.01)
    n_random = 200 if quick else 2000
    counts = (10, 100, 1000) if quick else (10, 100, 1000, 10000)
    force = PAPER_FORCE_SIGN * PAPER_TIP_FORCE_OVER_EI

    def stamp(msg):
        say(f"[{time.perf_counter() - t0:5.1f} s] {msg}")

    data: list[F.FigureData] = []
    stamp("fig6: rigid lever controller vs flexion model")
    data.append(F.fig6_rigid_comparison(grid))
    stamp(f"fig7: worst case over the noise box, {len(grid)} depths x {len(F.FIG7_LEVELS)} levels")
    study = F.noise_study(grid, n_random=n_random, seed=seed, progress=stamp,
                          optimize=True, n_starts=2 if quick else 3)
    fig7 = F.fig7_motion_error(grid, study)
    data += [fig7, F.fig8_force_estimate(grid, study), F.fig9_port_estimate(grid, study)]
    stamp("fig7: sampling study")
    sampling = S.sampling_study(grid, counts, repeats=2 if quick else 3, progress=stamp)
    stamp("fig7: rotation study")
    rotation = S.rotation_study(grid, np.linspace(0, np.pi / 2, 5 if quick else 13),
                                n_random=200 if quick else 2000)
    data += [sampling, rotation]
    stamp("fig10: effect of L and F_t/EI")
    data.append(F.fig10_length_and_force(grid, n_random=100 if quick else 500, progress=stamp))
    stamp("closed loop, eq. (4)")
    data.append(S.closed_loop_study())
    from flexjac.reproduce import sensing

    stamp("sensing: endpoint poses vs wrist wrench + port vs all fused (docs/sensing.md)")
    errors = (0.0, 4e-3) if quick else sensing.PORT_ERRORS_M
    sensing_data = sensing.sensing_study(sensing.depth_grid(0.08 if quick else 0.01), progress=stamp,
                                         port_errors_m=errors, bisection_steps=4 if quick else 20,
                                         closed_loop_steps=8 if quick else 20)
    data += list(sensing_data)

    from flexjac.reproduce.plots import PLOTTERS

    files = {}
    for d in data:
        stamp(f"writing {d.name}.png and {d.name}.csv")
        files[d.name] = {"csv": str(d.write_csv(out / f"{d.name}.csv")),
                         "png": str(PLOTTERS[d.name](d, out / f"{d.name}.png"))}

    by_name = {d.name: d for d in data}
    band = S.liberty_band(grid)
    lib_fig7 = next(lv for lv in fig7.summary["levels"]
                    if (lv["position_noise_over_length"], lv["angle_noise_rad"])
                    == (LIBERTY.position_over_length, LIBERTY.angle_rad))
    summary = {
        "parameters": {"length_m": PAPER_LENGTH_M, "tip_force_over_ei_magnitude": PAPER_TIP_FORCE_OVER_EI,
                       "tip_force_over_ei_flexjac_sign": force,
                       "force_direction": "F_t and F_w along -y_m (paper, Sec. V)",
                       "geometry": "port at the origin, noise-free wrist-to-tip chord along world +x",
                       "r_over_length_grid": [float(grid[0]), float(grid[-1]), len(grid)],
                       "random_interior_samples": n_random, "seed": seed, "quick": quick},
        "liberty": {
            "position_noise_over_length": LIBERTY.position_over_length,
            "angle_noise_rad": LIBERTY.angle_rad,
            "worst_case": "vertices",
            "min_r_over_length": band["min_r_over_length"],
            "min_motion_error": band["min_motion_error"],
            "convergent_bands": band["convergent_bands"],
            "paper_band": list(S.PAPER_LIBERTY_BAND),
            "paper_min_r_over_length": S.PAPER_MIN_R_OVER_LENGTH,
            "max_at_vertex_fraction": lib_fig7["max_at_vertex_fraction"],
            "max_optimizer_gain": lib_fig7["max_optimizer_gain"],
            "convergent_bands_random_interior": lib_fig7["convergent_bands_random_sampling"],
            "random_sampling": sampling.summary["per_count"],
            "rotation": rotation.summary["per_angle"],
            "rotation_lower_edge_range": rotation.summary["lower_edge_range"],
            "rotation_upper_edge_range": rotation.summary["upper_edge_range"],
        },
        "cantilever": S.cantilever(),
        "fig6": by_name["fig6"].summary,
        "fig7": fig7.summary,
        "fig8": by_name["fig8"].summary,
        "fig9": by_name["fig9"].summary,
        "fig10": by_name["fig10"].summary,
        "closed_loop": by_name["closed_loop"].summary,
        "sensing": by_name["sensing"].summary,
        "files": files,
    }
    summary = finished(summary, t0, json_path)
    lib = summary["liberty"]
    sens = summary["sensing"]["setups"]
    stamp("sensing bands (r/L): " + "; ".join(f"{v['label']} {v['convergent_bands']}"
                                               for v in sens.values()))
    stamp(f"done: Liberty band (vertices) {lib['convergent_bands']}, minimum "
          f"{lib['min_motion_error']:.3f} at r/L = {lib['min_r_over_length']:.3f} "
          f"(paper: 0.55-0.85, minimum near 0.7)")
    return summary
