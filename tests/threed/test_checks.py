"""Bad input to the 3-D functions: a clear error naming the argument, never a numpy message, a
ufunc's TypeError or a silent NaN; an empty batch gives empty results.

The promise (README, "Bad input, and how it is tested"): every API function computes a batch,
a list, another dtype exactly as its float64 C-order equivalent, or refuses it with an exception
that names the argument; an empty batch gives empty results.
"""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import flexjac
from benchmarks.threed import configurations

WRIST, TIP, L = configurations(8, seed=5)
W1, T1 = WRIST[0], TIP[0]
EMPTY = np.empty((0, 7))


# --- an empty batch ------------------------------------------------------------------------------
@pytest.mark.parametrize("wrist, tip", [(EMPTY, EMPTY), (W1, EMPTY), (EMPTY, T1)],
                         ids=["both-empty", "single-wrist", "single-tip"])
def test_an_empty_batch_gives_empty_results(wrist, tip):
    """An empty batch, with the other pose a single one or empty too: (0, 3, 3) Jacobians, an
    empty FlexionInfo3D and Estimate3D (main: numpy's "operands could not be broadcast")."""
    assert flexjac.flexion_jacobian_3d(wrist, tip, L).shape == (0, 3, 3)
    assert flexjac.orientation_jacobian(wrist, tip, L).shape == (0, 3, 3)
    J, info = flexjac.flexion_jacobian_3d(wrist, tip, L, return_info=True)
    assert J.shape == (0, 3, 3) and info.path_code.shape == (0,) and info.valid.shape == (0,)
    assert info.estimate.port_position.shape == (0, 3) and info.reasons == []
    est = flexjac.estimate_3d(wrist, tip, L)
    assert est.port_arc_length.shape == (0,) and est.plane_normal.shape == (0, 3)
    assert flexjac.flexion_jacobian_3d(wrist, tip, L, port_hint=[0.0, 0.0, 0.1]).shape == (0, 3, 3)


def test_the_port_given_functions_and_the_controller_take_an_empty_batch():
    """lever_jacobian_3d, forward_3d and controller_step_3d with one argument an empty batch and
    the others single rows: empty results."""
    e3 = np.empty((0, 3))
    assert flexjac.lever_jacobian_3d([0.0, 0.0, 0.0], e3, L).shape == (0, 3, 3)
    fw = flexjac.forward_3d(e3, [0.0, 0.0, 0.2], [1.0, 0.0, 0.0], 2.0, L)
    assert fw.tip_pose.shape == (0, 7)
    assert flexjac.controller_step_3d(EMPTY, T1, [0.0, 0.0, 0.3], L).shape == (0, 3)


def test_batches_of_different_lengths_are_refused_by_name():
    with pytest.raises(ValueError, match="wrist_pose has 3 rows but tip_pose has 2"):
        flexjac.flexion_jacobian_3d(WRIST[:3], TIP[:2], L)
    with pytest.raises(ValueError, match="wrist_position has 3 rows but port_position has 2"):
        flexjac.lever_jacobian_3d(np.zeros((3, 3)), np.ones((2, 3)), L)


# --- lever_jacobian_3d far away ------------------------------------------------------------------
@pytest.mark.parametrize("far", [1e160, 1e200, 1e300, 1.7e308])
def test_a_lever_too_far_away_to_compute_is_refused_by_name(far):
    """The wrist 1e300 m from the port: d**2 overflows and J was NaN; refused as the planar
    lever_jacobian refuses it, naming port_position and wrist_position and the row."""
    with pytest.raises(ValueError, match=r"lever_jacobian_3d: row 1: port_position is too far "
                                         r"from wrist_position .*not finite"):
        flexjac.lever_jacobian_3d([[0.0, 0.0, 0.0], [far, 0.0, 0.0]], [0.0, 0.0, 0.1], L)


def test_a_far_but_finite_lever_is_still_given():
    J = flexjac.lever_jacobian_3d([1e100, 0.0, 0.0], [0.0, 0.0, 0.1], L)
    assert np.isfinite(J).all()


# --- port_hint -----------------------------------------------------------------------------------
@pytest.mark.parametrize("bad", [np.nan, np.inf, -np.inf])
@pytest.mark.parametrize("batched", [False, True], ids=["one-hint", "per-row"])
def test_a_non_finite_port_hint_is_refused_at_input(bad, batched):
    """A NaN port_hint on bent shafts (whose rows never read the hint) was accepted until a row
    needed it; it is refused at input, naming port_hint, the row and the column.  With
    return_info a per-row hint's NaN row is that row's refusal (-4), the others answered."""
    hint = np.array([0.0, 0.0, 0.1])
    hint[1] = bad
    if batched:
        hint = np.tile([0.0, 0.0, 0.1], (len(WRIST), 1))
        hint[3, 1] = bad
    where = r"row 3, column 1" if batched else r"row 0, column 1"
    calls = [lambda: flexjac.flexion_jacobian_3d(WRIST, TIP, L, port_hint=hint),
             lambda: flexjac.orientation_jacobian(WRIST, TIP, L, port_hint=hint)]
    if batched:
        J, info = flexjac.flexion_jacobian_3d(WRIST, TIP, L, port_hint=hint, return_info=True)
        assert info.path_code[3] == -4 and np.isnan(J[3]).all()
        assert (np.delete(info.path_code, 3) >= 0).all()
    else:
        calls.append(lambda: flexjac.flexion_jacobian_3d(WRIST, TIP, L, port_hint=hint,
                                                         return_info=True))
    for call in calls:
        with pytest.raises(ValueError, match=rf"port_hint: non-finite value .* at {where}"):
            call()
    if not batched:
        with pytest.raises(ValueError, match="port_hint"):
            flexjac.flexion_jacobian_3d(W1, T1, L, port_hint=list(hint))


