"""The bindings' loops over configurations run without the GIL when they are long (from
csrc/flexjac_gil.h's FLEXJAC_GIL_ROWS rows on), so a user's other Python threads (a GUI, a
logger, a second servo loop) go on while a large batch is computed.  Short calls keep it: a
release and reacquisition costs as much as one configuration (docs/performance.md), and no other
thread could use so short a window.

How it is seen without timing anything: a second thread appends time stamps while it holds the
GIL, and gives it up after each (time.sleep(0)).  With the interpreter's switch interval set far
above the calls' length, the main thread keeps the GIL until it waits for something; so a stamp
between the start and the end of a run of calls into C can only be taken if a call let the GIL
go.  The run is long (~0.1 s) so that the other thread gets a CPU within it on a busy machine."""

from __future__ import annotations

import sys
import threading
import time

import numpy as np

from benchmarks.workload import bent_configurations
from flexjac import _core, _wrench_fast
from flexjac.wrench import api as W
from tests.support.wrench_rows import pinned_rows

ROWS = 200_000


def stamps_during(call, times: int) -> int:
    """How many stamps the other thread took while ``call()`` ran ``times`` times."""
    stamps: list[float] = []
    stop = threading.Event()

    def count():
        while not stop.is_set():
            stamps.append(time.perf_counter())
            time.sleep(0)  # the GIL back to whoever waits for it

    interval = sys.getswitchinterval()
    sys.setswitchinterval(5.0)  # no forced switch within the calls
    try:
        other = threading.Thread(target=count)
        other.start()
        while not stamps:  # the other thread has run
            time.sleep(1e-3)
        start = time.perf_counter()
        for _ in range(times):
            call()
        end = time.perf_counter()
        stop.set()
        other.join()
    finally:
        sys.setswitchinterval(interval)
    return sum(start < s < end for s in stamps)


def test_a_long_pipeline_batch_lets_other_threads_run():
    """flexjac._core's pipeline loop (flexion_jacobian's batches below the SIMD loop's size,
    estimate, controller_step) over 2x10^5 rows."""
    work = bent_configurations(ROWS, seed=3)
    J = []
    assert stamps_during(lambda: J.append(_core.flexion_jacobian(work.wrist, work.tip, work.length, None,
                                                                 1e-9, None, None, 0)), 4) > 0
    assert np.isfinite(J[0]).all() and J[0].shape == (ROWS, 2, 2)


def test_a_long_wrench_batch_lets_other_threads_run():
    """flexjac._wrench_fast's pinned loop over 2x10^5 rows."""
    wrist, wrench, port, *_ = pinned_rows(np.linspace(0.1, 0.9, ROWS), np.linspace(-4.0, 4.0, ROWS),
                                          np.zeros(ROWS))
    out = []
    limit = W.MOMENT_SIGMAS * W.MOMENT_SD_N_M
    assert stamps_during(lambda: out.append(_wrench_fast.pinned_batch(wrist, wrench, port, 0.355, 1.15,
                                                                      limit)), 25) > 0
    assert out[0] is not None and (out[0][-1] == 0).all()
