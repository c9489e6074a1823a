"""Helpers of the C-entry tests (tests/planar/test_entry.py, tests/threed/test_entry.py,
tests/wrench/test_entry.py): a call's outcome, bitwise sameness, the Python functions a call
enters, and two threads calling an entry at once."""

from __future__ import annotations

import dataclasses
import sys
import threading

import numpy as np


def outcome(f, *args, **kwargs):
    """What a call gives: its result, or (exception type, message)."""
    try:
        return f(*args, **kwargs)
    except Exception as exc:  # noqa: BLE001 - the exception is the outcome compared
        return type(exc), str(exc)


def assert_same(got, want):
    """Bitwise the same: arrays and numpy scalars (dtype, shape, every bit; NaN where NaN),
    tuples, dataclasses."""
    assert type(got) is type(want), (got, want)
    if isinstance(got, np.ndarray | np.generic):  # numpy scalars too (NaN where NaN)
        got_a, want_a = np.asarray(got), np.asarray(want)
        assert got_a.dtype == want_a.dtype and got_a.shape == want_a.shape
        got_bits, want_bits = got_a.reshape(-1).view(np.uint8), want_a.reshape(-1).view(np.uint8)
        assert np.array_equal(got_bits, want_bits), (got, want)
    elif isinstance(got, tuple):
        assert len(got) == len(want)
        for g, w in zip(got, want, strict=True):
            assert_same(g, w)
    elif dataclasses.is_dataclass(got):
        for field in dataclasses.fields(got):
            assert_same(getattr(got, field.name), getattr(want, field.name))
    else:
        assert got == want


def python_calls(f, *args):
    """The Python functions a call enters (sys.setprofile 'call' events)."""
    events = []
    sys.setprofile(lambda frame, event, arg: events.append((event, frame.f_code.co_name)))
    try:
        f(*args)
    finally:
        sys.setprofile(None)
    return [name for event, name in events if event == "call"]


def two_threads_agree(public, impl, wrist, tip, length, straight_wrist, straight_tip) -> list:
    """Two threads calling ``public`` at once, switching as often as the interpreter can: the
    rows where either got something other than ``impl``'s answer alone (100 configurations of
    ``wrist``, ``tip``, and the handed-back straight shaft every tenth call)."""
    want = [impl(wrist[k], tip[k], length) for k in range(100)]
    straight = outcome(impl, straight_wrist, straight_tip, 0.355)
    failures = []
    start = threading.Barrier(2)

    def work():
        start.wait()
        for _ in range(5):
            for k in range(100):
                if not np.array_equal(public(wrist[k], tip[k], length), want[k]):
                    failures.append(k)
                if k % 10 == 0 and outcome(public, straight_wrist, straight_tip, 0.355) != straight:
                    failures.append(("straight", k))

    threads = [threading.Thread(target=work) for _ in range(2)]
    old = sys.getswitchinterval()
    sys.setswitchinterval(1e-6)  # switch threads as often as possible
    try:
        for th in threads:
            th.start()
        for th in threads:
            th.join()
    finally:
        sys.setswitchinterval(old)
    return failures
