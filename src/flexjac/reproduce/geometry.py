"""The evaluation's configurations: a batch of flexed shafts at given insertion depths.

Section V: "the tip and wrist forces will be assumed to act such that F_w
and F_t are in the -y_m direction in model space ... all plots show the
values as a function of insertion depth r = |p_t - p_p|".

Sign mapping.  flexjac follows eq. (1) as printed: a positive F_p/EI
deflects the port to -y_m, i.e. it is a port load along -y_m, which the
wrist and tip balance with reactions along +y_m; ``tip_force_over_ei`` has
the sign of F_p/EI (F_t L = F_p a).  The paper's F_t along -y_m is therefore
``tip_force_over_ei = -|F_t/EI|`` (port load along +y_m, port deflected to
+y_m).  :data:`PAPER_FORCE_SIGN` holds that choice.  The mirror y_m -> -y_m
maps one sign onto the other and maps the axis-aligned noise box onto itself
when the chord is along world x, so every metric of the reproduction is the
same for either sign (``tests/reproduce/test_planar.py`` checks this).

Default geometry: the port at the world origin, the
noise-free wrist-to-tip chord along world +x; ``rotation_rad`` turns the
whole configuration about the port.  In model space (x_m along the chord,
wrist at the origin) the port is at (a, y_m(a)); so the wrist is at
p_p - R(rotation) (a, y_m(a)) and the tip at the wrist + L R(rotation) e_x
(eq. 6, chord length L).  With F_t/EI held the port deflection is
y_m(a) = -(F_t/EI) a (L - a)^2 / 3 (eq. 10 with F_p = F_t L / a), and a is
the root of (L - a)^2 + y_m(a)^2 = r^2 (the tip-to-port distance) near
a = L - r.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from flexjac import planar

#: Sign of flexjac's tip_force_over_ei for the paper's "F_t in -y_m" (see module doc).
PAPER_FORCE_SIGN = -1.0
#: The paper's defaults (Figs. 7-10): L = 0.355 m, F_t/EI = 3 1/m^2.
PAPER_LENGTH_M = 0.355
PAPER_TIP_FORCE_OVER_EI = 3.0


@dataclass(frozen=True)
class Configurations:
    """N noise-free flexed configurations, world frame, SI units.

    length: L, m.  tip_force_over_ei: F_t/EI in flexjac's sign (1/m^2).
    r_over_length: (N,) insertion depth r / L.  rotation_rad: (N,) angle of
    the wrist-to-tip chord from world +x.  port_position: (N, 2) m.
    wrist_pose, tip_pose: (N, 3) (x, y, theta), m and rad, from
    :func:`planar.forward` (eq. 18).  port_arc_length: (N,) a, m.
    port_force_over_ei: (N,) F_p/EI = (F_t/EI) L / a, 1/m^2.
    """

    length: float
    tip_force_over_ei: float
    r_over_length: np.ndarray
    rotation_rad: np.ndarray
    port_position: np.ndarray
    wrist_pose: np.ndarray
    tip_pose: np.ndarray
    port_arc_length: np.ndarray
    port_force_over_ei: np.ndarray

    def __len__(self) -> int:
        return len(self.r_over_length)

    @property
    def insertion_depth(self) -> np.ndarray:
        """r = |p_t - p_p|, m, (N,)."""
        return np.hypot(*(self.tip_pose[:, :2] - self.port_position).T)

    def take(self, index) -> Configurations:
        """The configurations selected by ``index`` (an int array or a mask)."""
        return Configurations(self.length, self.tip_force_over_ei, self.r_over_length[index],
                              self.rotation_rad[index], self.port_position[index],
                              self.wrist_pose[index], self.tip_pose[index],
                              self.port_arc_length[index], self.port_force_over_ei[index])


def port_arc_length_for_depth(r, length: float, tip_force_over_ei: float) -> np.ndarray:
    """a (m) at which the tip is r (m) from the port, F_t/EI held; vectorised Newton.

    Solves h(a) = (L - a)^2 + y_m(a)^2 - r^2 = 0 with
    y_m(a) = -(F_t/EI) a (L - a)^2 / 3 (eq. 10, F_p = F_t L / a), from a = L - r.
    """
    r = np.asarray(r, dtype=float)
    L, c = float(length), float(tip_force_over_ei)
    a = L - r
    for _ in range(50):
        b = L - a
        y = -c * a * b**2 / 3  # eq. (10)
        dy = -c * (b**2 - 2 * a * b) / 3
        h = b**2 + y**2 - r**2
        step = h / (-2 * b + 2 * y * dy)
        a = a - step
        if np.all(np.abs(step) <= 1e-15 * L):
            break
    if not (np.all(np.isfinite(a)) and np.all((a > 0) & (a < L))):
        raise ValueError("no configuration with the tip at the requested depth: r must lie in "
                         f"(0, L) and the deflection must be small (F_t/EI = {c} 1/m^2, L = {L} m)")
    return a


def configurations_at_depths(r_over_length, *, length: float = PAPER_LENGTH_M,
                             tip_force_over_ei: float = PAPER_FORCE_SIGN * PAPER_TIP_FORCE_OVER_EI,
                             rotation_rad=0.0, port_position=(0.0, 0.0)) -> Configurations:
    """Noise-free configurations with the tip at depth r = r_over_length * L from the port.

    r_over_length: (N,) in (0, 1).  length: L, m.  tip_force_over_ei: F_t/EI
    in flexjac's sign (default: the paper's 3 1/m^2 along -y_m, see module
    doc).  rotation_rad: a number or (N,), the chord angle from world +x.
    port_position: (2,), m, world.  The poses come from :func:`planar.forward`
    with F_t/EI held, so they satisfy eq. (18) to its tolerance.
    """
    rl = np.atleast_1d(np.asarray(r_over_length, dtype=float))
    if rl.ndim != 1 or not np.all((rl > 0) & (rl < 1)):
        raise ValueError("r_over_length must be a 1-D array of numbers in (0, 1)")
    n = len(rl)
    rot = np.broadcast_to(np.asarray(rotation_rad, dtype=float), (n,)).copy()
    port = np.broadcast_to(np.asarray(port_position, dtype=float), (n, 2)).copy()
    L, c = float(length), float(tip_force_over_ei)
    a = port_arc_length_for_depth(rl * L, L, c)
    y_a = -c * a * (L - a) ** 2 / 3  # eq. (10), model space
    cos, sin = np.cos(rot), np.sin(rot)
    wrist = port - np.stack([cos * a - sin * y_a, sin * a + cos * y_a], axis=1)  # eq. (8) inverted
    fwd = planar.forward(wrist, port, L, tip_force_over_ei=c)
    wrist_pose = np.column_stack([wrist, fwd.wrist_angle])
    return Configurations(L, c, rl, rot, port, wrist_pose, np.asarray(fwd.tip_pose),
                          np.asarray(fwd.port_arc_length), np.asarray(fwd.port_force_over_ei))


def true_flexion_jacobian(config: Configurations, held: str = "port") -> np.ndarray:
    """The noise-free J_i (N, 2, 2) with the port and F_p/EI ("port") or F_t/EI ("tip") fixed."""
    wrist = config.wrist_pose[:, :2]
    if held == "port":
        return planar.fixed_port_jacobian(wrist, config.port_position, config.port_arc_length,
                                           config.length,
                                           port_force_over_ei=config.port_force_over_ei)
    if held == "tip":
        return planar.fixed_port_jacobian(wrist, config.port_position, config.port_arc_length,
                                           config.length,
                                           tip_force_over_ei=np.full(len(config),
                                                                     config.tip_force_over_ei))
    raise ValueError(f"held must be 'port' or 'tip', not {held!r}")


def rotate_about_port(config: Configurations, angle_rad: float) -> Configurations:
    """The same shapes turned rigidly by angle_rad about each port (world frame)."""
    cos, sin = np.cos(angle_rad), np.sin(angle_rad)
    R = np.array([[cos, -sin], [sin, cos]])

    def turn(pose):
        xy = (pose[:, :2] - config.port_position) @ R.T + config.port_position
        return np.column_stack([xy, pose[:, 2] + angle_rad])

    return Configurations(config.length, config.tip_force_over_ei, config.r_over_length,
                          config.rotation_rad + angle_rad, config.port_position,
                          turn(config.wrist_pose), turn(config.tip_pose), config.port_arc_length,
                          config.port_force_over_ei)
