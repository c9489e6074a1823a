"""The command-line conventions (issue 10, item 4), one test per promise.

Every command: results on stdout, progress and messages on stderr, --quiet drops the
progress, --json FILE writes JSON (``-``: stdout, and then stdout holds nothing else);
exit codes 0 ok, 1 a finding, 2 a user error (one line, no traceback); a closed pipe ends
quietly; --version; python -m flexjac; --help fast (no heavy import) and plain text.
"""

from __future__ import annotations

import json
import os
import re
import subprocess
import sys
import time
from pathlib import Path

import pytest

import flexjac
import flexjac.cli.command as cli

FLEXJAC = [sys.executable, "-m", "flexjac"]
COMMANDS = ("info", "simulate-dataset", "reproduce", "simulate", "diagnose")
HEAVY = ("scipy", "matplotlib", "casadi", "sympy", "flexjac.reproduce", "flexjac.diagnose")


def flexjac_run(*args, check_rc=None, **kw) -> subprocess.CompletedProcess:
    proc = subprocess.run([*FLEXJAC, *map(str, args)], capture_output=True, text=True,
                          timeout=600, **kw)
    if check_rc is not None:
        assert proc.returncode == check_rc, (proc.returncode, proc.stdout[-2000:], proc.stderr)
    return proc


def one_error_line(proc: subprocess.CompletedProcess) -> str:
    """The stderr of a refused command: exactly one 'flexjac: error:' line (argparse may
    print its usage first), never a traceback."""
    assert proc.returncode == 2, proc
    assert "Traceback" not in proc.stderr, proc.stderr
    errors = [line for line in proc.stderr.splitlines() if "error:" in line]
    assert len(errors) == 1, proc.stderr
    return errors[0]


def subparsers() -> dict:
    parser = cli.build_parser()
    action = next(a for a in parser._actions if a.dest == "command")
    return action.choices


# ------------------------------------------------------------------ --version, python -m
def test_version_is_the_package_version():
    """`flexjac --version` prints flexjac.__version__ on stdout and exits 0."""
    proc = flexjac_run("--version", check_rc=0)
    assert proc.stdout.strip() == f"flexjac {flexjac.__version__}"


def test_python_dash_m_flexjac_is_the_command():
    """`python -m flexjac` (src/flexjac/__main__.py) runs the same command line."""
    proc = flexjac_run("info", check_rc=0)
    assert proc.stdout.startswith("flexjac backend:")
    console = Path(sys.executable).with_name("flexjac")
    if console.exists():  # the console script, where the venv has one
        other = subprocess.run([console, "info"], capture_output=True, text=True, timeout=60)
        assert other.returncode == 0 and other.stdout == proc.stdout


# ------------------------------------------------------------------ --help: fast, plain
def test_building_the_parser_imports_nothing_heavy():
    """Registering every subcommand imports no scipy, matplotlib, casadi, sympy, nor the
    application packages (what made --help take 2 s)."""
    code = ("import sys; from flexjac.cli.command import build_parser; build_parser(); "
            f"print([m for m in {HEAVY!r} if m in sys.modules])")
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          timeout=60)
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.strip() == "[]"


@pytest.mark.parametrize("command", [(), *((c,) for c in COMMANDS)], ids=["flexjac", *COMMANDS])
def test_help_is_fast(command):
    """`flexjac --help` and `flexjac CMD --help` exit 0 in well under a second (the promise
    is 0.3 s on an idle machine; the bound here is generous because the machine is shared;
    the best of three runs)."""
    times = []
    for _ in range(3):
        t0 = time.perf_counter()
        flexjac_run(*command, "--help", check_rc=0)
        times.append(time.perf_counter() - t0)
    assert min(times) < 1.0, times


@pytest.mark.parametrize("command", [(), *((c,) for c in COMMANDS)], ids=["flexjac", *COMMANDS])
def test_help_is_plain_text(command):
    """No reStructuredText markup (``literal``, :func:, :mod:, ...) in any help text."""
    text = flexjac_run(*command, "--help", check_rc=0).stdout
    assert "``" not in text and not re.search(r":(func|mod|class|meth|attr|ref):", text), text


