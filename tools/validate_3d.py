"""Outside check of the 3-D model and the 3-D truth simulator against PyElastica (docs/validation.md).

PyElastica (``pyelastica``, the ``validate`` extra; a public Cosserat-rod simulator, dynamic,
shearable and extensible) is run to steady state on configurations whose bending plane is not
a world plane, with the wrist a spherical pin, the port a frictionless contact and a tip force
(and, in two configurations, gravity along world -z).  Compared at steady state:

(a) the small-deflection 3-D model (derive/threed/forward.py ``numeric("tip")``: the tip
    force held; a developer tool may import derive) against PyElastica: the tip position within
    ``L B`` and the tip tangent within ``B`` (rad), ``B = theta (theta + lambda_ax)`` with
    ``theta = max(|y_m'(0)|, |y_m'(L)|)`` the model's largest slope and
    ``lambda_ax = |f_t . e| L^2 / EI`` the axial load parameter (docs/validation.md derives it);
(b) the truth simulator (flexjac_truth.elastica3d) against PyElastica: the whole centreline
    within 1e-3 of the maximum deflection (the largest distance of the shaft from its chord).

PyElastica set-up (how the port is made a contact: PyElastica has no ring constraint):

- the rod: ``CosseratRod.straight_rod`` from the wrist through the port, radius 2 mm (E from
  EI = E pi r^4 / 4; shear modulus E / 1.5), so stretch and shear strains are ~1e-5;
  the density only sets the time scale (the wave speed is 200 m/s) and gravity is given as
  the acceleration that makes rho A g = q;
- the wrist: a custom constraint holding node 0's position (velocity zeroed), its director free:
  a spherical pin (the boundary element carries no couple);
- the port: a custom force: a stiff spring (k = EA / (4 dx)) with damping pulls the rod's
  centreline point closest to the port point onto it, the force projected normal to the local
  tangent (frictionless: the rod slides and turns freely) and shared between the two nodes of
  that element by the linear weights; the closest point is taken on the parabola through the
  neighbouring nodes, not on the polyline (the polyline's sagitta would shift the port by
  dx^2 kappa / 8).  Its steady offset F_p / k is ~1e-8 m;
- the tip force: ``EndpointForces`` ramped over one period of the lowest bending mode;
  ``AnalyticalLinearDamper`` at twice that mode's frequency; ``PositionVerlet``, dt = 0.4 dx / c
  (the rotational inertia scaled by 100 so that the shear-rotation mode does not limit dt);
  steady state when no node moves by more than 2e-8 L over 2000 steps.
- two resolutions (n and n/2 elements) and their Richardson extrapolation (the rod's bending is
  second order in dx); (b) is judged on the extrapolation, the raw finest run is reported too.

Run: ``make validate`` (installs the extra) or ``.venv/bin/python tools/validate_3d.py``.
Writes out/validate/validate_3d.json, validate_3d.csv and validate_3d.png; exits 1 if a check
fails.  Slow (minutes per configuration): not part of the test suite.
"""

from __future__ import annotations

import argparse
import csv
import json
import sys
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))  # derive/ (a developer tool may import it)

L_M, EI_N_M2 = 0.355, 1.15
RADIUS_M = 2e-3
WAVE_SPEED = 200.0
ROTATIONAL_INERTIA_SCALE = 100.0
TRUTH_TOL = 1e-3  # (b): relative to the maximum deflection

# (name, wrist, wrist-to-port direction, port distance / L, tip force direction, F L^2 / EI, q N/m)
CONFIGURATIONS = [
    ("oblique-mid", (0.0, 0.0, 0.0), (1.0, 0.5, 0.3), 0.5, (0.3, -1.2, 2.0), 1.0, 0.0),
    ("shallow-port", (0.02, -0.01, 0.05), (0.4, -0.8, 0.45), 0.3, (1.0, 0.6, 0.2), 0.3, 0.0),
    ("deep-port-light", (-0.03, 0.02, 0.0), (-0.6, 0.3, -0.74), 0.7, (0.5, 0.9, -0.1), 0.1, 0.0),
    ("large-load", (0.0, 0.05, -0.02), (0.7, 0.7, -0.3), 0.5, (-0.2, 0.4, -0.9), 2.0, 0.0),
    ("axial-push", (0.01, 0.01, 0.01), (0.2, -0.5, 0.84), 0.45, (-0.6, 0.9, -1.2), 0.8, 0.0),
    ("gravity-oblique", (0.0, 0.0, 0.1), (0.8, 0.4, -0.45), 0.5, (0.2, -0.9, 0.3), 0.5, 20.0),
    ("gravity-dominant", (0.05, -0.05, 0.0), (0.5, -0.7, 0.5), 0.4, (1.0, 1.0, 0.0), 0.1, 30.0),
]


