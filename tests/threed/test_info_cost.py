"""What ``flexion_jacobian_3d(..., return_info=True)`` costs on a batch, against the plain call.

The promise (README, docs/performance.md "The 3-D return_info on large batches"): on a batch,
return_info costs at most twice the plain call in time and memory.  A wall time is not a test on
a shared machine, so these check what makes it hold: the call runs the same J loop as the plain
call and no wider pipeline, it holds no (N, 67) pipeline rows, and its traced memory (with the
inputs it needs) stays within twice the plain call's.  The estimate, which needs the full
pipeline (about five times the J loop's cost), is made when first read, from copies of the
inputs, and is the estimate_3d of the poses, bit for bit.  tools/measure/threed_info_cost.py
measures the wall time and the peak RSS at 10^6 and 10^7 rows.
"""

from __future__ import annotations

import pickle
import tracemalloc

import numpy as np
import pytest

import flexjac
from benchmarks.threed import configurations
from flexjac.threed import api as threed

N = 100_000
W0, T0, L = configurations(1000, seed=24)
WRIST = np.ascontiguousarray(np.tile(W0, (N // len(W0), 1)))
TIP = np.ascontiguousarray(np.tile(T0, (N // len(T0), 1)))


class _Spy:
    """flexjac._threed with its pipeline() recorded: the output width of every call."""

    def __init__(self, module):
        self._module, self.widths = module, []

    def pipeline(self, *args):
        self.widths.append(args[6])
        return self._module.pipeline(*args)

    def __getattr__(self, name):
        return getattr(self._module, name)


@pytest.fixture
def spy(monkeypatch):
    s = _Spy(threed._c)
    monkeypatch.setattr(threed, "_c", s)
    return s


def test_return_info_on_a_batch_runs_the_plain_calls_j_loop_and_no_wider_pipeline(spy):
    """The call itself runs the pipeline once, at the J block's width (9: the J loop the plain
    call runs); the full pipeline (width 67) runs only when .estimate is first read, then never
    again for that info."""
    J, info = flexjac.flexion_jacobian_3d(WRIST[:5000], TIP[:5000], L, return_info=True)
    assert spy.widths == [9]
    assert info.valid.all() and info.path_code.dtype == np.int64
    est = info.estimate
    assert set(spy.widths[1:]) == {threed._N_OUT}
    assert info.estimate is est and len(spy.widths) == 2  # one block of 5000 rows, kept


def _traced_peak(call) -> int:
    """Peak traced bytes of making the inputs (a copy of the poses: what any call needs) and
    the call; the result dropped inside the window."""
    tracemalloc.start()
    try:
        w, t = WRIST.copy(), TIP.copy()
        result = call(w, t)
        del result, w, t
        return tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()


def test_return_info_needs_at_most_twice_the_memory_of_the_plain_call():
    """At 10^5 rows: the inputs plus what return_info=True holds (J, the path codes, valid and
    the inputs' copies for the later estimate) is within 2x of the inputs plus the plain
    call's J; main held the (N, 67) pipeline rows, 3.6x."""
    plain = _traced_peak(lambda w, t: flexjac.flexion_jacobian_3d(w, t, L))
    info = _traced_peak(lambda w, t: flexjac.flexion_jacobian_3d(w, t, L, return_info=True))
    assert info <= 2 * plain, f"return_info traced {info / 1e6:.1f} MB, plain {plain / 1e6:.1f} MB"


def test_reading_the_estimate_holds_no_pipeline_rows_of_the_whole_batch():
    """The estimate of 10^5 rows is made block by block: its peak is the estimate's fields and
    one block of pipeline rows, below half of the (N, 67) rows of the whole batch."""
    _, info = flexjac.flexion_jacobian_3d(WRIST, TIP, L, return_info=True)
    tracemalloc.start()
    try:
        assert info.estimate.valid.all()
        peak = tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()
    assert peak < 0.5 * N * threed._N_OUT * 8


def test_the_later_estimate_is_the_estimate_of_the_poses_given_bit_for_bit():
    """info.estimate of a batch equals estimate_3d of the same poses bit for bit, field by
    field; changing the caller's arrays after the call does not change it."""
    w, t = WRIST[:3000].copy(), TIP[:3000].copy()
    hint = np.tile([0.0, 0.0, 0.1], (3000, 1))
    want = flexjac.estimate_3d(w, t, L)
    J, info = flexjac.flexion_jacobian_3d(w, t, L, return_info=True, port_hint=hint)
    w[:] = 1.0
    t[:] = 2.0
    hint[:] = np.nan
    got = info.estimate
    for name in want.__dataclass_fields__:
        assert np.array_equal(getattr(got, name), getattr(want, name)), name
    assert np.array_equal(got.path_code, info.path_code)


def test_return_info_gives_the_plain_calls_j_bit_for_bit():
    """J with return_info=True is the plain call's J, for a batch and for one configuration."""
    J, info = flexjac.flexion_jacobian_3d(WRIST[:2000], TIP[:2000], L, return_info=True)
    assert np.array_equal(J, flexjac.flexion_jacobian_3d(WRIST[:2000], TIP[:2000], L))
    for k in range(0, 2000, 97):
        J1, _ = flexjac.flexion_jacobian_3d(WRIST[k], TIP[k], L, return_info=True)
        assert np.array_equal(J1, flexjac.flexion_jacobian_3d(WRIST[k], TIP[k], L))


def test_a_batch_info_pickles_before_and_after_its_estimate_is_read():
    """A batch's FlexionInfo3D round-trips through pickle (multiprocessing returns it) whether
    or not its estimate was read; the copy reads the same estimate."""
    _, info = flexjac.flexion_jacobian_3d(WRIST[:500], TIP[:500], L, return_info=True)
    before = pickle.loads(pickle.dumps(info))
    assert np.array_equal(before.estimate.port_position, info.estimate.port_position)
    after = pickle.loads(pickle.dumps(info))
    assert np.array_equal(after.estimate.twist, info.estimate.twist)
    assert np.array_equal(after.path_code, info.path_code)


def test_reasons_are_looked_up_per_code_not_made_per_row():
    """info.reasons of a batch: one sentence per row, the same str object for equal codes
    (a lookup of the few codes, no sentence made per row)."""
    _, info = flexjac.flexion_jacobian_3d(WRIST[:1000], TIP[:1000], L, return_info=True)
    reasons = info.reasons
    assert len(reasons) == 1000 and len({id(r) for r in reasons}) == 1
    assert reasons[0] == flexjac.threed.path_reason(0)
