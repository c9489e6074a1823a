"""Every documented bound, tried at its end point and one ulp (numpy.nextafter) on each side.

One table, BOUNDS: (id, accepts, bound, kind).  ``accepts(value)`` is True when the value is
taken and False when it is refused with the error the documentation promises (a refusal
must name the argument: ``accepts`` checks the message); kind says which side is inside and
whether the end point belongs to it:

    ">"  open lower bound     "<"  open upper bound
    ">=" closed lower bound   "<=" closed upper bound

An integer bound (workers, draws) is tried at the bound and +-1.  A closed bound that allows a
rounding slack (a model file's kappa and beta: the writer rounds e^+-3 and pi) is tried at the
end point, one ulp inside, and one ulp beyond the slack.  A new bound is one line of BOUNDS.
"""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

import flexjac
from flexjac._runtime import artifact as _artifact
from flexjac._runtime import batch_args, build
from flexjac._runtime.errors import BuildError
from flexjac.dataset import DatasetError, load_dataset
from flexjac.dataset import common as DC
from flexjac.dataset.threed import QUATERNION_NORM_TOL, load_dataset_3d
from flexjac.diagnose import user_effects
from flexjac.diagnose.candidates import Rows
from flexjac.diagnose.sanity import MAX_DRAWS
from flexjac.diagnose.session import diagnose
from flexjac.effects import stream_lag
from flexjac.effects.model_file import _BOUND_SLACK, EFFECT_VALUES, ModelFileError, parse_model_toml
from flexjac.wrench import MOMENT_SD_N_M, MOMENT_SIGMAS

L, EI = 0.355, 1.15


def refused(call, exc, names) -> bool:
    """True if ``call()`` returns, False if it raises ``exc`` naming ``names`` (else fail)."""
    try:
        call()
    except exc as err:
        assert names in str(err), f"the refusal does not name {names!r}: {err}"
        return False
    return True


# ------------------------------------------------------------------------- the model file


def model_toml(length=L, ei=EI, effect=None, value=None) -> str:
    text = f'name = "m"\nlength_m = {float(length)!r}\nei_n_m2 = {float(ei)!r}\n'
    if effect:
        text += f'[[effects]]\nname = "{effect}"\nvalue = {float(value)!r}\n'
    return text


def model_key(key):
    return lambda v: refused(lambda: parse_model_toml(model_toml(**{key: v})), ModelFileError, key)


def effect_value(effect):
    return lambda v: refused(lambda: parse_model_toml(model_toml(effect=effect, value=v)),
                             ModelFileError, "effects[0].value")


def effect_bounds():
    """One row per finite end of EFFECT_VALUES' parameter bounds, as the table states them."""
    rows = []
    for effect, spec in EFFECT_VALUES.items():
        if spec is None:
            continue
        _, _, low, high, inclusive = spec
        for end, kind in ((low, ">=" if inclusive else ">"), (high, "<=" if inclusive else "<")):
            if math.isfinite(end):
                slack = _BOUND_SLACK * max(abs(low), abs(high)) if inclusive and math.isfinite(high) else 0.0
                rows.append((f"model.toml {effect}", effect_value(effect), end, kind, slack))
    return rows


# ---------------------------------------------------------------------- the dataset files

ROW2D = [0.0, 0.0, 0.01, 0.35, 0.01, 0.03, 0.2, 0.002, 0.1, 1.0]
HEAD2D = "x_w,y_w,theta_w,x_t,y_t,theta_t,x_p,y_p,fx_t,fy_t"


@pytest.fixture(scope="module")
def folder(tmp_path_factory):
    return tmp_path_factory.mktemp("bounds")


_FOLDER = {}


def write_2d(rows, t=None, noise=None, name="d"):
    path = _FOLDER["path"] / f"{name}.csv"
    head = HEAD2D + (",t" if t is not None else "")
    lines = [",".join(repr(float(v)) for v in (*r, *([t[i]] if t is not None else [])))
             for i, r in enumerate(rows)]
    path.write_text("\n".join([head, *lines]) + "\n")
    side = {"length_m": L, "ei_n_m2": EI, **({"noise": noise} if noise else {})}
    path.with_suffix(".json").write_text(json.dumps(side))
    return path


def sidecar_noise(key):
    return lambda v: refused(lambda: load_dataset(write_2d([ROW2D] * 3, noise={key: v})),
                             DatasetError, f"noise.{key}")