def _unit(v) -> np.ndarray:
    v = np.asarray(v, dtype=float)
    return v / np.linalg.norm(v)


def configuration(entry) -> dict:
    name, wrist, direction, depth, force_dir, load, q = entry
    wrist = np.asarray(wrist, dtype=float)
    port = wrist + depth * L_M * _unit(direction)
    force = load * EI_N_M2 / L_M**2 * _unit(force_dir)
    return {"name": name, "wrist": wrist, "port": port, "force": force, "q": q, "load": load}


# ----------------------------------------------------------------------------- PyElastica
def run_pyelastica(cfg: dict, n_elements: int, tol: float = 2e-8, chunk: int = 2000) -> dict:
    """Steady state of the PyElastica rod for one configuration (see the module docstring)."""
    import elastica as ea

    class Simulator(ea.BaseSystemCollection, ea.Constraints, ea.Forcing, ea.Damping):
        pass

    class SphericalPin(ea.ConstraintBase):
        """Node 0 held at its position; its director free (no couple: a spherical pin)."""

        def __init__(self, position, *args, **kwargs):
            super().__init__(*args, **kwargs)
            self.position = np.array(position, dtype=float)

        def constrain_values(self, system, time):
            system.position_collection[:, 0] = self.position

        def constrain_rates(self, system, time):
            system.velocity_collection[:, 0] = 0.0

    class FrictionlessPort(ea.NoForces):
        """A ring at ``point``: a damped stiff spring normal to the rod at its closest point."""

        def __init__(self, point, stiffness, damping):
            super().__init__()
            self.point, self.k, self.c = np.asarray(point, dtype=float), stiffness, damping

        def apply_forces(self, system, time=0.0):
            x, v = system.position_collection, system.velocity_collection
            seg = x[:, 1:] - x[:, :-1]
            l2 = np.einsum("ij,ij->j", seg, seg)
            xi = np.clip(np.einsum("ij,ij->j", self.point[:, None] - x[:, :-1], seg) / l2, 0, 1)
            closest = x[:, :-1] + xi * seg
            i = int(np.argmin(np.linalg.norm(self.point[:, None] - closest, axis=0)))
            w = xi[i]
            n = x.shape[1]

            def second_difference(j):
                j = min(max(j, 1), n - 2)
                return x[:, j + 1] - 2 * x[:, j] + x[:, j - 1]

            # the point on the parabola through the neighbouring nodes, not on the chord
            smooth = closest[:, i] - 0.25 * w * (1 - w) * (second_difference(i)
                                                          + second_difference(i + 1))
            tangent = seg[:, i] / np.sqrt(l2[i])
            force = self.k * (self.point - smooth) - self.c * ((1 - w) * v[:, i] + w * v[:, i + 1])
            force -= (force @ tangent) * tangent  # frictionless: normal to the rod
            system.external_forces[:, i] += (1 - w) * force
            system.external_forces[:, i + 1] += w * force

    wrist, port, force, q = cfg["wrist"], cfg["port"], cfg["force"], cfg["q"]
    direction = _unit(port - wrist)
    normal = _unit(np.cross(direction, [0.3, 0.5, 0.8]))
    youngs = 4 * EI_N_M2 / (np.pi * RADIUS_M**4)
    area = np.pi * RADIUS_M**2
    density = youngs / WAVE_SPEED**2
    dx = L_M / n_elements
    sim = Simulator()
    rod = ea.CosseratRod.straight_rod(n_elements, wrist, direction, normal, L_M, RADIUS_M, density,
                                      youngs_modulus=youngs, shear_modulus=youngs / 1.5)
    # statics do not depend on inertia: the rotational inertia is scaled up so that the
    # shear-rotation mode (omega ~ 2 c_shear / r) does not limit the step below the axial
    # wave's dx / c (dynamic relaxation's usual mass scaling)
    rod.mass_second_moment_of_inertia *= ROTATIONAL_INERTIA_SCALE
    rod.inv_mass_second_moment_of_inertia /= ROTATIONAL_INERTIA_SCALE
    sim.append(rod)
    sim.constrain(rod).using(SphericalPin, constrained_position_idx=(0,))
    omega1 = (np.pi / L_M) ** 2 * np.sqrt(EI_N_M2 / (density * area))
    period1 = 2 * np.pi / omega1
    dt = 0.4 * dx / WAVE_SPEED
    sim.dampen(rod).using(ea.AnalyticalLinearDamper, uniform_damping_constant=2 * omega1,
                          time_step=dt)
    k = 0.25 * youngs * area / dx
    sim.add_forcing_to(rod).using(FrictionlessPort, port, k, np.sqrt(k * density * area * dx))
    sim.add_forcing_to(rod).using(ea.EndpointForces, np.zeros(3), force, ramp_up_time=period1)
    if q:
        sim.add_forcing_to(rod).using(ea.GravityForces,
                                      acc_gravity=np.array([0.0, 0.0, -q / (density * area)]))
    sim.finalize()
    stepper = ea.PositionVerlet()
    t, steps, start = 0.0, 0, time.time()
    previous = rod.position_collection.copy()
    move = np.inf
    while t < 40 * period1:
        for _ in range(chunk):
            t = stepper.step(sim, t, dt)
        steps += chunk
        move = np.abs(rod.position_collection - previous).max() / L_M
        if not np.isfinite(move):
            raise RuntimeError(f"{cfg['name']}: PyElastica diverged (n = {n_elements}, dt = {dt:.3g} s)")
        previous = rod.position_collection.copy()
        if t > 2 * period1 and move < tol:
            break
    x = rod.position_collection.T.copy()
    return {"n_elements": n_elements, "nodes": x, "steps": steps, "wall_s": time.time() - start,
            "final_move_rel": float(move), "steady": bool(move < tol),
            "tip": x[-1], "tip_tangent": _unit(x[-1] - x[-2])}


