"""User promise (README "Inputs"): every public function that takes numbers computes an input
of any real dtype, byte order, memory order, stride or alignment exactly as its float64
C-order equivalent (the same bits), and refuses what is not real numbers (bool, complex,
text, datetime/timedelta, objects, a ragged list) with a ValueError that names the argument,
never casting it (a complex value's imaginary part dropped, True taken as 1).  Checked as a
property over the family (hypothesis), for the planar, wrench, rays and 3-D functions, one
configuration and batches of 3 and 65 rows (the SIMD loop starts at 64)."""

from __future__ import annotations

import dataclasses
import datetime

import numpy as np
import pytest

import flexjac
from tests.support.configurations import bent_configurations
from tests.support.wrench_rows import pinned_rows

hypothesis = pytest.importorskip("hypothesis")
st = hypothesis.strategies
hnp = pytest.importorskip("hypothesis.extra.numpy")
given, settings = hypothesis.given, hypothesis.settings

L, EI = 0.355, 1.15
SIZES = (None, 3, 65)


def _pose3d(p):
    """A planar pose (x, y, theta) as a 6-DoF pose (x, y, 0, quaternion): sensor +z along theta."""
    x, y, th = p
    # q = q_z(theta) q_y(pi/2): +z -> +x, then about z by theta (scalar last)
    s, c = np.sin(th / 2), np.cos(th / 2)
    h = np.sqrt(0.5)
    return np.array([x, y, 0.0, -s * h, c * h, s * h, c * h])


def _planar(n):
    m = n or 1
    cfg = bent_configurations(m, seed=7)
    one = (lambda v: v[0]) if n is None else (lambda v: v)
    rng = np.random.default_rng(5)
    jt = np.eye(2)[None] + rng.normal(0, 0.1, (m, 2, 2))
    return {k: one(v) for k, v in {
        "wrist_pose": cfg["wrist_pose"], "tip_pose": cfg["tip_pose"], "port_hint": cfg["port"],
        "target_position": cfg["tip_pose"][:, :2] + 1e-3, "robot_jacobian": jt,
        "wrist_position": cfg["wrist_pose"][:, :2], "port_position": cfg["port"],
        "port_arc_length": cfg["port_arc_length"], "port_force_over_ei": cfg["port_force_over_ei"],
        "j_true": jt, "j_est": jt[::-1].copy()}.items()}


def _wrench(n):
    m = n or 1
    rel = np.linspace(0.3, 0.7, m)
    wrist, wrench, port, _, _, tip = pinned_rows(rel, np.linspace(-4, 4, m) + 0.5, 0.1 * rel)
    one = (lambda v: v[0]) if n is None else (lambda v: v)
    return {"wrist_pose": one(wrist), "wrist_wrench": one(wrench), "port_position": one(port),
            "tip_pose": one(tip)}


def _rays(n):
    m = max(n or 2, 2)
    ang = np.linspace(0.2, 1.4, m)
    return {"points": -0.1 * np.c_[np.cos(ang), np.sin(ang)] + 0.01, "angles": ang}


def _threed(n):
    p = _planar(n)
    if n is None:
        return {"wrist_pose": _pose3d(p["wrist_pose"]), "tip_pose": _pose3d(p["tip_pose"]),
                "port_hint": np.r_[p["port_hint"], 0.0]}
    return {"wrist_pose": np.array([_pose3d(r) for r in p["wrist_pose"]]),
            "tip_pose": np.array([_pose3d(r) for r in p["tip_pose"]]),
            "port_hint": np.c_[p["port_hint"], np.zeros(n)]}


def _threed_port_given(n):
    p = _planar(n)
    z = (lambda v: np.r_[v, 0.0]) if n is None else (lambda v: np.c_[v, np.zeros(n)])
    rel = p["port_position"] - p["wrist_position"]
    load = rel[..., ::-1] * np.array([-1.0, 1.0])  # normal to the wrist-port line, in x-y
    return {"wrist_position": z(p["wrist_position"]), "port_position": z(p["port_position"]),
            "load_direction": z(load), "port_force_over_ei": p["port_force_over_ei"],
            "target_position": z(p["target_position"]), **_threed(n)}


