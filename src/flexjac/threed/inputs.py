"""The 3-D runtime's input checks (flexjac.threed): poses, hints, the thread count and a caller's
output array, each refused with a ValueError naming the argument (and the row where there is one).
Finiteness and the quaternions' norms are the generated C's checks (flexjac.threed words them).
The thread count and the output array are the planar batch's checks too (flexjac._runtime.batch_args,
their one definition, re-exported here)."""

from __future__ import annotations

import numpy as np

from flexjac._runtime import validate as V
from flexjac._runtime.batch_args import out_array, workers

__all__ = ["hint", "out_array", "poses", "rows", "sign_hint", "workers"]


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