def _pyelastica_job(args):
    index, n_elements = args
    return index, n_elements, run_pyelastica(configuration(CONFIGURATIONS[index]), n_elements)


# ----------------------------------------------------------------------------- model, truth
def small_deflection_model(cfg: dict) -> dict:
    """derive/threed/forward.py numeric('tip'): F_t/EI = the tip force's part normal to the
    model's chord e, found by a fixed point (the chord depends on the force)."""
    from derive.threed.forward import numeric, port_arc_length

    evaluate = numeric("tip")
    wrist, port, force = cfg["wrist"], cfg["port"], cfg["force"]
    d = np.linalg.norm(port - wrist)
    chord = (port - wrist) / d
    for _ in range(8):
        tip_force_over_ei = np.linalg.norm(force - (force @ chord) * chord) / EI_N_M2
        arc = port_arc_length(d, tip_force_over_ei, L_M, "tip")
        out = evaluate(wrist, port, force, tip_force_over_ei, L_M, arc)
        chord = out["chord"]
    theta = max(abs(float(out["wrist_slope"])), abs(float(out["tip_slope"])))
    lam_ax = abs(force @ chord) * L_M**2 / EI_N_M2
    return {"tip": out["tip"], "tip_tangent": out["tip_tangent"], "theta_max": theta,
            "lambda_axial": lam_ax, "bound": theta * (theta + lam_ax), "a": arc}


def truth(configs: list[dict]):
    from flexjac_truth.elastica3d import solve_elastica3d_batch
    from flexjac_truth.frames3d import shape_point

    q = np.array([c["q"] for c in configs])
    sol = solve_elastica3d_batch(np.array([c["wrist"] for c in configs]),
                                 np.array([c["port"] for c in configs]),
                                 np.array([c["force"] for c in configs]),
                                 length=L_M, ei=EI_N_M2, distributed_load=q)
    assert sol.converged.all()
    return sol, shape_point


def calibrate_bound(n: int = 300, seed: int = 5) -> dict:
    """The bound's constant, checked against the truth simulator (fast, no PyElastica): random
    planes, port distances 0.2-0.8 L, tip forces of random direction with F L^2 / EI
    log-uniform in [0.01, 2.5]; the largest observed error / bound, tip position and tangent."""
    from flexjac_truth.elastica3d import solve_elastica3d_batch

    rng = np.random.default_rng(seed)
    u = rng.normal(size=(n, 3))
    u /= np.linalg.norm(u, axis=1, keepdims=True)
    wrist = rng.uniform(-0.1, 0.1, (n, 3))
    port = wrist + (rng.uniform(0.2, 0.8, n) * L_M)[:, None] * u
    direction = rng.normal(size=(n, 3))
    direction /= np.linalg.norm(direction, axis=1, keepdims=True)
    load = np.exp(rng.uniform(np.log(0.01), np.log(2.5), n))
    force = direction * (load * EI_N_M2 / L_M**2)[:, None]
    sol = solve_elastica3d_batch(wrist, port, force, length=L_M, ei=EI_N_M2)
    tip_ratio, tangent_ratio = [], []
    for i in range(n):
        model = small_deflection_model({"wrist": wrist[i], "port": port[i], "force": force[i]})
        tip_ratio.append(np.linalg.norm(model["tip"] - sol.tip[i]) / (L_M * model["bound"]))
        tangent_ratio.append(np.linalg.norm(model["tip_tangent"] - sol.tip_tangent[i]) / model["bound"])
    return {"configurations": n, "seed": seed, "load_range_FL2_over_EI": [0.01, 2.5],
            "converged": bool(sol.converged.all()),
            "max_tip_err_over_bound": float(np.max(tip_ratio)),
            "p99_tip_err_over_bound": float(np.quantile(tip_ratio, 0.99)),
            "max_tangent_err_over_bound": float(np.max(tangent_ratio)),
            "p99_tangent_err_over_bound": float(np.quantile(tangent_ratio, 0.99))}


