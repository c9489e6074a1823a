"""The SIMD batch loop (generated/c/flexjac_batch.c, built with -ffast-math) against the
checked scalar path, and its dispatch from the public API."""

from __future__ import annotations

import json
import shutil
import subprocess
import sys

import numpy as np
import pytest

import flexjac
from benchmarks.workload import bent_configurations as bench_configurations
from benchmarks.workload import max_rel_error
from flexjac._runtime import batch_build as B
from flexjac._runtime.errors import FlexionError, StaleBuildError
from flexjac.planar import results as R

TOL = flexjac.BENDING_TOL


@pytest.fixture(scope="module")
def model():
    return flexjac.paper_model()


@pytest.fixture(scope="module")
def ext(model):
    e = B.kernel_for(model)
    if e is None:
        pytest.skip("the SIMD batch loop could not be built here")
    return e


def scalar(model, W, T, L, hint=None, tol=TOL):
    """The checked scalar path: J (N, 2, 2), codes, estimate."""
    codes = np.empty(len(W), dtype=np.int32)
    est = np.empty((len(W), 7))
    J = model._fast(W, T, L, hint, tol, codes, est)
    return J.reshape(-1, 2, 2), codes, est


def test_status_codes_are_the_runtime_path_codes(ext):
    assert (ext.FLEXION, ext.NO_PORT_STRAIGHT, ext.NO_PORT_OUTSIDE, ext.NO_PORT_NONFINITE) == (
        R.FLEXION, R.NO_PORT_STRAIGHT, R.NO_PORT_OUTSIDE, R.NO_PORT_NONFINITE)
    assert ext.n_estimate == 7


@pytest.mark.parametrize("make", ["bench", "forward"])
def test_fast_math_loop_agrees_with_the_checked_scalar_path(model, ext, make, bent):
    """Relative 1e-9 or better (row-wise) on random bent configurations; identical codes."""
    if make == "bench":
        w = bench_configurations(20000, seed=7)
        W, T, L = w.wrist, w.tip, w.length
    else:
        W, T, L = bent["wrist_pose"], bent["tip_pose"], bent["length"]
    Js, cs, es = scalar(model, W, T, L)
    codes = np.empty(len(W), dtype=np.int32)
    est = np.empty((len(W), 7))
    J, flagged = ext.flexion_jacobian(W, T, L, TOL, codes, est)
    assert np.array_equal(codes, cs)
    assert flagged.size == 0 and (cs == R.FLEXION).all()
    assert max_rel_error(J, Js) < 1e-9
    assert max_rel_error(est, es) < 1e-9
    J2, flagged2 = ext.flexion_jacobian(W, T, L, TOL, None, None)  # the J-only loop
    assert flagged2.size == 0 and max_rel_error(J2, Js) < 1e-9


def test_unwrapped_angles_agree(model, ext):
    """Trackers may report angles unwrapped by turns of 2 pi: the loop takes tan(theta) of them."""
    w = bench_configurations(5000, seed=21)
    k = np.random.default_rng(0).integers(-10, 11, (len(w), 2))
    W, T = w.wrist.copy(), w.tip.copy()
    W[:, 2] += 2 * np.pi * k[:, 0]
    T[:, 2] += 2 * np.pi * k[:, 1]
    Js, cs, _ = scalar(model, W, T, w.length)
    J, info = flexjac.flexion_jacobian(W, T, w.length, return_info=True)
    assert np.array_equal(info.path_code, cs)
    assert max_rel_error(J, Js) < 1e-9


def _degenerate(n: int = 256):
    """A batch mixing bent, straight (exactly and within tolerance) and port-outside rows."""
    w = bench_configurations(n, seed=11)
    W, T = w.wrist.copy(), w.tip.copy()
    phi = np.arctan2(T[:, 1] - W[:, 1], T[:, 0] - W[:, 0])
    kind = np.arange(n) % 4
    W[kind == 1, 2] = T[kind == 1, 2] = phi[kind == 1]  # straight: slope difference 0
    W[kind == 2, 2] = phi[kind == 2] + 1e-11  # straight within bending_tol
    T[kind == 2, 2] = phi[kind == 2]
    W[kind == 3, 2] = phi[kind == 3] + 0.02  # equal signed slopes: a = 3 L s / 0 ... outside
    T[kind == 3, 2] = phi[kind == 3] + 0.019
    return W, T, w.length, kind


def test_degenerate_rows_get_the_scalar_paths_codes(model, ext):
    W, T, L, kind = _degenerate()
    Js, cs, es = scalar(model, W, T, L)
    assert set(cs[kind == 1]) == {R.NO_PORT_STRAIGHT} and set(cs[kind == 2]) == {R.NO_PORT_STRAIGHT}
    assert set(cs[kind == 3]) == {R.NO_PORT_OUTSIDE}
    codes = np.empty(len(W), dtype=np.int32)
    J, flagged = ext.flexion_jacobian(W, T, L, TOL, codes, None)
    assert np.array_equal(codes, cs)  # the loop's own, branch-free status
    assert np.array_equal(flagged, np.flatnonzero(cs))
    assert np.isnan(J[flagged]).all()
    ok = cs == R.FLEXION
    assert max_rel_error(J[ok], Js[ok]) < 1e-9


