"""The C entry of flexjac.estimate_from_wrench (bench row 10): a builtin function (the wrench
binding's ``public``, csrc/flexjac_public.h, made by flexjac._runtime.entry where the thin path serves
the shipped artifact) whose common call, the five positional arguments with at most
model="pinned", moment_sd and moment_sigmas, runs in C, and whose every other call is the Python
implementation ``flexjac.wrench._estimate_from_wrench``.  The promise, as for the other entries
(tests/planar/test_entry.py, tests/threed/test_entry.py): a user cannot tell it from the Python
function except by speed: the same WrenchEstimate (bitwise), errors, messages, signature,
docstring, module, pickling.  The numbers themselves: tests/wrench/test_fast.py."""

from __future__ import annotations

import dataclasses
import inspect
import pickle

import numpy as np
import pytest

import flexjac
from flexjac.wrench import api as W
from tests.support.docstrings import check
from tests.support.entries import assert_same, outcome, python_calls
from tests.support.wrench_rows import pinned_rows

PUBLIC, IMPL = flexjac.estimate_from_wrench, W._estimate_from_wrench
WRIST, WRENCH, PORT, *_ = pinned_rows(np.linspace(0.1, 0.9, 9), np.linspace(-4.0, 4.0, 9), np.zeros(9))
L, EI = 0.355, 1.15


def same_estimate(got, want):
    """Two outcomes alike: WrenchEstimate field by field (arrays and numpy scalars bitwise), or
    the same (exception type, message)."""
    if not isinstance(want, W.WrenchEstimate):
        assert_same(got, want)
        return
    assert type(got) is type(want)
    for f in dataclasses.fields(want):
        g, w = getattr(got, f.name), getattr(want, f.name)
        assert type(g) is type(w), f.name
        g_arr, w_arr = np.asarray(g), np.asarray(w)
        assert g_arr.dtype == w_arr.dtype and g_arr.shape == w_arr.shape, f.name
        assert np.array_equal(g_arr, w_arr, equal_nan=g_arr.dtype.kind == "f"), f.name


def test_the_entry_serves_the_shipped_artifact():
    assert inspect.isbuiltin(PUBLIC), "the thin path does not serve the shipped artifact"


def test_the_common_call_is_the_python_implementations_result():
    """Nine pinned shafts along the shaft and the load range, (3,)/(2,) float64 arrays: the
    Python function's WrenchEstimate, field by field; a batch too (handed back to it)."""
    for k in range(len(WRIST)):
        same_estimate(PUBLIC(WRIST[k], WRENCH[k], PORT[k], L, EI), IMPL(WRIST[k], WRENCH[k], PORT[k], L, EI))
    same_estimate(PUBLIC(WRIST, WRENCH, PORT, L, EI), IMPL(WRIST, WRENCH, PORT, L, EI))


def test_the_common_call_runs_no_python_code():
    """Bench row 10's call, and with its own keywords, enters no Python function; the calls the
    C path hands back do (the clamped model, a batch, a flagged row)."""
    args = (WRIST[3], WRENCH[3], PORT[3], L, EI)
    assert python_calls(PUBLIC, *args) == []
    calls = python_calls(lambda: PUBLIC(*args, model="pinned", moment_sd=1e-3, moment_sigmas=4.0))
    assert calls == ["<lambda>"]
    assert "estimate_from_wrench" in python_calls(lambda: PUBLIC(*args, model="clamped"))
    assert "estimate_from_wrench" in python_calls(PUBLIC, WRIST, WRENCH, PORT, L, EI)
    moment = WRENCH[3].copy()
    moment[2] = 0.05  # far beyond the moment noise: flagged, by the checked path
    assert "estimate_from_wrench" in python_calls(PUBLIC, WRIST[3], moment, PORT[3], L, EI)


KEYWORDS = [dict(model="pinned"), dict(model="clamped"), dict(model="nope"), dict(model=1),
            dict(moment_sd=1e-3), dict(moment_sd=1), dict(moment_sd=-1.0), dict(moment_sd=np.nan),
            dict(moment_sigmas=3.0), dict(moment_sigmas="x"), dict(nope=1),
            dict(model="pinnedX"), dict(moment_sd_n_m=1e-3)]  # a known name as a prefix


@pytest.mark.parametrize("kwargs", KEYWORDS, ids=[str(k) for k in KEYWORDS])
def test_keyword_calls_are_the_python_implementations(kwargs):
    for k in (0, 4, 8):
        same_estimate(outcome(PUBLIC, WRIST[k], WRENCH[k], PORT[k], L, EI, **kwargs),
                      outcome(IMPL, WRIST[k], WRENCH[k], PORT[k], L, EI, **kwargs))


def bad_inputs():
    w, f, p = WRIST[2], WRENCH[2], PORT[2]
    nan = f.copy()
    nan[1] = np.nan
    far = w[:2] + [1.0, 0.0]
    return [("NaN wrench", (w, nan, p, L, EI)), ("no port", (w, f, None, L, EI)),
            ("port beyond L", (w, f, far, L, EI)), ("length 0", (w, f, p, 0.0, EI)),
            ("ei -1", (w, f, p, L, -1.0)), ("ei int", (w, f, p, L, 1)),
            ("lists", (list(w), list(f), list(p), L, EI)), ("wrong shape", (w[:2], f, p, L, EI)),
            ("text", ("w", f, p, L, EI)), ("four arguments", (w, f, p, L)),
            ("six arguments", (w, f, p, L, EI, 1.0)), ("float32", (w.astype(np.float32), f, p, L, EI))]


@pytest.mark.parametrize("case, args", bad_inputs(), ids=[c for c, _ in bad_inputs()])
def test_bad_and_unusual_inputs_are_the_python_implementations(case, args):
    same_estimate(outcome(PUBLIC, *args), outcome(IMPL, *args))


def test_it_looks_like_the_python_function():
    want = inspect.signature(IMPL).parameters
    got = inspect.signature(PUBLIC).parameters
    assert [(p.name, p.kind, p.default) for p in got.values()] == \
        [(p.name, p.kind, p.default) for p in want.values()]
    assert PUBLIC.__doc__ == IMPL.__doc__ and PUBLIC.__module__ == "flexjac.wrench.api"
    assert PUBLIC.__name__ == PUBLIC.__qualname__ == "estimate_from_wrench"
    assert W.estimate_from_wrench is PUBLIC and pickle.loads(pickle.dumps(PUBLIC)) is PUBLIC
    check(IMPL)
