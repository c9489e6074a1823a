"""The 3-D gates fit a real tracker's stream (docs/noise.md, "The gates").

User promises checked on generated noisy tracker streams (tests/support/tracker_streams.py:
Liberty-class noise, 0.76 mm and 0.15 deg per axis, then the tracker's output):

- a quaternion as trackers print it (4 or 5 decimals) or store it (float32) is never refused,
  and the J it gives is within the noise of the unrounded poses' J;
- within QUATERNION_NORM_TOL (1e-3) a quaternion is divided by its norm (J is the unit
  quaternion's to rounding), beyond it the row is refused with the argument, row and columns;
- a roll of a sensor about its tangent (a mounting roll) is refused in no row: J does not
  depend on it (the twist gate is retired, the twist is still reported);
- quaternions given scalar first are refused with a message that says so, correct ones never;
- one bad row does not fail a batch: with return_info it is that row's code and reason, the
  other rows are the clean batch's answers; without it the error names the first bad row and
  the count.

Frames: world; J[i, j] = d p_tip[i] / d p_wrist[j].
"""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import flexjac
from flexjac.threed import api
from tests.support import tracker_streams as T
from tools.measure.tracker_gates import _noise_spread

TOL = api._decide().QUATERNION_NORM_TOL


def _codes(w, t, L, **kw):
    J, info = flexjac.flexion_jacobian_3d(w, t, L, return_info=True, **kw)
    return J, np.asarray(info.path_code), info


@pytest.mark.parametrize("kw", [{"decimals": 4}, {"decimals": 5}, {"float32": True}],
                         ids=["4-decimals", "5-decimals", "float32"])
@pytest.mark.parametrize("seed", [1, 2])
def test_quantized_quaternions_are_never_refused_and_J_stays_within_the_noise(kw, seed):
    """Liberty-noisy poses, their quaternions rounded (4, 5 decimals) or the poses float32: no
    row refused (today: 189 of 200 at 5 decimals, every row at 4); J against the unrounded
    poses' J, relative to the spread of J under the tracker's noise at that configuration (20
    draws): median below 1 %, and below 25 % in every row whose port estimate is in
    (0.05 L, 0.95 L) (nearer the wrist J ~ 1/a: the noise alone makes that answer meaningless).
    Rounding to d decimals moves a component by <= 0.5 10^-d, against the noise's 2.6e-3 rad."""
    s = T.stream(200, seed, **kw)
    J, codes, _ = _codes(s.wrist, s.tip, s.length)
    assert (codes >= 0).all()
    J0, c0, _ = _codes(s.noisy_wrist, s.noisy_tip, s.length)
    both = (codes == 0) & (c0 == 0)
    assert both.mean() > 0.9
    a = flexjac.estimate_3d(s.noisy_wrist, s.noisy_tip, s.length).port_arc_length
    inside = both & (a > 0.05 * s.length) & (a < 0.95 * s.length)
    ratio = np.linalg.norm(J - J0, axis=(1, 2)) / _noise_spread(s)
    assert np.median(ratio[both]) < 0.01
    assert ratio[inside].max() < 0.25
    if "float32" in kw:
        assert ratio[both].max() < 0.05


@settings(max_examples=25, deadline=None)
@given(scale_w=st.floats(1 - 0.99e-3, 1 + 0.99e-3), scale_t=st.floats(1 - 0.99e-3, 1 + 0.99e-3),
       seed=st.integers(0, 50))
def test_a_quaternion_within_the_tolerance_is_renormalized(scale_w, scale_t, seed):
    """Any norm within 1e-3 of 1, on either pose: J, W and the estimate are the unit
    quaternions' (1e-12 relative), on the single call and in a batch (the SIMD loop hands the
    row to the checked entry point, which divides by the norm).  Today a norm of 1 + 5e-7 moved J
    by 9e-5 relative and 1 + 2e-6 was refused."""
    w, t = T.bent_shaft(1, seed)
    ws, ts = w.copy(), t.copy()
    ws[:, 3:] *= scale_w
    ts[:, 3:] *= scale_t
    L = T.L
    J = flexjac.flexion_jacobian_3d(w[0], t[0], L)
    np.testing.assert_allclose(flexjac.flexion_jacobian_3d(ws[0], ts[0], L), J, rtol=1e-12, atol=1e-12)
    Jb = flexjac.flexion_jacobian_3d(np.tile(ws, (300, 1)), np.tile(ts, (300, 1)), L)
    np.testing.assert_allclose(Jb, np.broadcast_to(J, Jb.shape), rtol=1e-11, atol=1e-11)
    np.testing.assert_allclose(flexjac.orientation_jacobian(ws[0], ts[0], L),
                               flexjac.orientation_jacobian(w[0], t[0], L), rtol=1e-12, atol=1e-12)
    e, e1 = flexjac.estimate_3d(ws[0], ts[0], L), flexjac.estimate_3d(w[0], t[0], L)
    assert e.port_arc_length == pytest.approx(float(e1.port_arc_length), rel=1e-12)
    np.testing.assert_allclose(e.port_position, e1.port_position, atol=1e-12)


