"""The one way a feature loads its shipped model: on first use, once, under a lock."""

from __future__ import annotations

import functools
import threading
from collections.abc import Callable
from typing import TypeVar

_T = TypeVar("_T")


def on_first_use(make: Callable[[], _T]) -> Callable[[], _T]:
    """``make`` as an accessor: ``make()`` runs on the first call (one thread makes it, the
    others wait for it) and every later call returns that same object without taking the
    lock.  An exception leaves nothing made, so the next call tries again."""
    lock = threading.Lock()
    made: list[_T] = []

    @functools.wraps(make)
    def get() -> _T:
        if not made:
            with lock:
                if not made:
                    made.append(make())
        return made[0]

    return get
