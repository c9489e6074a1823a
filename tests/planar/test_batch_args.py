"""``workers`` and ``out=`` of the planar batch Jacobian (flexjac.flexion_jacobian), with the 3-D
ones' semantics (tests/threed/test_workers.py, tests/threed/test_out.py): user promises that the thread
count changes the time, never a number; that a caller's buffer receives exactly the numbers a new
array would hold and is returned in its place; and that a bad count or buffer is refused naming
the argument, an overlapping buffer before any input is touched."""

from __future__ import annotations

import os

import numpy as np
import pytest

import flexjac
from benchmarks.workload import bent_configurations

# 3 x 8192 rows and a tail: ranges of whole chunks (512 rows), the last one short
N_ROWS = 3 * 8192 + 517
#: Where the ranges of 2 and of 3 workers start (whole chunks: flexjac_batch_workers.h)
RANGE_STARTS = (12800, 8704, 17408)
#: Rows the SIMD loop hands to the checked path: the first, the last, both sides of each boundary
STRAIGHT_ROWS = (5, N_ROWS - 1) + tuple(k + d for k in RANGE_STARTS for d in (-1, 0))


@pytest.fixture(scope="module")
def batch():
    wl = bent_configurations(N_ROWS, seed=77)
    wrist, tip, L = wl.wrist.copy(), wl.tip.copy(), wl.length
    # exactly straight shafts along +x: no port from the poses, the lever about the port_hint
    for k in STRAIGHT_ROWS:
        wrist[k] = [0.0, 0.0, 0.0]
        tip[k] = [L, 0.0, 0.0]
    # one port_hint per row, each different: a range reading another range's hints shows
    hint = np.c_[np.linspace(0.3, 0.7, N_ROWS) * L, np.zeros(N_ROWS)]
    return wrist, tip, L, hint


@pytest.mark.parametrize("workers", [2, 3, 5, -1])
def test_any_thread_count_gives_the_one_thread_answer_bit_for_bit(batch, workers):
    """Every row's J with ``workers`` threads equals one thread's exactly (each row is computed
    by the same code wherever the split puts it), the rechecked rows included; each rechecked row
    is the lever about its own port_hint; codes and ports of return_info too."""
    wrist, tip, L, hint = batch
    one = flexjac.flexion_jacobian(wrist, tip, L, port_hint=hint)
    many = flexjac.flexion_jacobian(wrist, tip, L, port_hint=hint, workers=workers)
    assert np.array_equal(one, many)
    for k in STRAIGHT_ROWS:
        np.testing.assert_allclose(many[k], flexjac.lever_jacobian(wrist[k, :2], hint[k], L), atol=1e-12)
    (J1, i1), (J2, i2) = (flexjac.flexion_jacobian(wrist, tip, L, port_hint=hint, return_info=True,
                                                   workers=k) for k in (1, workers))
    assert np.array_equal(J1, J2)
    assert np.array_equal(i1.path_code, i2.path_code) and (i2.path_code[list(STRAIGHT_ROWS)] != 0).all()
    assert np.array_equal(i1.port_position, i2.port_position, equal_nan=True)
    np.testing.assert_array_equal(i2.port_position[list(STRAIGHT_ROWS)], hint[list(STRAIGHT_ROWS)])


def test_each_range_writes_its_own_rows(batch):
    """Every row of a threaded batch written into a NaN-filled buffer is that row's own J: the
    rows on both sides of each range boundary agree with the checked scalar path (small batches
    of them, below the SIMD loop), so no range wrote into another's rows or left one unwritten."""
    wrist, tip, L, hint = batch
    for workers in (2, 3):
        buf = np.full((N_ROWS, 2, 2), np.nan)
        flexjac.flexion_jacobian(wrist, tip, L, port_hint=hint, workers=workers, out=buf)
        assert np.isfinite(buf).all()
        for k in RANGE_STARTS:
            rows = slice(k - 20, k + 20)  # 40 rows: the scalar path's batch
            scalar = flexjac.flexion_jacobian(wrist[rows], tip[rows], L, port_hint=hint[rows])
            np.testing.assert_allclose(buf[rows], scalar, rtol=1e-9, atol=1e-12)


