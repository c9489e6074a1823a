"""The fleet report of many diagnosed sessions (flexjac.diagnose.fleet): which effects appear
in how many sessions, and each fitted parameter against the session's time or order with its
trend (flexjac.diagnose.trend); the printed table (OUT/fleet.txt), the JSON (OUT/fleet.json)
and the plots (OUT/fleet_effects.png, OUT/fleet_trends.png)."""

from __future__ import annotations

import math
from collections import Counter
from pathlib import Path

import numpy as np

from flexjac._runtime.outputs import save_figure, write_text

from . import fleet_findings
from .candidates import CANDIDATES, UNITS
from .report import SYMBOLS, _pyplot, format_value, jsonable
from .report import write_json as _write_json
from .trend import LEVEL, MIN_SESSIONS, fit_trend

FLEET_FORMAT = "flexjac-fleet/1"


def _parameters(diagnosed: list[dict]) -> list[str]:
    seen = []
    for s in diagnosed:
        seen += [k for k, v in s["fitted_values"].items() if v is not None and k not in seen]
    order = {name: i for i, name in enumerate(CANDIDATES)}
    return sorted(seen, key=lambda k: (order.get(k, len(order)), k))


def _trend_of(name: str, diagnosed: list[dict]) -> dict:
    points = []
    for s in diagnosed:
        value = s["fitted_values"].get(name)
        if value is None or s["x"] is None or not math.isfinite(s["x"]):
            continue
        unc = (s.get("fitted_uncertainty") or {}).get(name)
        points.append({"name": s["name"], "x": s["x"], "value": value, "uncertainty": unc})
    sigma = [p["uncertainty"] for p in points]
    have = bool(points) and all(u is not None for u in sigma)
    trend = fit_trend([p["x"] for p in points], [p["value"] for p in points],
                      np.asarray(sigma, dtype=float) if have else None)
    unit = next((s["units"][name] for s in diagnosed if name in s.get("units", {})), UNITS.get(name, ""))
    return {"unit": unit, "n_sessions": len(points), "points": points,
            "trend": None if trend is None else trend.as_dict(),
            "note": None if trend is not None else
            f"no trend: named in {len(points)} session(s) (a trend needs {MIN_SESSIONS} at "
            "different times)"}


def assemble(sessions: list[dict], axis: dict, meta: dict) -> dict:
    """The fleet report from the sessions' records (fleet.run_session), in input order."""
    diagnosed = [s for s in sessions if s["status"] == "diagnosed"]
    counts = {"sessions": len(sessions), "diagnosed": len(diagnosed),
              "refused": sum(s["status"] == "refused" for s in sessions),
              "failed": sum(s["status"] == "failed" for s in sessions)}
    named = Counter(e for s in diagnosed for e in s["named_effects"])
    names = list(CANDIDATES) + sorted(set(named) - set(CANDIDATES))
    effects = {e: {"sessions": named[e], "share": named[e] / len(diagnosed) if diagnosed else None,
                   "in": [s["name"] for s in diagnosed if e in s["named_effects"]]} for e in names}
    verdicts = Counter(s["verdict"] for s in diagnosed if s.get("verdict"))
    trends = {p: _trend_of(p, diagnosed) for p in _parameters(diagnosed)}
    findings = [f"{s['name']}: verdict unexplained" for s in diagnosed if s.get("verdict") == "unexplained"]
    findings += [f"{s['name']}: noise heavier-tailed than declared" for s in diagnosed
                 if s.get("verdict") == "heavy_tailed"]
    for p, t in trends.items():
        if t["trend"] and t["trend"]["significant"]:
            tr = t["trend"]
            unit = "" if t["unit"] in ("", "-") else f" {t['unit']}"
            findings.append(f"{p} drifts across sessions: slope {tr['slope']:.4g}{unit} per "
                            f"{'day' if axis['unit'] == 'days' else 'session step'}, p = {tr['p_value']:.2g}")
    # sessions unlike the rest: an effect of one session only, a parameter off the others' line
    rare, odd = fleet_findings.rare_effects(diagnosed), fleet_findings.outliers(trends)
    findings += fleet_findings.sentences(rare, odd)
    return jsonable({"format": FLEET_FORMAT, **meta, "axis": axis, "counts": counts,
                     "effects": effects,
                     "nothing_named": [s["name"] for s in diagnosed if not s["named_effects"]],
                     "verdicts": dict(verdicts), "trends": trends, "findings": findings,
                     "rare_effects": rare, "outliers": odd,
                     "sessions": sessions})