def override(key):
    return lambda v: refused(lambda: load_dataset(write_2d([ROW2D] * 3), **{key: v}),
                             DatasetError, f"--{key}")


def time_step(v):
    """The stamp after t = 0.1: at least 0.1 (non-decreasing, an equal stamp allowed)."""
    t = [0.0, 0.1, v, 0.3]
    return refused(lambda: load_dataset(write_2d([ROW2D] * 4, t=t)), DatasetError, "column 't'")


HEAD3D = ("x_w,y_w,z_w,qx_w,qy_w,qz_w,qw_w,x_t,y_t,z_t,qx_t,qy_t,qz_t,qw_t,x_p,y_p,z_p,"
          "fx_t,fy_t,fz_t")


def _norm_edge(start: float, inward: float) -> float:
    """The float nearest ``start`` whose norm is 1 within the tolerance as float64 computes
    |norm - 1| (1 - 1e-6 itself is 1 - 1.0000000000287557e-06 in float64: just outside)."""
    w = start
    while not abs(w - 1.0) <= QUATERNION_NORM_TOL:
        w = float(np.nextafter(w, inward))
    return w


NORM_LOW = _norm_edge(1.0 - QUATERNION_NORM_TOL, 1.0)


def write_3d(qw=1.0, t=None, name="q"):
    path = _FOLDER["path"] / f"{name}.csv"
    row = [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, qw, 0.35, 0.01, 0.0, 0.0, 0.0, 0.0, 1.0, 0.2, 0.0, 0.0,
           0.0, 0.0, 0.0]
    t = [None] * 3 if t is None else t
    lines = [",".join(repr(float(x)) for x in (*row, *([] if ti is None else [ti]))) for ti in t]
    head = HEAD3D + ("" if t[0] is None else ",t")
    path.write_text(head + "\n" + "\n".join(lines) + "\n")
    path.with_suffix(".json").write_text(json.dumps({"length_m": L, "ei_n_m2": EI}))
    return path


def quaternion_norm(v):
    """The wrist quaternion (0, 0, 0, v): its norm is exactly v (sqrt of a square)."""
    return refused(lambda: load_dataset_3d(write_3d(qw=v)), DatasetError, "quaternion has norm")


def time_step_3d(v):
    """The 3-D reader's stamp after t = 0.1: at least 0.1, as the planar reader's."""
    return refused(lambda: load_dataset_3d(write_3d(t=[0.1, v, 0.3], name="t3")), DatasetError, "column 't'")


def split_fraction(v):
    ds = load_dataset(write_2d([ROW2D] * 4, name="tf"))
    return refused(lambda: ds.split_indices(test_fraction=v), ValueError, "test_fraction")


# ------------------------------------------------------------------ the runtime's options


# a bent configuration of the paper's model (planar.forward: port 0.2 m out, F_p/EI = 0.5 1/m^2)
WRIST = [0.0, 0.0, -0.0014553832206058038]
TIP = [0.3549991, 0.00080083, 0.00629458]


def bending_tol_input(v):
    return refused(lambda: flexjac.flexion_jacobian(WRIST, TIP, L, bending_tol=v), ValueError, "bending_tol")


def env_seconds(variable, read, exc):
    def accepts(v):
        mp = pytest.MonkeyPatch()
        mp.setenv(variable, repr(float(v)))
        try:
            return refused(read, exc, variable)
        finally:
            mp.undo()
    return accepts


def workers(v):
    return refused(lambda: batch_args.workers(int(v)), ValueError, "workers")


def diagnose_option(key):
    """diagnose checks its options before it reads anything: an accepted value goes on to the
    (missing) file and is refused for that, naming the file instead."""
    def accepts(v):
        kw = {"alpha": 0.01, "draws": 100, key: int(v) if key == "draws" else v}
        try:
            diagnose(_FOLDER["path"] / "missing.csv", plots=False, progress=None, **kw)
        except DatasetError as err:
            assert "no such dataset file" in str(err)
            return True
        except ValueError as err:
            assert f"--{key}" in str(err)
            return False
        raise AssertionError("diagnose ran on a missing file")
    return accepts


def wrench_positive(key):
    wrist, wrench, port = [0.0, 0.0, 0.0], [0.02, 0.3, 0.0], [0.2, 0.002]
    return lambda v: refused(lambda: flexjac.estimate_from_wrench(wrist, wrench, port, L, EI, **{key: v}),
                             ValueError, key)


