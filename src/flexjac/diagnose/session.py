"""`flexjac diagnose`: where the paper's model and a tracker log disagree, and why.

Workflow (method and calibration in docs/diagnose.md):

1. load and validate the dataset (shared/spec/dataset.md; flexjac.dataset);
2. fit the paper's model (it predicts the recorded tip pose from the wrist,
   the port, the tip force, L and EI) and split train / held out (the file's
   ``split`` column, else a reproducible random 30 % held out);
3. residuals against insertion depth, force, shaft angle and time
   (:mod:`.residuals`);
4. for every effect of the contract not yet in the model: fit its parameter
   (jointly with those already in, on the training rows, :mod:`.fit`), score
   its held-out evidence (:mod:`.select`), and name the best one only if it
   lowers the held-out tip error under the step's common noise model and its
   evidence, counted against the misfit it leaves, clears a threshold
   calibrated by a parametric bootstrap under the current model; after each
   further effect, check that no earlier one is better replaced
   (:mod:`.search`); repeat while one is named (at most ``max_effects``, by
   default the whole catalogue);
5. the verdict (:mod:`.verdict`): a calibrated goodness-of-fit test of the
   final model's held-out residuals against the propagated noise: ``explained``
   or ``unexplained`` (the CLI then exits 1);
6. write DIR/model.toml (for ``make regenerate MODEL=DIR/model.toml`` and
   :func:`flexjac.load_model`);
7. the held-out RMS of tip position and angle of every model beside the noise
   floor (:mod:`.noise`), printed and plotted (:mod:`.report`).
"""

from __future__ import annotations

import math
import sys
import time
from collections.abc import Callable
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

from flexjac._runtime.outputs import OutputError, check_outputs
from flexjac.dataset import Dataset, load_dataset
from flexjac.diagnose import report as R
from flexjac.diagnose import tails as T
from flexjac.diagnose import verdict as V
from flexjac.diagnose import wrench_check as W
from flexjac.diagnose.candidates import CANDIDATES, Candidate, Evaluator, Rows
from flexjac.diagnose.fit import Fitted, evaluate
from flexjac.diagnose.noise import Noise, estimate_noise, noise_floor
from flexjac.diagnose.residuals import correlations
from flexjac.diagnose.sanity import MAX_DRAWS, MAX_ROWS, check_geometry, check_paper_fit
from flexjac.diagnose.search import fit_path, forward_step, model_tip_covariance, rms, swap_pass
from flexjac.diagnose.select import DEFAULT_ALPHA, DEFAULT_DRAWS, calibrated_threshold
from flexjac.diagnose.verdict import held_out_chi2, null_chi2
from flexjac.effects.model_file import write_model_toml

#: no cap: the search goes on while a candidate clears the threshold (bounded by the catalogue)
DEFAULT_MAX_EFFECTS = None
TEST_FRACTION = 0.3
MIN_TRAIN, MIN_TEST = 10, 5

__all__ = ["DiagnosisReport", "diagnose", "output_paths", "run_demo_diagnosis"]


def _stderr(message: str) -> None:
    print(f"diagnose: {message}", file=sys.stderr, flush=True)


@dataclass
class DiagnosisReport:
    """The outcome of :func:`diagnose`.

    named_effects: the contract's names, in the order named ([] means none).
    final: the model with them, fitted; fitted: its prediction and residual (all rows).
    data: the :class:`~flexjac.dataset.Dataset`; train / test: row indices.
    summary: the JSON report as a dict (keys in docs/diagnose.md).
    """

    named_effects: list[str]
    final: Candidate
    fitted: Fitted
    data: Dataset
    train: np.ndarray
    test: np.ndarray
    summary: dict

    def table(self) -> str:
        """The printed gap-shrink table (flexjac.diagnose.report.format_table)."""
        return R.format_table(self.summary)


