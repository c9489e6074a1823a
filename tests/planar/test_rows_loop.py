"""The rows loop of the SIMD batch (generated/paper/c/flexjac_batch.c,
``flexjac_batch_flexion_jacobian_rows``): the loop a J-only batch from Python runs, on the
caller's (N, 3) pose rows and straight into J's (N, 2, 2) rows, with the input checks the
-ffast-math loop makes on the values' bits.

What it promises, each checked here against something independent of it: the checked scalar
path's J (to the loop's 1e-9, as the other loops), the estimate loop's J on the same rows (the
same program: to rounding), every non-finite input and every coinciding wrist and tip refused
wherever it sits in the batch (the call is then the checked path's, which names the argument),
and a column view of a tracker log computed as its contiguous copy is."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import flexjac
from benchmarks.workload import bent_configurations, max_rel_error
from flexjac._runtime import batch_build as B

TOL = flexjac.BENDING_TOL
#: rows of the batches below: more than two of the binding's chunks, and a ragged tail
N = 1500


@pytest.fixture(scope="module")
def model():
    return flexjac.paper_model()


@pytest.fixture(scope="module")
def ext(model):
    e = B.kernel_for(model)
    if e is None:
        pytest.skip("the SIMD batch loop could not be built here")
    return e


@pytest.fixture(scope="module")
def work():
    return bent_configurations(N, seed=11)


def _scalar(model, W, T, L):
    codes = np.empty(len(W), dtype=np.int32)
    return model._fast(W, T, L, None, TOL, codes, np.empty((len(W), 7))).reshape(-1, 2, 2), codes


def test_rows_loop_is_in_the_manifest_with_the_checked_paths_distance(model):
    """The loop is registered with the others, and the distance at which it refuses coinciding
    poses is the checked path's POSES_COINCIDE distance (1e-12 L) with room for rounding."""
    batch = model.backend.manifest["batch"]
    assert "flexjac_batch_flexion_jacobian_rows" in batch["symbols"]
    rel = batch["margins"]["rows_coincide_rel"]
    assert 1e-12 < rel <= 1e-12 * (1 + 1e-5)
    ops = batch["operations"]["flexjac_batch_flexion_jacobian_rows"]
    assert ops == batch["operations"]["flexjac_batch_flexion_jacobian"]  # the same program


def test_j_only_batch_agrees_with_the_checked_path_and_the_estimate_loop(model, ext, work):
    """J (N, 2, 2) from the rows loop: the checked scalar path's to 1e-9 row-wise, with the
    same (all flexion) codes; and the estimate loop's J on the same rows to 1e-14 (one program,
    compiled twice)."""
    W, T, L = work.wrist, work.tip, work.length
    Js, cs = _scalar(model, W, T, L)
    J, flagged = ext.flexion_jacobian(W, T, L, TOL, None, None)
    assert flagged.size == 0 and (cs == flexjac.planar.results.FLEXION).all()
    assert max_rel_error(J, Js) < 1e-9
    codes = np.empty(N, dtype=np.int32)
    J_est, _ = ext.flexion_jacobian(W, T, L, TOL, codes, np.empty((N, 7)))
    assert np.array_equal(codes, cs)
    assert max_rel_error(J, J_est) < 1e-14


def test_flagged_rows_are_the_checked_paths(model, ext, work):
    """A straight row and a row whose port falls outside (0, L), in the middle of the batch: the
    rows loop flags them (NaN J, listed), the public call answers them as the checked path
    does (its lever about port_hint), and leaves every other row as the loop computed it."""
    W, T, L = work.wrist.copy(), work.tip.copy(), work.length
    T[700, 2] = W[700, 2]  # equal tangents at both ends: no bending
    J, flagged = ext.flexion_jacobian(W, T, L, TOL, None, None)
    assert 700 in flagged.tolist() and np.isnan(J[700]).all()
    hint = np.array([0.1, 0.0])
    J_pub = flexjac.flexion_jacobian(W, T, L, port_hint=hint)
    Js = model._fast(W[700:701], T[700:701], L, hint, TOL, None, None).reshape(2, 2)
    assert np.array_equal(J_pub[700], Js)
    keep = np.setdiff1d(np.arange(N), flagged)
    assert np.array_equal(J_pub[keep], J[keep])


@settings(max_examples=40, deadline=None)
@given(row=st.integers(0, N - 1), column=st.integers(0, 5),
       value=st.sampled_from([np.nan, np.inf, -np.inf]))
def test_a_non_finite_input_anywhere_is_refused(ext, work, row, column, value):
    """-ffast-math lets the compiler assume no NaN or Inf, so the loop tests the bits: one
    non-finite value in any row (first chunk, later chunks, the tail) and any of the six columns
    makes the loop hand the call back (None), and the public call raise the checked path's
    ValueError naming the pose."""
    W, T, L = work.wrist.copy(), work.tip.copy(), work.length
    (W if column < 3 else T)[row, column % 3] = value
    assert ext.flexion_jacobian(W, T, L, TOL, None, None) is None
    with pytest.raises(ValueError, match="wrist_pose" if column < 3 else "tip_pose"):
        flexjac.flexion_jacobian(W, T, L)


@settings(max_examples=25, deadline=None)
@given(row=st.integers(0, N - 1), frac=st.floats(0.0, 1.0))
def test_coinciding_poses_anywhere_are_refused(ext, work, row, frac):
    """A tip within 1e-12 L of its wrist (the checked path's POSES_COINCIDE) in any row: the loop
    hands the call back and the public call raises the checked path's error."""
    W, T, L = work.wrist.copy(), work.tip.copy(), work.length
    W[row, :2] = 0.0  # so that the chord x_t - x_w is frac 1e-12 L exactly
    T[row, :2] = [frac * 1e-12 * L, 0.0]
    assert ext.flexion_jacobian(W, T, L, TOL, None, None) is None
    with pytest.raises(ValueError, match="coincide|1e-12"):
        flexjac.flexion_jacobian(W, T, L)


def test_poses_apart_are_not_refused(ext, work):
    """Just outside the refusal distance (2e-12 L) the loop computes the row (flagging it, if its
    J is no use) instead of handing the whole call back."""
    W, T, L = work.wrist.copy(), work.tip.copy(), work.length
    W[5, :2] = 0.0
    T[5, :2] = [2e-12 * L, 0.0]
    assert ext.flexion_jacobian(W, T, L, TOL, None, None) is not None


def test_column_views_of_a_log_are_its_copy(ext, work):
    """M[:, :3], M[:, 3:] of an (N, 6) tracker log (rows 6 doubles apart) are read in place by
    the rows loop and give the contiguous arrays' J (to rounding: the same program on the same
    values)."""
    M = np.ascontiguousarray(np.c_[work.wrist, work.tip])
    J_view, f1 = ext.flexion_jacobian(M[:, :3], M[:, 3:], work.length, TOL, None, None)
    J_copy, f2 = ext.flexion_jacobian(work.wrist, work.tip, work.length, TOL, None, None)
    assert f1.size == f2.size == 0
    assert max_rel_error(J_view, J_copy) < 1e-14


@pytest.mark.parametrize("workers", [1, 2, 3])
def test_workers_do_not_change_a_bit(ext, workers):
    """The rows loop split over threads (ranges of whole chunks): the same bits as one thread."""
    w = bent_configurations(3 * 8192 + 77, seed=5)
    J1, _ = ext.flexion_jacobian(w.wrist, w.tip, w.length, TOL, None, None, 1, None)
    Jk, _ = ext.flexion_jacobian(w.wrist, w.tip, w.length, TOL, None, None, workers, None)
    assert np.array_equal(J1, Jk)
