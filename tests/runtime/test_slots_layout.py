"""Result objects made in C (csrc/flexjac_slots.h): the C entries write the slots of
flexjac.wrench.WrenchEstimate and flexjac.FlexionInfo directly, without running their __init__
(bench rows 10 and 1d: the object cost more than the computation).  The promise: such an object
is an ordinary instance of its dataclass (frozen where the class is, picklable, replaceable,
every field set), the calls leak no reference, and a class the binding cannot fill this way is
refused when the layout is made, not written into.  Equality with the Python-made objects,
field by field: tests/wrench/test_entry.py and tests/planar/test_entry.py."""

from __future__ import annotations

import dataclasses
import pickle
import sys
import tracemalloc

import numpy as np
import pytest

import flexjac
from benchmarks.workload import bent_configurations
from flexjac import _core, _wrench_fast
from flexjac.planar import api as planar_api
from flexjac.planar.results import FlexionInfo
from flexjac.wrench import api as W
from tests.support.wrench_rows import pinned_rows

WRIST, WRENCH, PORT, *_ = pinned_rows(np.linspace(0.1, 0.9, 3), np.linspace(-4.0, 4.0, 3), np.zeros(3))
L, EI = 0.355, 1.15
_WORK = bent_configurations(1, seed=5)
BENT_WRIST, BENT_TIP = _WORK.wrist[0], _WORK.tip[0]


def _by_name(obj) -> dict:
    return {f.name: getattr(obj, f.name) for f in dataclasses.fields(obj)}


def c_made_estimate():
    est = flexjac.estimate_from_wrench(WRIST[1], WRENCH[1], PORT[1], L, EI)
    assert est.valid and est.model == "pinned"
    return est


def test_a_c_made_estimate_is_an_ordinary_frozen_wrench_estimate():
    """Every field set, assignment refused as for any frozen dataclass, pickle and
    dataclasses.replace round-trip it, its repr names every field."""
    est = c_made_estimate()
    fields = _by_name(est)
    assert all(v is not None for v in fields.values())
    with pytest.raises(dataclasses.FrozenInstanceError):
        est.port_arc_length = 0.0
    back = pickle.loads(pickle.dumps(est))
    for name, value in fields.items():
        assert np.array_equal(np.asarray(getattr(back, name)), np.asarray(value)), name
    moved = dataclasses.replace(est, port_force=np.float64(1.0))
    assert moved.port_force == 1.0 and moved.port_arc_length == est.port_arc_length
    assert all(f"{name}=" in repr(est) for name in fields)


def test_a_c_made_3d_info_is_an_ordinary_frozen_flexion_info_3d():
    """flexion_jacobian_3d's return_info from the C entry: FlexionInfo3D and its Estimate3D are
    frozen, pickle and dataclasses.replace round-trip them, every field is set, reasons reads."""
    from benchmarks.threed import configurations

    w3, t3, l3 = configurations(1, seed=4)
    _, info = flexjac.flexion_jacobian_3d(w3[0], t3[0], l3, return_info=True)
    est = info.estimate
    assert all(v is not None for v in _by_name(est).values())
    with pytest.raises(dataclasses.FrozenInstanceError):
        info.path_code = 3
    back = pickle.loads(pickle.dumps(info))
    assert back.path_code == info.path_code and back.reasons == info.reasons
    for name, value in _by_name(est).items():
        assert np.array_equal(np.asarray(getattr(back.estimate, name)), np.asarray(value)), name
    assert dataclasses.replace(est, twist=np.float64(1.0)).twist == 1.0


def test_single_calls_leak_no_reference():
    """The C path's shared objects (the empty reason, the model name, the path table) are held
    once per live result: after 2000 results are made and dropped, their counts are back."""
    reason, paths = W._NO_REASON, flexjac.paper_model()._paths
    for _ in range(10):  # the entries and their caches made
        c_made_estimate()
        flexjac.flexion_jacobian(BENT_WRIST, BENT_TIP, L, return_info=True)
    before = sys.getrefcount(reason), sys.getrefcount("pinned"), sys.getrefcount(paths)
    for _ in range(2000):
        c_made_estimate()
        J, info = flexjac.flexion_jacobian(BENT_WRIST, BENT_TIP, L, return_info=True)
    del J, info
    assert (sys.getrefcount(reason), sys.getrefcount("pinned"), sys.getrefcount(paths)) == before


