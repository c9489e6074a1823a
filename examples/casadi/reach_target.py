"""Opti: the wrist position that brings the flexed tip to a target, port and F_p/EI fixed.

The flexion model's forward function (eq. 18, port and F_p/EI held) as a CasADi function
with named outputs: minimize the wrist motion from a start position subject to the
predicted tip reaching the target, then check the answer against flexjac.forward.

    python examples/casadi/reach_target.py
"""

from __future__ import annotations

import casadi as ca
import numpy as np

import flexjac

LENGTH = 0.355  # m
PORT = np.array([0.0, 0.0])  # m, world frame
FORCE = 4.0  # F_p / EI, 1/m^2


def solve(target=(0.10, 0.012), start=(-0.25, 0.0)):
    """The wrist position (2,) whose predicted tip is ``target``, nearest to ``start``."""
    fwd = flexjac.casadi_function("forward_port_force")
    opti = ca.Opti()
    wrist = opti.variable(2)
    tip = fwd(wrist_position=wrist, port_position=PORT, force_over_ei=FORCE,
              length=LENGTH)["tip_position"]
    opti.minimize(ca.sumsqr(wrist - np.asarray(start)))
    opti.subject_to(tip == np.asarray(target))
    opti.set_initial(wrist, start)
    opti.solver("ipopt", {"print_time": False}, {"print_level": 0, "sb": "yes"})
    return np.array(opti.solve().value(wrist)).reshape(2)


def main() -> None:
    target = np.array([0.10, 0.012])
    wrist = solve(target)
    tip = flexjac.forward(wrist, PORT, LENGTH, port_force_over_ei=FORCE).tip_pose[:2]
    print(f"wrist {wrist} m -> tip {tip} m (target {target}, miss {np.linalg.norm(tip - target):.2e} m)")


if __name__ == "__main__":
    main()
