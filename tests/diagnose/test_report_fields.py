"""The report's RMS figures against hand computations: the held-out tip RMS of every model
(flexjac.diagnose.search.rms: position Euclidean over x and y, m; angle, rad) and the wrench
section's residual RMS per component (fx_w, fy_w in N, mz_w in N m, world frame), each the root
of the mean over the held-out ROWS of that one component's square, and its ratio to the noise."""

import numpy as np
import pytest

from flexjac.diagnose import wrench_check as W
from flexjac.diagnose.search import rms


def test_tip_rms_is_over_the_held_out_rows_by_hand():
    """Three held-out rows of a known residual: position RMS sqrt(mean(dx^2 + dy^2)), angle RMS
    sqrt(mean(dth^2)), the other rows ignored (a residual summed over the wrong axis, or over
    all rows, gives other numbers)."""
    residual = np.array([[3e-3, 4e-3, 1e-3], [0.0, 0.0, 0.0], [6e-3, 8e-3, -2e-3],
                         [1.0, 1.0, 1.0], [0.0, 1e-3, 2e-3]])
    out = rms(residual, np.array([0, 2, 4]))
    # by hand: |r|^2 = 25e-6, 100e-6, 1e-6 -> mean 42e-6; angles^2 1e-6, 4e-6, 4e-6 -> mean 3e-6
    assert out["tip_position_rms_m"] == pytest.approx(np.sqrt(42e-6), rel=1e-12)
    assert out["tip_angle_rms_rad"] == pytest.approx(np.sqrt(3e-6), rel=1e-12)


def test_wrench_residual_rms_is_per_component_by_hand():
    """The wrench section's "rms" is per component over the held-out rows (not per row over the
    components): rows 0 and 2 held out, residuals (3, 0, 1e-3) and (4, 6, -3e-3) give
    fx_w sqrt(12.5), fy_w sqrt(18), mz_w sqrt(5e-6); rms_over_noise divides by the stated
    force and moment noise."""
    measured = np.array([[3.0, 0.0, 1e-3], [9.0, 9.0, 9.0], [4.0, 6.0, -3e-3]])
    predicted = np.zeros((3, 3))
    sd = {"force_n": 0.5, "moment_n_m": 1e-3}
    out = W._residual(measured, predicted, np.array([0, 2]), sd)
    assert list(out["rms"]) == list(W.COMPONENTS)
    assert out["rms"]["fx_w"] == pytest.approx(np.sqrt(12.5), rel=1e-12)
    assert out["rms"]["fy_w"] == pytest.approx(np.sqrt(18.0), rel=1e-12)
    assert out["rms"]["mz_w"] == pytest.approx(np.sqrt(5e-6), rel=1e-12)
    assert out["rms_over_noise"]["fx_w"] == pytest.approx(np.sqrt(12.5) / 0.5, rel=1e-12)
    assert out["rms_over_noise"]["fy_w"] == pytest.approx(np.sqrt(18.0) / 0.5, rel=1e-12)
    assert out["rms_over_noise"]["mz_w"] == pytest.approx(np.sqrt(5e-6) / 1e-3, rel=1e-12)


def test_diagnosis_report_fields_against_the_session_and_by_hand(tmp_path):
    """DiagnosisReport of a session the truth simulator made with no effect hidden:
    named_effects [] (the truth), final the paper's model (no effects) and fitted.model that
    same candidate; data the file's columns (load_dataset); train / test the file's split
    column; fitted.residual recorded minus fitted.prediction (tip x, y, angle, wrist angle:
    N x 4, by hand); summary's gap.after the RMS of that residual over the test rows (by hand),
    its length, EI and sample count the sidecar's."""
    from flexjac.dataset import load_dataset
    from flexjac.diagnose import diagnose
    from flexjac_truth.sessions import SessionConfig, simulate_session, write_session

    path = write_session(simulate_session(SessionConfig(n_samples=300, seed=7, effects={"none": None},
                                                        wrench=False)), tmp_path, "none")[0]
    rep = diagnose(path, progress=None, plots=False, draws=100, max_effects=1)
    ds = load_dataset(path)
    assert rep.named_effects == [] == rep.summary["named_effects"]
    assert rep.final.effects == () and rep.fitted.model == rep.final
    for name in ("x_w", "y_w", "theta_w", "x_t", "y_t", "theta_t", "x_p", "y_p", "fx_t", "fy_t"):
        np.testing.assert_array_equal(getattr(rep.data, name), getattr(ds, name), err_msg=name)
    np.testing.assert_array_equal(rep.test, np.flatnonzero(ds.split == "test"))
    np.testing.assert_array_equal(rep.train, np.flatnonzero(ds.split == "train"))
    recorded = np.c_[ds.x_t, ds.y_t, ds.theta_t, ds.theta_w]
    wrapped = (recorded - rep.fitted.prediction + np.pi) % (2 * np.pi) - np.pi
    np.testing.assert_allclose(rep.fitted.residual, wrapped, atol=1e-15)
    r = rep.fitted.residual[rep.test]
    after = rep.summary["gap"]["after"]
    position = np.sqrt(np.mean(r[:, 0] ** 2 + r[:, 1] ** 2))
    assert after["tip_position_rms_m"] == pytest.approx(position, rel=1e-12)
    assert after["tip_angle_rms_rad"] == pytest.approx(np.sqrt(np.mean(r[:, 2] ** 2)), rel=1e-12)
    assert (rep.summary["n_samples"], rep.summary["length_m"], rep.summary["ei_n_m2"]) == \
        (300, ds.length_m, ds.ei_n_m2)
