"""Input checking shared by the public API: shapes, dtypes, finiteness."""

from __future__ import annotations

import math
import numbers

import numpy as np


def as_array(x, name: str) -> np.ndarray:
    """``x`` as a C-contiguous float64 array, refusing (ValueError naming the argument) what
    is not real numbers: text, objects, booleans, complex values (never silently cast)."""
    try:
        arr = x if isinstance(x, np.ndarray) else np.asarray(x)
    except (TypeError, ValueError, OverflowError) as exc:
        if "inhomogeneous" in str(exc) or "sequence" in str(exc):
            raise ValueError(f"{name}: expected a rectangular array of numbers, got rows of "
                             "different lengths (a ragged list)") from None
        raise ValueError(f"{name}: expected numbers (real): {exc}") from None
    if arr.dtype.kind not in "iuf":
        raise ValueError(f"{name}: expected numbers (real), got dtype {arr.dtype}")
    # one conversion for every dtype, order, byte order and alignment: the same float64 C-order
    # array (so the same numbers) whatever the caller's layout
    out = np.array(arr, dtype=np.float64, order="C", copy=None)  # keeps a 0-d input 0-d
    return out if out.flags.aligned else out.copy()


def rows(x, name: str, width: int) -> tuple[np.ndarray, bool]:
    """``x`` as a C-contiguous float64 (N, width) array, and whether it was batched.

    Raises ValueError naming the argument, the row and the column of the
    first bad value.
    """
    arr = as_array(x, name)
    if arr.ndim == 1 and arr.shape[0] == width:
        batched, arr = False, arr[None, :]
    elif arr.ndim == 2 and arr.shape[1] == width:
        batched = True
    else:
        raise ValueError(f"{name}: expected shape ({width},) or (N, {width}), got {arr.shape}")
    bad = ~np.isfinite(arr)
    if bad.any():
        r, c = np.argwhere(bad)[0]
        raise ValueError(f"{name}: non-finite value {arr[r, c]} at row {r}, column {c}")
    return np.ascontiguousarray(arr), batched


def is_real_number(x) -> bool:
    """``x`` is one real number as flexjac takes it: a Python int or float, a numpy integer or
    floating scalar, a 0-d integer or floating array, or another numbers.Real (Fraction).
    Never a bool (numpy's either), a complex (a conversion drops its imaginary part), a
    datetime or timedelta (numpy's timedelta64 is an integer subclass), text or None; the
    compiled bindings apply the same test (csrc/flexjac_args.h is_real_number)."""
    if isinstance(x, (bool, np.bool_, np.timedelta64, np.datetime64)):
        return False
    if isinstance(x, (int, float, np.integer, np.floating)):
        return True
    if isinstance(x, np.ndarray):
        return x.ndim == 0 and x.dtype.kind in "iuf"
    return isinstance(x, numbers.Real)


def _number(x, name: str) -> float:
    if not is_real_number(x):
        raise ValueError(f"{name} must be a number (real: not a bool, complex or text), got {x!r}")
    try:
        return float(x)
    except (TypeError, ValueError, OverflowError):
        raise ValueError(f"{name} must be a real number, got {x!r}") from None


def integer(x, name: str, minimum: int) -> int:
    """An integral number >= ``minimum`` (2 or 2.0; never a bool, 2.5, text)."""
    if not is_real_number(x) or not math.isfinite(float(x)) or int(x) != x or int(x) < minimum:
        raise ValueError(f"{name} must be an integer >= {minimum}, got {x!r}")
    return int(x)


def positive_scalar(x, name: str) -> float:
    value = _number(x, name)
    if not (np.isfinite(value) and value > 0):
        raise ValueError(f"{name} must be a finite number > 0 (m), got {x!r}")
    return value


def nonnegative_scalar(x, name: str) -> float:
    value = _number(x, name)
    if not (np.isfinite(value) and value >= 0):
        raise ValueError(f"{name} must be a finite number >= 0, got {x!r}")
    return value


def per_row(x, name: str, n: int) -> np.ndarray:
    """A scalar or (N,) array as a float64 (N, 1) column, finite."""
    arr = as_array(x, name)
    if arr.ndim == 0:
        arr = np.full(n, float(arr))
    if arr.shape != (n,):
        raise ValueError(f"{name}: expected a number or shape ({n},), got {arr.shape}")
    if not np.isfinite(arr).all():
        raise ValueError(f"{name}: non-finite value at row {int(np.argmax(~np.isfinite(arr)))}")
    return np.ascontiguousarray(arr[:, None])


def same_rows(x_a: np.ndarray, x_b: np.ndarray, batched_a: bool, batched_b: bool, a: str,
              b: str) -> None:
    """Both one configuration, or both batches of the same length."""
    if batched_a != batched_b:
        raise ValueError(f"{a} is {'a batch' if batched_a else 'one configuration'} but {b} is "
                         f"{'a batch' if batched_b else 'one configuration'}")
    if len(x_a) != len(x_b):
        raise ValueError(f"{a} has {len(x_a)} rows but {b} has {len(x_b)}")


def poses(wrist_pose, tip_pose) -> tuple[np.ndarray, np.ndarray, bool]:
    """The planar (wrist, tip) poses as (N, 3) rows of the same count, and whether a batch
    was given."""
    wrist, batched = rows(wrist_pose, "wrist_pose", 3)
    tip, batched_t = rows(tip_pose, "tip_pose", 3)
    same_rows(wrist, tip, batched, batched_t, "wrist_pose", "tip_pose")
    return wrist, tip, batched