def deflection_scale(sol, i: int) -> float:
    """The largest distance of the truth centreline from its chord (wrist to tip), m."""
    r = sol.shape_r[i] - sol.shape_r[i, 0]
    chord = _unit(sol.tip[i] - sol.shape_r[i, 0])
    return float(np.linalg.norm(r - np.outer(r @ chord, chord), axis=1).max())


def main(argv=None) -> int:
    global RADIUS_M
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--elements", type=int, default=40, help="finest PyElastica resolution")
    parser.add_argument("--radius", type=float, default=RADIUS_M,
                        help="PyElastica rod radius, m (stretch and shear strains scale with r^2)")
    parser.add_argument("--jobs", type=int, default=2, help="PyElastica runs in parallel")
    parser.add_argument("--only", type=int, nargs="*", help="configuration indices (default all)")
    parser.add_argument("--out", type=Path, default=ROOT / "out" / "validate")
    args = parser.parse_args(argv)
    RADIUS_M = args.radius  # read by run_pyelastica (the forked workers inherit it)
    chosen = args.only if args.only else list(range(len(CONFIGURATIONS)))
    configs = [configuration(CONFIGURATIONS[i]) for i in chosen]
    fine, coarse = args.elements, args.elements // 2
    jobs = [(i, n) for i in chosen for n in (fine, coarse)]
    runs: dict = {}
    with ProcessPoolExecutor(max_workers=args.jobs) as pool:
        for index, n, result in pool.map(_pyelastica_job, jobs):
            runs[(index, n)] = result
            print(f"validate_3d: {CONFIGURATIONS[index][0]} n={n}: {result['steps']} steps, "
                  f"{result['wall_s']:.0f} s, steady={result['steady']}", file=sys.stderr, flush=True)
    sol, shape_point = truth(configs)
    calibration = calibrate_bound()
    rows, ok = [], calibration["max_tip_err_over_bound"] <= 1 and calibration[
        "max_tangent_err_over_bound"] <= 1
    for k, (index, cfg) in enumerate(zip(chosen, configs, strict=True)):
        rf, rc = runs[(index, fine)], runs[(index, coarse)]
        s_fine = np.linspace(0, L_M, fine + 1)
        # Richardson on the nodes the two resolutions share (every other fine node)
        extrapolated = rf["nodes"][::2] + (rf["nodes"][::2] - rc["nodes"]) / 3.0
        s_shared = s_fine[::2]
        truth_nodes = np.stack([shape_point(sol, s)[0][k] for s in s_shared])
        truth_fine = np.stack([shape_point(sol, s)[0][k] for s in s_fine])
        delta = deflection_scale(sol, k)
        shape_err = float(np.linalg.norm(extrapolated - truth_nodes, axis=1).max())
        shape_err_raw = float(np.linalg.norm(rf["nodes"] - truth_fine, axis=1).max())
        tip_pe = extrapolated[-1]
        tip_tangent_pe = _unit(rf["tip_tangent"] + (rf["tip_tangent"] - rc["tip_tangent"]) / 3.0)
        normal = _unit(np.cross(cfg["port"] - cfg["wrist"], cfg["force"]))
        row = {"name": cfg["name"], "load_FL2_over_EI": cfg["load"], "q_n_per_m": cfg["q"],
               "plane_normal": normal.round(4).tolist(),
               "max_deflection_m": delta,
               "truth_shape_err_rel": shape_err / delta,
               "truth_shape_err_rel_raw_finest": shape_err_raw / delta,
               "truth_tip_err_rel": float(np.linalg.norm(tip_pe - sol.tip[k])) / delta,
               "truth_tip_tangent_err_rad": float(np.linalg.norm(tip_tangent_pe - sol.tip_tangent[k])),
               "pyelastica_steps": [rf["steps"], rc["steps"]],
               "pyelastica_wall_s": [round(rf["wall_s"], 1), round(rc["wall_s"], 1)],
               "pyelastica_steady": rf["steady"] and rc["steady"],
               "truth_pass": shape_err / delta <= TRUTH_TOL}
        ok &= row["truth_pass"] and row["pyelastica_steady"]
        if cfg["q"] == 0:
            model = small_deflection_model(cfg)
            bound = model["bound"]
            row.update(model_theta_max=model["theta_max"], model_lambda_axial=model["lambda_axial"],
                       model_bound_B=bound,
                       model_tip_err_m=float(np.linalg.norm(model["tip"] - tip_pe)),
                       model_tip_bound_m=L_M * bound,
                       model_tangent_err_rad=float(np.linalg.norm(model["tip_tangent"] - tip_tangent_pe)),
                       model_tangent_bound_rad=bound)
            row["model_tip_ratio"] = row["model_tip_err_m"] / row["model_tip_bound_m"]
            row["model_tangent_ratio"] = row["model_tangent_err_rad"] / bound
            row["model_pass"] = row["model_tip_ratio"] <= 1 and row["model_tangent_ratio"] <= 1
            ok &= row["model_pass"]
        rows.append(row)
    args.out.mkdir(parents=True, exist_ok=True)
    summary = {"command": "make validate  (.venv/bin/python tools/validate_3d.py)",
               "pyelastica_elements": [fine, coarse], "radius_m": RADIUS_M, "length_m": L_M,
               "ei_n_m2": EI_N_M2, "truth_tolerance_rel": TRUTH_TOL, "all_pass": bool(ok),
               "bound_calibration_against_truth": calibration,
               "configurations": rows}
    text = json.dumps(summary, indent=1, default=lambda o: o.item())  # numpy scalars
    (args.out / "validate_3d.json").write_text(text + "\n")
    keys = list(dict.fromkeys(key for row in rows for key in row))  # first-seen order
    with open(args.out / "validate_3d.csv", "w", newline="") as handle:
        writer = csv.DictWriter(handle, fieldnames=keys)
        writer.writeheader()
        for row in rows:
            writer.writerow({key: json.dumps(v) if isinstance(v, list) else v for key, v in row.items()})
    _plot(rows, args.out / "validate_3d.png")
    for row in rows:
        model = (f"model tip {row['model_tip_ratio']:.3f} of bound, tangent "
                 f"{row['model_tangent_ratio']:.3f}" if "model_pass" in row else "model n/a (gravity)")
        print(f"{row['name']:18s} truth shape {row['truth_shape_err_rel']:.2e} of max deflection "
              f"(raw n={fine}: {row['truth_shape_err_rel_raw_finest']:.2e}); {model}")
    print(f"bound B vs truth simulator ({calibration['configurations']} random configurations): "
          f"max tip error {calibration['max_tip_err_over_bound']:.3f} of L B, max tangent error "
          f"{calibration['max_tangent_err_over_bound']:.3f} of B")
    print(f"validate_3d: {'PASS' if ok else 'FAIL'}; results in {args.out}")
    return 0 if ok else 1


