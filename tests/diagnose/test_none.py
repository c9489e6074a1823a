"""flexjac diagnose on sessions with no missing effect (issue 5).

Promises checked: on data with no effect the tool names one with probability at most
alpha = 0.01 (its default, docs/diagnose.md); 64 seeds (random shaft, stiffness, port, force
range and noise; half of them with the noise left out of the sidecar, so that it is
estimated).  Counting namings alone cannot tell alpha 0.01 from 0.05 on 64 sessions (0.6
against 3.2 expected), so the test reads each session's bootstrap p-value (the share of the
null draws whose largest evidence reaches the session's best evidence): calibrated, the
p-values of effect-free sessions are uniform, which is checked at every level through a
binomial bound and the Kolmogorov-Smirnov distance; and each session is named exactly when
the p-value of its decision's evidence (adjusted for the misfit left, issue 11) is below
0.01 (a tool run at alpha 0.05 names the sessions with p in (0.01, 0.05] too).  The noise
the tool estimates is the noise the simulator put in; and the held-out RMS of the paper's
model sits at the reported noise floor, which is well above what the tip sensor alone
would leave.

The sessions are kept small-deflection: the elastica the simulator solves departs
from the paper's linear beam by at most 1 % of the noise floor (RMS, position and
angle, measured per session here), because that departure is itself a
``large_deflection`` the method can find (docs/diagnose.md, "the large_deflection
boundary").
"""

from __future__ import annotations

import json

import numpy as np
import pytest
from scipy.stats import binom

from flexjac.diagnose import diagnose
from tests.support import diagnose_sessions as D

SEEDS = range(64)
ALPHA = 0.01  # the promised false-naming rate (flexjac diagnose's default)
N_SAMPLES = 200
MAX_DEPARTURE = 0.01


@pytest.fixture(scope="module")
def diagnoses(tmp_path_factory):
    """(seed, config, departure, report) for the none sessions."""
    out = []
    for seed in SEEDS:
        cfg = D.random_config(seed, n_samples=N_SAMPLES)
        departure = max(D.departure(cfg))
        if departure > MAX_DEPARTURE:
            cfg = D.scale_load(cfg, (MAX_DEPARTURE / departure) ** 0.5)
            departure = max(D.departure(cfg))
        folder = tmp_path_factory.mktemp(f"none{seed}")
        csv_path, _ = D.write(cfg, folder)
        if seed % 2:  # estimate the noise: drop it from the sidecar
            sidecar = csv_path.with_suffix(".json")
            meta = json.loads(sidecar.read_text())
            del meta["noise"]
            sidecar.write_text(json.dumps(meta))
        out.append((seed, cfg, departure, diagnose(csv_path, progress=None)))
    return out


def test_false_naming_rate_is_at_most_alpha(diagnoses):
    """The count of effect-free sessions naming an effect is within the binomial bound of
    alpha = 0.01 (P(X > bound) < 1 % for X ~ Bin(64, 0.01)); the departures from the linear
    beam stay below 1 % of the floor; only none or large_deflection is ever the first step."""
    assert all(dep <= 1.05 * MAX_DEPARTURE for _, _, dep, _ in diagnoses)
    named = [(seed, rep.named_effects) for seed, _, _, rep in diagnoses if rep.named_effects]
    n = len(diagnoses)
    bound = int(binom.ppf(0.99, n, ALPHA))
    print(f"none sessions naming an effect: {len(named)}/{n} (bound {bound}) {named}")
    assert len(named) <= bound, named
    for _, _, _, rep in diagnoses:
        assert rep.summary["steps"][0]["name"] in ("none", "large_deflection")