# name -> (inputs, call(args, scalars), the array arguments, the scalar arguments and values)
FUNCTIONS = {
    "flexion_jacobian": (_planar, lambda a, s: flexjac.flexion_jacobian(
        a["wrist_pose"], a["tip_pose"], s["length"], port_hint=a["port_hint"],
        bending_tol=s["bending_tol"]), ("wrist_pose", "tip_pose", "port_hint"),
        {"length": L, "bending_tol": 1e-9}),
    "flexion_jacobian_info": (_planar, lambda a, s: flexjac.flexion_jacobian(
        a["wrist_pose"], a["tip_pose"], s["length"], port_hint=a["port_hint"], return_info=True),
        ("wrist_pose", "tip_pose", "port_hint"), {"length": L}),
    "estimate": (_planar, lambda a, s: flexjac.estimate(a["wrist_pose"], a["tip_pose"], s["length"]),
                 ("wrist_pose", "tip_pose"), {"length": L}),
    "controller_step": (_planar, lambda a, s: flexjac.controller_step(
        a["wrist_pose"], a["tip_pose"], a["target_position"], s["length"],
        robot_jacobian=a["robot_jacobian"]),
        ("wrist_pose", "tip_pose", "target_position", "robot_jacobian"), {"length": L}),
    "forward": (_planar, lambda a, s: flexjac.forward(
        a["wrist_position"], a["port_position"], s["length"],
        port_force_over_ei=a["port_force_over_ei"]),
        ("wrist_position", "port_position", "port_force_over_ei"), {"length": L}),
    "fixed_port_jacobian": (_planar, lambda a, s: flexjac.fixed_port_jacobian(
        a["wrist_position"], a["port_position"], a["port_arc_length"], s["length"],
        port_force_over_ei=a["port_force_over_ei"]),
        ("wrist_position", "port_position", "port_arc_length", "port_force_over_ei"), {"length": L}),
    "lever_jacobian": (_planar, lambda a, s: flexjac.lever_jacobian(
        a["wrist_position"], a["port_position"], s["length"]),
        ("wrist_position", "port_position"), {"length": L}),
    "motion_error": (_planar, lambda a, s: flexjac.motion_error(a["j_true"], a["j_est"]),
                     ("j_true", "j_est"), {}),
    "port_from_rays": (_rays, lambda a, s: flexjac.port_from_rays(
        a["points"], a["angles"], parallel_tol=s["parallel_tol"]), ("points", "angles"),
        {"parallel_tol": 1e-6}),
    "estimate_from_wrench": (_wrench, lambda a, s: flexjac.estimate_from_wrench(
        a["wrist_pose"], a["wrist_wrench"], a["port_position"], s["length"], s["ei"],
        moment_sd=s["moment_sd"], moment_sigmas=s["moment_sigmas"]),
        ("wrist_pose", "wrist_wrench", "port_position"),
        {"length": L, "ei": EI, "moment_sd": 0.5e-3, "moment_sigmas": 5.0}),
    "estimate_from_wrench_clamped": (_wrench, lambda a, s: flexjac.estimate_from_wrench(
        a["wrist_pose"], a["wrist_wrench"], a["port_position"], s["length"], s["ei"],
        model="clamped"), ("wrist_pose", "wrist_wrench", "port_position"), {"length": L, "ei": EI}),
    "fuse": (_wrench, lambda a, s: flexjac.fuse(
        s["length"], s["ei"], wrist_pose=a["wrist_pose"], tip_pose=a["tip_pose"],
        wrist_wrench=a["wrist_wrench"], port_position=a["port_position"]),
        ("wrist_pose", "tip_pose", "wrist_wrench", "port_position"), {"length": L, "ei": EI}),
    "flexion_jacobian_3d": (_threed, lambda a, s: flexjac.flexion_jacobian_3d(
        a["wrist_pose"], a["tip_pose"], s["length"], port_hint=a["port_hint"],
        bending_tol=s["bending_tol"]), ("wrist_pose", "tip_pose", "port_hint"),
        {"length": L, "bending_tol": 1e-9}),
    "lever_jacobian_3d": (_threed_port_given, lambda a, s: flexjac.lever_jacobian_3d(
        a["wrist_position"], a["port_position"], s["length"]), ("wrist_position", "port_position"),
        {"length": L}),
    "forward_3d": (_threed_port_given, lambda a, s: flexjac.forward_3d(
        a["wrist_position"], a["port_position"], a["load_direction"], a["port_force_over_ei"],
        s["length"]), ("wrist_position", "port_position", "load_direction", "port_force_over_ei"),
        {"length": L}),
    "controller_step_3d": (_threed_port_given, lambda a, s: flexjac.controller_step_3d(
        a["wrist_pose"], a["tip_pose"], a["target_position"], s["length"]),
        ("wrist_pose", "tip_pose", "target_position"), {"length": L}),
    "estimate_3d": (_threed, lambda a, s: flexjac.estimate_3d(a["wrist_pose"], a["tip_pose"],
                                                              s["length"]),
                    ("wrist_pose", "tip_pose"), {"length": L}),
}
INPUTS = {(fn, n): FUNCTIONS[fn][0](n) for fn in FUNCTIONS for n in SIZES}


