"""What a simulated session is asked for: :class:`SessionConfig`, the effects it hides
(:func:`resolve_effects`) and :class:`SimulationError`, for planar and 3-D sessions alike.
Imports only the standard library and flexjac_truth.catalogue (no numpy).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from .catalogue import EFFECTS, MAX_SAMPLES

# default F L^2 / EI: small enough that the elastica's departure from the small-deflection
# beam stays ~1/100 of the noise floor, so that a `none` session is "nothing significant
# beyond sensor noise" as the contract says (docs/diagnose.md)
NORMAL_LOAD_RANGE = (0.03, 0.1)
LARGE_LOAD_RANGE = (1.0, 2.5)  # F L^2 / EI for large_deflection
# the wrist F/T sensor's default noise (docs/sensing.md): the force resolution of the ATI
# Gamma SI-32-2.5, 1/160 N; the moment figure is the project's stated assumption, 0.5 mN m
FORCE_NOISE_N = 1.0 / 160.0
MOMENT_NOISE_N_M = 5e-4


# as flexjac.dataset's bounds (this module imports no flexjac): a dataset written here loads
LENGTH_BOUNDS_M = (1e-6, 1e3)
EI_BOUNDS_N_M2 = (1e-15, 1e12)
# and as its sidecar noise bounds (flexjac.dataset.common.NOISE_MIN, NOISE_KEYS): a std is 0
# (unknown) or in [NOISE_MIN, top], top the shaft length for positions (None below)
NOISE_MIN = 1e-12
NOISE_TOPS = {"position_m": ("--position-noise", "m", None),
              "angle_rad": ("--angle-noise", "rad", math.pi),
              "force_n": ("--force-noise", "N", 1e6), "moment_n_m": ("--moment-noise", "N m", 1e6)}


class SimulationError(ValueError):
    """A bad simulation request or an unsolvable session (a user mistake)."""


def resolve_effects(pairs: list[tuple[str, float | None]]) -> dict[str, float | None]:
    """Validate (name, value) pairs; fill defaults.  Returns name -> value (None if none)."""
    resolved: dict[str, float | None] = {}
    for name, value in pairs:
        if name not in EFFECTS:
            raise SimulationError(
                f"unknown effect {name!r} (expected one of: {', '.join(EFFECTS)})")
        if name in resolved:
            raise SimulationError(f"effect {name!r} given twice")
        spec = EFFECTS[name]
        if spec is None:
            if value is not None:
                raise SimulationError(f"effect {name!r} takes no --value")
            resolved[name] = None
            continue
        value = spec[1] if value is None else float(value)
        if not math.isfinite(value):
            raise SimulationError(f"--value for {name!r} must be a finite number")
        if name in ("stiffness_scale", "port_compliance") and value <= 0:
            raise SimulationError(f"--value for {name!r} must be > 0, got {value:g}")
        if name == "tip_sensor_offset" and value < 0:
            raise SimulationError(f"--value for {name!r} must be >= 0 m, got {value:g}")
        if name == "wrench_scale" and value <= 0:
            raise SimulationError(f"--value for {name!r} must be > 0 (a gain), got {value:g}")
        if name == "wrist_angle_scale" and not -0.5 < value < 0.5:
            raise SimulationError(f"--value for {name!r} must lie in (-0.5, 0.5), got {value:g}")
        resolved[name] = value
    if not resolved:
        resolved["none"] = None
    if "none" in resolved and len(resolved) > 1:
        raise SimulationError("effect 'none' cannot be combined with other effects")
    return resolved


@dataclass(frozen=True)
class SessionConfig:
    """What to simulate.  Lengths m, angles rad, forces N, EI N m^2."""

    n_samples: int
    seed: int
    effects: dict[str, float | None] = field(default_factory=lambda: {"none": None})
    length_m: float = 0.355
    ei_n_m2: float = 1.15
    depth_min: float = 0.2  # insertion depth r / L
    depth_max: float = 0.8
    force_min: float | None = None  # None: from NORMAL_/LARGE_LOAD_RANGE
    force_max: float | None = None
    position_noise_m: float = 3e-4
    angle_noise_rad: float = 2e-3
    split: bool = True
    test_fraction: float = 0.3
    sample_period_s: float = 0.05  # dt of the t column
    smooth: bool | None = None  # a smooth path in time; None: only with stream_lag
    wrench: bool = True  # write the wrist F/T sensor's fx_w, fy_w, mz_w
    force_noise_n: float = FORCE_NOISE_N
    moment_noise_n_m: float = MOMENT_NOISE_N_M
    # the F/T sensor's zero offset (fx_w N, fy_w N, mz_w N m), added to its reading with the
    # gain of the effect wrench_scale: recorded = gain * true + offset + noise
    wrench_offset: tuple[float, float, float] = (0.0, 0.0, 0.0)

    @property
    def smooth_path(self) -> bool:
        return ("stream_lag" in self.effects) if self.smooth is None else bool(self.smooth)

    def force_range(self) -> tuple[float, float]:
        """Tip force magnitude range [N] actually used."""
        table = LARGE_LOAD_RANGE if "large_deflection" in self.effects else NORMAL_LOAD_RANGE
        scale = self.ei_n_m2 / self.length_m**2
        low = table[0] * scale if self.force_min is None else self.force_min
        high = table[1] * scale if self.force_max is None else self.force_max
        return low, high

    def _check_noise(self) -> None:
        """Refuse a noise std the dataset loader would refuse in the sidecar written from it
        (the same bounds: flexjac.dataset.common.noise_problem), before anything is solved."""
        values = {"position_m": self.position_noise_m, "angle_rad": self.angle_noise_rad,
                  "force_n": self.force_noise_n, "moment_n_m": self.moment_noise_n_m}
        for key, (option, unit, top) in NOISE_TOPS.items():
            if key in ("force_n", "moment_n_m") and not self.wrench:
                continue  # not written to the sidecar
            value, top = values[key], self.length_m if top is None else top
            if value != 0 and not NOISE_MIN <= value <= top:
                raise SimulationError(
                    f"{option} must be 0 or in [{NOISE_MIN:g}, {top:.6g}] {unit} (a larger "
                    f"std is a unit mistake, and diagnose refuses it), got {value:g}")

    def validate(self) -> None:
        """Raise SimulationError for inconsistent or unusable options (each names its option).

        Every number must be finite, and L and EI within the bounds the dataset loader
        accepts (flexjac.dataset.LENGTH_BOUNDS_M, EI_BOUNDS_N_M2), checked before anything
        is computed from them (EI / L^2 divided by zero for --length 0)."""
        numbers = [("--length", self.length_m), ("--ei", self.ei_n_m2),
                   ("--depth-min", self.depth_min), ("--depth-max", self.depth_max),
                   ("--force-min", self.force_min), ("--force-max", self.force_max),
                   ("--position-noise", self.position_noise_m),
                   ("--angle-noise", self.angle_noise_rad),
                   ("--force-noise", self.force_noise_n), ("--moment-noise", self.moment_noise_n_m)]
        for option, value in numbers:
            if value is not None and not math.isfinite(value):
                raise SimulationError(f"{option} must be a finite number, got {value}")
        checks = [
            (self.n_samples >= 1, f"--samples must be >= 1, got {self.n_samples}"),
            (self.n_samples <= MAX_SAMPLES,
             f"--samples must be <= {MAX_SAMPLES} (a 212 MB file), got {self.n_samples}"),
            (self.seed >= 0, f"--seed must be >= 0, got {self.seed}"),
            (LENGTH_BOUNDS_M[0] <= self.length_m <= LENGTH_BOUNDS_M[1],
             f"--length must lie in [{LENGTH_BOUNDS_M[0]:g}, {LENGTH_BOUNDS_M[1]:g}] m, "
             f"got {self.length_m:g}"),
            (EI_BOUNDS_N_M2[0] <= self.ei_n_m2 <= EI_BOUNDS_N_M2[1],
             f"--ei must lie in [{EI_BOUNDS_N_M2[0]:g}, {EI_BOUNDS_N_M2[1]:g}] N m^2, "
             f"got {self.ei_n_m2:g}"),
            (0 < self.depth_min <= self.depth_max < 1,
             "need 0 < --depth-min <= --depth-max < 1 (fractions of the length)"),
            (self.position_noise_m >= 0 and self.angle_noise_rad >= 0
             and self.force_noise_n >= 0 and self.moment_noise_n_m >= 0,
             "noise standard deviations must be >= 0"),
            (math.isfinite(self.sample_period_s) and self.sample_period_s > 0,
             f"the sample period must be > 0 s, got {self.sample_period_s}"),
            ((self.effects.get("tip_sensor_offset") or 0.0) < self.length_m / 2,
             "--value for 'tip_sensor_offset' must be below half the --length"),
            (self.wrench or ("wrench_scale" not in self.effects and not any(self.wrench_offset)),
             "effect 'wrench_scale' (or a wrench offset) needs the wrist force/torque sensor: "
             "drop --no-wrench"),
            (len(self.wrench_offset) == 3 and all(math.isfinite(v) for v in self.wrench_offset),
             f"the wrench offset must be 3 finite numbers (N, N, N m), got {self.wrench_offset}"),
        ]
        for ok, message in checks:
            if not ok:
                raise SimulationError(message)
        self._check_noise()
        low, high = self.force_range()
        if not 0 <= low <= high:
            raise SimulationError(f"need 0 <= --force-min <= --force-max, got {low:g} and "
                                  f"{high:g} N")
