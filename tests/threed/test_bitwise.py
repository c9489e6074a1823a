"""One 3-D pose and a batch of one give the same bits.

The promise (README, "Bad input, and how it is tested"): a pose is computed exactly as its
float64 C-order equivalent, here the (1, 7) batch of one.  On main the single call took the
checked scalar entry (J) or the full scalar pipeline (W) and the batch the SIMD loop: 3e-15
apart.  Now both are the same row of the same loop (flexjac_threed_ext.c run_batch), so every
output agrees to the bit: J, W (both readings), the tip-held blocks, a port_hint's lever and
return_info's J, codes and estimate.  (A row inside a longer batch can meet the loop in other
SIMD lanes, within ~1e-15 of these; its bits do not depend on ``workers``.)
"""

from __future__ import annotations

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

import flexjac
from benchmarks.threed import configurations
from tests.support.entries import assert_same, outcome

CALLS = {
    "J": lambda w, t, L: flexjac.flexion_jacobian_3d(w, t, L),
    "J held tip": lambda w, t, L: flexjac.flexion_jacobian_3d(w, t, L, held="tip"),
    "W": lambda w, t, L: flexjac.orientation_jacobian(w, t, L),
    "W registration": lambda w, t, L: flexjac.orientation_jacobian(w, t, L, reading="registration"),
    "W held tip": lambda w, t, L: flexjac.orientation_jacobian(w, t, L, held="tip"),
    "J port_hint": lambda w, t, L: flexjac.flexion_jacobian_3d(w, t, L, port_hint=[0.0, 0.0, 0.1]),
    "J bending_tol": lambda w, t, L: flexjac.flexion_jacobian_3d(w, t, L, bending_tol=0.5),
    "J list": lambda w, t, L: flexjac.flexion_jacobian_3d(list(w), list(t), L),
}


def _one_of_batch(call, w, t, L):
    """The call on the (1, 7) batch of one, row 0 (or its error)."""
    got = outcome(call, w[None, :], t[None, :], L)
    return got[0] if isinstance(got, np.ndarray) else got


def _same(single, batch_of_one):
    if isinstance(single, tuple):  # (exception type, message): the same exception type
        assert isinstance(batch_of_one, tuple) and single[0] is batch_of_one[0], (single, batch_of_one)
    else:
        assert_same(single, batch_of_one)


poses = st.builds(lambda seed, shift, scale: (seed, shift, scale), st.integers(0, 2**32 - 1),
                  st.floats(-0.2, 0.2), st.sampled_from([1.0, 1e-3, 1e3]))


def _configuration(seed, shift, scale):
    """A bent shaft of the bench's distribution, moved by ``shift`` m and scaled by ``scale``."""
    w, t, L = configurations(1, seed=seed)
    w, t = w[0].copy(), t[0].copy()
    w[:3], t[:3] = (w[:3] + shift) * scale, (t[:3] + shift) * scale
    return w, t, L * scale


@settings(max_examples=60, deadline=None)
@given(case=poses)
def test_one_pose_and_a_batch_of_one_agree_to_the_bit(case):
    """Random bent shafts (moved, scaled): each 3-D Jacobian of one pose is bit for bit row 0 of
    the same call on the (1, 7) batch of one."""
    w, t, L = _configuration(*case)
    for call in CALLS.values():
        _same(outcome(call, w, t, L), _one_of_batch(call, w, t, L))


@settings(max_examples=40, deadline=None)
@given(case=poses)
def test_return_info_of_one_pose_is_the_batch_of_ones_bit_for_bit(case):
    """return_info=True on one pose (the C entry) and on its batch of one (the Python
    implementation, the estimate made on read): J, path code, valid and every estimate field."""
    w, t, L = _configuration(*case)
    J1, i1 = flexjac.flexion_jacobian_3d(w, t, L, return_info=True)
    Jb, ib = flexjac.flexion_jacobian_3d(w[None, :], t[None, :], L, return_info=True)
    assert_same(J1, Jb[0])
    assert int(i1.path_code) == int(ib.path_code[0]) and bool(i1.valid) == bool(ib.valid[0])
    for name in i1.estimate.__dataclass_fields__:
        assert np.array_equal(np.asarray(getattr(i1.estimate, name)),
                              np.asarray(getattr(ib.estimate, name))[0], equal_nan=True), name


@settings(max_examples=60, deadline=None)
@given(q=st.lists(st.floats(-1, 1), min_size=8, max_size=8), p=st.lists(st.floats(-0.3, 0.3),
                                                                       min_size=6, max_size=6))
def test_arbitrary_poses_give_the_same_answer_alone_and_as_a_batch_of_one(q, p):
    """Poses that need not fit the model (straight, refused, no Jacobian): one pose and the
    batch of one give the same J to the bit, or the same exception type."""
    qw, qt = np.array(q[:4]), np.array(q[4:])
    if np.linalg.norm(qw) < 0.1 or np.linalg.norm(qt) < 0.1:
        return
    w = np.r_[p[:3], qw / np.linalg.norm(qw)]
    t = np.r_[p[3:], qt / np.linalg.norm(qt)]
    for name in ("J", "W", "J port_hint"):
        _same(outcome(CALLS[name], w, t, 0.355), _one_of_batch(CALLS[name], w, t, 0.355))
