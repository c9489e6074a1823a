"""What `flexjac diagnose` refuses to diagnose, and how it keeps its cost bounded.

A missing effect is a *small* departure from the paper's model: the search
compares candidates by held-out likelihood under the sensor noise, which is
meaningless when the rows contradict the model or the sidecar by orders of
magnitude.  Then every candidate "improves" the fit by absurd amounts (a
sidecar length 10x too long gave 1e9 nats and a 51 m noise floor) and naming one
would be a silently wrong answer.  Such a dataset is refused (NotDiagnosable, a
ValueError: exit code 2) with the criterion it failed:

geometry (before any fit; medians over the rows, so a few bad rows do not refuse a session)
    * wrist-to-tip distance / L in [0.5, 1.05]: an inextensible shaft spans at most L
      (plus noise), and even the contract's large deflections (F L^2/EI <= 2.5) keep it
      above 0.94 L; outside, length_m or the poses are wrong;
    * wrist-to-port distance / L < 1: the port lies on the shaft between wrist and tip;
    * distance of the port from the wrist-tip chord / L < 0.25: the port is on the shaft,
      which bends by a few percent of L at most in the small-deflection range.
paper model (fitted on all rows)
    * at least half of the rows valid (an equilibrium with the port inside the shaft):
      "mostly invalid" rows mean the poses, port and L do not describe one shaft;
    * the noise floor of the tip position (the sensor noise through the model's
      sensitivities) below 0.1 L: a larger floor means the lever about the port is
      degenerate (the port at the wrist or beyond the tip for this L);
    * with the sidecar's noise: the held-out RMS within [0.1, 1000] times the floor it
      implies: below, the data are ten times cleaner than the sidecar claims (noise or
      length wrong); above, the model misses by three orders of magnitude more than noise,
      beyond what one small effect with one parameter can be.

Bounded cost: with more than MAX_ROWS rows, diagnose uses a uniformly random subset of
MAX_ROWS rows (seeded by --seed, time order kept), which the report states.  The false-naming
rate stays alpha (the bootstrap threshold is calibrated on the same rows); the price is
power: an effect is still named when its held-out evidence, which grows like n_test
(delta/sigma)^2 / 2 for a per-row shift delta against noise sigma, clears a threshold of a
few nats (~8 with the penalty); with 900 held-out rows (30 % of 3000) that is any shift
above ~0.15 sigma, an effect a seventh of the sensor noise, which the contract's `none`
("nothing significant beyond sensor noise") covers.  Bootstrap draws are bounded by
MAX_DRAWS: the threshold is the 1 - alpha quantile of the null maximum, whose sampling
error at 10^4 draws is already ~1 % of alpha.
"""

from __future__ import annotations

import numpy as np

# above it a seeded random subset is diagnosed: the slowest sessions (two elastica steps and a
# swap pass) stay within tens of seconds (docs/diagnose.md, "Cost")
MAX_ROWS = 3000
MAX_DRAWS = 10_000
CHORD_OVER_LENGTH = (0.5, 1.05)
PORT_DISTANCE_OVER_LENGTH = 1.0
PORT_OFF_CHORD_OVER_LENGTH = 0.25
MIN_VALID_FRACTION = 0.5
FLOOR_OVER_LENGTH = 0.1
RMS_OVER_FLOOR = (0.1, 1000.0)


class NotDiagnosable(ValueError):
    """A dataset whose rows contradict the model or the sidecar: one line, exit code 2."""


def _refuse(path, what: str, rule: str, hint: str) -> None:
    raise NotDiagnosable(f"{path}: cannot diagnose: {what} ({rule}); {hint}")


def check_geometry(path, rows) -> None:
    """Refuse rows (flexjac.diagnose.candidates.Rows) whose geometry contradicts L."""
    L = rows.length
    chord_vec = rows.tip[:, :2] - rows.wrist[:, :2]
    chord = np.hypot(*chord_vec.T)
    ratio = float(np.median(chord)) / L
    if not CHORD_OVER_LENGTH[0] <= ratio <= CHORD_OVER_LENGTH[1]:
        _refuse(path, f"the median wrist-to-tip distance is {ratio * L:.4g} m, {ratio:.3g} times "
                f"the length L = {L:.4g} m", f"it must lie in [{CHORD_OVER_LENGTH[0]}, "
                f"{CHORD_OVER_LENGTH[1]}] L for an inextensible shaft",
                "check length_m in the sidecar (or --length) and the pose columns")
    to_port = rows.port - rows.wrist[:, :2]
    port_ratio = float(np.median(np.hypot(*to_port.T))) / L
    if not port_ratio < PORT_DISTANCE_OVER_LENGTH:
        _refuse(path, f"the median wrist-to-port distance is {port_ratio * L:.4g} m, "
                f"{port_ratio:.3g} times L = {L:.4g} m", "the port must lie on the shaft, "
                f"closer to the wrist than {PORT_DISTANCE_OVER_LENGTH:g} L",
                "check the port columns x_p, y_p (units: m, world frame) and length_m")
    off = np.abs(chord_vec[:, 0] * to_port[:, 1] - chord_vec[:, 1] * to_port[:, 0]) / chord
    off_ratio = float(np.median(off)) / L
    if not off_ratio < PORT_OFF_CHORD_OVER_LENGTH:
        _refuse(path, f"the port lies a median {off_ratio * L:.4g} m ({off_ratio:.3g} L) off the "
                "wrist-tip line", f"at most {PORT_OFF_CHORD_OVER_LENGTH} L for a shaft passing "
                "through it", "check the port columns x_p, y_p against the poses")


def check_paper_fit(path, length: float, valid: np.ndarray, rms: dict, floor: dict,
                    noise_from_sidecar: bool) -> None:
    """Refuse when the paper model's fit shows the rows cannot be diagnosed."""
    fraction = float(np.mean(valid))
    if fraction < MIN_VALID_FRACTION:
        _refuse(path, f"the paper's model finds an equilibrium in only {np.sum(valid)} of "
                f"{len(valid)} rows ({fraction:.0%})", f"at least {MIN_VALID_FRACTION:.0%} "
                "must be valid: the port inside the shaft", "the poses, the port and the length "
                "do not describe one shaft through the port")
    pos_floor = floor["tip_position_rms_m"]
    if not pos_floor < FLOOR_OVER_LENGTH * length:
        _refuse(path, f"the sensor noise carried through the paper's model gives a tip-position "
                f"floor of {pos_floor:.4g} m", f"it must be below {FLOOR_OVER_LENGTH} L = "
                f"{FLOOR_OVER_LENGTH * length:.4g} m", "the lever about the port is degenerate: "
                "check length_m and the port columns")
    if noise_from_sidecar:
        for key, label in (("tip_position_rms_m", "position"), ("tip_angle_rms_rad", "angle")):
            ratio = rms[key] / floor[key] if floor[key] > 0 else np.inf
            if not RMS_OVER_FLOOR[0] <= ratio <= RMS_OVER_FLOOR[1]:
                _refuse(path, f"the paper model's held-out tip {label} RMS is {ratio:.3g} times "
                        "the noise floor the sidecar's noise implies", f"it must lie in "
                        f"[{RMS_OVER_FLOOR[0]:g}, {RMS_OVER_FLOOR[1]:g}] times it",
                        "the sidecar's noise or length_m contradicts the data")