def test_a_quaternion_beyond_the_tolerance_is_refused_naming_the_row():
    """Norm 1 + 2e-3 (no tracker's rounding: 4 decimals move it by <= 1e-4): the plain call
    raises naming the argument, row, columns and the norm; with return_info it is that row's
    refusal code (-7, tip) and reason, the other rows answered."""
    s = T.stream(5, 3, noise=None)
    tip = s.tip.copy()
    tip[2, 3:] *= 1 + 2 * TOL
    with pytest.raises(ValueError, match=r"tip_pose row 2, columns 3-6 .*norm 1\.00"):
        flexjac.flexion_jacobian_3d(s.wrist, tip, s.length)
    with pytest.raises(ValueError, match=r"tip_pose columns 3-6 .*norm"):
        flexjac.flexion_jacobian_3d(s.wrist[2], tip[2], s.length)
    J, codes, info = _codes(s.wrist, tip, s.length)
    assert list(codes) == [0, 0, -7, 0, 0] and not info.valid[2]
    assert "norm" in info.reasons[2] and np.isnan(J[2]).all() and np.isfinite(J[[0, 1, 3, 4]]).all()


@pytest.mark.parametrize("deg", [3.0, 5.0, 30.0, 179.0])
def test_a_mounting_roll_is_refused_in_no_row(deg):
    """The tip sensor turned about its own +z by a fixed angle (a mounting roll): the same path
    codes and J (1e-12) as without it, in every row of a noisy stream (today 71-78 % of rows
    lose J at 3 deg, every row at 5 deg: the twist gate, 0.05 rad); the twist reads the roll."""
    s = T.stream(200, 4)
    rolled = T.rolled(s.tip, np.radians(deg))
    J0, c0, _ = _codes(s.wrist, s.tip, s.length)
    J, codes, info = _codes(s.wrist, rolled, s.length)
    assert not (codes == api._decide().TWIST).any()
    np.testing.assert_array_equal(codes, c0)
    ok = codes == 0
    np.testing.assert_allclose(J[ok], J0[ok], rtol=1e-12, atol=1e-9)
    est0 = flexjac.estimate_3d(s.wrist, s.tip, s.length)
    dtwist = np.angle(np.exp(1j * (info.estimate.twist - est0.twist)))
    np.testing.assert_allclose(dtwist[ok], np.radians(deg), atol=1e-9)


def test_scalar_first_quaternions_are_refused_with_a_message_that_says_so():
    """(qw, qx, qy, qz) given where (qx, qy, qz, qw) is expected: today NaN J (path codes 5, 8);
    now a ValueError naming the arguments and the fix, with return_info too, batch and single."""
    s = T.stream(50, 7)
    sf = [0, 1, 2, 6, 3, 4, 5]
    for kw in ({}, {"return_info": True}):
        with pytest.raises(ValueError, match=r"wrist_pose and tip_pose columns 3-6 look scalar first"):
            flexjac.flexion_jacobian_3d(s.wrist[:, sf], s.tip[:, sf], s.length, **kw)
    with pytest.raises(ValueError, match=r"tip_pose columns 3-6 look scalar first .*scalar last"):
        flexjac.flexion_jacobian_3d(s.wrist, s.tip[:, sf], s.length)
    with pytest.raises(ValueError, match="scalar first"):
        flexjac.estimate_3d(s.wrist[:, sf], s.tip[:, sf], s.length)


@settings(max_examples=15, deadline=None)
@given(seed=st.integers(0, 10_000), force=st.sampled_from([0.0, 3.0, 40.0]))
def test_correct_quaternions_are_never_called_scalar_first(seed, force):
    """Scalar-last poses of straight (lever / no-port rows), bent and strongly bent shafts with
    noise, one row turned around (tip behind): flagged rows, never the scalar-first error."""
    s = T.stream(30, seed, force=force)
    tip = s.tip.copy()
    tip[0, 3:] = -tip[0, [4, 3, 6, 5]] * [1, -1, 1, -1]  # some other rotation: a flagged row
    J, codes, _ = _codes(s.wrist, tip, s.length)
    assert len(codes) == 30


