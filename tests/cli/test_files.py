"""The files the commands write and read, where the path is hostile or already taken.

Promises checked: `--overwrite` / `--force` replace a symbolic link planted at an output
path instead of writing through it (the file it points at is unchanged); `flexjac info
--json FILE` follows the no-overwrite rule of every command (--force to replace);
`flexjac info` says which tool versions are installed and which generated the model;
`FLEXJAC_BACKEND=casadi` without CasADi is one line and exit 2; a CSV that is a symbolic
link loop is named, not a traceback; `simulate-dataset` refuses a noise std that the
dataset loader would refuse in the sidecar it writes (the same bounds, for every value).
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from flexjac.cli.command import main
from flexjac.dataset import DatasetError, load_dataset
from flexjac.dataset.threed import load_dataset_3d
from flexjac_truth import config as truth_config

NOISE_KEY_NAMES = ["angle_rad", "force_n", "moment_n_m", "position_m"]

VICTIM = "the victim's own bytes\n"


def run(argv, capsys):
    code = main([str(a) for a in argv])
    out, err = capsys.readouterr()
    return code, out, err


def one_error_line(err: str) -> str:
    lines = [ln for ln in err.strip().splitlines() if ln]
    assert len(lines) == 1 and "Traceback" not in err, err
    assert lines[0].startswith("flexjac: error: ")
    return lines[0]


def plant(link: Path, victim: Path) -> None:
    victim.write_text(VICTIM)
    link.parent.mkdir(parents=True, exist_ok=True)
    link.symlink_to(victim)


@pytest.fixture(scope="module")
def session(tmp_path_factory) -> Path:
    folder = tmp_path_factory.mktemp("files-session")
    assert main(["simulate-dataset", "--effect", "none", "--samples", "200", "--seed", "5",
                 "--out", str(folder)]) == 0
    return folder / "session.csv"


# ------------------------------------------------------------------ links at output paths
def test_simulate_dataset_overwrite_replaces_a_planted_link(tmp_path, capsys):
    out = tmp_path / "out"
    victims = {name: tmp_path / f"victim-{name}" for name in
               ("session.csv", "session.json", "session.answers.json")}
    for name, victim in victims.items():
        plant(out / name, victim)
    code, _, err = run(["simulate-dataset", "--effect", "none", "--samples", "20", "--seed", "1",
                        "--out", out, "--overwrite"], capsys)
    assert code == 0, err
    for name, victim in victims.items():
        assert victim.read_text() == VICTIM, name
        assert not (out / name).is_symlink()
    assert (out / "session.csv").read_text().startswith("sample,")


def test_simulate_dataset_without_overwrite_leaves_a_dangling_link_alone(tmp_path, capsys):
    out = tmp_path / "out"
    out.mkdir()
    (out / "session.csv").symlink_to(tmp_path / "nowhere.csv")
    code, _, err = run(["simulate-dataset", "--effect", "none", "--samples", "20", "--seed", "1",
                        "--out", out], capsys)
    assert code == 2 and "session.csv" in one_error_line(err)
    assert not (tmp_path / "nowhere.csv").exists()


def test_diagnose_force_replaces_planted_links(session, tmp_path, capsys):
    """model.toml and the JSON report: links planted there are replaced with --force."""
    out = tmp_path / "o"
    report = tmp_path / "report.json"
    plant(out / "model.toml", tmp_path / "victim-model")
    plant(report, tmp_path / "victim-report")
    code, _, err = run(["diagnose", session, "--out", out, "--json", report, "--force",
                        "--draws", "200", "--no-plots", "--quiet"], capsys)
    assert code in (0, 1), err
    assert (tmp_path / "victim-model").read_text() == VICTIM
    assert (tmp_path / "victim-report").read_text() == VICTIM
    assert not (out / "model.toml").is_symlink() and "length_m" in (out / "model.toml").read_text()
    assert json.loads(report.read_text())["verdict"]


def test_write_dataset_overwrite_replaces_planted_links(session, tmp_path):
    """flexjac.dataset.write_dataset(..., overwrite=True): the CSV and sidecar paths' links
    are replaced; without overwrite a dangling link there is refused, its target not made."""
    data = load_dataset(session)
    target = tmp_path / "copy.csv"
    plant(target, tmp_path / "victim-csv")
    plant(target.with_suffix(".json"), tmp_path / "victim-json")
    from flexjac.dataset import write_dataset

    write_dataset(data, target, overwrite=True)
    assert (tmp_path / "victim-csv").read_text() == VICTIM
    assert (tmp_path / "victim-json").read_text() == VICTIM
    assert len(load_dataset(target)) == len(data)
    other = tmp_path / "other.csv"
    other.symlink_to(tmp_path / "nowhere.csv")
    with pytest.raises(DatasetError, match="exists"):
        write_dataset(data, other)
    assert not (tmp_path / "nowhere.csv").exists()


def test_an_output_that_is_a_dangling_link_needs_force(tmp_path, capsys):
    report = tmp_path / "info.json"
    report.symlink_to(tmp_path / "nowhere.json")
    code, _, err = run(["info", "--json", report], capsys)
    assert code == 2 and f"{report}: exists" in one_error_line(err)
    assert not (tmp_path / "nowhere.json").exists()


def test_simulate_csv_overwrite_replaces_a_planted_link(tmp_path, capsys):
    csv_path = tmp_path / "t.csv"
    plant(csv_path, tmp_path / "victim")
    code, _, err = run(["simulate", "--steps", "2", "--csv", csv_path, "--overwrite", "--quiet"],
                       capsys)
    assert code == 0, err
    assert (tmp_path / "victim").read_text() == VICTIM
    assert csv_path.read_text().startswith("cycle,")


def test_the_writers_replace_links_and_keep_them_without_overwrite(tmp_path):
    """flexjac._runtime.outputs' writers, which reproduce's figures and CSVs use too."""
    import matplotlib

    from flexjac._runtime.outputs import replacing, save_figure, write_text

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    for name in ("a.txt", "b.png"):
        plant(tmp_path / name, tmp_path / f"victim-{name}")
    write_text(tmp_path / "a.txt", "new\n")
    fig = plt.figure()
    save_figure(fig, tmp_path / "b.png", dpi=20)
    plt.close(fig)
    for name in ("a.txt", "b.png"):
        assert (tmp_path / f"victim-{name}").read_text() == VICTIM
        assert not (tmp_path / name).is_symlink()
    assert (tmp_path / "b.png").read_bytes()[:4] == b"\x89PNG"
    (tmp_path / "c.txt").symlink_to(tmp_path / "nowhere")
    with pytest.raises(FileExistsError):
        write_text(tmp_path / "c.txt", "x", overwrite=False)
    assert not (tmp_path / "nowhere").exists()
    with pytest.raises(RuntimeError), replacing(tmp_path / "d.txt") as fh:
        fh.write("half")
        raise RuntimeError("interrupted")
    assert sorted(p.name for p in tmp_path.iterdir()) == sorted(
        ["a.txt", "b.png", "c.txt", "victim-a.txt", "victim-b.png"])  # no temporary left


# ------------------------------------------------------------------ info
def test_info_json_does_not_overwrite_an_existing_file(tmp_path, capsys):
    """`flexjac info --json data.csv` wrote over a dataset and exited 0."""
    target = tmp_path / "data.csv"
    target.write_text(VICTIM)
    code, _, err = run(["info", "--json", target], capsys)
    assert code == 2
    line = one_error_line(err)
    assert f"{target}: exists" in line and "--force" in line
    assert target.read_text() == VICTIM
    code, _, err = run(["info", "--json", target, "--force"], capsys)
    assert code == 0, err
    assert json.loads(target.read_text())["backend"]


def test_info_json_refuses_a_folder(tmp_path, capsys):
    code, _, err = run(["info", "--json", tmp_path, "--force"], capsys)
    assert code == 2 and "is a folder" in one_error_line(err)


def test_info_tells_installed_versions_from_the_generating_ones(capsys):
    from importlib import metadata

    code, out, _ = run(["info"], capsys)
    assert code == 0
    generated = next(ln for ln in out.splitlines() if ln.startswith("generated with:"))
    installed = next(ln for ln in out.splitlines() if ln.startswith("installed:"))
    assert "sympy" in generated and "casadi" in generated
    for tool in ("casadi", "sympy"):
        try:
            assert f"{tool} {metadata.version(tool)}" in installed
        except metadata.PackageNotFoundError:
            assert f"{tool} not installed" in installed
    code, out, _ = run(["info", "--json", "-"], capsys)
    info = json.loads(out)
    assert set(info["installed"]) >= {"casadi", "sympy"} and "sympy" in info["versions"]


def test_info_with_the_casadi_backend_and_no_casadi_is_one_line(tmp_path):
    """FLEXJAC_BACKEND=casadi where CasADi cannot be imported (a package shadowing it that
    raises as a missing one does): one line naming the variable and the extra, exit 2."""
    fake = tmp_path / "shadow" / "casadi"
    fake.mkdir(parents=True)
    (fake / "__init__.py").write_text(
        "raise ModuleNotFoundError(\"No module named 'casadi'\", name='casadi')\n")
    env = dict(os.environ, FLEXJAC_BACKEND="casadi",
               PYTHONPATH=os.pathsep.join([str(fake.parent), os.environ.get("PYTHONPATH", "")]))
    proc = subprocess.run([sys.executable, "-m", "flexjac", "info"], capture_output=True,
                          text=True, timeout=120, env=env)
    assert proc.returncode == 2, proc.stderr[-2000:]
    line = one_error_line(proc.stderr)
    assert "FLEXJAC_BACKEND=casadi" in line and "flexjac[casadi]" in line


# ------------------------------------------------------------------ inputs
def test_a_csv_that_is_a_link_loop_is_named(tmp_path, capsys):
    loop = tmp_path / "loop.csv"
    loop.symlink_to(loop)
    for load in (load_dataset, load_dataset_3d):
        with pytest.raises(DatasetError, match=f"{loop}: a symbolic link that loops"):
            load(loop)
    code, _, err = run(["diagnose", loop, "--out", tmp_path / "o", "--no-plots", "--quiet"], capsys)
    assert code == 2 and f"{loop}: a symbolic link that loops" in one_error_line(err)


def test_a_fifo_or_a_folder_as_the_csv_is_named_not_waited_on(tmp_path):
    fifo = tmp_path / "data.csv"
    os.mkfifo(fifo)
    with pytest.raises(DatasetError, match="not a regular file"):
        load_dataset(fifo)
    with pytest.raises(DatasetError, match="is a folder"):
        load_dataset_3d(tmp_path)


# ------------------------------------------------------------------ noise bounds
def test_simulate_dataset_refuses_a_noise_diagnose_would_refuse(tmp_path, capsys):
    """--position-noise 10 (m, on a 0.355 m shaft) wrote a sidecar diagnose refused."""
    code, _, err = run(["simulate-dataset", "--effect", "none", "--samples", "20", "--seed", "1",
                        "--position-noise", "10", "--out", tmp_path], capsys)
    assert code == 2 and "--position-noise" in one_error_line(err)
    assert not any(tmp_path.iterdir())


def test_the_simulator_mirrors_the_loaders_noise_bounds():
    from flexjac.dataset.common import NOISE_KEYS, NOISE_MIN

    # orientation_rad is the 3-D sidecar's (a rotation-vector sd): the planar simulator writes
    # every other key, with the loader's bounds
    assert sorted(NOISE_KEYS) == sorted([*NOISE_KEY_NAMES, "orientation_rad"])
    assert truth_config.NOISE_MIN == NOISE_MIN
    assert {k: v[1:] for k, v in truth_config.NOISE_TOPS.items()} == {
        k: v for k, v in NOISE_KEYS.items() if k != "orientation_rad"}


@settings(max_examples=200, deadline=None)
@given(key=st.sampled_from(NOISE_KEY_NAMES),
       value=st.one_of(st.floats(0, 1e7), st.sampled_from([0.0, 1e-12, 1e-13, 0.355, 3.14159,
                                                           3.1416, 1e6, 1.0000001e6])),
       length=st.sampled_from([0.355, 1e-3, 2.0]))
def test_simulate_dataset_refuses_exactly_what_the_loader_refuses(key, value, length):
    """For every noise key and value: the simulator's check and the sidecar reader agree."""
    from flexjac.dataset.common import noise_problem

    option = truth_config.NOISE_TOPS[key][0]
    fields = {"position_m": "position_noise_m", "angle_rad": "angle_noise_rad",
              "force_n": "force_noise_n", "moment_n_m": "moment_noise_n_m"}
    cfg = truth_config.SessionConfig(n_samples=10, seed=0, effects={}, length_m=length,
                                     **{fields[key]: value})
    try:
        cfg._check_noise()
        refused = None
    except truth_config.SimulationError as exc:
        refused = str(exc)
    loader = noise_problem(key, value, length)
    assert (refused is None) == (loader is None), (refused, loader)
    if refused is not None:
        assert option in refused
