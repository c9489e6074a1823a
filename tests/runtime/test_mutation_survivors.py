"""Survivors of `make mutation-sample` in _runtime/, each killed here by a check of the stated
behaviour (docs/testing.md, "## Mutation")."""

from __future__ import annotations

import numpy as np
import pytest

from flexjac._runtime import validate as V


@pytest.mark.parametrize("x, real", [
    (np.array(0.355), True), (np.array(3), True), (np.array([0.355]), False),
    (np.zeros((1, 1)), False), (np.array(True), False), (np.array(1 + 0j), False),
    (np.array("0.3"), False)])
def test_a_zero_dimensional_real_array_is_one_number_and_a_one_element_vector_is_not(x, real):
    """is_real_number's arrays (csrc/flexjac_args.h applies the same rule): a 0-d integer or
    floating array is one real number; a (1,) or (1, 1) array is not a scalar, nor a 0-d bool,
    complex or text array."""
    assert V.is_real_number(x) is real


def test_a_length_given_as_a_one_element_vector_is_refused_by_name():
    """A scalar argument refuses an array of shape (1,) naming itself, and takes a 0-d array
    as the number it holds (the Python path, planar.forward)."""
    import flexjac

    args = (np.array([0.0, 0.0]), np.array([0.2, 0.0]))
    ok = flexjac.forward(*args, np.array(0.355), port_force_over_ei=1.0)
    ref = flexjac.forward(*args, 0.355, port_force_over_ei=1.0)
    assert np.array_equal(ok.tip_pose, ref.tip_pose)
    with pytest.raises((TypeError, ValueError), match="length"):
        flexjac.forward(*args, np.array([0.355]), port_force_over_ei=1.0)