def test_a_batch_with_workers_raises_for_the_same_row_as_one_thread(batch):
    """Bad input in one range of a threaded batch is refused as without threads: the same error
    naming the same row."""
    wrist, tip, L, _ = batch
    wrist = wrist.copy()
    wrist[2 * 8192 + 7, 2] = np.nan
    with pytest.raises(ValueError) as one:
        flexjac.flexion_jacobian(wrist, tip, L)
    with pytest.raises(ValueError) as many:
        flexjac.flexion_jacobian(wrist, tip, L, workers=2)
    assert str(one.value) == str(many.value) and "row 16391" in str(many.value)


@pytest.mark.parametrize("bad", [0, 1.5, True, "2", None, -(10**6)])
def test_a_bad_thread_count_is_refused_naming_workers(batch, bad):
    """User promise (bad input gets a clear error): workers must be an int >= 1 or a negative
    count from the CPUs (scipy's convention); a single pose, a large batch and the Model method
    check it too."""
    wrist, tip, L, _ = batch
    model = flexjac.paper_model()
    for w, t in ((wrist[:10], tip[:10]), (wrist[0], tip[0]), (wrist, tip)):
        for f in (flexjac.flexion_jacobian, model.flexion_jacobian):
            with pytest.raises(ValueError, match="workers"):
                f(w, t, L, workers=bad)


def test_minus_one_is_every_cpu_and_small_batches_still_answer(batch):
    """workers=-1 counts this process's CPUs; a batch too small to split is answered by one
    thread (the same numbers)."""
    from flexjac._runtime.batch_args import workers as _workers

    cpus = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count()
    assert _workers(-1) == cpus and _workers(np.int64(3)) == 3
    wrist, tip, L, _ = batch
    small = flexjac.flexion_jacobian(wrist[10:310], tip[10:310], L, workers=8)
    assert np.array_equal(small, flexjac.flexion_jacobian(wrist[10:310], tip[10:310], L))


# --- out= ------------------------------------------------------------------------------------
@pytest.mark.parametrize("rows", [1000, 40], ids=["simd-loop", "scalar-path"])
@pytest.mark.parametrize("keywords", [{}, {"return_info": True}, {"workers": 2}, {"hint": True}])
def test_out_receives_the_new_arrays_numbers_and_is_returned(batch, rows, keywords):
    """J in a caller's (N, 2, 2) buffer is bit-identical to the J of a call without it (the SIMD
    loop's direct write, the scalar path's copy, with per-row hints and return_info), and the
    buffer itself comes back."""
    wrist, tip, L, hint = batch
    wrist, tip = wrist[10:10 + rows], tip[10:10 + rows]  # bent shafts: no port_hint needed
    keywords = dict(keywords)
    if keywords.pop("hint", False):
        keywords["port_hint"] = hint[10:10 + rows]
    expected = flexjac.flexion_jacobian(wrist, tip, L, **keywords)
    buf = np.full((rows, 2, 2), np.nan)
    got = flexjac.flexion_jacobian(wrist, tip, L, out=buf, **keywords)
    if keywords.get("return_info"):
        (expected, _), (got, _) = expected, got
    assert got is buf and np.array_equal(buf, expected)


def test_out_for_one_configuration_and_through_the_model(batch):
    """A single pose fills a (2, 2) buffer with the fast path's numbers; Model.flexion_jacobian
    takes out too."""
    wrist, tip, L, hint = batch
    buf = np.empty((2, 2))
    assert flexjac.flexion_jacobian(wrist[3], tip[3], L, out=buf) is buf
    assert np.array_equal(buf, flexjac.flexion_jacobian(wrist[3], tip[3], L))
    big = np.empty((N_ROWS, 2, 2))
    model = flexjac.paper_model()
    assert model.flexion_jacobian(wrist, tip, L, port_hint=hint, out=big, workers=2) is big
    assert np.array_equal(big, model.flexion_jacobian(wrist, tip, L, port_hint=hint))


