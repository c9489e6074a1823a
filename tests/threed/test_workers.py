"""The 3-D batch over several threads (``workers``, issue 12's batch target): a user promise
that the thread count changes the time, never a number, and that a bad count is refused."""

from __future__ import annotations

import numpy as np
import pytest

import flexjac
from benchmarks.threed import configurations

# 3 x 8192 rows and a tail: three ranges of whole chunks, the last one short
N_ROWS = 3 * 8192 + 517


@pytest.fixture(scope="module")
def batch():
    wrist, tip, L = configurations(N_ROWS, seed=77)
    # rows the SIMD loop hands to the checked path, in every range: exactly straight shafts,
    # answered by the lever about the port_hint
    for k in (5, 8192 + 3, 2 * 8192 + 100, N_ROWS - 1):
        wrist[k] = [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0]
        tip[k] = [0.0, 0.0, L, 0.0, 0.0, 0.0, 1.0]
    return wrist, tip, L


@pytest.mark.parametrize("workers", [2, 3, 5, -1])
def test_any_thread_count_gives_the_one_thread_answer_bit_for_bit(batch, workers):
    """Every row's J, W and estimate with ``workers`` threads equal one thread's exactly (each
    row is computed by the same code wherever the split puts it), the rechecked rows included."""
    wrist, tip, L = batch
    # one port_hint per row, each different: a range reading another range's hints shows
    hint = np.zeros((N_ROWS, 3))
    hint[:, 2] = np.linspace(0.3, 0.7, N_ROWS) * L
    one = flexjac.flexion_jacobian_3d(wrist, tip, L, port_hint=hint)
    many = flexjac.flexion_jacobian_3d(wrist, tip, L, port_hint=hint, workers=workers)
    assert np.array_equal(one, many)
    k = 2 * 8192 + 100
    np.testing.assert_allclose(many[k], flexjac.lever_jacobian_3d(wrist[k, :3], hint[k], L), atol=1e-12)
    W1 = flexjac.orientation_jacobian(wrist, tip, L, port_hint=hint)
    assert np.array_equal(W1, flexjac.orientation_jacobian(wrist, tip, L, port_hint=hint, workers=workers))
    e1, e2 = (flexjac.estimate_3d(wrist, tip, L, workers=k) for k in (1, workers))
    assert np.array_equal(e1.path_code, e2.path_code)
    assert np.array_equal(e1.port_position, e2.port_position, equal_nan=True)


def test_a_batch_with_workers_raises_for_the_same_row_as_one_thread(batch):
    """Bad input in one range of a threaded batch is refused as without threads: the same
    error naming the same row."""
    wrist, tip, L = batch
    wrist = wrist.copy()
    wrist[2 * 8192 + 7, 6] = 2.0  # a quaternion of norm ~2
    with pytest.raises(ValueError) as one:
        flexjac.flexion_jacobian_3d(wrist, tip, L)
    with pytest.raises(ValueError) as many:
        flexjac.flexion_jacobian_3d(wrist, tip, L, workers=2)
    assert str(one.value) == str(many.value) and "row 16391" in str(many.value)


@pytest.mark.parametrize("bad", [0, 1.5, True, "2", None, -(10**6)])
def test_a_bad_thread_count_is_refused_naming_workers(batch, bad):
    """User promise (bad input gets a clear error): workers must be an int >= 1 or a negative
    count from the CPUs (scipy's convention); a single pose checks it too."""
    wrist, tip, L = batch
    for w, t in ((wrist[:10], tip[:10]), (wrist[0], tip[0])):
        with pytest.raises(ValueError, match="workers"):
            flexjac.flexion_jacobian_3d(w, t, L, workers=bad)
    with pytest.raises(ValueError, match="workers"):
        flexjac.estimate_3d(wrist[:10], tip[:10], L, workers=bad)


def test_a_batch_too_small_to_split_gives_the_same_numbers(batch):
    """A batch below one worker's share (8192 rows) is answered by one thread whatever workers
    asks: the same numbers.  (What -1 counts is flexjac._runtime.batch_args.workers', checked once, in
    tests/planar/test_batch_args.py.)"""
    wrist, tip, L = batch
    small = flexjac.flexion_jacobian_3d(wrist[10:310], tip[10:310], L, workers=8)
    assert np.array_equal(small, flexjac.flexion_jacobian_3d(wrist[10:310], tip[10:310], L))
