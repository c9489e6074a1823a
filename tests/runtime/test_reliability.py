"""Regression tests of issue 9 at the Python/C boundary: each case crashed the process,
gave a silent wrong number, or an unclear error on the code before it (b8d5c53).  The
promise: no input crashes the process; every input is computed exactly as its float64
C-order equivalent, or refused with an exception that names the argument."""

from __future__ import annotations

import subprocess
import sys
import threading

import numpy as np
import pytest

import flexjac
from tests.support.configurations import bent_configurations

L = 0.355
B = bent_configurations(200, seed=21)
W, T = B["wrist_pose"], B["tip_pose"]


def in_child(code: str) -> subprocess.CompletedProcess:
    """Run ``code`` in a fresh interpreter: a crash there is an exit code here, not ours."""
    return subprocess.run([sys.executable, "-c", "import numpy as np, flexjac\n" + code],
                          capture_output=True, text=True, timeout=120)


@pytest.mark.parametrize("call, name", [
    ("flexjac.flexion_jacobian(np.zeros(3), np.array(1.0), 0.355)", "tip_pose"),
    ("flexjac.flexion_jacobian(np.array(1.0), np.ones(3), 0.355)", "wrist_pose"),
    ("flexjac.controller_step(np.zeros(3), np.array([0.355, 0, 0.01]), np.array(1.0), 0.355)",
     "target_position"),
    ("flexjac.flexion_jacobian(np.zeros(3), np.array([0.355, 0, 0.]), 0.355, port_hint=np.array(1.0))",
     "port_hint"),
])
def test_a_zero_d_array_is_refused_not_a_segfault(call, name):
    proc = in_child(f"""
try:
    {call}
except ValueError as exc:
    print("REFUSED", exc)
""")
    assert proc.returncode == 0, f"the process died: {proc.returncode} {proc.stderr[-500:]}"
    assert "REFUSED" in proc.stdout and name in proc.stdout and "got shape ()" in proc.stdout


def test_an_empty_batch_gives_empty_results():
    """(0, 3) is a batch of none, not one configuration read out of bounds."""
    empty = np.zeros((0, 3))
    assert flexjac.flexion_jacobian(empty, empty, L).shape == (0, 2, 2)
    J, info = flexjac.flexion_jacobian(empty, empty, L, return_info=True)
    assert J.shape == (0, 2, 2) and info.path_code.shape == (0,)
    assert flexjac.controller_step(empty, empty, np.zeros((0, 2)), L).shape == (0, 2)
    assert flexjac.estimate(empty, empty, L).port_position.shape == (0, 2)


def test_big_endian_inputs_are_the_same_numbers():
    want = flexjac.flexion_jacobian(W[0], T[0], L, port_hint=B["port"][0])
    got = flexjac.flexion_jacobian(W[0].astype(">f8"), T[0].astype(">f8"), L,
                                   port_hint=B["port"][0].astype(">f8"))
    np.testing.assert_array_equal(got, want)
    target = T[0, :2] + 1e-3
    np.testing.assert_array_equal(flexjac.controller_step(W[0], T[0], target.astype(">f8"), L),
                                  flexjac.controller_step(W[0], T[0], target, L))
    np.testing.assert_array_equal(flexjac.flexion_jacobian(W.astype(">f8"), T.astype(">f8"), L),
                                  flexjac.flexion_jacobian(W, T, L))


def test_a_port_hint_far_away_never_gives_a_nan_reported_valid():
    straight_w, straight_t = np.zeros(3), np.array([L, 0.0, 0.0])
    for far in (1e150, 1e154, 1e200, 1e308):
        try:
            J, info = flexjac.flexion_jacobian(straight_w, straight_t, L, port_hint=[far, 0.0],
                                               return_info=True)
        except ValueError as exc:
            assert "port_hint" in str(exc)
            continue
        assert not (bool(info.valid) and np.isnan(J).any()), far
        if np.isnan(J).any():
            assert info.path == "invalid" and "port_hint" in info.reason


def test_a_batch_in_a_thread_with_a_small_stack():
    """The SIMD path keeps its scratch on the heap: a 64 KiB thread stack is enough."""
    proc = in_child("""
import threading
rng = np.random.default_rng(0)
W = np.c_[rng.uniform(-0.01, 0.01, (5000, 2)), rng.uniform(-0.02, 0.02, 5000)]
T = W + np.c_[np.full(5000, 0.355), np.zeros(5000), rng.uniform(-0.05, 0.05, 5000)]
out = {}
threading.stack_size(65536)
t = threading.Thread(target=lambda: out.setdefault("J", flexjac.flexion_jacobian(
    W, T, 0.355, port_hint=np.array([0.2, 0.0]))))
t.start(); t.join()
print("OK", out["J"].shape)
""")
    assert proc.returncode == 0, f"the process died: {proc.returncode} {proc.stderr[-500:]}"
    assert "OK (5000, 2, 2)" in proc.stdout


@pytest.mark.parametrize("tol, match", [("1e-9", "bending_tol must be a number"),
                                        (None, "bending_tol must be a number"),
                                        (float("nan"), "bending_tol must be a finite number >= 0"),
                                        (-1.0, "bending_tol must be a finite number >= 0")])
def test_bending_tol_is_checked_by_name(tol, match):
    for return_info in (False, True):
        with pytest.raises(ValueError, match=match):
            flexjac.flexion_jacobian(W[0], T[0], L, bending_tol=tol, return_info=return_info)


def test_messages_say_what_was_given():
    with pytest.raises(ValueError, match=r"wrist_pose: expected shape \(3,\) or \(N, 3\), got shape "
                                         r"\(2, 3, 4\)"):
        flexjac.flexion_jacobian(np.zeros((2, 3, 4)), T[:2], L)
    with pytest.raises(ValueError, match="wrist_pose has one pose but tip_pose has a leading batch axis"):
        flexjac.flexion_jacobian(W[0], T[:1], L)
    with pytest.raises(ValueError, match=r"less than 1e-12 of length 1e\+300 m.*is length in m"):
        flexjac.flexion_jacobian(W[0], T[0], 1e300)


def test_threads_give_the_serial_results():
    serial = flexjac.flexion_jacobian(W, T, L)
    out = [None] * 4

    def work(k):
        out[k] = flexjac.flexion_jacobian(W, T, L)

    threads = [threading.Thread(target=work, args=(k,)) for k in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for got in out:
        np.testing.assert_array_equal(got, serial)
