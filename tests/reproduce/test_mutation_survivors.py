"""Survivors of `make mutation-sample` in reproduce/, each killed here by a check of the stated
behaviour (docs/testing.md, "## Mutation")."""

from __future__ import annotations

import numpy as np

from flexjac.reproduce.noise import convergent_bands


def test_a_value_equal_to_the_threshold_is_not_convergent():
    """convergent_bands promises the intervals where values < threshold (strict): a grid point
    exactly at the threshold, between two above it, is no band; just below it, one is."""
    grid = np.array([0.0, 0.5, 1.0])
    assert convergent_bands(grid, np.array([2.0, 1.0, 2.0])) == []
    bands = convergent_bands(grid, np.array([2.0, np.nextafter(1.0, 0.0), 2.0]))
    assert len(bands) == 1 and bands[0][0] <= 0.5 <= bands[0][1]


def test_the_depth_grid_runs_from_lo_to_hi_inclusive_in_steps_of_step():
    """depth_grid promises r/L from lo to hi inclusive in steps of ``step``: 0.05, 0.06, ...,
    0.95 by default (91 depths), no extra point squeezed in."""
    from flexjac.reproduce.run import depth_grid

    grid = depth_grid()
    assert len(grid) == 91 and grid[0] == 0.05 and grid[-1] == 0.95
    np.testing.assert_allclose(np.diff(grid), 0.01, rtol=1e-9)
    assert len(depth_grid(0.1, 0.0, 1.0)) == 11


def test_lift_without_a_roll_is_the_planar_plane():
    """lift's default roll_rad is 0: the lifted configurations bend in the world x-y plane
    (binormal +z) and equal those lifted with roll_rad=0.0 given explicitly."""
    from flexjac.reproduce.geometry import configurations_at_depths
    from flexjac.reproduce.threed.geometry3d import lift

    planar = configurations_at_depths(np.array([0.4, 0.8]))
    default, explicit = lift(planar), lift(planar, roll_rad=0.0)
    for name in ("wrist_pose", "tip_pose", "port_position", "plane_normal"):
        np.testing.assert_array_equal(getattr(default, name), getattr(explicit, name))
    np.testing.assert_allclose(default.plane_normal, np.tile([0.0, 0.0, 1.0], (2, 1)), atol=1e-15)


def test_evaluate_noise_is_the_same_whatever_its_chunk_size(monkeypatch):
    """evaluate_noise works through the N x M noisy rows in chunks of CHUNK_ROWS: every row is
    evaluated whatever the chunking (a mutation sample survivor stopped after N + M rows)."""
    from flexjac.reproduce import noise as N
    from flexjac.reproduce.geometry import configurations_at_depths, true_flexion_jacobian

    config = configurations_at_depths(np.array([0.4, 0.6, 0.8]))
    jt = true_flexion_jacobian(config)
    u = np.random.default_rng(3).uniform(-1, 1, (4, 6))
    hw = N.LIBERTY.half_widths(config.length)
    whole = N.evaluate_noise(config, jt, hw, u)
    monkeypatch.setattr(N, "CHUNK_ROWS", 4)
    chunked = N.evaluate_noise(config, jt, hw, u)
    assert np.isfinite(whole.motion_error).all()
    for name in ("motion_error", "port_force_error", "port_position_error", "resolved"):
        np.testing.assert_array_equal(getattr(chunked, name), getattr(whole, name))


def test_fig6_3d_out_of_plane_gains_are_one_minus_length_over_lever_arm():
    """fig6_3d's out-of-plane gains: 1 - L/a about the true port (a its arc length) and
    1 - L/d for the lever model (d the wrist-to-port distance), at every depth."""
    from flexjac.reproduce.threed.geometry3d import configurations_3d
    from flexjac.reproduce.threed.studies3d import fig6_3d

    grid = np.array([0.5, 0.8])
    cols = fig6_3d(grid).columns
    cfg = configurations_3d(grid)
    d = np.linalg.norm(cfg.port_position - cfg.wrist_pose[:, :3], axis=1)
    np.testing.assert_allclose(cols["out_of_plane_gain_lever"], 1 - cfg.length / d, rtol=1e-12)
    np.testing.assert_allclose(cols["out_of_plane_gain_true"], 1 - cfg.length / cfg.port_arc_length,
                               rtol=1e-12)


def test_fig6_pivots_the_shaft_by_the_documented_0_1_rad():
    """docs/reproduction.md: fig. 6's ray port comes from poses of the shaft pivoting rigidly about
    the port by +-0.1 rad; the figure's summary records that half-angle and the ray count 5."""
    from flexjac.reproduce.figures import fig6_rigid_comparison

    summary = fig6_rigid_comparison(np.array([0.3, 0.5, 0.8])).summary
    assert (summary["pivot_half_angle_rad"], summary["n_rays"]) == (0.1, 5)


def test_the_3d_optimiser_reports_every_fifth_depth_and_the_last():
    """worst_case's progress: one line per fifth of the depths (every 2nd of 10) and one for
    the last, so a person watching sees it finish ('depth 10/10'), never a line per depth."""
    from flexjac.reproduce.noise import LIBERTY
    from flexjac.reproduce.threed import noise3d as N
    from flexjac.reproduce.threed.geometry3d import configurations_3d

    config = configurations_3d(np.linspace(0.6, 0.8, 10))
    said: list[str] = []
    N.worst_case(config, N.true_jacobian(config), N.half_widths(LIBERTY, 0.355), n_random=4,
                 n_starts=1, max_iter=1, rng=np.random.default_rng(0), progress=said.append,
                 label="t")
    assert said == [f"t: optimiser, depth {i}/10" for i in (1, 3, 5, 7, 9, 10)]


def test_fig6_3d_out_of_plane_error_is_the_lever_gain_against_the_true_one():
    """fig6_3d's motion_error_out_of_plane_*: the lever's error for a motion out of the bending
    plane, |1 - g_true / g_lever| with g = b.J b (b the plane normal): the true gain is
    1 - L/a, the lever's 1 - L/d (docs/model-3d.md, section 4), for either load held."""
    from flexjac.reproduce.threed.geometry3d import configurations_3d
    from flexjac.reproduce.threed.studies3d import fig6_3d

    grid = np.array([0.45, 0.6, 0.8])
    cols = fig6_3d(grid).columns
    cfg = configurations_3d(grid)
    d = np.linalg.norm(cfg.port_position - cfg.wrist_pose[:, :3], axis=1)
    expect = np.abs(1 - (1 - cfg.length / cfg.port_arc_length) / (1 - cfg.length / d))
    for tag in ("fp", "ft"):
        np.testing.assert_allclose(cols[f"motion_error_out_of_plane_{tag}_fixed"], expect, rtol=1e-9)
    assert (expect > 0).all() and (expect < 0.01).all()  # small, and not the ~1 of g_true / g_lever
