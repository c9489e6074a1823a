"""The C entry of flexjac.flexion_jacobian (the planar servo-loop call, bench row 1): a builtin
function (the paper binding's ``public``, csrc/flexjac_public.h, made by flexjac._runtime.entry when the
name is first looked up) whose common call, three positional arguments, runs in C, and whose
every other call is the Python implementation ``planar_api._flexion_jacobian``.  The promise, as
for the 3-D entries (tests/threed/test_entry.py; the shared helpers: tests/support/entries.py): a
user cannot tell it from the Python function except by speed: same numbers (bitwise), errors,
messages, signature, docstring, module, pickling.  J against finite differences:
tests/planar/test_jacobian.py."""

from __future__ import annotations

import dataclasses
import inspect
import pickle
import subprocess
import sys

import numpy as np
import pytest

import flexjac
from benchmarks.workload import bent_configurations
from flexjac._runtime.constants import BATCH_MIN_ROWS
from flexjac.planar import api as planar_api
from flexjac.wrench import step as wrench_step
from tests.support.docstrings import check
from tests.support.entries import assert_same, outcome, python_calls, two_threads_agree

PUBLIC, IMPL = flexjac.flexion_jacobian, planar_api._flexion_jacobian
WORK = bent_configurations(300, seed=21)
W, T, L = WORK.wrist, WORK.tip, WORK.length
STRAIGHT_W, STRAIGHT_T = np.array([0.0, 0.0, 0.3]), np.array([0.3 * np.cos(0.3), 0.3 * np.sin(0.3), 0.3])


def same_result(got, want):
    """assert_same, but a FlexionInfo compared by what a user reads (path_code, valid,
    port_position, path, reason, estimate: bitwise), not by its private estimate maker."""
    if isinstance(want, tuple) and len(want) == 2 and isinstance(want[1], flexjac.FlexionInfo):
        assert isinstance(got, tuple) and len(got) == 2 and type(got[1]) is type(want[1])
        assert_same(got[0], want[0])
        est_got, est_want = got[1].estimate, want[1].estimate
        fields = [(got[1], want[1], name)
                  for name in ("path_code", "valid", "port_position", "path", "reason")]
        fields += [(est_got, est_want, f.name) for f in dataclasses.fields(est_want) if f.repr]
        fields += [(est_got, est_want, name) for name in ("path_code", "valid", "reason")]
        for g_obj, w_obj, name in fields:
            g, w = np.asarray(getattr(g_obj, name)), np.asarray(getattr(w_obj, name))
            assert g.dtype == w.dtype and g.shape == w.shape, name
            assert np.array_equal(g, w, equal_nan=g.dtype.kind == "f"), name
    else:
        assert_same(got, want)


def test_the_common_call_is_the_python_implementations_result_bitwise():
    """Over 300 bent shafts, (3,) float64 arrays and lists: bit for bit the Python function's,
    and the batch's row; a small batch is answered in C as well, a large one (BATCH_MIN_ROWS
    rows or more) is handed back for the SIMD loop and is the Python function's too."""
    assert inspect.isbuiltin(PUBLIC)
    for k in range(len(W)):
        got = PUBLIC(W[k], T[k], L)
        assert_same(got, IMPL(W[k], T[k], L))
        assert got.flags.writeable and got.flags.owndata
    assert_same(PUBLIC(list(W[0]), list(T[0]), L), IMPL(list(W[0]), list(T[0]), L))
    assert_same(PUBLIC(W[:5], T[:5], L), IMPL(W[:5], T[:5], L))
    big = bent_configurations(BATCH_MIN_ROWS + 3, seed=22)
    assert_same(PUBLIC(big.wrist, big.tip, big.length), IMPL(big.wrist, big.tip, big.length))


