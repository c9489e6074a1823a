"""What `flexjac diagnose` writes: the printed table, the JSON report, the plots
(model.toml: flexjac.effects.model_file)."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np

from flexjac._runtime.outputs import save_figure, write_text

from .candidates import UNITS, Rows
from .residuals import LABELS, QUANTITIES, VARIABLES, components, explanatory, sigmas
from .wrench_check import format_lines as wrench_lines

SYMBOLS = {"distributed_load": "q", "tip_angle_bias": "beta", "stiffness_scale": "kappa",
           "port_compliance": "k", "tip_sensor_offset": "d", "stream_lag": "tau",
           "wrist_angle_scale": "epsilon", "wrench_scale": "g"}
_SCALE = {"position_normal_m": 1e3, "position_axial_m": 1e3, "angle_rad": 1e3}  # m -> mm, rad -> mrad


def format_value(name: str, value: float | None) -> str:
    """'q = 3.02 N/m', 'beta = 0.00612 rad', ...; '-' for an effect without parameter."""
    if value is None or name not in SYMBOLS:
        return "-"
    unit = "" if UNITS[name] == "-" else f" {UNITS[name]}"
    return f"{SYMBOLS[name]} = {value:.4g}{unit}"


def format_table(report: dict) -> str:
    """The gap-shrink table: one line per model (the paper's, then each named effect added in
    order) and a last line for the step that named nothing (if one ran); the candidates that
    cleared the threshold by their own likelihood but were not named, and why; the verdict.
    The evidence column is the decision's (adjusted for the misfit left, select.py)."""
    head = (f"{'step':<5}{'effect':<19}{'fitted value':<22}{'evidence':>10}{'threshold':>11}"
            f"{'RMS pos mm':>12}{'RMS ang mrad':>14}{'floor pos mm':>14}{'floor ang mrad':>16}")
    lines = [head, "-" * len(head)]
    notes = []
    for i, m in enumerate(report["models"]):
        if i == 0:
            name, value, ev, thr = "(paper model)", "-", "-", "-"
        else:
            name = m["added"]
            value = format_value(name, m["values"][name])
            ev = f"{m['evidence']:.1f}" if m.get("evidence") is not None else "-"
            thr = f"{m['threshold']:.1f}" if m.get("threshold") is not None else "swap"
            if m.get("how", "").startswith("replaced"):
                notes.append(f"{name} {m['how']} (penalized held-out NLL {m['evidence']:.1f} nats lower)")
        lines.append(f"{i:<5}{name:<19}{value:<22}{ev:>10}{thr:>11}"
                     f"{m['tip_position_rms_m'] * 1e3:>12.4f}{m['tip_angle_rms_rad'] * 1e3:>14.4f}"
                     f"{m['noise_floor']['tip_position_rms_m'] * 1e3:>14.4f}"
                     f"{m['noise_floor']['tip_angle_rms_rad'] * 1e3:>16.4f}")
    steps = report["steps"]
    if steps and steps[-1]["name"] == "none":
        last = steps[-1]
        lines.append(f"{len(report['models']):<5}{'none':<19}{'(best: ' + last['best_candidate'] + ')':<22}"
                     f"{last['evidence']:>10.1f}{last['threshold']:>11.1f}")
    noise = report["noise"]
    for step in steps:
        for c in step.get("not_named", []):
            notes.append(f"step {step['step']}: {c['name']} not named (own evidence "
                         f"{c['evidence']:.1f} nats): {c['why']}")
    lines += notes
    sub = report.get("subsample")
    if sub:
        lines.append(f"diagnosed a random subset of {sub['n_used']} of the {sub['n_rows']} rows "
                     f"(seed {sub['seed']}; {sub['rule']}).")
    lines.append(f"named effects: {', '.join(report['named_effects']) or 'none'}.  Noise "
                 f"{'estimated' if noise['estimated'] else 'from the sidecar'}: position "
                 f"{noise['position_m'] * 1e3:.4g} mm, angle {noise['angle_rad'] * 1e3:.4g} mrad; "
                 f"evidence and threshold in nats (alpha = {report['alpha']}, {report['draws']} draws); "
                 "RMS and floor on the held-out rows.")
    lines += wrench_lines(report.get("wrench"))
    if report.get("verdict"):
        from .verdict import sentence

        lines.append(sentence(report["verdict"]))
        tails = report["verdict"].get("noise_tails")
        if tails and (tails["n_outliers"] or tails["heavy_tailed"]):
            from .tails import sentence as tails_sentence

            lines.append(tails_sentence(tails))
    return "\n".join(lines)


