"""Refusals that the coverage report (docs/testing.md) found run by no test.

Each is a user-visible answer: bad input is refused with a ValueError (or the feature's
error) that names the argument and what is wrong, never a traceback from deep inside nor a
silent number.  One table: (id, call, error type, text the message must hold).
"""

from __future__ import annotations

import json

import numpy as np
import pytest

import flexjac
from flexjac._runtime.errors import FlexionError
from flexjac._runtime.outputs import OutputError
from flexjac.diagnose import fleet
from flexjac.diagnose.trend import fit_trend

L = 0.355
WRIST = [0.0, 0.0, -0.0014553832206058038]  # planar.forward: port 0.2 m out, F_p/EI = 0.5
TIP = [0.3549991, 0.00080083, 0.00629458]

REFUSALS = [
    ("forward: both loads", lambda: flexjac.forward([0, 0], [0.2, 0], L, port_force_over_ei=0.5,
                                                    tip_force_over_ei=0.5),
     ValueError, "exactly one of port_force_over_ei and tip_force_over_ei"),
    ("forward: neither load", lambda: flexjac.forward([0, 0], [0.2, 0], L),
     ValueError, "exactly one of port_force_over_ei and tip_force_over_ei"),
    ("forward: rows that do not broadcast",
     lambda: flexjac.forward(np.zeros((3, 2)), np.tile([0.2, 0], (2, 1)), L, port_force_over_ei=0.5),
     ValueError, "port_position has 2 rows, expected 3 or 1"),
    ("lever_jacobian: port at the wrist", lambda: flexjac.lever_jacobian([0.1, 0.2], [0.1, 0.2], L),
     ValueError, "port coincides with the wrist at row 0"),
    ("motion_error: counts that do not broadcast",
     lambda: flexjac.motion_error(np.tile(np.eye(2), (3, 1, 1)), np.tile(np.eye(2), (2, 1, 1))),
     ValueError, "j_true has 3 matrices and j_est 2"),
    ("flexion_jacobian: port_hint rows",
     lambda: flexjac.flexion_jacobian(np.tile(WRIST, (3, 1)), np.tile(TIP, (3, 1)), L,
                                      port_hint=np.tile([0.2, 0.0], (2, 1))),
     ValueError, "port_hint has 2 rows but the poses have 3"),
    ("controller_step: robot_jacobian shape",
     lambda: flexjac.controller_step(WRIST, TIP, [0.36, 0.0], L, robot_jacobian=np.eye(3)),
     ValueError, "robot_jacobian: expected"),
    ("controller_step: singular robot_jacobian",
     lambda: flexjac.controller_step(WRIST, TIP, [0.36, 0.0], L, robot_jacobian=np.zeros((2, 2))),
     FlexionError, "J_i J_r is singular"),
    ("forward_3d: held", lambda: flexjac.forward_3d([0, 0, 0], [0.2, 0, 0], [0, 1, 0], 0.5, L, held="x"),
     ValueError, "held must be 'port' or 'tip'"),
    ("forward_3d: load along the wrist-port line",
     lambda: flexjac.forward_3d([0, 0, 0], [0.2, 0, 0], [1, 0, 0], 0.5, L),
     ValueError, "row 0: load_direction is zero or along the wrist-port line"),
    ("lever_jacobian_3d: port at the wrist",
     lambda: flexjac.lever_jacobian_3d([0.1, 0, 0], [0.1, 0, 0], L),
     ValueError, "port_position coincides with wrist_position"),
    ("fleet: a missing input", lambda: fleet.find_sessions(["/nonexistent/flexjac/session.csv"]),
     ValueError, "no such file or folder"),
]


@pytest.mark.parametrize("name,call,error,text", REFUSALS, ids=[r[0] for r in REFUSALS])
def test_refused_with_a_message_naming_what_is_wrong(name, call, error, text):
    with pytest.raises(error) as err:
        call()
    assert text in str(err.value)


def test_a_fleet_out_that_is_a_file_is_refused_before_any_work(tmp_path):
    """--out names a file: refused (OutputError) before any session is read or written."""
    out = tmp_path / "out"
    out.write_text("x")
    with pytest.raises(OutputError, match="--out exists and is not a folder"):
        fleet.diagnose_fleet([tmp_path / "missing.csv"], out_dir=out, jobs=1, plots=False)
    assert out.read_text() == "x"


