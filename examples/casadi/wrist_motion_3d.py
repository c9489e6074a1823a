"""Opti: a 3-D wrist motion that moves the flexed tip along a straight path to a target.

The 3-D forward model (eq. 18 in the bending plane the load direction defines; port, load
direction and F_p/EI held) as a CasADi function with named outputs: choose STEPS wrist positions
whose predicted tips are the waypoints of the straight line from the current tip to the target,
each wrist step at most MAX_STEP long, with the least total squared wrist motion.  The plan is
checked against flexjac.forward_3d, and the named flexion_jacobian_3d (the pipeline from the
final poses) gives J there.  World frame, SI.

    python examples/casadi/wrist_motion_3d.py
"""

from __future__ import annotations

from dataclasses import dataclass

import casadi as ca
import numpy as np

import flexjac

LENGTH = 0.355  # m
PORT = np.array([0.0, 0.0, 0.0])  # m, world frame
LOAD = np.array([0.0, 1.0, 0.3])  # the tip load's direction (world): fixes the bending plane
FORCE = 3.0  # F_p / EI, 1/m^2
START = np.array([-0.22, 0.02, 0.01])  # m, the wrist now
STEPS = 8
MAX_STEP = 0.01  # m, per step of the wrist


@dataclass
class Plan:
    wrists: np.ndarray  # (STEPS, 3) m
    targets: np.ndarray  # (STEPS, 3) m, the tip waypoints


def plan(target=(0.12, 0.01, 0.015)) -> Plan:
    """Wrist positions (STEPS, 3) whose predicted tips walk the line to ``target`` (m)."""
    fwd = flexjac.casadi_function("forward_port_force_3d")

    def tip(w):
        return fwd(wrist_position=w, port_position=PORT, load_direction=LOAD, force_over_ei=FORCE,
                   length=LENGTH)["tip_pose"][:3]

    tip0 = np.array(ca.DM(tip(START))).ravel()
    targets = tip0 + np.linspace(0, 1, STEPS + 1)[1:, None] * (np.asarray(target) - tip0)
    opti = ca.Opti()
    wrists = opti.variable(3, STEPS)
    previous, motion = START, 0
    for k in range(STEPS):
        w = wrists[:, k]
        opti.subject_to(tip(w) == targets[k])
        opti.subject_to(ca.sumsqr(w - previous) <= MAX_STEP ** 2)
        motion += ca.sumsqr(w - previous)
        previous = w
        opti.set_initial(w, START)
    opti.minimize(motion)
    opti.solver("ipopt", {"print_time": False}, {"print_level": 0, "sb": "yes"})
    return Plan(np.array(opti.solve().value(wrists)).reshape(3, STEPS).T, targets)


def main() -> None:
    p = plan()
    tips = np.array([flexjac.forward_3d(w, PORT, LOAD, FORCE, LENGTH).tip_pose[:3] for w in p.wrists])
    miss = np.linalg.norm(tips - p.targets, axis=1).max()
    steps = np.linalg.norm(np.diff(np.r_[[START], p.wrists], axis=0), axis=1)
    final = flexjac.forward_3d(p.wrists[-1], PORT, LOAD, FORCE, LENGTH)
    r = flexjac.casadi_function("flexion_jacobian_3d")(wrist_pose=final.wrist_pose,
                                                       tip_pose=final.tip_pose, length=LENGTH)
    print(f"{STEPS} wrist steps, largest {steps.max():.4f} m; tip miss {miss:.2e} m (forward_3d)")
    print(f"final wrist {p.wrists[-1]} m, status {int(r['status'])}, J =\n{np.array(r['J'])}")


if __name__ == "__main__":
    main()
