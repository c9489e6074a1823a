"""`make demo`: the main job, end to end.

1. One bent configuration of the paper's ZEUS instrument: its estimate, the
   flexion and lever Jacobians, and the lever's motion error ||G||.
   The same shaft in 3-D, bent in an oblique plane: 6-DoF poses, the bending plane found
   from them, the 3x3 position and orientation Jacobians, the 3-D lever's motion error.
2. The paper's evaluation (`flexjac reproduce`): figures, CSVs and JSON.
3. A diagnosis of the dataset shipped in data/ (`flexjac diagnose`), then the corrected
   model regenerated from its model.toml and used for a Jacobian.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np

from flexjac import effects, planar, threed
from flexjac.reproduce.instruments import ZEUS

ROOT = Path(__file__).resolve().parents[2]


def bent_configuration(out=print) -> None:
    L, tip_force_over_ei = ZEUS.length_m, 3.0  # the paper's Figs. 7-9 setting
    port = np.array([0.0, 0.0])
    wrist = np.array([-0.25, 0.0])  # 0.25 m of shaft outside the port
    fw = planar.forward(wrist, port, L, tip_force_over_ei=tip_force_over_ei)
    wrist_pose = np.r_[wrist, fw.wrist_angle]
    est = planar.estimate(wrist_pose, fw.tip_pose, L)
    J = planar.flexion_jacobian(wrist_pose, fw.tip_pose, L)
    lever = planar.lever_jacobian(wrist, port, L)
    out(f"ZEUS shaft L = {L} m, EI = {ZEUS.ei_n_m2:.3f} N m^2, F_t/EI = {tip_force_over_ei} 1/m^2")
    out(f"  wrist pose  {np.array2string(wrist_pose, precision=5)}")
    out(f"  tip pose    {np.array2string(fw.tip_pose, precision=5)}  (F_t = "
        f"{tip_force_over_ei * ZEUS.ei_n_m2:.2f} N)")
    out(f"  estimate: a = {est.port_arc_length:.5f} m, F_p/EI = {est.port_force_over_ei:.4f} 1/m^2,"
        f" y_m(a) = {est.port_deflection * 1e3:.3f} mm, port = "
        f"{np.array2string(est.port_position * 1e3, precision=4)} mm (true: 0, 0)")
    out("  flexion Jacobian J_i = d p_t / d p_w:\n" + np.array2string(J, precision=5))
    out("  lever Jacobian (rigid shaft about the port):\n" + np.array2string(lever, precision=5))
    out(f"  motion error of the lever model ||I - J_i J_lever^-1||_2 = "
        f"{planar.motion_error(J, lever):.4f}  (< 1: converges, but each step leaves this "
        "fraction of the error)")


def bent_configuration_3d(out=print) -> None:
    """The shaft of bent_configuration, its wrist 0.25 m from the port along an oblique line and
    the tip load in an oblique plane (docs/model-3d.md): what a 6-DoF tracker would report."""
    L = ZEUS.length_m
    port, wrist = np.zeros(3), -0.25 * np.array([0.8, 0.36, 0.48])  # |wrist - port| = 0.25 m
    load = np.array([0.0, 0.8, -0.6])  # the tip load's direction (its transverse part bends)
    fw = threed.forward_3d(wrist, port, load, 3.0 * L / 0.25, L, held="port")
    est = threed.estimate_3d(fw.wrist_pose, fw.tip_pose, L)
    J = threed.flexion_jacobian_3d(fw.wrist_pose, fw.tip_pose, L)
    W = threed.orientation_jacobian(fw.wrist_pose, fw.tip_pose, L)
    lever = threed.lever_jacobian_3d(wrist, port, L)
    out("\n== the same shaft in 3-D (6-DoF poses: x, y, z, qx, qy, qz, qw) ==")
    out(f"  wrist pose  {np.array2string(fw.wrist_pose, precision=4)}")
    out(f"  tip pose    {np.array2string(fw.tip_pose, precision=4)}")
    out(f"  bending plane normal {np.array2string(est.plane_normal, precision=4)}, a = "
        f"{est.port_arc_length:.5f} m, F_p/EI = {est.port_force_over_ei:.4f} 1/m^2, port = "
        f"{np.array2string(est.port_position * 1e3, precision=4)} mm (true: 0, 0, 0)")
    out("  flexion Jacobian d p_t / d p_w (3x3, world):\n" + np.array2string(J, precision=4))
    out("  orientation Jacobian (tip angular velocity per wrist velocity, rad/m):\n"
        + np.array2string(W, precision=4))
    out(f"  motion error of the 3-D lever ||I - J_i J_lever^-1||_2 = "
        f"{float(np.linalg.norm(np.eye(3) - J @ np.linalg.inv(lever), 2)):.4f}  (the planar value: "
        "the same shaft, turned out of the world plane)")


def corrected_model(model_toml: Path, out=print) -> None:
    """Step 5 of the workflow: `make regenerate MODEL=...`, then the corrected model in the loop."""
    import subprocess

    out(f"\n== the corrected model: make regenerate MODEL={model_toml} ==")
    subprocess.run([sys.executable, "-m", "derive", "--model", str(model_toml)], check=True, cwd=ROOT)
    model = effects.load_model(model_toml)
    L, port, wrist = 0.355, np.array([0.0, 0.0]), np.array([-0.2, 0.0, 0.0])
    pred = model.predict(wrist, port, [0.0, -1.0])  # 1 N on the tip, world -y
    wrist_pose = np.r_[wrist[:2], pred.wrist_angle]
    J = model.flexion_jacobian(wrist_pose, pred.tip_pose, L)
    J_paper = planar.flexion_jacobian(wrist_pose, pred.tip_pose, L)
    out(f"  {model!r}")
    tip = np.array2string(pred.tip_pose, precision=5)
    out(f"  1 N on the tip, wrist 0.2 m from the port: tip pose {tip}")
    out("  its flexion Jacobian:\n" + np.array2string(J, precision=5))
    out("  the paper model's, from the same poses:\n" + np.array2string(J_paper, precision=5))
    out(f"  motion error if the paper model were used: ||I - J J_paper^-1|| = "
        f"{planar.motion_error(J, J_paper):.2e} (the poses already locate the displaced port;"
        " the compliance shows in the predicted pose, above)")


def main(argv=None) -> int:
    p = argparse.ArgumentParser(prog="python -m flexjac.demo")
    p.add_argument("--out", type=Path, default=Path("out"))
    args = p.parse_args(argv)
    args.out.mkdir(parents=True, exist_ok=True)
    t0 = time.perf_counter()
    print(f"== flexjac demo (backend: {planar.paper_model().backend.kind}) ==")
    bent_configuration()
    bent_configuration_3d()
    try:
        from flexjac.reproduce import run_reproduction
    except ImportError:
        print("(reproduction not available in this build)")
    else:
        print("\n== reproducing the paper's evaluation ==")
        run_reproduction(args.out / "reproduce", args.out / "reproduce" / "summary.json")
    try:
        from flexjac.diagnose import run_demo_diagnosis
    except ImportError:
        print("(diagnosis not available in this build)")
    else:
        print("\n== diagnosing the shipped dataset ==")
        run_demo_diagnosis(ROOT / "data", args.out / "diagnose")
        corrected_model(args.out / "diagnose" / "model.toml")
    print(f"\ndemo finished in {time.perf_counter() - t0:.1f} s; outputs in {args.out}/")
    return 0


if __name__ == "__main__":
    sys.exit(main())
