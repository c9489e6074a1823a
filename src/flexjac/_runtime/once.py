"""The one way a feature loads its shipped model: on first use, once, under a lock."""

from __future__ import annotations

import functools
import threading
from collections.abc import Callable
from typing import TypeVar

_T = TypeVar("_T")


def on_first_use(make: Callable[..., _T], *, vary: Callable[..., _T] | None = None) -> Callable[..., _T]:
    """``make`` as an accessor: ``make()`` runs on the first call (one thread makes it, the
    others wait for it) and every later call returns that same object without taking the
    lock.  An exception leaves nothing made, so the next call tries again.  ``vary``: where
    the accessor is given keyword options (``paper_model(noise=...)``), it returns
    ``vary(made, **options)``, a variant of the one object made (``make`` is still called
    without them); without ``vary`` an accessor takes no options."""
    lock = threading.Lock()
    made: list[_T] = []

    @functools.wraps(make)
    def get(**options) -> _T:
        if not made:
            with lock:
                if not made:
                    made.append(make())
        if options and vary is not None:
            return vary(made[0], **options)
        if options:
            raise TypeError(f"{make.__name__}() takes no arguments, got {sorted(options)}")
        return made[0]

    return get
