"""The C entry of the 3-D public functions (issue 12, threed_single): ``flexion_jacobian_3d`` and
``orientation_jacobian`` are builtin functions (``flexjac._threed.public``) whose common call
(three positional arguments) runs in C and whose every other call is the Python implementation
(``flexjac.threed._flexion_jacobian_3d`` / ``_orientation_jacobian``).  The promise: a user
cannot tell them from the Python functions except by speed: same numbers (bitwise), errors,
messages, signature, docstring, module, pickling.  J and W against finite differences:
tests/threed/test_jacobian.py."""

from __future__ import annotations

import inspect
import pickle

import numpy as np
import pytest

import flexjac
from benchmarks.threed import configurations
from flexjac.threed import api as threed
from tests.support.docstrings import check
from tests.support.entries import assert_same, outcome, python_calls, two_threads_agree

ENTRIES = [(flexjac.flexion_jacobian_3d, threed._flexion_jacobian_3d),
           (flexjac.orientation_jacobian, threed._orientation_jacobian)]
IDS = ["flexion_jacobian_3d", "orientation_jacobian"]
WRIST, TIP, L = configurations(300, seed=12)


@pytest.mark.parametrize("public, impl", ENTRIES, ids=IDS)
def test_the_common_call_is_the_python_implementations_result_bitwise(public, impl):
    """Over 300 bent shafts, (7,) float64 arrays: the C entry's J / W is bit for bit the Python
    implementation's, and within 1e-12 of the batch pipeline's row (the SIMD loop)."""
    batch = public(WRIST, TIP, L)
    for k in range(len(WRIST)):
        got = public(WRIST[k], TIP[k], L)
        assert_same(got, impl(WRIST[k], TIP[k], L))
        assert got.flags.writeable and got.flags.owndata
        np.testing.assert_allclose(got, batch[k], rtol=1e-12, atol=1e-12 * np.abs(got).max())


@pytest.mark.parametrize("public, impl", ENTRIES, ids=IDS)
def test_the_common_call_runs_no_python_code(public, impl):
    """The three-positional call with (7,) arrays enters no Python function (the ~230 ns the
    wrapper cost, issue 12); the cases the C path does not answer do (the delegation)."""
    assert inspect.isbuiltin(public)
    assert python_calls(public, WRIST[0], TIP[0], L) == []
    assert public.__name__ in python_calls(outcome, public, STRAIGHT_WRIST, STRAIGHT_TIP, 0.355)


KEYWORDS = {
    "flexion_jacobian_3d": [dict(bending_tol=1e-6), dict(bending_tol=0.0), dict(return_info=True),
                            dict(return_info=False), dict(return_info=1), dict(return_info=None),
                            dict(return_info=True, bending_tol=1e-6), dict(return_info=True, held="tip"),
                            dict(return_info_x=True), dict(held="tip"), dict(held="port"),
                            dict(port_hint=None), dict(sign_hint=[1.0, 0.0, 0.0]), dict(held="nope")],
    "orientation_jacobian": [dict(reading="registration"), dict(held="tip"), dict(bending_tol=1e-6),
                             dict(reading="registration", held="tip"), dict(reading="exact")],
}


@pytest.mark.parametrize("public, impl", ENTRIES, ids=IDS)
def test_keyword_calls_are_the_python_implementations(public, impl):
    """Any keyword (bending_tol, return_info, held, port_hint, reading, a bad value) gives the
    Python implementation's result or its exception and message."""
    for kwargs in KEYWORDS[public.__name__]:
        for k in range(5):
            assert_same(outcome(public, WRIST[k], TIP[k], L, **kwargs),
                        outcome(impl, WRIST[k], TIP[k], L, **kwargs))
        assert_same(outcome(public, WRIST[:4], TIP[:4], L, **kwargs),
                    outcome(impl, WRIST[:4], TIP[:4], L, **kwargs))
    # the keywords given by position are a TypeError, worded by the Python function
    got = outcome(public, WRIST[0], TIP[0], L, None)
    assert got[0] is TypeError and got[1].startswith(public.__name__ + "()")
    assert_same(got, outcome(impl, WRIST[0], TIP[0], L, None))