def _x_label(axis: dict) -> str:
    return {"recorded_at": f"days since {axis['origin']}", "session_index": "session_index"}.get(
        axis["kind"], "session (input order)")


def _fmt_x(x) -> str:
    return "-" if x is None or not math.isfinite(x) else f"{x:.4g}"


def format_fleet(fleet: dict) -> str:
    """The printed fleet report: counts per effect, one line per session, one per trend."""
    c, axis = fleet["counts"], fleet["axis"]
    n = c["diagnosed"]
    lines = [f"fleet: {c['sessions']} sessions: {n} diagnosed, {c['refused']} refused, "
             f"{c['failed']} failed; order: {axis['note']}", "",
             f"{'effect':<22}{'sessions':>14}"]
    share = (lambda k: f"{k} of {n} ({100 * k / n:.0f} %)") if n else (lambda k: "-")
    for e, v in fleet["effects"].items():
        lines.append(f"{e:<22}{share(v['sessions']):>14}")
    lines.append(f"{'(nothing named)':<22}{share(len(fleet['nothing_named'])):>14}")
    for verdict, k in sorted(fleet["verdicts"].items()):
        lines.append(f"{'verdict ' + verdict:<22}{share(k):>14}")
    x_head = {"recorded_at": "days", "session_index": "index"}.get(axis["kind"], "order")
    lines += ["", f"{'session':<20}{x_head:>8}  {'named effects':<36}fitted values"]
    for s in sorted(fleet["sessions"], key=lambda s: (s["x"] is None or not math.isfinite(s["x"]),
                                                     s["x"] if s["x"] is not None else 0)):
        if s["status"] != "diagnosed":
            lines.append(f"{s['name']:<20}{_fmt_x(s['x']):>8}  {s['status'].upper()}: {s['error']}")
            continue
        values = ", ".join(format_value(k, v) for k, v in s["fitted_values"].items() if v is not None)
        effects = ", ".join(s["named_effects"]) or "none"
        if s.get("verdict"):
            effects += f" ({s['verdict']})"
        lines.append(f"{s['name']:<20}{_fmt_x(s['x']):>8}  {effects:<36}{values or '-'}")
    per = "day" if axis["unit"] == "days" else "step"
    if fleet["trends"]:
        lines += ["", f"trend of each fitted parameter against {_x_label(axis)} (weighted straight "
                  f"line; {LEVEL:.0%} interval):",
                  f"{'parameter':<20}{'sessions':>9}  {'slope per ' + per:>14} {'interval':<26}"
                  f"{'p-value':>9}  drift"]
    for p, t in fleet["trends"].items():
        tr = t["trend"]
        if tr is None:
            lines.append(f"{p:<20}{t['n_sessions']:>9}  {t['note']}")
            continue
        unit = "" if t["unit"] in ("", "-") else f" {t['unit']}"
        ci = f"[{tr['slope_ci'][0]:.4g}, {tr['slope_ci'][1]:.4g}]{unit}"
        lines.append(f"{p:<20}{t['n_sessions']:>9}  {tr['slope']:>14.4g} {ci:<26}{tr['p_value']:>9.2g}  "
                     + ("significant" if tr["significant"] else "not significant")
                     + f" (weights: {tr['weights']})")
    lines += ["", "findings: " + ("; ".join(fleet["findings"]) if fleet["findings"] else "none")]
    return "\n".join(lines)


