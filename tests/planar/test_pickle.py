"""User promise: every result can cross a process boundary.  estimate() results, FlexionInfo
(from flexion_jacobian(return_info=True)) and the results of an EffectModel (load_model)
pickle and unpickle to equal values, and a multiprocessing.Pool.map (2 processes) can return
them, as the 3-D results could already."""

from __future__ import annotations

import multiprocessing
import pickle

import numpy as np
import pytest

import flexjac
from tests.support.configurations import bent_configurations

CFG = bent_configurations(4, seed=3)
L = CFG["length"]
_MODEL = None  # the model the Pool's workers use (inherited through fork)


def _fields(r) -> dict:
    keys = ("port_arc_length", "port_force_over_ei", "port_deflection", "port_position",
            "chord_angle", "slope_difference", "path_code", "valid", "reason")
    if isinstance(r, flexjac.FlexionInfo):
        keys = ("path_code", "path", "valid", "reason", "port_position")
        return {**{k: np.asarray(getattr(r, k)) for k in keys},
                **{f"estimate.{k}": v for k, v in _fields(r.estimate).items()}}
    return {k: np.asarray(getattr(r, k)) for k in keys}


def _assert_equal(a, b):
    fa, fb = _fields(a), _fields(b)
    assert fa.keys() == fb.keys()
    for k in fa:
        if fa[k].dtype.kind == "f":
            assert fa[k].tobytes() == fb[k].tobytes(), k
        else:
            np.testing.assert_array_equal(fa[k], fb[k], err_msg=k)


def _results(model, row):
    w = CFG["wrist_pose"] if row is None else CFG["wrist_pose"][row]
    t = CFG["tip_pose"] if row is None else CFG["tip_pose"][row]
    hint = CFG["port"] if row is None else CFG["port"][row]
    est = model.estimate(w, t, L, port_hint=hint) if model is not None else flexjac.estimate(w, t, L)
    fj = model.flexion_jacobian if model is not None else flexjac.flexion_jacobian
    _, info = fj(w, t, L, port_hint=hint, return_info=True)
    return est, info


def _worker(row):
    return _results(_MODEL, row)


@pytest.fixture(scope="module")
def effect_model(tmp_path_factory):
    from tests.support.model_files import write_model

    return flexjac.load_model(write_model(tmp_path_factory.mktemp("m"), {"distributed_load": 0.8}))


@pytest.mark.parametrize("which", ["paper", "effect"])
@pytest.mark.parametrize("row", [None, 0])
def test_results_pickle_round_trip_equal(which, row, request):
    model = request.getfixturevalue("effect_model") if which == "effect" else None
    for r in _results(model, row):
        back = pickle.loads(pickle.dumps(r))
        assert type(back) is type(r)
        _assert_equal(back, r)


@pytest.mark.parametrize("which", ["paper", "effect"])
def test_a_pool_map_returns_them(which, request):
    global _MODEL
    _MODEL = request.getfixturevalue("effect_model") if which == "effect" else None
    try:
        with multiprocessing.get_context("fork").Pool(2) as pool:
            got = pool.map(_worker, [None, 0, 1])
    finally:
        model, _MODEL = _MODEL, None
    for row, pair in zip([None, 0, 1], got):
        for a, b in zip(pair, _results(model, row)):
            _assert_equal(a, b)
