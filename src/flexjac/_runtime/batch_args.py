"""The batch keywords shared by the planar and the 3-D Jacobians (flexjac.planar.model, flexjac.threed):
``workers`` (a thread count, scipy's convention) and ``out`` (a caller's output array, numpy's),
each refused with a ValueError naming the argument."""

from __future__ import annotations

import os

import numpy as np

#: The largest thread count accepted (a C int; the bindings use at most their own cap).
MAX_WORKERS = 2**31 - 1


def workers(value) -> int:
    """The thread count of a batch: an int >= 1, or negative as scipy's ``workers`` (-1 every CPU
    this process may run on, -2 one fewer, ...)."""
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)):
        raise ValueError(f"workers: expected an int (1, 2, ... or -1 for every CPU), got {value!r}")
    count = int(value)
    if count > MAX_WORKERS:  # the bindings count threads in a C long
        raise ValueError(f"workers: {value} threads is more than a thread count can be "
                         f"(at most {MAX_WORKERS}; -1 for every CPU)")
    if count < 0:
        cpus = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count() or 1
        count += cpus + 1
        if count < 1:
            raise ValueError(f"workers: {value} leaves no thread on this process's {cpus} CPUs "
                             f"(-1 is every CPU, -{cpus} one thread)")
    if count == 0:
        raise ValueError("workers: 0 threads cannot run a batch (1, 2, ... or -1 for every CPU)")
    return count


def out_array(out, shape: tuple[int, ...], where: str, inputs: dict) -> np.ndarray:
    """A caller's ``out``: a writeable, aligned, C-contiguous float64 ndarray of ``shape`` that
    shares no memory with any of ``inputs`` (name -> the caller's argument): an input is never
    overwritten."""
    if not (isinstance(out, np.ndarray) and out.dtype == np.float64 and out.shape == shape
            and out.flags.c_contiguous and out.flags.writeable and out.flags.aligned):
        got = (f"{out.dtype} {out.shape}" + ("" if out.flags.c_contiguous else ", not C-contiguous")
               + ("" if out.flags.writeable else ", read-only")) if isinstance(out, np.ndarray) \
            else type(out).__name__
        raise ValueError(f"{where}: out must be a writeable C-contiguous float64 array of shape "
                         f"{shape}, got {got}")
    for name, arr in inputs.items():
        if isinstance(arr, np.ndarray) and np.may_share_memory(out, arr):
            raise ValueError(f"{where}: out shares memory with {name} (an input is never overwritten)")
    return out


def into(out, result: np.ndarray) -> np.ndarray:
    """``result`` in the caller's ``out`` (returned), unless the C already wrote it there; with
    ``out`` None, ``result`` itself.  The paths without a direct write copy here: the same
    numbers either way."""
    if out is None:
        return result
    if not np.may_share_memory(out, result):
        out[...] = result
    return out
