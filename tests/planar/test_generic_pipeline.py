"""The planar pipeline on the CasADi backend (flexjac.Model(backend="casadi"): the generic path
every effect model takes) decides as the compiled one does, in every direction of the shaft:
a shaft along world y is a shaft, not wrist and tip coinciding (the chord is |p_t - p_w|)."""

from __future__ import annotations

import numpy as np
import pytest

import flexjac


@pytest.mark.parametrize("angle", [0.0, np.pi / 2, -np.pi / 2, np.pi, 2.0])
def test_the_casadi_backend_gives_the_compiled_jacobian_whatever_the_shafts_direction(angle):
    c, s = np.cos(angle), np.sin(angle)
    rot = np.array([[c, -s], [s, c]])
    wrist = np.array([0.0, 0.0, angle + 0.02])
    tip_xy = rot @ np.array([0.33, 0.012])
    tip = np.array([*tip_xy, angle + 0.05])
    generic = flexjac.Model(backend="casadi").flexion_jacobian(wrist, tip, 0.355)
    compiled = flexjac.flexion_jacobian(wrist, tip, 0.355)
    np.testing.assert_allclose(generic, compiled, rtol=1e-10, atol=1e-12)


@pytest.mark.parametrize("tip_xy", [(0.0, 0.33), (0.0, -0.33), (0.33, 0.0)])
def test_a_tip_straight_along_a_world_axis_from_the_origin_is_a_shaft(tip_xy):
    """The same with the wrist at the origin and the tip exactly on a world axis (a chord with a
    zero x or y component): J, not a refusal for coinciding poses."""
    base = np.arctan2(tip_xy[1], tip_xy[0])
    wrist, tip = np.array([0.0, 0.0, base + 0.03]), np.array([*tip_xy, base - 0.02])
    generic = flexjac.Model(backend="casadi").flexion_jacobian(wrist, tip, 0.355)
    np.testing.assert_allclose(generic, flexjac.flexion_jacobian(wrist, tip, 0.355), rtol=1e-10, atol=1e-12)