# --- controller_step_3d ----------------------------------------------------------------------------
TARGET_Q = [0.0, 0.0, 0.0, 1.0]


@pytest.mark.parametrize("name", ["position_weight", "orientation_weight"])
@pytest.mark.parametrize("bad", ["1", None, True, np.bool_(True), 1 + 0j, np.complex128(2),
                                 0.0, -1.0, np.nan, np.inf, [1.0]])
def test_a_bad_weight_is_refused_naming_it_with_its_type_and_range(name, bad):
    """position_weight='1' failed inside a ufunc (np.isfinite of a str): a ValueError naming the
    weight, what was given (its type) and the range (a finite real number > 0)."""
    with pytest.raises(ValueError, match=rf"{name}: expected a finite real number > 0 .*"
                                         rf"\({type(bad).__name__}\)"):
        flexjac.controller_step_3d(W1, T1, [0.0, 0.0, 0.3], L, target_orientation=TARGET_Q,
                                   **{name: bad})


def test_a_bad_orientation_reading_is_named_orientation_reading():
    """A bad orientation_reading was reported as "reading" (orientation_jacobian's keyword)."""
    with pytest.raises(ValueError, match=r"^orientation_reading must be 'exact' or 'registration', "
                                         r"not 'exat'"):
        flexjac.controller_step_3d(W1, T1, [0.0, 0.0, 0.3], L, target_orientation=TARGET_Q,
                                   orientation_reading="exat")


# --- booleans and complex values where numbers are meant -------------------------------------------
NOT_REAL = [True, False, np.bool_(True), 1 + 0j, np.complex128(0.3), "0.3"]
FUNCTIONS = {
    "flexion_jacobian_3d": lambda length: flexjac.flexion_jacobian_3d(W1, T1, length),
    "flexion_jacobian_3d batch": lambda length: flexjac.flexion_jacobian_3d(WRIST, TIP, length),
    "return_info": lambda length: flexjac.flexion_jacobian_3d(W1, T1, length, return_info=True),
    "orientation_jacobian": lambda length: flexjac.orientation_jacobian(W1, T1, length),
    "estimate_3d": lambda length: flexjac.estimate_3d(W1, T1, length),
    "lever_jacobian_3d": lambda length: flexjac.lever_jacobian_3d([0.0] * 3, [0.0, 0.0, 0.1], length),
    "forward_3d": lambda length: flexjac.forward_3d([0.0] * 3, [0.0, 0.0, 0.1], [1.0, 0, 0], 2.0, length),
    "controller_step_3d": lambda length: flexjac.controller_step_3d(W1, T1, [0.0, 0.0, 0.3], length),
}


@pytest.mark.parametrize("value", NOT_REAL, ids=repr)
@pytest.mark.parametrize("function", FUNCTIONS)
def test_a_length_that_is_no_real_number_is_refused(function, value):
    """Python True (an int to Python; the 3-D C entries took it as 1.0 m), numpy booleans,
    complex values (imaginary part dropped) and text as ``length``: refused, naming length."""
    with pytest.raises(ValueError, match="length"):
        FUNCTIONS[function](value)


@pytest.mark.parametrize("value", [True, np.bool_(False), 1e-6 + 0j], ids=repr)
def test_a_bending_tol_that_is_no_real_number_is_refused(value):
    with pytest.raises(ValueError, match="bending_tol"):
        flexjac.flexion_jacobian_3d(W1, T1, L, bending_tol=value)


def test_a_boolean_inside_a_pose_list_is_answered_as_its_batch_of_one():
    """A pose given as a list with a bool in it: the C entry no longer reads True as 1.0 itself
    but leaves it to the Python implementation, whose shared gate (V.as_array) decides for the
    single call as for the batch of one: both refused, or both the same numbers."""
    pose = list(T1)
    pose[0] = True
    outcomes = []
    for call in (lambda: flexjac.flexion_jacobian_3d(list(W1), pose, L),
                 lambda: flexjac.flexion_jacobian_3d([list(W1)], [pose], L)[0]):
        try:
            outcomes.append(call())
        except (ValueError, flexjac.FlexionError) as exc:
            outcomes.append(type(exc))
    if isinstance(outcomes[0], type):
        assert outcomes[0] is outcomes[1]
    else:
        assert np.array_equal(outcomes[0], outcomes[1])


@settings(max_examples=40, deadline=None)
@given(dtype=st.sampled_from([np.bool_, np.complex128, np.complex64]),
       where=st.sampled_from(["wrist_pose", "tip_pose", "port_hint", "sign_hint"]))
def test_arrays_of_booleans_or_complex_values_are_refused_by_name(dtype, where):
    """Every 3-D array argument: a bool or complex array is refused naming the argument (the
    shared V.as_array gate), never cast."""
    args = {"wrist_pose": W1, "tip_pose": T1, "port_hint": [0.0, 0.0, 0.1],
            "sign_hint": [0.0, 0.0, 1.0]}
    args[where] = np.asarray(args[where]).astype(dtype)
    with pytest.raises(ValueError, match=where):
        flexjac.flexion_jacobian_3d(args["wrist_pose"], args["tip_pose"], L,
                                    port_hint=args["port_hint"], sign_hint=args["sign_hint"])
