"""The tracker's noise as an input: :class:`TrackerNoise` (``flexjac.TrackerNoise``).

One value type for every layer that reasons about measurement noise (the planar and 3-D
pipelines' ``noise=``, the dataset sidecar's ``noise``, diagnose, reproduce), so that they
all mean the same numbers.  It lives in the private runtime because the planar model, which
imports only the runtime, takes it; ``flexjac`` re-exports it.

The model of a sensor's error.  Each sensor (the wrist's, the tip's) reports a pose whose
error is a 6-vector e = (dx, dy, dz, rx, ry, rz): the position error, m, world axes, and the
rotation vector of the orientation error R_measured R_true^T, rad, world axes.  A
TrackerNoise gives the covariance of e per sensor, (2, 6, 6) (wrist, tip), m^2 and rad^2;
the usual case is isotropic and independent (standard deviations ``position_sd`` per axis
and ``orientation_sd`` per axis), a full covariance where a calibration gives one.  The
planar model reads the in-plane part: (x, y, theta) with theta's sd the rotation about the
plane's normal (rz).

The paper's noise box (Sec. IV.B: "a uniform distribution along each sensor axis, with a
maximum equal to the number listed in the figures") is :meth:`TrackerNoise.box`: half-widths
equal to the per-axis standard deviations, as the paper uses the Liberty's RMS figures.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from flexjac._runtime.validate import is_real_number

__all__ = ["PRESETS", "TrackerNoise"]

SENSORS = ("wrist", "tip")


def _sd(value, name: str, unit: str, top: float) -> tuple[float, float]:
    """A standard deviation, or one per sensor (wrist, tip): finite, >= 0, below ``top``."""
    values = value if isinstance(value, (tuple, list, np.ndarray)) else (value, value)
    values = tuple(values)
    if len(values) != 2:
        raise ValueError(f"{name}: expected one number or two (wrist, tip), got {value!r}")
    out = []
    for v in values:
        if not is_real_number(v) or not math.isfinite(float(v)) or not 0 <= float(v) <= top:
            raise ValueError(f"{name}: expected a finite standard deviation in [0, {top:g}] {unit} "
                             f"(per axis), got {v!r}")
        out.append(float(v))
    return out[0], out[1]


def _covariance(value) -> np.ndarray:
    """(2, 6, 6) from (6, 6) (both sensors) or (2, 6, 6): symmetric, positive semi-definite."""
    try:
        c = np.array(value, dtype=np.float64)
    except (TypeError, ValueError):
        raise ValueError("covariance: expected numbers of shape (6, 6) or (2, 6, 6), "
                         f"got {value!r}") from None
    if c.shape == (6, 6):
        c = np.stack([c, c])
    if c.shape != (2, 6, 6):
        raise ValueError(f"covariance: expected shape (6, 6) or (2, 6, 6) (wrist, tip; position m^2 "
                         f"then rotation rad^2), got {c.shape}")
    if not np.isfinite(c).all():
        raise ValueError("covariance: non-finite entry")
    for k, sensor in enumerate(SENSORS):
        if not np.allclose(c[k], c[k].T, rtol=1e-12, atol=0.0):
            raise ValueError(f"covariance: the {sensor} block is not symmetric")
        if np.linalg.eigvalsh(c[k])[0] < -1e-12 * max(1e-300, float(np.abs(c[k]).max())):
            raise ValueError(f"covariance: the {sensor} block is not positive semi-definite")
    return c


class TrackerNoise:
    """A tracker's measurement noise, per sensor (wrist, tip).

    Parameters
    ----------
    position_sd : float or (float, float)
        Standard deviation of each position coordinate, m (world axes); one value for both
        sensors or (wrist, tip).
    orientation_sd : float or (float, float)
        Standard deviation of each component of the orientation error's rotation vector, rad.
    covariance : array_like, shape (6, 6) or (2, 6, 6), optional
        The full covariance of (dx, dy, dz, rx, ry, rz) per sensor, m^2 and rad^2; given, it
        is the noise and ``position_sd`` / ``orientation_sd`` must be omitted (they are then
        the root mean of its position and rotation diagonals).
    name, source : str
        A preset's name and where its figures come from (free text for a user's own).

    Examples
    --------
    >>> import flexjac
    >>> n = flexjac.TrackerNoise.preset("liberty")
    >>> round(n.position_sd[0] * 1e3, 2), round(n.orientation_sd[0], 4)
    (0.76, 0.0026)
    >>> flexjac.TrackerNoise(0.5e-3, 0.004).covariance_of("tip").shape
    (6, 6)
    """

    __slots__ = ("covariance", "name", "orientation_sd", "position_sd", "source")
    position_sd: tuple[float, float]
    orientation_sd: tuple[float, float]
    covariance: np.ndarray
    name: str
    source: str

    def __init__(self, position_sd=None, orientation_sd=None, *, covariance=None,
                 name: str = "", source: str = ""):
        if covariance is not None:
            if position_sd is not None or orientation_sd is not None:
                raise ValueError("TrackerNoise: give either position_sd and orientation_sd or a "
                                 "covariance, not both")
            c = _covariance(covariance)
            pos = tuple(float(np.sqrt(np.trace(c[k, :3, :3]) / 3)) for k in range(2))
            rot = tuple(float(np.sqrt(np.trace(c[k, 3:, 3:]) / 3)) for k in range(2))
        else:
            if position_sd is None or orientation_sd is None:
                raise ValueError("TrackerNoise: position_sd (m) and orientation_sd (rad) are both "
                                 "required (or a covariance)")
            # beyond 1 m or pi rad the number is a unit mistake (mm for m, degrees for rad)
            pos = _sd(position_sd, "position_sd", "m", 1.0)
            rot = _sd(orientation_sd, "orientation_sd", "rad", math.pi)
            c = np.zeros((2, 6, 6))
            for k in range(2):
                c[k, :3, :3] = np.eye(3) * pos[k] ** 2
                c[k, 3:, 3:] = np.eye(3) * rot[k] ** 2
        if not isinstance(name, str) or not isinstance(source, str):
            raise ValueError("TrackerNoise: name and source must be text")
        c.setflags(write=False)
        object.__setattr__(self, "position_sd", pos)
        object.__setattr__(self, "orientation_sd", rot)
        object.__setattr__(self, "covariance", c)
        object.__setattr__(self, "name", name)
        object.__setattr__(self, "source", source)

    def __setattr__(self, key, value):
        raise AttributeError(f"TrackerNoise is immutable: make a new one instead of setting {key}")

    def __reduce__(self):
        return (_rebuild, (self.covariance.tolist(), self.name, self.source))

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, TrackerNoise):
            return NotImplemented
        return bool(np.array_equal(self.covariance, other.covariance)) and self.name == other.name

    def __hash__(self) -> int:
        return hash((self.covariance.tobytes(), self.name))

    def __repr__(self) -> str:
        label = f"{self.name!r}, " if self.name else ""
        return (f"TrackerNoise({label}position_sd={self.position_sd} m, "
                f"orientation_sd={self.orientation_sd} rad)")

    # -- the numbers each consumer reads ------------------------------------------------------
    def covariance_of(self, sensor: str) -> np.ndarray:
        """(6, 6) covariance of ``sensor`` ("wrist" or "tip"): (dx, dy, dz, rx, ry, rz), m^2, rad^2."""
        return self.covariance[_sensor(sensor)]

    def planar_covariance(self, sensor: str) -> np.ndarray:
        """(3, 3) covariance of a planar pose (x, y, theta) of ``sensor``: m^2, rad^2 (theta's
        variance is the rotation about the plane's normal, rz)."""
        c = self.covariance[_sensor(sensor)]
        idx = [0, 1, 5]
        return c[np.ix_(idx, idx)].copy()

    def box(self, sensor: str, dims: int = 3) -> np.ndarray:
        """Half-widths of the paper's noise box for ``sensor``: (x, y, z, rx, ry, rz) for
        ``dims`` 3, (x, y, theta) for 2; m and rad (the per-axis standard deviations, as the
        paper uses the Liberty's RMS figures as the box's maximum, Sec. IV.B)."""
        sd = np.sqrt(np.diag(self.covariance[_sensor(sensor)]))
        if dims == 2:
            return sd[[0, 1, 5]]
        if dims != 3:
            raise ValueError(f"dims must be 2 or 3, got {dims!r}")
        return sd

    def sample(self, n: int, rng: np.random.Generator, sensor: str) -> np.ndarray:
        """(n, 6) Gaussian errors (dx, dy, dz, rx, ry, rz) of ``sensor``, m and rad."""
        return rng.multivariate_normal(np.zeros(6), self.covariance[_sensor(sensor)], size=n,
                                       method="eigh")

    # -- presets and the sidecar --------------------------------------------------------------
    @classmethod
    def preset(cls, name: str) -> TrackerNoise:
        """A preset by name: ``"liberty"`` (Polhemus Liberty, the paper's figures) or
        ``"aurora"`` (NDI Aurora class, 6-DoF sensor); see :data:`PRESETS` for sources."""
        try:
            return PRESETS[name]
        except (KeyError, TypeError):
            raise ValueError(f"TrackerNoise.preset: unknown preset {name!r}; known: "
                             f"{', '.join(sorted(PRESETS))}") from None

    def to_sidecar(self) -> dict[str, Any]:
        """The dataset sidecar's ``noise`` object (shared/spec/dataset.md): ``position_m``,
        ``angle_rad`` (planar theta), ``orientation_rad`` (3-D), ``preset`` for a preset; a
        covariance that is not isotropic and equal for both sensors adds ``covariance``."""
        out: dict[str, Any] = {}
        if self.name in PRESETS and PRESETS[self.name] == self:
            out["preset"] = self.name
        out["position_m"] = self.position_sd[1]
        out["angle_rad"] = float(np.sqrt(self.covariance[1, 5, 5]))
        out["orientation_rad"] = self.orientation_sd[1]
        if not _isotropic_and_equal(self.covariance):
            out["covariance"] = self.covariance.tolist()
        return out

    @classmethod
    def from_sidecar(cls, noise: dict[str, Any]) -> TrackerNoise | None:
        """The TrackerNoise a sidecar's ``noise`` object declares (``preset``, then its own
        numbers over the preset's), or None where it declares no sensor noise.  Refuses what
        it cannot read (ValueError naming the key)."""
        if not isinstance(noise, dict):
            raise ValueError(f"noise: expected an object, got {noise!r}")
        base = cls.preset(noise["preset"]) if "preset" in noise else None
        if "covariance" in noise:
            return cls(covariance=noise["covariance"], name=base.name if base else "")
        pos = noise.get("position_m", base.position_sd if base else None)
        rot = noise.get("orientation_rad", noise.get("angle_rad",
                                                     base.orientation_sd if base else None))
        if not pos or not rot:  # 0 is "unknown" in the contract
            return base
        out = cls(pos, rot)
        if base is not None and out == cls(base.position_sd, base.orientation_sd):
            return base
        return out


def _rebuild(covariance, name, source):
    return TrackerNoise(covariance=covariance, name=name, source=source)


def _isotropic_and_equal(c: np.ndarray) -> bool:
    d = np.diag(np.concatenate([np.full(3, c[0, 0, 0]), np.full(3, c[0, 3, 3])]))
    return bool(np.array_equal(c[0], d) and np.array_equal(c[1], d))


def _sensor(sensor: str) -> int:
    try:
        return SENSORS.index(sensor)
    except ValueError:
        raise ValueError(f"sensor must be 'wrist' or 'tip', got {sensor!r}") from None


#: The presets: name -> TrackerNoise, each with its source.
PRESETS: dict[str, TrackerNoise] = {
    "liberty": TrackerNoise(
        0.76e-3, math.radians(0.15), name="liberty",
        source="Polhemus Liberty published RMS static accuracy, 0.76 mm position and 0.15 deg "
               "orientation, as the paper's Discussion quotes it (about 0.0021 L and 0.0026 rad "
               "for L = 0.355 m; the noise of its Fig. 7)"),
    "aurora": TrackerNoise(
        0.48e-3, math.radians(0.30), name="aurora",
        source="NDI Aurora class electromagnetic tracker, 6-DoF sensor, planar field generator, "
               "cube volume: RMS 0.48 mm position and 0.30 deg orientation (NDI's published "
               "specification; check your unit's data sheet and volume)"),
}


def checked(noise, name: str = "noise") -> TrackerNoise | None:
    """``noise=`` as the public functions take it: None, a TrackerNoise, or a preset's name."""
    if noise is None or isinstance(noise, TrackerNoise):
        return noise
    if isinstance(noise, str):
        return TrackerNoise.preset(noise)
    raise ValueError(f"{name}: expected a flexjac.TrackerNoise, a preset name "
                     f"({', '.join(sorted(PRESETS))}) or None, got {type(noise).__name__}")