def test_one_nan_row_in_ten_thousand_is_one_flagged_row_and_9999_answers():
    """A glitch in a log: one NaN in 10^4 rows.  With return_info: one row with code -4 (its
    reason says Inf or NaN) and NaN J, the 9,999 others finite and the clean batch's J; without
    it the ValueError names the argument, the row and the column (today the batch raised with
    return_info too), and with two bad rows their count."""
    s = T.stream(100, 8, noise=None)
    w, t = np.tile(s.wrist, (100, 1)), np.tile(s.tip, (100, 1))
    clean = flexjac.flexion_jacobian_3d(w, t, s.length)
    w[4321, 2] = np.nan
    J, codes, info = _codes(w, t, s.length)
    assert np.flatnonzero(codes != 0).tolist() == [4321] and codes[4321] == -4
    assert "NaN" in info.reasons[4321] and not info.valid[4321]
    assert np.isnan(J[4321]).all() and np.isfinite(np.delete(J, 4321, axis=0)).all()
    np.testing.assert_allclose(np.delete(J, 4321, axis=0), np.delete(clean, 4321, axis=0),
                               rtol=1e-13, atol=1e-13)
    assert np.isnan(info.estimate.port_arc_length[4321])
    with pytest.raises(ValueError, match=r"wrist_pose: non-finite value nan at row 4321, column 2$"):
        flexjac.flexion_jacobian_3d(w, t, s.length)
    t[7000, 5] *= 2
    with pytest.raises(ValueError, match=r"row 4321, column 2 \(2 rows refused"):
        flexjac.flexion_jacobian_3d(w, t, s.length)


def test_every_row_problem_is_that_rows_code_with_return_info():
    """Row by row: a NaN port_hint row (-4), wrist and tip coinciding (-5), a wrist quaternion
    beyond the tolerance (-6), a tip one (-7); every other row answered; single configurations
    likewise (code, valid False, NaN J and estimate) instead of a ValueError."""
    s = T.stream(6, 9, noise=None)
    w, t = s.wrist.copy(), s.tip.copy()
    hint = (w[:, :3] + t[:, :3]) / 2
    hint[1] = np.nan
    t[2, :3] = w[2, :3]
    w[3, 3:] *= 1.01
    t[4, 3:] *= 0.99
    J, codes, info = _codes(w, t, s.length, port_hint=hint)
    assert list(codes[1:5]) == [-4, -5, -6, -7] and codes[0] >= 0 and codes[5] >= 0
    assert list(info.valid) == [True, False, False, False, False, True]
    assert np.isnan(J[1:5]).all() and np.isfinite(J[[0, 5]]).all()
    with pytest.raises(ValueError, match="port_hint"):
        flexjac.flexion_jacobian_3d(w, t, s.length, port_hint=hint)
    Jk, info1 = flexjac.flexion_jacobian_3d(w[3], t[3], s.length, return_info=True)
    assert info1.path_code == -6 and not info1.valid and np.isnan(Jk).all()
    assert np.isnan(info1.estimate.port_arc_length) and "norm" in info1.reasons


def test_a_3d_sidecar_declares_the_tracker_noise(tmp_path):
    """A 3-D session's sidecar naming a preset: the session's tracker_noise is that
    TrackerNoise (the noise= a caller passes), its numbers (position_m, orientation_rad) filled
    from the preset for the tools that read them; its own orientation_rad overrides it."""
    import json

    from flexjac.dataset.threed import load_dataset_3d
    from tests.dataset.test_threed import _write

    path = _write(tmp_path)
    meta = {"length_m": 0.355, "ei_n_m2": 1.15, "noise": {"preset": "aurora"}}
    path.with_suffix(".json").write_text(json.dumps(meta))
    ds = load_dataset_3d(path)
    assert ds.tracker_noise == flexjac.TrackerNoise.preset("aurora")
    assert ds.noise["position_m"] == 0.48e-3 and ds.noise["orientation_rad"] == pytest.approx(np.radians(0.3))
    meta["noise"] = {"preset": "aurora", "orientation_rad": 0.001}
    path.with_suffix(".json").write_text(json.dumps(meta))
    assert load_dataset_3d(path).tracker_noise == flexjac.TrackerNoise(0.48e-3, 0.001)