def test_the_common_call_runs_no_python_code():
    """The three-positional call with (3,) arrays, with port_hint, bending_tol or return_info
    (bench rows 1, 1c, 1d), enters no Python function, FlexionInfo's __init__ included (its
    slots are written in C, csrc/flexjac_slots.h; the Python function was ~0.1-0.3 us of each);
    the calls the C path hands back do (a large batch, workers, out, a return_info that is not a
    bool)."""
    assert python_calls(PUBLIC, W[0], T[0], L) == []
    assert python_calls(PUBLIC, W[:5], T[:5], L) == []
    in_c = python_calls(lambda: (PUBLIC(W[0], T[0], L, port_hint=[0.1, 0.0]),
                                 PUBLIC(W[0], T[0], L, bending_tol=1e-6),
                                 PUBLIC(W[0], T[0], L, return_info=False),
                                 PUBLIC(W[0], T[0], L, port_hint=None, return_info=True, bending_tol=1e-9)))
    assert in_c == ["<lambda>"], in_c
    big = bent_configurations(BATCH_MIN_ROWS, seed=23)
    assert "flexion_jacobian" in python_calls(PUBLIC, big.wrist, big.tip, big.length)
    assert "flexion_jacobian" in python_calls(lambda: PUBLIC(W[0], T[0], L, workers=1))
    assert "flexion_jacobian" in python_calls(lambda: PUBLIC(W[0], T[0], L, out=np.empty((2, 2))))
    assert "flexion_jacobian" in python_calls(lambda: PUBLIC(W[0], T[0], L, return_info=1))


KEYWORDS = [dict(bending_tol=1e-6), dict(bending_tol=0.0), dict(return_info=True),
            dict(return_info=False), dict(return_info=1), dict(return_info=True, port_hint=[0.1, 0.02]),
            dict(return_info=True, bending_tol=0.5), dict(port_hint=[0.1, 0.02]), dict(port_hint=None),
            dict(port_hint=[[0.1, 0.02]] * 3), dict(port_hint=[0.1, np.nan]), dict(port_hint="x"),
            dict(workers=1), dict(workers=0), dict(out=np.empty((2, 2))), dict(bending_tol=-1.0),
            dict(bending_tol="1e-9"), dict(nope=1),
            dict(port_hint_m=[0.1, 0.02]), dict(bending_tolerance=1e-6)]  # a known name as a prefix


@pytest.mark.parametrize("kwargs", KEYWORDS, ids=[str(k) for k in KEYWORDS])
def test_keyword_calls_are_the_python_implementations(kwargs):
    """Any keyword (a bad value or an unknown name included) gives the Python function's result
    or its exception and message; a fourth positional argument is its TypeError."""
    for k in range(3):
        same_result(outcome(PUBLIC, W[k], T[k], L, **kwargs), outcome(IMPL, W[k], T[k], L, **kwargs))
    same_result(outcome(PUBLIC, W[:3], T[:3], L, **kwargs), outcome(IMPL, W[:3], T[:3], L, **kwargs))
    big = bent_configurations(BATCH_MIN_ROWS, seed=24)
    if "out" not in kwargs and "port_hint" not in kwargs:
        same_result(outcome(PUBLIC, big.wrist, big.tip, big.length, **kwargs),
                    outcome(IMPL, big.wrist, big.tip, big.length, **kwargs))
    got = outcome(PUBLIC, W[0], T[0], L, None)
    assert got[0] is TypeError and got[1].startswith("flexion_jacobian()")
    assert_same(got, outcome(IMPL, W[0], T[0], L, None))


def bad_inputs():
    w, t = W[0], T[0]
    nan = t.copy()
    nan[2] = np.nan
    return [("NaN", (w, nan, L)), ("inf length", (w, t, np.inf)), ("wrong shape", (w[:2], t, L)),
            ("(3, 1)", (w[:, None], t, L)), ("strings", ("w", t, L)),
            ("list with a string", ([0.0, 0.0, "1"], t, L)),
            ("rows disagree", (W[:3], T[:2], L)), ("length 0", (w, t, 0.0)), ("length -1 (int)", (w, t, -1)),
            ("length None", (w, t, None)), ("length a string", (w, t, "0.3")),
            ("huge int length", (w, t, 10 ** 400)), ("float32 poses", (w.astype(np.float32), t, L)),
            ("complex", (w.astype(complex), t, L)), ("bool", (np.array([True, False, True]), t, L)),
            ("strided", (np.repeat(w, 2)[::2], t, L)), ("wrist = tip", (w, w, L)),
            ("two arguments", (w, t)), ("no arguments", ())]