def pinned_moment(v):
    """|mz_w| <= moment_sigmas x moment_sd: a pinned row is valid (else flagged, not raised)."""
    est = flexjac.estimate_from_wrench([0.0, 0.0, 0.0], [0.02, 0.3, v], [0.2, 0.002], L, EI)
    assert est.valid or "|mz_w|" in str(est.reason)
    return bool(est.valid)


# ------------------------------------------------------------------- the model's decisions

_DECIDE = _artifact.load(_artifact.shipped("paper")).decide


def port_inside(v):
    """The port estimate's arc length a in (0, L): bent shaft, finite J; bend_status 0 or 2."""
    code = int(_DECIDE.bend_status(1.0, v, L, 1, 1e-9))
    assert code in (0, 2)
    return code == 0


def bent_beyond_tol(v):
    """|slope difference| > bending_tol: bent (0), else straight (1); bending_tol = 1e-3."""
    code = int(_DECIDE.bend_status(v, 0.2, L, 1, 1e-3))
    assert code in (0, 1)
    return code == 0


def _bending():
    est = flexjac.estimate(WRIST, TIP, L)
    assert est.valid
    return float(abs(est.slope_difference))


def public_bending_tol(v):
    """The public call at bending_tol = v against this configuration's own |slope difference|
    s: bent (flexion path) while s > bending_tol, straight (refused, no port_hint) at s."""
    _, info = flexjac.flexion_jacobian(WRIST, TIP, L, bending_tol=v, return_info=True)
    return info.path == "flexion"


SLOPE = _bending()

BOUNDS = [
    ("model.toml length_m", model_key("length"), 0.0, ">", 0.0),
    ("model.toml ei_n_m2", model_key("ei"), 0.0, ">", 0.0),
    *effect_bounds(),
    ("model.toml tip_sensor_offset < L/2",
     lambda v: refused(lambda: parse_model_toml(model_toml(effect="tip_sensor_offset", value=v)),
                       ModelFileError, "effects[0].value"), L / 2, "<", 0.0),
    *[(f"sidecar noise.{k} low", sidecar_noise(k), DC.NOISE_MIN, ">=", 0.0) for k in DC.NOISE_KEYS],
    *[(f"sidecar noise.{k} high", sidecar_noise(k), L if top is None else top, "<=", 0.0)
      for k, (_, top) in DC.NOISE_KEYS.items()],
    ("dataset --length low", override("length"), DC.LENGTH_BOUNDS_M[0], ">=", 0.0),
    ("dataset --length high", override("length"), DC.LENGTH_BOUNDS_M[1], "<=", 0.0),
    ("dataset --ei low", override("ei"), DC.EI_BOUNDS_N_M2[0], ">=", 0.0),
    ("dataset --ei high", override("ei"), DC.EI_BOUNDS_N_M2[1], "<=", 0.0),
    ("dataset time non-decreasing", time_step, 0.1, ">=", 0.0),
    ("dataset 3-D time non-decreasing", time_step_3d, 0.1, ">=", 0.0),
    ("dataset 3-D quaternion norm low", quaternion_norm, NORM_LOW, ">=", 0.0),
    ("dataset 3-D quaternion norm high", quaternion_norm, 1.0 + QUATERNION_NORM_TOL, "<=", 0.0),
    ("dataset test_fraction low", split_fraction, 0.0, ">=", 0.0),
    ("dataset test_fraction high", split_fraction, 1.0, "<", 0.0),
    ("bending_tol >= 0", bending_tol_input, 0.0, ">=", 0.0),
    ("bending_tol decides straight", bent_beyond_tol, 1e-3, ">", 0.0),
    ("bending_tol, public call", public_bending_tol, SLOPE, "<", 0.0),
    ("port_arc_length > 0", port_inside, 0.0, ">", 0.0),
    ("port_arc_length < L", port_inside, L, "<", 0.0),
    ("FLEXJAC_EFFECTS_TIMEOUT > 0",
     env_seconds("FLEXJAC_EFFECTS_TIMEOUT", user_effects.timeout_s, user_effects.UserEffectsError),
     0.0, ">", 0.0),
    ("FLEXJAC_LOCK_TIMEOUT > 0", env_seconds("FLEXJAC_LOCK_TIMEOUT", build.lock_wait_s, BuildError),
     0.0, ">", 0.0),
    ("FLEXJAC_BUILD_TIMEOUT > 0", env_seconds("FLEXJAC_BUILD_TIMEOUT", build.timeout_s, BuildError),
     0.0, ">", 0.0),
    ("workers >= 1", workers, 1, ">=int", 0.0),
    ("workers <= MAX_WORKERS", workers, batch_args.MAX_WORKERS, "<=int", 0.0),
    ("diagnose alpha > 0", diagnose_option("alpha"), 0.0, ">", 0.0),
    ("diagnose alpha < 1", diagnose_option("alpha"), 1.0, "<", 0.0),
    ("diagnose draws >= 100", diagnose_option("draws"), 100, ">=int", 0.0),
    ("diagnose draws <= MAX_DRAWS", diagnose_option("draws"), MAX_DRAWS, "<=int", 0.0),
    ("estimate_from_wrench moment_sd > 0", wrench_positive("moment_sd"), 0.0, ">", 0.0),
    ("estimate_from_wrench moment_sigmas > 0", wrench_positive("moment_sigmas"), 0.0, ">", 0.0),
    ("pinned |mz_w| <= sigmas sd", pinned_moment, MOMENT_SIGMAS * MOMENT_SD_N_M, "<=", 0.0),
    ("pinned -|mz_w| >= -sigmas sd", pinned_moment, -MOMENT_SIGMAS * MOMENT_SD_N_M, ">=", 0.0),
]

