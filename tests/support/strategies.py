"""Hypothesis strategies for valid configurations: bent and straight, planar and 3-D.

Every configuration is made by the model's own forward function from its physical inputs
(wrist, port, load direction, force, length, roll), so the poses satisfy the model exactly and
the inversion recovers the port; the inputs are kept beside the poses, so a property can move
the inputs (a rigid motion, a roll) and compare.  Ranges: the shaft 0.2-0.5 m, the port at
0.25-0.75 of it from the wrist, |F_p/EI| 0.5-8 m^-2 (bent, every path code 0) or 0 (straight,
path codes 1 / 4), within a few decimetres of the origin.  Rigid motions and rolls are drawn
here too (rotation as a unit quaternion, scalar last; translation in m).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation

import flexjac

_finite = {"allow_nan": False, "allow_infinity": False}


def _unit(v: np.ndarray) -> np.ndarray:
    return v / np.linalg.norm(v)


def _component(lo: float, hi: float):
    """A float in [lo, hi], 0 or at least 1e-9 in magnitude: a tracker never reports 1e-40 m
    (and the 3-D plane fit mistakes a straight shaft 1e-40 m off its axis for inconsistent
    poses, code 9: tests/threed/test_symmetries.py, the xfail test, keeps that in view)."""
    return st.floats(lo, hi, **_finite).map(lambda x: x if abs(x) >= 1e-9 else 0.0)


def vectors(lo: float = -1.0, hi: float = 1.0):
    """A 3-vector of floats in [lo, hi]."""
    return st.tuples(*[_component(lo, hi)] * 3).map(np.array)


def directions():
    """A unit 3-vector, well away from zero before normalizing."""
    return vectors().filter(lambda v: np.linalg.norm(v) > 0.2).map(_unit)


def rotations():
    """A rotation as a scipy Rotation (from a unit quaternion drawn away from zero)."""
    return st.tuples(*[_component(-1, 1)] * 4).filter(
        lambda q: np.linalg.norm(q) > 0.2).map(lambda q: Rotation.from_quat(np.array(q)))


def angles(lo: float = -np.pi, hi: float = np.pi):
    return st.floats(lo, hi, **_finite)


@dataclass(frozen=True)
class Config3D:
    """A 3-D configuration: the forward model's inputs and the poses it gives (world, SI)."""

    wrist: np.ndarray          # (3,) m
    port: np.ndarray           # (3,) m
    load: np.ndarray           # (3,) load direction (transverse to the chord after solving)
    force: float               # F_p/EI, 1/m^2
    length: float              # m
    roll: float                # wrist sensor roll, rad
    wrist_pose: np.ndarray     # (7,) x, y, z, qx, qy, qz, qw
    tip_pose: np.ndarray       # (7,)
    arc: float                 # a, m


def forward3d_config(wrist, port, load, force, length, roll) -> Config3D:
    fr = flexjac.forward_3d(wrist, port, load, force, length, wrist_roll=roll)
    return Config3D(np.asarray(wrist, float), np.asarray(port, float), np.asarray(load, float),
                    float(force), float(length), float(roll), np.array(fr.wrist_pose),
                    np.array(fr.tip_pose), float(fr.port_arc_length))


@st.composite
def configurations_3d(draw, straight: bool = False) -> Config3D:
    """A bent (or, ``straight=True``, straight: F_p/EI = 0) 3-D shaft in a random plane."""
    length = draw(st.floats(0.2, 0.5, **_finite))
    wrist = draw(vectors(-0.2, 0.2))
    u = draw(directions())
    port = wrist + draw(st.floats(0.25, 0.75)) * length * u
    load = draw(directions().filter(lambda m: np.linalg.norm(np.cross(m, u)) > 0.3))
    force = 0.0 if straight else draw(st.sampled_from([-1.0, 1.0])) * draw(st.floats(0.5, 8.0))
    roll = draw(angles())
    return forward3d_config(wrist, port, load, force, length, roll)


@dataclass(frozen=True)
class ConfigPlanar:
    """A planar configuration: wrist and port (m), F_p/EI, L, and the poses (x, y, theta)."""

    wrist_pose: np.ndarray     # (3,)
    tip_pose: np.ndarray       # (3,)
    port: np.ndarray           # (2,)
    force: float
    length: float
    arc: float


@st.composite
def configurations_planar(draw, straight: bool = False) -> ConfigPlanar:
    """A bent (or straight) planar shaft: the wrist at a random direction and depth from the port."""
    length = draw(st.floats(0.2, 0.5, **_finite))
    port = np.array([draw(st.floats(-0.1, 0.1)), draw(st.floats(-0.1, 0.1))])
    ang = draw(angles())
    d = draw(st.floats(0.2, 0.8)) * length
    wrist = port - d * np.array([np.cos(ang), np.sin(ang)])
    force = 0.0 if straight else draw(st.sampled_from([-1.0, 1.0])) * draw(st.floats(0.5, 10.0))
    fw = flexjac.forward(wrist, port, length, port_force_over_ei=force)
    return ConfigPlanar(np.r_[wrist, float(fw.wrist_angle)], np.array(fw.tip_pose), port,
                        float(force), float(length), float(fw.port_arc_length))


def move_pose(R: Rotation, t: np.ndarray, pose: np.ndarray) -> np.ndarray:
    """A 6-DoF pose (7,) under the rigid motion x -> R x + t: position R p + t, frame R R_s."""
    return np.r_[R.apply(pose[:3]) + t, (R * Rotation.from_quat(pose[3:])).as_quat()]


def roll_pose(pose: np.ndarray, angle: float) -> np.ndarray:
    """The pose with its sensor frame turned by ``angle`` about the sensor's own z axis (the
    shaft tangent): R_s Rz(angle).  The position is unchanged."""
    return np.r_[pose[:3], (Rotation.from_quat(pose[3:]) * Rotation.from_rotvec([0, 0, angle])).as_quat()]


def flip(pose: np.ndarray) -> np.ndarray:
    """The same pose with the quaternion's sign flipped (q and -q: one rotation)."""
    return np.r_[pose[:3], -pose[3:]]
