"""An independent numeric 3-D forward model (not derive/threed/forward.py's plane construction) and
central finite differences of it: the reference the 3-D Jacobians are tested against.

The shaft: p(x) = p_w + x e + y_m(x) n, y_m of eq. (1) (flexjac's sign: a positive F_p/EI deflects
the port to -n), n the unit part of the load direction transverse to the chord e; solved for
(e, a) by Newton so that the port p_p lies on the shaft at arc length a.  Frames: sensor x along
the curve normal b x T, y along b = e x n, z along the tangent T, the wrist roll carried along
(torsion-free); quaternions from scipy (scalar last).
"""

from __future__ import annotations

import numpy as np
from scipy.spatial.transform import Rotation


def _unit(v):
    return v / np.linalg.norm(v)


def shape(a, c_port, L):
    """(y_m(a), y_m'(0), y_m'(L)) of eqs. (1)-(2), (10)."""
    b = L - a
    y_a = -c_port * a**2 * (a - L) ** 2 / (3 * L)
    s0 = -c_port / 6 * L * b * (1 - b**2 / L**2)
    sL = -c_port / 6 * (L * b * (1 - b**2 / L**2 - 3) + 3 * b**2)
    return y_a, s0, sL


def solve(wrist, port, L, *, load=None, port_force_over_ei=None, tip_force_over_ei=None, tip_force=None,
          roll=0.0):
    """The 3-D forward model; returns a dict (tip, e, n, b, a, frames, quaternions, tangents).

    Either ``load`` (direction) with one of the scalar forces held, or ``tip_force`` (F_t/EI as a
    world vector, 1/m^2: its transverse part bends the shaft, its magnitude and direction held).
    """
    wrist, port = np.asarray(wrist, float), np.asarray(port, float)

    def parts(e, a):
        if tip_force is not None:
            f = np.asarray(tip_force, float)
            perp = f - (f @ e) * e
            n, c_port = _unit(perp), np.linalg.norm(perp) * L / a
        else:
            m = np.asarray(load, float)
            n = _unit(m - (m @ e) * e)
            c_port = port_force_over_ei if port_force_over_ei is not None else tip_force_over_ei * L / a
        return n, c_port

    e0 = _unit(port - wrist)
    u = _unit(np.cross(e0, [0.3, -0.5, 0.8]))
    v = np.cross(e0, u)

    def unknowns(z):
        return _unit(e0 + z[0] * u + z[1] * v), z[2]

    def residual(z):
        e, a = unknowns(z)
        n, c_port = parts(e, a)
        return wrist + a * e + shape(a, c_port, L)[0] * n - port

    z = np.array([0.0, 0.0, np.linalg.norm(port - wrist)])
    for _ in range(60):
        r = residual(z)
        if np.abs(r).max() < 1e-16:
            break
        h = 1e-7
        Jr = np.stack([(residual(z + h * dz) - residual(z - h * dz)) / (2 * h) for dz in np.eye(3)], axis=1)
        z = z - np.linalg.solve(Jr, r)
    e, a = unknowns(z)
    n, c_port = parts(e, a)
    b = np.cross(e, n)
    y_a, s0, sL = shape(a, c_port, L)
    reg = np.stack([e, n, b], axis=1)

    def frame(s):
        beta = np.arctan(s)
        rot_b = np.array([[np.cos(beta), -np.sin(beta), 0], [np.sin(beta), np.cos(beta), 0], [0, 0, 1]])
        r0 = np.array([[0.0, 0, 1], [1, 0, 0], [0, 1, 0]])
        rz = np.array([[np.cos(roll), -np.sin(roll), 0], [np.sin(roll), np.cos(roll), 0], [0, 0, 1]])
        return reg @ rot_b @ r0 @ rz

    Rw, Rt = frame(s0), frame(sL)
    return {"tip": wrist + L * e, "e": e, "n": n, "b": b, "a": a, "port_force_over_ei": c_port,
            "port_deflection": y_a, "registration": reg, "wrist_frame": Rw, "tip_frame": Rt,
            "wrist_quaternion": Rotation.from_matrix(Rw).as_quat(),
            "tip_quaternion": Rotation.from_matrix(Rt).as_quat(),
            "residual": np.abs(residual(z)).max()}


def angular_velocity(R_plus, R_minus, h):
    """omega (world) from R(+h), R(-h): R+ R-^T = exp(2h [omega]x)."""
    return Rotation.from_matrix(R_plus @ R_minus.T).as_rotvec() / (2 * h)


def central_differences(wrist, port, L, h=1e-6, **model):
    """(J, W, W_registration): d tip/d wrist and the tip frame's (and the registration's) angular
    velocity per unit wrist velocity, each 3x3, by central differences of :func:`solve`."""
    J, W, Wr = np.empty((3, 3)), np.empty((3, 3)), np.empty((3, 3))
    for j, step in enumerate(np.eye(3) * h):
        p, m = solve(wrist + step, port, L, **model), solve(wrist - step, port, L, **model)
        J[:, j] = (p["tip"] - m["tip"]) / (2 * h)
        W[:, j] = angular_velocity(p["tip_frame"], m["tip_frame"], h)
        Wr[:, j] = angular_velocity(p["registration"], m["registration"], h)
    return J, W, Wr


def random_case(rng, transverse=True):
    """A bent configuration in a random plane: wrist, port, load direction, L, F_p/EI."""
    L = rng.uniform(0.25, 0.5)
    wrist = rng.uniform(-0.1, 0.1, 3)
    port = wrist + rng.uniform(0.25, 0.75) * L * _unit(rng.normal(size=3))
    load = rng.normal(size=3)
    if transverse:  # the load normal to the chord: take it normal to the wrist-port line, then
        load -= (load @ _unit(port - wrist)) * _unit(port - wrist)  # re-project after solving
    c = rng.choice([-1, 1]) * rng.uniform(0.5, 8.0)
    return wrist, port, load, L, c