# (below, at, above) the bound: is each taken?
EXPECTED = {">": (False, False, True), ">=": (False, True, True),
            "<": (True, False, False), "<=": (True, True, False)}


@pytest.mark.parametrize("name,accepts,bound,kind,slack", BOUNDS, ids=[b[0] for b in BOUNDS])
def test_bound_at_its_end_point_and_one_ulp_either_side(folder, name, accepts, bound, kind, slack):
    """The documented bound holds exactly: the end point belongs to a closed bound and not to
    an open one, and one ulp (one, for an integer) beyond either side is decided as stated."""
    _FOLDER["path"] = folder
    if kind.endswith("int"):
        kind = kind[:-3]
        values = (bound - 1, bound, bound + 1)
    else:
        below = np.nextafter(bound - (slack if kind == ">=" else 0.0), -math.inf)
        above = np.nextafter(bound + (slack if kind == "<=" else 0.0), math.inf)
        values = (float(below), float(bound), float(above))
    got = tuple(accepts(v) for v in values)
    assert got == EXPECTED[kind], f"{name}: {dict(zip(values, got))}"


def test_every_effect_bound_of_the_model_file_is_in_the_table():
    """A new bounded effect in EFFECT_VALUES gets its rows without a new line here."""
    finite = sum(math.isfinite(e) for s in EFFECT_VALUES.values() if s for e in s[2:4])
    assert len(effect_bounds()) == finite >= 6


# --------------------------------------------------------------- equal time stamps


def test_equal_time_stamps_are_read_and_lag_as_time(folder):
    """The contract's t is non-decreasing: equal stamps are allowed.  A file with a repeated
    stamp is read; the sample interval is the median of the positive steps (a zero step is
    no interval); the stream lag of columns linear in t, repeated rows alike, is that line
    at t - tau (ends held), finite everywhere."""
    _FOLDER["path"] = folder
    t = np.array([0.0, 0.1, 0.1, 0.2, 0.3, 0.3, 0.4])
    ds = load_dataset(write_2d([ROW2D] * len(t), t=t, name="eq"))
    assert ds.t.tolist() == t.tolist()
    rows = Rows.from_dataset(ds)
    assert rows.sample_interval == pytest.approx(0.1)
    cols = np.c_[2.0 + 3.0 * t, -t]
    tau = 0.05
    got = stream_lag.lagged(cols, t, tau)
    at = np.maximum(t - tau, t[0])
    np.testing.assert_allclose(got, np.c_[2.0 + 3.0 * at, -at], rtol=0, atol=1e-15)
    # a lag of exactly one repeated step lands on the repeated stamp: the line there
    np.testing.assert_allclose(stream_lag.lagged(cols, t, 0.1)[3], [2.0 + 3.0 * 0.1, -0.1], atol=1e-15)
    same = np.zeros(4)  # every stamp equal: no interval, one sample as the unit
    ds = load_dataset(write_2d([ROW2D] * 4, t=same, name="same"))
    assert Rows.from_dataset(ds).sample_interval == 1.0
