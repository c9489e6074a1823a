"""The paper's evaluation in 3-D (``flexjac reproduce --3d``).

``run_reproduction_3d(out_dir)`` writes ``<name>.png`` and ``<name>.csv`` for every figure of
PLOTTERS_3D into out_dir and returns (and optionally writes as JSON) the key numbers, each
beside the planar study's.  See docs/reproduction-3d.md.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from pathlib import Path

import numpy as np

__all__ = ["FIGURES_3D", "run_reproduction_3d"]

#: The figures written (PNG + CSV each), in order.
FIGURES_3D = ("fig7_3d", "fig7_3d_orientation", "fig6_3d", "fig9_3d", "closed_loop_3d")


def run_reproduction_3d(out_dir, json_path=None, progress: Callable[[str], None] | None = print,
                        *, quick: bool = False, seed: int = 7) -> dict:
    """Run the 3-D evaluation; PNG + CSV per figure into out_dir; return the key numbers.

    out_dir: folder (created).  json_path: where to write the summary (None: not written).
    progress: one line per stage (None: silent).  quick: a coarse grid (r/L step 0.1), few
    samples and orientations, a short optimiser (seconds; for tests).  Non-finite numbers are
    null in the JSON.
    """
    from flexjac.reproduce.geometry import PAPER_FORCE_SIGN, PAPER_LENGTH_M, PAPER_TIP_FORCE_OVER_EI
    from flexjac.reproduce.noise import LIBERTY
    from flexjac.reproduce.run import depth_grid, finished
    from flexjac.reproduce.threed import studies3d as S
    from flexjac.reproduce.threed.plots3d import PLOTTERS_3D

    say = progress or (lambda _msg: None)
    t0 = time.perf_counter()

    def stamp(msg):
        say(f"[{time.perf_counter() - t0:5.1f} s] {msg}")

    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    grid = depth_grid(0.1 if quick else 0.01)
    coarse = depth_grid(0.2, 0.3, 0.9) if quick else depth_grid(0.02)
    n_random = 50 if quick else 2000
    fig7, fig9_cols = S.fig7_3d(grid, n_random=n_random, n_starts=1 if quick else 3,
                                max_iter=5 if quick else 40, seed=seed,
                                bisection_steps=6 if quick else 30, progress=stamp)
    stamp("fig9_3d: the port estimate")
    fig9 = S.fig9_3d(grid, fig9_cols, n_random=n_random, seed=seed)
    stamp("fig6_3d: the lever")
    fig6 = S.fig6_3d(grid)
    stamp(f"orientation of the bending plane ({len(coarse)} depths per orientation)")
    orient = S.orientation_study(coarse, np.linspace(0, np.pi / 2, 2 if quick else 7),
                                 chords=({"cube_diagonal": (1.0, 1.0, 1.0)}
                                         if quick else S.ORIENTATION_CHORDS),
                                 bisection_steps=4 if quick else 16, progress=stamp)
    stamp("closed loop, eq. (4) in 3-D")
    loop = S.closed_loop_3d(n_steps=8 if quick else 25)
    data = [fig7, orient, fig6, fig9, loop]
    files = {}
    for d in data:
        stamp(f"writing {d.name}.png and {d.name}.csv")
        files[d.name] = {"csv": str(d.write_csv(out / f"{d.name}.csv")),
                         "png": str(PLOTTERS_3D[d.name](d, out / f"{d.name}.png"))}
    summary = {
        "parameters": {"length_m": PAPER_LENGTH_M,
                       "tip_force_over_ei_flexjac_sign": PAPER_FORCE_SIGN * PAPER_TIP_FORCE_OVER_EI,
                       "geometry": "the planar study's (port at the origin, chord along +x) "
                                   "in the world x-y plane (b = +z) unless turned",
                       "noise_axes": "x, y, z, rotation about x, y, z (world) of wrist and tip",
                       "position_noise_over_length": LIBERTY.position_over_length,
                       "angle_noise_rad": LIBERTY.angle_rad,
                       "r_over_length_grid": [float(grid[0]), float(grid[-1]), len(grid)],
                       "orientation_grid": [float(coarse[0]), float(coarse[-1]), len(coarse)],
                       "random_interior_samples": n_random, "seed": seed, "quick": quick,
                       "model": "flexjac.threed (the generated 3-D pipeline)"},
        "liberty_3d": fig7.summary,
        "orientation": orient.summary,
        "fig6_3d": fig6.summary,
        "fig9_3d": fig9.summary,
        "closed_loop_3d": loop.summary,
        "files": files,
    }
    summary = finished(summary, t0, json_path)
    lib = summary["liberty_3d"]
    stamp(f"done: 3-D Liberty band (4096 vertices) {lib['convergent_bands']}, minimum "
          f"{lib['min_motion_error']:.3f}; planar {lib['planar']['convergent_bands']}; "
          f"closed loop agrees: {summary['closed_loop_3d']['all_agree_with_metric']}")
    return summary
