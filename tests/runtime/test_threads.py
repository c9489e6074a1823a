"""The compiled runtime under concurrency: 4 threads on different inputs get exactly the
results of serial calls (single calls and batches), and batch calls release the GIL."""

from __future__ import annotations

import threading
import time

import numpy as np
import pytest

import flexjac
from benchmarks.workload import bent_configurations
from flexjac._runtime import batch_build as B

N_THREADS = 4


def _run_concurrently(work):
    """work(k) in N_THREADS threads released together; their return values, or the first error."""
    barrier = threading.Barrier(N_THREADS)
    results: list = [None] * N_THREADS
    errors: list = []

    def target(k):
        try:
            barrier.wait()
            results[k] = work(k)
        except BaseException as exc:  # noqa: BLE001  (re-raised in the main thread)
            errors.append(exc)

    threads = [threading.Thread(target=target, args=(k,)) for k in range(N_THREADS)]
    for t in threads:
        t.start()
    for t in threads:
        t.join(timeout=300)
    if errors:
        raise errors[0]
    return results


@pytest.fixture(scope="module")
def inputs():
    """One workload per thread (different seeds: different inputs)."""
    flexjac.paper_model()  # compile and load before the threads start
    return [bent_configurations(20000, seed=100 + k) for k in range(N_THREADS)]


def test_single_calls_from_four_threads_match_serial_calls(inputs):
    rows = 500
    serial = [[flexjac.flexion_jacobian(w.wrist[i], w.tip[i], w.length) for i in range(rows)]
              for w in inputs]
    steps = [[flexjac.controller_step(w.wrist[i], w.tip[i], w.target[i], w.length)
              for i in range(rows)] for w in inputs]

    def work(k):
        w = inputs[k]
        out = []
        for _ in range(4):  # several passes, to overlap with the other threads
            out = [flexjac.flexion_jacobian(w.wrist[i], w.tip[i], w.length) for i in range(rows)]
            st = [flexjac.controller_step(w.wrist[i], w.tip[i], w.target[i], w.length)
                  for i in range(rows)]
        return out, st

    for k, (out, st) in enumerate(_run_concurrently(work)):
        assert all(np.array_equal(a, b) for a, b in zip(out, serial[k]))
        assert all(np.array_equal(a, b) for a, b in zip(st, steps[k]))


def test_batches_from_four_threads_match_serial_calls(inputs):
    model = flexjac.paper_model()
    assert B.kernel_for(model) is not None, "the SIMD batch loop is not available"
    serial = [flexjac.flexion_jacobian(w.wrist, w.tip, w.length) for w in inputs]
    serial_info = [flexjac.flexion_jacobian(w.wrist, w.tip, w.length, return_info=True)
                   for w in inputs]

    def work(k):
        w = inputs[k]
        for _ in range(10):
            J = flexjac.flexion_jacobian(w.wrist, w.tip, w.length)
            Ji, info = flexjac.flexion_jacobian(w.wrist, w.tip, w.length, return_info=True)
        return J, Ji, info

    for k, (J, Ji, info) in enumerate(_run_concurrently(work)):
        assert np.array_equal(J, serial[k])
        assert np.array_equal(Ji, serial_info[k][0])
        assert np.array_equal(info.path_code, serial_info[k][1].path_code)
        assert np.array_equal(info.estimate.port_position, serial_info[k][1].estimate.port_position)


def test_first_use_from_four_threads_builds_and_loads_once():
    """A fresh Model's batch loop requested by 4 threads at once: one load, one object."""
    model = flexjac.Model()
    w = bent_configurations(B.MIN_ROWS * 2, seed=9)
    got = _run_concurrently(lambda k: (B.kernel_for(model),
                                       model.flexion_jacobian(w.wrist, w.tip, w.length)))
    assert len({id(ext) for ext, _ in got}) == 1
    assert all(np.array_equal(J, got[0][1]) for _, J in got)


def test_batch_calls_release_the_gil():
    """Python code in another thread runs while a large batch is in the C loop."""
    model = flexjac.paper_model()
    if B.kernel_for(model) is None:
        pytest.skip("the SIMD batch loop is not available")
    w = bent_configurations(1_000_000, seed=3)
    stamps: list[float] = []
    stop = threading.Event()

    def ticker():
        while not stop.is_set():
            stamps.append(time.perf_counter())
            time.sleep(0)

    t = threading.Thread(target=ticker)
    t.start()
    try:
        inside = 0
        for _ in range(5):  # a loaded machine may not schedule the ticker every time
            t0 = time.perf_counter()
            flexjac.flexion_jacobian(w.wrist, w.tip, w.length)
            t1 = time.perf_counter()
            inside = sum(t0 + 0.1 * (t1 - t0) < s < t1 - 0.1 * (t1 - t0) for s in list(stamps))
            if inside:
                break
    finally:
        stop.set()
        t.join()
    assert inside > 0, "no Python code ran in another thread during the batch call"
