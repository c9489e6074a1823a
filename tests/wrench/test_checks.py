"""User promises of the wrench and fusion input checks: bad input is a clear error naming the
argument the user passed; no NaN is ever flagged valid or determined; moment_sigmas cannot
switch the pinned-wrist check off; a list or float32 input is computed bit for bit as its
float64 C-order array."""

from __future__ import annotations

import numpy as np
import pytest

import flexjac
from tests.support.wrench_rows import pinned_rows

L, EI = 0.355, 1.15
WRIST, WRENCH, PORT, _, _, TIP = pinned_rows(np.array([0.4, 0.55, 0.7]), np.array([2.0, -3.0, 1.0]),
                                             np.array([0.1, 0.2, 0.0]))


@pytest.mark.parametrize("ei", [1e300, 1e200, 1e-300, 5e-324])
@pytest.mark.parametrize("sensors", [("wrist_pose", "tip_pose"),
                                     ("wrist_pose", "wrist_wrench", "port_position"),
                                     ("wrist_pose", "tip_pose", "wrist_wrench", "port_position")])
def test_fuse_never_calls_a_non_finite_row_determined(ei, sensors):
    given = {"wrist_pose": WRIST, "tip_pose": TIP, "wrist_wrench": WRENCH, "port_position": PORT}
    with np.errstate(all="ignore"):
        est = flexjac.fuse(L, ei, **{k: given[k] for k in sensors})
    det = np.asarray(est.determined)
    for field in ("chi2", "state", "covariance", "jacobian", "port_force"):
        v = np.asarray(getattr(est, field)).reshape(len(det), -1)
        assert np.isfinite(v[det]).all(), field
    assert all(r for r in np.asarray(est.reason)[~det])


@pytest.mark.parametrize("noise", [None, {}, (1e-3,) * 11, "default"])
def test_fuse_refuses_a_noise_that_is_no_sensor_noise_naming_it(noise):
    with pytest.raises(TypeError, match="noise"):
        flexjac.fuse(L, EI, wrist_pose=WRIST[0], noise=noise)


@pytest.mark.parametrize("sd, match", [((True, True, True), "noise.wrist_pose"),
                                       ((1j, 1e-3, 1e-3), "noise.wrist_pose"),
                                       ((1e-3, [1e-3], 1e-3), "noise.wrist_pose")])
def test_fuse_names_a_bad_noise_field(sd, match):
    with pytest.raises(ValueError, match=match):
        flexjac.fuse(L, EI, wrist_pose=WRIST[0], noise=flexjac.SensorNoise(wrist_pose=sd))


@pytest.mark.parametrize("sigmas", [np.inf, -np.inf, np.nan, 0.0, -1.0, True, 5 + 0j, "5", None])
@pytest.mark.parametrize("model", ["pinned", "clamped"])
@pytest.mark.parametrize("batched", [False, True])
def test_moment_sigmas_must_be_a_positive_finite_number(sigmas, model, batched):
    """inf switched the pinned-wrist check off (a clamped wrist then passed as pinned)."""
    args = (WRIST, WRENCH, PORT) if batched else (WRIST[0], WRENCH[0], PORT[0])
    with pytest.raises(ValueError, match="moment_sigmas"):
        flexjac.estimate_from_wrench(*args, L, EI, model=model, moment_sigmas=sigmas)


def test_a_moment_beyond_the_noise_is_flagged_whatever_moment_sigmas_is_valid():
    wr = WRENCH.copy()
    wr[:, 2] = 0.5
    for sigmas in (1.0, 5.0, 100.0):  # 0.5 N m > 100 x 0.5e-3 N m
        est = flexjac.estimate_from_wrench(WRIST, wr, PORT, L, EI, moment_sigmas=sigmas)
        assert not est.valid.any()


@pytest.mark.parametrize("name, index", [("wrist_pose", 0), ("wrist_wrench", 1), ("port_position", 2)])
@pytest.mark.parametrize("model", ["pinned", "clamped"])
def test_a_ragged_list_is_named(name, index, model):
    args = [WRIST.tolist(), WRENCH.tolist(), PORT.tolist()]
    args[index][1] = args[index][1][:-1]
    with pytest.raises(ValueError, match=f"{name}.*ragged"):
        flexjac.estimate_from_wrench(*args, L, EI, model=model)


@pytest.mark.parametrize("bad", [[1.0, 2.0, 3.0, 4.0], [[1.0, 2.0, 3.0], [1.0]], "x", [1j, 0, 0]])
def test_a_bad_tip_pose_with_a_wrench_is_reported_as_tip_pose(bad):
    with pytest.raises(ValueError, match="tip_pose") as err:
        flexjac.controller_step(WRIST[0], bad, TIP[0, :2], L, wrist_wrench=WRENCH[0],
                                port_position=PORT[0], ei=EI)
    assert "tip_position" not in str(err.value)


def _fields(est):
    return [np.asarray(getattr(est, f)) for f in ("port_arc_length", "port_force_over_ei",
                                                  "port_deflection", "tip_pose", "jacobian",
                                                  "tip_force", "wrist_angle_residual")]


@pytest.mark.parametrize("convert", [lambda x: x.tolist(), lambda x: x.astype(np.float32),
                                     lambda x: np.asfortranarray(x), lambda x: x.astype(">f8"),
                                     lambda x: np.repeat(x, 2, axis=-1)[..., ::2]],
                         ids=["list", "float32", "fortran", "bigendian", "strided"])
@pytest.mark.parametrize("batched", [False, True])
def test_lists_and_other_dtypes_give_the_float64_c_order_bits(convert, batched):
    """The README's promise: computed exactly as the float64 C-order equivalent (the wrench path
    took lists and float32 through another kernel: last-bit differences)."""
    base = (WRIST, WRENCH, PORT) if batched else (WRIST[0], WRENCH[0], PORT[0])
    for k in range(3):
        args = list(base)
        args[k] = convert(args[k])
        want_args = [np.array(a, dtype=np.float64, order="C") for a in args]
        got = flexjac.estimate_from_wrench(*args, L, EI)
        want = flexjac.estimate_from_wrench(*want_args, L, EI)
        for g, w in zip(_fields(got), _fields(want)):
            assert g.tobytes() == w.tobytes()
    # an int length / ei: the same floats
    got = flexjac.estimate_from_wrench(*base, L, 1)
    want = flexjac.estimate_from_wrench(*base, L, 1.0)
    for g, w in zip(_fields(got), _fields(want)):
        assert g.tobytes() == w.tobytes()

