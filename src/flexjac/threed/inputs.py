"""The 3-D runtime's input checks (flexjac.threed): poses, hints, weights, the thread count and a
caller's output array, each refused with a ValueError naming the argument (and the row where
there is one).  Every number goes through the shared gates of flexjac._runtime.validate (V.*),
so what they refuse (text, booleans, complex values, ...) the 3-D functions refuse too.
Finiteness of the poses and the quaternions' norms are the generated C's checks (flexjac.threed
words them).  The thread count and the output array are the planar batch's checks too
(flexjac._runtime.batch_args, their one definition, re-exported here)."""

from __future__ import annotations

import numpy as np

from flexjac._runtime import validate as V
from flexjac._runtime.batch_args import out_array, workers
from flexjac._runtime.validate import nonnegative_scalar, positive_scalar

__all__ = ["common_rows", "hint", "nonnegative_scalar", "out_array", "poses", "positive_number",
           "positive_scalar", "rows", "scalar_first", "sign_hint", "tangents", "workers"]


def rows(x, name: str, width: int) -> tuple[np.ndarray, bool]:
    """``x`` as C-contiguous float64 (N, width) and whether it was batched; finiteness is the C
    entry point's check (NONFINITE_INPUT), whose error flexjac.threed._refusal_error words as V.rows."""
    arr = V.as_array(x, name)
    if arr.ndim == 1 and arr.shape[0] == width:
        return arr[None, :], False
    if arr.ndim == 2 and arr.shape[1] == width:
        return np.ascontiguousarray(arr), True
    raise ValueError(f"{name}: expected shape ({width},) or (N, {width}), got {arr.shape}")


def common_rows(named: dict[str, tuple[np.ndarray, bool]], where: str, *,
                one_row_batches: bool = False) -> int:
    """The row count N of arguments given as (rows, batched): every batch has the same N, and a
    single row (not batched) broadcasts to it; with ``one_row_batches`` a (1, width) batch does
    too.  N is the batches' count, so a single row with an empty batch is an empty batch
    (N = 0), as numpy broadcasts (1,) against (0,)."""
    batches = {name: len(arr) for name, (arr, batched) in named.items()
               if batched and not (one_row_batches and len(arr) == 1)}
    if not batches:
        return 1
    first, n = next(iter(batches.items()))
    for name, count in batches.items():
        if count != n:
            raise ValueError(f"{where}: {first} has {n} rows but {name} has {count}")
    return n


def poses(wrist_pose, tip_pose, where: str):
    """Both poses as (N, 7) rows (a single pose broadcast to the other's rows) and whether either
    was batched."""
    wrist, bw = rows(wrist_pose, "wrist_pose", 7)
    tip, bt = rows(tip_pose, "tip_pose", 7)
    n = common_rows({"wrist_pose": (wrist, bw), "tip_pose": (tip, bt)}, where)
    if len(wrist) != n:
        wrist = np.ascontiguousarray(np.broadcast_to(wrist, (n, 7)))
    if len(tip) != n:
        tip = np.ascontiguousarray(np.broadcast_to(tip, (n, 7)))
    return wrist, tip, bw or bt


def hint(value, name: str, n: int, width: int = 3, finite: bool = True):
    """A per-row hint (``port_hint``): None, or finite (1 or N, width) rows.  Refused at input
    when a value is not finite, even where no row would need the hint: a NaN is a mistake
    whether or not this batch happens to read it.  ``finite=False`` (return_info): a non-finite
    row of a per-row hint (N, width) is that row's refusal (the C's NONFINITE_INPUT), not the
    call's; one hint for every row is the call's argument and still refused."""
    if value is None:
        return None
    arr, batched = rows(value, name, width)
    if finite or not batched or len(arr) != n:
        arr, batched = V.rows(value, name, width)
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


def positive_number(value, name: str, unit: str) -> float:
    """A finite number > 0 in ``unit`` (a weight, a scale), through the shared scalar gate
    (V.nonnegative_scalar: a real number, not text, a bool or a complex value)."""
    try:
        x = nonnegative_scalar(value, name)
    except ValueError:
        x = None
    if x is None or not x > 0:
        raise ValueError(f"{name}: expected a finite real number > 0 ({unit}), got {value!r} "
                         f"({type(value).__name__})")
    return x


def tangents(q: np.ndarray) -> np.ndarray:
    """The sensor +z axes, world, (N, 3), of quaternions (N, 4) scalar last (x, y, z, w), each
    divided by its norm: the third column of the rotation matrix."""
    q = q / np.linalg.norm(q, axis=1, keepdims=True)
    x, y, z, w = q.T
    return np.column_stack([2 * (x * z + w * y), 2 * (y * z - w * x), 1 - 2 * (x * x + y * y)])


def scalar_first(wrist: np.ndarray, tip: np.ndarray, codes: np.ndarray, angle: float) -> str | None:
    """The argument ("wrist_pose", "tip_pose" or "wrist_pose and tip_pose") whose quaternions
    look scalar first, or None.  A pose looks so when its +z, once the columns are read as
    (w, x, y, z), is within ``angle`` (rad) of the chord in every row with finite numbers, and
    as given is beyond ``angle`` in more than half of them and in the first row off the flexion
    path (``codes`` != 0).  (Not "beyond in every row": a misread rotation's +z points anywhere,
    within 0.5 rad of the chord in 6 % of rows.)  A batch of correct poses is dismissed by that
    first row before any other row is looked at.  One row (a single pose or a batch of one) is
    never judged: the rule reads a share of rows, and one row's geometry is no such evidence."""
    if len(wrist) < 2:
        return None
    finite = np.isfinite(wrist).all(axis=1) & np.isfinite(tip).all(axis=1)
    first = np.flatnonzero((codes != 0) & finite)
    if first.size == 0:
        return None
    cos = np.cos(angle)

    def looks(pose, rows, share):
        chord = tip[rows, :3] - wrist[rows, :3]
        norm = np.linalg.norm(chord, axis=1)
        if not (norm > 0).all() or not (np.linalg.norm(pose[rows, 3:], axis=1) > 0).all():
            return False
        chord = chord / norm[:, None]
        given = (tangents(pose[rows, 3:]) * chord).sum(axis=1)
        reordered = (tangents(pose[rows][:, [4, 5, 6, 3]]) * chord).sum(axis=1)
        return bool((given < cos).mean() > share and (reordered > cos).all())

    names = []
    for pose, name in ((wrist, "wrist_pose"), (tip, "tip_pose")):
        # the first flagged row alone (a batch of right poses is decided here), then every row
        if looks(pose, first[:1], 0.5) and looks(pose, np.flatnonzero(finite), 0.5):
            names.append(name)
    return " and ".join(names) or None
