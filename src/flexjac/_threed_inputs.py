"""The 3-D runtime's input checks (flexjac.threed): poses, hints, the thread count and a caller's
output array, each refused with a ValueError naming the argument (and the row where there is one).
Finiteness and the quaternions' norms are the generated C's checks (flexjac.threed words them)."""

from __future__ import annotations

import os

import numpy as np

from flexjac import _validate as V


def rows(x, name: str, width: int) -> tuple[np.ndarray, bool]:
    """``x`` as C-contiguous float64 (N, width) and whether it was batched; finiteness is the C
    entry point's check (NONFINITE_INPUT), whose error flexjac.threed._refusal_error words as V.rows."""
    arr = V.as_array(x, name)
    if arr.ndim == 1 and arr.shape[0] == width:
        return arr[None, :], False
    if arr.ndim == 2 and arr.shape[1] == width:
        return np.ascontiguousarray(arr), True
    raise ValueError(f"{name}: expected shape ({width},) or (N, {width}), got {arr.shape}")


def poses(wrist_pose, tip_pose, where: str):
    """Both poses as (N, 7) rows (a single pose broadcast to the other's rows) and whether either
    was batched."""
    wrist, bw = rows(wrist_pose, "wrist_pose", 7)
    tip, bt = rows(tip_pose, "tip_pose", 7)
    if bw and bt and len(wrist) != len(tip):
        raise ValueError(f"{where}: wrist_pose has {len(wrist)} rows but tip_pose has {len(tip)}")
    n = max(len(wrist), len(tip))
    if len(wrist) != n:
        wrist = np.ascontiguousarray(np.broadcast_to(wrist, (n, 7)))
    if len(tip) != n:
        tip = np.ascontiguousarray(np.broadcast_to(tip, (n, 7)))
    return wrist, tip, bw or bt


def hint(value, name: str, n: int, width: int = 3):
    """A per-row hint (``port_hint``): None, or (1 or N, width) rows."""
    if value is None:
        return None
    arr, batched = rows(value, name, width)
    if batched and len(arr) not in (1, n):
        raise ValueError(f"{name} has {len(arr)} rows but the poses have {n}")
    return arr


def sign_hint(value):
    """The sign hint: None, or one finite world direction (3,)."""
    if value is None:
        return None
    arr = V.as_array(value, "sign_hint")
    if arr.shape != (3,) or not np.isfinite(arr).all():
        raise ValueError(f"sign_hint: expected 3 finite numbers (a world direction), got {arr!r}")
    return np.ascontiguousarray(arr)


def workers(value) -> int:
    """The thread count of a batch: an int >= 1, or negative as scipy's ``workers`` (-1 every CPU
    this process may run on, -2 one fewer, ...)."""
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)):
        raise ValueError(f"workers: expected an int (1, 2, ... or -1 for every CPU), got {value!r}")
    count = int(value)
    if count < 0:
        cpus = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count() or 1
        count += cpus + 1
        if count < 1:
            raise ValueError(f"workers: {value} leaves no thread on this process's {cpus} CPUs "
                             f"(-1 is every CPU, -{cpus} one)")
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