def lever_eq17(wrist_xy, port, length):
    """Eq. (17) in (5) written out, per row: I - (L/d)(I - u u^T), u = (p_p - p_w)/d;
    J = d p_tip / d p_wrist, world frame, rows (x_t, y_t), columns (x_w, y_w)."""
    d = np.broadcast_to(port, wrist_xy.shape) - wrist_xy
    r = np.hypot(*d.T)
    u = d / r[:, None]
    P = np.eye(2)[None] - u[:, :, None] * u[:, None, :]
    return np.eye(2)[None] - (length / r)[:, None, None] * P


def test_public_api_returns_the_scalar_paths_answer(model, ext):
    """Through flexion_jacobian the path codes are the scalar path's, the bent rows agree with it
    (1e-9), and the flagged rows are what the documented fallback says, computed here: eq. (17)
    about the row's port_hint, or NaN without one."""
    W, T, L, kind = _degenerate()
    hint = np.ascontiguousarray(W[:, :2] + 0.5 * (T[:, :2] - W[:, :2]))
    for h in (None, hint, hint[0].copy()):
        Js, cs, es = scalar(model, W, T, L, h)
        J, info = flexjac.flexion_jacobian(W, T, L, port_hint=h, return_info=True)
        assert np.array_equal(info.path_code, cs)
        bad = cs != R.FLEXION
        assert bad.sum() == 3 * len(W) // 4
        if h is None:
            assert np.isnan(J[bad]).all()
        else:
            expected = lever_eq17(W[:, :2], h, L)
            np.testing.assert_allclose(J[bad], expected[bad], rtol=1e-12, atol=1e-14)
        assert max_rel_error(J[~bad], Js[~bad]) < 1e-9
        assert np.allclose(info.estimate.port_arc_length[~bad], es[~bad, 0], rtol=1e-9)
    J = flexjac.flexion_jacobian(W, T, L, port_hint=hint)  # no return_info: the fast dispatch
    Js, cs, _ = scalar(model, W, T, L, hint)
    bad = cs != R.FLEXION
    np.testing.assert_allclose(J[bad], lever_eq17(W[:, :2], hint, L)[bad], rtol=1e-12, atol=1e-14)
    assert max_rel_error(J, Js) < 1e-9


def test_rows_within_rounding_of_a_threshold_are_decided_by_the_scalar_path(model, ext):
    w = bench_configurations(128, seed=5)
    W, T, L = w.wrist, w.tip, w.length
    _, _, es = scalar(model, W, T, L)
    sd = np.abs(es[:, 6])
    for tol in (sd[3] * (1 - 1e-14), sd[3] * (1 + 1e-14)):  # row 3 sits on the threshold
        Js, cs, _ = scalar(model, W, T, L, tol=tol)
        J, info = flexjac.flexion_jacobian(W, T, L, return_info=True, bending_tol=tol)
        assert np.array_equal(info.path_code, cs)
        assert np.array_equal(J[3], Js[3], equal_nan=True)
        codes = np.empty(len(W), dtype=np.int32)
        _, flagged = ext.flexion_jacobian(W, T, L, tol, codes, None)
        assert 3 in flagged  # the loop leaves it to the scalar path


def test_errors_are_the_scalar_paths(model, ext):
    W, T, L, kind = _degenerate()
    with pytest.raises(FlexionError, match=r"configuration 1: straight shaft") as fast_err:
        flexjac.flexion_jacobian(W, T, L)
    with pytest.raises(FlexionError, match=r"configuration 1: straight shaft") as scalar_err:
        model._fast(W, T, L, None, TOL, None, None)
    assert str(fast_err.value) == str(scalar_err.value)
    w = bench_configurations(200, seed=1)
    for bad in (np.nan, np.inf):
        W2 = w.wrist.copy()
        W2[150, 1] = bad
        with pytest.raises(ValueError, match="row 150, column 1"):
            flexjac.flexion_jacobian(W2, w.tip, w.length)
        assert ext.flexion_jacobian(W2, w.tip, w.length, TOL, None, None) is None
    T2 = w.tip.copy()
    T2[77, :2] = w.wrist[77, :2]
    with pytest.raises(ValueError, match="coincide at row 77"):
        flexjac.flexion_jacobian(w.wrist, T2, w.length)
    with pytest.raises(ValueError, match="length"):
        flexjac.flexion_jacobian(w.wrist, w.tip, -1.0)
    with pytest.raises(ValueError, match="port_hint"):
        flexjac.flexion_jacobian(w.wrist, w.tip, w.length, port_hint=np.zeros((3, 2)))