def test_simulate_dataset_usage_shows_effect_as_required():
    """--effect is required, and the usage line says so (no brackets around it)."""
    usage = flexjac_run("simulate-dataset", "--help", check_rc=0).stdout.split("\n\n")[0]
    assert "--effect NAME" in usage and "[--effect NAME]" not in usage
    line = one_error_line(flexjac_run("simulate-dataset", "--samples", "3", "--seed", "1",
                                      "--out", "x"))
    assert "--effect" in line


def test_every_command_takes_quiet_and_one_meaning_of_json():
    """--quiet on every command; wherever --json exists it takes FILE, '-' for stdout."""
    subs = subparsers()
    assert set(COMMANDS) <= set(subs)
    for name, parser in subs.items():
        options = {s: a for a in parser._actions for s in a.option_strings}
        assert "--quiet" in options, name
        if "--json" in options:
            action = options["--json"]
            assert action.nargs is None and action.metavar == "FILE", name
            assert "'-' for stdout" in action.help, name


def test_diagnose_help_defaults_are_the_implementations():
    """The parser states diagnose's defaults without importing it: they must be its own."""
    from flexjac.cli import diagnose as parser_module
    from flexjac.diagnose import sanity, select, session

    assert parser_module.DEFAULT_MAX_EFFECTS == session.DEFAULT_MAX_EFFECTS
    assert parser_module.DEFAULT_ALPHA == select.DEFAULT_ALPHA
    assert parser_module.DEFAULT_DRAWS == select.DEFAULT_DRAWS
    assert parser_module.MAX_DRAWS == sanity.MAX_DRAWS


def test_missing_extra_is_named_in_help_and_on_use(tmp_path):
    """Without scipy the applications still appear, say which extra to install, exit 2."""
    code = ("import sys; sys.modules['scipy'] = None; from flexjac.cli.command import main; "
            "sys.exit(main(sys.argv[1:]))")
    help_text = subprocess.run([sys.executable, "-c", code, "--help"], capture_output=True,
                               text=True, timeout=60).stdout
    assert "unavailable" in help_text and "flexjac[diagnose]" in help_text
    proc = subprocess.run([sys.executable, "-c", code, "reproduce", "--out", tmp_path / "r"],
                          capture_output=True, text=True, timeout=60)
    assert "pip install 'flexjac[diagnose]'" in one_error_line(proc)
    assert not (tmp_path / "r").exists()


# ------------------------------------------------------------------ closed pipe
def test_closed_pipe_ends_quietly():
    """A reader that went away before the output: no 'Broken pipe' message, no traceback,
    and not exit 2 (a user error) nor 1 (a finding): 141, as for a process ended by SIGPIPE."""
    read, write = os.pipe()
    os.close(read)  # the reader is gone before flexjac writes a byte
    try:
        proc = subprocess.run([*FLEXJAC, "info"], stdout=write, stderr=subprocess.PIPE,
                              text=True, timeout=60)
    finally:
        os.close(write)
    assert proc.stderr == "" and proc.returncode == cli.EXIT_PIPE


def test_pipe_into_head_prints_one_line_and_no_error():
    """`flexjac info | head -1`: the first line, nothing on stderr, exit status not 2."""
    shell = (f"{' '.join(FLEXJAC)} info 2>&1 | head -1; exit ${{PIPESTATUS[0]}}")
    proc = subprocess.run(["bash", "-c", shell], capture_output=True, text=True, timeout=60)
    assert proc.stdout.startswith("flexjac backend:") and proc.stdout.count("\n") == 1
    assert proc.returncode in (0, cli.EXIT_PIPE)


# ------------------------------------------------------------------ exit codes
@pytest.mark.parametrize("argv, match", [
    (["info", "--bogus"], "unrecognized arguments"),
    (["simulate", "--depth", "1.5"], "--depth must lie in"),
    (["reproduce", "--seed", "x"], "invalid int value"),
    (["diagnose", "no-such.csv"], "no-such"),
    (["simulate-dataset", "--effect", "nope", "--samples", "3", "--seed", "1", "--out", "x"],
     "nope"),
    (["no-such-command"], "invalid choice"),
])
def test_user_error_is_one_line_and_exit_2(argv, match, tmp_path):
    """A user mistake on any command: exit 2 and one error line naming it."""
    assert match in one_error_line(flexjac_run(*argv, cwd=tmp_path))


