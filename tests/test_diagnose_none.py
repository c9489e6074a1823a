"""flexjac diagnose on sessions with no missing effect (issue 5).

Promises checked: data with no effect gives ``none`` in at least 95 % of 40 seeds
(random shaft, stiffness, port, force range and noise; half of them with the noise
left out of the sidecar, so that it is estimated), which is the empirical check of
the bootstrap threshold's calibration; the noise the tool estimates is the noise the
simulator put in; and the held-out RMS of the paper's model sits at the reported
noise floor, which is well above what the tip sensor alone would leave.

The sessions are kept small-deflection: the elastica the simulator solves departs
from the paper's linear beam by at most 1 % of the noise floor (RMS, position and
angle, measured per session here), because that departure is itself a
``large_deflection`` the method can find (docs/diagnose.md, "the large_deflection
boundary").
"""

from __future__ import annotations

import json

import diagnose_sessions as D
import numpy as np
import pytest

from flexjac.diagnose import diagnose

SEEDS = range(40)
N_SAMPLES = 200
MAX_DEPARTURE = 0.01


@pytest.fixture(scope="module")
def diagnoses(tmp_path_factory):
    """(seed, config, departure, report) for the 40 none sessions."""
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


def test_no_effect_gives_none_in_95_percent_of_40_seeds(diagnoses):
    """>= 38 of 40 effect-free sessions name nothing; the rate is printed (docs/diagnose.md)."""
    assert all(dep <= 1.05 * MAX_DEPARTURE for _, _, dep, _ in diagnoses)
    named = [(seed, rep.named_effects) for seed, _, _, rep in diagnoses if rep.named_effects]
    print(f"none sessions naming an effect: {len(named)}/{len(diagnoses)} {named}")
    assert len(named) <= 2, named
    for _, _, _, rep in diagnoses:
        assert rep.summary["steps"][0]["name"] in ("none", "large_deflection")
        assert rep.summary["threshold"][0] >= 0.0


def test_estimated_noise_is_the_simulated_noise(diagnoses):
    """Without the sidecar's noise the ML estimate is within 10 % (position) and 15 % (angle)
    of the simulator's standard deviations, and is reported as estimated."""
    for seed, cfg, _, rep in diagnoses:
        noise = rep.summary["noise"]
        assert noise["estimated"] == bool(seed % 2)
        if seed % 2:
            assert noise["position_m"] == pytest.approx(cfg.position_noise_m, rel=0.10)
            assert noise["angle_rad"] == pytest.approx(cfg.angle_noise_rad, rel=0.15)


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
