"""``out=`` of the 3-D Jacobians (numpy's convention): a user promise that the caller's buffer
receives exactly the numbers a new array would hold, is returned in its place, and that a buffer
of the wrong kind, or one overlapping an input, is refused naming ``out``."""

from __future__ import annotations

import numpy as np
import pytest

import flexjac
from benchmarks.threed import configurations


@pytest.fixture(scope="module")
def batch():
    return configurations(1000, seed=5)


@pytest.mark.parametrize("keywords", [{}, {"held": "tip"}, {"return_info": True}, {"workers": 2}])
def test_out_receives_the_new_arrays_numbers_and_is_returned(batch, keywords):
    """J in a caller's (N, 3, 3) buffer is bit-identical to the J of a call without it (the
    direct path, held='port', and the copied ones), and the buffer itself comes back."""
    wrist, tip, L = batch
    expected = flexjac.flexion_jacobian_3d(wrist, tip, L, **keywords)
    buf = np.full((len(wrist), 3, 3), np.nan)
    got = flexjac.flexion_jacobian_3d(wrist, tip, L, out=buf, **keywords)
    if keywords.get("return_info"):
        (expected, _), (got, _) = expected, got
    assert got is buf and np.array_equal(buf, expected)


def test_out_for_one_configuration_and_for_w(batch):
    """A single pose fills a (3, 3) buffer (the C fast path is not taken, the numbers are its);
    orientation_jacobian fills its W the same way."""
    wrist, tip, L = batch
    buf = np.empty((3, 3))
    assert flexjac.flexion_jacobian_3d(wrist[3], tip[3], L, out=buf) is buf
    np.testing.assert_allclose(buf, flexjac.flexion_jacobian_3d(wrist[3], tip[3], L), rtol=1e-12, atol=1e-13)
    W = np.empty((len(wrist), 3, 3))
    assert flexjac.orientation_jacobian(wrist, tip, L, out=W) is W
    assert np.array_equal(W, flexjac.orientation_jacobian(wrist, tip, L))


@pytest.mark.parametrize("bad", [np.empty((1000, 9)), np.empty((999, 3, 3)),
                                 np.empty((1000, 3, 3), np.float32), np.empty((1000, 3, 3), order="F"),
                                 np.empty((3, 1000, 3)).transpose(1, 0, 2), [[0.0] * 3] * 3, "out"])
def test_a_buffer_of_the_wrong_kind_is_refused_naming_out(batch, bad):
    """Shape, dtype, layout or type wrong: a ValueError that names out and says what it needs."""
    wrist, tip, L = batch
    with pytest.raises(ValueError, match="out must be a writeable C-contiguous float64 array of shape"):
        flexjac.flexion_jacobian_3d(wrist, tip, L, out=bad)


def test_a_read_only_buffer_and_one_overlapping_an_input_are_refused(batch):
    """User promise (never an overwritten input): out may not share memory with the poses; a
    read-only buffer is refused too; the input is untouched."""
    wrist, tip, L = batch
    ro = np.empty((len(wrist), 3, 3))
    ro.flags.writeable = False
    with pytest.raises(ValueError, match="read-only"):
        flexjac.flexion_jacobian_3d(wrist, tip, L, out=ro)
    storage = np.zeros(len(wrist) * 9 + len(wrist) * 7)
    poses = storage[:len(wrist) * 7].reshape(-1, 7)
    poses[:] = wrist
    alias = storage[len(wrist) * 7 - 9:][:len(wrist) * 9].reshape(-1, 3, 3)
    before = poses.copy()
    with pytest.raises(ValueError, match="out shares memory with wrist_pose"):
        flexjac.flexion_jacobian_3d(poses, tip, L, out=alias)
    assert np.array_equal(poses, before)