def jsonable(x):
    """``x`` with numpy scalars as Python numbers and non-finite floats as None (JSON null)."""
    if isinstance(x, dict):
        return {k: jsonable(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [jsonable(v) for v in x]
    if isinstance(x, (np.floating, float)):
        return None if not math.isfinite(float(x)) else float(x)
    if isinstance(x, (np.integer,)):
        return int(x)
    if isinstance(x, np.bool_):
        return bool(x)
    return x


def write_json(report: dict, path: Path) -> None:
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    write_text(path, json.dumps(jsonable(report), indent=2) + "\n")


def _pyplot():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def plot_residuals(rows: Rows, residual: np.ndarray, test: np.ndarray, path: Path, title: str,
                   C: np.ndarray) -> None:
    """Residual components (rows of panels) against the session variables (columns);
    held-out rows filled, training rows hollow; grey ticks: +-1 sigma of sensor noise per
    sample (from the tip covariance C (N, 3, 3): it grows with the lever about the port)."""
    plt = _pyplot()
    variables, parts = explanatory(rows), components(residual, rows)
    sigma = sigmas(rows, C)
    quantities = [q for q in QUANTITIES if q != "position_abs_m"]
    is_test = np.zeros(len(rows), dtype=bool)
    is_test[test] = True
    fig, axes = plt.subplots(len(quantities), len(VARIABLES), figsize=(15, 8.5), sharey="row",
                             gridspec_kw={"left": 0.07, "right": 0.99, "bottom": 0.07, "top": 0.93,
                                          "wspace": 0.06, "hspace": 0.18})
    for i, q in enumerate(quantities):
        y, band = parts[q] * _SCALE[q], sigma[q] * _SCALE[q]
        for j, v in enumerate(VARIABLES):
            ax = axes[i, j]
            x = variables[v]
            for sign in (-1, 1):
                ax.scatter(x, sign * band, s=6, marker="_", color="0.6", linewidths=0.8,
                           label="+-1 sigma noise" if sign > 0 else None)
            ax.scatter(x[~is_test], y[~is_test], s=9, facecolors="none", edgecolors="tab:blue",
                       linewidths=0.6, label="train")
            ax.scatter(x[is_test], y[is_test], s=9, color="tab:orange", label="held out")
            ax.axhline(0, color="k", lw=0.5)
            if i == len(quantities) - 1:
                ax.set_xlabel(LABELS[v])
            if j == 0:
                ax.set_ylabel(f"residual {LABELS[q]}")
    axes[0, 0].legend(loc="best", fontsize=8)
    fig.suptitle(title)
    save_figure(fig, path, dpi=75)
    plt.close(fig)


def plot_gap(report: dict, path: Path) -> None:
    """Held-out RMS of tip position and angle per model, beside the noise floor."""
    plt = _pyplot()
    models = report["models"]
    labels = ["paper model"] + [f"+ {m['added']}" for m in models[1:]]
    x = np.arange(len(models))
    fig, axes = plt.subplots(1, 2, figsize=(4 + 2.2 * len(models), 4.2))
    for ax, key, scale, unit in ((axes[0], "tip_position_rms_m", 1e3, "mm"),
                                 (axes[1], "tip_angle_rms_rad", 1e3, "mrad")):
        rms = [m[key] * scale for m in models]
        floor = [m["noise_floor"][key] * scale for m in models]
        ax.bar(x, rms, width=0.6, color="tab:blue", label="held-out RMS")
        ax.scatter(x, floor, marker="_", s=900, color="tab:red", linewidths=2.5, zorder=3,
                   label="noise floor")
        ax.axhline(report["tip_sensor_only"][key] * scale, color="tab:gray", ls=":", lw=1.2,
                   label="tip sensor alone")
        for xi, r in zip(x, rms):
            ax.text(xi, r, f"{r:.3g}", ha="center", va="bottom", fontsize=8)
        ax.set_xticks(x, labels, rotation=15)
        ax.set_ylabel(f"tip {'position' if 'position' in key else 'angle'} RMS ({unit})")
        ax.legend(fontsize=8)
    fig.suptitle("Gap shrink: held-out residual after each named effect")
    fig.subplots_adjust(left=0.1, right=0.98, bottom=0.2, top=0.88, wspace=0.3)
    save_figure(fig, path, dpi=100)
    plt.close(fig)