def test_a_sessions_index_must_be_a_finite_number_and_an_unreadable_sidecar_is_no_time(tmp_path):
    """session_index NaN, true or text refuses that session only, naming the sidecar and the
    key; an integer index is read as a float; a sidecar that is not JSON gives no time here
    (the loader refuses it later with its own message)."""
    paths = []
    for name, side in (("a", '{"session_index": NaN}'), ("b", '{"session_index": true}'),
                       ("c", '{"session_index": "3"}'), ("d", json.dumps({"session_index": 4})),
                       ("e", "not json")):
        p = tmp_path / f"{name}.csv"
        p.write_text("x\n")
        p.with_suffix(".json").write_text(side)
        paths.append(p)
    times, indices, bad = fleet.read_times(paths)
    assert sorted(bad) == [0, 1, 2]
    assert all("key 'session_index' must be a finite number" in bad[i] and f"{'abc'[i]}.json" in bad[i]
               for i in range(3))
    assert indices[3] == 4.0 and isinstance(indices[3], float)
    assert times[4] is None and indices[4] is None and 4 not in bad


def test_sessions_exactly_on_a_line_are_a_drift_if_it_slopes():
    """No scatter left (se = 0): a sloping line is a significant drift (p = 0), a flat one
    is not (p = 1)."""
    x = np.arange(5.0)
    tr = fit_trend(x, 2.0 + 0.5 * x)
    assert tr.slope == pytest.approx(0.5) and tr.p_value == 0.0 and tr.significant
    flat = fit_trend(x, np.full(5, 2.0))
    assert flat.slope == 0.0 and flat.p_value == 1.0 and not flat.significant


# ------------------------------------------------------------------- a model artifact's manifest


@pytest.fixture
def paper_copy(tmp_path):
    """A copy of the shipped paper artifact, whose manifest a test may edit."""
    import shutil

    from flexjac._runtime import artifact

    folder = tmp_path / "paper"
    shutil.copytree(artifact.shipped("paper"), folder)
    return folder


def _edit(folder, change):
    path = folder / "manifest.json"
    manifest = json.loads(path.read_text())
    change(manifest)
    path.write_text(json.dumps(manifest))


ARTIFACT_REFUSALS = [
    ("format", lambda m: m.update(format=-1), "manifest format -1, this flexjac reads format"),
    ("no functions", lambda m: m.pop("functions"), "manifest has no 'functions': regenerate"),
    ("files not a map", lambda m: m.update(files=[]), "'files' must map paths to sha256"),
    ("decide not hashed", lambda m: m["files"].pop(m["decide"]), "is not one of the files it hashes"),
    ("empty file name", lambda m: (m["files"].update({"": "0" * 64}), m.update(decide="")),
     "must be a file name inside the folder"),
]


@pytest.mark.parametrize("change,text", [r[1:] for r in ARTIFACT_REFUSALS],
                         ids=[r[0] for r in ARTIFACT_REFUSALS])
def test_a_broken_manifest_is_refused_naming_the_file(paper_copy, change, text):
    """A manifest this flexjac cannot trust is refused (ArtifactError naming manifest.json)
    before any of its files is used; the untouched copy loads."""
    from flexjac._runtime import artifact
    from flexjac._runtime.errors import ArtifactError

    assert artifact.load(paper_copy).decide.FLEXION == 0
    _edit(paper_copy, change)
    with pytest.raises(ArtifactError) as err:
        artifact.load(paper_copy)
    assert text in str(err.value) and "manifest.json" in str(err.value)


def test_a_folder_without_a_manifest_is_not_an_artifact(tmp_path):
    from flexjac._runtime import artifact
    from flexjac._runtime.errors import ArtifactError

    with pytest.raises(ArtifactError, match="manifest.json not found: not a flexjac model artifact"):
        artifact.load(tmp_path)


# ------------------------------------------------------------------------ dataset files