def test_simulate_exit_code_says_whether_the_loop_failed(tmp_path):
    """simulate: 0 when the loop converges, 1 (a finding) when it diverges, with the status
    line on stdout either way."""
    ok = flexjac_run("simulate", "--noise", "none", "--steps", "60", check_rc=0)
    assert "# status: converged" in ok.stdout
    bad = flexjac_run("simulate", "--depth", "0.45", "--noise", "worst-vertex", "--steps", "60",
                      "--json", tmp_path / "run.json", check_rc=1)
    assert "# status:" in bad.stdout and "converged" not in bad.stdout
    record = json.loads((tmp_path / "run.json").read_text())
    assert record["finding"] is True and record["status"] != "converged"


# ------------------------------------------------------------------ stdout / stderr
def test_info_json_to_stdout_and_to_a_file(tmp_path):
    """info --json - prints only JSON; --json FILE writes it and keeps the text on stdout."""
    piped = json.loads(flexjac_run("info", "--json", "-", check_rc=0).stdout)
    assert piped["version"] == flexjac.__version__
    proc = flexjac_run("info", "--json", tmp_path / "info.json", check_rc=0)
    assert proc.stdout.startswith("flexjac backend:")
    assert json.loads((tmp_path / "info.json").read_text()) == piped


def test_simulate_table_on_stdout_json_alone_with_dash():
    """simulate: the trajectory table is the result (stdout); with --json - the JSON alone
    is on stdout and the table moves to stderr."""
    table = flexjac_run("simulate", "--steps", "3", check_rc=0)
    assert table.stdout.splitlines()[-1].startswith("# status:") and table.stderr == ""
    piped = flexjac_run("simulate", "--steps", "3", "--json", "-", check_rc=0)
    record = json.loads(piped.stdout)
    assert len(record["error_m"]) == 4 and "# status:" in piped.stderr


def test_reproduce_progress_on_stderr_quiet_and_json_dash(tmp_path):
    """reproduce: progress on stderr and nothing on stdout; --quiet: nothing on stderr
    either; --json -: the summary on stdout, and no summary file."""
    loud = flexjac_run("reproduce", "--quick", "--out", tmp_path / "a", check_rc=0)
    assert loud.stdout == "" and "fig7" in loud.stderr
    assert (tmp_path / "a" / "summary.json").exists()
    quiet = flexjac_run("reproduce", "--quick", "--quiet", "--json", "-", "--out",
                        tmp_path / "b", check_rc=0)
    assert quiet.stderr == ""
    assert "liberty" in json.loads(quiet.stdout)
    assert not (tmp_path / "b" / "summary.json").exists()


@pytest.fixture(scope="module")
def dataset(tmp_path_factory) -> Path:
    folder = tmp_path_factory.mktemp("data")
    proc = flexjac_run("simulate-dataset", "--effect", "none", "--samples", "260", "--seed", "3",
                       "--out", folder, check_rc=0)
    # stdout: the files written, one per line; the progress (> 250 samples) on stderr
    assert [Path(p).name for p in proc.stdout.split()] == [
        "session.csv", "session.json", "session.answers.json"]
    assert "samples solved" in proc.stderr
    return folder / "session.csv"


def test_simulate_dataset_quiet(tmp_path, dataset):
    """simulate-dataset --quiet: the paths on stdout, nothing on stderr."""
    proc = flexjac_run("simulate-dataset", "--effect", "none", "--samples", "260", "--seed", "3",
                       "--out", tmp_path, "--quiet", check_rc=0)
    assert proc.stderr == "" and len(proc.stdout.split()) == 3


def test_diagnose_streams(tmp_path, dataset):
    """diagnose: the table on stdout, progress on stderr; with --quiet --json - the report
    alone on stdout (parseable) and nothing on stderr but the table."""
    loud = flexjac_run("diagnose", dataset, "--draws", "100", "--no-plots", "--out",
                       tmp_path / "a", check_rc=0)
    assert "named effects:" in loud.stdout and "diagnose: loading" in loud.stderr
    quiet = flexjac_run("diagnose", dataset, "--draws", "100", "--no-plots", "--out",
                        tmp_path / "b", "--quiet", "--json", "-", check_rc=0)
    report = json.loads(quiet.stdout)
    assert report["n_samples"] == 260
    assert "diagnose:" not in quiet.stderr and "named effects:" in quiet.stderr