def _split(ds: Dataset, seed: int) -> tuple[np.ndarray, np.ndarray, dict]:
    train, test = ds.split_indices(seed=seed, test_fraction=TEST_FRACTION)
    source = "file's split column"
    if ds.split is not None and (len(train) < MIN_TRAIN or len(test) < MIN_TEST):
        source = (f"own random split (the file's split column has only {len(train)} train and "
                  f"{len(test)} test rows)")
        train, test = replace(ds, split=None).split_indices(seed=seed, test_fraction=TEST_FRACTION)
    elif ds.split is None:
        source = f"own random split (seed {seed}, {TEST_FRACTION:.0%} held out)"
    if len(train) < MIN_TRAIN or len(test) < MIN_TEST:
        raise ValueError(f"{ds.path}: {ds.n_samples} samples are too few to diagnose (need at least "
                         f"{MIN_TRAIN} for training and {MIN_TEST} held out)")
    return train, test, {"source": source, "n_train": int(len(train)), "n_test": int(len(test)),
                         "seed": seed}


def _sidecar_noise(ds: Dataset) -> Noise | None:
    n = ds.noise or {}
    sp, sa = n.get("position_m"), n.get("angle_rad")
    if sp and sa:  # both given and > 0
        return Noise(float(sp), float(sa), False)
    return None


def _floor(ev: Evaluator, fitted: Fitted, noise: Noise, idx: np.ndarray) -> dict:
    pos, ang = noise_floor(model_tip_covariance(ev, fitted.model, noise, fitted.prediction)[idx])
    return {"tip_position_rms_m": pos, "tip_angle_rms_rad": ang}


def _noise(given: Noise | None, ev: Evaluator, fitted: Fitted, train: np.ndarray) -> Noise:
    """The sidecar's noise, else its ML estimate from ``fitted``'s training residuals."""
    if given is not None:
        return given
    S, s = ev.sensitivity(fitted.model, base=fitted.prediction)
    return estimate_noise(fitted.residual[train], S[train], None if s is None else s[train])


def output_paths(out_dir: str | Path | None, json_path: str | Path | None,
                 plots: bool = True) -> list[Path]:
    """Every file :func:`diagnose` writes with these options."""
    paths = []
    if out_dir is not None:
        out = Path(out_dir)
        paths.append(out / "model.toml")
        if plots:
            paths += [out / "residuals_before.png", out / "residuals_after.png", out / "gap.png"]
    if json_path is not None:
        paths.append(Path(json_path))
    return paths


def _subsample(ds: Dataset, seed: int, progress) -> tuple[Dataset, dict | None]:
    """At most MAX_ROWS uniformly random rows, in their order (sanity.py: why it is sound)."""
    n = ds.n_samples
    if n <= MAX_ROWS:
        return ds, None
    keep = np.sort(np.random.default_rng(seed).choice(n, MAX_ROWS, replace=False))
    progress(f"{n} samples: diagnosing a random subset of {MAX_ROWS} (seed {seed}; bounded cost, "
             "same false-naming rate; docs/diagnose.md)")
    return ds.subset(keep), {"n_rows": n, "n_used": MAX_ROWS, "seed": seed,
                             "rule": f"uniform random subset of {MAX_ROWS} rows when N > {MAX_ROWS}: "
                             "the threshold is calibrated on the same rows (false-naming rate "
                             "alpha kept); effects below ~0.15 sigma of the noise per row may go unnamed"}