def test_out_of_an_effect_model_is_the_copied_result(batch, tmp_path):
    """A model without the SIMD loop (the catalogue's effect model, evaluated through
    ``evaluate``) computes as without out and copies into it; workers changes nothing."""
    toml = tmp_path / "model.toml"
    toml.write_text('name = "neutral"\nlength_m = 0.355\nei_n_m2 = 1.15\n')
    model = flexjac.load_model(toml)
    wrist, tip, L, _ = batch
    wrist, tip = wrist[10:210], tip[10:210]
    expected = model.flexion_jacobian(wrist, tip, L)
    buf = np.full((200, 2, 2), np.nan)
    assert model.flexion_jacobian(wrist, tip, L, out=buf, workers=2) is buf
    assert np.array_equal(buf, expected)


@pytest.mark.parametrize("bad", [np.empty((1000, 4)), np.empty((999, 2, 2)),
                                 np.empty((1000, 2, 2), np.float32), np.empty((1000, 2, 2), order="F"),
                                 np.empty((2, 1000, 2)).transpose(1, 0, 2), [[0.0] * 2] * 2, "out"])
def test_a_buffer_of_the_wrong_kind_is_refused_naming_out(batch, bad):
    """Shape, dtype, layout or type wrong: a ValueError that names out and says what it needs."""
    wrist, tip, L, _ = batch
    with pytest.raises(ValueError, match="out must be a writeable C-contiguous float64 array of shape"):
        flexjac.flexion_jacobian(wrist[:1000], tip[:1000], L, out=bad)
    with pytest.raises(ValueError, match=r"out must be .* of shape \(2, 2\)"):
        flexjac.flexion_jacobian(wrist[0], tip[0], L, out=np.empty((1, 2, 2)))


def test_a_read_only_buffer_and_one_overlapping_an_input_are_refused(batch):
    """User promise (never an overwritten input): out may not share memory with the poses or the
    port_hint; a read-only buffer is refused too; the input is untouched."""
    wrist, tip, L, hint = batch
    wrist, tip, n = wrist[:1000], tip[:1000], 1000
    ro = np.empty((n, 2, 2))
    ro.flags.writeable = False
    with pytest.raises(ValueError, match="read-only"):
        flexjac.flexion_jacobian(wrist, tip, L, out=ro)
    storage = np.zeros(n * 4 + n * 3)
    poses = storage[:n * 3].reshape(-1, 3)
    poses[:] = wrist
    alias = storage[n * 3 - 4:][:n * 4].reshape(-1, 2, 2)
    before = poses.copy()
    with pytest.raises(ValueError, match="out shares memory with wrist_pose"):
        flexjac.flexion_jacobian(poses, tip, L, out=alias)
    assert np.array_equal(poses, before)
    ports = np.zeros((n, 2, 2))
    with pytest.raises(ValueError, match="out shares memory with port_hint"):
        flexjac.flexion_jacobian(wrist, tip, L, port_hint=ports[:, 0], out=ports)


def test_a_single_pose_without_keywords_takes_the_c_fast_path(batch, monkeypatch):
    """The common call does not go through the Model method (the keywords' checks are skipped
    there): flexjac.flexion_jacobian answers it from the C binding alone."""
    wrist, tip, L, _ = batch
    model = flexjac.paper_model()
    expected = flexjac.flexion_jacobian(wrist[3], tip[3], L)

    def refuse(*args, **kwargs):
        raise AssertionError("the Model method was called")

    monkeypatch.setattr(model, "flexion_jacobian", refuse)
    assert np.array_equal(flexjac.flexion_jacobian(wrist[3], tip[3], L), expected)
    with pytest.raises(AssertionError, match="Model method"):
        flexjac.flexion_jacobian(wrist[3], tip[3], L, workers=2)