def bad_inputs():
    w, t = WRIST[0], TIP[0]
    off = w.copy()
    off[3:] *= 1.1
    nan = t.copy()
    nan[5] = np.nan
    rows_bad = TIP[:3].copy()
    rows_bad[2, 3:] *= 1 + 2e-3  # beyond QUATERNION_NORM_TOL
    return [("non-unit quaternion", (off, t, L)), ("NaN", (w, nan, L)), ("inf length", (w, t, np.inf)),
            ("wrong shape", (w[:6], t, L)), ("(7, 1)", (w[:, None], t, L)), ("strings", ("w", t, L)),
            ("list of 7 floats", (list(w), list(t), L)), ("tuple, bad quaternion", (tuple(off), t, L)),
            ("list with a string", ([*w[:6], "1"], t, L)), ("(N, 7) batch", (WRIST[:3], TIP[:3], L)),
            ("(N, 7) with a bad row", (WRIST[:3], rows_bad, L)), ("rows disagree", (WRIST[:3], TIP[:2], L)),
            ("length 0", (w, t, 0.0)), ("length -1 (int)", (w, t, -1)), ("length int 1", (w, t, 1)),
            ("length None", (w, t, None)), ("length a string", (w, t, "0.3")),
            ("length float32", (w, t, np.float32(L))), ("huge int length", (w, t, 10 ** 400)),
            ("float32 poses", (w.astype(np.float32), t, L)),
            ("strided", (np.repeat(w, 2)[::2], t, L)),
            ("two arguments", (w, t)), ("four arguments", (w, t, L, 1e-9))]


@pytest.mark.parametrize("public, impl", ENTRIES, ids=IDS)
@pytest.mark.parametrize("case, args", bad_inputs(), ids=[c for c, _ in bad_inputs()])
def test_bad_and_unusual_inputs_are_the_python_implementations(public, impl, case, args):
    """Non-unit quaternions, NaN, wrong shapes, lists, batches, length <= 0, other types, other
    argument counts: the same result, or the same exception type and message, as the Python
    implementation."""
    assert_same(outcome(public, *args), outcome(impl, *args))


STRAIGHT_WRIST = np.array([0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0])
STRAIGHT_TIP = np.array([0.0, 0.0, 0.3, 0.0, 0.0, 0.0, 1.0])


@pytest.mark.parametrize("public, impl", ENTRIES, ids=IDS)
def test_a_straight_shaft_is_the_python_implementations_error_or_lever(public, impl):
    """Tangents along the chord (no bending, path code 1): without a port_hint the same
    FlexionError as the Python implementation; with one, the lever about it."""
    got = outcome(public, STRAIGHT_WRIST, STRAIGHT_TIP, 0.355)
    assert got[0] is flexjac.FlexionError
    assert_same(got, outcome(impl, STRAIGHT_WRIST, STRAIGHT_TIP, 0.355))
    port = np.array([0.0, 0.0, 0.1])
    J = public(STRAIGHT_WRIST, STRAIGHT_TIP, 0.355, port_hint=port)
    assert_same(J, impl(STRAIGHT_WRIST, STRAIGHT_TIP, 0.355, port_hint=port))
    lever = flexjac.lever_jacobian_3d(STRAIGHT_WRIST[:3], port, 0.355, orientation=True)
    np.testing.assert_allclose(J, lever[0] if public is flexjac.flexion_jacobian_3d else lever[1],
                               atol=1e-12)


def test_return_info_from_the_c_entry_is_the_python_functions_bitwise():
    """flexion_jacobian_3d(w, t, L, return_info=True) for one configuration is answered in C (no
    Python function entered; 17 us -> 0.75 us, docs/performance.md) with the Python
    implementation's (J, FlexionInfo3D), field by field and bit for bit (the row through the
    same SIMD loop): 300 bent shafts, a straight one (path 4: NaN J, flagged), a port estimate
    outside the shaft; a refused one (a quaternion beyond the tolerance) is the Python
    function's answer: its refusal code (-6) and reason, NaN J (no batch fails for one row)."""
    public, impl = flexjac.flexion_jacobian_3d, threed._flexion_jacobian_3d
    far = TIP[0].copy()
    far[:3] = WRIST[0][:3] + 0.9 * (TIP[0][:3] - WRIST[0][:3])  # the chord shorter than bent
    off = WRIST[1].copy()
    off[3:] *= 1.1
    cases = [(WRIST[k], TIP[k]) for k in range(len(WRIST))]
    cases += [(STRAIGHT_WRIST, STRAIGHT_TIP), (WRIST[0], far), (off, TIP[1])]
    codes = set()
    for w, t in cases:
        got, want = outcome(public, w, t, L, return_info=True), outcome(impl, w, t, L, return_info=True)
        assert_same(got, want)
        if isinstance(want[1], threed.FlexionInfo3D):
            codes.add(want[1].path_code)
            assert got[0].flags.owndata and got[1].reasons == want[1].reasons
    assert {0, 4, -6} <= codes, codes
    assert python_calls(lambda: public(WRIST[0], TIP[0], L, return_info=True)) == ["<lambda>"]
    assert "flexion_jacobian_3d" in python_calls(lambda: public(WRIST[:2], TIP[:2], L, return_info=True))


HINTS = [np.array([0.0, 0.0, 0.1]), [0.0, 0.0, 0.1], (0.0, 0.0, 0.1), [True, 0, 0.1], [0.0, 0.0, 0.0],
         np.array([0.0, 0.0, np.nan]), [0.0, 0.0], "x", np.array([0.0, 0.0, 0.1], np.float32),
         np.array([[0.0, 0.0, 0.1]]), [10 ** 400, 0, 0], None]