def _numbers(r) -> list:
    """Every number of a result (arrays, tuples, dataclasses, floats) as arrays, in order."""
    if isinstance(r, tuple):
        return [x for v in r for x in _numbers(v)]
    if dataclasses.is_dataclass(r):
        return [x for f in dataclasses.fields(r) for x in _numbers(getattr(r, f.name))]
    if hasattr(r, "path_code"):  # FlexionInfo / FlexionInfo3D: their arrays
        return [np.asarray(getattr(r, k)) for k in ("path_code", "valid", "port_position")]
    if isinstance(r, (np.ndarray, np.generic, float, int, bool, str)):
        return [np.asarray(r)]
    return []


def _outcome(fn, args, scalars):
    try:
        return "ok", _numbers(FUNCTIONS[fn][1](args, scalars))
    except (ValueError, TypeError) as exc:  # FlexionError is a ValueError
        return type(exc).__name__, str(exc)


def _same_bits(a, b):
    assert len(a) == len(b)
    for x, y in zip(a, b):
        assert x.dtype == y.dtype and x.shape == y.shape
        if x.dtype.kind in "fc":
            assert x.tobytes() == y.tobytes(), (x, y)
        else:
            assert (x == y).all()


def _unaligned(x: np.ndarray) -> np.ndarray:
    """x's values in a packed structured array's float64 field: not aligned, rows strided."""
    rec = np.zeros(x.shape[:1] or (1,), dtype=np.dtype([("pad", "u1"), ("v", "f8", x.shape[1:])]))
    rec["v"] = x if x.ndim else x[None]
    out = rec["v"]
    assert not out.flags.aligned
    return out if x.ndim else out[0]


def _unaligned_c(x: np.ndarray) -> np.ndarray:
    """x's values in a C-contiguous float64 array one byte off alignment."""
    buf = np.zeros(x.size * 8 + 1, np.uint8)
    out = np.ndarray(x.shape, np.float64, buf.data, 1)
    out[...] = x
    assert not out.flags.aligned
    return out


def _readonly(x: np.ndarray) -> np.ndarray:
    y = np.array(x)
    y.flags.writeable = False
    return y


def _values(x: np.ndarray, dtype: np.dtype) -> np.ndarray:
    """x as ``dtype`` (scaled to mm for integer kinds, so that they are not all 0)."""
    if dtype.kind in "iumM":
        return np.asarray(np.round(x * 1000).astype(np.int64).astype(dtype))
    if dtype.kind == "b":
        return np.asarray((x != 0).astype(dtype))
    return np.asarray(x.astype(dtype))


#: Memory layouts of a numeric array (the dtype is drawn separately).
LAYOUTS = {
    "c": lambda x: x, "fortran": np.asfortranarray,
    "strided": lambda x: np.repeat(x, 2, axis=-1)[..., ::2] if x.ndim else x,
    "negative_strides": lambda x: x[::-1].copy()[::-1] if x.ndim else x,
    "readonly": lambda x: _readonly(x),
    "list": lambda x: x.tolist(),
}
F64_LAYOUTS = {"unaligned_field": _unaligned, "unaligned_c": _unaligned_c}
REAL_DTYPES = (hnp.floating_dtypes(endianness="?") | hnp.integer_dtypes(endianness="?")
               | hnp.unsigned_integer_dtypes(endianness="?"))
NOT_REAL_DTYPES = (hnp.boolean_dtypes() | hnp.complex_number_dtypes(endianness="?")
                   | hnp.unicode_string_dtypes() | hnp.byte_string_dtypes()
                   | hnp.datetime64_dtypes(endianness="?") | hnp.timedelta64_dtypes(endianness="?")
                   | st.just(np.dtype(object)))
REFUSED_LISTS = {"python_bools": lambda x: (x != 0).tolist(),
                 "python_complex": lambda x: (x + 1j).tolist(),
                 "text": lambda x: x.astype(str).tolist()}
REFUSED_SCALARS = [True, False, np.True_, np.bool_(False), 0.3 + 0j, np.complex128(0.3),
                   np.complex64(0.3), "0.3", np.str_("0.3"), b"0.3", None, np.array(True),
                   np.array(0.3 + 0j), datetime.timedelta(seconds=1), np.timedelta64(1, "s"),
                   np.datetime64("2024-01-01"), datetime.datetime(2024, 1, 1), [0.3], (0.3,)]

CASES = [(fn, name) for fn, (_, _, arrays, _) in FUNCTIONS.items() for name in arrays]
SCALAR_CASES = [(fn, name) for fn, (_, _, _, scalars) in FUNCTIONS.items() for name in scalars]


def _check_same_as_float64(fn, name, n, x):
    args = dict(INPUTS[(fn, n)])
    scalars = FUNCTIONS[fn][3]
    got = _outcome(fn, {**args, name: x}, scalars)
    want = _outcome(fn, {**args, name: np.array(x, dtype=np.float64, order="C")}, scalars)
    assert got[0] == want[0], (got, want)
    if got[0] == "ok":
        _same_bits(got[1], want[1])