def test_large_batches_use_the_loop_and_small_ones_the_scalar_path(model, ext, monkeypatch):
    w = bench_configurations(B.MIN_ROWS * 4, seed=2)
    calls = []
    real = B.flexion
    monkeypatch.setattr(B, "flexion", lambda *a: calls.append(len(a[1])) or real(*a))
    J = flexjac.flexion_jacobian(w.wrist, w.tip, w.length)
    J_small = flexjac.flexion_jacobian(w.wrist[:B.MIN_ROWS - 1], w.tip[:B.MIN_ROWS - 1], w.length)
    J1 = flexjac.flexion_jacobian(w.wrist[0], w.tip[0], w.length)
    assert calls == [B.MIN_ROWS * 4]
    Js = scalar(model, w.wrist, w.tip, w.length)[0]
    assert np.array_equal(J_small, Js[:B.MIN_ROWS - 1]) and np.array_equal(J1, Js[0])
    assert max_rel_error(J, Js) < 1e-9
    # lists and other dtypes are converted once, then take the loop too
    J_list = flexjac.flexion_jacobian(w.wrist.tolist(), w.tip.astype(np.float32), w.length)
    assert calls == [B.MIN_ROWS * 4] * 2 and J_list.shape == (len(w), 2, 2)


def test_loading_the_loop_leaves_denormals_alone(ext):
    """Linked without -ffast-math: no crtfastmath.o setting flush-to-zero for the process."""
    tiny = sys.float_info.min
    assert tiny / 4 > 0.0
    assert np.float64(tiny) / 4 > 0


def test_the_loop_vectorizes():
    """gcc reports each of the three loops vectorized (the two on one array per coordinate and
    the rows loop the binding runs), calling libmvec's vector tan (no scalar fallback)."""
    model = flexjac.paper_model()
    entry = model.backend.manifest["batch"]
    src = model.backend.folder / entry["c_source"]
    cc = B.find_compiler().split()
    proc = subprocess.run([*cc, *B.KERNEL_FLAGS, "-c", str(src), f"-I{src.parent}", "-o", "/dev/null",
                           "-fopt-info-vec-optimized"], capture_output=True, text=True)
    version = subprocess.run([*cc, "--version"], capture_output=True, text=True).stdout
    if proc.returncode != 0 or "Free Software Foundation" not in version:
        pytest.skip("not gcc, or it cannot build the loop")
    # the line on which each generated function starts, and the lines of its vectorized loops
    text = src.read_text().splitlines()
    starts = sorted((i + 1, name) for i, ln in enumerate(text) for name in entry["symbols"]
                    if ln.startswith(("void ", "int ")) and f" {name}(" in ln)
    assert [name for _, name in starts] == entry["symbols"]
    loops = {int(ln.split(":")[1]) for ln in proc.stderr.splitlines() if "loop vectorized" in ln}
    owner = {line: max((start, name) for start, name in starts if start <= line)[1] for line in loops}
    loops_of = {name: sorted(ln for ln, o in owner.items() if o == name) for name in entry["symbols"]}
    one = "flexjac_batch_flexion_jacobian_one"
    assert all(loops_of[name] for name in entry["symbols"] if name != one), (loops_of, proc.stderr)
    assert not loops_of[one]  # one configuration: straight-line code


def test_manifest_registers_the_loop():
    model = flexjac.paper_model()
    m = model.backend.manifest
    assert m["batch"]["c_source"] in m["files"] and m["batch"]["c_header"] in m["files"]
    ops = m["batch"]["operations"]["flexjac_batch_flexion_jacobian"]
    assert ops["div"] <= 4 and ops["tan"] == 2 and "atan2" not in ops
    text = (model.backend.folder / m["batch"]["c_source"]).read_text()
    assert "do not edit" in text and f"{ops['total']} floating-point operations" in text


def test_a_hand_edited_loop_is_refused(tmp_path):
    model = flexjac.paper_model()
    folder = tmp_path / "gen"
    shutil.copytree(model.backend.folder, folder)
    manifest = json.loads((folder / "manifest.json").read_text())
    src = folder / manifest["batch"]["c_source"]
    src.write_text(src.read_text().replace("status[i] = st;", "status[i] = 0;"))
    with pytest.raises(StaleBuildError, match="does not match its manifest hash"):
        B.build(src, manifest["files"][manifest["batch"]["c_source"]])


def test_the_build_key_includes_the_flags(monkeypatch):
    model = flexjac.paper_model()
    entry = model.backend.manifest["batch"]
    src = model.backend.folder / entry["c_source"]
    h = model.backend.manifest["files"][entry["c_source"]]
    cc = B.find_compiler()
    key = B.build_key(src, h, cc)
    monkeypatch.setattr(B, "KERNEL_FLAGS", tuple(f for f in B.KERNEL_FLAGS if f != "-ffast-math"))
    assert B.build_key(src, h, cc) != key


def test_the_loop_can_be_turned_off(monkeypatch):
    monkeypatch.setenv("FLEXJAC_BATCH", "0")
    m = flexjac.Model()
    assert B.kernel_for(m) is None
    w = bench_configurations(B.MIN_ROWS * 2, seed=4)
    J = m.flexion_jacobian(w.wrist, w.tip, w.length)
    assert np.array_equal(J, scalar(m, w.wrist, w.tip, w.length)[0])
