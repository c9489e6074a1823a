"""docs/sensing.md's comparison in 3-D: which sensing gives eq. (4) with the 3x3 J a convergent
step, the 6-DoF endpoint poses (flexjac.flexion_jacobian_3d) or the wrist pose + the 6-axis
wrist wrench + the calibrated port (flexjac.estimate_from_wrench_3d).

    python tools/measure/sensing3d.py [--draws 2000] [--seed 7]

The metric is the planar study's: ||I - J Jhat^-1||_2 < 1 (J the noise-free 3x3 J, port and
F_p/EI held; Jhat the estimate's from noisy sensors), its worst case over the noise box.  In
3-D the box has 2^12 (poses) and 2^15 (wrist pose, wrench, port) vertices per depth: the worst
case is taken over ``draws`` vertices drawn at random (each axis at + or - its half-width), a
lower bound on the box's.  Noise half-widths: the Liberty's 0.76 mm per position axis and
0.15 deg per rotation-vector component of each pose (the planar study's figures), the ATI
Gamma's 1/160 N per force axis, the port calibrated to 1 mm per axis.  A row without a J (the
pose pipeline's flags, a flagged wrench row) counts as divergent.

The shaft: L = 0.355 m, EI = 1.15 N m^2, |F_t/EI| = 3 m^-2 (the planar study's), in a random
plane through a random wrist-port direction (seeded); the poses from flexjac.forward_3d and the
wrench from the pinned statics (R_w n - f_ax e, R_w = EI F_p/EI (L - a)/L).
"""

from __future__ import annotations

import argparse

import numpy as np
from scipy.spatial.transform import Rotation

import flexjac

L, EI = 0.355, 1.15
POSITION_M, ANGLE_RAD = 0.76e-3, np.deg2rad(0.15)
FORCE_N, PORT_M = 1.0 / 160.0, 1e-3


def _vertices(rng, n: int, k: int) -> np.ndarray:
    return rng.choice([-1.0, 1.0], size=(n, k))


def _rotate(q: np.ndarray, rotvec: np.ndarray) -> np.ndarray:
    """q (x) exp(rotvec) in the sensor's frame (as flexjac_truth's orientation noise)."""
    return (Rotation.from_quat(q) * Rotation.from_rotvec(rotvec)).as_quat()


def _metric(J: np.ndarray, Jhat: np.ndarray) -> np.ndarray:
    with np.errstate(invalid="ignore"):
        ok = np.isfinite(Jhat).all(axis=(1, 2)) & (np.abs(np.linalg.det(np.nan_to_num(Jhat))) > 0)
        G = np.eye(3) - J @ np.linalg.inv(np.where(ok[:, None, None], Jhat, np.eye(3)))
        return np.where(ok, np.linalg.norm(G, ord=2, axis=(1, 2)), np.inf)


def depth_case(rel: float, rng, draws: int) -> tuple[float, float]:
    """(worst case of the poses, worst case of the wrench) at insertion depth r/L = rel."""
    port = np.zeros(3)
    direction = np.array([0.48, -0.6, 0.64])
    wrist = port - (1 - rel) * L * direction
    load = np.cross(direction, [0.3, 0.9, -0.2])
    fw = flexjac.forward_3d(wrist, port, load, 3.0, L, held="tip", wrist_roll=0.4)
    J = flexjac.flexion_jacobian_3d(fw.wrist_pose, fw.tip_pose, L)
    est = flexjac.estimate_3d(fw.wrist_pose, fw.tip_pose, L)
    a, c = float(est.port_arc_length), float(est.port_force_over_ei)
    wrench = np.r_[EI * c * (L - a) / L * est.in_plane_normal, 0, 0, 0]
    # (a) the endpoint poses: 12 axes
    v = _vertices(rng, draws, 12)
    wp = np.c_[fw.wrist_pose[:3] + POSITION_M * v[:, 0:3], _rotate(fw.wrist_pose[3:], ANGLE_RAD * v[:, 3:6])]
    tp = np.c_[fw.tip_pose[:3] + POSITION_M * v[:, 6:9], _rotate(fw.tip_pose[3:], ANGLE_RAD * v[:, 9:12])]
    Ja, _ = flexjac.flexion_jacobian_3d(wp, tp, L, return_info=True)
    # (b) wrist pose + wrench + port: 15 axes
    v = _vertices(rng, draws, 15)
    wp = np.c_[fw.wrist_pose[:3] + POSITION_M * v[:, 0:3], _rotate(fw.wrist_pose[3:], ANGLE_RAD * v[:, 3:6])]
    wr = wrench + np.c_[FORCE_N * v[:, 6:9], np.zeros((draws, 3))]
    pp = port + PORT_M * v[:, 12:15]
    Jb = flexjac.estimate_from_wrench_3d(wp, wr, pp, L, EI).jacobian
    return float(_metric(J[None], Ja).max()), float(_metric(J[None], Jb).max())


def band(rels, worst) -> str:
    ok = [r for r, w in zip(rels, worst) if w < 1]
    return f"{min(ok):.2f} - {max(ok):.2f}" if ok else "none"


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--draws", type=int, default=2000)
    p.add_argument("--seed", type=int, default=7)
    args = p.parse_args(argv)
    rng = np.random.default_rng(args.seed)
    rels = np.round(np.arange(0.05, 0.951, 0.05), 2)
    rows = [depth_case(r, rng, args.draws) for r in rels]
    print("| r/L | (a) 6-DoF endpoint poses | (b) wrist pose + 6-axis wrench + port |")
    print("| --- | --- | --- |")
    for r, (wa, wb) in zip(rels, rows):
        print(f"| {r:.2f} | {wa:.3g} | {wb:.3g} |")
    print(f"\nconvergent (worst case < 1): (a) {band(rels, [w for w, _ in rows])}, "
          f"(b) {band(rels, [w for _, w in rows])}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