@pytest.mark.parametrize("fn, name", CASES, ids=[f"{f}-{a}" for f, a in CASES])
@settings(max_examples=15, deadline=None, derandomize=True)
@given(dtype=REAL_DTYPES, layout=st.sampled_from(sorted(LAYOUTS)), n=st.sampled_from(SIZES))
def test_any_real_dtype_and_layout_is_computed_as_its_float64_c_order_equivalent(fn, name, dtype,
                                                                                  layout, n):
    x = LAYOUTS[layout](_values(np.asarray(INPUTS[(fn, n)][name]), dtype))
    _check_same_as_float64(fn, name, n, x)


@pytest.mark.parametrize("layout", sorted(F64_LAYOUTS))
@pytest.mark.parametrize("n", SIZES)
@pytest.mark.parametrize("fn, name", CASES, ids=[f"{f}-{a}" for f, a in CASES])
def test_an_unaligned_float64_array_is_computed_as_the_aligned_one(fn, name, n, layout):
    """(It was refused with a false message naming no argument, or computed by another kernel.)"""
    _check_same_as_float64(fn, name, n, F64_LAYOUTS[layout](np.asarray(INPUTS[(fn, n)][name])))


@pytest.mark.parametrize("fn, name", CASES, ids=[f"{f}-{a}" for f, a in CASES])
@settings(max_examples=12, deadline=None, derandomize=True)
@given(dtype=NOT_REAL_DTYPES, layout=st.sampled_from(sorted(LAYOUTS)), n=st.sampled_from(SIZES))
def test_what_is_not_real_numbers_is_refused_naming_the_argument(fn, name, dtype, layout, n):
    args = dict(INPUTS[(fn, n)])
    x = _values(np.asarray(args[name]), dtype)
    # (tolist() of an object array gives back floats, of some datetime units plain ints: those
    # are real numbers, so the list layout is drawn for the other kinds only)
    x = x if layout == "list" and dtype.kind in "OmM" else LAYOUTS[layout](x)
    kind_, msg = _outcome(fn, {**args, name: x}, FUNCTIONS[fn][3])
    assert kind_ in ("ValueError", "TypeError"), (dtype, msg)
    assert name in msg, msg


@pytest.mark.parametrize("kind", sorted(REFUSED_LISTS))
@pytest.mark.parametrize("n", SIZES)
@pytest.mark.parametrize("fn, name", CASES, ids=[f"{f}-{a}" for f, a in CASES])
def test_lists_of_python_bools_complex_or_text_are_refused_naming_the_argument(fn, name, n, kind):
    """(A list of Python True was taken as 1.0 by a batch of 65 and by the 3-D functions.)"""
    args = dict(INPUTS[(fn, n)])
    kind_, msg = _outcome(fn, {**args, name: REFUSED_LISTS[kind](np.asarray(args[name]))},
                          FUNCTIONS[fn][3])
    assert kind_ in ("ValueError", "TypeError") and name in msg, msg


@pytest.mark.parametrize("fn, name", SCALAR_CASES, ids=[f"{f}-{a}" for f, a in SCALAR_CASES])
@settings(max_examples=12, deadline=None, derandomize=True)
@given(value=st.sampled_from(REFUSED_SCALARS), n=st.sampled_from(SIZES))
def test_a_scalar_that_is_no_real_number_is_refused_naming_it(fn, name, value, n):
    scalars = {**FUNCTIONS[fn][3], name: value}
    kind, msg = _outcome(fn, INPUTS[(fn, n)], scalars)
    assert kind in ("ValueError", "TypeError"), (value, msg)
    assert name in msg, msg


def test_a_ragged_list_is_refused_naming_the_argument():
    for fn, name in CASES:
        args = INPUTS[(fn, 3)]
        x = np.asarray(args[name]).tolist()
        if not isinstance(x[0], list):
            continue
        x[1] = x[1][:-1]
        kind, msg = _outcome(fn, {**args, name: x}, FUNCTIONS[fn][3])
        assert kind == "ValueError" and name in msg and "ragged" in msg, (fn, name, msg)


def test_port_from_rays_options_are_refused_by_name():
    a = INPUTS[("port_from_rays", 3)]
    for bad in (True, 2.5, "2", [2, 3], 2 + 0j, None):
        with pytest.raises(ValueError, match="min_rays"):
            flexjac.port_from_rays(a["points"], a["angles"], min_rays=bad)
    for bad in (True, 1e-6j, "1e-6", [1e-6, [2]], float("nan"), -1.0):
        with pytest.raises(ValueError, match="parallel_tol"):
            flexjac.port_from_rays(a["points"], a["angles"], parallel_tol=bad)