def _plot(rows, path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    names = [row["name"] for row in rows]
    x = np.arange(len(rows))
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(11, 4))
    ax1.bar(x - 0.2, [row["truth_shape_err_rel"] for row in rows], 0.4, label="extrapolated")
    ax1.bar(x + 0.2, [row["truth_shape_err_rel_raw_finest"] for row in rows], 0.4, label="finest run")
    ax1.axhline(TRUTH_TOL, color="k", ls="--", label="tolerance 1e-3")
    ax1.set_yscale("log")
    ax1.set_title("truth vs PyElastica: shape error / max deflection")
    ax1.set_xticks(x, names, rotation=30, ha="right", fontsize=8)
    ax1.legend(fontsize=8)
    model_rows = [(i, row) for i, row in enumerate(rows) if "model_pass" in row]
    ax2.bar([i - 0.2 for i, _ in model_rows], [r["model_tip_ratio"] for _, r in model_rows], 0.4,
            label="tip position / (L B)")
    ax2.bar([i + 0.2 for i, _ in model_rows], [r["model_tangent_ratio"] for _, r in model_rows], 0.4,
            label="tip tangent / B")
    ax2.axhline(1.0, color="k", ls="--", label="bound")
    ax2.set_title("small-deflection model vs PyElastica, error / bound")
    ax2.set_xticks(x, names, rotation=30, ha="right", fontsize=8)
    ax2.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


if __name__ == "__main__":
    raise SystemExit(main())