def test_results_made_in_c_are_freed():
    """Every object a C-made result holds (numpy scalars, arrays, the estimate inside a 3-D info)
    is freed with it: 20000 results of each kind made and dropped leave under 64 KB traced
    (numpy's arrays are traced by tracemalloc; one leaked field per call would be >= 1 MB)."""
    from benchmarks.threed import configurations

    w3, t3, l3 = configurations(1, seed=4)
    w3, t3 = w3[0], t3[0]
    calls = (c_made_estimate,
             lambda: flexjac.flexion_jacobian(BENT_WRIST, BENT_TIP, L, return_info=True),
             lambda: flexjac.flexion_jacobian_3d(w3, t3, l3, return_info=True))
    for call in calls:
        call()
    tracemalloc.start()
    try:
        before = tracemalloc.get_traced_memory()[0]
        for _ in range(20000):
            for call in calls:
                call()
        grown = tracemalloc.get_traced_memory()[0] - before
    finally:
        tracemalloc.stop()
    assert grown < 64 * 1024, grown


def test_a_c_made_flexion_info_reads_like_the_python_ones():
    """return_info's FlexionInfo from the C entry: path, reason, validity, the pivot port, and
    the estimate made on first access (its slot starts empty, None)."""
    J, info = flexjac.flexion_jacobian(BENT_WRIST, BENT_TIP, L, return_info=True)
    assert type(info) is FlexionInfo and info._estimate is None
    assert info.path == "flexion" and "endpoint poses" in info.reason and bool(info.valid)
    est = info.estimate
    assert info._estimate is est
    np.testing.assert_array_equal(info.port_position, est.port_position)
    np.testing.assert_array_equal(J, planar_api._flexion_jacobian(BENT_WRIST, BENT_TIP, L))


@pytest.mark.parametrize("make", [_core.layout, _wrench_fast.layout])
def test_a_class_the_binding_cannot_fill_is_refused_by_name(make):
    """A dataclass without slots, a name that is not one of its slots, a read-only member, more
    names than a layout holds: TypeError when the layout is made, naming what is wrong."""

    @dataclasses.dataclass(frozen=True)
    class WithDict:
        a: float

    @dataclasses.dataclass(slots=True)
    class WithSlots:
        a: float

    with pytest.raises(TypeError, match="'a' is not an object slot of .*WithDict"):
        make(WithDict, ("a",))
    with pytest.raises(TypeError, match="'b' is not an object slot"):
        make(WithSlots, ("a", "b"))
    with pytest.raises(TypeError, match="'__doc__' is not an object slot"):
        make(WithSlots, ("__doc__",))
    with pytest.raises(TypeError, match="'real' is not an object slot of complex"):
        make(complex, ("real",))  # a member, but a read-only C double
    with pytest.raises(TypeError, match="at most 16 names"):
        make(WithSlots, ("a",) * 17)
    with pytest.raises(TypeError, match="a class and a tuple"):
        make("WithSlots", ("a",))
    assert make(WithSlots, ("a",)) is not None


def test_a_wrong_layout_is_refused_not_written():
    """pinned_one given another class's layout, or something that is not a layout, raises
    TypeError instead of writing an object of the wrong shape."""

    @dataclasses.dataclass(slots=True)
    class Small:
        a: float

    args = (W._NO_REASON, WRIST[1], WRENCH[1], PORT[1], L, EI, W.MOMENT_SD_N_M, W.MOMENT_SIGMAS)
    for wrong in (_wrench_fast.layout(Small, ("a",)), W.WrenchEstimate, None):
        with pytest.raises(TypeError, match="layout"):
            _wrench_fast.pinned_one(wrong, *args)
    names = tuple(f.name for f in dataclasses.fields(W.WrenchEstimate))
    est = _wrench_fast.pinned_one(_wrench_fast.layout(W.WrenchEstimate, names), *args)
    assert type(est) is W.WrenchEstimate and est.valid