def plot_effects(fleet: dict, path: Path) -> None:
    """How many sessions named each effect (and how many named nothing)."""
    plt = _pyplot()
    names = list(fleet["effects"]) + ["(nothing named)"]
    k = [v["sessions"] for v in fleet["effects"].values()] + [len(fleet["nothing_named"])]
    fig, ax = plt.subplots(figsize=(7, 0.45 * len(names) + 1.4))
    y = np.arange(len(names))[::-1]
    ax.barh(y, k, color=["tab:blue"] * (len(names) - 1) + ["0.6"])
    for yi, ki in zip(y, k):
        ax.text(ki, yi, f" {ki}", va="center", fontsize=8)
    ax.set_yticks(y, names)
    ax.set_xlim(0, max(1, fleet["counts"]["diagnosed"]) * 1.1)
    ax.set_xlabel(f"sessions naming it (of {fleet['counts']['diagnosed']} diagnosed)")
    ax.xaxis.get_major_locator().set_params(integer=True)
    ax.set_title("Effects across the fleet")
    fig.tight_layout()
    save_figure(fig, path, dpi=100)
    plt.close(fig)


def plot_trends(fleet: dict, path: Path) -> None:
    """One panel per fitted parameter: each session's value against its time or order (error
    bars where the session gives an uncertainty), the trend line and its confidence band."""
    plt = _pyplot()
    trends = fleet["trends"]
    fig, axes = plt.subplots(len(trends), 1, figsize=(7.5, 3.0 * len(trends) + 0.6), squeeze=False)
    for ax, (p, t) in zip(axes[:, 0], trends.items()):
        x = np.array([q["x"] for q in t["points"]], dtype=float)
        y = np.array([q["value"] for q in t["points"]], dtype=float)
        err = [q["uncertainty"] for q in t["points"]]
        yerr = np.array([e if e is not None else np.nan for e in err], dtype=float)
        ax.errorbar(x, y, yerr=None if np.all(np.isnan(yerr)) else yerr, fmt="o", ms=4, capsize=2,
                    color="tab:blue", label="session (fitted value)")
        tr = t["trend"]
        if tr is not None:
            from .trend import Trend

            kw = {k: v for k, v in tr.items() if k != "level"}
            kw["dof"] = math.inf if kw["dof"] is None else kw["dof"]  # JSON null: normal quantiles
            trend = Trend(**kw)
            grid = np.linspace(x.min(), x.max(), 100)
            low, high = trend.band(grid)
            ax.plot(grid, trend.line(grid), color="tab:red", lw=1.5,
                    label=f"trend: slope {tr['slope']:.3g}, p = {tr['p_value']:.2g}")
            ax.fill_between(grid, low, high, color="tab:red", alpha=0.2,
                            label=f"{LEVEL:.0%} band of the trend")
        unit = "" if t["unit"] in ("", "-") else f" ({t['unit']})"
        ax.set_ylabel(f"{SYMBOLS.get(p, p)}{unit}")
        ax.set_title(f"{p}: named in {t['n_sessions']} of {fleet['counts']['diagnosed']} sessions",
                     fontsize=10)
        ax.legend(fontsize=8, loc="best")
    axes[-1, 0].set_xlabel(_x_label(fleet["axis"]))
    fig.tight_layout()
    save_figure(fig, path, dpi=100)
    plt.close(fig)


def write(fleet: dict, out: Path, json_path, plots: bool, progress) -> dict:
    """OUT/fleet.txt and the plots; returns {what: path} of every fleet output (with the
    JSON files the caller writes last, once the runtime is known)."""
    outputs = {"fleet_json": str(out / "fleet.json"), "fleet_txt": str(out / "fleet.txt")}
    if json_path not in (None, "-") and Path(json_path).resolve() != (out / "fleet.json").resolve():
        outputs["json"] = str(json_path)
    write_text(out / "fleet.txt", format_fleet(fleet) + "\n")
    if plots:
        progress(f"plotting the fleet to {out}")
        plot_effects(fleet, out / "fleet_effects.png")
        outputs["effects_plot"] = str(out / "fleet_effects.png")
        if fleet["trends"]:
            plot_trends(fleet, out / "fleet_trends.png")
            outputs["trends_plot"] = str(out / "fleet_trends.png")
    return outputs


def write_json(fleet: dict, path: Path) -> None:
    _write_json(fleet, path)


__all__ = ["FLEET_FORMAT", "assemble", "format_fleet", "plot_effects", "plot_trends", "write"]
