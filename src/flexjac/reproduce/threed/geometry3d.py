"""The 3-D evaluation's configurations: the planar ones (reproduce.geometry) lifted into 3-D.

The 3-D model is the planar shape in its bending plane rotated into the world
(docs/model-3d.md section 1), so a 3-D configuration is a planar configuration of
:func:`flexjac.reproduce.geometry.configurations_at_depths` (port at the origin, chord along
+x, bending in the world x-y plane, the paper's F_t/EI along -y_m) turned rigidly about the
port by a rotation Q.  Q = identity is the planar study's geometry with b = +z; the sensor
frames are [b x T, b, T] Rz(roll) (docs/model-3d.md section 2; the same roll at both ends,
the shaft is torsion-free).  World frame, SI units; poses (N, 7) = x, y, z, qx, qy, qz, qw.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.spatial.transform import Rotation

from flexjac.reproduce.geometry import (
    PAPER_FORCE_SIGN,
    PAPER_LENGTH_M,
    PAPER_TIP_FORCE_OVER_EI,
    Configurations,
    configurations_at_depths,
)
from flexjac.reproduce.threed import model3d


@dataclass(frozen=True)
class Configurations3D:
    """N noise-free 3-D configurations.

    planar: the planar configurations they are lifted from (world x-y plane).
    orientation: the rotation Q (sensor-independent) applied about the port.
    wrist_pose, tip_pose: (N, 7).  port_position: (N, 3) m.  plane_normal b, in_plane_normal
    n (normal to the chord in the plane), chord_direction e: (N, 3) unit, world.
    load_direction: (N, 3) unit, world: the held load direction m = +-n with which
    model3d.forward_3d gives these poses (its sign found once, by :func:`lift`).
    """

    planar: Configurations
    orientation: Rotation
    wrist_pose: np.ndarray
    tip_pose: np.ndarray
    port_position: np.ndarray
    plane_normal: np.ndarray
    in_plane_normal: np.ndarray
    chord_direction: np.ndarray
    load_direction: np.ndarray

    def __len__(self) -> int:
        return len(self.planar)

    @property
    def length(self) -> float:
        return self.planar.length

    @property
    def r_over_length(self) -> np.ndarray:
        return self.planar.r_over_length

    @property
    def port_arc_length(self) -> np.ndarray:
        return self.planar.port_arc_length

    @property
    def port_force_over_ei(self) -> np.ndarray:
        return self.planar.port_force_over_ei

    def take(self, index) -> Configurations3D:
        """The configurations selected by ``index`` (an int array or a mask)."""
        return Configurations3D(self.planar.take(index), self.orientation,
                                self.wrist_pose[index], self.tip_pose[index],
                                self.port_position[index], self.plane_normal[index],
                                self.in_plane_normal[index], self.chord_direction[index],
                                self.load_direction[index])


def lift(planar: Configurations, orientation: Rotation | None = None,
         roll_rad: float = 0.0) -> Configurations3D:
    """The planar configurations in 3-D (b = +z), turned by ``orientation`` about each port.

    The wrist and port positions are the planar ones (z = 0) turned by Q; the poses come from
    the 3-D forward model (port, F_p/EI, the load along +-Q n), and must put the tip where the
    planar model does (checked: 1e-9 L).  The sign that does is the held load direction kept in
    the result (the forward model's convention decides it, not this module).
    """
    Q = Rotation.identity() if orientation is None else orientation
    n = len(planar)
    port = np.column_stack([planar.port_position, np.zeros(n)])
    wrist = Q.apply(np.column_stack([planar.wrist_pose[:, :2], np.zeros(n)]) - port) + port
    tip = Q.apply(np.column_stack([planar.tip_pose[:, :2], np.zeros(n)]) - port) + port
    b = np.tile([0.0, 0.0, 1.0], (n, 1))
    chord = planar.tip_pose[:, :2] - planar.wrist_pose[:, :2]
    e = np.column_stack([chord / np.linalg.norm(chord, axis=1, keepdims=True), np.zeros(n)])
    normal = Q.apply(np.cross(b, e))
    fits = []
    for sign in (1.0, -1.0):
        f = model3d.forward_3d(wrist, port, sign * normal, planar.port_force_over_ei,
                               planar.length, wrist_roll=np.full(n, roll_rad))
        fits.append((np.abs(np.asarray(f.tip_pose)[:, :3] - tip).max(), sign, f))
    miss, sign, f = min(fits, key=lambda t: t[0])
    if not miss < 1e-9 * planar.length:
        raise RuntimeError(f"the 3-D forward model misses the planar tip by {miss:g} m")
    return Configurations3D(planar, Q, np.asarray(f.wrist_pose), np.asarray(f.tip_pose), port,
                            Q.apply(b), normal, Q.apply(e), sign * normal)


def configurations_3d(r_over_length, *, orientation: Rotation | None = None,
                      length: float = PAPER_LENGTH_M,
                      tip_force_over_ei: float = PAPER_FORCE_SIGN * PAPER_TIP_FORCE_OVER_EI,
                      roll_rad: float = 0.0) -> Configurations3D:
    """The paper's configurations at depths r/L (N,), turned by ``orientation`` about the port."""
    planar = configurations_at_depths(r_over_length, length=length,
                                      tip_force_over_ei=tip_force_over_ei)
    return lift(planar, orientation, roll_rad)


def plane_orientation(roll_rad: float = 0.0, chord=(1.0, 0.0, 0.0)) -> Rotation:
    """Q taking the planar geometry (chord +x, b = +z) to the chord ``chord`` (world), with the
    bending plane turned by ``roll_rad`` about it.  At roll 0, b is world +z made normal to the
    chord (b = +z for a level chord; +y for a near-vertical one)."""
    c = np.asarray(chord, float)
    c = c / np.linalg.norm(c)
    up = np.array([0.0, 0.0, 1.0]) if abs(c[2]) < 0.9 else np.array([0.0, 1.0, 0.0])
    b0 = up - (up @ c) * c
    b0 /= np.linalg.norm(b0)
    base = Rotation.from_matrix(np.column_stack([c, np.cross(b0, c), b0]))
    return Rotation.from_rotvec(roll_rad * c) * base


def load_direction(config: Configurations3D) -> np.ndarray:
    """The held load direction m (N, 3) for which model3d.forward_3d gives these shapes: the
    sign of +-n that :func:`lift` found reproducing the noise-free tip."""
    return config.load_direction