@pytest.mark.parametrize("public, impl", ENTRIES, ids=IDS)
def test_port_hint_and_bending_tol_from_the_c_entry_are_the_python_functions(public, impl):
    """port_hint (an array, a list, a tuple; at the wrist; NaN, the wrong size, text, float32,
    (1, 3), an int too large: the Python function's errors) and bending_tol (a float, 0, -1, an
    int, text) give the Python implementation's outcome bit for bit, with and without
    return_info, for bent shafts (the hint unused) and a straight one (the lever about it, path
    1; at the wrist, no Jacobian); the common ones enter no Python function."""
    shafts = [(WRIST[k], TIP[k]) for k in range(20)] + [(STRAIGHT_WRIST, STRAIGHT_TIP)]
    extra = [{"return_info": True}] if public is flexjac.flexion_jacobian_3d else [{}]
    for w, t in shafts:
        for hint in HINTS:
            for more in [{}, *extra]:
                assert_same(outcome(public, w, t, 0.355, port_hint=hint, **more),
                            outcome(impl, w, t, 0.355, port_hint=hint, **more))
        for tol in (1e-6, 0.0, -1.0, 0, "1e-9", np.float64(1e-6)):
            assert_same(outcome(public, w, t, 0.355, bending_tol=tol, port_hint=HINTS[0]),
                        outcome(impl, w, t, 0.355, bending_tol=tol, port_hint=HINTS[0]))
    lever = public(STRAIGHT_WRIST, STRAIGHT_TIP, 0.355, port_hint=HINTS[1])
    assert np.isfinite(lever).all()
    in_c = [lambda: public(STRAIGHT_WRIST, STRAIGHT_TIP, 0.355, port_hint=HINTS[0]),
            lambda: public(WRIST[0], TIP[0], L, port_hint=HINTS[1], bending_tol=1e-6)]
    assert all(python_calls(call) == ["<lambda>"] for call in in_c)


@pytest.mark.parametrize("public, impl", ENTRIES, ids=IDS)
def test_the_c_entry_uses_the_default_bending_tol(public, impl):
    """The C path's bending_tol is the signature's default (1e-9): a shaft bent by a slope
    difference of 1.5e-7 is answered in C (no Python call) with the Python implementation's
    J / W; one bent by 1.5e-10 is straight: the same FlexionError as the Python implementation."""
    def shaft(force):
        fr = flexjac.forward_3d([0.0, 0.0, 0.0], [0.02, 0.03, 0.15], [1.0, 0.0, 0.0], force, 0.355)
        return fr.wrist_pose, fr.tip_pose, 0.355

    bent, straight = shaft(1e-5), shaft(1e-8)
    assert 1e-8 < abs(flexjac.estimate_3d(*bent).slope_difference) < 1e-6
    assert 1e-11 < abs(flexjac.estimate_3d(*straight).slope_difference) < 1e-9
    assert python_calls(public, *bent) == []
    assert_same(public(*bent), impl(*bent))
    got = outcome(public, *straight)
    assert got[0] is flexjac.FlexionError
    assert_same(got, outcome(impl, *straight))


@pytest.mark.parametrize("public, impl", ENTRIES, ids=IDS)
def test_it_looks_like_the_python_function(public, impl):
    """inspect.signature (names, kinds, defaults) and the docstring are the Python
    implementation's (help() shows them); __module__ is flexjac.threed; pickle (multiprocessing)
    sends it by reference; the implementation keeps its documentation and type hints
    (test_docstrings sees Python functions only)."""
    want = inspect.signature(impl).parameters
    got = inspect.signature(public).parameters
    assert [(p.name, p.kind, p.default) for p in got.values()] == \
        [(p.name, p.kind, p.default) for p in want.values()]
    assert public.__doc__ == impl.__doc__ and "Parameters\n" in public.__doc__
    assert public.__module__ == "flexjac.threed.api" and public.__name__ == impl.__name__
    assert public.__qualname__ == public.__name__
    assert getattr(threed, public.__name__) is public and getattr(flexjac, public.__name__) is public
    assert public.__name__ in threed.__all__ and public.__name__ in flexjac.__all__
    assert repr(public) == f"<built-in function {public.__name__}>"
    assert pickle.loads(pickle.dumps(public)) is public
    check(impl)
    sig = inspect.signature(impl)
    assert all(p.annotation is not p.empty for p in sig.parameters.values())
    assert sig.return_annotation is not sig.empty


@pytest.mark.parametrize("public, impl", ENTRIES, ids=IDS)
def test_two_threads_at_once_give_the_same_results(public, impl):
    """Re-entrant: two threads calling the entry at once (fast path and delegated calls
    interleaved) each get the results of one thread alone."""
    assert not two_threads_agree(public, impl, WRIST, TIP, L, STRAIGHT_WRIST, STRAIGHT_TIP)