def _decide(scores: list[dict], null: np.ndarray, threshold: float, noise: Noise,
            number: int) -> tuple[dict, dict]:
    """The step's decision (select.py): among the candidates that lower the held-out tip
    error under the common weight, the one of largest adjusted evidence is named if that
    clears the threshold.  Returns (the step's report, that candidate)."""
    eligible = [c for c in scores if c["lowers_tip_error"]] or scores
    best = max(eligible, key=lambda c: c["adjusted_evidence"])
    named = best["lowers_tip_error"] and best["adjusted_evidence"] > threshold
    not_named = []
    for c in scores:  # clears the threshold by its own likelihood, yet excluded by a rule
        if c["evidence"] > threshold and (not c["lowers_tip_error"]
                                          or c["adjusted_evidence"] <= threshold):
            why = ("does not lower the held-out tip error under the common noise model: its "
                   "likelihood gain comes from its covariance" if not c["lowers_tip_error"] else
                   f"its gain counted against the misfit it leaves (x{c['misfit_factor']:.3g}) "
                   "does not clear the threshold")
            not_named.append({"name": c["name"], "evidence": c["evidence"],
                              "adjusted_evidence": c["adjusted_evidence"], "why": why})
    top = null.max(axis=1)
    step = {"step": number, "name": best["name"] if named else "none",
            "value": best["value"] if named else None, "unit": best["unit"] if named else None,
            "evidence": best["adjusted_evidence"], "own_evidence": best["evidence"],
            "misfit_factor": best["misfit_factor"], "tip_error_gain": best["tip_error_gain"],
            "threshold": threshold, "best_candidate": best["name"], "noise": noise.as_dict(),
            "null_false_naming_rate": float(np.mean(top > threshold)),
            # the bootstrap p-value of the largest own evidence: the share of null draws whose
            # largest evidence reaches it (uniform on data without a missing effect), and that
            # of the decision's adjusted evidence (>= it; 1 when no candidate lowers the tip
            # error: named <=> decision_p_value < alpha)
            "p_value": float(np.mean(top >= max(c["evidence"] for c in scores))),
            "decision_p_value": (float(np.mean(top >= best["adjusted_evidence"]))
                                 if best["lowers_tip_error"] else 1.0),
            "not_named": not_named,
            "candidates": [{k: v for k, v in c.items() if k != "_fitted"} for c in scores],
            "swap": None}
    return step, best