def _three_d(tmp_path, body: str, side='{"length_m": 0.355, "ei_n_m2": 1.15}', name="d"):
    head = ("x_w,y_w,z_w,qx_w,qy_w,qz_w,qw_w,x_t,y_t,z_t,qx_t,qy_t,qz_t,qw_t,x_p,y_p,z_p,"
            "fx_t,fy_t,fz_t")
    path = tmp_path / f"{name}.csv"
    path.write_text(head + "\n" + body)
    path.with_suffix(".json").write_bytes(side.encode() if isinstance(side, str) else side)
    return path


ROW3D = "0,0,0,0,0,0,1,0.35,0.01,0,0,0,0,1,0.2,0,0,0,0,0\n"


def test_dataset_readers_refuse_naming_the_file_the_row_and_the_key(tmp_path):
    """The 3-D reader: only a header, a row with too few cells, the wrist and tip at one
    point; the sidecar (both readers): noise not an object, not UTF-8; a symbolic link to a
    missing file.  Each a DatasetError naming the file and what is wrong."""
    from flexjac.dataset import DatasetError, load_dataset
    from flexjac.dataset.threed import load_dataset_3d

    cases = [
        (_three_d(tmp_path, "", name="a"), "no data rows (only the header, row 1)"),
        (_three_d(tmp_path, ROW3D + "0,0,0\n", name="b"), "row 3: the row has 3 cells, the header 20"),
        (_three_d(tmp_path, ROW3D.replace("0.35,0.01,0", "0,0,0"), name="c"), "wrist and tip coincide"),
        (_three_d(tmp_path, ROW3D, side='{"length_m": 0.355, "ei_n_m2": 1.15, "noise": [1]}', name="e"),
         "key 'noise' must be an object"),
        (_three_d(tmp_path, ROW3D, side=b'{"length_m": 0.355, "ei_n_m2": 1.15, "x": "\xff"}', name="f"),
         "not UTF-8 text"),
    ]
    for path, text in cases:
        with pytest.raises(DatasetError) as err:
            load_dataset_3d(path)
        assert text in str(err.value) and path.stem in str(err.value), (text, err.value)
    link = tmp_path / "gone.csv"
    link.symlink_to(tmp_path / "nowhere.csv")
    with pytest.raises(DatasetError, match="a symbolic link to a missing file"):
        load_dataset(link)


# ------------------------------------------------------------ the wrench section's edges


def test_too_few_rows_give_no_ei_and_no_valid_row_is_said():
    """Fewer than 3 usable rows (or no spread in the loads): no EI (NaN), not a number from
    nothing; a tip section without a valid row prints which flags ruled the rows out."""
    from flexjac.diagnose import wrench_check as WC

    assert all(np.isnan(WC._slope_inverse(np.array([1.0, 2.0]), np.array([1.0, 2.0]))))
    assert all(np.isnan(WC._slope_inverse(np.ones(5), np.zeros(5))))
    ei, lo, hi = WC._slope_inverse(np.array([1.0, 2.0, 3.0]) / 2.0, np.array([1.0, 2.0, 3.0]))
    assert ei == pytest.approx(2.0) and lo == pytest.approx(2.0) and hi == pytest.approx(2.0)
    gap = {"tip_position_rms_m": 1e-3, "tip_angle_rms_rad": 2e-3}
    section = {"noise": {"force_n": 1 / 160, "moment_n_m": 5e-4, "source": "sidecar"},
               "residual": {k: {"rms_over_noise": {"fx_w": 1.0, "fy_w": 1.0, "mz_w": 1.0}}
                            for k in ("paper", "final")},
               "clamp_test": {"chi2_per_row": 1.0, "p_value": 0.5, "verdict": "consistent"},
               "ei": {"ei_n_m2": None, "note": "not estimated"},
               "added": {"pose_model": {"paper": gap, "final": gap},
                         "wrench_nominal_ei": {"tip_position_rms_m": None, "flags": ["outside", "moment"],
                                               "model": "pinned", "rows_valid": 0, "rows": 4}}}
    lines = WC.format_lines(section)
    assert "  EI: not estimated" in lines
    assert lines[-1] == "  tip from wrist pose + wrench + port (nominal EI): no valid row (outside; moment)"
    assert WC.format_lines(None) == []