def test_each_session_is_named_exactly_when_its_p_value_is_below_alpha(diagnoses):
    """The decision is the promised alpha: named <=> the bootstrap p-value of the decision's
    evidence (adjusted for the misfit left, among the candidates that lower the held-out tip
    error; issue 11) < 0.01 (up to one draw of the 2000, the quantile's interpolation) and
    evidence > 0 (an effect must also improve the held-out likelihood); that p-value is never
    below the bootstrap's own (of the largest own evidence).  At alpha = 0.05 the sessions
    with p in (0.01, 0.05] would be named as well (the margin is printed)."""
    draws = diagnoses[0][3].summary["draws"]
    between = []
    for seed, _, _, rep in diagnoses:
        step = rep.summary["steps"][0]
        p, named = step["decision_p_value"], step["name"] != "none"
        if named:
            assert p <= ALPHA + 1.0 / draws and step["evidence"] > 0, (seed, step)
        else:
            assert p >= ALPHA - 1.0 / draws or step["evidence"] <= 0, (seed, step)
        assert p >= step["p_value"], (seed, step)
        if ALPHA < p <= 0.05 and step["evidence"] > 0:
            between.append(seed)
    print(f"sessions alpha 0.05 would name besides: {len(between)} {between}")


def test_p_values_of_effect_free_sessions_are_uniform(diagnoses):
    """Calibration of the bootstrap itself, at every level a: the number of sessions with
    p <= a is within the two-sided 99.8 % binomial interval of Bin(64, a) for a = 0.05, 0.1,
    0.25, 0.5, 0.75, and the Kolmogorov-Smirnov distance of the p-values from the uniform is
    below its 1 % critical value (1.63 / sqrt(n)).  A null whose spread is off (a threshold
    that really gives 0.05 where it promises 0.01) moves the p-values at every level."""
    p = np.sort([rep.summary["steps"][0]["p_value"] for _, _, _, rep in diagnoses])
    n = len(p)
    for a in (0.05, 0.1, 0.25, 0.5, 0.75):
        k = int(np.sum(p <= a))
        lo, hi = binom.ppf(0.001, n, a), binom.ppf(0.999, n, a)
        assert lo <= k <= hi, (a, k, lo, hi)
    ks = max(np.max(np.arange(1, n + 1) / n - p), np.max(p - np.arange(n) / n))
    print(f"p-values: KS distance {ks:.3f} (1 % critical {1.63 / np.sqrt(n):.3f}); "
          f"share <= 0.05: {np.mean(p <= 0.05):.3f}, <= 0.25: {np.mean(p <= 0.25):.3f}")
    assert ks < 1.63 / np.sqrt(n)


def test_estimated_noise_is_the_simulated_noise(diagnoses):
    """Without the sidecar's noise the ML estimate is reported as estimated and is within
    20 % (position) and 25 % (angle) of the simulator's standard deviations in every session,
    within 10 % and 15 % in 90 % of them (140 training rows: a sampling error of a few %,
    more where the wrist noise through the lever dominates)."""
    err_p, err_a = [], []
    for seed, cfg, _, rep in diagnoses:
        noise = rep.summary["noise"]
        assert noise["estimated"] == bool(seed % 2)
        if seed % 2:
            err_p.append(abs(noise["position_m"] / cfg.position_noise_m - 1))
            err_a.append(abs(noise["angle_rad"] / cfg.angle_noise_rad - 1))
    print(f"noise estimate errors: position max {max(err_p):.3f} 90% {np.quantile(err_p, 0.9):.3f}, "
          f"angle max {max(err_a):.3f} 90% {np.quantile(err_a, 0.9):.3f}")
    assert max(err_p) < 0.20 and max(err_a) < 0.25
    assert np.quantile(err_p, 0.9) < 0.10 and np.quantile(err_a, 0.9) < 0.15


def test_paper_model_rms_sits_at_the_noise_floor(diagnoses):
    """With nothing missing, held-out RMS / floor is 1 within sampling: 0.7-1.45 per session
    (60 held-out rows, and the floor is mostly wrist noise carried through the lever, so few
    effective degrees of freedom: the true model itself reaches 1.36 on one of them), 0.95-1.05
    on average; the floor is at least 1.2x the tip sensor's own noise in position on average."""
    ratios, lever = [], []
    for _, _, _, rep in diagnoses:
        gap, floor = rep.summary["gap"]["before"], rep.summary["noise_floor"]
        noise = rep.summary["noise"]
        r = [gap[k] / floor[k] for k in floor]
        assert 0.7 < min(r) and max(r) < 1.45, r
        ratios.append(r)
        lever.append(floor["tip_position_rms_m"] / (np.sqrt(2) * noise["position_m"]))
    assert 0.95 < np.mean(ratios) < 1.05
    assert np.mean(lever) > 1.2