@pytest.mark.parametrize("case, args", bad_inputs(), ids=[c for c, _ in bad_inputs()])
def test_bad_and_unusual_inputs_are_the_python_implementations(case, args):
    """NaN, wrong shapes, text, other dtypes, length <= 0, other argument counts: the same
    result, or the same exception type and message, as the Python function."""
    assert_same(outcome(PUBLIC, *args), outcome(IMPL, *args))


def test_return_info_from_the_c_entry_is_the_python_functions():
    """return_info=True answered in C gives the FlexionInfo the Python function gives: path
    codes, validity, the pivot port and the (lazily made) estimate, field by field, for bent
    shafts, a straight one with and without a port_hint, and a small batch mixing them."""
    hint = np.array([0.1, 0.02])
    cases = [(W[0], T[0], {}), (STRAIGHT_W, STRAIGHT_T, {"port_hint": hint}),
             (STRAIGHT_W, STRAIGHT_T, {}), (np.r_[W[:3], [STRAIGHT_W]], np.r_[T[:3], [STRAIGHT_T]], {})]
    for w, t, kw in cases:
        same_result(PUBLIC(w, t, 0.355, return_info=True, **kw), IMPL(w, t, 0.355, return_info=True, **kw))


def test_a_straight_shaft_and_the_default_bending_tol():
    """The C path's bending_tol is the signature's default (1e-9): tangents 1.5e-10 apart are a
    straight shaft (the Python function's FlexionError), 1.5e-7 apart a bent one answered in C."""
    bent_t, straight_t = STRAIGHT_T.copy(), STRAIGHT_T.copy()
    bent_t[2] += 1.5e-7
    straight_t[2] += 1.5e-10
    got = outcome(PUBLIC, STRAIGHT_W, straight_t, 0.355)
    assert got[0] is flexjac.FlexionError
    assert_same(got, outcome(IMPL, STRAIGHT_W, straight_t, 0.355))
    assert python_calls(outcome, PUBLIC, STRAIGHT_W, bent_t, 0.355) == ["outcome"]
    assert_same(outcome(PUBLIC, STRAIGHT_W, bent_t, 0.355), outcome(IMPL, STRAIGHT_W, bent_t, 0.355))


def test_it_looks_like_the_python_function():
    """Signature (names, kinds, defaults) and docstring are the Python function's; __module__ is
    flexjac; pickle sends it by reference; `from flexjac import flexion_jacobian` and dir(flexjac)
    find it; the implementation keeps its documentation and type hints."""
    want = inspect.signature(IMPL).parameters
    got = inspect.signature(PUBLIC).parameters
    assert [(p.name, p.kind, p.default) for p in got.values()] == \
        [(p.name, p.kind, p.default) for p in want.values()]
    assert PUBLIC.__doc__ == IMPL.__doc__ and "Parameters\n" in PUBLIC.__doc__
    assert PUBLIC.__module__ == "flexjac.planar.api"
    assert PUBLIC.__name__ == PUBLIC.__qualname__ == "flexion_jacobian"
    assert repr(PUBLIC) == "<built-in function flexion_jacobian>"
    assert pickle.loads(pickle.dumps(PUBLIC)) is PUBLIC
    assert "flexion_jacobian" in dir(flexjac) and "flexion_jacobian" in flexjac.__all__
    check(IMPL)
    sig = inspect.signature(IMPL)
    assert all(p.annotation is not p.empty for p in sig.parameters.values())
    code = ("from flexjac import flexion_jacobian as f; import flexjac, inspect; "
            "assert inspect.isbuiltin(f) and flexjac.flexion_jacobian is f")
    res = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert res.returncode == 0, res.stderr


def test_two_threads_at_once_give_the_same_results():
    """Re-entrant: two threads calling the entry at once (fast path and handed-back calls
    interleaved) each get the results of one thread alone."""
    assert not two_threads_agree(PUBLIC, IMPL, W, T, L, STRAIGHT_W, STRAIGHT_T)