def diagnose(csv_path: str | Path, *, length: float | None = None, ei: float | None = None,
             out_dir: str | Path | None = None, json_path: str | Path | None = None,
             max_effects: int | None = DEFAULT_MAX_EFFECTS, alpha: float = DEFAULT_ALPHA,
             draws: int = DEFAULT_DRAWS, seed: int = 0, plots: bool = True,
             progress: Callable[[str], None] | None = _stderr,
             force: bool = False) -> DiagnosisReport:
    """Diagnose the dataset ``csv_path`` (NAME.csv with its sidecar NAME.json).

    length [m], ei [N m^2] override the sidecar.  out_dir: where model.toml and the
    plots go (None: nothing written); json_path: the JSON report.  max_effects K: how
    many effects to name at most (None: no cap but the catalogue); alpha: false-naming
    rate the threshold is calibrated to per step, and the verdict's level; draws:
    bootstrap draws; seed: of the split (if the file has none) and of the bootstrap.
    Raises flexjac.dataset.DatasetError (a ValueError) for a bad
    dataset, NotDiagnosable (a ValueError) for one that contradicts the model or its
    sidecar (criteria in flexjac.diagnose.sanity), OutputError (a ValueError) before any
    work if an output is an input file (always) or exists (unless ``force``); the input
    files are only read.  More than MAX_ROWS rows: a random subset is diagnosed (the
    report's "subsample" says so).
    """
    t0 = time.perf_counter()
    progress = progress or (lambda message: None)
    if (max_effects is not None and max_effects < 0) or not 0 < alpha < 1 or not 100 <= draws <= MAX_DRAWS:
        raise ValueError(f"need --max-effects >= 0, 0 < --alpha < 1 and 100 <= --draws <= "
                         f"{MAX_DRAWS}; got {max_effects}, {alpha}, {draws}")
    if seed < 0:
        raise ValueError(f"--seed must be >= 0, got {seed}")
    csv_path = Path(csv_path)
    if out_dir is not None and Path(out_dir).exists() and not Path(out_dir).is_dir():
        raise OutputError(f"{out_dir}: --out exists and is not a folder")
    check_outputs(output_paths(out_dir, json_path, plots),
                  [csv_path, csv_path.with_suffix(".json")], force=force)
    progress(f"loading {csv_path}")
    ds = load_dataset(csv_path, length=length, ei=ei)
    check_geometry(csv_path, Rows.from_dataset(ds))
    ds, subsample = _subsample(ds, seed, progress)
    rows = Rows.from_dataset(ds)
    train, test, split = _split(ds, seed)
    progress(f"{ds.n_samples} samples ({split['n_train']} train, {split['n_test']} held out; "
             f"{split['source']}); L = {rows.length} m, EI = {rows.ei} N m^2")
    ev = Evaluator(rows)
    given = _sidecar_noise(ds)
    rng = np.random.default_rng(seed)
    paper = current = evaluate(ev, Candidate())
    check_paper_fit(csv_path, rows.length, paper.valid, rms(paper.residual, test),
                    _floor(ev, paper, _noise(given, ev, paper, train), test), given is not None)
    steps, origin, known = [], {}, {}
    last_null = None  # (model, null chi-square of it) of the last step's bootstrap
    limit = len(CANDIDATES) if max_effects is None else min(max_effects, len(CANDIDATES))
    while len(current.model.effects) < limit:
        label = f"step {len(steps) + 1}"
        noise = _noise(given, ev, current, train)
        scores, null, chi2_null = forward_step(ev, current, noise, train, test, draws, rng, progress,
                                               label, alpha)
        last_null = (current, noise, chi2_null)
        threshold = calibrated_threshold(null, alpha)
        step, best = _decide(scores, null, threshold, noise, len(steps) + 1)
        steps.append(step)
        named = step["name"] != "none"
        progress(f"{label}: best {step['best_candidate']} evidence {step['evidence']:.1f} vs "
                 f"threshold {threshold:.1f} nats: " + (f"named {best['name']}" if named else "none")
                 + "".join(f"; {c['name']} not named ({c['why']})" for c in step["not_named"]))
        if not named:
            break
        origin[best["name"]] = {"evidence": step["evidence"], "threshold": threshold,
                                "how": f"named at step {step['step']}"}
        known[best["_fitted"].model.effects] = best["_fitted"]
        current, swap = swap_pass(ev, best["_fitted"], noise, train, test, progress, label)
        known[current.model.effects] = current
        if swap is not None:
            step["swap"] = swap
            origin[swap["by"]] = {"evidence": swap["gain_nats"], "threshold": None,
                                  "how": f"replaced {swap['replaced']} at step {step['step']}"}
    noise = _noise(given, ev, current, train)
    if last_null is not None and last_null[0] is current and last_null[1] == noise:
        chi2_null = last_null[2]
    else:  # the loop ended on a model no step bootstrapped (a limit or a swap): its own draws
        progress(f"verdict: bootstrap of the final model ({draws} null draws)")
        chi2_null = null_chi2(ev, current, noise, train, test, draws, rng)
    cov = model_tip_covariance(ev, current.model, noise, current.prediction)
    verdict = V.judge(held_out_chi2(ev, current, noise, test), chi2_null, len(test), alpha,
                      rms(current.residual, test), _floor(ev, current, noise, test),
                      correlations(current.residual, rows, cov)["follows"], noise.estimated)
    verdict["partial"], verdict["share_of_excess"] = None, None
    if verdict["verdict"] == "unexplained" and current.model.effects:
        share = V.share_of_excess(ev, paper, current, noise, test)
        left = verdict["excess_left"]
        verdict["share_of_excess"] = share
        if share < V.MIN_SHARE or left > V.MAX_LEFT:  # stand-ins: reported, not named
            verdict["partial"] = {"effects": list(current.model.effects),
                                  "values": current.model.describe(rows.load_scale, rows.length,
                                                                   rows.sample_interval),
                                  "share_of_excess": share, "excess_left": left,
                                  **rms(current.residual, test)}
            progress(f"verdict: {', '.join(current.model.effects)} remove {share:.0%} of the "
                     f"paper model's excess over the noise and leave {left:.0%} of the noise "
                     f"variance as excess (named only with >= {V.MIN_SHARE:.0%} removed and <= "
                     f"{V.MAX_LEFT:.0%} left): not named")
            current, origin = paper, {}
            noise = _noise(given, ev, current, train)
    # the robust likelihood: a few rows far out with the bulk as declared is noise, not physics
    cov_t = model_tip_covariance(ev, current.model, noise, current.prediction)
    verdict["noise_tails"] = T.analyse(current.residual[:, :3], cov_t, test, alpha,
                                       correlations(current.residual, rows, cov_t)["follows"])
    if verdict["verdict"] == "unexplained" and verdict["noise_tails"]["heavy_tailed"]:
        verdict["verdict"] = "heavy_tailed"
    progress(V.sentence(verdict))
    path = fit_path(ev, current, noise, train, known) if current.model.effects else [paper]
    named_effects = list(current.model.effects)
    tip_cov = {id(f): model_tip_covariance(ev, f.model, noise, f.prediction) for f in (paper, current)}
    models = []
    for k, fitted in enumerate(path):
        added = fitted.model.effects[-1] if k else None
        models.append({"effects": list(fitted.model.effects), "added": added,
                       **rms(fitted.residual, test), "noise_floor": _floor(ev, fitted, noise, test),
                       "values": fitted.model.describe(rows.load_scale, rows.length, rows.sample_interval),
                       **(origin.get(added, {}) if added else {})})
    corr_after = correlations(current.residual, rows, tip_cov[id(current)])
    summary = {
        "dataset": str(ds.path), "n_samples": ds.n_samples, "length_m": rows.length, "ei_n_m2": rows.ei,
        "named_effects": named_effects, "verdict": verdict,
        "fitted_values": current.model.describe(rows.load_scale, rows.length, rows.sample_interval),
        "steps": steps, "threshold": [s["threshold"] for s in steps], "alpha": alpha, "draws": draws,
        "max_effects": max_effects,
        "gap": {"before": rms(paper.residual, test), "after": rms(current.residual, test)},
        "noise_floor": models[-1]["noise_floor"], "models": models,
        "tip_sensor_only": {"tip_position_rms_m": math.sqrt(2.0) * noise.position_m,
                            "tip_angle_rms_rad": noise.angle_rad},
        "noise": {**noise.as_dict(), "source": "sidecar" if given else "estimated (maximum likelihood, "
                  "training residuals of the final model)"},
        "split": split, "subsample": subsample,
        "residual_correlations": {"before": correlations(paper.residual, rows, tip_cov[id(paper)]),
                                  "after": corr_after},
        "invalid_rows": {"before": int((~paper.valid).sum()), "after": int((~current.valid).sum())},
        "outputs": {},
    }
    wrench = W.wrench_section(ds, rows, test, summary)  # only with fx_w, fy_w, mz_w
    if wrench is not None:
        summary["wrench"] = wrench
        W.name_wrench_scale(summary)  # the sensor effect of the wrench's own verdict
    if out_dir is not None:
        out = Path(out_dir)
        out.mkdir(parents=True, exist_ok=True)
        write_model_toml(out / "model.toml", csv_path.stem, rows.length, rows.ei,
                         summary["fitted_values"], csv_path, overwrite=force)
        summary["outputs"]["model_toml"] = str(out / "model.toml")
        if plots:
            progress(f"plotting to {out}")
            for tag, fitted in (("before", paper), ("after", current)):
                path_png = out / f"residuals_{tag}.png"
                title = ("paper model" if tag == "before" else
                         "with " + (", ".join(named_effects) or "no effect named"))
                R.plot_residuals(rows, fitted.residual, test, path_png, f"Residuals {tag}: {title}",
                                 tip_cov[id(fitted)])
                summary["outputs"][f"residuals_{tag}"] = str(path_png)
            R.plot_gap(summary, out / "gap.png")
            summary["outputs"]["gap_plot"] = str(out / "gap.png")
    summary["runtime_s"] = time.perf_counter() - t0
    summary["model_evaluations"] = ev.evaluations
    if json_path is not None:
        summary["outputs"]["json"] = str(json_path)
        R.write_json(summary, Path(json_path))
    return DiagnosisReport(named_effects, current.model, current, ds, train, test, summary)


def run_demo_diagnosis(data_dir: Path, out_dir: Path) -> dict:
    """`make demo`, part 3: diagnose data_dir/session.csv into out_dir; print the table."""
    out_dir = Path(out_dir)
    # the demo's own output folder: a second `make demo` replaces what the first wrote
    rep = diagnose(Path(data_dir) / "session.csv", out_dir=out_dir, json_path=out_dir / "report.json",
                   force=True)
    print(rep.table())
    print(f"outputs in {out_dir}/ (model.toml, report.json, residuals_before.png, residuals_after.png,"
          " gap.png)")
    return rep.summary
