"""Which sensing gives eq. (4) the larger convergent region (flexjac.reproduce.sensing): the
study writes its figure, CSV and JSON keys, and its findings hold on a coarse grid: the wrist
wrench + port converge wherever the endpoint poses do and beyond, a worse port calibration
raises the worst case, and the closed loop of (b) agrees with the metric."""

from __future__ import annotations

import json

import numpy as np

from flexjac.reproduce import sensing
from flexjac.reproduce.plots import PLOTTERS
from flexjac.reproduce.run import _jsonable


def test_sensing_study_writes_its_figure_csv_and_keys(tmp_path):
    grid = np.array([0.02, 0.3, 0.5, 0.7, 0.8, 0.97])
    curves, loop = sensing.sensing_study(grid, port_errors_m=(0.0, 1e-3, 4e-3), bisection_steps=3,
                                         closed_loop_steps=6)
    for data in (curves, loop):
        assert PLOTTERS[data.name](data, tmp_path / f"{data.name}.png").stat().st_size > 10_000
        header = data.write_csv(tmp_path / f"{data.name}.csv").read_text().splitlines()[0]
        assert header.split(",")[0] in ("r_over_length", "step")
    s = json.loads(json.dumps(_jsonable(curves.summary)))
    assert set(s["setups"]) == {"a", "b", "c"}
    assert s["force_sensor"] == {"model": "ATI Gamma SI-32-2.5", "force_resolution_n": 1 / 160}
    assert s["port_calibration_m"] == 1e-3 and s["tracker"]["angle_noise_rad"] == 0.0026
    for key in ("port_error_sweep", "ei_error_sweep", "comparison", "closed_loop_b",
                "cheaper_force_sensor"):
        assert key in s
    # the wrench + port converge wherever the poses do: (a)'s band inside (b)'s
    (a_lo, a_hi), = s["setups"]["a"]["convergent_bands"]
    b = s["setups"]["b"]["convergent_bands"]
    assert any(lo <= a_lo and a_hi <= hi for lo, hi in b)
    assert s["comparison"]["b_vs_a"]["width_ratio"] > 1
    # a worse port calibration raises (b)'s worst case at every depth
    c = curves.columns
    assert np.all(c["worst_b_port0mm"] <= c["worst_b_port1mm"])
    assert np.all(c["worst_b_port1mm"] <= c["worst_b_port4mm"])
    # without the tip tracker the loop converges to the predicted tip: its error is reported
    assert 0 < s["setups"]["b"]["max_tip_prediction_error_m"] < 0.02
    assert loop.summary["agrees_with_metric"]


def test_wrench_metric_is_the_fused_estimate_at_the_box_vertices():
    """The worst case of (b) at one depth recomputed by hand: the wrist pose, the force and the
    port offset to each vertex, fused, ||I - J Jhat^-1|| (eqs. 15-16) against the true J."""
    import flexjac
    from flexjac.reproduce.geometry import configurations_at_depths, true_flexion_jacobian

    cfg = configurations_at_depths([0.6])
    hw = sensing.half_widths(cfg.length, sensing.GAMMA_FORCE_N, 1e-3)
    meas = sensing.measurements(cfg)
    worst = 0.0
    for u in np.array(np.meshgrid(*[[-1, 1]] * 7)).reshape(7, -1).T:
        off = u * np.concatenate([hw["wrist_pose"], hw["wrist_wrench"], hw["port_position"]])
        est = flexjac.fuse(cfg.length, sensing.EI_N_M2, noise=sensing._noise(hw),
                           wrist_pose=meas["wrist_pose"][0] + off[:3],
                           wrist_wrench=meas["wrist_wrench"][0] + [*off[3:5], 0.0],
                           port_position=meas["port_position"][0] + off[5:])
        worst = max(worst, flexjac.motion_error(true_flexion_jacobian(cfg)[0], est.jacobian))
    assert sensing.worst_case([0.6], "b")[0] == np.float64(worst) or np.isclose(
        sensing.worst_case([0.6], "b")[0], worst, rtol=1e-9)