# --- flexjac.controller_step: the same kind of entry (eq. 4, bench row 9) -------------------------
STEP, STEP_IMPL = flexjac.controller_step, wrench_step._controller_step
TARGET = T[:, :2] + 0.01


def test_the_controller_step_entry_is_the_python_functions_step_bitwise():
    """Eq. (4) from the C entry: bit for bit the Python function's step over 300 bent shafts
    ((3,) arrays; lists; a batch), in C without entering Python, with robot_jacobian, port_hint
    and bending_tol too."""
    assert inspect.isbuiltin(STEP)
    for k in range(len(W)):
        assert_same(STEP(W[k], T[k], TARGET[k], L), STEP_IMPL(W[k], T[k], TARGET[k], L))
    lists = (list(W[0]), list(T[0]), list(TARGET[0]), L)
    assert_same(STEP(*lists), STEP_IMPL(*lists))
    assert_same(STEP(W, T, TARGET, L), STEP_IMPL(W, T, TARGET, L))
    rj = np.array([[1.0, 0.2], [-0.1, 0.9]])
    kw = dict(robot_jacobian=rj, port_hint=[0.1, 0.02], bending_tol=1e-8)
    assert_same(STEP(W[0], T[0], TARGET[0], L, **kw), STEP_IMPL(W[0], T[0], TARGET[0], L, **kw))
    assert python_calls(STEP, W[0], T[0], TARGET[0], L) == []
    assert python_calls(lambda: STEP(W[0], T[0], TARGET[0], L, **kw)) == ["<lambda>"]


STEP_CASES = [
    ("straight, no hint", (STRAIGHT_W, STRAIGHT_T, [0.31, 0.1], 0.355), {}),
    ("straight, a hint", (STRAIGHT_W, STRAIGHT_T, [0.31, 0.1], 0.355), {"port_hint": [0.1, 0.03]}),
    ("tip None", (W[0], None, TARGET[0], L), {}),
    ("wrench without ei", (W[0], None, TARGET[0], L), {"wrist_wrench": [0.0, 0.1, 0.0]}),
    ("wrist_wrench None", (W[0], T[0], TARGET[0], L), {"wrist_wrench": None}),
    ("NaN target", (W[0], T[0], [np.nan, 0.0], L), {}), ("target shape", (W[0], T[0], [0.1], L), {}),
    ("singular robot J", (W[0], T[0], TARGET[0], L), {"robot_jacobian": np.zeros((2, 2))}),
    ("robot J shape", (W[0], T[0], TARGET[0], L), {"robot_jacobian": np.eye(3)}),
    ("bad tol", (W[0], T[0], TARGET[0], L), {"bending_tol": -1.0}),
    ("unknown", (W[0], T[0], TARGET[0], L), {"x": 1}),
    ("three arguments", (W[0], T[0], TARGET[0]), {}), ("five arguments", (W[0], T[0], TARGET[0], L, 1.0), {}),
    ("length text", (W[0], T[0], TARGET[0], "L"), {}), ("text pose", ("w", T[0], TARGET[0], L), {}),
]


@pytest.mark.parametrize("case, args, kwargs", STEP_CASES, ids=[c for c, _, _ in STEP_CASES])
def test_the_controller_step_entrys_other_calls_are_the_python_functions(case, args, kwargs):
    """Straight shafts, the wrench keywords, bad targets, singular or malformed robot
    Jacobians, other argument counts: the Python function's step or its exception and message."""
    assert_same(outcome(STEP, *args, **kwargs), outcome(STEP_IMPL, *args, **kwargs))


def test_the_controller_step_entry_looks_like_the_python_function():
    want, got = inspect.signature(STEP_IMPL).parameters, inspect.signature(STEP).parameters
    assert [(p.name, p.kind, p.default) for p in got.values()] == \
        [(p.name, p.kind, p.default) for p in want.values()]
    assert STEP.__doc__ == STEP_IMPL.__doc__ and STEP.__module__ == "flexjac.wrench.step"
    assert pickle.loads(pickle.dumps(STEP)) is STEP and "controller_step" in dir(flexjac)
    check(STEP_IMPL)
