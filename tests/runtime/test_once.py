"""The one way each feature loads its shipped model (flexjac._runtime.once.on_first_use): made
once however many threads ask first, the same object after, and a failed load tried again."""

from __future__ import annotations

import threading
import time

import pytest

import flexjac
from flexjac._runtime.once import on_first_use
from flexjac.threed import api as threed_api
from flexjac.wrench import api as wrench_api


def test_sixteen_threads_asking_at_once_get_one_object_made_once():
    calls = []

    @on_first_use
    def make():
        calls.append(1)
        time.sleep(0.05)  # long enough that every thread arrives while it is being made
        return object()

    got, barrier = [], threading.Barrier(16)

    def ask():
        barrier.wait()
        got.append(make())

    threads = [threading.Thread(target=ask) for _ in range(16)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert len(calls) == 1 and len(got) == 16 and all(g is got[0] for g in got)


def test_a_failed_load_is_tried_again_on_the_next_call():
    attempts = []

    @on_first_use
    def make():
        attempts.append(1)
        if len(attempts) == 1:
            raise OSError("the first load fails")
        return "loaded"

    with pytest.raises(OSError, match="first load fails"):
        make()
    assert make() == "loaded" and make() == "loaded" and len(attempts) == 2


def test_every_feature_loads_its_shipped_model_through_it():
    """planar's paper_model, the 3-D artifact and the wrench backend: one pattern, each the
    same object on every call, the accessor keeping its name and docstring."""
    made_by_on_first_use = on_first_use(object).__code__
    for accessor in (flexjac.paper_model, threed_api._artifact3d, wrench_api.backend):
        # the accessor is on_first_use's own function, not another cache (lru_cache also has
        # __wrapped__, and a hand-made global would also return one object)
        assert accessor.__code__ is made_by_on_first_use, accessor
        assert accessor() is accessor()
    assert flexjac.paper_model.__name__ == "paper_model"
    assert "Returns" in flexjac.paper_model.__doc__
